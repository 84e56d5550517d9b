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
    let shifted = x * TWO_OVER_PI + ROUND;
    let quadrant = shifted.to_bits();
    let k = shifted - ROUND;
    let r = ((x - k * P1) - k * P2) - k * P3;
    let z = r * r;
    let sin = r + (z * r) * (S1 + z * (S2 + z * S3));
    let cos = (1.0 - 0.5 * z) + (z * z) * (C1 + z * (C2 + z * C3));
    let (a, b) = if quadrant & 1 == 0 {
        (sin, cos)
    } else {
        (cos, sin)
    };
    let sin = f32::from_bits(a.to_bits() ^ ((quadrant & 2) << 30));
    let cos = f32::from_bits(b.to_bits() ^ ((quadrant.wrapping_add(1) & 2) << 30));
    (sin, cos)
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
            // SAFETY: SSE2 is part of the x86-64 baseline; the function only
            // computes on registers.
            return unsafe { sse2::sin_cos_f32_4(a, b, c, d) };
        }
    }
    let [(sa, ca), (sb, cb), (sc, cc), (sd, cd)] = [a, b, c, d].map(sin_cos_f32);
    [sa, ca, sb, cb, sc, cc, sd, cd]
}

#[cfg(target_arch = "x86_64")]
mod sse2 {
    use core::arch::x86_64::*;

    /// Lane-wise the exact arithmetic of [`super::sin_cos_f32`] (same
    /// constants, same order) on four angles within the limit.
    #[inline]
    #[target_feature(enable = "sse2")]
    pub(super) fn sin_cos_f32_4(a: f32, b: f32, c: f32, d: f32) -> [f32; 8] {
        let x = _mm_set_ps(d, c, b, a);
        let splat = |v: f32| _mm_set1_ps(v);
        let shifted = _mm_add_ps(
            _mm_mul_ps(x, splat(super::TWO_OVER_PI)),
            splat(super::ROUND),
        );
        let quadrant = _mm_castps_si128(shifted);
        let k = _mm_sub_ps(shifted, splat(super::ROUND));
        let r = _mm_sub_ps(
            _mm_sub_ps(
                _mm_sub_ps(x, _mm_mul_ps(k, splat(super::P1))),
                _mm_mul_ps(k, splat(super::P2)),
            ),
            _mm_mul_ps(k, splat(super::P3)),
        );
        let z = _mm_mul_ps(r, r);
        // a + z·(b + z·c), as the scalar kernel's polynomials.
        let poly = |a: f32, b: f32, c: f32| {
            _mm_add_ps(
                splat(a),
                _mm_mul_ps(z, _mm_add_ps(splat(b), _mm_mul_ps(z, splat(c)))),
            )
        };
        let sin = _mm_add_ps(
            r,
            _mm_mul_ps(_mm_mul_ps(z, r), poly(super::S1, super::S2, super::S3)),
        );
        let cos = _mm_add_ps(
            _mm_sub_ps(splat(1.0), _mm_mul_ps(splat(0.5), z)),
            _mm_mul_ps(_mm_mul_ps(z, z), poly(super::C1, super::C2, super::C3)),
        );
        // Quadrant: swap where odd, flip signs by bits 1 of q and q + 1.
        let one = _mm_set1_epi32(1);
        let odd = _mm_castsi128_ps(_mm_sub_epi32(
            _mm_setzero_si128(),
            _mm_and_si128(quadrant, one),
        ));
        let s_out = _mm_or_ps(_mm_andnot_ps(odd, sin), _mm_and_ps(odd, cos));
        let c_out = _mm_or_ps(_mm_andnot_ps(odd, cos), _mm_and_ps(odd, sin));
        let two = _mm_set1_epi32(2);
        let s_sign = _mm_castsi128_ps(_mm_slli_epi32(_mm_and_si128(quadrant, two), 30));
        let c_sign = _mm_castsi128_ps(_mm_slli_epi32(
            _mm_and_si128(_mm_add_epi32(quadrant, one), two),
            30,
        ));
        let s_out = _mm_xor_ps(s_out, s_sign);
        let c_out = _mm_xor_ps(c_out, c_sign);
        let mut out = [0.0; 8];
        // SAFETY: eight elements hold exactly two __m128 (sine and cosine
        // interleaved by the unpacks).
        unsafe {
            _mm_storeu_ps(out.as_mut_ptr(), _mm_unpacklo_ps(s_out, c_out));
            _mm_storeu_ps(out.as_mut_ptr().add(4), _mm_unpackhi_ps(s_out, c_out));
        }
        out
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

    /// Four lanes give the bits of four calls, across quadrants, signs, the
    /// limit and the values that fall back (NaN, beyond the limit).
    #[test]
    fn four_lanes_are_four_calls() {
        let mut rng = crate::Rng::new(31);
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
