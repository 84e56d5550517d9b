//! The `f64` reduction and kernels of `sin_cos` written once, over a lane
//! type: one `f64`, two in an SSE2 register, four in an AVX register.
//!
//! Every lane type runs the same operations in the same order, so a lane's
//! bits are the scalar function's. `FUSED` turns each `a · b + c` of the
//! algorithm into one fused multiply–add (one rounding): the public
//! functions set it where the build enables FMA, as [`super::mul_add`]
//! does; unfused, the operations are exactly fdlibm's expressions.

/// One `f64`, or a SIMD register of them: what the algorithm uses.
pub(super) trait Lane: Copy {
    /// `v` in every lane.
    fn splat(v: f64) -> Self;
    fn add(self, b: Self) -> Self;
    fn sub(self, b: Self) -> Self;
    fn mul(self, b: Self) -> Self;
    /// `self · b + c`, fused where the lane type is.
    fn mul_add(self, b: Self, c: Self) -> Self;
    /// `c − self · b`, fused where the lane type is.
    fn neg_mul_add(self, b: Self, c: Self) -> Self;
    /// `(sin x, cos x)` from the kernels' `sin r` and `cos r` and from
    /// `shifted`, whose low bits hold the quadrant of `x`: swapped where
    /// the quadrant is odd, signs flipped by bit 1 of `q` and of `q + 1`.
    fn quadrant(shifted: Self, sin: Self, cos: Self) -> (Self, Self);
}

/// `(sin x, cos x)` for `|x| ≤ 8.2e5` lane by lane: Cody–Waite reduction by
/// π/2 in three parts, fdlibm's `__kernel_sin` and `__kernel_cos` on
/// `[−π/4, π/4]` (Estrin-style splits shorten the dependency chain), the
/// quadrant by selects.
#[inline(always)]
pub(super) fn sin_cos<V: Lane>(x: V) -> (V, V) {
    use super::{
        C1, C2, C3, C4, C5, C6, PIO2_1, PIO2_2, PIO2_3, ROUND, S1, S2, S3, S4, S5, S6, TWO_OVER_PI,
    };
    let k_ = V::splat;
    let shifted = x.mul_add(k_(TWO_OVER_PI), k_(ROUND));
    let k = shifted.sub(k_(ROUND));
    let r = k.neg_mul_add(
        k_(PIO2_3),
        k.neg_mul_add(k_(PIO2_2), k.neg_mul_add(k_(PIO2_1), x)),
    );
    let z = r.mul(r);
    let w = z.mul(z);
    let ps = w.mul_add(
        w.mul_add(k_(S6), z.mul_add(k_(S5), k_(S4))),
        z.mul_add(k_(S3), k_(S2)),
    );
    let sin = z.mul(r).mul_add(z.mul_add(ps, k_(S1)), r);
    let inner = w.mul_add(
        w.mul_add(z.mul_add(k_(C6), k_(C5)), z.mul_add(k_(C4), k_(C3))),
        z.mul_add(k_(C2), k_(C1)),
    );
    let pc = z.mul(inner);
    let hz = k_(0.5).mul(z);
    let one_minus = k_(1.0).sub(hz);
    let cos = one_minus.add(z.mul_add(pc, k_(1.0).sub(one_minus).sub(hz)));
    V::quadrant(shifted, sin, cos)
}

/// One `f64`; `FUSED` by [`super::mul_add`] where the build has FMA, else
/// by `f64::mul_add` (exact in software: for the tests of the fused lanes).
#[derive(Clone, Copy)]
pub(super) struct Scalar<const FUSED: bool>(pub(super) f64);

impl<const FUSED: bool> Lane for Scalar<FUSED> {
    lane_ops!(Scalar, f64);
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        Scalar(fma::<FUSED>(self.0, b.0, c.0))
    }
    #[inline(always)]
    fn neg_mul_add(self, b: Self, c: Self) -> Self {
        Scalar(if FUSED {
            fma::<true>(-self.0, b.0, c.0)
        } else {
            c.0 - self.0 * b.0
        })
    }
    #[inline(always)]
    fn quadrant(shifted: Self, sin: Self, cos: Self) -> (Self, Self) {
        let q = shifted.0.to_bits();
        let (a, b) = if q & 1 == 0 { (sin, cos) } else { (cos, sin) };
        let sin = f64::from_bits(a.0.to_bits() ^ ((q & 2) << 62));
        let cos = f64::from_bits(b.0.to_bits() ^ ((q.wrapping_add(1) & 2) << 62));
        (Scalar(sin), Scalar(cos))
    }
}

/// `a · b + c`: fused when `FUSED` (an instruction where the build has
/// FMA), two roundings otherwise.
#[inline(always)]
fn fma<const FUSED: bool>(a: f64, b: f64, c: f64) -> f64 {
    if !FUSED {
        a * b + c
    } else if cfg!(target_feature = "fma") {
        super::mul_add(a, b, c)
    } else {
        #[cfg(feature = "std")]
        {
            a.mul_add(b, c)
        }
        #[cfg(not(feature = "std"))]
        {
            libm::fma(a, b, c)
        }
    }
}

#[cfg(target_arch = "x86_64")]
pub(super) use x86::*;

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Lane;
    use core::arch::x86_64::*;

    /// Two `f64` in an SSE2 register. `FUSED` only where the build enables
    /// FMA (the public functions' choice), so its intrinsics are available.
    /// Without AVX2 only: with it, pairs take the four-lane kernel.
    #[derive(Clone, Copy)]
    #[cfg(any(test, not(target_feature = "avx2")))]
    pub(in crate::math) struct Sse2<const FUSED: bool>(pub(in crate::math) __m128d);

    // SAFETY (every method): SSE2 is part of the x86-64 baseline, and FMA is
    // enabled for the build wherever `FUSED` is set (above); the intrinsics
    // compute on registers only.
    #[cfg(any(test, not(target_feature = "avx2")))]
    impl<const FUSED: bool> Lane for Sse2<FUSED> {
        lane_ops!(Sse2, f64, _mm_set1_pd, _mm_add_pd, _mm_sub_pd, _mm_mul_pd);
        #[inline(always)]
        fn mul_add(self, b: Self, c: Self) -> Self {
            if FUSED {
                Sse2(unsafe { _mm_fmadd_pd(self.0, b.0, c.0) })
            } else {
                self.mul(b).add(c)
            }
        }
        #[inline(always)]
        fn neg_mul_add(self, b: Self, c: Self) -> Self {
            if FUSED {
                Sse2(unsafe { _mm_fnmadd_pd(self.0, b.0, c.0) })
            } else {
                c.sub(self.mul(b))
            }
        }
        #[inline(always)]
        fn quadrant(shifted: Self, sin: Self, cos: Self) -> (Self, Self) {
            unsafe {
                let q = _mm_castpd_si128(shifted.0);
                // All ones where odd (SSE2 has no blend).
                let odd = _mm_castsi128_pd(_mm_sub_epi64(
                    _mm_setzero_si128(),
                    _mm_and_si128(q, _mm_set1_epi64x(1)),
                ));
                let s = _mm_or_pd(_mm_andnot_pd(odd, sin.0), _mm_and_pd(odd, cos.0));
                let c = _mm_or_pd(_mm_andnot_pd(odd, cos.0), _mm_and_pd(odd, sin.0));
                let two = _mm_set1_epi64x(2);
                let sign = |q| _mm_castsi128_pd(_mm_slli_epi64(_mm_and_si128(q, two), 62));
                let s_sign = sign(q);
                let c_sign = sign(_mm_add_epi64(q, _mm_set1_epi64x(1)));
                (Sse2(_mm_xor_pd(s, s_sign)), Sse2(_mm_xor_pd(c, c_sign)))
            }
        }
    }

    /// Four `f64` in an AVX register. Built only inside functions that
    /// enable AVX2, and with `FUSED` FMA too (the build's, or a tested
    /// function's `#[target_feature]`).
    #[derive(Clone, Copy)]
    #[cfg(any(test, target_feature = "avx2"))]
    pub(in crate::math) struct Avx<const FUSED: bool>(pub(in crate::math) __m256d);

    // SAFETY (every method): an `Avx` exists only where AVX2, and with
    // `FUSED` FMA, are enabled (the type's contract); the intrinsics compute
    // on registers only.
    #[cfg(any(test, target_feature = "avx2"))]
    impl<const FUSED: bool> Lane for Avx<FUSED> {
        lane_ops!(
            Avx,
            f64,
            _mm256_set1_pd,
            _mm256_add_pd,
            _mm256_sub_pd,
            _mm256_mul_pd
        );
        #[inline(always)]
        fn mul_add(self, b: Self, c: Self) -> Self {
            if FUSED {
                Avx(unsafe { _mm256_fmadd_pd(self.0, b.0, c.0) })
            } else {
                self.mul(b).add(c)
            }
        }
        #[inline(always)]
        fn neg_mul_add(self, b: Self, c: Self) -> Self {
            if FUSED {
                Avx(unsafe { _mm256_fnmadd_pd(self.0, b.0, c.0) })
            } else {
                c.sub(self.mul(b))
            }
        }
        #[inline(always)]
        fn quadrant(shifted: Self, sin: Self, cos: Self) -> (Self, Self) {
            unsafe {
                let q = _mm256_castpd_si256(shifted.0);
                // The blend reads the sign bit: bit 0 of q moved there.
                let odd = _mm256_castsi256_pd(_mm256_slli_epi64(q, 63));
                let s = _mm256_blendv_pd(sin.0, cos.0, odd);
                let c = _mm256_blendv_pd(cos.0, sin.0, odd);
                let two = _mm256_set1_epi64x(2);
                let sign = |q| _mm256_castsi256_pd(_mm256_slli_epi64(_mm256_and_si256(q, two), 62));
                let s_sign = sign(q);
                let c_sign = sign(_mm256_add_epi64(q, _mm256_set1_epi64x(1)));
                (Avx(_mm256_xor_pd(s, s_sign)), Avx(_mm256_xor_pd(c, c_sign)))
            }
        }
    }
}
