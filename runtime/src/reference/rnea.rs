//! Recursive Newton–Euler inverse dynamics (Featherstone §5.3), and the
//! gravity and nonlinear-effect vectors it gives with parts switched off.
//!
//! All spatial quantities are in each body's own frame.
//!
//! * **Forward pass** (root to leaves): joint transform, body velocity
//!   `vᵢ = ⁱX_parent v_parent + Sᵢ q̇[dᵢ]`, body acceleration
//!   `aᵢ = ⁱX_parent a_parent + Sᵢ q̈[dᵢ] + vᵢ × Sᵢ q̇[dᵢ]` starting from the
//!   base acceleration `a₀ = −g` (gravity as an upward acceleration of the
//!   world), and the net force needed, `fᵢ = Iᵢ aᵢ + vᵢ ×* Iᵢ vᵢ`.
//! * **Backward pass** (leaves to root): the joint torque is the projection
//!   `τ[dᵢ] += Sᵢᵀ fᵢ`, and the parent carries the child's force,
//!   `f_parent += ᵖX*ᵢ fᵢ`.
//!
//! Setting q̇ = q̈ = 0 leaves g(q); q̈ = 0 leaves C q̇ + g.
//!
//! A moving base is one more body at the root, before the joints: its
//! acceleration is `a_B = ᴮX_world a₀ + S_B v̇_B` (no velocity product, see
//! `kinematics.rs`), its net force `f_B = I_B a_B + v_B ×* I_B v_B`; the root
//! bodies pass their forces to it and its generalised forces are
//! `τ_B = S_Bᵀ f_B`: the wrench `[force; moment]` about the base origin in
//! base axes for a free flyer, `[f_x, f_y, n_z]` for a planar base.

use nalgebra::{DVector, Vector3};

use super::kinematics::{base_kinematics_step, base_velocity_step, kinematics_step, velocity_step};
use super::spatial::{Force, Motion};
use super::{Data, Reference, SpatialModel};

/// Which inputs are present; a missing one is zero.
pub(super) struct Inputs<'a> {
    /// Positions.
    pub(super) q: &'a [f64],
    /// Velocities, `None` for zero.
    pub(super) qd: Option<&'a [f64]>,
    /// Accelerations, `None` for zero.
    pub(super) qdd: Option<&'a [f64]>,
}

/// Forward step of a moving base: pose, velocity, acceleration and net force.
fn base_forward_step(model: &SpatialModel, data: &mut Data, inputs: &Inputs) {
    base_kinematics_step(model, data, inputs.q);
    let base = &model.base;
    let gravity = Motion::new(-model.gravity, Vector3::zeros());
    data.base.a = data.base.world_from_base.inv_act_motion(&gravity);
    if let Some(qdd) = inputs.qdd {
        data.base.a += base.velocity(qdd);
    }
    match inputs.qd {
        Some(qd) => base_velocity_step(model, data, qd),
        None => data.base.v = Motion::zero(),
    }
    let momentum = base.inertia.apply(&data.base.v);
    data.base.f = base.inertia.apply(&data.base.a) + data.base.v.cross_force(&momentum);
}

/// Forward step of body `i`: kinematics, velocity, acceleration and net force.
fn forward_step(model: &SpatialModel, data: &mut Data, i: usize, inputs: &Inputs) {
    kinematics_step(model, data, i, inputs.q);
    let body = &model.bodies[i];
    let inherited = match body.parent {
        Some(p) => data.parent_from_body[i].inv_act_motion(&data.a[p]),
        None if model.base.is_moving() => data.parent_from_body[i].inv_act_motion(&data.base.a),
        None => {
            data.parent_from_body[i].inv_act_motion(&Motion::new(-model.gravity, Vector3::zeros()))
        }
    };
    let mut a = inherited;
    if let Some(qdd) = inputs.qdd {
        a += body.subspace * qdd[body.dof];
    }
    if let Some(qd) = inputs.qd {
        velocity_step(model, data, i, qd);
        a += data.v[i].cross(&(body.subspace * qd[body.dof]));
    } else {
        data.v[i] = Motion::zero();
    }
    data.a[i] = a;
    let momentum = body.inertia.apply(&data.v[i]);
    data.f[i] = body.inertia.apply(&data.a[i]) + data.v[i].cross_force(&momentum);
}

/// Backward step of body `i`: project its force on the joint, pass it to the parent.
fn backward_step(model: &SpatialModel, data: &mut Data, i: usize, tau: &mut DVector<f64>) {
    let body = &model.bodies[i];
    tau[body.dof] += body.subspace.dot(&data.f[i]);
    let carried = data.parent_from_body[i].act_force(&data.f[i]);
    match body.parent {
        Some(p) => data.f[p] += carried,
        None if model.base.is_moving() => data.base.f += carried,
        None => {}
    }
}

/// The base's generalised forces `τ_B = S_Bᵀ f_B` (after every body's backward step).
fn base_backward_step(model: &SpatialModel, f: &Force, tau: &mut DVector<f64>) {
    for (k, s) in model.base.subspace.iter().enumerate() {
        tau[k] = s.dot(f);
    }
}

impl Reference {
    /// Runs both passes and leaves the generalised forces in `data.tau`
    /// (and, per body, `v`, `a` and the force `f` through its joint, which
    /// carries its whole subtree after the backward pass).
    pub(super) fn newton_euler(&mut self, inputs: Inputs) {
        let Reference { spatial, data, .. } = self;
        if spatial.base.is_moving() {
            base_forward_step(spatial, data, &inputs);
        }
        for i in 0..spatial.bodies.len() {
            forward_step(spatial, data, i, &inputs);
        }
        let mut tau = std::mem::take(&mut data.tau);
        tau.fill(0.0);
        for i in (0..spatial.bodies.len()).rev() {
            backward_step(spatial, data, i, &mut tau);
        }
        base_backward_step(spatial, &data.base.f, &mut tau);
        data.tau = tau;
    }

    /// Inverse dynamics τ = H q̈ + C q̇ + g by RNEA, left in [`super::Data::tau`].
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or another slice's length not [`Reference::nv`].
    pub fn compute_inverse_dynamics(
        &mut self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> &DVector<f64> {
        self.spatial.check_q(q);
        self.spatial.check_v("qd", qd);
        self.spatial.check_v("qdd", qdd);
        self.newton_euler(Inputs {
            q,
            qd: Some(qd),
            qdd: Some(qdd),
        });
        &self.data.tau
    }

    /// Gravity torques g(q), left in [`super::Data::gravity`] (also overwrites `tau`).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn compute_gravity(&mut self, q: &[f64]) -> &DVector<f64> {
        self.spatial.check_q(q);
        self.newton_euler(Inputs {
            q,
            qd: None,
            qdd: None,
        });
        self.data.gravity.copy_from(&self.data.tau);
        &self.data.gravity
    }

    /// Nonlinear effects C q̇ + g, left in [`super::Data::nonlinear_effects`]
    /// (also overwrites `tau`).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or `qd.len()` not [`Reference::nv`].
    pub fn compute_nonlinear_effects(&mut self, q: &[f64], qd: &[f64]) -> &DVector<f64> {
        self.spatial.check_q(q);
        self.spatial.check_v("qd", qd);
        self.newton_euler(Inputs {
            q,
            qd: Some(qd),
            qdd: None,
        });
        self.data.nonlinear_effects.copy_from(&self.data.tau);
        &self.data.nonlinear_effects
    }
}
