//! Configurations of a robot on a floating or planar base: moving along a
//! velocity ([`integrate`]), the velocity between two configurations
//! ([`difference`]), and [`normalize`] — Pinocchio's `integrate`,
//! `difference` and `normalize` for its free-flyer and planar root joints,
//! in kinodyn's layout (docs/conventions.md).
//!
//! `q` has `base.nq()` base coordinates then one per joint DoF, `v` has
//! `base.nv()` then one per DoF:
//!
//! | base | q | v |
//! |---|---|---|
//! | [`BaseKind::Fixed`] | joints | joint rates |
//! | [`BaseKind::Floating`] | `[x, y, z, qx, qy, qz, qw, …]` | `[vx, vy, vz, ωx, ωy, ωz, …]`, base frame |
//! | [`BaseKind::Planar`] | `[x, y, θ, …]` | `[vx, vy, ω, …]`, base frame |
//!
//! * **integrate**: the base moves along the exponential of its body-frame
//!   velocity for `dt` — SE(3) for a free flyer, SE(2) for a planar base,
//!   so that a constant `v` is exactly a screw motion — and each joint
//!   coordinate adds `v dt`. The output quaternion is unit and in the
//!   hemisphere of the input's (`q_out · q_in ≥ 0`), as Pinocchio's; a
//!   planar `θ` is `θ + ω dt` (not wrapped); nothing else is normalised.
//! * **difference**: the velocity `v` that integrates `q0` to `q1` in unit
//!   time, by the log map of `q0⁻¹ q1`: the shortest rotation (angle in
//!   `[0, π]`; the planar relative angle wrapped to `(−π, π]`, so `θ` and
//!   `θ + 2π` are the same configuration) and, for the joints, `q1 − q0`.
//!   `integrate(q0, difference(q0, q1), 1) = q1` up to the quaternion's sign
//!   and `2π` in a planar `θ`.
//! * **normalize**: the quaternion divided by its norm; everything else as is.
//!
//! **Non-unit quaternions**: a quaternion `q` stands for the rotation of
//! `q / |q|` (the homogeneous quadratic form divided by `|q|²`, the reference's
//! convention), so scaling it changes nothing in [`integrate`] (whose
//! output quaternion is unit) and [`difference`]. The zero quaternion has no
//! rotation: every result that depends on it is NaN. No function panics.
//!
//! Everything here is `core` only (no `std`, no allocation): the
//! trigonometry and square roots are [`crate::math`]'s. With `std`,
//! [`BaseKind`] is the model crate's (`kinodyn::model::BaseKind`); without,
//! the model crate is not there and this module defines the same enum, with
//! the same variants and methods.

use crate::math::{sin_cos, sqrt};

#[cfg(feature = "std")]
pub use crate::model::BaseKind;

#[cfg(any(not(feature = "std"), test))]
mod base_kind;
#[cfg(not(feature = "std"))]
pub use base_kind::BaseKind;

/// The arrays do not fit the base: `q`, `v` (and the output) must have
/// `base.nq() + n` and `base.nv() + n` entries for the same `n`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LengthMismatch {
    /// The base kind.
    pub base: BaseKind,
    /// Length of `q` (for [`difference_into`], of `q0`).
    pub q: usize,
    /// Length of the other input (`v`, or `q1`).
    pub other: usize,
    /// Length of the output.
    pub out: usize,
}

impl core::fmt::Display for LengthMismatch {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "a {} base needs q of {} + n and v of {} + n entries; got {}, {} and an output of {}",
            self.base.name(),
            self.base.nq(),
            self.base.nv(),
            self.q,
            self.other,
            self.out
        )
    }
}

/// The number of joint DoFs `n` if `q` has `nq + n` entries and `v` `nv + n`.
fn joints(base: BaseKind, nq: usize, nv: usize) -> Option<usize> {
    let n = nq.checked_sub(base.nq())?;
    (nv.checked_sub(base.nv())? == n).then_some(n)
}

/// `q` moved along the velocity `v` for `dt` (see the module docs): the
/// base by the SE(3) or SE(2) exponential of its body-frame velocity, the
/// joints by `v dt`. Pinocchio's `integrate(q, v dt)`.
///
/// When `NQ − base.nq() ≠ NV − base.nv()` (the arrays do not fit the base)
/// every entry is NaN; [`integrate_into`] reports it instead.
///
/// ```
/// use kinodyn::configuration::{BaseKind, integrate};
/// // A free flyer turning about z at 1 rad/s while moving along its own x.
/// let q = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
/// let v = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
/// let q1 = integrate(BaseKind::Floating, &q, &v, std::f64::consts::PI);
/// // Half a circle of radius 1: at (0, 2, 0), turned by π.
/// assert!(q1[0].abs() < 1e-15 && (q1[1] - 2.0).abs() < 1e-15);
/// assert!((q1[5] - 1.0).abs() < 1e-15 && q1[6].abs() < 1e-15);
/// ```
pub fn integrate<const NQ: usize, const NV: usize>(
    base: BaseKind,
    q: &[f64; NQ],
    v: &[f64; NV],
    dt: f64,
) -> [f64; NQ] {
    let mut out = [f64::NAN; NQ];
    if integrate_into(base, q, v, dt, &mut out).is_err() {
        out = [f64::NAN; NQ];
    }
    out
}

/// [`integrate`] on slices: writes `out` (of `q`'s length).
///
/// # Errors
/// [`LengthMismatch`] when the lengths do not fit the base (`out` is then untouched).
pub fn integrate_into(
    base: BaseKind,
    q: &[f64],
    v: &[f64],
    dt: f64,
    out: &mut [f64],
) -> Result<(), LengthMismatch> {
    let mismatch = LengthMismatch {
        base,
        q: q.len(),
        other: v.len(),
        out: out.len(),
    };
    let n = joints(base, q.len(), v.len()).ok_or(mismatch)?;
    if out.len() != q.len() {
        return Err(mismatch);
    }
    let (bq, bv) = (base.nq(), base.nv());
    match base {
        BaseKind::Fixed => {}
        BaseKind::Floating => integrate_free_flyer(q, v, dt, out),
        BaseKind::Planar => integrate_planar(q, v, dt, out),
    }
    for k in 0..n {
        out[bq + k] = q[bq + k] + v[bv + k] * dt;
    }
    Ok(())
}

/// The velocity from `q0` to `q1` in unit time (see the module docs): the
/// log map of `q0⁻¹ q1` for the base, `q1 − q0` for the joints. Pinocchio's
/// `difference(q0, q1)`.
///
/// When `NQ − base.nq() ≠ NV − base.nv()` every entry is NaN;
/// [`difference_into`] reports it instead.
///
/// ```
/// use kinodyn::configuration::{BaseKind, difference, integrate};
/// let q0 = [0.3, -0.2, 1.0, 0.1, 0.2, 0.3, 0.9, 0.5];
/// let v = [0.4, 0.1, -0.3, 0.2, -0.6, 0.8, 1.5];
/// let q1 = integrate(BaseKind::Floating, &q0, &v, 0.5);
/// let back: [f64; 7] = difference(BaseKind::Floating, &q0, &q1);
/// for (b, v) in back.iter().zip(v) {
///     assert!((b - 0.5 * v).abs() < 1e-14);
/// }
/// ```
pub fn difference<const NQ: usize, const NV: usize>(
    base: BaseKind,
    q0: &[f64; NQ],
    q1: &[f64; NQ],
) -> [f64; NV] {
    let mut out = [f64::NAN; NV];
    if difference_into(base, q0, q1, &mut out).is_err() {
        out = [f64::NAN; NV];
    }
    out
}

/// [`difference`] on slices: writes `out` (of length `base.nv() + n`).
///
/// # Errors
/// [`LengthMismatch`] when the lengths do not fit the base (`out` is then untouched).
pub fn difference_into(
    base: BaseKind,
    q0: &[f64],
    q1: &[f64],
    out: &mut [f64],
) -> Result<(), LengthMismatch> {
    let mismatch = LengthMismatch {
        base,
        q: q0.len(),
        other: q1.len(),
        out: out.len(),
    };
    let n = joints(base, q0.len(), out.len()).ok_or(mismatch)?;
    if q1.len() != q0.len() {
        return Err(mismatch);
    }
    let (bq, bv) = (base.nq(), base.nv());
    match base {
        BaseKind::Fixed => {}
        BaseKind::Floating => difference_free_flyer(q0, q1, out),
        BaseKind::Planar => difference_planar(q0, q1, out),
    }
    for k in 0..n {
        out[bv + k] = q1[bq + k] - q0[bq + k];
    }
    Ok(())
}

/// `q` with a floating base's quaternion divided by its norm (NaN for the
/// zero quaternion); everything else, and any other base, unchanged.
/// Pinocchio's `normalize`. Arrays shorter than the base's coordinates are
/// returned unchanged.
pub fn normalize<const NQ: usize>(base: BaseKind, q: &[f64; NQ]) -> [f64; NQ] {
    let mut out = *q;
    if base == BaseKind::Floating && NQ >= 7 {
        let [x, y, z, w] = normalised([q[3], q[4], q[5], q[6]]);
        out[3..7].copy_from_slice(&[x, y, z, w]);
    }
    out
}

// ------------------------------------------------------------------ algebra

type Vec3 = [f64; 3];
/// A quaternion `[x, y, z, w]` (Hamilton, `w` the scalar part).
type Quat = [f64; 4];

fn dot3(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn add3(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn scale3(s: f64, a: Vec3) -> Vec3 {
    [s * a[0], s * a[1], s * a[2]]
}

fn normalised(q: Quat) -> Quat {
    let n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    [q[0] / n, q[1] / n, q[2] / n, q[3] / n]
}

/// The Hamilton product `a ⊗ b`.
fn multiply(a: Quat, b: Quat) -> Quat {
    let (av, bv) = ([a[0], a[1], a[2]], [b[0], b[1], b[2]]);
    let v = add3(add3(scale3(a[3], bv), scale3(b[3], av)), cross(av, bv));
    [v[0], v[1], v[2], a[3] * b[3] - dot3(av, bv)]
}

/// `R(q) x` for a unit quaternion: `x + 2w (u × x) + 2 u × (u × x)`.
fn rotate(q: Quat, x: Vec3) -> Vec3 {
    let u = [q[0], q[1], q[2]];
    let t = scale3(2.0, cross(u, x));
    add3(add3(x, scale3(q[3], t)), cross(u, t))
}

/// `R(q)ᵀ x` for a unit quaternion.
fn rotate_back(q: Quat, x: Vec3) -> Vec3 {
    rotate([-q[0], -q[1], -q[2], q[3]], x)
}

/// `atan2(y, x)`: the platform's with `std`, `libm`'s without.
fn atan2(y: f64, x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        y.atan2(x)
    }
    #[cfg(not(feature = "std"))]
    {
        libm::atan2(y, x)
    }
}

/// Below this angle the series replace the closed forms.
const SMALL_ANGLE: f64 = 1e-2;

/// The SE(3) exponential of `(ν, w)` (`w` the rotation vector): the unit
/// quaternion of `exp([w]×)` and `V(w) ν`, `V = I + a [w]× + b [w]×²`,
/// `a = (1 − cos θ)/θ²`, `b = (θ − sin θ)/θ³`, `θ = |w|`.
fn exp_se3(nu: Vec3, w: Vec3) -> (Quat, Vec3) {
    let t2 = dot3(w, w);
    let theta = sqrt(t2);
    let (s_half, c_half) = sin_cos(0.5 * theta);
    let (half_sinc, a, b) = if theta < SMALL_ANGLE {
        (
            0.5 - t2 / 48.0 + t2 * t2 / 3840.0,
            0.5 - t2 / 24.0 + t2 * t2 / 720.0,
            1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0,
        )
    } else {
        let (s, _) = sin_cos(theta);
        (
            s_half / theta,
            2.0 * s_half * s_half / t2,
            (theta - s) / (t2 * theta),
        )
    };
    let rotation = [half_sinc * w[0], half_sinc * w[1], half_sinc * w[2], c_half];
    let wxn = cross(w, nu);
    let translation = add3(add3(nu, scale3(a, wxn)), scale3(b, cross(w, wxn)));
    (rotation, translation)
}

fn integrate_free_flyer(q: &[f64], v: &[f64], dt: f64, out: &mut [f64]) {
    let p0 = [q[0], q[1], q[2]];
    let given = [q[3], q[4], q[5], q[6]];
    let q0 = normalised(given);
    let nu = [v[0] * dt, v[1] * dt, v[2] * dt];
    let w = [v[3] * dt, v[4] * dt, v[5] * dt];
    let (step, t) = exp_se3(nu, w);
    let p1 = add3(p0, rotate(q0, t));
    let mut q1 = normalised(multiply(q0, step));
    let same_side = q1[0] * given[0] + q1[1] * given[1] + q1[2] * given[2] + q1[3] * given[3];
    if same_side < 0.0 {
        q1 = [-q1[0], -q1[1], -q1[2], -q1[3]];
    }
    out[..3].copy_from_slice(&p1);
    out[3..7].copy_from_slice(&q1);
}

fn difference_free_flyer(q0: &[f64], q1: &[f64], out: &mut [f64]) {
    let r0 = normalised([q0[3], q0[4], q0[5], q0[6]]);
    let r1 = normalised([q1[3], q1[4], q1[5], q1[6]]);
    let mut r = multiply([-r0[0], -r0[1], -r0[2], r0[3]], r1);
    if r[3] < 0.0 {
        r = [-r[0], -r[1], -r[2], -r[3]];
    }
    let p = rotate_back(r0, [q1[0] - q0[0], q1[1] - q0[1], q1[2] - q0[2]]);
    // log3: θ = 2 atan2(|u|, w) ∈ [0, π], ω = θ u / |u|.
    let u = [r[0], r[1], r[2]];
    let s = sqrt(dot3(u, u));
    let theta = 2.0 * atan2(s, r[3]);
    let factor = if s < 1e-8 {
        // θ / s = (2 / w)(1 − s²/(3w²) + …)
        2.0 / r[3] * (1.0 - s * s / (3.0 * r[3] * r[3]))
    } else {
        theta / s
    };
    let w = scale3(factor, u);
    // ν = V⁻¹ p = α p − ½ w × p + β (w · p) w, α = (θ/2) cot(θ/2), β = (1 − α)/θ².
    let t2 = theta * theta;
    let (alpha, beta) = if theta < SMALL_ANGLE {
        (
            1.0 - t2 / 12.0 - t2 * t2 / 720.0,
            1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0,
        )
    } else {
        let (sh, ch) = sin_cos(0.5 * theta);
        let alpha = 0.5 * theta * ch / sh;
        (alpha, (1.0 - alpha) / t2)
    };
    let nu = add3(
        add3(scale3(alpha, p), scale3(-0.5, cross(w, p))),
        scale3(beta * dot3(w, p), w),
    );
    out[..3].copy_from_slice(&nu);
    out[3..6].copy_from_slice(&w);
}

fn integrate_planar(q: &[f64], v: &[f64], dt: f64, out: &mut [f64]) {
    let (vx, vy, phi) = (v[0] * dt, v[1] * dt, v[2] * dt);
    // SE(2) exponential: t = V(φ) ν, V = [[A, −B], [B, A]], A = sin φ/φ, B = (1 − cos φ)/φ.
    let (a, b) = if phi.abs() < SMALL_ANGLE {
        let p2 = phi * phi;
        (
            1.0 - p2 / 6.0 + p2 * p2 / 120.0,
            phi * (0.5 - p2 / 24.0 + p2 * p2 / 720.0),
        )
    } else {
        let (s, _) = sin_cos(phi);
        let (sh, _) = sin_cos(0.5 * phi);
        (s / phi, 2.0 * sh * sh / phi)
    };
    let (tx, ty) = (a * vx - b * vy, b * vx + a * vy);
    let (s0, c0) = sin_cos(q[2]);
    out[0] = q[0] + c0 * tx - s0 * ty;
    out[1] = q[1] + s0 * tx + c0 * ty;
    out[2] = q[2] + phi;
}

fn difference_planar(q0: &[f64], q1: &[f64], out: &mut [f64]) {
    let (s0, c0) = sin_cos(q0[2]);
    let (dx, dy) = (q1[0] - q0[0], q1[1] - q0[1]);
    let (px, py) = (c0 * dx + s0 * dy, -s0 * dx + c0 * dy);
    let (s, c) = sin_cos(q1[2] - q0[2]);
    let phi = atan2(s, c);
    // V⁻¹ = [[k, h], [−h, k]], h = φ/2, k = h cot h.
    let h = 0.5 * phi;
    let k = if phi.abs() < SMALL_ANGLE {
        1.0 - phi * phi / 12.0 - phi * phi * phi * phi / 720.0
    } else {
        let (sh, ch) = sin_cos(h);
        h * ch / sh
    };
    out[0] = k * px + h * py;
    out[1] = -h * px + k * py;
    out[2] = phi;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_no_std_base_kind_is_the_model_s() {
        use base_kind::BaseKind as Core;
        for (model, core) in BaseKind::ALL.into_iter().zip(Core::ALL) {
            assert_eq!(model.name(), core.name());
            assert_eq!(model.nq(), core.nq());
            assert_eq!(model.nv(), core.nv());
            assert_eq!(model.configuration_names(), core.configuration_names());
            assert_eq!(model.velocity_names(), core.velocity_names());
            assert_eq!(model.is_moving(), core.is_moving());
            assert_eq!(Core::from_name(model.name()), Some(core));
            assert_eq!(format!("{model:?}"), format!("{core:?}"));
        }
        assert_eq!(Core::default(), Core::Fixed);
        assert_eq!(BaseKind::default(), BaseKind::Fixed);
    }

    fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
    }

    #[test]
    fn round_trips_small_and_large_steps() {
        let mut rng = crate::Rng::new(16);
        for base in BaseKind::ALL {
            for k in 0..400 {
                let scale = [1e-9, 1e-4, 1e-2, 0.3, 1.0][k % 5];
                let mut q = [0.0; 9];
                for x in &mut q {
                    *x = rng.uniform(-1.0, 1.0);
                }
                let q = normalize(base, &q);
                let mut v = [0.0; 8];
                for x in v.iter_mut().take(base.nv() + 2) {
                    *x = rng.uniform(-1.0, 1.0) * scale;
                }
                let (nq, nv) = (base.nq() + 2, base.nv() + 2);
                let mut q1 = [0.0; 9];
                integrate_into(base, &q[..nq], &v[..nv], 1.0, &mut q1[..nq]).unwrap();
                let mut back = [0.0; 8];
                difference_into(base, &q[..nq], &q1[..nq], &mut back[..nv]).unwrap();
                assert!(
                    close(&back[..nv], &v[..nv], 1e-15 + 1e-14 * scale),
                    "{base:?} {scale}: {:?} vs {:?}",
                    &back[..nv],
                    &v[..nv]
                );
                if base == BaseKind::Floating {
                    let n = dot3([q1[3], q1[4], q1[5]], [q1[3], q1[4], q1[5]]) + q1[6] * q1[6];
                    assert!((n - 1.0).abs() < 1e-15);
                    assert!(q1[3] * q[3] + q1[4] * q[4] + q1[5] * q[5] + q1[6] * q[6] >= 0.0);
                }
            }
        }
    }

    #[test]
    fn a_scaled_quaternion_is_the_same_rotation() {
        let q = [0.1, 0.2, 0.3, 0.5, -0.1, 0.7, 0.4, 1.2];
        let mut scaled = q;
        for x in &mut scaled[3..7] {
            *x *= 3.5;
        }
        let v = [0.3, -0.2, 0.5, 1.1, -0.7, 0.4, 2.0];
        let a = integrate(BaseKind::Floating, &q, &v, 0.7);
        let b = integrate(BaseKind::Floating, &scaled, &v, 0.7);
        assert!(close(&a, &b, 1e-15), "{a:?} {b:?}");
        let da: [f64; 7] = difference(BaseKind::Floating, &q, &a);
        let db: [f64; 7] = difference(BaseKind::Floating, &scaled, &a);
        assert!(close(&da, &db, 1e-14), "{da:?} {db:?}");
        let n = normalize(BaseKind::Floating, &scaled);
        assert!(close(&n, &normalize(BaseKind::Floating, &q), 1e-15));
        let zero = normalize(BaseKind::Floating, &[0.0; 7]);
        assert!(zero[3..].iter().all(|x| x.is_nan()) && zero[..3] == [0.0; 3]);
    }

    #[test]
    fn planar_theta_is_not_wrapped_but_the_difference_is() {
        let q = [0.2, 0.1, 3.0];
        let v = [0.0, 0.0, 1.0];
        let q1 = integrate(BaseKind::Planar, &q, &v, 1.0);
        assert_eq!(q1, [0.2, 0.1, 4.0]);
        let d: [f64; 3] = difference(
            BaseKind::Planar,
            &q,
            &[0.2, 0.1, 3.0 + 2.0 * core::f64::consts::PI + 0.5],
        );
        assert!(close(&d, &[0.0, 0.0, 0.5], 1e-14), "{d:?}");
    }

    #[test]
    fn lengths_that_do_not_fit_give_nan_or_an_error() {
        let bad: [f64; 8] = integrate(BaseKind::Floating, &[0.0; 8], &[0.0; 6], 1.0);
        assert!(bad.iter().all(|x| x.is_nan()));
        let bad: [f64; 3] = difference(BaseKind::Planar, &[0.0; 2], &[0.0; 2]);
        assert!(bad.iter().all(|x| x.is_nan()));
        let mut out = [7.0; 4];
        let e = integrate_into(BaseKind::Planar, &[0.0; 4], &[0.0; 5], 1.0, &mut out).unwrap_err();
        assert_eq!(out, [7.0; 4]);
        assert!(
            e.to_string().contains("planar base needs q of 3 + n"),
            "{e}"
        );
        assert_eq!(normalize(BaseKind::Floating, &[2.0; 3]), [2.0; 3]);
    }
}
