//! The Christoffel-consistent Coriolis matrix C(q, q̇), by the recursion of
//! Echeandia & Wensing (2021), the algorithm of Pinocchio's
//! `computeCoriolisMatrix`.
//!
//! Everything here is expressed in the **world** frame, where a joint's
//! subspace `Sⱼ` is the Jacobian column of every body below it and its time
//! derivative is `Ṡⱼ = vⱼ × Sⱼ` (`vⱼ` the world-frame velocity of body `j`).
//! With `Iₖ` the world-frame inertia of body `k` (`İₖ = vₖ ×* Iₖ − Iₖ vₖ×`)
//! and `Jₖ` its world-frame Jacobian,
//!
//! ```text
//! H = Σₖ Jₖᵀ Iₖ Jₖ,    C = Σₖ Jₖᵀ (Iₖ J̇ₖ + Bₖ Jₖ),
//! Bₖ = ½ (vₖ ×* Iₖ − Iₖ vₖ×) + ½ (Iₖ vₖ)×̄     where (h)×̄ m = m ×* h.
//! ```
//!
//! `Bₖ + Bₖᵀ = İₖ` gives Ḣ = C + Cᵀ, `Bₖ vₖ = vₖ ×* Iₖ vₖ` gives the bias
//! forces, and this choice of `Bₖ` makes C the Christoffel matrix
//! `Cᵢⱼ = Σₖ Γᵢⱼₖ q̇ₖ`. Summing over bodies by subtrees (composites `Icₖ`,
//! `Bcₖ`), joint pairs `(a, k)` with `a` an ancestor of `k` (or `k` itself)
//! get
//!
//! ```text
//! C[a][k] = Sₐᵀ (Icₖ Ṡₖ + Bcₖ Sₖ)
//! C[k][a] = Ṡₐᵀ (Icₖ Sₖ) + Sₐᵀ (Bcₖᵀ Sₖ)      (a ≠ k)
//! ```
//!
//! and pairs in different branches get nothing.
//!
//! * **Forward pass**: kinematics, body velocities (body frame), then the
//!   world-frame `v`, `S`, `Ṡ`, `I` and `B` of each body.
//! * **Backward pass**, body `k` from the leaves (its composites are
//!   complete): the entries above for every ancestor `a`, then `Ic` and `Bc`
//!   added into the parent's.
//!
//! A moving base is a joint with several columns `S_B` (constant in the
//! base frame, so `Ṡ_B = v_B × S_B` in the world) that is an ancestor of
//! every body: each body's step also pairs its joint with every base
//! column, and last the base block pairs the base columns with each other,
//! `C[a][k] = S_aᵀ (Ic_B Ṡ_k + Bc_B S_k)` for every pair of base columns,
//! `Ic_B`, `Bc_B` the composites of the whole robot.

use nalgebra::DMatrix;

use nalgebra::Matrix6;

use super::kinematics::{base_kinematics_step, base_velocity_step, kinematics_step, velocity_step};
use super::spatial::{Force, Motion, SpatialInertia};
use super::{Data, Reference, SpatialModel};

/// The body Coriolis matrix `B = ½ (v ×* I − I v×) + ½ (I v)×̄` of a body
/// with world-frame inertia `inertia` and velocity `v`.
fn body_coriolis(inertia: &SpatialInertia, v: &Motion) -> Matrix6<f64> {
    let momentum = inertia.apply(v);
    let inertia_matrix = inertia.matrix();
    let inertia_rate = v.cross_force_matrix() * inertia_matrix - inertia_matrix * v.cross_matrix();
    (inertia_rate + momentum.cross_bar_matrix()) * 0.5
}

/// Forward step of a moving base: its world-frame velocity, subspace
/// columns, their derivatives, inertia and body Coriolis matrix.
fn base_forward_step(model: &SpatialModel, data: &mut Data, q: &[f64], qd: &[f64]) {
    base_kinematics_step(model, data, q);
    base_velocity_step(model, data, qd);
    let world = data.base.world_from_base;
    let v = world.act_motion(&data.base.v);
    for (k, s) in model.base.subspace.iter().enumerate() {
        let s = world.act_motion(s);
        data.base.world_subspace[k] = s;
        data.base.world_subspace_dot[k] = v.cross(&s);
    }
    let inertia = world.act_inertia(&model.base.inertia);
    data.base.world_v = v;
    data.base.world_composite = inertia;
    data.base.world_coriolis = body_coriolis(&inertia, &v);
}

/// Forward step of body `i`: its world-frame velocity, subspace, subspace
/// derivative, inertia and body Coriolis matrix.
fn forward_step(model: &SpatialModel, data: &mut Data, i: usize, q: &[f64], qd: &[f64]) {
    kinematics_step(model, data, i, q);
    velocity_step(model, data, i, qd);
    let body = &model.bodies[i];
    let world = data.world_from_body[i];
    let v = world.act_motion(&data.v[i]);
    let s = world.act_motion(&body.subspace);
    let inertia = world.act_inertia(&body.inertia);
    data.world_v[i] = v;
    data.world_subspace[i] = s;
    data.world_subspace_dot[i] = v.cross(&s);
    data.world_composite[i] = inertia;
    data.world_coriolis[i] = body_coriolis(&inertia, &v);
}

/// Backward step of body `k`: the entries of C pairing joint `k` with itself
/// and its ancestors, then its composites into the parent's.
fn backward_step(model: &SpatialModel, data: &mut Data, k: usize, c: &mut DMatrix<f64>) {
    let body = &model.bodies[k];
    let dk = body.dof;
    let (s, s_dot) = (data.world_subspace[k], data.world_subspace_dot[k]);
    let composite = data.world_composite[k];
    let b = &data.world_coriolis[k];
    // Rate of change of the subtree's momentum caused by q̇[k] (column k).
    let column_force = composite.apply(&s_dot) + Force::from_vector(&(b * s.to_vector()));
    // Momentum of the subtree per unit q̇[k], and Bcᵀ S (row k).
    let momentum = composite.apply(&s);
    let b_transpose_s = Force::from_vector(&(b.transpose() * s.to_vector()));
    for a in model.ancestors(Some(k)) {
        let da = model.bodies[a].dof;
        let s_a: &Motion = &data.world_subspace[a];
        c[(da, dk)] += s_a.dot(&column_force);
        if a != k {
            c[(dk, da)] += data.world_subspace_dot[a].dot(&momentum) + s_a.dot(&b_transpose_s);
        }
    }
    if model.base.is_moving() {
        for (a, (s_a, s_a_dot)) in data
            .base
            .world_subspace
            .iter()
            .zip(&data.base.world_subspace_dot)
            .enumerate()
        {
            c[(a, dk)] += s_a.dot(&column_force);
            c[(dk, a)] += s_a_dot.dot(&momentum) + s_a.dot(&b_transpose_s);
        }
    }
    let bc = data.world_coriolis[k];
    match body.parent {
        Some(p) => {
            data.world_composite[p] += composite;
            data.world_coriolis[p] += bc;
        }
        None if model.base.is_moving() => {
            data.base.world_composite += composite;
            data.base.world_coriolis += bc;
        }
        None => {}
    }
}

/// The base block: every pair of base columns (after every body's backward step).
fn base_backward_step(data: &Data, c: &mut DMatrix<f64>) {
    let base = &data.base;
    for (k, (s_k, s_k_dot)) in base
        .world_subspace
        .iter()
        .zip(&base.world_subspace_dot)
        .enumerate()
    {
        let column_force = base.world_composite.apply(s_k_dot)
            + Force::from_vector(&(base.world_coriolis * s_k.to_vector()));
        for (a, s_a) in base.world_subspace.iter().enumerate() {
            c[(a, k)] = s_a.dot(&column_force);
        }
    }
}

impl Reference {
    /// The Coriolis matrix C(q, q̇), left in [`super::Data::coriolis`].
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or `qd.len()` not [`Reference::nv`].
    pub fn compute_coriolis(&mut self, q: &[f64], qd: &[f64]) -> &DMatrix<f64> {
        self.spatial.check_q(q);
        self.spatial.check_v("qd", qd);
        let Reference { spatial, data, .. } = self;
        if spatial.base.is_moving() {
            base_forward_step(spatial, data, q, qd);
        }
        for i in 0..spatial.bodies.len() {
            forward_step(spatial, data, i, q, qd);
        }
        let mut c = std::mem::take(&mut data.coriolis);
        c.fill(0.0);
        for k in (0..spatial.bodies.len()).rev() {
            backward_step(spatial, data, k, &mut c);
        }
        base_backward_step(data, &mut c);
        data.coriolis = c;
        &data.coriolis
    }
}
