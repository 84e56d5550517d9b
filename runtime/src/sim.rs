//! Fixed-step simulation of a robot under a controller.
//!
//! The plant is the generic reference on a [`Model`] — possibly not the one
//! the controller was generated from (see [`scaled_masses`]), which is how
//! robustness to model errors is shown. Torque-controlled plants integrate
//! `q̈ = FD(q, q̇, τ)` with classical RK4 (τ held over the step);
//! velocity-controlled (kinematic) plants integrate `q̇` with explicit Euler.

use crate::{Model, Reference};

/// A simulated robot: state and the plant's dynamics.
#[derive(Clone, Debug)]
pub struct Simulator<const N: usize> {
    plant: Reference,
    /// Joint positions.
    pub q: [f64; N],
    /// Joint velocities.
    pub qd: [f64; N],
    /// Time (s).
    pub t: f64,
    /// Step (s).
    pub dt: f64,
}

impl<const N: usize> Simulator<N> {
    /// A plant from `model` at rest at `q`, stepping by `dt`.
    pub fn new(model: &Model, q: [f64; N], dt: f64) -> Simulator<N> {
        Simulator {
            plant: Reference::new(model),
            q,
            qd: [0.0; N],
            t: 0.0,
            dt,
        }
    }

    /// Joint accelerations of the plant at `(q, q̇)` under `τ`.
    pub fn acceleration(&mut self, q: &[f64; N], qd: &[f64; N], tau: &[f64; N]) -> [f64; N] {
        let a = self.plant.compute_forward_dynamics(q, qd, tau);
        std::array::from_fn(|i| a[i])
    }

    /// One RK4 step under constant torques.
    pub fn step_torque(&mut self, tau: &[f64; N]) {
        let h = self.dt;
        let (q0, v0) = (self.q, self.qd);
        let shift = |x: &[f64; N], d: &[f64; N], s: f64| -> [f64; N] {
            std::array::from_fn(|i| x[i] + s * d[i])
        };
        let a1 = self.acceleration(&q0, &v0, tau);
        let (q1, v1) = (shift(&q0, &v0, h / 2.0), shift(&v0, &a1, h / 2.0));
        let a2 = self.acceleration(&q1, &v1, tau);
        let (q2, v2) = (shift(&q0, &v1, h / 2.0), shift(&v0, &a2, h / 2.0));
        let a3 = self.acceleration(&q2, &v2, tau);
        let (q3, v3) = (shift(&q0, &v2, h), shift(&v0, &a3, h));
        let a4 = self.acceleration(&q3, &v3, tau);
        for i in 0..N {
            self.q[i] = q0[i] + h / 6.0 * (v0[i] + 2.0 * v1[i] + 2.0 * v2[i] + v3[i]);
            self.qd[i] = v0[i] + h / 6.0 * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i]);
        }
        self.t += h;
    }

    /// One kinematic step: the joints follow the commanded velocities exactly.
    pub fn step_velocity(&mut self, qd: &[f64; N]) {
        for i in 0..N {
            self.q[i] += self.dt * qd[i];
        }
        self.qd = *qd;
        self.t += self.dt;
    }
}

/// `model` with every body's mass and rotational inertia multiplied by
/// `factor` (centres of mass unchanged): a plant heavier or lighter than the
/// model a controller was generated from.
pub fn scaled_masses(model: &Model, factor: f64) -> Model {
    let mut m = model.clone();
    for j in &mut m.joints {
        j.body.mass *= factor;
        for row in &mut j.body.inertia {
            for x in row {
                *x *= factor;
            }
        }
    }
    m
}
