//! Centre of mass and the centroidal momentum map (Orin & Goswami's A_g).
//!
//! * **Centre of mass**: `c = Σᵢ mᵢ cᵢ / Σᵢ mᵢ`, `cᵢ` each body's centre of
//!   mass in the world (forward kinematics applied to its first moment),
//!   over the moving bodies and a moving base body. A fixed base body is
//!   left out, as in Pinocchio's `centerOfMass` (it does not move with q).
//!   No moving mass gives NaN.
//! * **Centroidal map**: the momentum of the whole robot about `c`, world
//!   axes, is `h_G = A_g v`. Moving a unit rate of joint `j` (subspace `Sⱼ`
//!   in the world frame) moves the subtree of its body rigidly, whose
//!   momentum about the world origin is `Icⱼ Sⱼ` (`Icⱼ` the world-frame
//!   composite inertia of the subtree). Its column is that momentum with the
//!   moment moved to the centre of mass, `[f; n − c × f]`. A moving base
//!   moves the whole robot: its columns are `Ic_B S_B,k` in the same way.
//!   Mimic joints add their columns into their DoF's.
//!
//! * **Forward pass**: kinematics, world-frame inertias and subspaces.
//! * **Backward pass**: composites into the parents', then the columns.

use nalgebra::{Matrix6xX, Vector3, Vector6};

use super::kinematics::{base_kinematics_step, kinematics_step};
use super::spatial::{Force, Motion};
use super::{Reference, SpatialInertia};

/// `[f; n − c × f]`: a momentum about the world origin, about `c` instead.
fn about(momentum: &Force, c: &Vector3<f64>) -> Vector6<f64> {
    let f = momentum.linear;
    let n = momentum.angular - c.cross(&f);
    Vector6::new(f.x, f.y, f.z, n.x, n.y, n.z)
}

impl Reference {
    /// The centre of mass, left in [`super::Data::com`] (also leaves every
    /// body's world-frame inertia in `world_composite`, before summing).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn compute_center_of_mass(&mut self, q: &[f64]) -> &Vector3<f64> {
        self.spatial.check_q(q);
        let Reference { spatial, data, .. } = self;
        base_kinematics_step(spatial, data, q);
        let mut total = SpatialInertia::zero();
        if spatial.base.is_moving() {
            data.base.world_composite =
                data.base.world_from_base.act_inertia(&spatial.base.inertia);
            total += data.base.world_composite;
        }
        for i in 0..spatial.bodies.len() {
            kinematics_step(spatial, data, i, q);
            data.world_composite[i] =
                data.world_from_body[i].act_inertia(&spatial.bodies[i].inertia);
            total += data.world_composite[i];
        }
        data.com = total.first_moment / total.mass;
        &data.com
    }

    /// The centre of mass `c(q)` of the robot, world frame (see the module
    /// `centroidal.rs`: a fixed base body is left out, a moving one counts).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn center_of_mass(&mut self, q: &[f64]) -> Vector3<f64> {
        *self.compute_center_of_mass(q)
    }

    /// The centroidal momentum map A_g, left in [`super::Data::centroidal_map`]
    /// (also leaves the centre of mass in `com`).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn compute_centroidal_map(&mut self, q: &[f64]) -> &Matrix6xX<f64> {
        self.compute_center_of_mass(q);
        let Reference { spatial, data, .. } = self;
        let c = data.com;
        data.centroidal_map.fill(0.0);
        for i in (0..spatial.bodies.len()).rev() {
            let body = &spatial.bodies[i];
            let composite = data.world_composite[i];
            let s: Motion = data.world_from_body[i].act_motion(&body.subspace);
            let column = about(&composite.apply(&s), &c);
            let mut target = data.centroidal_map.column_mut(body.dof);
            target += column;
            match body.parent {
                Some(p) => data.world_composite[p] += composite,
                None if spatial.base.is_moving() => data.base.world_composite += composite,
                None => {}
            }
        }
        for (k, s) in spatial.base.subspace.iter().enumerate() {
            let s = data.base.world_from_base.act_motion(s);
            let column = about(&data.base.world_composite.apply(&s), &c);
            data.centroidal_map.set_column(k, &column);
        }
        &data.centroidal_map
    }

    /// The centroidal momentum map A_g(q), 6 x nv: `A_g v` is the linear
    /// momentum, then the angular momentum about the centre of mass, of the
    /// whole robot, world axes (Pinocchio `computeCentroidalMap`). Its base
    /// columns times the base velocity are the momentum of the robot moved
    /// rigidly with the base.
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn centroidal_map(&mut self, q: &[f64]) -> Matrix6xX<f64> {
        self.compute_centroidal_map(q).clone()
    }
}
