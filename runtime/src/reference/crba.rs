//! The joint-space mass matrix by the composite rigid body algorithm
//! (Featherstone §6.2).
//!
//! * **Forward pass**: joint transforms `parent ← body`.
//! * **Backward pass**, body `i` from the leaves: the composite inertia of
//!   its subtree `Icᵢ` (body frame) is complete, so the force that moves the
//!   whole subtree with a unit rate of joint `i` is `F = Icᵢ Sᵢ`. Then
//!   `H[dᵢ][dᵢ] += Sᵢᵀ F`, and for each ancestor `j` (moving `F` into `j`'s
//!   frame on the way) `H[dᵢ][dⱼ]` and `H[dⱼ][dᵢ]` receive `Sⱼᵀ F`. Finally
//!   `Ic_parent += ᵖXᵢ Icᵢ`.
//!
//! A moving base is the last ancestor of every body: `F` moved into the base
//! frame gives `H[B][dᵢ] = S_Bᵀ F`, and once every body has passed its
//! composite to the base, the base block is `H[B][B] = S_Bᵀ Ic_B S_B` with
//! `Ic_B` the inertia of the whole robot in the base frame.
//!
//! Joints in different branches do not couple. Mimic joints add every
//! joint pair's product into their DoFs' entries (so a DoF driving joints
//! `i` and ancestor `j` gets both `(i, j)` and `(j, i)` on its diagonal).

use nalgebra::DMatrix;

use super::kinematics::{base_kinematics_step, kinematics_step};
use super::{Data, Reference, SpatialModel};

/// Backward step of body `i`: its column of H, then its composite inertia
/// into the parent's.
fn backward_step(model: &SpatialModel, data: &mut Data, i: usize, h: &mut DMatrix<f64>) {
    let body = &model.bodies[i];
    let di = body.dof;
    let mut force = data.composite[i].apply(&body.subspace);
    h[(di, di)] += body.subspace.dot(&force);
    let mut j = i;
    while let Some(p) = model.bodies[j].parent {
        force = data.parent_from_body[j].act_force(&force);
        j = p;
        let dj = model.bodies[j].dof;
        let entry = model.bodies[j].subspace.dot(&force);
        h[(di, dj)] += entry;
        h[(dj, di)] += entry;
    }
    if model.base.is_moving() {
        // `j` is the root body of `i`'s branch: into the base frame.
        force = data.parent_from_body[j].act_force(&force);
        for (k, s) in model.base.subspace.iter().enumerate() {
            let entry = s.dot(&force);
            h[(di, k)] += entry;
            h[(k, di)] += entry;
        }
    }
    match body.parent {
        Some(p) => {
            let carried = data.parent_from_body[i].act_inertia(&data.composite[i]);
            data.composite[p] += carried;
        }
        None if model.base.is_moving() => {
            let carried = data.parent_from_body[i].act_inertia(&data.composite[i]);
            data.base.composite += carried;
        }
        None => {}
    }
}

/// The base block `H[B][B] = S_Bᵀ Ic_B S_B` (after every body's backward step).
fn base_step(model: &SpatialModel, data: &Data, h: &mut DMatrix<f64>) {
    for (k, sk) in model.base.subspace.iter().enumerate() {
        let force = data.base.composite.apply(sk);
        for (a, sa) in model.base.subspace.iter().enumerate() {
            h[(a, k)] = sa.dot(&force);
        }
    }
}

impl Reference {
    /// The mass matrix H(q) by CRBA, left in [`super::Data::mass_matrix`].
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn compute_mass_matrix(&mut self, q: &[f64]) -> &DMatrix<f64> {
        self.spatial.check_q(q);
        let Reference { spatial, data, .. } = self;
        base_kinematics_step(spatial, data, q);
        data.base.composite = spatial.base.inertia;
        for i in 0..spatial.bodies.len() {
            kinematics_step(spatial, data, i, q);
            data.composite[i] = spatial.bodies[i].inertia;
        }
        let mut h = std::mem::take(&mut data.mass_matrix);
        h.fill(0.0);
        for i in (0..spatial.bodies.len()).rev() {
            backward_step(spatial, data, i, &mut h);
        }
        base_step(spatial, data, &mut h);
        data.mass_matrix = h;
        &data.mass_matrix
    }
}
