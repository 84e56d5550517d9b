//! Kinetic and potential energy, body by body.
//!
//! * Kinetic: `T = ½ Σᵢ vᵢ · (Iᵢ vᵢ)`, the body velocities `vᵢ` (own frame)
//!   from the velocity pass and each body's spatial inertia.
//! * Potential: `U = −Σᵢ mᵢ gᵀ cᵢ`, `cᵢ` the body's centre of mass in the
//!   world (`world ← body` applied to its first moment `hᵢ = mᵢ c`); the
//!   fixed base is left out, so a mass at the world origin has `U = 0`.

use super::kinematics::{kinematics_step, velocity_step};
use super::{Reference, check_len};

impl Reference {
    /// Kinetic energy `T(q, q̇)` (J).
    ///
    /// # Panics
    /// If a slice's length is not the number of DoFs.
    pub fn kinetic_energy(&mut self, q: &[f64], qd: &[f64]) -> f64 {
        check_len("q", q, self.spatial.dof);
        check_len("qd", qd, self.spatial.dof);
        let Reference { spatial, data, .. } = self;
        let mut twice = 0.0;
        for i in 0..spatial.bodies.len() {
            kinematics_step(spatial, data, i, q);
            velocity_step(spatial, data, i, qd);
            let momentum = spatial.bodies[i].inertia.apply(&data.v[i]);
            twice += data.v[i].dot(&momentum);
        }
        0.5 * twice
    }

    /// Potential energy `U(q)` in the model's gravity (J), zero for masses
    /// at the root origin: `g(q) = ∂U/∂q`.
    ///
    /// # Panics
    /// If `q.len()` is not the number of DoFs.
    pub fn potential_energy(&mut self, q: &[f64]) -> f64 {
        check_len("q", q, self.spatial.dof);
        let Reference { spatial, data, .. } = self;
        let mut u = 0.0;
        for (i, body) in spatial.bodies.iter().enumerate() {
            kinematics_step(spatial, data, i, q);
            let x = &data.world_from_body[i];
            let inertia = &body.inertia;
            let moment = x.rotation * inertia.first_moment + x.translation * inertia.mass;
            u -= spatial.gravity.dot(&moment);
        }
        u
    }
}
