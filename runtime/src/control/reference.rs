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

use super::{Conditioning, Gains, JointGains, JointTarget, Target};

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

/// Damped least squares `J⁺_λ = Jᵀ (J Jᵀ + λ² I)⁻¹`, `λ² = λ_max² max(0, 1 − (w/w₀)²)`.
pub struct DampedInverse {
    jacobian: DMatrix<f64>,
    damped: DMatrix<f64>,
    /// Manipulability, damping and pivot ratio.
    pub conditioning: Conditioning,
}

impl DampedInverse {
    /// The damped inverse of `jacobian` with `λ_max` and `w₀`.
    pub fn new(jacobian: DMatrix<f64>, damping: f64, threshold: f64) -> DampedInverse {
        let a = &jacobian * jacobian.transpose();
        let det = a.determinant().max(0.0);
        let w = det.sqrt();
        let ramp = (1.0 - (w / threshold).powi(2)).max(0.0);
        let lambda2 = damping * damping * if ramp.is_nan() { 0.0 } else { ramp };
        let pivots = ldlt_pivots(&a);
        let lo = pivots.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = pivots.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let damped = &a + DMatrix::identity(a.nrows(), a.nrows()) * lambda2;
        DampedInverse {
            jacobian,
            damped,
            conditioning: Conditioning {
                manipulability: w,
                damping: lambda2,
                pivot_ratio: lo / hi,
                constraint_conditioning: 0.0,
            },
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

/// Pivots `D` of `A = L D Lᵀ` (no pivoting), as the generated code computes them.
fn ldlt_pivots(a: &DMatrix<f64>) -> Vec<f64> {
    let n = a.nrows();
    let mut l = DMatrix::<f64>::identity(n, n);
    let mut d = vec![0.0; n];
    for j in 0..n {
        d[j] = a[(j, j)] - (0..j).map(|k| l[(j, k)] * l[(j, k)] * d[k]).sum::<f64>();
        for i in j + 1..n {
            l[(i, j)] =
                (a[(i, j)] - (0..j).map(|k| l[(i, k)] * l[(j, k)] * d[k]).sum::<f64>()) / d[j];
        }
    }
    d
}

/// CLIK with the Jacobian transpose: `q̇ = Jᵀ K e`.
pub fn clik_transpose<const R: usize>(s: &TaskState, t: &Target<R>, g: &Gains<R>) -> DVector<f64> {
    let k = rows(s.task_rows, &g.kp, &g.kp_constraints);
    s.jacobian.transpose() * task_error(s, t).component_mul(&k)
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
    let inv = DampedInverse::new(s.jacobian.clone(), g.damping, g.threshold);
    (inv.apply(&v), inv.conditioning)
}

/// Priority levels: the task rows, then each constraint row.
fn levels(s: &TaskState) -> Vec<std::ops::Range<usize>> {
    std::iter::once(0..s.task_rows)
        .chain((s.task_rows..s.jacobian.nrows()).map(|i| i..i + 1))
        .collect()
}

/// Recursive priority resolution of `J x = v` level by level; returns the
/// solution, the primary conditioning (with the smallest lower-level
/// manipulability) and the final null-space projector.
pub fn prioritized<const R: usize>(
    s: &TaskState,
    v: &DVector<f64>,
    g: &Gains<R>,
) -> (DVector<f64>, Conditioning, DMatrix<f64>) {
    let n = s.jacobian.ncols();
    let mut x = DVector::zeros(n);
    let mut projector = DMatrix::<f64>::identity(n, n);
    let mut primary = Conditioning::default();
    let mut worst = f64::INFINITY;
    for (k, range) in levels(s).into_iter().enumerate() {
        let jk = s.jacobian.rows(range.start, range.len()).into_owned();
        let projected = &jk * &projector;
        let (damping, threshold) = if k == 0 {
            (g.damping, g.threshold)
        } else {
            (g.constraint_damping, g.constraint_threshold)
        };
        let inv = DampedInverse::new(projected.clone(), damping, threshold);
        let residual = v.rows(range.start, range.len()) - &jk * &x;
        x += inv.apply(&residual);
        let mut pinv_j = DMatrix::zeros(n, n);
        for j in 0..n {
            pinv_j.set_column(j, &inv.apply(&projected.column(j).into_owned()));
        }
        projector -= pinv_j;
        if k == 0 {
            primary = inv.conditioning;
        } else {
            worst = worst.min(inv.conditioning.manipulability);
        }
    }
    primary.constraint_conditioning = worst;
    (x, primary, projector)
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
    let inv = DampedInverse::new(s.jacobian.clone(), g.damping, g.threshold);
    // − (I − J⁺J) k_n q̇
    let null = qd - inv.apply(&jqd);
    (inv.apply(&rhs) - null * g.null_space, inv.conditioning)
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
    let kin = DampedInverse::new(je.clone(), g.damping, g.threshold);
    let n = qd.len();
    let Some(h) = d.mass_matrix.clone().cholesky() else {
        return (DVector::from_element(n, f64::NAN), kin.conditioning);
    };
    let hinv_jt = h.solve(&je.transpose());
    let a = &je * &hinv_jt + DMatrix::identity(m, m) * kin.conditioning.damping;
    let Some(a) = a.cholesky() else {
        return (DVector::from_element(n, f64::NAN), kin.conditioning);
    };
    let force = a.solve(&v);
    let tau_n = tau0 - qd * g.null_space;
    let back = je.transpose() * a.solve(&(&je * h.solve(&tau_n)));
    (
        je.transpose() * force + &d.nonlinear_effects + &tau_n - back,
        kin.conditioning,
    )
}
