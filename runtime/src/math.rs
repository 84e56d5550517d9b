//! Scalar math for generated code: an accurate, branch-light `sin_cos`.
//!
//! `f64::sin_cos` calls the platform's libm, which is accurate but costs
//! about 7 ns per call and does not inline; a 7-joint arm spends most of its
//! forward kinematics there. [`sin_cos`] is the fdlibm algorithm with the
//! branches taken out: Cody–Waite reduction by π/2 in three parts (exact for
//! `|x| < 2¹⁹·π/2 ≈ 8.2e5`), the fdlibm minimax kernels on `[−π/4, π/4]`, and
//! the quadrant chosen by selects and sign flips. Beyond `8.2e5` rad it falls
//! back to the platform's `sin` and `cos` (`f64::sin_cos`; `libm` without the
//! `std` feature, which may differ from the platform's in the last bit).
//! NaN and infinite inputs give NaN.
//!
//! [`sin_cos_2`] and [`sin_cos_4`] evaluate two or four angles in SIMD lanes
//! (SSE2; AVX2 where the build enables it), bit-identical to scalar calls:
//! the algorithm is written once over a lane type (`lanes`). Where the build
//! enables FMA (`-C target-cpu=native`) its multiply–adds are fused, as
//! [`mul_add`]'s: about 2 % of results then move by one ulp against a build
//! without FMA (still within 1 ulp of the correctly rounded value), and
//! every lane keeps the scalar call's bits. Fused, the Panda's `fk` ran 1.35x
//! faster on an AMD EPYC (Zen 3).
//!
//! [`mul_add`] and [`mul_add_f32`] are `a · b + c`, fused into one FMA
//! instruction where the build enables FMA and `a * b + c` otherwise: generated
//! code writes its multiply–adds through them.
//!
//! [`sqrt`] and [`sqrt_f32`] are the correctly rounded square roots
//! (`f64::sqrt` with `std`, `libm` without: the same bits), so that generated
//! code compiles in `#![no_std]` crates.
//!
//! ```
//! let (s, c) = kinodyn::math::sin_cos(0.5);
//! assert!((s - 0.5f64.sin()).abs() < 1e-16 && (c - 0.5f64.cos()).abs() < 1e-16);
//! ```

/// The four plain operations of a lane type of `lanes` or `single`: of a
/// one-number wrapper (`$wrap`, its float `$t`) by the operators, or of a
/// SIMD register's by the intrinsics named. Used inside an `impl Lane`, whose
/// safety comment covers the intrinsics.
macro_rules! lane_ops {
    ($wrap:ident, $t:ty) => {
        #[inline(always)]
        fn splat(v: $t) -> Self {
            $wrap(v)
        }
        #[inline(always)]
        fn add(self, b: Self) -> Self {
            $wrap(self.0 + b.0)
        }
        #[inline(always)]
        fn sub(self, b: Self) -> Self {
            $wrap(self.0 - b.0)
        }
        #[inline(always)]
        fn mul(self, b: Self) -> Self {
            $wrap(self.0 * b.0)
        }
    };
    ($wrap:ident, $t:ty, $splat:ident, $add:ident, $sub:ident, $mul:ident) => {
        #[inline(always)]
        fn splat(v: $t) -> Self {
            $wrap(unsafe { $splat(v) })
        }
        #[inline(always)]
        fn add(self, b: Self) -> Self {
            $wrap(unsafe { $add(self.0, b.0) })
        }
        #[inline(always)]
        fn sub(self, b: Self) -> Self {
            $wrap(unsafe { $sub(self.0, b.0) })
        }
        #[inline(always)]
        fn mul(self, b: Self) -> Self {
            $wrap(unsafe { $mul(self.0, b.0) })
        }
    };
}

mod lanes;
mod single;

pub use single::{sin_cos_f32, sin_cos_f32_4, sin_cos_f32_n};

const TWO_OVER_PI: f64 = core::f64::consts::FRAC_2_PI;
// π/2 split in 33-bit parts: k·PIO2_1 and k·PIO2_2 are exact for |k| < 2²⁰.
const PIO2_1: f64 = 1.570_796_326_734_125_6;
const PIO2_2: f64 = 6.077_100_506_303_966e-11;
const PIO2_3: f64 = 2.022_266_248_711_166_5e-21;
// 1.5·2⁵²: adding and subtracting it rounds to the nearest integer.
const ROUND: f64 = 6_755_399_441_055_744.0;
// fdlibm's minimax coefficients on [−π/4, π/4].
const S1: f64 = -0.166_666_666_666_666_32;
const S2: f64 = 0.008_333_333_333_322_49;
const S3: f64 = -0.000_198_412_698_298_579_5;
const S4: f64 = 2.755_731_370_707_006_8e-6;
const S5: f64 = -2.505_076_025_340_686_3e-8;
const S6: f64 = 1.589_690_995_211_55e-10;
const C1: f64 = 0.041_666_666_666_666_6;
const C2: f64 = -0.001_388_888_888_887_411;
const C3: f64 = 2.480_158_728_947_673e-5;
const C4: f64 = -2.755_731_435_139_066_3e-7;
const C5: f64 = 2.087_572_321_298_175e-9;
const C6: f64 = -1.135_964_755_778_819_5e-11;

/// Whether the `f64` kernels fuse their multiply–adds: where the build
/// enables FMA, as [`mul_add`] does (one rounding each; the bits then differ
/// from a build without FMA in the last place, and every function here still
/// gives the same bits as [`sin_cos`] per angle).
const FUSED: bool = cfg!(target_feature = "fma");

/// `(sin x, cos x)`, within 1 ulp of the correctly rounded values on the
/// reduced range (see the module documentation).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    sin_cos_with::<FUSED>(x)
}

/// [`sin_cos`] with the multiply–adds fused or not, whatever the build.
#[inline(always)]
fn sin_cos_with<const F: bool>(x: f64) -> (f64, f64) {
    if x.abs() > LIMIT {
        return fallback(x);
    }
    let (s, c) = lanes::sin_cos(lanes::Scalar::<F>(x));
    (s.0, c.0)
}

/// [`sin_cos`] with two roundings per multiply–add in every build: the
/// `f32` kernel's fallback, whose bits must not depend on the build flags.
#[inline]
fn sin_cos_unfused(x: f64) -> (f64, f64) {
    sin_cos_with::<false>(x)
}

/// `(sin a, cos a, sin b, cos b)`: two [`sin_cos`] evaluated together in one
/// pair of SIMD lanes (SSE2, part of every x86-64 CPU; with AVX2 enabled at
/// compile time, the four-lane kernel of [`sin_cos_4`] with each angle
/// twice, which inlines where the SSE2 one does not), bit-identical to two
/// scalar calls. Generated code uses it for a rest of two angles.
#[inline]
pub fn sin_cos_2(a: f64, b: f64) -> (f64, f64, f64, f64) {
    if a.abs() <= LIMIT && b.abs() <= LIMIT {
        #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
        {
            // SAFETY: AVX2 (and FMA where `FUSED`) is enabled for the whole
            // build (the `cfg` above).
            let (s, c) = unsafe { avx2::sin_cos_4::<FUSED>([a, b, a, b]) };
            return (s[0], c[0], s[1], c[1]);
        }
        #[cfg(all(target_arch = "x86_64", not(target_feature = "avx2")))]
        return sin_cos_2_sse2(a, b);
    }
    let ((sa, ca), (sb, cb)) = (sin_cos(a), sin_cos(b));
    (sa, ca, sb, cb)
}

/// [`sin_cos_2`] in one SSE2 register, for angles within the limit.
#[cfg(all(target_arch = "x86_64", any(test, not(target_feature = "avx2"))))]
#[inline]
fn sin_cos_2_sse2(a: f64, b: f64) -> (f64, f64, f64, f64) {
    use core::arch::x86_64::{_mm_set_pd, _mm_storeu_pd};
    let (mut s, mut c) = ([0.0; 2], [0.0; 2]);
    // SAFETY: SSE2 is part of the x86-64 baseline (FMA, where `FUSED`,
    // enabled for the build); two-element arrays hold one register each.
    unsafe {
        let (vs, vc) = lanes::sin_cos(lanes::Sse2::<FUSED>(_mm_set_pd(b, a)));
        _mm_storeu_pd(s.as_mut_ptr(), vs.0);
        _mm_storeu_pd(c.as_mut_ptr(), vc.0);
    }
    (s[0], c[0], s[1], c[1])
}

/// `[sin a, cos a, sin b, cos b, sin c, cos c, sin d, cos d]`: four
/// [`sin_cos`] evaluated together, bit-identical to four scalar calls. With
/// AVX2 enabled at compile time (`-C target-cpu=native` on any x86-64 CPU
/// since 2013) the four angles share one set of 256-bit lanes; otherwise this
/// is two [`sin_cos_2`]. Generated code takes its joint angles four at a time
/// this way.
#[inline]
pub fn sin_cos_4(a: f64, b: f64, c: f64, d: f64) -> [f64; 8] {
    let (s, c) = sin_cos_quad([a, b, c, d]);
    [s[0], c[0], s[1], c[1], s[2], c[2], s[3], c[3]]
}

/// `(sin, cos)` of four angles as two arrays (the lane layout of
/// [`crate::batch::Lanes`]): [`sin_cos_4`] without the interleaving.
#[inline]
pub(crate) fn sin_cos_quad(x: [f64; 4]) -> ([f64; 4], [f64; 4]) {
    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    {
        if x.iter().all(|a| a.abs() <= LIMIT) {
            // SAFETY: AVX2 (and FMA where `FUSED`) is enabled for the whole
            // build (the `cfg` above); `x` holds exactly one register.
            return unsafe { avx2::sin_cos_4::<FUSED>(x) };
        }
    }
    let (s0, c0, s1, c1) = sin_cos_2(x[0], x[1]);
    let (s2, c2, s3, c3) = sin_cos_2(x[2], x[3]);
    ([s0, s1, s2, s3], [c0, c1, c2, c3])
}

/// Beyond this the three-part reduction loses accuracy; [`fallback`] takes over.
const LIMIT: f64 = 8.2e5;

/// `(sin x, cos x)` by the platform's libm: for `|x| > LIMIT` and non-finite `x`.
#[inline]
fn fallback(x: f64) -> (f64, f64) {
    #[cfg(feature = "std")]
    {
        x.sin_cos()
    }
    #[cfg(not(feature = "std"))]
    {
        (libm::sin(x), libm::cos(x))
    }
}

/// `√x`, correctly rounded (IEEE 754): `f64::sqrt` with the `std` feature,
/// `libm::sqrt` without — the same bits. Negative `x` gives NaN.
///
/// ```
/// assert_eq!(kinodyn::math::sqrt(2.0), 2f64.sqrt());
/// ```
#[inline]
pub fn sqrt(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sqrt(x)
    }
}

/// `a · b + c` for generated code: one fused multiply–add (a single
/// rounding) where the build enables FMA (`-C target-cpu=native` on any x86-64
/// CPU since 2013, or `-C target-feature=+fma`), otherwise `a * b + c`
/// exactly as written (two roundings: the bits of the expression without the
/// call).
///
/// Without hardware FMA, `f64::mul_add` is a library call that computes the
/// fused result in software (tens of nanoseconds), which is why generated code
/// calls this instead. Results therefore differ between a build with FMA and
/// one without, in the last bits of an operation (within the generated code's
/// tolerance against the reference); each build is deterministic.
///
/// ```
/// let x = kinodyn::math::mul_add(2.0, 3.0, 1.0);
/// assert_eq!(x, 7.0);
/// ```
#[inline(always)]
pub fn mul_add(a: f64, b: f64, c: f64) -> f64 {
    #[cfg(all(target_feature = "fma", feature = "std"))]
    {
        a.mul_add(b, c)
    }
    #[cfg(all(target_feature = "fma", not(feature = "std"), target_arch = "x86_64"))]
    {
        use core::arch::x86_64::{_mm_cvtsd_f64, _mm_fmadd_sd, _mm_set_sd};
        // SAFETY: FMA (and with it SSE2) is enabled for the whole build (the
        // `cfg` above); the intrinsics compute on registers only.
        unsafe { _mm_cvtsd_f64(_mm_fmadd_sd(_mm_set_sd(a), _mm_set_sd(b), _mm_set_sd(c))) }
    }
    #[cfg(all(
        target_feature = "fma",
        not(feature = "std"),
        not(target_arch = "x86_64")
    ))]
    {
        libm::fma(a, b, c)
    }
    #[cfg(not(target_feature = "fma"))]
    {
        a * b + c
    }
}

/// [`mul_add`] in `f32`: fused where the build enables FMA, else `a * b + c`.
///
/// ```
/// assert_eq!(kinodyn::math::mul_add_f32(2.0, 3.0, 1.0), 7.0);
/// ```
#[inline(always)]
pub fn mul_add_f32(a: f32, b: f32, c: f32) -> f32 {
    #[cfg(all(target_feature = "fma", feature = "std"))]
    {
        a.mul_add(b, c)
    }
    #[cfg(all(target_feature = "fma", not(feature = "std"), target_arch = "x86_64"))]
    {
        use core::arch::x86_64::{_mm_cvtss_f32, _mm_fmadd_ss, _mm_set_ss};
        // SAFETY: as in `mul_add`.
        unsafe { _mm_cvtss_f32(_mm_fmadd_ss(_mm_set_ss(a), _mm_set_ss(b), _mm_set_ss(c))) }
    }
    #[cfg(all(
        target_feature = "fma",
        not(feature = "std"),
        not(target_arch = "x86_64")
    ))]
    {
        libm::fmaf(a, b, c)
    }
    #[cfg(not(target_feature = "fma"))]
    {
        a * b + c
    }
}

/// `√x` in `f32`, correctly rounded: `f32::sqrt` with the `std` feature,
/// `libm::sqrtf` without — the same bits. Negative `x` gives NaN.
///
/// ```
/// assert_eq!(kinodyn::math::sqrt_f32(2.0), 2f32.sqrt());
/// ```
#[inline]
pub fn sqrt_f32(x: f32) -> f32 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sqrtf(x)
    }
}

#[cfg(all(target_arch = "x86_64", any(test, target_feature = "avx2")))]
mod avx2 {
    use core::arch::x86_64::{_mm256_loadu_pd, _mm256_storeu_pd};

    /// [`super::lanes::sin_cos`] on four angles within the limit in one AVX
    /// register, fused as `F`.
    ///
    /// # Safety
    ///
    /// AVX2 must be available, and FMA too where `F`: the build's features
    /// (with `F` the build's FMA), or the caller's (`fused_4`, tested).
    #[inline(always)]
    pub(super) unsafe fn sin_cos_4<const F: bool>(x: [f64; 4]) -> ([f64; 4], [f64; 4]) {
        let (mut s, mut c) = ([0.0; 4], [0.0; 4]);
        // SAFETY: by the caller; four-element arrays hold one register each.
        unsafe {
            let (vs, vc) =
                super::lanes::sin_cos(super::lanes::Avx::<F>(_mm256_loadu_pd(x.as_ptr())));
            _mm256_storeu_pd(s.as_mut_ptr(), vs.0);
            _mm256_storeu_pd(c.as_mut_ptr(), vc.0);
        }
        (s, c)
    }

    /// The four lanes, unfused, on a CPU with AVX2 whatever the build (for
    /// the tests).
    ///
    /// # Safety
    ///
    /// AVX2 must be available.
    #[cfg(test)]
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn unfused_4(x: [f64; 4]) -> ([f64; 4], [f64; 4]) {
        // SAFETY: AVX2 is enabled for this function.
        unsafe { sin_cos_4::<false>(x) }
    }

    /// The four lanes, fused, on a CPU with AVX2 and FMA whatever the build
    /// (for the tests).
    ///
    /// # Safety
    ///
    /// AVX2 and FMA must be available.
    #[cfg(test)]
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn fused_4(x: [f64; 4]) -> ([f64; 4], [f64; 4]) {
        // SAFETY: both features are enabled for this function.
        unsafe { sin_cos_4::<true>(x) }
    }
}

#[cfg(test)]
mod tests {
    use super::sin_cos;

    /// `mul_add` is the fused operation exactly where the build enables FMA
    /// and the two-rounding expression elsewhere; `0.1 · 10 − 1` tells them
    /// apart (5.55e-17 fused, 0 rounded twice).
    #[test]
    fn mul_add_is_fused_exactly_with_fma() {
        let (fused, fused_f32) = (
            super::mul_add(0.1, 10.0, -1.0),
            super::mul_add_f32(0.1, 10.0, -1.0),
        );
        if cfg!(target_feature = "fma") {
            assert_eq!(fused, 5.551115123125783e-17);
            assert_eq!(fused_f32.to_bits(), 0.1f32.mul_add(10.0, -1.0).to_bits());
            assert_ne!(fused_f32, 0.0);
        } else {
            assert_eq!(fused, 0.0);
            assert_eq!(fused_f32.to_bits(), (0.1f32 * 10.0 - 1.0).to_bits());
        }
        let mut rng = crate::Rng::new(5);
        for _ in 0..1000 {
            let [a, b, c] = [(); 3].map(|_| rng.uniform(-10.0, 10.0));
            let want = if cfg!(target_feature = "fma") {
                a.mul_add(b, c)
            } else {
                a * b + c
            };
            assert_eq!(super::mul_add(a, b, c).to_bits(), want.to_bits());
        }
    }

    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        let key = |x: f64| {
            let i = x.to_bits() as i64;
            if i < 0 { i64::MIN - i } else { i }
        };
        key(a).abs_diff(key(b))
    }

    #[test]
    fn agrees_with_libm_within_one_ulp_on_joint_ranges() {
        let mut rng = crate::Rng::new(11);
        let mut worst = 0;
        for _ in 0..200_000 {
            let x = rng.uniform(-10.0, 10.0);
            let (s, c) = sin_cos(x);
            worst = worst.max(ulps(s, x.sin())).max(ulps(c, x.cos()));
        }
        assert!(worst <= 1, "worst difference {worst} ulp");
    }

    #[test]
    fn accurate_for_large_arguments() {
        let mut rng = crate::Rng::new(12);
        for _ in 0..100_000 {
            let x = rng.uniform(-1e4, 1e4);
            let (s, c) = sin_cos(x);
            assert!(
                (s - x.sin()).abs() <= 2.3e-16 && (c - x.cos()).abs() <= 2.3e-16,
                "{x}"
            );
        }
        for x in [1e6, -3e7, 1e300] {
            assert_eq!(sin_cos(x), x.sin_cos());
        }
    }

    #[test]
    fn pairs_are_bit_identical_to_single_calls() {
        let mut rng = crate::Rng::new(13);
        let specials = [
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            1e6,
            -8.2e5,
            8.2e5,
            1e-300,
        ];
        for k in 0..100_000 {
            let (a, b) = if k < specials.len() * specials.len() {
                (specials[k % specials.len()], specials[k / specials.len()])
            } else {
                (rng.uniform(-20.0, 20.0), rng.uniform(-1e4, 1e4))
            };
            let ((ea, fa), (eb, fb)) = (sin_cos(a), sin_cos(b));
            let mut pairs = vec![super::sin_cos_2(a, b)];
            #[cfg(target_arch = "x86_64")]
            if a.abs() <= super::LIMIT && b.abs() <= super::LIMIT {
                // The SSE2 lanes, whichever path `sin_cos_2` took.
                pairs.push(super::sin_cos_2_sse2(a, b));
            }
            for (sa, ca, sb, cb) in pairs {
                for (x, y) in [(sa, ea), (ca, fa), (sb, eb), (cb, fb)] {
                    assert!(
                        x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()),
                        "{a} {b}"
                    );
                }
            }
        }
    }

    /// Four random or special angles per sample (a component of each
    /// sample of the first 4096 from the specials, by its bits).
    fn quads(seed: u64, n: usize) -> impl Iterator<Item = [f64; 4]> {
        let specials = [
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            1e6,
            -8.2e5,
            8.2e5,
            1e-300,
        ];
        let mut rng = crate::Rng::new(seed);
        (0..n).map(move |k| {
            if k < 4096 {
                [0, 1, 2, 3].map(|j| specials[(k >> (3 * j)) % specials.len()])
            } else {
                [0, 1, 2, 3].map(|j| {
                    let range = if j % 2 == 0 { 20.0 } else { 1e4 };
                    rng.uniform(-range, range)
                })
            }
        })
    }

    /// `(s, c)` of each angle of `x` has the bits of `single` (or both NaN).
    fn same_bits(x: [f64; 4], (s, c): ([f64; 4], [f64; 4]), single: fn(f64) -> (f64, f64)) {
        for (i, &a) in x.iter().enumerate() {
            let (es, ec) = single(a);
            for (g, e) in [(s[i], es), (c[i], ec)] {
                assert!(
                    g.to_bits() == e.to_bits() || (g.is_nan() && e.is_nan()),
                    "{x:?}"
                );
            }
        }
    }

    #[test]
    fn fours_are_bit_identical_to_single_calls() {
        for x in quads(14, 100_000) {
            let v = super::sin_cos_4(x[0], x[1], x[2], x[3]);
            let split = ([0, 2, 4, 6].map(|i| v[i]), [1, 3, 5, 7].map(|i| v[i]));
            same_bits(x, split, sin_cos);
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2")
                && x.iter().all(|a| a.abs() <= super::LIMIT)
            {
                // SAFETY: AVX2 is present (checked just above).
                let lanes = unsafe { super::avx2::unfused_4(x) };
                same_bits(x, lanes, super::sin_cos_with::<false>);
            }
        }
    }

    /// The fused kernels (a build with FMA): lanes with the bits of the
    /// scalar function, which keeps within 1 ulp of libm. Run on any CPU:
    /// the scalar path fuses by `f64::mul_add`, the lanes where the CPU
    /// has AVX2 and FMA.
    #[test]
    fn fused_kernels_are_one_ulp_and_the_same_in_lanes() {
        let fused = super::sin_cos_with::<true>;
        let mut rng = crate::Rng::new(17);
        let (mut worst, mut changed) = (0, 0);
        for _ in 0..200_000 {
            let x = rng.uniform(-10.0, 10.0);
            let (s, c) = fused(x);
            worst = worst.max(ulps(s, x.sin())).max(ulps(c, x.cos()));
            changed += usize::from((s, c) != super::sin_cos_with::<false>(x));
        }
        assert!(worst <= 1, "worst difference {worst} ulp");
        // Fusing is real: the last bit moves on about 2 % of the angles.
        assert!(changed > 1000, "{changed} of 200000 changed by fusing");
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            for x in quads(18, 50_000).filter(|x| x.iter().all(|a| a.abs() <= super::LIMIT)) {
                // SAFETY: AVX2 and FMA are present (checked just above).
                same_bits(x, unsafe { super::avx2::fused_4(x) }, fused);
            }
        }
    }

    /// With `std` this is `f64::sin_cos` itself; without, `libm` against
    /// the platform's (the test harness links `std`).
    #[test]
    fn fallback_within_one_ulp_of_the_platform() {
        let mut rng = crate::Rng::new(15);
        let mut worst = 0;
        for k in 0..20_000 {
            let x = if k % 2 == 0 {
                rng.uniform(8.2e5, 1e9)
            } else {
                -(10f64).powf(rng.uniform(6.0, 300.0))
            };
            let (s, c) = sin_cos(x);
            worst = worst.max(ulps(s, x.sin())).max(ulps(c, x.cos()));
        }
        assert!(worst <= 1, "worst difference {worst} ulp");
    }

    /// Correctly rounded either way: the same bits as the hardware's.
    #[test]
    fn square_roots_are_exact() {
        let mut rng = crate::Rng::new(16);
        for k in 0..100_000 {
            let x = match k {
                0 => 0.0,
                1 => -0.0,
                2 => f64::INFINITY,
                3 => f64::MIN_POSITIVE / 3.0,
                _ => (10f64).powf(rng.uniform(-300.0, 300.0)),
            };
            assert_eq!(super::sqrt(x).to_bits(), x.sqrt().to_bits(), "{x}");
            let y = x as f32;
            assert_eq!(super::sqrt_f32(y).to_bits(), y.sqrt().to_bits(), "{y}");
        }
        assert!(super::sqrt(-1.0).is_nan() && super::sqrt_f32(-1.0).is_nan());
        assert!(super::sqrt(f64::NAN).is_nan() && super::sqrt_f32(f32::NAN).is_nan());
    }

    #[test]
    fn special_values() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        let (s, c) = sin_cos(f64::INFINITY);
        assert!(s.is_nan() && c.is_nan());
        let (s, c) = sin_cos(std::f64::consts::FRAC_PI_2);
        assert!((s - 1.0).abs() < 1e-16 && c.abs() < 1e-16);
    }
}
