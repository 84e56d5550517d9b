//! The control laws evaluated numerically with nalgebra on given task and
//! joint-space quantities: the yardstick of the generated laws.
//!
//! Each function mirrors one generated law (see `kinodyn_codegen::control`
//! for the equations) but is written independently, with dense nalgebra
//! linear algebra (Cholesky solves) instead of unrolled factorisations.
//! The quantities come from the caller — from [`crate::Reference`] for the
//! end-effector and the dynamics, and from the generated `task*` functions
//! for the constraint rows (which are themselves checked against finite
//! differences).

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

use super::{Adaptation, Conditioning, Gains, JointGains, JointTarget, Target};

/// The augmented task at one configuration.
#[derive(Clone, Debug)]
pub struct TaskState {
    /// End-effector position.
    pub position: Vector3<f64>,
    /// End-effector rotation (root ← ee).
    pub rotation: Matrix3<f64>,
    /// Constraint values.
    pub constraints: Vec<f64>,
    /// Augmented Jacobian, `(m + r) x n`.
    pub jacobian: DMatrix<f64>,
    /// Augmented drift `J̇ q̇`.
    pub jdot_qd: DVector<f64>,
    /// Task rows `m` (3 for position, 6 for pose tasks).
    pub task_rows: usize,
    /// The fixed row scales `s` of the damping, one per row: the generated
    /// robot's `TASK_SCALES` (see [`end_effector_scales`] for the task rows).
    pub scales: Vec<f64>,
}

/// Joint-space dynamics at one state.
#[derive(Clone, Debug)]
pub struct DynamicsState {
    /// Mass matrix.
    pub mass_matrix: DMatrix<f64>,
    /// `C q̇ + g`.
    pub nonlinear_effects: DVector<f64>,
}

/// The error `e = [p_d − p; e_o; x_c,d − x_c]`, `e_o = ½ Σₖ rₖ × r_d,ₖ`.
pub fn task_error<const R: usize>(s: &TaskState, t: &Target<R>) -> DVector<f64> {
    let mut e = Vec::with_capacity(s.task_rows + R);
    let pd = Vector3::from(t.position);
    e.extend((pd - s.position).iter());
    if s.task_rows == 6 {
        let rd = Matrix3::from_fn(|i, j| t.rotation[i][j]);
        let mut eo = Vector3::zeros();
        for k in 0..3 {
            eo += s.rotation.column(k).cross(&rd.column(k));
        }
        e.extend((0.5 * eo).iter());
    }
    for (c, x) in t.constraints.iter().zip(&s.constraints) {
        e.push(c - x);
    }
    DVector::from_vec(e)
}

fn rows<const R: usize>(m: usize, task: &[f64; 6], constraints: &[f64; R]) -> DVector<f64> {
    DVector::from_iterator(m + R, task[..m].iter().chain(constraints.iter()).copied())
}

/// Added to the diagonal of the scaled matrix whose smallest singular value
/// is estimated. Part of the definition of the damping, the same as the
/// generator's.
pub const SINGULAR_FLOOR: f64 = 1e-12;

/// The row scales of an end-effector task of `task_rows` rows on `model`'s
/// frame `frame`: the arm's reach for the position rows (the sum of the
/// placement offsets of the moving joints from the root to the frame's body
/// and of the frame's own offset; 1 if that is 0), 1 for the rotation rows.
/// What the generator emits as the first rows of `TASK_SCALES`.
pub fn end_effector_scales(model: &crate::Model, frame: usize, task_rows: usize) -> Vec<f64> {
    let f = &model.frames[frame];
    let length = |t: [f64; 3]| Vector3::from(t).norm();
    let mut body = f.body;
    let mut reach = length(f.placement.translation);
    while let Some(j) = body {
        reach += length(model.joints[j].placement.translation);
        body = model.joints[j].parent;
    }
    let reach = if reach > 0.0 { reach } else { 1.0 };
    (0..task_rows)
        .map(|r| if r < 3 { reach } else { 1.0 })
        .collect()
}

/// One level's damped least squares `Ĵ⁺_λ = Ĵᵀ (Ĵ Ĵᵀ + λ² S⁻²)⁻¹` with the
/// fixed row scales `S = diag(1/s_i)`, `λ² = λ_max² max(0, 1 − (σ̂/σ₀)²)`,
/// `σ̂² = 1/tr((S Ĵ Ĵᵀ S + δ I)⁻¹)`.
pub struct DampedInverse {
    jacobian: DMatrix<f64>,
    damped: DMatrix<f64>,
    /// `σ̂`.
    pub singular_value: f64,
    /// `λ²`.
    pub damping: f64,
}

impl DampedInverse {
    /// The damped inverse of `jacobian` whose rows have the scales `scales`,
    /// with `λ_max` and `σ₀`.
    pub fn new(
        jacobian: DMatrix<f64>,
        scales: &[f64],
        damping: f64,
        threshold: f64,
    ) -> DampedInverse {
        let k = jacobian.nrows();
        let a = &jacobian * jacobian.transpose();
        let scaled = DMatrix::from_fn(k, k, |i, j| a[(i, j)] / (scales[i] * scales[j]))
            + DMatrix::identity(k, k) * SINGULAR_FLOOR;
        let trace = match scaled.cholesky() {
            Some(c) => c.inverse().trace(),
            None => f64::INFINITY,
        };
        let sigma2 = (1.0 / trace).max(0.0);
        let ramp = (1.0 - sigma2 / (threshold * threshold)).max(0.0);
        let lambda2 = damping * damping * ramp;
        let squares = DVector::from_iterator(k, scales.iter().map(|s| s * s * lambda2));
        let damped = &a + DMatrix::from_diagonal(&squares);
        DampedInverse {
            jacobian,
            damped,
            singular_value: sigma2.sqrt(),
            damping: lambda2,
        }
    }

    /// `J⁺_λ b`.
    pub fn apply(&self, b: &DVector<f64>) -> DVector<f64> {
        let y = match self.damped.clone().cholesky() {
            Some(c) => c.solve(b),
            None => DVector::from_element(b.len(), f64::NAN),
        };
        self.jacobian.transpose() * y
    }
}

/// The conditioning report with the end-effector task's measures.
fn report<const R: usize>(
    s: &TaskState,
    g: &Gains<R>,
    damping: f64,
    constraint_conditioning: f64,
) -> Conditioning {
    let je = s.jacobian.rows(0, s.task_rows).into_owned();
    let det = (&je * je.transpose()).determinant().max(0.0);
    let task = DampedInverse::new(je, &s.scales[..s.task_rows], g.damping, g.threshold);
    Conditioning {
        manipulability: det.sqrt(),
        singular_value: task.singular_value,
        damping,
        constraint_conditioning,
    }
}

/// The report of a law that inverts the augmented Jacobian as one level.
fn augmented_report<const R: usize>(
    s: &TaskState,
    g: &Gains<R>,
    damping: f64,
    inv: &DampedInverse,
) -> Conditioning {
    let constraints = if R == 0 {
        f64::INFINITY
    } else {
        inv.singular_value
    };
    report(s, g, damping, constraints)
}

/// The damped inverse of the whole augmented Jacobian with the task's gains.
fn augmented<const R: usize>(s: &TaskState, g: &Gains<R>) -> DampedInverse {
    DampedInverse::new(s.jacobian.clone(), &s.scales, g.damping, g.threshold)
}

/// CLIK with the Jacobian transpose: `q̇ = Jᵀ K e` (no damping to apply).
pub fn clik_transpose<const R: usize>(
    s: &TaskState,
    t: &Target<R>,
    g: &Gains<R>,
) -> (DVector<f64>, Conditioning) {
    let k = rows(s.task_rows, &g.kp, &g.kp_constraints);
    let value = s.jacobian.transpose() * task_error(s, t).component_mul(&k);
    (value, augmented_report(s, g, 0.0, &augmented(s, g)))
}

/// The first-order reference task velocity `ẋ_d + K e`, one entry per
/// augmented row.
fn reference_velocity<const R: usize>(s: &TaskState, t: &Target<R>, g: &Gains<R>) -> DVector<f64> {
    let k = rows(s.task_rows, &g.kp, &g.kp_constraints);
    rows(s.task_rows, &t.velocity, &t.constraint_velocity) + task_error(s, t).component_mul(&k)
}

/// CLIK with the damped pseudoinverse: `q̇ = J⁺_λ (ẋ_d + K e)`.
pub fn clik<const R: usize>(
    s: &TaskState,
    t: &Target<R>,
    g: &Gains<R>,
) -> (DVector<f64>, Conditioning) {
    let v = reference_velocity(s, t, g);
    let inv = augmented(s, g);
    (inv.apply(&v), augmented_report(s, g, inv.damping, &inv))
}

/// Priority levels: the task rows, then each constraint row.
fn levels(s: &TaskState) -> Vec<std::ops::Range<usize>> {
    std::iter::once(0..s.task_rows)
        .chain((s.task_rows..s.jacobian.nrows()).map(|i| i..i + 1))
        .collect()
}

/// Recursive priority resolution of `J x = v` level by level; returns the
/// solution, the report (the largest damping of any level, the smallest `σ̂`
/// of the constraint levels) and the final null-space projector.
pub fn prioritized<const R: usize>(
    s: &TaskState,
    v: &DVector<f64>,
    g: &Gains<R>,
) -> (DVector<f64>, Conditioning, DMatrix<f64>) {
    let n = s.jacobian.ncols();
    let mut x = DVector::zeros(n);
    let mut projector = DMatrix::<f64>::identity(n, n);
    let mut damping = 0.0_f64;
    let mut lower = f64::INFINITY;
    for (k, range) in levels(s).into_iter().enumerate() {
        let jk = s.jacobian.rows(range.start, range.len()).into_owned();
        let projected = &jk * &projector;
        let (lmax, threshold) = if k == 0 {
            (g.damping, g.threshold)
        } else {
            (g.constraint_damping, g.constraint_threshold)
        };
        let scales = &s.scales[range.clone()];
        let inv = DampedInverse::new(projected.clone(), scales, lmax, threshold);
        let residual = v.rows(range.start, range.len()) - &jk * &x;
        x += inv.apply(&residual);
        let mut pinv_j = DMatrix::zeros(n, n);
        for j in 0..n {
            pinv_j.set_column(j, &inv.apply(&projected.column(j).into_owned()));
        }
        projector -= pinv_j;
        damping = damping.max(inv.damping);
        if k > 0 {
            lower = lower.min(inv.singular_value);
        }
    }
    (x, report(s, g, damping, lower), projector)
}

/// Task-priority CLIK.
pub fn task_priority<const R: usize>(
    s: &TaskState,
    t: &Target<R>,
    g: &Gains<R>,
) -> (DVector<f64>, Conditioning) {
    let v = reference_velocity(s, t, g);
    let (x, c, _) = prioritized(s, &v, g);
    (x, c)
}

/// `ẍ_d + K_D (ẋ_d − J q̇) + K_P e − J̇ q̇`, one entry per augmented row.
fn second_order_reference<const R: usize>(
    s: &TaskState,
    qd: &DVector<f64>,
    t: &Target<R>,
    g: &Gains<R>,
) -> DVector<f64> {
    let m = s.task_rows;
    let kp = rows(m, &g.kp, &g.kp_constraints);
    let kd = rows(m, &g.kd, &g.kd_constraints);
    rows(m, &t.acceleration, &t.constraint_acceleration)
        + (rows(m, &t.velocity, &t.constraint_velocity) - &s.jacobian * qd).component_mul(&kd)
        + task_error(s, t).component_mul(&kp)
        - &s.jdot_qd
}

/// Second-order CLIK: joint accelerations.
pub fn clik2<const R: usize>(
    s: &TaskState,
    qd: &DVector<f64>,
    t: &Target<R>,
    g: &Gains<R>,
) -> (DVector<f64>, Conditioning) {
    let jqd = &s.jacobian * qd;
    let rhs = second_order_reference(s, qd, t, g);
    let inv = augmented(s, g);
    // − (I − J⁺J) k_n q̇
    let null = qd - inv.apply(&jqd);
    let report = augmented_report(s, g, inv.damping, &inv);
    (inv.apply(&rhs) - null * g.null_space, report)
}

/// Computed torque, given inverse dynamics: `τ = ID(q, q̇, u)`.
pub fn computed_torque<const N: usize>(
    q: &[f64; N],
    qd: &[f64; N],
    r: &JointTarget<N>,
    g: &JointGains<N>,
    inverse_dynamics: impl FnOnce(&[f64; N]) -> DVector<f64>,
) -> DVector<f64> {
    let u: [f64; N] =
        std::array::from_fn(|i| r.qdd[i] + g.kd[i] * (r.qd[i] - qd[i]) + g.kp[i] * (r.q[i] - q[i]));
    inverse_dynamics(&u)
}

/// The Slotine–Li adaptive law, given the base regressor of the Slotine–Li
/// pass (`regressor(q̇_r, q̈_r)` = `Y(q, q̇, q̇_r, q̈_r)` on the base columns):
/// `(τ, π̂̇)` with `τ = Y π̂ − K_D s`, `π̂̇ = −Γ Yᵀ s`, `s = q̇ − q̇_r`.
pub fn slotine_li<const N: usize, const P: usize>(
    q: &[f64; N],
    qd: &[f64; N],
    r: &JointTarget<N>,
    g: &JointGains<N>,
    estimate: &Adaptation<P>,
    regressor: impl FnOnce(&[f64; N], &[f64; N]) -> DMatrix<f64>,
) -> (DVector<f64>, DVector<f64>) {
    let qd_r: [f64; N] = std::array::from_fn(|i| r.qd[i] + g.kp[i] * (r.q[i] - q[i]));
    let qdd_r: [f64; N] = std::array::from_fn(|i| r.qdd[i] + g.kp[i] * (r.qd[i] - qd[i]));
    let s = DVector::from_iterator(N, (0..N).map(|i| qd[i] - qd_r[i]));
    let y = regressor(&qd_r, &qdd_r);
    let pi = DVector::from_column_slice(&estimate.parameters);
    let kd = DVector::from_column_slice(&g.kd);
    let tau = &y * pi - kd.component_mul(&s);
    let gain = DVector::from_column_slice(&estimate.gain);
    let rate = -(y.transpose() * s).component_mul(&gain);
    (tau, rate)
}

/// The joint acceleration the decoupling law commands (`τ = ID(q, q̇, y)`).
pub fn decoupling_acceleration<const R: usize>(
    s: &TaskState,
    qd: &DVector<f64>,
    t: &Target<R>,
    g: &Gains<R>,
) -> (DVector<f64>, Conditioning) {
    let v = second_order_reference(s, qd, t, g);
    let (y, c, projector) = prioritized(s, &v, g);
    (y - projector * qd * g.null_space, c)
}

/// Operational-space torques (Khatib) of the end-effector task rows.
pub fn operational_space<const R: usize>(
    s: &TaskState,
    d: &DynamicsState,
    qd: &DVector<f64>,
    t: &Target<R>,
    g: &Gains<R>,
    tau0: &DVector<f64>,
) -> (DVector<f64>, Conditioning) {
    let m = s.task_rows;
    let je = s.jacobian.rows(0, m).into_owned();
    let e = task_error(s, t).rows(0, m).into_owned();
    let kp = DVector::from_column_slice(&g.kp[..m]);
    let kd = DVector::from_column_slice(&g.kd[..m]);
    let vd = DVector::from_column_slice(&t.velocity[..m]);
    let ad = DVector::from_column_slice(&t.acceleration[..m]);
    let v = ad + (vd - &je * qd).component_mul(&kd) + e.component_mul(&kp) - s.jdot_qd.rows(0, m);
    let scales = &s.scales[..m];
    let kin = DampedInverse::new(je.clone(), scales, g.damping, g.threshold);
    let conditioning = report(s, g, kin.damping, f64::INFINITY);
    let n = qd.len();
    let Some(h) = d.mass_matrix.clone().cholesky() else {
        return (DVector::from_element(n, f64::NAN), conditioning);
    };
    let hinv_jt = h.solve(&je.transpose());
    let a = &je * &hinv_jt;
    // The kinematic damping in the units of J H⁻¹ Jᵀ: times
    // tr(S J H⁻¹ Jᵀ S) / tr(S J Jᵀ S).
    let kinematic = &je * je.transpose();
    let scaled_trace =
        |x: &DMatrix<f64>| -> f64 { (0..m).map(|i| x[(i, i)] / (scales[i] * scales[i])).sum() };
    let lambda2 = kin.damping * scaled_trace(&a) / scaled_trace(&kinematic);
    let squares = DVector::from_iterator(m, scales.iter().map(|x| x * x * lambda2));
    let a = a + DMatrix::from_diagonal(&squares);
    let Some(a) = a.cholesky() else {
        return (DVector::from_element(n, f64::NAN), conditioning);
    };
    let force = a.solve(&v);
    let tau_n = tau0 - qd * g.null_space;
    let back = je.transpose() * a.solve(&(&je * h.solve(&tau_n)));
    (
        je.transpose() * force + &d.nonlinear_effects + &tau_n - back,
        conditioning,
    )
}
