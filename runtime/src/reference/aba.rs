//! Forward dynamics q̈ = H⁻¹ (τ − C q̇ − g) by the articulated body algorithm
//! (Featherstone §7.3), or by a Cholesky solve for models with mimic joints.
//!
//! ABA, all quantities in body frames:
//!
//! * **Pass 1** (root to leaves): kinematics, velocity `vᵢ`, velocity-product
//!   acceleration `cᵢ = vᵢ × Sᵢ q̇[dᵢ]`, and the body alone as its
//!   articulated inertia `IAᵢ = Iᵢ` with bias force `pAᵢ = vᵢ ×* Iᵢ vᵢ`.
//! * **Pass 2** (leaves to root): `Uᵢ = IAᵢ Sᵢ`, `Dᵢ = Sᵢᵀ Uᵢ`,
//!   `uᵢ = τ[dᵢ] − Sᵢᵀ pAᵢ`; the parent receives the inertia the body
//!   presents through a free joint, `Ia = IAᵢ − Uᵢ Uᵢᵀ / Dᵢ`, and bias
//!   `pa = pAᵢ + Ia cᵢ + Uᵢ uᵢ / Dᵢ`, both moved to its frame.
//! * **Pass 3** (root to leaves): from the base acceleration `a₀ = −g`,
//!   `a' = ⁱX_parent a_parent + cᵢ`, `q̈[dᵢ] = (uᵢ − Uᵢᵀ a') / Dᵢ`,
//!   `aᵢ = a' + Sᵢ q̈[dᵢ]`.
//!
//! A moving base is the root of the articulated tree, a joint with
//! several columns `S_B` (constant in the base frame): pass 1 starts with
//! its velocity, inertia `IA_B = I_B` and bias `pA_B = v_B ×* I_B v_B`; pass 2
//! ends with the whole robot articulated at the base; pass 3 starts by
//! solving the base's `D v̇_B = u − Uᵀ a'` with `U = IA_B S_B`, `D = S_Bᵀ U`,
//! `u = τ_B − S_Bᵀ pA_B` and `a' = ᴮX_world a₀` (by Cholesky of `D`, 6 x 6 for
//! a free flyer, 3 x 3 planar), and `a_B = a' + S_B v̇_B` is the root bodies'
//! parent acceleration.
//!
//! ABA gives each joint its own acceleration; a mimic joint shares its DoF's,
//! a constraint ABA cannot express. Then H (CRBA) and C q̇ + g (RNEA) are
//! computed and `H q̈ = τ − C q̇ − g` is solved by an in-place Cholesky
//! factorisation. A singular H gives non-finite values, never a panic.

use nalgebra::{DMatrix, DVector, Matrix6, Vector3};

use super::kinematics::{base_kinematics_step, base_velocity_step, kinematics_step, velocity_step};
use super::spatial::{Force, Motion};
use super::{Data, Reference, SpatialModel};

/// Pass 1 for a moving base.
fn base_velocity_pass_step(model: &SpatialModel, data: &mut Data, q: &[f64], qd: &[f64]) {
    base_kinematics_step(model, data, q);
    base_velocity_step(model, data, qd);
    let inertia = &model.base.inertia;
    data.base.articulated = inertia.matrix();
    data.base.articulated_bias = data.base.v.cross_force(&inertia.apply(&data.base.v));
}

/// Pass 3 for a moving base: `v̇_B` into `qdd`, `a_B` into `data.base.a`.
fn base_acceleration_step(model: &SpatialModel, data: &mut Data, tau: &[f64], qdd: &mut [f64]) {
    let base = &mut data.base;
    let gravity = Motion::new(-model.gravity, Vector3::zeros());
    let a = base.world_from_base.inv_act_motion(&gravity);
    let columns = &model.base.subspace;
    for (k, sk) in columns.iter().enumerate() {
        let u = Force::from_vector(&(base.articulated * sk.to_vector()));
        for (r, sr) in columns.iter().enumerate() {
            base.aba_d[(r, k)] = sr.dot(&u);
        }
        base.aba_u[k] = tau[k] - sk.dot(&base.articulated_bias) - a.dot(&u);
    }
    base.a = a;
    if cholesky_factor(&base.aba_d, &mut base.aba_factor) {
        cholesky_substitute(&base.aba_factor, base.aba_u.as_mut_slice());
    } else {
        base.aba_u.fill(f64::NAN);
    }
    for (k, sk) in columns.iter().enumerate() {
        qdd[k] = base.aba_u[k];
        base.a += *sk * base.aba_u[k];
    }
}

/// Pass 1 for body `i`.
fn velocity_pass_step(model: &SpatialModel, data: &mut Data, i: usize, q: &[f64], qd: &[f64]) {
    kinematics_step(model, data, i, q);
    velocity_step(model, data, i, qd);
    let body = &model.bodies[i];
    data.velocity_product[i] = data.v[i].cross(&(body.subspace * qd[body.dof]));
    data.articulated[i] = body.inertia.matrix();
    data.articulated_bias[i] = data.v[i].cross_force(&body.inertia.apply(&data.v[i]));
}

/// Pass 2 for body `i`.
fn articulated_inertia_step(model: &SpatialModel, data: &mut Data, i: usize, tau: &[f64]) {
    let body = &model.bodies[i];
    let s = body.subspace.to_vector();
    let inertia = data.articulated[i];
    let u_vec = inertia * s;
    let d = s.dot(&u_vec);
    let u = tau[body.dof] - body.subspace.dot(&data.articulated_bias[i]);
    data.aba_u[i] = u_vec;
    data.aba_d[i] = d;
    data.aba_tau[i] = u;
    // The root bodies of a fixed base pass nothing on.
    if body.parent.is_none() && !model.base.is_moving() {
        return;
    }
    let passed: Matrix6<f64> = inertia - u_vec * u_vec.transpose() / d;
    let bias = data.articulated_bias[i].to_vector()
        + passed * data.velocity_product[i].to_vector()
        + u_vec * (u / d);
    let x = &data.parent_from_body[i];
    let xf = x.force_matrix();
    let carried_inertia = xf * passed * xf.transpose();
    let carried = x.act_force(&Force::from_vector(&bias));
    match body.parent {
        Some(p) => {
            data.articulated[p] += carried_inertia;
            data.articulated_bias[p] += carried;
        }
        None => {
            data.base.articulated += carried_inertia;
            data.base.articulated_bias += carried;
        }
    }
}

/// Pass 3 for body `i`.
fn acceleration_step(model: &SpatialModel, data: &mut Data, i: usize, qdd: &mut DVector<f64>) {
    let body = &model.bodies[i];
    let base = if model.base.is_moving() {
        data.base.a
    } else {
        Motion::new(-model.gravity, Vector3::zeros())
    };
    let parent_acceleration = body.parent.map_or(base, |p| data.a[p]);
    let a =
        data.parent_from_body[i].inv_act_motion(&parent_acceleration) + data.velocity_product[i];
    let acceleration = (data.aba_tau[i] - data.aba_u[i].dot(&a.to_vector())) / data.aba_d[i];
    qdd[body.dof] = acceleration;
    data.a[i] = a + body.subspace * acceleration;
}

/// Solves `a x = b` for symmetric positive definite `a` by Cholesky, with
/// `factor` as workspace and `x` as output (no allocation). Leaves NaN in
/// `x` when `a` is not positive definite.
fn cholesky_solve(
    a: &DMatrix<f64>,
    b: &DVector<f64>,
    factor: &mut DMatrix<f64>,
    x: &mut DVector<f64>,
) {
    if !cholesky_factor(a, factor) {
        x.fill(f64::NAN);
        return;
    }
    x.copy_from(b);
    cholesky_substitute(factor, x.as_mut_slice());
}

/// Factors symmetric `a = L Lᵀ` into the lower triangle of `factor` (in
/// place, no allocation; the strict upper triangle keeps `a`'s values).
/// False when `a` is not positive definite (a pivot is not positive or NaN).
pub(super) fn cholesky_factor(a: &DMatrix<f64>, factor: &mut DMatrix<f64>) -> bool {
    let n = a.nrows();
    factor.copy_from(a);
    for j in 0..n {
        let mut d = factor[(j, j)];
        for k in 0..j {
            d -= factor[(j, k)] * factor[(j, k)];
        }
        if d.is_nan() || d <= 0.0 {
            return false;
        }
        let l = d.sqrt();
        factor[(j, j)] = l;
        for i in j + 1..n {
            let mut s = factor[(i, j)];
            for k in 0..j {
                s -= factor[(i, k)] * factor[(j, k)];
            }
            factor[(i, j)] = s / l;
        }
    }
    true
}

/// Overwrites `x` (holding `b`) with the solution of `L Lᵀ x = b`, `L` the
/// lower triangle of a [`cholesky_factor`] result: `L y = b`, then `Lᵀ x = y`.
pub(super) fn cholesky_substitute(factor: &DMatrix<f64>, x: &mut [f64]) {
    let n = factor.nrows();
    for i in 0..n {
        let mut s = x[i];
        for k in 0..i {
            s -= factor[(i, k)] * x[k];
        }
        x[i] = s / factor[(i, i)];
    }
    for i in (0..n).rev() {
        let mut s = x[i];
        for k in i + 1..n {
            s -= factor[(k, i)] * x[k];
        }
        x[i] = s / factor[(i, i)];
    }
}

impl Reference {
    /// Forward dynamics (see [`Reference::forward_dynamics`]), left in
    /// [`super::Data::qdd`]. With mimic joints it also overwrites
    /// `mass_matrix`, `nonlinear_effects`, `tau` (with τ − C q̇ − g) and `cholesky`.
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or another slice's length not [`Reference::nv`].
    pub fn compute_forward_dynamics(
        &mut self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
    ) -> &DVector<f64> {
        self.spatial.check_q(q);
        self.spatial.check_v("qd", qd);
        self.spatial.check_v("tau", tau);
        if self.spatial.has_mimic {
            self.compute_mass_matrix(q);
            self.compute_nonlinear_effects(q, qd);
            let data = &mut self.data;
            for (r, (t, b)) in data
                .tau
                .iter_mut()
                .zip(tau.iter().zip(data.nonlinear_effects.iter()))
            {
                *r = t - b;
            }
            cholesky_solve(
                &data.mass_matrix,
                &data.tau,
                &mut data.cholesky,
                &mut data.qdd,
            );
            return &self.data.qdd;
        }
        let Reference { spatial, data, .. } = self;
        let nb = spatial.bodies.len();
        let moving = spatial.base.is_moving();
        if moving {
            base_velocity_pass_step(spatial, data, q, qd);
        }
        for i in 0..nb {
            velocity_pass_step(spatial, data, i, q, qd);
        }
        for i in (0..nb).rev() {
            articulated_inertia_step(spatial, data, i, tau);
        }
        let mut qdd = std::mem::take(&mut data.qdd);
        if moving {
            base_acceleration_step(spatial, data, tau, qdd.as_mut_slice());
        }
        for i in 0..nb {
            acceleration_step(spatial, data, i, &mut qdd);
        }
        data.qdd = qdd;
        &data.qdd
    }
}
