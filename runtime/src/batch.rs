//! Batches: one call of a generated `<function>_batch` evaluates `L`
//! configurations at once, one per SIMD lane.
//!
//! A robot generated with `batch = L` gets, beside each function, a
//! `<function>_batch` whose arguments and results carry a trailing lane
//! index: `q: &[[f64; L]; N]` is `q[joint][lane]`, a matrix result is
//! `H[row][col][lane]`. Inside, every scalar is a [`Lanes`]: `L` numbers
//! operated on element by element (LLVM vectorises the fixed-size loops: SSE2
//! always, AVX2/AVX-512 with `-C target-cpu=native`), and `sin`/`cos` come
//! from [`Lanes::sin_cos`], which evaluates [`crate::math::sin_cos_4`] across
//! the lanes. Every lane computes exactly what the scalar function computes,
//! operation for operation, so lane `k` of a batch result is bit-identical to
//! the scalar call on configuration `k`.
//!
//! [`run`] (into a slice, no allocation), [`map`] (a new `Vec`),
//! [`par_run`] and [`par_map`] (every core, feature `parallel`) run a
//! `_batch` function over slices of samples of any length: the lane count
//! and the sample types come from the function's signature, the last chunk
//! is padded with its last sample, and every result is the scalar
//! function's on its sample, bit for bit:
//!
//! ```
//! use kinodyn::batch::{Lanes, run};
//! // A "generated" batch function of one input and one output.
//! fn double_batch(q: &[[f64; 4]; 2]) -> [[f64; 4]; 2] {
//!     let [a, b] = q.map(Lanes);
//!     [(2.0 * a).0, (2.0 * b).0]
//! }
//! let samples: Vec<[f64; 2]> = (0..6).map(|i| [i as f64, -(i as f64)]).collect();
//! let mut out = [[0.0; 2]; 6];
//! run(double_batch, &samples, &mut out).unwrap();
//! assert_eq!(out[5], [10.0, -10.0]);
//! ```
//!
//! [`pack`] and [`unpack`] move between a slice of samples and the lane
//! layout by hand (the last chunk padded with its last sample).
//!
//! With AVX enabled at compile time (`-C target-cpu=native`), `f64` lanes
//! of width 4 and 8 add, subtract, multiply and divide in 256-bit
//! instructions (the same IEEE operations, the same bits).

use core::ops::{Add, Div, Mul, Neg, Sub};

mod slices;
#[cfg(feature = "std")]
pub use slices::map;
pub use slices::{Inputs, Kernel, LaneLayout, LengthMismatch, Output, run};
#[cfg(feature = "parallel")]
pub use slices::{PAR_BLOCK, par_map, par_run};

/// `L` numbers of type `T`, one per lane, operated on element by element.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct Lanes<T, const L: usize>(pub [T; L]);

/// Element-wise binary operators between lanes, and between lanes and a
/// number (a constant of the generated code), both ways; all three through
/// [`lanewise`] (a number in every lane where one side is a number).
macro_rules! binary {
    ($t:ident, $tr:ident, $f:ident, $op:tt, $wide:ident, $narrow:ident) => {
        impl<const L: usize> $tr for Lanes<$t, L> {
            type Output = Lanes<$t, L>;
            #[inline(always)]
            fn $f(self, rhs: Lanes<$t, L>) -> Lanes<$t, L> {
                Lanes(lanewise!($t, $wide, $narrow, self.0, rhs.0, |x, y| x $op y))
            }
        }
        impl<const L: usize> $tr<$t> for Lanes<$t, L> {
            type Output = Lanes<$t, L>;
            #[inline(always)]
            fn $f(self, rhs: $t) -> Lanes<$t, L> {
                Lanes(lanewise!($t, $wide, $narrow, self.0, [rhs; L], |x, y| x $op y))
            }
        }
        impl<const L: usize> $tr<Lanes<$t, L>> for $t {
            type Output = Lanes<$t, L>;
            #[inline(always)]
            fn $f(self, rhs: Lanes<$t, L>) -> Lanes<$t, L> {
                Lanes(lanewise!($t, $wide, $narrow, [self; L], rhs.0, |x, y| x $op y))
            }
        }
    };
}

/// `op` lane by lane, in SIMD registers on x86-64 where `L` fills one to
/// four whole ones ([`simd`]): `f64` four lanes per 256-bit instruction
/// with AVX enabled at compile time (`L` 4, 8, 12, 16), else two per SSE2
/// one (`L` 2, 4, 6, 8); `f32` eight per 256-bit instruction with AVX
/// (`L` 8, 16), else four per SSE one (`L` 4, 12, or 8 and 16 without
/// AVX). Otherwise element
/// by element (LLVM's SLP vectoriser groups those, but gives up on the
/// longest generated functions, whose basic blocks exceed its scheduling
/// budget). IEEE operations either way: the bits of the scalar ones.
macro_rules! lanewise {
    ($t:ident, $wide:ident, $narrow:ident, $a:expr, $b:expr, $op:expr) => {{
        let (a, b) = ($a, $b);
        #[cfg(target_arch = "x86_64")]
        {
            use core::arch::x86_64::*;
            // SAFETY (every arm): the register type's instructions are
            // enabled for the whole build (`width` chooses `Wide` only where
            // the build enables AVX; SSE and SSE2 are x86-64's baseline);
            // `L` is a multiple of the register's lanes, at most four
            // registers (`width`'s choice). An arm not chosen is a constant
            // `false` branch, removed at compile time.
            match simd::width::<$t, L>() {
                simd::Width::Wide => unsafe { simd::wide!($t, &a, &b, |x, y| $wide(x, y)) },
                simd::Width::Narrow => unsafe { simd::narrow!($t, &a, &b, |x, y| $narrow(x, y)) },
                simd::Width::None => elementwise(a, b, $op),
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            elementwise(a, b, $op)
        }
    }};
}

/// `op` on each pair of lanes.
#[inline(always)]
fn elementwise<T: Copy, const L: usize>(a: [T; L], b: [T; L], op: impl Fn(T, T) -> T) -> [T; L] {
    let mut out = a;
    for (x, y) in out.iter_mut().zip(b) {
        *x = op(*x, y);
    }
    out
}

/// Lane-wise operations in whole SIMD registers (x86-64).
#[cfg(target_arch = "x86_64")]
mod simd {
    /// Which registers lanes of `T` fill.
    #[derive(Clone, Copy, PartialEq)]
    pub(super) enum Width {
        /// 256-bit AVX registers (AVX enabled for the build).
        Wide,
        /// 128-bit SSE registers (x86-64's baseline).
        Narrow,
        /// Neither: element by element.
        None,
    }

    /// The registers for `L` lanes of `T` (`f64` or `f32`): whole ones, at
    /// most four per value (more would be longer straight-line code in
    /// every operation of a long generated function).
    #[inline(always)]
    pub(super) const fn width<T, const L: usize>() -> Width {
        if cfg!(target_feature = "avx") && fits::<T, L>(32) {
            Width::Wide
        } else if fits::<T, L>(16) {
            Width::Narrow
        } else {
            Width::None
        }
    }

    /// Whether `L` lanes of `T` fill one to four registers of `bytes`.
    const fn fits<T, const L: usize>(bytes: usize) -> bool {
        let per = bytes / size_of::<T>();
        L.is_multiple_of(per) && L <= 4 * per
    }

    /// `simd` on each register of lanes of `a` and `b` (and `c`), written
    /// out: up to four registers, the unused ones removed as constants
    /// (a loop here, inlined into every operation of a long generated
    /// function, costs LLVM's loop passes seconds).
    macro_rules! registers {
        ($t:ty, $reg:ty, $load:ident, $store:ident, $a:expr, $b:expr, $simd:expr) => {{
            let (a, b): (&[$t; L], &[$t; L]) = ($a, $b);
            let per = size_of::<$reg>() / size_of::<$t>();
            let mut out = [0.0; L];
            let (a, b, o) = (a.as_ptr(), b.as_ptr(), out.as_mut_ptr());
            let simd = $simd;
            let one = |k: usize| {
                if L >= (k + 1) * per {
                    let (a, b, o) = (a.add(k * per), b.add(k * per), o.add(k * per));
                    $store(o, simd($load(a), $load(b)));
                }
            };
            (one(0), one(1), one(2), one(3));
            out
        }};
        ($t:ty, $reg:ty, $load:ident, $store:ident, $a:expr, $b:expr, $c:expr, $simd:expr) => {{
            let (a, b, c): (&[$t; L], &[$t; L], &[$t; L]) = ($a, $b, $c);
            let per = size_of::<$reg>() / size_of::<$t>();
            let mut out = [0.0; L];
            let (a, b, c, o) = (a.as_ptr(), b.as_ptr(), c.as_ptr(), out.as_mut_ptr());
            let simd = $simd;
            let one = |k: usize| {
                if L >= (k + 1) * per {
                    let (a, b, c, o) = (
                        a.add(k * per),
                        b.add(k * per),
                        c.add(k * per),
                        o.add(k * per),
                    );
                    $store(o, simd($load(a), $load(b), $load(c)));
                }
            };
            (one(0), one(1), one(2), one(3));
            out
        }};
    }

    /// [`registers`] in AVX registers of `f64` or `f32`.
    macro_rules! wide {
        (f64, $($args:expr),+) => {
            simd::registers!(f64, __m256d, _mm256_loadu_pd, _mm256_storeu_pd, $($args),+)
        };
        (f32, $($args:expr),+) => {
            simd::registers!(f32, __m256, _mm256_loadu_ps, _mm256_storeu_ps, $($args),+)
        };
    }

    /// [`registers`] in SSE registers of `f64` or `f32`.
    macro_rules! narrow {
        (f64, $($args:expr),+) => {
            simd::registers!(f64, __m128d, _mm_loadu_pd, _mm_storeu_pd, $($args),+)
        };
        (f32, $($args:expr),+) => {
            simd::registers!(f32, __m128, _mm_loadu_ps, _mm_storeu_ps, $($args),+)
        };
    }

    pub(super) use {narrow, registers, wide};
}

/// The square root of the float type (`kinodyn::math`: std or libm).
macro_rules! sqrt_of {
    (f64) => {
        crate::math::sqrt
    };
    (f32) => {
        crate::math::sqrt_f32
    };
}

/// `x · y + z` in SIMD registers by the intrinsics named: one FMA
/// instruction where the build enables FMA, else a product then a sum (the
/// bits of [`crate::math::mul_add`] either way).
#[cfg(target_feature = "fma")]
macro_rules! fused {
    ($fma:ident, $mul:ident, $add:ident, $x:expr, $y:expr, $z:expr) => {
        $fma($x, $y, $z)
    };
}
#[cfg(not(target_feature = "fma"))]
macro_rules! fused {
    ($fma:ident, $mul:ident, $add:ident, $x:expr, $y:expr, $z:expr) => {
        $add($mul($x, $y), $z)
    };
}

/// `a · b + c` lane by lane, as [`crate::math::mul_add`] (fused where the
/// build enables FMA, else a product then a sum: the scalar function's
/// bits either way), in whole registers where `L` fills them (as
/// [`lanewise`]); otherwise element by element.
macro_rules! mul_add_lanes {
    ($t:ident, $scalar:path, $a:expr, $b:expr, $c:expr, [$wmul:ident, $wadd:ident, $wfma:ident], [$nmul:ident, $nadd:ident, $nfma:ident]) => {{
        let (a, b, c) = ($a, $b, $c);
        #[cfg(target_arch = "x86_64")]
        {
            use core::arch::x86_64::*;
            // SAFETY (every arm): as in `lanewise`, and FMA enabled for the
            // build where `fused` takes the FMA instruction.
            match simd::width::<$t, L>() {
                simd::Width::Wide => unsafe {
                    simd::wide!($t, &a, &b, &c, |x, y, z| fused!(
                        $wfma, $wmul, $wadd, x, y, z
                    ))
                },
                simd::Width::Narrow => unsafe {
                    simd::narrow!($t, &a, &b, &c, |x, y, z| fused!(
                        $nfma, $nmul, $nadd, x, y, z
                    ))
                },
                simd::Width::None => mul_add_elementwise(a, b, c, $scalar),
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            mul_add_elementwise(a, b, c, $scalar)
        }
    }};
}

/// `op` on each triple of lanes.
#[inline(always)]
fn mul_add_elementwise<T: Copy, const L: usize>(
    a: [T; L],
    b: [T; L],
    c: [T; L],
    op: impl Fn(T, T, T) -> T,
) -> [T; L] {
    let mut out = a;
    for ((x, y), z) in out.iter_mut().zip(b).zip(c) {
        *x = op(*x, y, z);
    }
    out
}

/// Everything lanes of one float type need.
macro_rules! lanes_of {
    ($t:ident, $scalar_fma:path, [$wadd:ident, $wsub:ident, $wmul:ident, $wdiv:ident, $wfma:ident], [$nadd:ident, $nsub:ident, $nmul:ident, $ndiv:ident, $nfma:ident]) => {
        binary!($t, Add, add, +, $wadd, $nadd);
        binary!($t, Sub, sub, -, $wsub, $nsub);
        binary!($t, Mul, mul, *, $wmul, $nmul);
        binary!($t, Div, div, /, $wdiv, $ndiv);

        impl<const L: usize> Neg for Lanes<$t, L> {
            type Output = Lanes<$t, L>;
            #[inline(always)]
            fn neg(self) -> Lanes<$t, L> {
                Lanes(self.0.map(|x| -x))
            }
        }

        impl<const L: usize> From<$t> for Lanes<$t, L> {
            /// The same number in every lane.
            #[inline(always)]
            fn from(x: $t) -> Lanes<$t, L> {
                Lanes([x; L])
            }
        }

        impl<const L: usize> Lanes<$t, L> {
            /// Lane-wise `√x`.
            #[inline(always)]
            pub fn sqrt(self) -> Lanes<$t, L> {
                Lanes(self.0.map(sqrt_of!($t)))
            }

            /// Lane-wise maximum (as `max` of the scalar type).
            #[inline(always)]
            pub fn max(a: impl Into<Lanes<$t, L>>, b: impl Into<Lanes<$t, L>>) -> Lanes<$t, L> {
                let (mut a, b) = (a.into(), b.into());
                for (x, y) in a.0.iter_mut().zip(b.0) {
                    *x = $t::max(*x, y);
                }
                a
            }

            /// Lane-wise minimum (as `min` of the scalar type).
            #[inline(always)]
            pub fn min(a: impl Into<Lanes<$t, L>>, b: impl Into<Lanes<$t, L>>) -> Lanes<$t, L> {
                let (mut a, b) = (a.into(), b.into());
                for (x, y) in a.0.iter_mut().zip(b.0) {
                    *x = $t::min(*x, y);
                }
                a
            }

            /// Lane-wise `a · b + c`, fused into one FMA where the build
            /// enables FMA, the bits of [`crate::math::mul_add`] in every lane.
            #[inline(always)]
            pub fn mul_add(
                a: impl Into<Lanes<$t, L>>,
                b: impl Into<Lanes<$t, L>>,
                c: impl Into<Lanes<$t, L>>,
            ) -> Lanes<$t, L> {
                Lanes(mul_add_lanes!(
                    $t,
                    $scalar_fma,
                    a.into().0,
                    b.into().0,
                    c.into().0,
                    [$wmul, $wadd, $wfma],
                    [$nmul, $nadd, $nfma]
                ))
            }

            /// The lanes of a result: a number (a constant output) in every
            /// lane, or the lanes themselves.
            #[inline(always)]
            pub fn of(x: impl Into<Lanes<$t, L>>) -> [$t; L] {
                x.into().0
            }
        }
    };
}

lanes_of!(
    f64,
    crate::math::mul_add,
    [
        _mm256_add_pd,
        _mm256_sub_pd,
        _mm256_mul_pd,
        _mm256_div_pd,
        _mm256_fmadd_pd
    ],
    [_mm_add_pd, _mm_sub_pd, _mm_mul_pd, _mm_div_pd, _mm_fmadd_pd]
);
lanes_of!(
    f32,
    crate::math::mul_add_f32,
    [
        _mm256_add_ps,
        _mm256_sub_ps,
        _mm256_mul_ps,
        _mm256_div_ps,
        _mm256_fmadd_ps
    ],
    [_mm_add_ps, _mm_sub_ps, _mm_mul_ps, _mm_div_ps, _mm_fmadd_ps]
);

impl<const L: usize> Lanes<f64, L> {
    /// `(sin x, cos x)` lane by lane, four lanes per AVX2 kernel where the
    /// build enables it (the kernel of [`crate::math::sin_cos_4`], without
    /// its interleaving; a rest of two by `sin_cos_2`, one by `sin_cos`):
    /// bit-identical to [`crate::math::sin_cos`] on each lane.
    #[inline(always)]
    pub fn sin_cos(self) -> (Lanes<f64, L>, Lanes<f64, L>) {
        let (mut s, mut c) = ([0.0; L], [0.0; L]);
        let x = &self.0;
        let mut i = 0;
        while i + 4 <= L {
            let (qs, qc) = crate::math::sin_cos_quad([x[i], x[i + 1], x[i + 2], x[i + 3]]);
            s[i..i + 4].copy_from_slice(&qs);
            c[i..i + 4].copy_from_slice(&qc);
            i += 4;
        }
        if i + 2 <= L {
            let (s0, c0, s1, c1) = crate::math::sin_cos_2(x[i], x[i + 1]);
            (s[i], c[i], s[i + 1], c[i + 1]) = (s0, c0, s1, c1);
            i += 2;
        }
        if i < L {
            (s[i], c[i]) = crate::math::sin_cos(x[i]);
        }
        (Lanes(s), Lanes(c))
    }
}

impl<const L: usize> Lanes<f32, L> {
    /// `(sin x, cos x)` lane by lane, by [`crate::math::sin_cos_f32_n`]
    /// (eight lanes per AVX2 kernel where the build enables it, four per
    /// SSE2 one on x86-64): the bits of `sin_cos_f32` on each lane.
    #[inline(always)]
    pub fn sin_cos(self) -> (Lanes<f32, L>, Lanes<f32, L>) {
        let (s, c) = crate::math::sin_cos_f32_n(self.0);
        (Lanes(s), Lanes(c))
    }
}

/// Up to `L` samples in the lane layout `[joint][lane]`; a short chunk is
/// padded with its last sample (an empty one with zeros).
pub fn pack<T: Copy + Default, const N: usize, const L: usize>(samples: &[[T; N]]) -> [[T; L]; N] {
    let mut out = [[T::default(); L]; N];
    for lane in 0..L {
        if let Some(s) = samples.get(lane).or(samples.last()) {
            for (joint, &x) in s.iter().enumerate() {
                out[joint][lane] = x;
            }
        }
    }
    out
}

/// The `L` samples of a lane-layout array `[index][lane]`.
pub fn unpack<T: Copy + Default, const M: usize, const L: usize>(
    lanes: &[[T; L]; M],
) -> [[T; M]; L] {
    let mut out = [[T::default(); M]; L];
    for (i, row) in lanes.iter().enumerate() {
        for (lane, &x) in row.iter().enumerate() {
            out[lane][i] = x;
        }
    }
    out
}

/// Lane `lane` of a lane-layout matrix `[row][col][lane]`.
pub fn lane_of_matrix<T: Copy + Default, const R: usize, const C: usize, const L: usize>(
    m: &[[[T; L]; C]; R],
    lane: usize,
) -> [[T; C]; R] {
    let mut out = [[T::default(); C]; R];
    for (r, row) in m.iter().enumerate() {
        for (c, x) in row.iter().enumerate() {
            out[r][c] = x[lane];
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn operators_are_lane_wise_and_mix_with_numbers() {
        let a: Lanes<f64, 3> = Lanes([1.0, 2.0, 3.0]);
        let b: Lanes<f64, 3> = Lanes([0.5, -1.0, 4.0]);
        assert_eq!((a + b).0, [1.5, 1.0, 7.0]);
        assert_eq!((a - 1.0).0, [0.0, 1.0, 2.0]);
        assert_eq!((2.0 * a - b).0, [1.5, 5.0, 2.0]);
        assert_eq!((1.0 / b).0, [2.0, -1.0, 0.25]);
        assert_eq!((-a).0, [-1.0, -2.0, -3.0]);
        assert_eq!(Lanes::<f64, 3>::max(a, 2.5).0, [2.5, 2.5, 3.0]);
        assert_eq!(Lanes::<f64, 3>::min(0.0, b).0, [0.0, -1.0, 0.0]);
        assert_eq!(Lanes::<f64, 3>::of(7.0), [7.0; 3]);
        assert_eq!(Lanes([4.0f32, 9.0]).sqrt().0, [2.0, 3.0]);
    }

    /// Every operator gives the scalar operation's bits in every lane, for
    /// the widths with an AVX path (4, 8; taken with `-C
    /// target-cpu=native`) and without.
    #[test]
    fn operators_are_the_scalar_bits() {
        fn check<const L: usize>() {
            let mut rng = crate::Rng::new(100 + L as u64);
            for _ in 0..200 {
                let a: [f64; L] = core::array::from_fn(|_| rng.uniform(-10.0, 10.0));
                let b: [f64; L] = core::array::from_fn(|_| rng.uniform(-10.0, 10.0));
                let c = rng.uniform(-3.0, 3.0);
                let (x, y) = (Lanes(a), Lanes(b));
                let results = [x + y, x - y, x * y, x / y, x * c, c - x, x / c];
                for (k, (&a, &b)) in a.iter().zip(&b).enumerate() {
                    let want = [a + b, a - b, a * b, a / b, a * c, c - a, a / c];
                    for (got, want) in results.iter().zip(want) {
                        assert_eq!(got.0[k].to_bits(), want.to_bits());
                    }
                }
                let (a, b, c) = (a.map(|v| v as f32), b.map(|v| v as f32), c as f32);
                let (x, y) = (Lanes(a), Lanes(b));
                let results = [x + y, x - y, x * y, x / y, x * c, c - x, x / c];
                for (k, (&a, &b)) in a.iter().zip(&b).enumerate() {
                    let want = [a + b, a - b, a * b, a / b, a * c, c - a, a / c];
                    for (got, want) in results.iter().zip(want) {
                        assert_eq!(got.0[k].to_bits(), want.to_bits());
                    }
                }
            }
        }
        // Element by element, and one to four SSE or AVX registers of
        // `f64` (2, 4, 8, 16) and `f32` (4, 8, 16).
        check::<1>();
        check::<2>();
        check::<4>();
        check::<5>();
        check::<8>();
        check::<16>();
    }

    /// `mul_add` gives the scalar `math::mul_add`'s bits in every lane (fused
    /// or not, as the build), for every width and with numbers on any side.
    #[test]
    fn mul_add_is_the_scalar_bits() {
        fn check<const L: usize>() {
            let mut rng = crate::Rng::new(300 + L as u64);
            for _ in 0..200 {
                let v = |rng: &mut crate::Rng| -> [f64; L] {
                    core::array::from_fn(|_| rng.uniform(-10.0, 10.0))
                };
                let (a, b, c) = (v(&mut rng), v(&mut rng), v(&mut rng));
                let k = rng.uniform(-3.0, 3.0);
                let full = Lanes::<f64, L>::mul_add(Lanes(a), Lanes(b), Lanes(c));
                let scaled = Lanes::<f64, L>::mul_add(k, Lanes(b), Lanes(c));
                let single = Lanes::<f32, L>::mul_add(
                    Lanes(a.map(|x| x as f32)),
                    k as f32,
                    Lanes(c.map(|x| x as f32)),
                );
                for i in 0..L {
                    let want = crate::math::mul_add(a[i], b[i], c[i]);
                    assert_eq!(full.0[i].to_bits(), want.to_bits());
                    let want = crate::math::mul_add(k, b[i], c[i]);
                    assert_eq!(scaled.0[i].to_bits(), want.to_bits());
                    let want = crate::math::mul_add_f32(a[i] as f32, k as f32, c[i] as f32);
                    assert_eq!(single.0[i].to_bits(), want.to_bits());
                }
            }
        }
        check::<1>();
        check::<2>();
        check::<4>();
        check::<5>();
        check::<8>();
        check::<16>();
    }

    /// Every lane of `sin_cos` is the scalar kernel's bits, for every width.
    #[test]
    fn sin_cos_lanes_are_the_scalar_bits() {
        fn check<const L: usize>() {
            let mut rng = crate::Rng::new(L as u64);
            for n in 0..500 {
                let mut x: [f64; L] = core::array::from_fn(|_| rng.uniform(-10.0, 10.0));
                // Now and then a lane past the kernels' limits (f64 8.2e5,
                // f32 8192 rad): its group takes the fallback.
                if n % 50 == 0 {
                    x[n % L] = if n % 100 == 0 { 1e6 } else { -9e3 };
                }
                let (s, c) = Lanes(x).sin_cos();
                for k in 0..L {
                    let (ws, wc) = crate::math::sin_cos(x[k]);
                    assert_eq!(
                        (s.0[k].to_bits(), c.0[k].to_bits()),
                        (ws.to_bits(), wc.to_bits())
                    );
                }
                let x32 = x.map(|v| v as f32);
                let (s, c) = Lanes(x32).sin_cos();
                for k in 0..L {
                    let (ws, wc) = crate::math::sin_cos_f32(x32[k]);
                    assert_eq!(
                        (s.0[k].to_bits(), c.0[k].to_bits()),
                        (ws.to_bits(), wc.to_bits())
                    );
                }
            }
        }
        check::<1>();
        check::<2>();
        check::<3>();
        check::<4>();
        check::<7>();
        check::<8>();
        check::<16>();
    }

    #[test]
    fn pack_pads_with_the_last_sample_and_unpack_inverts() {
        let s = [[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]];
        let p: [[f64; 4]; 2] = pack(&s);
        assert_eq!(p, [[1.0, 3.0, 5.0, 5.0], [2.0, 4.0, 6.0, 6.0]]);
        let u = unpack(&p);
        assert_eq!(&u[..3], &s[..]);
        let m = [[[1.0, 2.0], [3.0, 4.0]]];
        assert_eq!(lane_of_matrix(&m, 1), [[2.0, 4.0]]);
        let empty: [[f64; 2]; 1] = pack::<f64, 1, 2>(&[]);
        assert_eq!(empty, [[0.0, 0.0]]);
    }
}
