//! Kinetic and potential energy, body by body.
//!
//! * Kinetic: `T = ½ Σᵢ vᵢ · (Iᵢ vᵢ)`, the body velocities `vᵢ` (own frame)
//!   from the velocity pass and each body's spatial inertia.
//! * Potential: `U = −Σᵢ mᵢ gᵀ cᵢ`, `cᵢ` the body's centre of mass in the
//!   world (`world ← body` applied to its first moment `hᵢ = mᵢ c`); the
//!   fixed base is left out, so a mass at the world origin has `U = 0`.
//!
//! A moving base body counts like any other body: `½ v_B · I_B v_B` and
//! `−m_B gᵀ c_B` are added.

use super::kinematics::{base_kinematics_step, base_velocity_step, kinematics_step, velocity_step};
use super::spatial::{SpatialInertia, Transform};
use super::{Reference, SpatialModel};

/// `−gᵀ (m c)` of a body with inertia `inertia` at pose `x` (world ← body).
fn potential(model: &SpatialModel, x: &Transform, inertia: &SpatialInertia) -> f64 {
    let moment = x.rotation * inertia.first_moment + x.translation * inertia.mass;
    -model.gravity.dot(&moment)
}

impl Reference {
    /// Kinetic energy `T(q, q̇)` (J).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or `qd.len()` not [`Reference::nv`].
    pub fn kinetic_energy(&mut self, q: &[f64], qd: &[f64]) -> f64 {
        self.spatial.check_q(q);
        self.spatial.check_v("qd", qd);
        let Reference { spatial, data, .. } = self;
        let mut twice = 0.0;
        if spatial.base.is_moving() {
            base_kinematics_step(spatial, data, q);
            base_velocity_step(spatial, data, qd);
            let momentum = spatial.base.inertia.apply(&data.base.v);
            twice += data.base.v.dot(&momentum);
        }
        for i in 0..spatial.bodies.len() {
            kinematics_step(spatial, data, i, q);
            velocity_step(spatial, data, i, qd);
            let momentum = spatial.bodies[i].inertia.apply(&data.v[i]);
            twice += data.v[i].dot(&momentum);
        }
        0.5 * twice
    }

    /// Potential energy `U(q)` in the model's gravity (J), zero for masses
    /// at the world origin: `g(q) = ∂U/∂q` (for a moving base, the base part
    /// of g is the derivative along its velocity directions, `q ⊕ ε eₖ`).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn potential_energy(&mut self, q: &[f64]) -> f64 {
        self.spatial.check_q(q);
        let Reference { spatial, data, .. } = self;
        let mut u = 0.0;
        if spatial.base.is_moving() {
            base_kinematics_step(spatial, data, q);
            u += potential(spatial, &data.base.world_from_base, &spatial.base.inertia);
        }
        for (i, body) in spatial.bodies.iter().enumerate() {
            kinematics_step(spatial, data, i, q);
            u += potential(spatial, &data.world_from_body[i], &body.inertia);
        }
        u
    }
}
