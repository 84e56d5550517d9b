//! `sin_cos` in `f32`: the same scheme as the `f64` kernel, in single
//! precision throughout (a Cortex-M4F/M7 has an `f32` FPU only).
//!
//! Cody–Waite reduction by π/2 in three parts (`k·P1` exact for the `k` of
//! `|x| ≤ 8192`), Cephes' minimax polynomials for `sinf`/`cosf` on
//! `[−π/4, π/4]`, the quadrant chosen by selects and sign flips. Only `+`,
//! `−` and `×` on `f32` (Rust never contracts them into FMA), so the bits
//! do not depend on the build flags; a test pins the bits of four values.
//! Beyond 8192 rad
//! it evaluates the `f64` kernel and rounds. NaN and infinite inputs give
//! NaN.

const TWO_OVER_PI: f32 = core::f32::consts::FRAC_2_PI;
// π/2 = P1 + P2 + P3 (Cephes' DP1..3 doubled): P1 has 8 significant bits.
const P1: f32 = 1.570_312_5;
const P2: f32 = 4.837_513e-4;
const P3: f32 = 7.549_79e-8;
// 1.5·2²³: adding and subtracting it rounds to the nearest integer.
const ROUND: f32 = 12_582_912.0;
const LIMIT: f32 = 8192.0;
// Cephes sinf / cosf coefficients on [−π/4, π/4].
const S1: f32 = -1.666_665_5e-1;
const S2: f32 = 8.332_161e-3;
const S3: f32 = -1.951_529_6e-4;
const C1: f32 = 4.166_664_6e-2;
const C2: f32 = -1.388_731_6e-3;
const C3: f32 = 2.443_315_7e-5;

/// `(sin x, cos x)` in `f32`, within 2 ulps of the correctly rounded values
/// on joint ranges (pinned by the tests).
///
/// ```
/// let (s, c) = kinodyn::math::sin_cos_f32(0.5);
/// assert!((s - 0.5f32.sin()).abs() < 1e-7 && (c - 0.5f32.cos()).abs() < 1e-7);
/// ```
#[inline]
pub fn sin_cos_f32(x: f32) -> (f32, f32) {
    if x.is_nan() || x.abs() > LIMIT {
        if x.is_finite() {
            let (s, c) = super::sin_cos_unfused(f64::from(x));
            return (s as f32, c as f32);
        }
        return (f32::NAN, f32::NAN);
    }
    let (s, c) = kernel(Scalar(x));
    (s.0, c.0)
}

/// `[sin a, cos a, sin b, cos b, sin c, cos c, sin d, cos d]`: four
/// [`sin_cos_f32`] in one set of SSE2 lanes on x86-64 (bit-identical to
/// the call per angle: the same operations in the same order), else one
/// call per angle. An angle beyond 8192 rad, or NaN, sends all four through
/// [`sin_cos_f32`].
///
/// ```
/// let v = kinodyn::math::sin_cos_f32_4(0.5, -1.3, 2.9, 0.0);
/// assert_eq!((v[2], v[3]), kinodyn::math::sin_cos_f32(-1.3));
/// ```
#[inline]
pub fn sin_cos_f32_4(a: f32, b: f32, c: f32, d: f32) -> [f32; 8] {
    #[cfg(target_arch = "x86_64")]
    {
        if a.abs() <= LIMIT && b.abs() <= LIMIT && c.abs() <= LIMIT && d.abs() <= LIMIT {
            use core::arch::x86_64::{_mm_set_ps, _mm_storeu_ps, _mm_unpackhi_ps, _mm_unpacklo_ps};
            let mut out = [0.0; 8];
            // SAFETY: SSE2 is part of the x86-64 baseline; eight elements
            // hold exactly two __m128 (sine and cosine interleaved).
            unsafe {
                let (s, c) = kernel(Sse(_mm_set_ps(d, c, b, a)));
                _mm_storeu_ps(out.as_mut_ptr(), _mm_unpacklo_ps(s.0, c.0));
                _mm_storeu_ps(out.as_mut_ptr().add(4), _mm_unpackhi_ps(s.0, c.0));
            }
            return out;
        }
    }
    let [(sa, ca), (sb, cb), (sc, cc), (sd, cd)] = [a, b, c, d].map(sin_cos_f32);
    [sa, ca, sb, cb, sc, cc, sd, cd]
}

/// `(sines, cosines)` of `N` angles, each the bits of [`sin_cos_f32`]: runs
/// of five to eight in one AVX register where the build enables AVX2, then
/// groups of four (a rest of two or three in padded lanes, of one by
/// itself) in SSE2 lanes on x86-64, and one call per angle on other targets
/// (a microcontroller computes no padding lane). An angle beyond 8192 rad,
/// or NaN, sends its group through [`sin_cos_f32`]. Generated `f32` code
/// takes its groups of two to eight angles this way, and
/// [`crate::batch::Lanes`] its lanes.
///
/// ```
/// let (s, c) = kinodyn::math::sin_cos_f32_n([0.5, -1.3, 2.9, 0.0, 1.0]);
/// assert_eq!((s[1], c[1]), kinodyn::math::sin_cos_f32(-1.3));
/// assert_eq!((s[4], c[4]), kinodyn::math::sin_cos_f32(1.0));
/// ```
#[inline]
pub fn sin_cos_f32_n<const N: usize>(x: [f32; N]) -> ([f32; N], [f32; N]) {
    let (mut s, mut c) = ([0.0; N], [0.0; N]);
    #[cfg(target_arch = "x86_64")]
    {
        let mut k = 0;
        #[cfg(target_feature = "avx2")]
        while N - k > 4 {
            let run = (N - k).min(8);
            let lane = |j: usize| if j < run { x[k + j] } else { 0.0 };
            let (rs, rc) = sin_cos_f32_8_split(core::array::from_fn(lane));
            for j in 0..run {
                (s[k + j], c[k + j]) = (rs[j], rc[j]);
            }
            k += run;
        }
        while k < N {
            let run = (N - k).min(4);
            if run == 1 {
                (s[k], c[k]) = sin_cos_f32(x[k]);
                break;
            }
            let lane = |j: usize| if j < run { x[k + j] } else { 0.0 };
            let v = sin_cos_f32_4(lane(0), lane(1), lane(2), lane(3));
            for j in 0..run {
                (s[k + j], c[k + j]) = (v[2 * j], v[2 * j + 1]);
            }
            k += run;
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    for ((s, c), &x) in s.iter_mut().zip(c.iter_mut()).zip(&x) {
        (*s, *c) = sin_cos_f32(x);
    }
    (s, c)
}

/// `(sin, cos)` of eight angles as two arrays, each lane the bits of
/// [`sin_cos_f32`]: one AVX register where the build enables AVX2 and every
/// angle is within the limit, else two [`sin_cos_f32_4`]. Built for
/// [`sin_cos_f32_n`] where the build has AVX2, and for the tests.
#[cfg(any(test, all(target_arch = "x86_64", target_feature = "avx2")))]
#[inline]
fn sin_cos_f32_8_split(x: [f32; 8]) -> ([f32; 8], [f32; 8]) {
    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    {
        if x.iter().all(|a| a.abs() <= LIMIT) {
            // SAFETY: AVX2 is enabled for the whole build (the `cfg` above).
            return unsafe { x86::sin_cos_f32_8(x) };
        }
    }
    let (mut s, mut c) = ([0.0; 8], [0.0; 8]);
    for h in 0..2 {
        let v = sin_cos_f32_4(x[4 * h], x[4 * h + 1], x[4 * h + 2], x[4 * h + 3]);
        for k in 0..4 {
            (s[4 * h + k], c[4 * h + k]) = (v[2 * k], v[2 * k + 1]);
        }
    }
    (s, c)
}

/// One `f32` or a SIMD register of them: what the algorithm uses. Only
/// `+`, `−` and `×`, never fused.
trait Lane: Copy {
    /// `v` in every lane.
    fn splat(v: f32) -> Self;
    fn add(self, b: Self) -> Self;
    fn sub(self, b: Self) -> Self;
    fn mul(self, b: Self) -> Self;
    /// `(sin x, cos x)` from `sin r`, `cos r` and `shifted`, whose low bits
    /// hold the quadrant: swapped where odd, signs flipped by bit 1 of `q`
    /// and of `q + 1`.
    fn quadrant(shifted: Self, sin: Self, cos: Self) -> (Self, Self);
}

/// The reduction and Cephes' kernels lane by lane, for angles within the
/// limit: the one place the algorithm is written.
#[inline(always)]
fn kernel<V: Lane>(x: V) -> (V, V) {
    let k_ = V::splat;
    let shifted = x.mul(k_(TWO_OVER_PI)).add(k_(ROUND));
    let k = shifted.sub(k_(ROUND));
    let r = x.sub(k.mul(k_(P1))).sub(k.mul(k_(P2))).sub(k.mul(k_(P3)));
    let z = r.mul(r);
    // a + z·(b + z·c).
    let poly = |a: f32, b: f32, c: f32| k_(a).add(z.mul(k_(b).add(z.mul(k_(c)))));
    let sin = r.add(z.mul(r).mul(poly(S1, S2, S3)));
    let cos = k_(1.0)
        .sub(k_(0.5).mul(z))
        .add(z.mul(z).mul(poly(C1, C2, C3)));
    V::quadrant(shifted, sin, cos)
}

/// One `f32`.
#[derive(Clone, Copy)]
struct Scalar(f32);

impl Lane for Scalar {
    lane_ops!(Scalar, f32);
    #[inline(always)]
    fn quadrant(shifted: Self, sin: Self, cos: Self) -> (Self, Self) {
        let q = shifted.0.to_bits();
        let (a, b) = if q & 1 == 0 { (sin, cos) } else { (cos, sin) };
        let sin = f32::from_bits(a.0.to_bits() ^ ((q & 2) << 30));
        let cos = f32::from_bits(b.0.to_bits() ^ ((q.wrapping_add(1) & 2) << 30));
        (Scalar(sin), Scalar(cos))
    }
}

#[cfg(target_arch = "x86_64")]
use x86::*;

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Lane;
    use core::arch::x86_64::*;

    /// Four `f32` in an SSE2 register.
    #[derive(Clone, Copy)]
    pub(super) struct Sse(pub(super) __m128);

    // SAFETY (every method): SSE2 is part of the x86-64 baseline; the
    // intrinsics compute on registers only.
    impl Lane for Sse {
        lane_ops!(Sse, f32, _mm_set1_ps, _mm_add_ps, _mm_sub_ps, _mm_mul_ps);
        #[inline(always)]
        fn quadrant(shifted: Self, sin: Self, cos: Self) -> (Self, Self) {
            unsafe {
                let q = _mm_castps_si128(shifted.0);
                let one = _mm_set1_epi32(1);
                // All ones where odd (SSE2 has no blend).
                let odd =
                    _mm_castsi128_ps(_mm_sub_epi32(_mm_setzero_si128(), _mm_and_si128(q, one)));
                let s = _mm_or_ps(_mm_andnot_ps(odd, sin.0), _mm_and_ps(odd, cos.0));
                let c = _mm_or_ps(_mm_andnot_ps(odd, cos.0), _mm_and_ps(odd, sin.0));
                let two = _mm_set1_epi32(2);
                let sign = |q| _mm_castsi128_ps(_mm_slli_epi32(_mm_and_si128(q, two), 30));
                let (s_sign, c_sign) = (sign(q), sign(_mm_add_epi32(q, one)));
                (Sse(_mm_xor_ps(s, s_sign)), Sse(_mm_xor_ps(c, c_sign)))
            }
        }
    }

    /// Eight `f32` in an AVX register; built only where AVX2 is enabled.
    #[derive(Clone, Copy)]
    #[cfg(any(test, target_feature = "avx2"))]
    pub(super) struct Avx(pub(super) __m256);

    // SAFETY (every method): an `Avx` exists only where AVX2 is enabled
    // (the type's contract); the intrinsics compute on registers only.
    #[cfg(any(test, target_feature = "avx2"))]
    impl Lane for Avx {
        lane_ops!(
            Avx,
            f32,
            _mm256_set1_ps,
            _mm256_add_ps,
            _mm256_sub_ps,
            _mm256_mul_ps
        );
        #[inline(always)]
        fn quadrant(shifted: Self, sin: Self, cos: Self) -> (Self, Self) {
            unsafe {
                let q = _mm256_castps_si256(shifted.0);
                // The blend reads the sign bit: bit 0 of q moved there.
                let odd = _mm256_castsi256_ps(_mm256_slli_epi32(q, 31));
                let s = _mm256_blendv_ps(sin.0, cos.0, odd);
                let c = _mm256_blendv_ps(cos.0, sin.0, odd);
                let two = _mm256_set1_epi32(2);
                let sign = |q| _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_and_si256(q, two), 30));
                let (s_sign, c_sign) = (sign(q), sign(_mm256_add_epi32(q, _mm256_set1_epi32(1))));
                (Avx(_mm256_xor_ps(s, s_sign)), Avx(_mm256_xor_ps(c, c_sign)))
            }
        }
    }

    /// The kernel on eight angles within the limit in one AVX register.
    ///
    /// # Safety
    ///
    /// AVX2 must be available (the build's, or the caller's
    /// `#[target_feature]` in the tests).
    #[cfg(any(test, target_feature = "avx2"))]
    #[inline(always)]
    pub(super) unsafe fn sin_cos_f32_8(x: [f32; 8]) -> ([f32; 8], [f32; 8]) {
        let (mut s, mut c) = ([0.0; 8], [0.0; 8]);
        // SAFETY: by the caller; eight-element arrays hold one register each.
        unsafe {
            let (vs, vc) = super::kernel(Avx(_mm256_loadu_ps(x.as_ptr())));
            _mm256_storeu_ps(s.as_mut_ptr(), vs.0);
            _mm256_storeu_ps(c.as_mut_ptr(), vc.0);
        }
        (s, c)
    }

    /// [`sin_cos_f32_8`] on a CPU with AVX2 whatever the build (tests).
    ///
    /// # Safety
    ///
    /// AVX2 must be available.
    #[cfg(test)]
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn sin_cos_f32_8_avx2(x: [f32; 8]) -> ([f32; 8], [f32; 8]) {
        // SAFETY: AVX2 is enabled for this function.
        unsafe { sin_cos_f32_8(x) }
    }
}

#[cfg(test)]
mod tests {
    use super::{sin_cos_f32, sin_cos_f32_4};

    /// Distance in `f32` ulps of `a` from the `f64` value `b` rounded.
    fn ulps(a: f32, b: f64) -> u32 {
        let b = b as f32;
        if a == b {
            return 0;
        }
        let key = |x: f32| {
            let i = x.to_bits() as i32;
            if i < 0 { i32::MIN - i } else { i }
        };
        key(a).abs_diff(key(b))
    }

    #[test]
    fn within_two_ulps_on_joint_ranges() {
        let mut rng = crate::Rng::new(12);
        let mut worst = 0;
        for _ in 0..400_000 {
            let x = rng.uniform(-20.0, 20.0) as f32;
            let (s, c) = sin_cos_f32(x);
            let (ws, wc) = f64::from(x).sin_cos();
            // Near a zero of sin or cos the ulp is tiny: measure those
            // against an absolute bound instead.
            if ws.abs() > 1e-3 {
                worst = worst.max(ulps(s, ws));
            } else {
                assert!((f64::from(s) - ws).abs() < 1e-9, "sin {x}");
            }
            if wc.abs() > 1e-3 {
                worst = worst.max(ulps(c, wc));
            } else {
                assert!((f64::from(c) - wc).abs() < 1e-9, "cos {x}");
            }
        }
        assert!(worst <= 2, "worst {worst} ulps");
    }

    #[test]
    fn large_and_special_arguments() {
        for x in [8191.0f32, 8193.0, 1e5, -3e7] {
            let (s, c) = sin_cos_f32(x);
            let (ws, wc) = f64::from(x).sin_cos();
            assert!(
                (f64::from(s) - ws).abs() < 1e-6 && (f64::from(c) - wc).abs() < 1e-6,
                "{x}"
            );
        }
        assert_eq!(sin_cos_f32(0.0), (0.0, 1.0));
        for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            let (s, c) = sin_cos_f32(x);
            assert!(s.is_nan() && c.is_nan());
        }
    }

    /// 40,000 random angles, then the limit, the values that fall back
    /// (NaN, beyond the limit), signed zeros and the octant boundaries.
    fn angles(seed: u64) -> Vec<f32> {
        let mut rng = crate::Rng::new(seed);
        let mut xs: Vec<f32> = (0..40_000)
            .map(|_| rng.uniform(-30.0, 30.0) as f32)
            .collect();
        xs.extend([
            0.0,
            -0.0,
            8192.0,
            -8192.0,
            8192.5,
            f32::NAN,
            f32::INFINITY,
            1e-30,
        ]);
        xs.extend((0..64).map(|k| k as f32 * core::f32::consts::FRAC_PI_4));
        xs
    }

    /// Four lanes give the bits of four calls, across quadrants, signs, the
    /// limit and the values that fall back (NaN, beyond the limit).
    #[test]
    fn four_lanes_are_four_calls() {
        let xs = angles(31);
        for w in xs.chunks_exact(4) {
            let v = sin_cos_f32_4(w[0], w[1], w[2], w[3]);
            for (j, &x) in w.iter().enumerate() {
                let (s, c) = sin_cos_f32(x);
                assert_eq!(
                    (v[2 * j].to_bits(), v[2 * j + 1].to_bits()),
                    (s.to_bits(), c.to_bits()),
                    "{x}"
                );
            }
        }
    }

    /// Eight lanes give the bits of eight calls (the AVX2 kernel where the
    /// CPU has it, whatever the build, and the public path).
    #[test]
    fn eight_lanes_are_eight_calls() {
        let xs = angles(32);
        for w in xs.chunks_exact(8) {
            let x: [f32; 8] = core::array::from_fn(|j| w[j]);
            let mut got = vec![super::sin_cos_f32_8_split(x), super::sin_cos_f32_n(x)];
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2")
                && x.iter().all(|a| a.abs() <= super::LIMIT)
            {
                // SAFETY: AVX2 is present (checked just above).
                got.push(unsafe { super::x86::sin_cos_f32_8_avx2(x) });
            }
            for (s, c) in got {
                assert_per_angle(&x, &s, &c);
            }
        }
    }

    /// `s`, `c` hold the bits of one `sin_cos_f32` per angle of `x`.
    fn assert_per_angle(x: &[f32], s: &[f32], c: &[f32]) {
        for (j, &a) in x.iter().enumerate() {
            let (es, ec) = sin_cos_f32(a);
            assert_eq!(
                (s[j].to_bits(), c[j].to_bits()),
                (es.to_bits(), ec.to_bits()),
                "{} angles: {a}",
                x.len()
            );
        }
    }

    /// Any number of angles gives the bits of one call per angle (every
    /// split into lanes: a rest of one, two or three, more than eight).
    #[test]
    fn any_number_of_angles_are_as_many_calls() {
        fn check<const N: usize>(xs: &[f32]) {
            for w in xs.chunks_exact(N) {
                let x: [f32; N] = core::array::from_fn(|j| w[j]);
                let (s, c) = super::sin_cos_f32_n(x);
                assert_per_angle(&x, &s, &c);
            }
        }
        let xs = angles(33);
        check::<1>(&xs);
        check::<2>(&xs);
        check::<3>(&xs);
        check::<5>(&xs);
        check::<6>(&xs);
        check::<7>(&xs);
        check::<11>(&xs);
    }

    /// The bits of a few values, pinned: any change of constants or order
    /// of operations (which would change results across versions) fails.
    #[test]
    fn bits_are_pinned() {
        let got: Vec<(u32, u32)> = [0.5f32, -1.3, 2.9, 100.25]
            .iter()
            .map(|&x| {
                let (s, c) = sin_cos_f32(x);
                (s.to_bits(), c.to_bits())
            })
            .collect();
        assert_eq!(got, PINNED);
    }

    const PINNED: [(u32, u32); 4] = [
        (0x3ef5_7744, 0x3f60_a940),
        (0xbf76_abc0, 0x3e88_f59d),
        (0x3e74_fdc0, 0xbf78_90b7),
        (0xbe8d_f805, 0x3f75_f63a),
    ];
}
