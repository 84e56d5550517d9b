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
//!
//! A moving base is the parent of the root bodies: its pose `world ← base`
//! comes first ([`super::BaseBody::world_from_base`]), its velocity is
//! `v_B = Σ S_B,k v[k]` (base frame), its Jacobian columns are its subspace
//! columns moved to the world like a joint's, and its spatial acceleration
//! at v̇ = 0 is zero (`S_B` is constant in the base frame and
//! `v_B × S_B v = v_B × v_B = 0`), so that the classical acceleration of the
//! base origin is `R (ω × v)`.

use nalgebra::{Matrix6xX, Vector3, Vector6};

use super::spatial::Motion;
use super::{Data, Reference, SpatialModel, Transform};

/// Forward-kinematics step of the base: `world ← base`.
pub(super) fn base_kinematics_step(model: &SpatialModel, data: &mut Data, q: &[f64]) {
    data.base.world_from_base = model.base.world_from_base(q);
}

/// Velocity step of the base: `v_B = Σₖ S_B,k v[k]` (base frame).
pub(super) fn base_velocity_step(model: &SpatialModel, data: &mut Data, qd: &[f64]) {
    data.base.v = model.base.velocity(qd);
}

/// Forward-kinematics step of body `i`: `parent ← i` and `world ← i`.
/// A root body of a moving base needs [`base_kinematics_step`] first.
pub(super) fn kinematics_step(model: &SpatialModel, data: &mut Data, i: usize, q: &[f64]) {
    let body = &model.bodies[i];
    data.parent_from_body[i] = body.parent_from_body(q);
    data.world_from_body[i] = match body.parent {
        Some(p) => data.world_from_body[p].compose(&data.parent_from_body[i]),
        None if model.base.is_moving() => {
            data.base.world_from_base.compose(&data.parent_from_body[i])
        }
        None => data.parent_from_body[i],
    };
}

/// Velocity step of body `i` (body frame): `vᵢ = ⁱX_parent v_parent + Sᵢ q̇[dᵢ]`.
/// Needs `data.parent_from_body[i]` (and, for a root body of a moving base,
/// [`base_velocity_step`]).
pub(super) fn velocity_step(model: &SpatialModel, data: &mut Data, i: usize, qd: &[f64]) {
    let body = &model.bodies[i];
    let joint_velocity = body.subspace * qd[body.dof];
    data.v[i] = match body.parent {
        Some(p) => data.parent_from_body[i].inv_act_motion(&data.v[p]) + joint_velocity,
        None if model.base.is_moving() => {
            data.parent_from_body[i].inv_act_motion(&data.base.v) + joint_velocity
        }
        None => joint_velocity,
    };
}

impl Reference {
    /// Forward kinematics: leaves `parent ← body` and `world ← body` of every
    /// body in [`super::Data::world_from_body`] (and `world ← base` in
    /// [`super::BaseData::world_from_base`]) and returns them.
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn compute_forward_kinematics(&mut self, q: &[f64]) -> &[Transform] {
        self.spatial.check_q(q);
        base_kinematics_step(&self.spatial, &mut self.data, q);
        for i in 0..self.spatial.bodies.len() {
            kinematics_step(&self.spatial, &mut self.data, i, q);
        }
        &self.data.world_from_body
    }

    /// Pose `world ← frame` of frame `frame`, with its rotation matrix exact
    /// (no quaternion round trip as in [`Reference::frame_pose`]).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or `frame` is not a frame index.
    pub fn frame_transform(&mut self, q: &[f64], frame: usize) -> Transform {
        self.compute_forward_kinematics(q);
        self.frame_from_data(frame)
    }

    /// `world ← frame` from the body poses already in the workspace.
    fn frame_from_data(&self, frame: usize) -> Transform {
        let attachment = &self.spatial.frames[frame];
        match attachment.body {
            Some(b) => self.data.world_from_body[b].compose(&attachment.placement),
            None if self.spatial.base.is_moving() => self
                .data
                .base
                .world_from_base
                .compose(&attachment.placement),
            None => attachment.placement,
        }
    }

    /// The frame Jacobian (see [`Reference::jacobian`]), left in
    /// [`super::Data::jacobian`].
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or `frame` is not a frame index.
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
        for (k, s) in spatial.base.subspace.iter().enumerate() {
            let s = data.base.world_from_base.act_motion(s);
            let column = stack(&(s.linear + s.angular.cross(&point)), &s.angular);
            data.jacobian.set_column(k, &column);
        }
        &data.jacobian
    }

    /// The drift J̇q̇ (see [`Reference::jdot_qd`]), left in [`super::Data::jdot_qd`].
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`], `qd.len()` not
    /// [`Reference::nv`] or `frame` is not a frame index.
    pub fn compute_jdot_qd(&mut self, q: &[f64], qd: &[f64], frame: usize) -> &Vector6<f64> {
        self.spatial.check_q(q);
        self.spatial.check_v("qd", qd);
        let Reference { spatial, data, .. } = self;
        base_kinematics_step(spatial, data, q);
        base_velocity_step(spatial, data, qd);
        data.base.a = Motion::zero();
        for i in 0..spatial.bodies.len() {
            kinematics_step(spatial, data, i, q);
            velocity_step(spatial, data, i, qd);
            drift_acceleration_step(spatial, data, i, qd);
        }
        let attachment = &spatial.frames[frame];
        let (v, a, rotation) = match attachment.body {
            None if !spatial.base.is_moving() => {
                data.jdot_qd = Vector6::zeros();
                return &data.jdot_qd;
            }
            None => (
                &data.base.v,
                &data.base.a,
                &data.base.world_from_base.rotation,
            ),
            Some(b) => (&data.v[b], &data.a[b], &data.world_from_body[b].rotation),
        };
        let r = attachment.placement.translation;
        let point_velocity = v.linear + v.angular.cross(&r);
        let linear = a.linear + a.angular.cross(&r) + v.angular.cross(&point_velocity);
        data.jdot_qd = stack(&(rotation * linear), &(rotation * a.angular));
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
        // The base's acceleration at v̇ = 0 is zero (see the module docs).
        None => Motion::zero(),
    };
    data.a[i] = inherited + data.velocity_product[i];
}

/// `[top; bottom]`.
fn stack(top: &Vector3<f64>, bottom: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(top.x, top.y, top.z, bottom.x, bottom.y, bottom.z)
}
