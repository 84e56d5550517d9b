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

use nalgebra::DMatrix;

use super::kinematics::{kinematics_step, velocity_step};
use super::spatial::{Force, Motion};
use super::{Data, Reference, SpatialModel, check_len};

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
    let momentum = inertia.apply(&v);
    let inertia_matrix = inertia.matrix();
    let inertia_rate = v.cross_force_matrix() * inertia_matrix - inertia_matrix * v.cross_matrix();
    data.world_v[i] = v;
    data.world_subspace[i] = s;
    data.world_subspace_dot[i] = v.cross(&s);
    data.world_composite[i] = inertia;
    data.world_coriolis[i] = (inertia_rate + momentum.cross_bar_matrix()) * 0.5;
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
    if let Some(p) = body.parent {
        data.world_composite[p] += composite;
        let bc = data.world_coriolis[k];
        data.world_coriolis[p] += bc;
    }
}

impl Reference {
    /// The Coriolis matrix C(q, q̇), left in [`super::Data::coriolis`].
    ///
    /// # Panics
    /// If a slice's length is not the number of DoFs.
    pub fn compute_coriolis(&mut self, q: &[f64], qd: &[f64]) -> &DMatrix<f64> {
        let n = self.spatial.dof;
        check_len("q", q, n);
        check_len("qd", qd, n);
        let Reference { spatial, data, .. } = self;
        for i in 0..spatial.bodies.len() {
            forward_step(spatial, data, i, q, qd);
        }
        let mut c = std::mem::take(&mut data.coriolis);
        c.fill(0.0);
        for k in (0..spatial.bodies.len()).rev() {
            backward_step(spatial, data, k, &mut c);
        }
        data.coriolis = c;
        &data.coriolis
    }
}
