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
//! Joints in different branches do not couple. Mimic joints add every
//! joint pair's product into their DoFs' entries (so a DoF driving joints
//! `i` and ancestor `j` gets both `(i, j)` and `(j, i)` on its diagonal).

use nalgebra::DMatrix;

use super::kinematics::kinematics_step;
use super::{Data, Reference, SpatialModel, check_len};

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
    if let Some(p) = body.parent {
        let carried = data.parent_from_body[i].act_inertia(&data.composite[i]);
        data.composite[p] += carried;
    }
}

impl Reference {
    /// The mass matrix H(q) by CRBA, left in [`super::Data::mass_matrix`].
    ///
    /// # Panics
    /// If `q.len()` is not the number of DoFs.
    pub fn compute_mass_matrix(&mut self, q: &[f64]) -> &DMatrix<f64> {
        check_len("q", q, self.spatial.dof);
        let Reference { spatial, data, .. } = self;
        for i in 0..spatial.bodies.len() {
            kinematics_step(spatial, data, i, q);
            data.composite[i] = spatial.bodies[i].inertia;
        }
        let mut h = std::mem::take(&mut data.mass_matrix);
        h.fill(0.0);
        for i in (0..spatial.bodies.len()).rev() {
            backward_step(spatial, data, i, &mut h);
        }
        data.mass_matrix = h;
        &data.mass_matrix
    }
}
