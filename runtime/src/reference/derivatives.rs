//! Derivatives of the dynamics: ∂τ/∂q and ∂τ/∂q̇ of inverse dynamics, ∂g/∂q,
//! H⁻¹, and ∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ of forward dynamics.
//!
//! **Method: forward-mode (tangent) RNEA.** RNEA ([`super::rnea`]) runs
//! once for the values; then, for each DoF `k`, one more forward and
//! backward pass carries the *tangents* — the derivatives along `q[k]` (or
//! `q̇[k]`) — of every body's `v`, `a` and `f`, and their projections give
//! column `k` of the Jacobian. Each tangent step is the derivative of the
//! matching RNEA step by the product rule, written with the spatial algebra
//! of [`super::spatial`]; nothing is differenced and no formula is shared
//! with the generator.
//!
//! The only quantities that depend on `q` directly are the joint transforms.
//! For body `i`, `parent ← body` is `P exp(θ ŝ)` (placement `P`, unit
//! subspace `ŝ`, joint value θ = m q\[d\] + o), so with the scaled subspace
//! `S = m ŝ` their derivatives along `q[d]` are
//!
//! * for a motion carried into the body, `∂(ⁱX_p m)/∂q[d] = −S × (ⁱX_p m)`;
//! * for a force carried to the parent, `∂(ᵖX*ᵢ f)/∂q[d] = ᵖX*ᵢ (S ×* f)`.
//!
//! A DoF that drives several joints (mimic) gets these terms at each of them,
//! which is the chain rule through the multipliers. Tangents along `q[k]`
//! (`δ·`, body frames), forward from `δv₀ = δa₀ = 0`, `a₀ = −g`:
//!
//! * `δvᵢ = ⁱX_p δv_p − [dᵢ = k] Sᵢ × (ⁱX_p v_p)`
//! * `δaᵢ = ⁱX_p δa_p − [dᵢ = k] Sᵢ × (ⁱX_p a_p) + δvᵢ × Sᵢ q̇[dᵢ]`
//! * `δfᵢ = Iᵢ δaᵢ + δvᵢ ×* Iᵢ vᵢ + vᵢ ×* Iᵢ δvᵢ`
//!
//! and backward, with `fᵢ` the value pass's force through joint `i` (its
//! whole subtree): `∂τ[dᵢ]/∂q[k] += Sᵢᵀ δfᵢ`,
//! `δf_p += ᵖX*ᵢ δfᵢ + [dᵢ = k] ᵖX*ᵢ (Sᵢ ×* fᵢ)`. Along `q̇[k]` the
//! transforms are constant and the joint rate enters instead:
//! `δvᵢ = ⁱX_p δv_p + [dᵢ = k] Sᵢ`,
//! `δaᵢ = ⁱX_p δa_p + δvᵢ × Sᵢ q̇[dᵢ] + [dᵢ = k] vᵢ × Sᵢ`, the same `δfᵢ`,
//! and `δf_p += ᵖX*ᵢ δfᵢ`. ∂τ/∂q̈ is H ([`Reference::mass_matrix`]).
//!
//! Gravity: the same position tangents with q̇ = q̈ = 0. Forward dynamics:
//! `H(q) q̈ = τ − b(q, q̇)` gives `∂q̈/∂τ = H⁻¹` and
//! `∂q̈/∂x = −H⁻¹ ∂τ_id/∂x` for `x = q, q̇`, where `τ_id` is inverse
//! dynamics evaluated at `q̈ = FD(q, q̇, τ)`. H⁻¹ comes from the Cholesky
//! factor of H (CRBA), one triangular solve pair per unit column, and is
//! symmetrised; a singular H gives non-finite values, never a panic.
//!
//! **Floating and planar bases.** The base is one more body at the root
//! (see [`super::rnea`]), moved by a joint from the world with several
//! columns `S_B,k` (`k < nv_B`, constant in the base frame: the unit
//! motions `[v; ω]` of a free flyer, `vx`, `vy`, `ωz` of a planar base).
//! A derivative along `q` is taken in the tangent space, as Pinocchio's:
//! column `k` is `d/dε τ(integrate(q, ε e_k), v, v̇)` at `ε = 0`, with `v`
//! and `v̇` held in their own (base-frame) coordinates. For the joints
//! `integrate` adds `ε` to `q[k]`, the rules above; for the base it moves
//! the base along `exp(ε S_B,k)` in its own frame
//! ([`crate::configuration::integrate`]), so `world ← base` becomes
//! `(world ← base) exp(ε Ŝ_B,k)` — to first order the same right factor as
//! a joint's `P exp(θ ŝ)` — and the joint rules hold with `S = S_B,k`, the
//! world (at rest, `v₀ = 0`, `a₀ = −g`, no tangents) as the parent. The
//! value pass has `v_B = Σₖ S_B,k v[k]` and `a_B = ᴮX₀ a₀ + Σₖ S_B,k v̇[k]`
//! (`k < nv_B`; no velocity product: `v_B × v_B = 0`), so forward:
//!
//! * along `q[k]`, `k < nv_B`: `δv_B = −S_B,k × (ᴮX₀ v₀) = 0`,
//!   `δa_B = −S_B,k × (ᴮX₀ a₀)` (the gravity part of `a_B`; `S_B v̇_B` does
//!   not depend on `q`);
//! * along `q̇[k]`, `k < nv_B`: `δv_B = S_B,k`, and the velocity product's
//!   tangent `δv_B × v_B + v_B × S_B,k = S_B,k × v_B + v_B × S_B,k = 0`,
//!   so `δa_B = 0`;
//! * along a joint's `q[k]` or `q̇[k]` (`k ≥ nv_B`): `δv_B = δa_B = 0`;
//! * `δf_B = I_B δa_B + δv_B ×* I_B v_B + v_B ×* I_B δv_B`, and the root
//!   bodies take the base as their parent in the rules above (with the
//!   base's `v_B`, `a_B`, `δv_B`, `δa_B` as `v_p`, `a_p`, `δv_p`, `δa_p`).
//!
//! Backward, the root bodies pass `ᴮX*ᵢ δfᵢ` (and, along their own `q[dᵢ]`,
//! `ᴮX*ᵢ (Sᵢ ×* fᵢ)`) to `δf_B`, and the base rows of the column are
//! `∂τ[k']/∂q[k] = S_B,k'ᵀ δf_B` (`k' < nv_B`). The term the base would
//! pass to its parent along its own `q[k]`, `S_B,k ×* f_B`, goes to the
//! world and is dropped: the base wrench `τ_B = S_Bᵀ f_B` is expressed in
//! the base frame, which moves with `q`.
//!
//! Matrices are nv x nv with entry `(row, col)` = ∂(output row)/∂(input col),
//! rows and columns in model order (the base's entries first); conventions
//! are Pinocchio's (`computeRNEADerivatives`,
//! `computeGeneralizedGravityDerivatives`, `computeABADerivatives`, of a
//! model with 1-DoF joints and, for a moving base, `JointModelFreeFlyer` or
//! `JointModelPlanar` as its root joint).

use nalgebra::{DMatrix, Vector3};

use super::aba::{cholesky_factor, cholesky_substitute};
use super::rnea::Inputs;
use super::spatial::{Force, Motion};
use super::{Data, Reference, SpatialModel};

/// What a tangent pass differentiates by (`k` a velocity index: the base's
/// entries first, then the DoFs).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Direction {
    /// `∂/∂q[k]` (tangent space: along `integrate(q, ε e_k)`).
    Position(usize),
    /// `∂/∂q̇[k]`.
    Velocity(usize),
}

/// Tangent forward step of a moving base along `direction`, after a value
/// pass of RNEA (which left `world_from_base` and the base's `v`).
fn tangent_base_forward_step(model: &SpatialModel, data: &mut Data, direction: Direction) {
    let base = &model.base;
    let (mut dv, mut da) = (Motion::zero(), Motion::zero());
    match direction {
        Direction::Position(k) if k < base.subspace.len() => {
            // δv_B = −S_B,k × (ᴮX₀ v₀) = 0: the world is at rest.
            let gravity = Motion::new(-model.gravity, Vector3::zeros());
            let inherited = data.base.world_from_base.inv_act_motion(&gravity);
            da = -base.subspace[k].cross(&inherited);
        }
        Direction::Velocity(k) if k < base.subspace.len() => {
            // δa_B = S_B,k × v_B + v_B × S_B,k = 0.
            dv = base.subspace[k];
        }
        _ => {}
    }
    let v = data.base.v;
    let inertia = &base.inertia;
    data.base.tangent_f = inertia.apply(&da)
        + dv.cross_force(&inertia.apply(&v))
        + v.cross_force(&inertia.apply(&dv));
    data.base.tangent_v = dv;
    data.base.tangent_a = da;
}

/// The base rows of column `column`: `S_B,k'ᵀ δf_B` (after every body's
/// tangent backward step).
fn tangent_base_backward_step(model: &SpatialModel, df: &Force, column: &mut [f64]) {
    for (k, s) in model.base.subspace.iter().enumerate() {
        column[k] = s.dot(df);
    }
}

/// Tangent forward step of body `i` along `direction`, after a value pass
/// of RNEA (which left `parent_from_body`, `v` and `a`). `qd` is `None`
/// for zero velocity.
fn tangent_forward_step(
    model: &SpatialModel,
    data: &mut Data,
    i: usize,
    qd: Option<&[f64]>,
    direction: Direction,
) {
    let body = &model.bodies[i];
    let x = &data.parent_from_body[i];
    let s = body.subspace;
    let (parent_v, parent_a, parent_dv, parent_da) = match body.parent {
        Some(p) => (data.v[p], data.a[p], data.tangent_v[p], data.tangent_a[p]),
        None if model.base.is_moving() => (
            data.base.v,
            data.base.a,
            data.base.tangent_v,
            data.base.tangent_a,
        ),
        None => (
            Motion::zero(),
            Motion::new(-model.gravity, Vector3::zeros()),
            Motion::zero(),
            Motion::zero(),
        ),
    };
    let mut dv = x.inv_act_motion(&parent_dv);
    let mut da = x.inv_act_motion(&parent_da);
    match direction {
        Direction::Position(k) if body.dof == k => {
            dv += -s.cross(&x.inv_act_motion(&parent_v));
            da += -s.cross(&x.inv_act_motion(&parent_a));
        }
        Direction::Velocity(k) if body.dof == k => {
            dv += s;
            da += data.v[i].cross(&s);
        }
        _ => {}
    }
    if let Some(qd) = qd {
        da += dv.cross(&(s * qd[body.dof]));
    }
    let v = data.v[i];
    let inertia = &body.inertia;
    data.tangent_f[i] = inertia.apply(&da)
        + dv.cross_force(&inertia.apply(&v))
        + v.cross_force(&inertia.apply(&dv));
    data.tangent_v[i] = dv;
    data.tangent_a[i] = da;
}

/// Tangent backward step of body `i`: its projection into column `column`
/// (entries by DoF), and its tangent force carried to the parent.
fn tangent_backward_step(
    model: &SpatialModel,
    data: &mut Data,
    i: usize,
    direction: Direction,
    column: &mut [f64],
) {
    let body = &model.bodies[i];
    let df = data.tangent_f[i];
    column[body.dof] += body.subspace.dot(&df);
    if body.parent.is_none() && !model.base.is_moving() {
        return;
    }
    let x = &data.parent_from_body[i];
    let mut carried = x.act_force(&df);
    if direction == Direction::Position(body.dof) {
        carried += x.act_force(&body.subspace.cross_force(&data.f[i]));
    }
    match body.parent {
        Some(p) => data.tangent_f[p] += carried,
        None => data.base.tangent_f += carried,
    }
}

impl Reference {
    /// One tangent pass per velocity entry (the base's, then the DoFs'),
    /// after a value pass of RNEA at these velocities (`None`: zero):
    /// column `k` of `out` receives the derivative of τ along `q[k]`
    /// (tangent space), or along `q̇[k]` when `velocity`.
    fn tangent_passes(&mut self, qd: Option<&[f64]>, velocity: bool, out: &mut DMatrix<f64>) {
        let Reference { spatial, data, .. } = self;
        let (n, nb) = (spatial.nv, spatial.bodies.len());
        let moving = spatial.base.is_moving();
        out.fill(0.0);
        for k in 0..n {
            let direction = if velocity {
                Direction::Velocity(k)
            } else {
                Direction::Position(k)
            };
            if moving {
                tangent_base_forward_step(spatial, data, direction);
            }
            for i in 0..nb {
                tangent_forward_step(spatial, data, i, qd, direction);
            }
            let column = &mut out.as_mut_slice()[k * n..(k + 1) * n];
            for i in (0..nb).rev() {
                tangent_backward_step(spatial, data, i, direction, column);
            }
            if moving {
                tangent_base_backward_step(spatial, &data.base.tangent_f, column);
            }
        }
    }

    /// ∂τ/∂q and ∂τ/∂q̇ of inverse dynamics (see
    /// [`Reference::inverse_dynamics_derivatives`]), left in
    /// [`super::Data::dtau_dq`] and [`super::Data::dtau_dqd`] (also
    /// overwrites `tau`, the RNEA and tangent workspaces).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or another slice's length not
    /// [`Reference::nv`].
    pub fn compute_inverse_dynamics_derivatives(
        &mut self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> (&DMatrix<f64>, &DMatrix<f64>) {
        self.spatial.check_q(q);
        self.spatial.check_v("qd", qd);
        self.spatial.check_v("qdd", qdd);
        self.newton_euler(Inputs {
            q,
            qd: Some(qd),
            qdd: Some(qdd),
        });
        let mut dq = std::mem::take(&mut self.data.dtau_dq);
        let mut dqd = std::mem::take(&mut self.data.dtau_dqd);
        self.tangent_passes(Some(qd), false, &mut dq);
        self.tangent_passes(Some(qd), true, &mut dqd);
        self.data.dtau_dq = dq;
        self.data.dtau_dqd = dqd;
        (&self.data.dtau_dq, &self.data.dtau_dqd)
    }

    /// ∂g/∂q (see [`Reference::gravity_derivatives`]), left in
    /// [`super::Data::dg_dq`] (also overwrites `tau`, the RNEA and tangent
    /// workspaces).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn compute_gravity_derivatives(&mut self, q: &[f64]) -> &DMatrix<f64> {
        self.spatial.check_q(q);
        self.newton_euler(Inputs {
            q,
            qd: None,
            qdd: None,
        });
        let mut dq = std::mem::take(&mut self.data.dg_dq);
        self.tangent_passes(None, false, &mut dq);
        self.data.dg_dq = dq;
        &self.data.dg_dq
    }

    /// H⁻¹ (see [`Reference::inverse_mass_matrix`]), left in
    /// [`super::Data::inverse_mass_matrix`] (also overwrites `mass_matrix`
    /// and `cholesky`).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn compute_inverse_mass_matrix(&mut self, q: &[f64]) -> &DMatrix<f64> {
        self.compute_mass_matrix(q);
        let data = &mut self.data;
        let inverse = &mut data.inverse_mass_matrix;
        let n = inverse.nrows();
        if !cholesky_factor(&data.mass_matrix, &mut data.cholesky) {
            inverse.fill(f64::NAN);
            return inverse;
        }
        inverse.fill_with_identity();
        for k in 0..n {
            cholesky_substitute(
                &data.cholesky,
                &mut inverse.as_mut_slice()[k * n..(k + 1) * n],
            );
        }
        for r in 0..n {
            for c in r + 1..n {
                let mean = 0.5 * (inverse[(r, c)] + inverse[(c, r)]);
                inverse[(r, c)] = mean;
                inverse[(c, r)] = mean;
            }
        }
        inverse
    }

    /// ∂q̈/∂q, ∂q̈/∂q̇ and ∂q̈/∂τ = H⁻¹ of forward dynamics (see
    /// [`Reference::forward_dynamics_derivatives`]), left in
    /// [`super::Data::dqdd_dq`], [`super::Data::dqdd_dqd`] and
    /// [`super::Data::inverse_mass_matrix`]. Also leaves q̈ in `qdd` and
    /// ∂τ/∂q, ∂τ/∂q̇ at that q̈ in `dtau_dq`, `dtau_dqd`, and overwrites
    /// what forward dynamics, inverse dynamics derivatives and
    /// [`Reference::compute_inverse_mass_matrix`] overwrite.
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or another slice's length not
    /// [`Reference::nv`].
    pub fn compute_forward_dynamics_derivatives(
        &mut self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
    ) -> (&DMatrix<f64>, &DMatrix<f64>, &DMatrix<f64>) {
        self.compute_forward_dynamics(q, qd, tau);
        let qdd = std::mem::take(&mut self.data.qdd);
        self.compute_inverse_dynamics_derivatives(q, qd, qdd.as_slice());
        self.data.qdd = qdd;
        self.compute_inverse_mass_matrix(q);
        let data = &mut self.data;
        data.dqdd_dq.fill(0.0);
        data.dqdd_dqd.fill(0.0);
        data.dqdd_dq
            .gemm(-1.0, &data.inverse_mass_matrix, &data.dtau_dq, 0.0);
        data.dqdd_dqd
            .gemm(-1.0, &data.inverse_mass_matrix, &data.dtau_dqd, 0.0);
        (&data.dqdd_dq, &data.dqdd_dqd, &data.inverse_mass_matrix)
    }
}

#[cfg(test)]
mod tests {
    //! Every derivative against central differences of the reference's own
    //! inverse dynamics, gravity and forward dynamics, on synthetic chains
    //! and trees (prismatic, continuous and mimic joints) and the bundled
    //! URDFs; H⁻¹ H = I; a closed form for the signs.

    use nalgebra::{DMatrix, DVector};

    use crate::model::{Dof, Frame, Inertia, Joint, JointKind, Model, Pose, Source};
    use crate::synthetic::SyntheticSpec;
    use crate::{Reference, Rng};

    /// Step along q.
    const STEP: f64 = 1e-6;
    /// Step along q̇ and τ: τ is quadratic in q̇, q̈ quadratic in q̇ and
    /// linear in τ, so central differences are exact there but for
    /// rounding, which a longer step makes smaller.
    const LONG_STEP: f64 = 1e-3;
    const TOLERANCE: f64 = 1e-6;

    use crate::reference::bundled::{URDFS, bundled_models, synthetic};

    /// Every test model: the bundled robots and synthetic ones without
    /// massless links (so that H is invertible).
    fn models() -> Vec<(String, Model)> {
        let mut out = bundled_models();
        out.extend(synthetic(1000, 24, (9, 10), |spec| SyntheticSpec {
            massless: 0.0,
            ..spec
        }));
        out
    }

    /// A random state `(q, q̇, q̈ or τ)`.
    fn state(rng: &mut Rng, n: usize) -> [Vec<f64>; 3] {
        let pi = std::f64::consts::PI;
        [
            rng.vector(n, -pi, pi),
            rng.vector(n, -2.0, 2.0),
            rng.vector(n, -2.0, 2.0),
        ]
    }

    /// Central differences of `f` at `x` with step `h`: column `k` is ∂f/∂x\[k\].
    fn central_differences(
        x: &[f64],
        h: f64,
        mut f: impl FnMut(&[f64]) -> DVector<f64>,
    ) -> DMatrix<f64> {
        let n = x.len();
        let mut out = DMatrix::zeros(n, n);
        for k in 0..n {
            let mut plus = x.to_vec();
            let mut minus = x.to_vec();
            plus[k] += h;
            minus[k] -= h;
            let column = (f(&plus) - f(&minus)) / (2.0 * h);
            out.set_column(k, &column);
        }
        out
    }

    /// `max |a − b| / max(1, max |b|)`.
    fn error(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
        assert_eq!(a.shape(), b.shape());
        (a - b).amax() / b.amax().max(1.0)
    }

    /// Asserts `error(ours, fd) <= TOLERANCE` and returns the error.
    #[track_caller]
    fn check(what: &str, ours: &DMatrix<f64>, fd: &DMatrix<f64>) -> f64 {
        let e = error(ours, fd);
        assert!(
            e <= TOLERANCE,
            "{what}: error {e:.3e} against central differences\nours {ours}\nfd {fd}"
        );
        e
    }

    #[test]
    fn inverse_dynamics_derivatives_match_central_differences() {
        let mut worst: f64 = 0.0;
        for (name, model) in models() {
            let mut r = Reference::new(&model);
            let mut rng = Rng::new(7);
            for s in 0..3 {
                let [q, qd, qdd] = state(&mut rng, model.dof());
                let (dq, dqd) = r.inverse_dynamics_derivatives(&q, &qd, &qdd);
                let fd_q = central_differences(&q, STEP, |x| r.inverse_dynamics(x, &qd, &qdd));
                let fd_qd =
                    central_differences(&qd, LONG_STEP, |x| r.inverse_dynamics(&q, x, &qdd));
                worst = worst.max(check(&format!("{name} sample {s}: dtau_dq"), &dq, &fd_q));
                worst = worst.max(check(&format!("{name} sample {s}: dtau_dqd"), &dqd, &fd_qd));
            }
        }
        eprintln!("inverse dynamics derivatives vs central differences: worst {worst:.2e}");
    }

    #[test]
    fn gravity_derivatives_match_central_differences_and_rnea_at_rest() {
        let mut worst: f64 = 0.0;
        for (name, model) in models() {
            let n = model.dof();
            let mut r = Reference::new(&model);
            let mut rng = Rng::new(8);
            for s in 0..3 {
                let [q, _, _] = state(&mut rng, n);
                let dg = r.gravity_derivatives(&q);
                let fd = central_differences(&q, STEP, |x| r.gravity(x));
                worst = worst.max(check(&format!("{name} sample {s}: dg_dq"), &dg, &fd));
                let zero = vec![0.0; n];
                let (dq, dqd) = r.inverse_dynamics_derivatives(&q, &zero, &zero);
                assert!(error(&dg, &dq) < 1e-14, "{name}: dg_dq vs dtau_dq at rest");
                assert!(dqd.amax() == 0.0, "{name}: dtau_dqd at rest");
            }
        }
        eprintln!("gravity derivatives vs central differences: worst {worst:.2e}");
    }

    #[test]
    fn forward_dynamics_derivatives_match_central_differences() {
        let mut worst: f64 = 0.0;
        for (name, model) in models() {
            let mut r = Reference::new(&model);
            let mut rng = Rng::new(9);
            for s in 0..3 {
                let [q, qd, tau] = state(&mut rng, model.dof());
                let (dq, dqd, dtau) = r.forward_dynamics_derivatives(&q, &qd, &tau);
                let fd_q = central_differences(&q, STEP, |x| r.forward_dynamics(x, &qd, &tau));
                let fd_qd =
                    central_differences(&qd, LONG_STEP, |x| r.forward_dynamics(&q, x, &tau));
                let fd_tau =
                    central_differences(&tau, LONG_STEP, |x| r.forward_dynamics(&q, &qd, x));
                let what = |m: &str| format!("{name} sample {s}: {m}");
                worst = worst.max(check(&what("dqdd_dq"), &dq, &fd_q));
                worst = worst.max(check(&what("dqdd_dqd"), &dqd, &fd_qd));
                worst = worst.max(check(&what("dqdd_dtau"), &dtau, &fd_tau));
                assert_eq!(dtau, r.inverse_mass_matrix(&q), "{}", what("H⁻¹"));
            }
        }
        eprintln!("forward dynamics derivatives vs central differences: worst {worst:.2e}");
    }

    #[test]
    fn inverse_mass_matrix_inverts_the_mass_matrix() {
        let mut worst: f64 = 0.0;
        for (name, model) in models() {
            let n = model.dof();
            let mut r = Reference::new(&model);
            let mut rng = Rng::new(10);
            for _ in 0..3 {
                let [q, _, _] = state(&mut rng, n);
                let h = r.mass_matrix(&q);
                let inverse = r.inverse_mass_matrix(&q);
                assert_eq!(inverse, inverse.transpose(), "{name}: symmetric");
                let e = h.symmetric_eigenvalues();
                let cond = e.max() / e.min();
                let off = (&inverse * &h - DMatrix::identity(n, n)).amax();
                worst = worst.max(off / cond);
                assert!(
                    off <= 1e-14 * cond.max(100.0),
                    "{name}: |H⁻¹H − I| = {off:.2e}, cond {cond:.1e}"
                );
            }
        }
        eprintln!("|H⁻¹H − I| / cond(H): worst {worst:.2e}");
    }

    /// A point mass on a hinge about x, hanging at `l` below it.
    fn pendulum(mass: f64, l: f64) -> Model {
        let joint = Joint {
            name: "hinge".into(),
            kind: JointKind::Continuous,
            parent: None,
            placement: Pose::IDENTITY,
            axis: [1.0, 0.0, 0.0],
            limits: None,
            dof: 0,
            multiplier: 1.0,
            offset: 0.0,
            mimic: None,
            child_link: "arm".into(),
            body: Inertia {
                mass,
                com: [0.0, 0.0, -l],
                inertia: [[0.0; 3]; 3],
            },
        };
        Model {
            name: "pendulum".into(),
            source: Source {
                path: "<string>".into(),
                hash: 0,
            },
            root_link: "base".into(),
            joints: vec![joint],
            dofs: vec![Dof {
                name: "hinge".into(),
                joint: 0,
            }],
            frames: vec![
                Frame {
                    name: "base".into(),
                    body: None,
                    placement: Pose::IDENTITY,
                },
                Frame {
                    name: "arm".into(),
                    body: Some(0),
                    placement: Pose::IDENTITY,
                },
            ],
            fixed_joints: vec![],
            base_inertia: Inertia::ZERO,
            base: crate::model::Base::FIXED,
            gravity: [0.0, 0.0, -9.81],
        }
    }

    #[test]
    fn a_pendulum_has_the_closed_form() {
        // τ = m l² q̈ + m g l sin q: ∂τ/∂q = m g l cos q, ∂τ/∂q̇ = 0,
        // q̈ = (τ − m g l sin q) / (m l²).
        let (m, l, g) = (2.0, 0.5, 9.81);
        let mut r = Reference::new(&pendulum(m, l));
        let (q, qd, qdd, tau) = (0.3, 1.7, -0.4, 1.1);
        let (dq, dqd) = r.inverse_dynamics_derivatives(&[q], &[qd], &[qdd]);
        assert!((dq[(0, 0)] - m * g * l * q.cos()).abs() < 1e-13);
        assert!(dqd[(0, 0)].abs() < 1e-15);
        assert!((r.gravity_derivatives(&[q])[(0, 0)] - m * g * l * q.cos()).abs() < 1e-13);
        let (fq, fqd, ftau) = r.forward_dynamics_derivatives(&[q], &[qd], &[tau]);
        assert!((fq[(0, 0)] + g * q.cos() / l).abs() < 1e-13);
        assert!(fqd[(0, 0)].abs() < 1e-15);
        assert!((ftau[(0, 0)] - 1.0 / (m * l * l)).abs() < 1e-13);
        assert!((r.inverse_mass_matrix(&[q])[(0, 0)] - 1.0 / (m * l * l)).abs() < 1e-13);
    }

    #[test]
    fn a_singular_mass_matrix_gives_non_finite_values_without_panicking() {
        let mut r = Reference::new(&pendulum(0.0, 0.5));
        assert!(r.inverse_mass_matrix(&[0.3]).iter().all(|x| !x.is_finite()));
        let (dq, dqd, dtau) = r.forward_dynamics_derivatives(&[0.3], &[1.0], &[1.0]);
        assert!(dtau.iter().all(|x| !x.is_finite()));
        assert!(dq.iter().chain(dqd.iter()).all(|x| !x.is_finite()));
        // Inverse dynamics derivatives stay defined (zero).
        let (dq, dqd) = r.inverse_dynamics_derivatives(&[0.3], &[1.0], &[1.0]);
        assert_eq!((dq[(0, 0)], dqd[(0, 0)]), (0.0, 0.0));
    }

    #[test]
    #[should_panic(expected = "qd has 1 entries, the model has 2 DoFs")]
    fn a_short_slice_panics_with_a_clear_message() {
        let model = Model::from_urdf_str(URDFS[3].1, "pendulum").unwrap();
        let mut r = Reference::new(&model);
        r.inverse_dynamics_derivatives(&[0.0; 2], &[0.0], &[0.0; 2]);
    }
}
