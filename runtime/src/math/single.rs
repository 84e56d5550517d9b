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
            let (s, c) = super::sin_cos(f64::from(x));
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

#[cfg(test)]
mod tests {
    use super::sin_cos_f32;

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
