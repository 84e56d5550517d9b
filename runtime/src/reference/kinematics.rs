//! Forward kinematics, frame Jacobian and drift J̇q̇.
//!
//! * **Forward kinematics** (one forward pass): `parent ← body` is the joint
//!   placement times the joint's own motion, and `world ← body` =
//!   `world ← parent` · `parent ← body`. A frame's pose is its body's pose
//!   times its placement.
//! * **Jacobian**: the velocity of body `b` is Σ over its ancestors `j` of
//!   `Sⱼ q̇[dⱼ]`; with `Sⱼ` moved to the world frame (`(u, ω)`, linear part at
//!   the world origin) the velocity of the point `p` is `u + ω × p`. Column
//!   `dⱼ` therefore receives `[u + ω × p; ω]` for every ancestor joint.
//! * **J̇q̇**: the body accelerations at q̈ = 0 without gravity,
//!   `aᵢ = ⁱX_parent a_parent + vᵢ × Sᵢ q̇[dᵢ]` (body frames), give the
//!   classical acceleration of a body-fixed point `r`:
//!   `a_lin + ω̇ × r + ω × (v_lin + ω × r)`, rotated to world axes.

use nalgebra::{Matrix6xX, Vector3, Vector6};

use super::spatial::Motion;
use super::{Data, Reference, SpatialModel, Transform, check_len};

/// Forward-kinematics step of body `i`: `parent ← i` and `world ← i`.
pub(super) fn kinematics_step(model: &SpatialModel, data: &mut Data, i: usize, q: &[f64]) {
    let body = &model.bodies[i];
    data.parent_from_body[i] = body.parent_from_body(q);
    data.world_from_body[i] = match body.parent {
        Some(p) => data.world_from_body[p].compose(&data.parent_from_body[i]),
        None => data.parent_from_body[i],
    };
}

/// Velocity step of body `i` (body frame): `vᵢ = ⁱX_parent v_parent + Sᵢ q̇[dᵢ]`.
/// Needs `data.parent_from_body[i]`.
pub(super) fn velocity_step(model: &SpatialModel, data: &mut Data, i: usize, qd: &[f64]) {
    let body = &model.bodies[i];
    let joint_velocity = body.subspace * qd[body.dof];
    data.v[i] = match body.parent {
        Some(p) => data.parent_from_body[i].inv_act_motion(&data.v[p]) + joint_velocity,
        None => joint_velocity,
    };
}

impl Reference {
    /// Forward kinematics: leaves `parent ← body` and `world ← body` of every
    /// body in [`super::Data::world_from_body`] and returns them.
    ///
    /// # Panics
    /// If `q.len()` is not the number of DoFs.
    pub fn compute_forward_kinematics(&mut self, q: &[f64]) -> &[Transform] {
        check_len("q", q, self.spatial.dof);
        for i in 0..self.spatial.bodies.len() {
            kinematics_step(&self.spatial, &mut self.data, i, q);
        }
        &self.data.world_from_body
    }

    /// Pose `world ← frame` of frame `frame`, with its rotation matrix exact
    /// (no quaternion round trip as in [`Reference::frame_pose`]).
    ///
    /// # Panics
    /// If `q.len()` is not the number of DoFs or `frame` is not a frame index.
    pub fn frame_transform(&mut self, q: &[f64], frame: usize) -> Transform {
        self.compute_forward_kinematics(q);
        self.frame_from_data(frame)
    }

    /// `world ← frame` from the body poses already in the workspace.
    fn frame_from_data(&self, frame: usize) -> Transform {
        let attachment = &self.spatial.frames[frame];
        match attachment.body {
            Some(b) => self.data.world_from_body[b].compose(&attachment.placement),
            None => attachment.placement,
        }
    }

    /// The frame Jacobian (see [`Reference::jacobian`]), left in
    /// [`super::Data::jacobian`].
    ///
    /// # Panics
    /// If `q.len()` is not the number of DoFs or `frame` is not a frame index.
    pub fn compute_jacobian(&mut self, q: &[f64], frame: usize) -> &Matrix6xX<f64> {
        self.compute_forward_kinematics(q);
        let point = self.frame_from_data(frame).translation;
        let Reference { spatial, data, .. } = self;
        data.jacobian.fill(0.0);
        for j in spatial.ancestors(spatial.frames[frame].body) {
            let s = data.world_from_body[j].act_motion(&spatial.bodies[j].subspace);
            let column = stack(&(s.linear + s.angular.cross(&point)), &s.angular);
            let mut target = data.jacobian.column_mut(spatial.bodies[j].dof);
            target += column;
        }
        &data.jacobian
    }

    /// The drift J̇q̇ (see [`Reference::jdot_qd`]), left in [`super::Data::jdot_qd`].
    ///
    /// # Panics
    /// If a slice's length is not the number of DoFs or `frame` is not a frame index.
    pub fn compute_jdot_qd(&mut self, q: &[f64], qd: &[f64], frame: usize) -> &Vector6<f64> {
        check_len("q", q, self.spatial.dof);
        check_len("qd", qd, self.spatial.dof);
        let Reference { spatial, data, .. } = self;
        for i in 0..spatial.bodies.len() {
            kinematics_step(spatial, data, i, q);
            velocity_step(spatial, data, i, qd);
            drift_acceleration_step(spatial, data, i, qd);
        }
        let attachment = &spatial.frames[frame];
        data.jdot_qd = match attachment.body {
            None => Vector6::zeros(),
            Some(b) => {
                let r = attachment.placement.translation;
                let (v, a) = (&data.v[b], &data.a[b]);
                let point_velocity = v.linear + v.angular.cross(&r);
                let linear = a.linear + a.angular.cross(&r) + v.angular.cross(&point_velocity);
                let rotation = &data.world_from_body[b].rotation;
                stack(&(rotation * linear), &(rotation * a.angular))
            }
        };
        &data.jdot_qd
    }
}

/// Acceleration step at q̈ = 0 without gravity (body frame):
/// `aᵢ = ⁱX_parent a_parent + vᵢ × Sᵢ q̇[dᵢ]`. Needs the velocity step.
fn drift_acceleration_step(model: &SpatialModel, data: &mut Data, i: usize, qd: &[f64]) {
    let body = &model.bodies[i];
    data.velocity_product[i] = data.v[i].cross(&(body.subspace * qd[body.dof]));
    let inherited = match body.parent {
        Some(p) => data.parent_from_body[i].inv_act_motion(&data.a[p]),
        None => Motion::zero(),
    };
    data.a[i] = inherited + data.velocity_product[i];
}

/// `[top; bottom]`.
fn stack(top: &Vector3<f64>, bottom: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(top.x, top.y, top.z, bottom.x, bottom.y, bottom.z)
}
