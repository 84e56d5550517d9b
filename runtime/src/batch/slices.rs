//! Running a `<function>_batch` over slices of samples of any length, on one
//! core ([`run`], [`map`]) or on all of them ([`par_run`], [`par_map`],
//! feature `parallel`).
//!
//! The helpers take the generated function itself: its argument and result
//! types (lane-layout arrays such as `[[f64; 4]; 7]`, and tuples of them)
//! give the number of lanes and the sample types, so nothing needs
//! annotating. The inputs are one slice per argument (a tuple of slices for
//! two or three arguments); the samples are cut into chunks of `L`, each
//! chunk packed into the lane layout (a short last chunk padded with its last
//! sample), the function called once per chunk, and the lanes of its result
//! written out sample by sample. Every output is bit-identical to the scalar
//! function on that sample.

use core::fmt;

/// A value in the lane layout of a `_batch` function: `[T; L]` of a float
/// type (one number, `L` lanes), arrays of lane-layout values (the lane index
/// innermost: `[[f64; L]; N]` is `q[joint][lane]`) and tuples of them (the
/// results of `fk`, `fk_jacobian`, the derivatives).
///
/// The methods fill places given by reference (plain loops, no
/// `core::array::from_fn`, whose closures LLVM leaves out of line at these
/// sizes).
pub trait LaneLayout: Copy {
    /// The number of lanes `L`.
    const LANES: usize;
    /// One sample: the type with the lane index removed (`[f64; N]` for
    /// `[[f64; L]; N]`).
    type Sample: Copy + 'static;
    /// Zeros in every lane.
    fn zeros() -> Self;
    /// A sample of zeros.
    fn zero() -> Self::Sample;
    /// Fills lane `k` from `sample(k)`, for every lane.
    fn gather<'a, G>(&mut self, sample: G)
    where
        G: Fn(usize) -> &'a Self::Sample + Copy;
    /// Writes the sample in lane `k` to `out` (zeros for a lane past the
    /// last).
    fn lane(&self, k: usize, out: &mut Self::Sample);
    /// Writes lane `k` to the sample at `out` plus `k · stride` bytes, for
    /// every lane: a whole chunk of consecutive samples at once.
    ///
    /// # Safety
    ///
    /// Each of the `LANES` places must be valid for writing a sample.
    unsafe fn scatter(&self, out: *mut Self::Sample, stride: usize) {
        for k in 0..Self::LANES {
            // SAFETY: by the caller.
            self.lane(k, unsafe { &mut *out.byte_add(k * stride) });
        }
    }
    /// [`scatter`](Self::scatter) of each `xs[i]` to `out.add(i)`: values
    /// that lie one after another, written to places that do too in each
    /// sample (the entries of a vector or of a matrix), where a lane type
    /// can move them in blocks.
    ///
    /// # Safety
    ///
    /// As `scatter`, for the `xs.len()` consecutive places of each lane.
    unsafe fn scatter_run(xs: &[Self], out: *mut Self::Sample, stride: usize) {
        for (i, x) in xs.iter().enumerate() {
            // SAFETY: by the caller.
            unsafe { x.scatter(out.add(i), stride) };
        }
    }
    /// Fills lane `k` from the sample at `src` plus `k · stride` bytes, for
    /// every lane: [`gather`](Self::gather) of a whole chunk.
    ///
    /// # Safety
    ///
    /// Each of the `LANES` places must be valid for reading a sample.
    unsafe fn gather_whole(&mut self, src: *const Self::Sample, stride: usize) {
        // SAFETY: by the caller (the references live for this call only).
        self.gather(|k| unsafe { &*src.byte_add(k * stride) });
    }
    /// [`gather_whole`](Self::gather_whole) of each `xs[i]` from
    /// `src.add(i)`, as [`scatter_run`](Self::scatter_run).
    ///
    /// # Safety
    ///
    /// As `gather_whole`, for the `xs.len()` consecutive places of each lane.
    unsafe fn gather_run(xs: &mut [Self], src: *const Self::Sample, stride: usize) {
        for (i, x) in xs.iter_mut().enumerate() {
            // SAFETY: by the caller.
            unsafe { x.gather_whole(src.add(i), stride) };
        }
    }
}

/// `[T; L]`: one number in `L` lanes.
macro_rules! float_lanes {
    ($t:ty, $run:ident) => {
        impl<const L: usize> LaneLayout for [$t; L] {
            const LANES: usize = L;
            type Sample = $t;
            #[inline(always)]
            fn zeros() -> Self {
                [0.0; L]
            }
            #[inline(always)]
            fn zero() -> $t {
                0.0
            }
            #[inline(always)]
            fn gather<'a, G>(&mut self, sample: G)
            where
                G: Fn(usize) -> &'a $t + Copy,
            {
                for (k, x) in self.iter_mut().enumerate() {
                    *x = *sample(k);
                }
            }
            #[inline(always)]
            fn lane(&self, k: usize, out: &mut $t) {
                *out = match self.get(k) {
                    Some(&x) => x,
                    None => 0.0,
                };
            }
            #[inline(always)]
            unsafe fn scatter_run(xs: &[Self], out: *mut $t, stride: usize) {
                // SAFETY: by the caller; `xs` is only read.
                unsafe {
                    $run(
                        xs.as_ptr().cast_mut(),
                        xs.len(),
                        out,
                        stride,
                        Direction::Scatter,
                    )
                }
            }
            #[inline(always)]
            unsafe fn gather_run(xs: &mut [Self], src: *const $t, stride: usize) {
                // SAFETY: by the caller; `src` is only read.
                unsafe {
                    $run(
                        xs.as_mut_ptr(),
                        xs.len(),
                        src.cast_mut(),
                        stride,
                        Direction::Gather,
                    )
                }
            }
        }
    };
}

float_lanes!(f64, transpose_f64);
float_lanes!(f32, transpose_f32);

/// Which way a run of lane-layout values and their samples' places move.
#[derive(Clone, Copy, PartialEq)]
enum Direction {
    /// Lanes to samples.
    Scatter,
    /// Samples to lanes (the values are written through their pointer).
    Gather,
}

/// Moves lane `k` of the `n` values at `xs` to (`Scatter`) or from
/// (`Gather`) the number at `p` plus `k · stride` bytes plus `i` numbers,
/// one number at a time.
///
/// # Safety
///
/// `xs .. xs + n` and those places valid for the direction's reads and
/// writes (the side read is not written).
#[inline(always)]
unsafe fn transpose_scalar<T: Copy, const L: usize>(
    xs: *mut [T; L],
    n: usize,
    p: *mut T,
    stride: usize,
    dir: Direction,
) {
    for i in 0..n {
        for k in 0..L {
            // SAFETY: by the caller.
            unsafe {
                let place = p.byte_add(k * stride).add(i);
                let lane = xs.add(i).cast::<T>().add(k);
                match dir {
                    Direction::Scatter => *place = *lane,
                    Direction::Gather => *lane = *place,
                }
            }
        }
    }
}

/// [`transpose_scalar`] for `f64`: with AVX enabled and `L` a multiple of
/// four, blocks of four values by four lanes through a 4 × 4 transposition
/// in registers (four loads, eight shuffles, four stores instead of sixteen
/// loads and sixteen stores); without AVX on x86-64 and `L` even, 2 × 2
/// blocks in SSE2 registers. The rest of a run (at least one block long) is
/// one more block overlapping the last, so that every move is a whole
/// register; a run shorter than a block moves one number at a time.
///
/// # Safety
///
/// As [`transpose_scalar`].
#[inline(always)]
unsafe fn transpose_f64<const L: usize>(
    xs: *mut [f64; L],
    n: usize,
    p: *mut f64,
    stride: usize,
    dir: Direction,
) {
    #[cfg(all(target_arch = "x86_64", target_feature = "avx"))]
    if L.is_multiple_of(4) {
        use core::arch::x86_64::*;
        let base = xs.cast::<f64>();
        let blocks = n / 4;
        for b in 0..blocks {
            let i = 4 * b;
            for h in 0..L / 4 {
                // SAFETY: by the caller (AVX by the `cfg`): rows i .. i + 4
                // of `xs`, lanes 4h .. 4h + 4, and entries i .. i + 4 of
                // those lanes' samples.
                unsafe {
                    let lanes = |j: usize| base.add((i + j) * L + 4 * h);
                    let place = |k: usize| p.byte_add((4 * h + k) * stride).add(i);
                    let load = |j| match dir {
                        Direction::Scatter => _mm256_loadu_pd(lanes(j)),
                        Direction::Gather => _mm256_loadu_pd(place(j)),
                    };
                    let (r0, r1, r2, r3) = (load(0), load(1), load(2), load(3));
                    let (t0, t1) = (_mm256_unpacklo_pd(r0, r1), _mm256_unpackhi_pd(r0, r1));
                    let (t2, t3) = (_mm256_unpacklo_pd(r2, r3), _mm256_unpackhi_pd(r2, r3));
                    let c = [
                        _mm256_permute2f128_pd::<0x20>(t0, t2),
                        _mm256_permute2f128_pd::<0x20>(t1, t3),
                        _mm256_permute2f128_pd::<0x31>(t0, t2),
                        _mm256_permute2f128_pd::<0x31>(t1, t3),
                    ];
                    for (j, v) in c.into_iter().enumerate() {
                        match dir {
                            Direction::Scatter => _mm256_storeu_pd(place(j), v),
                            Direction::Gather => _mm256_storeu_pd(lanes(j), v),
                        }
                    }
                }
            }
        }
        if n >= 4 && !n.is_multiple_of(4) {
            // The rest as one more block that overlaps the last one (the
            // same values moved twice): 256-bit moves throughout, so no load
            // waits on narrower stores it cannot be forwarded from.
            // SAFETY: by the caller, for rows n − 4 .. n.
            unsafe { transpose_f64::<L>(xs.add(n - 4), 4, p.add(n - 4), stride, dir) };
            return;
        }
        let done = 4 * blocks;
        // SAFETY: by the caller, for the rest of the run.
        unsafe { transpose_scalar(xs.add(done), n - done, p.add(done), stride, dir) };
        return;
    }
    #[cfg(all(target_arch = "x86_64", not(target_feature = "avx")))]
    if L.is_multiple_of(2) && n >= 2 {
        use core::arch::x86_64::*;
        let base = xs.cast::<f64>();
        // Blocks of two values by two lanes in SSE2 registers; an odd rest
        // as one more block overlapping the last (as the AVX blocks).
        let mut i = 0;
        while i < n {
            let i0 = i.min(n - 2);
            for h in 0..L / 2 {
                // SAFETY: by the caller (SSE2 is x86-64's baseline): rows i0,
                // i0 + 1 of `xs`, lanes 2h, 2h + 1, and entries i0, i0 + 1 of
                // those lanes' samples.
                unsafe {
                    let lanes = |j: usize| base.add((i0 + j) * L + 2 * h);
                    let place = |k: usize| p.byte_add((2 * h + k) * stride).add(i0);
                    let (r0, r1) = match dir {
                        Direction::Scatter => (_mm_loadu_pd(lanes(0)), _mm_loadu_pd(lanes(1))),
                        Direction::Gather => (_mm_loadu_pd(place(0)), _mm_loadu_pd(place(1))),
                    };
                    let (c0, c1) = (_mm_unpacklo_pd(r0, r1), _mm_unpackhi_pd(r0, r1));
                    match dir {
                        Direction::Scatter => {
                            _mm_storeu_pd(place(0), c0);
                            _mm_storeu_pd(place(1), c1);
                        }
                        Direction::Gather => {
                            _mm_storeu_pd(lanes(0), c0);
                            _mm_storeu_pd(lanes(1), c1);
                        }
                    }
                }
            }
            i = i0 + 2;
        }
        return;
    }
    // SAFETY: by the caller.
    unsafe { transpose_scalar(xs, n, p, stride, dir) }
}

/// [`transpose_scalar`] for `f32`: with AVX enabled and `L` a multiple of
/// eight, blocks of eight values by eight lanes through an 8 × 8
/// transposition in registers (eight loads, 24 shuffles, eight stores
/// instead of 64 loads and 64 stores). A rest of fewer than eight values is
/// one more block, its missing rows masked on the samples' side (masked
/// loads and stores touch no other memory) and left unwritten on the
/// lanes' side; so the kernel's 256-bit loads of its lanes never wait on
/// narrower stores. Otherwise one number at a time.
///
/// # Safety
///
/// As [`transpose_scalar`].
#[inline(always)]
unsafe fn transpose_f32<const L: usize>(
    xs: *mut [f32; L],
    n: usize,
    p: *mut f32,
    stride: usize,
    dir: Direction,
) {
    #[cfg(all(target_arch = "x86_64", target_feature = "avx"))]
    if L.is_multiple_of(8) {
        use core::arch::x86_64::*;
        // `MASKS[8 - r ..][.. 8]`: all ones in the first `r` of eight lanes.
        const MASKS: [i32; 16] = [-1, -1, -1, -1, -1, -1, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0];
        let base = xs.cast::<f32>();
        let mut i = 0;
        while i < n {
            let rows = (n - i).min(8);
            for h in 0..L / 8 {
                // SAFETY: by the caller (AVX by the `cfg`): rows i .. i + rows
                // of `xs`, lanes 8h .. 8h + 8, and entries i .. i + rows of
                // those lanes' samples (the masks cover exactly those).
                unsafe {
                    let mask = _mm256_loadu_si256(MASKS.as_ptr().add(8 - rows).cast());
                    let lanes = |j: usize| base.add((i + j) * L + 8 * h);
                    let place = |k: usize| p.byte_add((8 * h + k) * stride).add(i);
                    let load = |j: usize| match dir {
                        Direction::Scatter if j < rows => _mm256_loadu_ps(lanes(j)),
                        Direction::Scatter => _mm256_setzero_ps(),
                        Direction::Gather if rows == 8 => _mm256_loadu_ps(place(j)),
                        Direction::Gather => _mm256_maskload_ps(place(j), mask),
                    };
                    let r = [
                        load(0),
                        load(1),
                        load(2),
                        load(3),
                        load(4),
                        load(5),
                        load(6),
                        load(7),
                    ];
                    let t = [
                        _mm256_unpacklo_ps(r[0], r[1]),
                        _mm256_unpackhi_ps(r[0], r[1]),
                        _mm256_unpacklo_ps(r[2], r[3]),
                        _mm256_unpackhi_ps(r[2], r[3]),
                        _mm256_unpacklo_ps(r[4], r[5]),
                        _mm256_unpackhi_ps(r[4], r[5]),
                        _mm256_unpacklo_ps(r[6], r[7]),
                        _mm256_unpackhi_ps(r[6], r[7]),
                    ];
                    // u[k], k < 4: columns k and k + 4 of the first four rows
                    // (in the two 128-bit halves); u[k + 4]: of the last four.
                    let u = [
                        _mm256_shuffle_ps::<0x44>(t[0], t[2]),
                        _mm256_shuffle_ps::<0xEE>(t[0], t[2]),
                        _mm256_shuffle_ps::<0x44>(t[1], t[3]),
                        _mm256_shuffle_ps::<0xEE>(t[1], t[3]),
                        _mm256_shuffle_ps::<0x44>(t[4], t[6]),
                        _mm256_shuffle_ps::<0xEE>(t[4], t[6]),
                        _mm256_shuffle_ps::<0x44>(t[5], t[7]),
                        _mm256_shuffle_ps::<0xEE>(t[5], t[7]),
                    ];
                    // c[k]: column k, the rows of both halves.
                    let c = [
                        _mm256_permute2f128_ps::<0x20>(u[0], u[4]),
                        _mm256_permute2f128_ps::<0x20>(u[1], u[5]),
                        _mm256_permute2f128_ps::<0x20>(u[2], u[6]),
                        _mm256_permute2f128_ps::<0x20>(u[3], u[7]),
                        _mm256_permute2f128_ps::<0x31>(u[0], u[4]),
                        _mm256_permute2f128_ps::<0x31>(u[1], u[5]),
                        _mm256_permute2f128_ps::<0x31>(u[2], u[6]),
                        _mm256_permute2f128_ps::<0x31>(u[3], u[7]),
                    ];
                    for (k, v) in c.into_iter().enumerate() {
                        match dir {
                            Direction::Scatter if rows == 8 => _mm256_storeu_ps(place(k), v),
                            Direction::Scatter => _mm256_maskstore_ps(place(k), mask, v),
                            Direction::Gather if k < rows => _mm256_storeu_ps(lanes(k), v),
                            Direction::Gather => {}
                        }
                    }
                }
            }
            i += rows;
        }
        return;
    }
    // SAFETY: by the caller.
    unsafe { transpose_scalar(xs, n, p, stride, dir) }
}

/// [`Lanes`](crate::batch::Lanes): one number in `L` lanes, as `[T; L]` (the
/// arguments and results of a `scalar = generic` function instantiated
/// with `T = Lanes<f64, L>`).
macro_rules! lanes_lanes {
    ($t:ty) => {
        impl<const L: usize> LaneLayout for crate::batch::Lanes<$t, L> {
            const LANES: usize = L;
            type Sample = $t;
            #[inline(always)]
            fn zeros() -> Self {
                crate::batch::Lanes([0.0; L])
            }
            #[inline(always)]
            fn zero() -> $t {
                0.0
            }
            #[inline(always)]
            fn gather<'a, G>(&mut self, sample: G)
            where
                G: Fn(usize) -> &'a $t + Copy,
            {
                <[$t; L] as LaneLayout>::gather(&mut self.0, sample);
            }
            #[inline(always)]
            fn lane(&self, k: usize, out: &mut $t) {
                <[$t; L] as LaneLayout>::lane(&self.0, k, out);
            }
            #[inline(always)]
            unsafe fn scatter_run(xs: &[Self], out: *mut $t, stride: usize) {
                // SAFETY: `Lanes` is `repr(transparent)` over `[T; L]`; the
                // rest by the caller.
                unsafe {
                    let xs = core::slice::from_raw_parts(xs.as_ptr().cast::<[$t; L]>(), xs.len());
                    <[$t; L] as LaneLayout>::scatter_run(xs, out, stride)
                }
            }
            #[inline(always)]
            unsafe fn gather_run(xs: &mut [Self], src: *const $t, stride: usize) {
                // SAFETY: as in `scatter_run`.
                unsafe {
                    let xs = core::slice::from_raw_parts_mut(
                        xs.as_mut_ptr().cast::<[$t; L]>(),
                        xs.len(),
                    );
                    <[$t; L] as LaneLayout>::gather_run(xs, src, stride)
                }
            }
        }
    };
}

lanes_lanes!(f64);
lanes_lanes!(f32);

/// An array of lane-layout values (vectors, matrix rows).
impl<X: LaneLayout, const N: usize> LaneLayout for [X; N] {
    const LANES: usize = X::LANES;
    type Sample = [X::Sample; N];
    #[inline(always)]
    fn zeros() -> Self {
        [X::zeros(); N]
    }
    #[inline(always)]
    fn zero() -> Self::Sample {
        [X::zero(); N]
    }
    #[inline(always)]
    fn gather<'a, G>(&mut self, sample: G)
    where
        G: Fn(usize) -> &'a Self::Sample + Copy,
    {
        for (i, x) in self.iter_mut().enumerate() {
            x.gather(move |k| &sample(k)[i]);
        }
    }
    #[inline(always)]
    fn lane(&self, k: usize, out: &mut Self::Sample) {
        for (x, o) in self.iter().zip(out.iter_mut()) {
            x.lane(k, o);
        }
    }
    #[inline(always)]
    unsafe fn scatter(&self, out: *mut Self::Sample, stride: usize) {
        // SAFETY: the entries of the array and of its samples lie one after
        // another; the rest by the caller.
        unsafe { X::scatter_run(self, out.cast(), stride) }
    }
    #[inline(always)]
    unsafe fn scatter_run(xs: &[Self], out: *mut Self::Sample, stride: usize) {
        // SAFETY: a run of arrays is a run of their entries, on both sides
        // (arrays have no padding between entries); the rest by the caller.
        unsafe {
            let flat = core::slice::from_raw_parts(xs.as_ptr().cast::<X>(), xs.len() * N);
            X::scatter_run(flat, out.cast(), stride)
        }
    }
    #[inline(always)]
    unsafe fn gather_whole(&mut self, src: *const Self::Sample, stride: usize) {
        // SAFETY: as in `scatter`.
        unsafe { X::gather_run(self, src.cast(), stride) }
    }
    #[inline(always)]
    unsafe fn gather_run(xs: &mut [Self], src: *const Self::Sample, stride: usize) {
        // SAFETY: as in `scatter_run`.
        unsafe {
            let flat = core::slice::from_raw_parts_mut(xs.as_mut_ptr().cast::<X>(), xs.len() * N);
            X::gather_run(flat, src.cast(), stride)
        }
    }
}

/// Tuples of lane-layout values with the same number of lanes (a mismatch
/// is a compile-time error where the helpers use them).
macro_rules! tuple_lanes {
    ($first:ident $(, $rest:ident)*; $($i:tt),+) => {
        impl<$first: LaneLayout $(, $rest: LaneLayout)*> LaneLayout for ($first, $($rest,)*) {
            const LANES: usize = {
                $(assert!($rest::LANES == $first::LANES, "tuple elements with different numbers of lanes");)*
                $first::LANES
            };
            type Sample = ($first::Sample, $($rest::Sample,)*);
            #[inline(always)]
            fn zeros() -> Self {
                ($first::zeros(), $($rest::zeros(),)*)
            }
            #[inline(always)]
            fn zero() -> Self::Sample {
                ($first::zero(), $($rest::zero(),)*)
            }
            #[inline(always)]
            fn gather<'a, G>(&mut self, sample: G)
            where
                G: Fn(usize) -> &'a Self::Sample + Copy,
            {
                $(self.$i.gather(move |k| &sample(k).$i);)+
            }
            #[inline(always)]
            fn lane(&self, k: usize, out: &mut Self::Sample) {
                $(self.$i.lane(k, &mut out.$i);)+
            }
            #[inline(always)]
            unsafe fn scatter(&self, out: *mut Self::Sample, stride: usize) {
                // SAFETY: each element's place in each sample, with the
                // samples' stride; the rest by the caller.
                unsafe { $(self.$i.scatter(&raw mut (*out).$i, stride);)+ }
            }
            #[inline(always)]
            unsafe fn gather_whole(&mut self, src: *const Self::Sample, stride: usize) {
                // SAFETY: as in `scatter`.
                unsafe { $(self.$i.gather_whole(&raw const (*src).$i, stride);)+ }
            }
        }
    };
}

tuple_lanes!(A; 0);
tuple_lanes!(A, B; 0, 1);
tuple_lanes!(A, B, C; 0, 1, 2);
tuple_lanes!(A, B, C, D; 0, 1, 2, 3);

/// A `_batch` function of one, two or three lane-layout arguments `Args`
/// (`(A,)`, `(A, B)`, `(A, B, C)`): every `Fn(&A) -> R`, `Fn(&A, &B) -> R`,
/// `Fn(&A, &B, &C) -> R` whose arguments and result have the same number of
/// lanes — a generated `Robot::mass_matrix_batch`, or a closure.
pub trait Kernel<Args> {
    /// The result.
    type Out: LaneLayout;
    /// The number of lanes (checked at compile time to be the same for
    /// every argument and the result, and at least one).
    const LANES: usize;
    /// Calls the function on one chunk of packed arguments.
    fn call(&self, args: &Args) -> Self::Out;
}

/// Slices of samples, one per argument of a [`Kernel`] with arguments
/// `Args`: a slice (anything `AsRef<[Sample]>`: `&[_]`, `&Vec<_>`, arrays)
/// for one argument, a tuple of two or three for more.
pub trait Inputs<Args> {
    /// The number of samples, or the two lengths that differ.
    fn samples(&self) -> Result<usize, LengthMismatch>;
    /// Samples `start .. start + L` packed into the lane layout, an index
    /// past the end taking the last sample; `None` if a slice is empty.
    fn gather(&self, start: usize) -> Option<Args>;
}

/// Slices of different lengths: the first input's and another input's (or
/// the output's) number of samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LengthMismatch {
    /// Samples of the first input.
    pub expected: usize,
    /// Samples of the input or output that differs.
    pub found: usize,
}

impl fmt::Display for LengthMismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "batch: the inputs hold {} samples but another input or the output {}",
            self.expected, self.found
        )
    }
}

impl core::error::Error for LengthMismatch {}

/// Lanes `start ..` of `s`, each index clamped to the last sample.
#[inline(always)]
fn gather_from<A: LaneLayout>(s: &[A::Sample], start: usize) -> Option<A> {
    let mut lanes = A::zeros();
    match s.get(start..start.saturating_add(A::LANES)) {
        // A whole chunk: `L` samples one after another.
        // SAFETY: `chunk` holds `L` samples, `size_of` apart.
        Some(chunk) => unsafe { lanes.gather_whole(chunk.as_ptr(), size_of::<A::Sample>()) },
        None => {
            let last = s.len().checked_sub(1)?;
            lanes.gather(move |k| &s[(start + k).min(last)]);
        }
    }
    Some(lanes)
}

/// Equal lengths, or the mismatch.
fn same(expected: usize, found: usize) -> Result<usize, LengthMismatch> {
    if expected == found {
        Ok(expected)
    } else {
        Err(LengthMismatch { expected, found })
    }
}

macro_rules! kernel {
    ($($a:ident $i:tt),+) => {
        impl<F, R, $($a),+> Kernel<($($a,)+)> for F
        where
            F: Fn($(&$a),+) -> R,
            R: LaneLayout,
            $($a: LaneLayout),+
        {
            type Out = R;
            const LANES: usize = {
                $(assert!($a::LANES == R::LANES, "arguments and result with different numbers of lanes");)+
                assert!(R::LANES > 0, "a batch of zero lanes");
                R::LANES
            };
            #[inline(always)]
            fn call(&self, args: &($($a,)+)) -> R {
                self($(&args.$i),+)
            }
        }
    };
}

kernel!(A 0);
kernel!(A 0, B 1);
kernel!(A 0, B 1, C 2);

impl<A: LaneLayout, S: AsRef<[A::Sample]>> Inputs<(A,)> for S {
    fn samples(&self) -> Result<usize, LengthMismatch> {
        Ok(self.as_ref().len())
    }
    #[inline(always)]
    fn gather(&self, start: usize) -> Option<(A,)> {
        Some((gather_from(self.as_ref(), start)?,))
    }
}

macro_rules! inputs {
    ($a0:ident $s0:ident 0 $(, $a:ident $s:ident $i:tt)+) => {
        impl<$a0: LaneLayout, $s0: AsRef<[$a0::Sample]>, $($a: LaneLayout, $s: AsRef<[$a::Sample]>),+>
            Inputs<($a0, $($a,)+)> for ($s0, $($s,)+)
        {
            fn samples(&self) -> Result<usize, LengthMismatch> {
                let n = self.0.as_ref().len();
                $(same(n, self.$i.as_ref().len())?;)+
                Ok(n)
            }
            #[inline(always)]
            fn gather(&self, start: usize) -> Option<($a0, $($a,)+)> {
                Some((gather_from(self.0.as_ref(), start)?, $(gather_from(self.$i.as_ref(), start)?,)+))
            }
        }
    };
}

inputs!(A SA 0, B SB 1);
inputs!(A SA 0, B SB 1, C SC 2);

/// The sample type of a kernel's result.
pub type Output<F, Args> = <<F as Kernel<Args>>::Out as LaneLayout>::Sample;

/// Runs `f` on samples `start .. start + out.len()` of `inputs` (in range).
#[inline(always)]
fn run_from<Args, F, I>(f: &F, inputs: &I, start: usize, out: &mut [Output<F, Args>])
where
    F: Kernel<Args>,
    I: Inputs<Args>,
{
    let lanes = F::LANES;
    for (c, chunk) in out.chunks_mut(lanes).enumerate() {
        let Some(args) = inputs.gather(start + c * lanes) else {
            return;
        };
        let result = f.call(&args);
        if chunk.len() == lanes {
            // SAFETY: `chunk` holds `L` samples, `size_of` apart.
            unsafe { result.scatter(chunk.as_mut_ptr(), size_of::<Output<F, Args>>()) };
        } else {
            for (k, o) in chunk.iter_mut().enumerate() {
                result.lane(k, o);
            }
        }
    }
}

/// Runs the batch function `f` over every sample of `inputs`, writing the
/// result of sample `i` to `out[i]`; no allocation.
///
/// `inputs` is a slice of samples for a function of one argument, a tuple of
/// slices for two or three (`(&q, &qd, &qdd)`). The samples are taken `L` at
/// a time (a short last chunk padded with its last sample) and `f` is called
/// once per chunk; `out[i]` is bit-identical to the scalar function on
/// sample `i`. Slices of different lengths (inputs or `out`) are an error
/// and nothing is written.
///
/// ```
/// use kinodyn::batch::{Lanes, run};
/// // A "generated" batch function of two arguments, four lanes.
/// fn weighted_batch(q: &[[f64; 4]; 2], w: &[[f64; 4]; 2]) -> [f64; 4] {
///     let ([q0, q1], [w0, w1]) = (q.map(Lanes), w.map(Lanes));
///     (q0 * w0 + q1 * w1).0
/// }
/// let q: Vec<[f64; 2]> = (0..7).map(|i| [i as f64, 1.0]).collect();
/// let w = vec![[2.0, 0.5]; 7];
/// let mut out = [0.0; 7];
/// run(weighted_batch, (&q, &w), &mut out).unwrap();
/// assert_eq!(out[6], 12.5);
/// assert!(run(weighted_batch, (&q, &w[..6]), &mut out).is_err());
/// ```
pub fn run<Args, F, I>(f: F, inputs: I, out: &mut [Output<F, Args>]) -> Result<(), LengthMismatch>
where
    F: Kernel<Args>,
    I: Inputs<Args>,
{
    same(inputs.samples()?, out.len())?;
    run_from(&f, &inputs, 0, out);
    Ok(())
}

/// [`run`] into a new vector: the result of every sample, in order.
///
/// ```
/// use kinodyn::batch::{Lanes, map};
/// fn square_batch(q: &[[f64; 8]; 1]) -> [[f64; 8]; 1] {
///     let [x] = q.map(Lanes);
///     [(x * x).0]
/// }
/// let q: Vec<[f64; 1]> = (0..10).map(|i| [i as f64]).collect();
/// assert_eq!(map(square_batch, &q).unwrap()[9], [81.0]);
/// ```
#[cfg(feature = "std")]
pub fn map<Args, F, I>(f: F, inputs: I) -> Result<Vec<Output<F, Args>>, LengthMismatch>
where
    F: Kernel<Args>,
    I: Inputs<Args>,
{
    let mut out = vec![<F::Out as LaneLayout>::zero(); inputs.samples()?];
    run_from(&f, &inputs, 0, &mut out);
    Ok(out)
}

/// Samples per task of the parallel helpers (rounded up to a whole number of
/// chunks): enough work to outweigh rayon's hand-over, small enough to
/// balance the cores.
#[cfg(feature = "parallel")]
pub const PAR_BLOCK: usize = 256;

/// [`run`] on every core (rayon's pool): blocks of about [`PAR_BLOCK`]
/// samples, each a whole number of chunks of `L`, run in parallel; the
/// results are the same as [`run`]'s, bit for bit.
///
/// ```
/// use kinodyn::batch::{Lanes, par_run};
/// fn square_batch(q: &[[f64; 4]; 1]) -> [[f64; 4]; 1] {
///     let [x] = q.map(Lanes);
///     [(x * x).0]
/// }
/// let q: Vec<[f64; 1]> = (0..1000).map(|i| [i as f64]).collect();
/// let mut out = vec![[0.0]; 1000];
/// par_run(square_batch, &q, &mut out).unwrap();
/// assert_eq!(out[999], [998001.0]);
/// ```
#[cfg(feature = "parallel")]
pub fn par_run<Args, F, I>(
    f: F,
    inputs: I,
    out: &mut [Output<F, Args>],
) -> Result<(), LengthMismatch>
where
    F: Kernel<Args> + Sync,
    I: Inputs<Args> + Sync,
    Output<F, Args>: Send,
{
    use rayon::prelude::*;
    same(inputs.samples()?, out.len())?;
    let block = PAR_BLOCK.div_ceil(F::LANES) * F::LANES;
    out.par_chunks_mut(block)
        .enumerate()
        .for_each(|(b, out)| run_from(&f, &inputs, b * block, out));
    Ok(())
}

/// [`par_run`] into a new vector.
#[cfg(feature = "parallel")]
pub fn par_map<Args, F, I>(f: F, inputs: I) -> Result<Vec<Output<F, Args>>, LengthMismatch>
where
    F: Kernel<Args> + Sync,
    I: Inputs<Args> + Sync,
    Output<F, Args>: Send,
{
    let mut out = vec![<F::Out as LaneLayout>::zero(); inputs.samples()?];
    par_run(f, inputs, &mut out)?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::batch::Lanes;

    /// Two inputs, a tuple result (a vector and a matrix), three lanes.
    fn kernel_batch(a: &[[f64; 3]; 2], b: &[[f64; 3]; 2]) -> ([[f64; 3]; 2], [[[f64; 3]; 2]; 2]) {
        let ([a0, a1], [b0, b1]) = (a.map(Lanes), b.map(Lanes));
        (
            [(a0 + b0).0, (a1 * b1).0],
            [[(a0 * b0).0, (a0 - b1).0], [(a1 / b0).0, (-a1).0]],
        )
    }

    fn kernel(a: &[f64; 2], b: &[f64; 2]) -> ([f64; 2], [[f64; 2]; 2]) {
        (
            [a[0] + b[0], a[1] * b[1]],
            [[a[0] * b[0], a[0] - b[1]], [a[1] / b[0], -a[1]]],
        )
    }

    fn samples(n: usize, seed: u64) -> Vec<[f64; 2]> {
        let mut rng = crate::Rng::new(seed);
        (0..n)
            .map(|_| [rng.uniform(-3.0, 3.0), rng.uniform(0.5, 3.0)])
            .collect()
    }

    #[test]
    fn every_length_gives_the_scalar_results() {
        for n in 0..20 {
            let (a, b) = (samples(n, 1), samples(n, 2));
            let want: Vec<_> = a.iter().zip(&b).map(|(a, b)| kernel(a, b)).collect();
            let mut out = vec![([0.0; 2], [[0.0; 2]; 2]); n];
            run(kernel_batch, (&a, &b), &mut out).unwrap();
            assert_eq!(out, want, "{n} samples");
            #[cfg(feature = "std")]
            assert_eq!(map(kernel_batch, (&a, &b)).unwrap(), want);
            #[cfg(feature = "parallel")]
            assert_eq!(par_map(kernel_batch, (&a, &b)).unwrap(), want);
        }
    }

    /// A kernel whose arguments and results move in blocks where the lane
    /// type can (`f64` with AVX, 4 and 8 lanes: vectors of 7, 5 and 9
    /// entries, a 6 × 7 matrix, a bare number, inside a tuple), and its
    /// scalar form.
    macro_rules! wide_kernels {
        ($t:ty, $batch:ident, $scalar:ident) => {
            #[allow(clippy::type_complexity)]
            fn $batch<const L: usize>(
                q: &[[$t; L]; 7],
                w: &[[$t; L]; 5],
            ) -> ([[$t; L]; 9], [[[$t; L]; 7]; 6], [$t; L]) {
                let mut v = [[0.0; L]; 9];
                let mut m = [[[0.0; L]; 7]; 6];
                let mut total = [0.0; L];
                for k in 0..L {
                    let (qk, wk) = (q.map(|x| x[k]), w.map(|x| x[k]));
                    let (a, b, c) = $scalar(&qk, &wk);
                    for i in 0..9 {
                        v[i][k] = a[i];
                    }
                    for (r, row) in b.iter().enumerate() {
                        for (j, x) in row.iter().enumerate() {
                            m[r][j][k] = *x;
                        }
                    }
                    total[k] = c;
                }
                (v, m, total)
            }

            #[allow(clippy::type_complexity)]
            fn $scalar(q: &[$t; 7], w: &[$t; 5]) -> ([$t; 9], [[$t; 7]; 6], $t) {
                let v = core::array::from_fn(|i| 2.0 * q[i % 7] + w[i % 5]);
                let m =
                    core::array::from_fn(|r| core::array::from_fn(|c| q[c] * w[r % 5] + r as $t));
                (v, m, q.iter().sum::<$t>() - w[4])
            }
        };
    }
    wide_kernels!(f64, wide_batch, wide);
    wide_kernels!(f32, wide_batch_f32, wide_f32);

    /// Whole chunks and a short last one, for 4 and 8 lanes of `f64` and
    /// `f32`: every sample's result is the scalar function's.
    #[test]
    fn block_moves_give_the_scalar_results() {
        fn check<const L: usize>() {
            let mut rng = crate::Rng::new(40 + L as u64);
            for n in [L, 3 * L + 1, 5 * L - 1] {
                let q: Vec<[f64; 7]> = (0..n)
                    .map(|_| core::array::from_fn(|_| rng.uniform(-3.0, 3.0)))
                    .collect();
                let w: Vec<[f64; 5]> = (0..n)
                    .map(|_| core::array::from_fn(|_| rng.uniform(-3.0, 3.0)))
                    .collect();
                let want: Vec<_> = q.iter().zip(&w).map(|(q, w)| wide(q, w)).collect();
                let mut out = vec![([0.0; 9], [[0.0; 7]; 6], 0.0); n];
                run(wide_batch::<L>, (&q, &w), &mut out).unwrap();
                assert_eq!(out, want, "{L} lanes, {n} samples");
                let q32: Vec<[f32; 7]> = q.iter().map(|s| s.map(|x| x as f32)).collect();
                let w32: Vec<[f32; 5]> = w.iter().map(|s| s.map(|x| x as f32)).collect();
                let want: Vec<_> = q32.iter().zip(&w32).map(|(q, w)| wide_f32(q, w)).collect();
                let mut out = vec![([0.0; 9], [[0.0; 7]; 6], 0.0); n];
                run(wide_batch_f32::<L>, (&q32, &w32), &mut out).unwrap();
                assert_eq!(out, want, "f32, {L} lanes, {n} samples");
            }
        }
        check::<4>();
        check::<8>();
        check::<3>();
    }

    #[cfg(feature = "parallel")]
    #[test]
    fn parallel_blocks_cover_every_sample() {
        let n = 3 * PAR_BLOCK + 5;
        let (a, b) = (samples(n, 3), samples(n, 4));
        let want: Vec<_> = a.iter().zip(&b).map(|(a, b)| kernel(a, b)).collect();
        let mut out = vec![([0.0; 2], [[0.0; 2]; 2]); n];
        par_run(kernel_batch, (&a[..], &b[..]), &mut out).unwrap();
        assert_eq!(out, want);
    }

    #[test]
    fn lengths_that_differ_are_an_error_and_nothing_is_written() {
        let (a, b) = (samples(5, 1), samples(4, 2));
        let mut out = vec![([7.0; 2], [[7.0; 2]; 2]); 5];
        let e = run(kernel_batch, (&a, &b), &mut out).unwrap_err();
        assert_eq!(
            e,
            LengthMismatch {
                expected: 5,
                found: 4
            }
        );
        assert!(e.to_string().contains("5 samples"));
        assert_eq!(out[0].0, [7.0; 2]);
        let mut short = vec![([0.0; 2], [[0.0; 2]; 2]); 4];
        assert!(run(kernel_batch, (&a, &a), &mut short).is_err());
        #[cfg(feature = "parallel")]
        assert!(par_run(kernel_batch, (&a, &b), &mut out).is_err());
        #[cfg(feature = "std")]
        assert!(map(kernel_batch, (&b, &a)).is_err());
    }

    /// A `scalar = generic` function instantiated with `Lanes`.
    #[test]
    fn generic_functions_over_lanes() {
        fn norm2<T: crate::Real>(q: &[T; 2]) -> [T; 2] {
            [q[0] * q[0] + q[1] * q[1], q[0] / q[1]]
        }
        let q = samples(11, 5);
        let want: Vec<[f64; 2]> = q.iter().map(norm2).collect();
        let mut out = vec![[0.0; 2]; 11];
        run(norm2::<Lanes<f64, 4>>, &q, &mut out).unwrap();
        assert_eq!(out, want);
        run(norm2::<Lanes<f64, 3>>, &q, &mut out).unwrap();
        assert_eq!(out, want);
    }

    #[test]
    fn one_argument_closures_and_scalar_results() {
        let q: Vec<[f32; 1]> = (0..9).map(|i| [i as f32]).collect();
        let sum = |q: &[[f32; 8]; 1]| -> [f32; 8] { (Lanes(q[0]) + 1.0).0 };
        let mut out = [0.0f32; 9];
        run(sum, &q, &mut out).unwrap();
        assert_eq!(out[8], 9.0);
        run(sum, q.as_slice(), &mut out).unwrap();
        run(sum, &[] as &[[f32; 1]], &mut []).unwrap();
        let lanes: [[f64; 2]; 1] = [[1.0, 2.0]];
        let mut one = [7.0];
        lanes.lane(1, &mut one);
        assert_eq!(one, [2.0]);
        lanes.lane(5, &mut one);
        assert_eq!(one, [0.0]);
    }
}
