//! The paper's control laws, unrolled on the graph on top of the generated
//! quantities (Sciavicco & Siciliano, task space augmentation; docs/DESIGN.md
//! equations 3–24).
//!
//! Each law is one entry of the `laws!` table below ([`Law`], [`LawEntry`]):
//! name, doc line, typed arguments, what it returns, and its build over a
//! `LawContext` of the pieces the laws share. Adding a law is one entry
//! and its build function.
//!
//! | law | function | equation |
//! |---|---|---|
//! | CLIK, Jacobian transpose | `clik_transpose` | (15)/(16): `q̇ = Jᵀ K e` |
//! | CLIK, damped pseudoinverse | `clik` | (16) with `J⁺`: `q̇ = J⁺_λ (ẋ_d + K e)` |
//! | task priority | `task_priority` | (17): task exact, each constraint in the null space of the levels above |
//! | second-order CLIK | `clik2` | `q̈_d = J⁺_λ (ẍ_d + K_D(ẋ_d − J q̇) + K_P e − J̇ q̇) − (I − J⁺J) k_n q̇` |
//! | computed torque | `computed_torque` | (18): `τ = H u + C q̇ + g`, `u = q̈_d + K_v(q̇_d − q̇) + K_p(q_d − q)` |
//! | task-space decoupling | `decoupling` | (19)–(23) on the augmented task; (24) `J^#` by priority when it loses rank |
//! | Slotine–Li adaptive | `slotine_li` | `τ = Y(q, q̇, q̇_r, q̈_r) π̂ − K_D s`, `π̂̇ = −Γ Yᵀ s`, `s = q̇ − q̇_r`, `q̇_r = q̇_d + Λ(q_d − q)`, on the base parameters |
//! | operational space (Khatib) | `operational_space` | (9)–(10): `τ = J_eᵀ Λ (v − J̇_e q̇) + C q̇ + g + (I − J_eᵀ J̄_eᵀ) τ₀` |
//!
//! `J = [J_e; J_c]` is the augmented Jacobian of [`crate::task`]. The error
//! `e` stacks the position error `p_d − p`, for pose tasks the orientation
//! error `e_o = ½ Σₖ (rₖ × r_d,ₖ)` over the columns of the rotations
//! (`sin θ · axis` of the rotation from the current to the desired
//! orientation; branch-free, it drives any error below π to zero), and the
//! constraint errors `x_c,d − x_c`.
//!
//! **Damping** (on by default, scale-free). Each level a law inverts — the
//! augmented task for `clik`/`clik2`, the end-effector task and then each
//! constraint for the prioritised laws — is inverted by damped least squares
//! on its rows divided by fixed scales `s_i` (the robot's `TASK_SCALES`: the
//! arm's reach for position rows, 1 for rotation rows, the RMS gradient norm
//! of each constraint over fixed configurations):
//! `Ĵ⁺_λ = Ĵᵀ (Ĵ Ĵᵀ + λ² S⁻²)⁻¹`, `S = diag(1/s_i)`, the exact
//! pseudoinverse when `λ = 0` whatever `S` is. The damping
//! `λ² = λ_max² · max(0, 1 − (σ̂/σ₀)²)` looks at `σ̂`, the smallest singular
//! value of `S Ĵ` estimated as `1/√tr((S Ĵ Ĵᵀ S)⁻¹)` (between `σ_min/√k` and
//! `σ_min`, and tight as `σ_min → 0`): a number without units, the same for a
//! 30 cm and a 3 m arm and for a constraint in metres or degrees, and exactly
//! zero away from singularities. With `λ_max ≥ σ₀` the command obeys
//! `‖q̇‖ ≤ ‖S (ẋ_d + K e)‖ / σ₀` at every configuration. The scales are
//! constants, not the current row norms: a row that vanishes at a
//! singularity (the stretched arm's radial direction) must show as a small
//! `σ̂`, not be scaled back up.
//!
//! **Report.** Every law reports the same four numbers (`Conditioning`):
//! the end-effector task's manipulability `√det(J_e J_eᵀ)` and `σ̂`, the
//! largest `λ²` it applied, and the conditioning of its constraints (`σ̂` of
//! the augmented Jacobian for the laws that invert it as one level, the
//! smallest `‖J_c N‖/s_c` of the projected constraint rows for the
//! prioritised ones; `+∞` without constraints).

use crate::canonical::Canonical;
use crate::constraint::Constraint;
use crate::dynamics;
use crate::expr::{Graph, Id, Var};
use crate::function::{
    Arg, CONDITIONING_FIELDS, ControlType, FIRST_STRUCT_INPUT, Field, Function, Output, Ret, Shape,
};
use crate::kinematics::JointValues;
use crate::registry::Size;
use crate::regressor;
use crate::solve::{self, Ldlt};
use crate::task::{self, Augmented, TaskKind};
use kinodyn_model::Model;

/// A law's argument, in the order of its signature.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum LawArg {
    /// Joint positions `q`.
    Q,
    /// Joint velocities `qd`.
    Qd,
    /// The task-space target `&Target<R>`.
    Target,
    /// The task-space gains `&Gains<R>`.
    Gains,
    /// The joint-space reference `&JointTarget<N>`.
    JointTarget,
    /// The joint-space gains `&JointGains<N>`.
    JointGains,
    /// Null-space torques `tau0: &[f64; N]`.
    Tau0,
    /// The parameter estimate and adaptation gains `&Adaptation<P>` (`P`
    /// the robot's `BASE_PARAMETER_COUNT`).
    Adaptation,
}

/// What a law returns.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Returns {
    /// `Command<N>`: joint velocities, accelerations or torques with their
    /// conditioning report.
    Command,
    /// Joint torques `[f64; N]` alone (no inversion to report on).
    Torques,
    /// `([f64; N], [f64; P])`: joint torques and the rate of the parameter
    /// estimate.
    Adaptive,
}

/// Everything the law table knows of one law.
#[derive(Clone, Copy, Debug)]
pub struct LawEntry {
    /// The generated function's name and the option keyword.
    pub name: &'static str,
    /// Its doc line.
    pub doc: &'static str,
    /// Its arguments, in order.
    pub args: &'static [LawArg],
    /// What it returns.
    pub returns: Returns,
    /// Whether it is built on a floating or planar base too (the laws of
    /// the task Jacobian alone, which the base's columns join; not those
    /// of joint references in `q` or of the joint-space dynamics).
    pub moving_base: bool,
    /// How its operation count grows with the DoF (`Linear`: one pass over
    /// the bodies and products with the `m × n` task Jacobian; `Quadratic`:
    /// `n × n` projections, `H`, `H⁻¹` or the regressor), for the size
    /// limit `crate::robot::MAX_DOF_QUADRATIC`.
    pub size: Size,
    /// Builds its command (and report) on the graph.
    build: fn(&mut LawContext) -> Built,
}

/// Declares [`Law`] and its [`LawEntry`] table from one list.
macro_rules! laws {
    ($( $(#[$meta:meta])* $law:ident => $entry:expr, )*) => {
        /// A control law to generate (one per law-table entry), in emission order.
        #[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Law {
            $( $(#[$meta])* $law, )*
        }

        impl Law {
            /// Every law, in emission order.
            pub const ALL: [Law; [$(Law::$law),*].len()] = [$(Law::$law),*];

            /// The law-table entry of this law.
            pub fn entry(self) -> &'static LawEntry {
                match self {
                    $( Law::$law => { const E: LawEntry = $entry; &E } )*
                }
            }
        }
    };
}

use LawArg::{Adaptation, Gains, JointGains, JointTarget, Q, Qd, Target, Tau0};

laws! {
    /// CLIK with the Jacobian transpose.
    ClikTranspose => LawEntry {
        name: "clik_transpose",
        doc: "CLIK with the Jacobian transpose (eq. 15/16): `q̇ = Jᵀ K e`; returns joint velocities.",
        args: &[Q, Target, Gains],
        returns: Returns::Command,
        moving_base: true,
        size: Size::Linear,
        build: clik_transpose,
    },
    /// CLIK with the damped pseudoinverse.
    Clik => LawEntry {
        name: "clik",
        doc: "CLIK with the damped pseudoinverse (eq. 16): `q̇ = J⁺_λ (ẋ_d + K e)`; returns joint velocities.",
        args: &[Q, Target, Gains],
        returns: Returns::Command,
        moving_base: true,
        size: Size::Linear,
        build: clik,
    },
    /// Task-priority CLIK.
    TaskPriority => LawEntry {
        name: "task_priority",
        doc: "Task-priority CLIK (eq. 17): the end-effector task exactly (undamped away from singularities), each constraint in declaration order in the null space of the levels above; returns joint velocities. `constraint_conditioning` is the smallest norm of a projected constraint row: near zero the constraint conflicts with the task.",
        args: &[Q, Target, Gains],
        returns: Returns::Command,
        moving_base: true,
        size: Size::Quadratic,
        build: task_priority,
    },
    /// Second-order CLIK (joint accelerations for the joint-space controllers).
    Clik2 => LawEntry {
        name: "clik2",
        doc: "Second-order CLIK: `q̈_d = J⁺_λ (ẍ_d + K_D (ẋ_d − J q̇) + K_P e − J̇ q̇) − (I − J⁺J) k_n q̇`; returns joint accelerations (integrate them for `q̇_d`, `q_d`).",
        args: &[Q, Qd, Target, Gains],
        returns: Returns::Command,
        moving_base: true,
        size: Size::Linear,
        build: clik2,
    },
    /// Computed torque.
    ComputedTorque => LawEntry {
        name: "computed_torque",
        doc: "Computed torque (eq. 18): `τ = H u + C q̇ + g` with `u = q̈_d + K_v (q̇_d − q̇) + K_p (q_d − q)`, evaluated as one Newton–Euler pass at `q̈ = u`; returns joint torques.",
        args: &[Q, Qd, JointTarget, JointGains],
        returns: Returns::Torques,
        moving_base: false,
        size: Size::Linear,
        build: computed_torque,
    },
    /// Task-space nonlinear decoupling on the augmented task.
    Decoupling => LawEntry {
        name: "decoupling",
        doc: "Task-space nonlinear decoupling on the augmented task (eq. 19–23): `τ = H y + C q̇ + g`, `y = J^# (v − J̇ q̇)`, `v = ẍ_d + K_D (ẋ_d − J q̇) + K_P e`; `J^#` resolves the task and then each constraint by priority (eq. 24), which is `J⁻¹` when the augmented Jacobian is square and full rank; returns joint torques.",
        args: &[Q, Qd, Target, Gains],
        returns: Returns::Command,
        moving_base: false,
        size: Size::Quadratic,
        build: decoupling,
    },
    /// Slotine–Li adaptive computed torque on the base parameters.
    SlotineLi => LawEntry {
        name: "slotine_li",
        doc: "Slotine–Li adaptive computed torque on the base parameters: `q̇_r = q̇_d + Λ (q_d − q)`, `q̈_r = q̈_d + Λ (q̇_d − q̇)`, `s = q̇ − q̇_r`, `τ = Y(q, q̇, q̇_r, q̈_r) π̂ − K_D s` and `π̂̇ = −Γ Yᵀ s` (`Y` the `adaptive_regressor`, `Λ` = `gains.kp`, `K_D` = `gains.kd`, `π̂` = `estimate.parameters`, `Γ` = diag(`estimate.gain`)); returns `(τ, π̂̇)`: integrate `π̂̇` for the next call (start from `BASE_PARAMETERS`, the URDF's). With `Γ = 0` it is a passivity-based computed torque on a fixed model.",
        args: &[Q, Qd, JointTarget, JointGains, Adaptation],
        returns: Returns::Adaptive,
        moving_base: false,
        size: Size::Quadratic,
        build: slotine_li,
    },
    /// Khatib's operational-space control with null-space torques.
    OperationalSpace => LawEntry {
        name: "operational_space",
        doc: "Operational-space control (Khatib, eq. 9–10) of the end-effector task: `τ = J_eᵀ Λ (v − J̇_e q̇) + C q̇ + g + (I − J_eᵀ J̄_eᵀ) τ₀`, `Λ = (J_e H⁻¹ J_eᵀ + λ² I)⁻¹`, `J̄_e = H⁻¹ J_eᵀ Λ`, `τ₀ = tau0 − k_n q̇`; returns joint torques.",
        args: &[Q, Qd, Target, Gains, Tau0],
        returns: Returns::Command,
        moving_base: false,
        size: Size::Quadratic,
        build: operational_space,
    },
}

impl Law {
    /// The generated function's name (and the option keyword).
    pub fn name(self) -> &'static str {
        self.entry().name
    }

    /// The law called `name`.
    pub fn from_name(name: &str) -> Option<Law> {
        Law::ALL.into_iter().find(|l| l.name() == name)
    }
}

/// The task-space part of a robot spec: task, constraints, laws.
#[derive(Clone, Debug, PartialEq)]
pub struct ControlSpec {
    /// Position or pose of the end effector.
    pub task: TaskKind,
    /// Declared constraint functions, in priority order.
    pub constraints: Vec<Constraint>,
    /// The laws to generate.
    pub laws: Vec<Law>,
}

impl ControlSpec {
    /// True when a law needs the inertial parameters and the base set.
    pub fn needs_identification(&self) -> bool {
        self.laws.contains(&Law::SlotineLi)
    }
}

/// Allocates input slots for a struct argument.
struct Layout {
    name: &'static str,
    ty: ControlType,
    next: u16,
    fields: Vec<(u16, Field)>,
}

impl Layout {
    fn new(name: &'static str, ty: ControlType, base: u16) -> Layout {
        Layout {
            name,
            ty,
            next: base,
            fields: Vec::new(),
        }
    }

    fn scalar(&mut self, g: &mut Graph, field: Field) -> Id {
        let slot = self.next;
        self.next += 1;
        self.fields.push((slot, field));
        g.var(Var::Input(slot))
    }

    /// The `len` scalars `field[outer…][i]`.
    fn array(
        &mut self,
        g: &mut Graph,
        field: &'static str,
        outer: &[usize],
        len: usize,
    ) -> Vec<Id> {
        (0..len)
            .map(|i| {
                let index = [outer, &[i]].concat();
                self.scalar(g, Field { name: field, index })
            })
            .collect()
    }

    fn arg(self) -> Arg {
        Arg::Struct {
            name: self.name,
            ty: self.ty,
            fields: self.fields,
        }
    }
}

/// A scalar field.
fn field(name: &'static str) -> Field {
    Field {
        name,
        index: Vec::new(),
    }
}

/// Target and gains of a task-space law, as graph inputs.
struct TaskInputs {
    position: Vec<Id>,
    rotation: Vec<Vec<Id>>,
    constraints: Vec<Id>,
    /// Desired task velocity, one entry per augmented row.
    velocity: Vec<Id>,
    /// Desired task acceleration, one entry per augmented row.
    acceleration: Vec<Id>,
    kp: Vec<Id>,
    kd: Vec<Id>,
    null_space: Id,
    damping: Id,
    threshold: Id,
    constraint_damping: Id,
    constraint_threshold: Id,
}

fn task_inputs(g: &mut Graph, kind: TaskKind, r: usize, base: u16) -> (TaskInputs, Arg, Arg) {
    let ty = |name| ControlType { name, size: r };
    let mut t = Layout::new("target", ty("Target"), base);
    let position = t.array(g, "position", &[], 3);
    let rotation: Vec<Vec<Id>> = (0..3).map(|i| t.array(g, "rotation", &[i], 3)).collect();
    let constraints = t.array(g, "constraints", &[], r);
    let m = kind.rows();
    let v6 = t.array(g, "velocity", &[], 6);
    let vc = t.array(g, "constraint_velocity", &[], r);
    let a6 = t.array(g, "acceleration", &[], 6);
    let ac = t.array(g, "constraint_acceleration", &[], r);
    let mut k = Layout::new("gains", ty("Gains"), t.next);
    let kp6 = k.array(g, "kp", &[], 6);
    let kd6 = k.array(g, "kd", &[], 6);
    let kpc = k.array(g, "kp_constraints", &[], r);
    let kdc = k.array(g, "kd_constraints", &[], r);
    let null_space = k.scalar(g, field("null_space"));
    let damping = k.scalar(g, field("damping"));
    let threshold = k.scalar(g, field("threshold"));
    let constraint_damping = k.scalar(g, field("constraint_damping"));
    let constraint_threshold = k.scalar(g, field("constraint_threshold"));
    let cat = |a: &[Id], b: &[Id]| [&a[..m], b].concat();
    let inputs = TaskInputs {
        position,
        rotation,
        constraints,
        velocity: cat(&v6, &vc),
        acceleration: cat(&a6, &ac),
        kp: cat(&kp6, &kpc),
        kd: cat(&kd6, &kdc),
        null_space,
        damping,
        threshold,
        constraint_damping,
        constraint_threshold,
    };
    (inputs, t.arg(), k.arg())
}

/// The task error `e = [p_d − p; e_o; x_c,d − x_c]`.
fn task_error(g: &mut Graph, kind: TaskKind, aug: &Augmented, t: &TaskInputs) -> Vec<Id> {
    let mut e: Vec<Id> = (0..3)
        .map(|i| g.sub(t.position[i], aug.position[i]))
        .collect();
    if kind == TaskKind::Pose {
        // e_o = ½ Σ_k r_k × r_d,k (columns of the current and desired rotations).
        let mut eo = [g.constant(0.0); 3];
        for k in 0..3 {
            let r = [aug.rotation[0][k], aug.rotation[1][k], aug.rotation[2][k]];
            let rd = [t.rotation[0][k], t.rotation[1][k], t.rotation[2][k]];
            let c = g.cross(r, rd);
            for i in 0..3 {
                eo[i] = g.add(eo[i], c[i]);
            }
        }
        e.extend(eo.map(|x| g.scale(0.5, x)));
    }
    for (c, &x) in t.constraints.iter().zip(&aug.constraints) {
        e.push(g.sub(*c, x));
    }
    e
}

/// Added to the diagonal of the scaled matrix whose smallest singular value
/// is estimated: an exactly singular level estimates `σ̂ ≈ 1e-6`, not `0/0`.
const SINGULAR_FLOOR: f64 = 1e-12;

/// Configurations over which a constraint's gradient norm is averaged for
/// its row scale.
const SCALE_SAMPLES: usize = 32;

/// The arm's reach: `Σ ‖placement translation‖` of the moving joints from
/// the root to the end effector's body, plus the end-effector frame's offset
/// (1 when that sum is 0).
fn reach(model: &Model, ee: usize) -> f64 {
    let frame = &model.frames[ee];
    let mut sum = norm(frame.placement.translation);
    for j in model.ancestors(frame.body) {
        sum += norm(model.joints[j].placement.translation);
    }
    if sum > 0.0 { sum } else { 1.0 }
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// The `k`-th of the fixed configurations of the constraint scales: joint
/// `i` at `lo + (hi − lo) · frac((k + ½) · √pᵢ)` (`pᵢ` the `i`-th prime;
/// `[−π, π]` for joints without limits).
pub fn scale_sample(model: &Model, k: usize) -> Vec<f64> {
    const PRIMES: [f64; 16] = [
        2.0, 3.0, 5.0, 7.0, 11.0, 13.0, 17.0, 19.0, 23.0, 29.0, 31.0, 37.0, 41.0, 43.0, 47.0, 53.0,
    ];
    // A moving base at the world origin, unturned.
    let mut base = vec![0.0; model.base.kind.nq()];
    if let Some(w) = base.get_mut(6) {
        *w = 1.0;
    }
    let joints: Vec<f64> = model
        .dof_limits()
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let (lo, hi) = l.map_or((-std::f64::consts::PI, std::f64::consts::PI), |l| {
                (l.lower, l.upper)
            });
            let step = PRIMES[i % PRIMES.len()].sqrt() + (i / PRIMES.len()) as f64;
            let x = (k as f64 + 0.5) * step;
            lo + (hi - lo) * (x - x.floor())
        })
        .collect();
    base.extend(joints);
    base
}

/// The row scales of the augmented task: the reach for position rows, 1 for
/// rotation rows, and per constraint the RMS of `‖∇f_c‖` over
/// [`SCALE_SAMPLES`] configurations of [`scale_sample`] (1 when that is 0 or
/// not finite).
fn task_scales(g: &Graph, model: &Model, ee: usize, aug: &Augmented, m: usize) -> Vec<f64> {
    let mut scales = vec![reach(model, ee); 3];
    scales.resize(m, 1.0);
    for row in &aug.jacobian[m..] {
        let mut sum = 0.0;
        for k in 0..SCALE_SAMPLES {
            let q = scale_sample(model, k);
            let values = g.eval(row, &|v| match v {
                Var::Q(i) => q[i as usize],
                _ => 0.0,
            });
            sum += values.iter().map(|x| x * x).sum::<f64>();
        }
        let rms = (sum / SCALE_SAMPLES as f64).sqrt();
        scales.push(if rms.is_finite() && rms > 0.0 {
            rms
        } else {
            1.0
        });
    }
    scales
}

/// One level's damped least-squares inverse `Ĵ⁺_λ = Ĵᵀ (Ĵ Ĵᵀ + λ² S⁻²)⁻¹`
/// and its conditioning. `Ĵ` is the level's Jacobian (projected into the
/// null space of the levels above, for lower priority levels) and
/// `S = diag(1/s_i)` divides each row by its fixed scale (`TASK_SCALES`), so
/// that the damping rule is the same for every robot size and every unit of a
/// constraint: `σ̂`, estimated from `tr((S Ĵ Ĵᵀ S)⁻¹)`, lies between
/// `σ_min(S Ĵ)/√k` and `σ_min(S Ĵ)`, and
/// `λ² = λ_max² · max(0, 1 − (σ̂/σ₀)²)` is exactly zero when `σ̂ ≥ σ₀`.
struct Dls {
    jac: Vec<Vec<Id>>,
    damped: Ldlt<Id>,
    /// `σ̂`, the estimated smallest singular value of `S Ĵ`.
    singular_value: Id,
    lambda2: Id,
}

impl Dls {
    /// The damped inverse of `projected`, whose rows have the scales
    /// `scales`, with `λ_max = damping` and `σ₀ = threshold`.
    fn new(
        g: &mut Graph,
        projected: Vec<Vec<Id>>,
        scales: &[f64],
        damping: Id,
        threshold: Id,
    ) -> Dls {
        let a = solve::mul_transposed(g, &projected, &projected);
        let k = a.len();
        let scaled: Vec<Vec<Id>> = (0..k)
            .map(|i| {
                (0..k)
                    .map(|j| {
                        let x = g.scale(1.0 / (scales[i] * scales[j]), a[i][j]);
                        if i == j {
                            g.linear(SINGULAR_FLOOR, &[(x, 1.0)])
                        } else {
                            x
                        }
                    })
                    .collect()
            })
            .collect();
        let trace = Ldlt::new(g, &scaled).trace_of_inverse(g);
        // σ̂² = 1 / tr((S Â S + δ I)⁻¹); λ² = λ_max² · max(0, 1 − σ̂²/σ₀²).
        // (≥ 0 also when rounding makes a pivot of a singular level negative.)
        let sigma2 = g.recip(trace);
        let zero = g.constant(0.0);
        let sigma2 = g.max(sigma2, zero);
        let singular_value = g.sqrt(sigma2);
        let threshold2 = g.mul(threshold, threshold);
        let ratio2 = g.div(sigma2, threshold2);
        let ramp = g.linear(1.0, &[(ratio2, -1.0)]);
        let ramp = g.max(ramp, zero);
        let lmax2 = g.mul(damping, damping);
        let lambda2 = g.mul(lmax2, ramp);
        let mut damped_a = a;
        for (i, row) in damped_a.iter_mut().enumerate() {
            let d = g.scale(scales[i] * scales[i], lambda2);
            row[i] = g.add(row[i], d);
        }
        let damped = Ldlt::new(g, &damped_a);
        Dls {
            jac: projected,
            damped,
            singular_value,
            lambda2,
        }
    }

    /// `Ĵ⁺_λ b`.
    fn apply(&self, g: &mut Graph, b: &[Id]) -> Vec<Id> {
        let y = self.damped.solve(g, b);
        solve::mat_t_vec(g, &self.jac, &y)
    }
}

/// A priority level: its rows, their targets and their scales.
type Level = (Vec<Vec<Id>>, Vec<Id>, Vec<f64>);

/// What [`prioritized`] returns.
struct Prioritized {
    /// The joint solution.
    solution: Vec<Id>,
    /// The largest `λ²` of any level.
    damping: Id,
    /// The smallest `σ̂` of the levels below the first (`+∞` without).
    lower: Id,
    /// The final null-space projector, when asked for.
    projector: Option<Vec<Vec<Id>>>,
}

/// Resolves prioritised levels `(J_k, v_k)`: `x₁ = J₁⁺ v₁`,
/// `x_k = x_{k−1} + (J_k N_{k−1})⁺ (v_k − J_k x_{k−1})`, `N_k = N_{k−1} − (J_k N_{k−1})⁺ (J_k N_{k−1})`,
/// the first level damped with the task's gains, the others with the
/// constraints'.
fn prioritized(
    g: &mut Graph,
    n: usize,
    levels: &[Level],
    t: &TaskInputs,
    want_projector: bool,
) -> Prioritized {
    let zero = g.constant(0.0);
    let one = g.constant(1.0);
    let mut x = vec![zero; n];
    let mut projector: Option<Vec<Vec<Id>>> = None;
    let mut damping: Option<Id> = None;
    let mut lower: Option<Id> = None;
    for (k, (jk, vk, scales)) in levels.iter().enumerate() {
        let projected: Vec<Vec<Id>> = match &projector {
            None => jk.clone(),
            Some(p) => jk.iter().map(|row| solve::mat_t_vec(g, p, row)).collect(),
        };
        let (lmax, threshold) = if k == 0 {
            (t.damping, t.threshold)
        } else {
            (t.constraint_damping, t.constraint_threshold)
        };
        let dls = Dls::new(g, projected.clone(), scales, lmax, threshold);
        let jx = solve::mat_vec(g, jk, &x);
        let residual: Vec<Id> = vk.iter().zip(&jx).map(|(&v, &j)| g.sub(v, j)).collect();
        let step = dls.apply(g, &residual);
        x = x.iter().zip(&step).map(|(&a, &b)| g.add(a, b)).collect();
        let last = k + 1 == levels.len();
        if !last || want_projector {
            // N ← N − Ĵ⁺ Ĵ, column by column.
            let current = projector.take().unwrap_or_else(|| {
                (0..n)
                    .map(|i| (0..n).map(|j| if i == j { one } else { zero }).collect())
                    .collect()
            });
            let mut next = current.clone();
            for j in 0..n {
                let col: Vec<Id> = projected.iter().map(|row| row[j]).collect();
                let pinv_col = dls.apply(g, &col);
                for i in 0..n {
                    next[i][j] = g.sub(next[i][j], pinv_col[i]);
                }
            }
            projector = Some(next);
        }
        let d = dls.lambda2;
        damping = Some(damping.map_or(d, |m| g.max(m, d)));
        if k > 0 {
            let s = dls.singular_value;
            lower = Some(lower.map_or(s, |l| g.min(l, s)));
        }
    }
    let lower = lower.unwrap_or_else(|| g.constant(f64::INFINITY));
    Prioritized {
        solution: x,
        damping: damping.expect("at least one level"),
        lower,
        projector,
    }
}

/// The conditioning report of a command, by field of
/// `kinodyn::control::Conditioning`.
#[derive(Clone, Copy, Debug)]
struct Report {
    manipulability: Id,
    singular_value: Id,
    damping: Id,
    constraint_conditioning: Id,
}

impl Report {
    /// The roots in [`CONDITIONING_FIELDS`] order (pinned by a test).
    fn roots(&self) -> Vec<Id> {
        let Report {
            manipulability,
            singular_value,
            damping,
            constraint_conditioning,
        } = *self;
        vec![
            manipulability,
            singular_value,
            damping,
            constraint_conditioning,
        ]
    }
}

/// What a law's build returns: the command and, for [`Returns::Command`],
/// its report; for [`Returns::Adaptive`], the parameter rates.
struct Built {
    value: Vec<Id>,
    report: Option<Report>,
    rates: Option<Vec<Id>>,
}

/// The parameter estimate `π̂` and the adaptation gains `Γ` of the adaptive
/// law, as graph inputs, with the regressor columns they belong to.
struct AdaptationInputs {
    parameters: Vec<Id>,
    gain: Vec<Id>,
    columns: Vec<usize>,
}

/// The joint-space reference and gains of computed torque, as graph inputs.
struct JointInputs {
    q: Vec<Id>,
    qd: Vec<Id>,
    qdd: Vec<Id>,
    kp: Vec<Id>,
    kd: Vec<Id>,
}

/// What every law is built from: the augmented task, the inputs, and the
/// reference velocities and accelerations the laws share (nodes a law does
/// not use are never emitted).
struct LawContext<'a> {
    g: &'a mut Graph,
    canon: &'a Canonical,
    n: usize,
    m: usize,
    r: usize,
    aug: &'a Augmented,
    t: &'a TaskInputs,
    joint: &'a JointInputs,
    q: &'a [Id],
    qd: &'a [Id],
    /// `K e`.
    ke: Vec<Id>,
    /// `ẋ_d + K e` (first-order laws).
    velocity_ref: Vec<Id>,
    /// Per row, `ẍ_d + K_D (ẋ_d − J q̇) + K_P e − J̇ q̇` (second-order laws).
    accel_ref: Vec<Id>,
    /// `J q̇`.
    jqd: Vec<Id>,
    /// The row scales of the augmented task (`TASK_SCALES`).
    scales: Vec<f64>,
    /// `√det(J_e J_eᵀ)` of the end-effector rows (Yoshikawa).
    manipulability: Id,
    /// `σ̂` of the end-effector rows with the task's damping gains.
    task_singular_value: Id,
    /// `+∞`: the constraint conditioning of laws without constraint levels.
    infinity: Id,
    /// The adaptive law's inputs (with the identification).
    adaptation: Option<&'a AdaptationInputs>,
    /// The model (for the regressor's layout).
    model: &'a Model,
}

impl LawContext<'_> {
    /// The end-effector task rows `J_e`.
    fn task_rows(&self) -> Vec<Vec<Id>> {
        self.aug.jacobian[..self.m].to_vec()
    }

    /// The prioritised levels of a target: the task rows, then each constraint.
    fn levels(&self, target: &[Id]) -> Vec<Level> {
        let (m, rows, s) = (self.m, &self.aug.jacobian, &self.scales);
        let mut levels = vec![(rows[..m].to_vec(), target[..m].to_vec(), s[..m].to_vec())];
        for c in m..m + self.r {
            levels.push((vec![rows[c].clone()], vec![target[c]], vec![s[c]]));
        }
        levels
    }

    /// The damped inverse of the augmented Jacobian with the task's damping.
    fn dls(&mut self) -> Dls {
        let jac = &self.aug.jacobian;
        let t = self.t;
        Dls::new(self.g, jac.clone(), &self.scales, t.damping, t.threshold)
    }

    /// The report of a law that inverts the augmented Jacobian as one level:
    /// its `σ̂` is the constraint conditioning (`+∞` without constraints).
    fn augmented_report(&self, damping: Id, augmented: &Dls) -> Report {
        Report {
            manipulability: self.manipulability,
            singular_value: self.task_singular_value,
            damping,
            constraint_conditioning: if self.r == 0 {
                self.infinity
            } else {
                augmented.singular_value
            },
        }
    }

    /// The report of a prioritised solution.
    fn prioritized_report(&self, p: &Prioritized) -> Report {
        Report {
            manipulability: self.manipulability,
            singular_value: self.task_singular_value,
            damping: p.damping,
            constraint_conditioning: p.lower,
        }
    }

    /// `τ` by one Newton–Euler pass at `(q, q̇, q̈)`.
    fn torques(&mut self, qdd: &[Id]) -> Vec<Id> {
        let jv = JointValues::new(self.g, self.canon, self.q, self.qd, qdd);
        dynamics::inverse_dynamics(self.g, self.canon, &jv, true)
    }
}

fn clik_transpose(cx: &mut LawContext) -> Built {
    let value = solve::mat_t_vec(cx.g, &cx.aug.jacobian, &cx.ke);
    let dls = cx.dls();
    let zero = cx.g.constant(0.0);
    Built {
        rates: None,
        value,
        report: Some(cx.augmented_report(zero, &dls)),
    }
}

fn clik(cx: &mut LawContext) -> Built {
    let dls = cx.dls();
    let value = dls.apply(cx.g, &cx.velocity_ref);
    Built {
        rates: None,
        value,
        report: Some(cx.augmented_report(dls.lambda2, &dls)),
    }
}

fn task_priority(cx: &mut LawContext) -> Built {
    let levels = cx.levels(&cx.velocity_ref);
    let p = prioritized(cx.g, cx.n, &levels, cx.t, false);
    Built {
        rates: None,
        report: Some(cx.prioritized_report(&p)),
        value: p.solution,
    }
}

fn clik2(cx: &mut LawContext) -> Built {
    let g = &mut *cx.g;
    let t = cx.t;
    // accel_ref + k_n J q̇, so that J⁺(·) − k_n q̇ = J⁺ accel_ref − (I − J⁺J) k_n q̇.
    let rhs: Vec<Id> = (0..cx.m + cx.r)
        .map(|i| {
            let kn = g.mul(t.null_space, cx.jqd[i]);
            g.add(cx.accel_ref[i], kn)
        })
        .collect();
    let dls = cx.dls();
    let x = dls.apply(cx.g, &rhs);
    let value = (0..cx.n)
        .map(|i| {
            let damp = cx.g.mul(t.null_space, cx.qd[i]);
            cx.g.sub(x[i], damp)
        })
        .collect();
    Built {
        rates: None,
        value,
        report: Some(cx.augmented_report(dls.lambda2, &dls)),
    }
}

fn computed_torque(cx: &mut LawContext) -> Built {
    let (g, j) = (&mut *cx.g, cx.joint);
    let u: Vec<Id> = (0..cx.n)
        .map(|i| {
            let ep = g.sub(j.q[i], cx.q[i]);
            let ev = g.sub(j.qd[i], cx.qd[i]);
            let p = g.mul(j.kp[i], ep);
            let d = g.mul(j.kd[i], ev);
            g.linear(0.0, &[(j.qdd[i], 1.0), (p, 1.0), (d, 1.0)])
        })
        .collect();
    Built {
        rates: None,
        value: cx.torques(&u),
        report: None,
    }
}

fn slotine_li(cx: &mut LawContext) -> Built {
    let n = cx.n;
    let (g, j) = (&mut *cx.g, cx.joint);
    let Some(adaptation) = cx.adaptation else {
        unreachable!("the adaptive law is built with its identification")
    };
    // q̇_r = q̇_d + Λ(q_d − q), q̈_r = q̈_d + Λ(q̇_d − q̇), s = q̇ − q̇_r.
    let mut qd_r = Vec::with_capacity(n);
    let mut qdd_r = Vec::with_capacity(n);
    let mut s = Vec::with_capacity(n);
    for i in 0..n {
        let ep = g.sub(j.q[i], cx.q[i]);
        let ev = g.sub(j.qd[i], cx.qd[i]);
        let lp = g.mul(j.kp[i], ep);
        let lv = g.mul(j.kp[i], ev);
        qd_r.push(g.add(j.qd[i], lp));
        qdd_r.push(g.add(j.qdd[i], lv));
        s.push(g.sub(cx.qd[i], qd_r[i]));
    }
    let y = regressor::adaptive(g, cx.canon, cx.model, (cx.q, cx.qd), (&qd_r, &qdd_r));
    let k = adaptation.columns.len();
    let y = regressor::pick_columns(&y, n, &adaptation.columns);
    let at = |r: usize, c: usize| y[r * k + c];
    let value = (0..n)
        .map(|i| {
            let row: Vec<Id> = (0..k).map(|c| at(i, c)).collect();
            let model_torque = g.dot(&row, &adaptation.parameters);
            let damping = g.mul(j.kd[i], s[i]);
            g.sub(model_torque, damping)
        })
        .collect();
    let rates = (0..k)
        .map(|c| {
            let column: Vec<Id> = (0..n).map(|i| at(i, c)).collect();
            let ys = g.dot(&column, &s);
            let rate = g.mul(adaptation.gain[c], ys);
            g.neg(rate)
        })
        .collect();
    Built {
        value,
        report: None,
        rates: Some(rates),
    }
}

fn decoupling(cx: &mut LawContext) -> Built {
    let levels = cx.levels(&cx.accel_ref);
    let p = prioritized(cx.g, cx.n, &levels, cx.t, true);
    let report = cx.prioritized_report(&p);
    let projector = p
        .projector
        .expect("prioritized returns the projector when asked");
    // Null-space damping of any redundancy left: y ← y − N k_n q̇.
    let g = &mut *cx.g;
    let damp: Vec<Id> = cx.qd.iter().map(|&v| g.mul(cx.t.null_space, v)).collect();
    let nd = solve::mat_vec(g, &projector, &damp);
    let y: Vec<Id> = p
        .solution
        .iter()
        .zip(&nd)
        .map(|(&a, &b)| g.sub(a, b))
        .collect();
    Built {
        rates: None,
        value: cx.torques(&y),
        report: Some(report),
    }
}

fn operational_space(cx: &mut LawContext) -> Built {
    let (n, t) = (cx.n, cx.t);
    let je = cx.task_rows();
    let v: Vec<Id> = cx.accel_ref[..cx.m].to_vec();
    let scales = cx.scales[..cx.m].to_vec();
    let kin = Dls::new(cx.g, je.clone(), &scales, t.damping, t.threshold);
    let report = Report {
        manipulability: cx.manipulability,
        singular_value: cx.task_singular_value,
        damping: kin.lambda2,
        constraint_conditioning: cx.infinity,
    };
    let g = &mut *cx.g;
    let zeros = vec![g.constant(0.0); n];
    let jv_static = JointValues::new(g, cx.canon, cx.q, &zeros, &zeros);
    let h = dynamics::mass_matrix(g, cx.canon, &jv_static);
    let jv_vel = JointValues::new(g, cx.canon, cx.q, cx.qd, &zeros);
    let nle = dynamics::inverse_dynamics(g, cx.canon, &jv_vel, true);
    let hf = Ldlt::bottom_up(g, &h);
    // A = J H⁻¹ Jᵀ + λ² c S⁻², c = tr(S J H⁻¹ Jᵀ S) / tr(S J Jᵀ S): the
    // kinematic damping carried into the units of A; Λ = A⁻¹.
    let hinv_jt: Vec<Vec<Id>> = je.iter().map(|row| hf.solve(g, row)).collect(); // rows = columns of H⁻¹Jᵀ
    let mut damped = solve::mul_transposed(g, &je, &hinv_jt);
    let scaled_trace = |g: &mut Graph, a: &[Vec<Id>]| {
        let terms: Vec<(Id, f64)> = (0..a.len())
            .map(|i| (a[i][i], 1.0 / (scales[i] * scales[i])))
            .collect();
        g.linear(0.0, &terms)
    };
    let dynamic_trace = scaled_trace(g, &damped);
    let kinematic = solve::mul_transposed(g, &je, &je);
    let kinematic_trace = scaled_trace(g, &kinematic);
    let units = g.div(dynamic_trace, kinematic_trace);
    let lambda2 = g.mul(kin.lambda2, units);
    for (i, row) in damped.iter_mut().enumerate() {
        let d = g.scale(scales[i] * scales[i], lambda2);
        row[i] = g.add(row[i], d);
    }
    let af = Ldlt::new(g, &damped);
    let force = af.solve(g, &v);
    let jt_force = solve::mat_t_vec(g, &je, &force);
    // τ₀ = tau0 − k_n q̇; Nᵀ τ₀ = τ₀ − Jᵀ Λ J H⁻¹ τ₀.
    let tau0: Vec<Id> = (0..n)
        .map(|i| {
            let input = g.var(Var::Input(i as u16));
            let d = g.mul(t.null_space, cx.qd[i]);
            g.sub(input, d)
        })
        .collect();
    let hinv_tau0 = hf.solve(g, &tau0);
    let j_hinv_tau0 = solve::mat_vec(g, &je, &hinv_tau0);
    let lam = af.solve(g, &j_hinv_tau0);
    let back = solve::mat_t_vec(g, &je, &lam);
    let value = (0..n)
        .map(|i| {
            g.linear(
                0.0,
                &[
                    (jt_force[i], 1.0),
                    (nle[i], 1.0),
                    (tau0[i], 1.0),
                    (back[i], -1.0),
                ],
            )
        })
        .collect();
    Built {
        rates: None,
        value,
        report: Some(report),
    }
}

/// The doc lines that show each constraint's expression, in priority order
/// (none without constraints). The expressions are
/// [`CExpr::to_source`](crate::constraint::CExpr::to_source): one line each,
/// names as escaped string literals, in a fenced block, so no name can end
/// the block or put Markdown or HTML into the docs.
fn constraint_notes(model: &Model, constraints: &[Constraint]) -> Vec<String> {
    if constraints.is_empty() {
        return Vec::new();
    }
    let mut notes = vec![
        String::new(),
        "The constraint functions `x_c`, in priority order (their rows follow the end-effector task's):".to_string(),
        String::new(),
        "```text".to_string(),
    ];
    notes.extend(
        constraints
            .iter()
            .map(|c| format!("{} = {}", c.name, c.expr.to_source(model))),
    );
    notes.push("```".to_string());
    notes
}

/// Builds the task functions (`task`, `task_jacobian`, `task_jdot_qd`) and
/// the laws; returns them with the row scales of the augmented task.
pub fn build(
    g: &mut Graph,
    model: &Model,
    canon: &Canonical,
    ee: usize,
    spec: &ControlSpec,
    identification: Option<&crate::regressor::Identification>,
) -> (Vec<Function>, Vec<f64>) {
    // Velocity coordinates: the DoFs, and the base's on a moving base.
    let n = model.nv();
    let nq = model.nq();
    let kind = spec.task;
    let r = spec.constraints.len();
    let m = kind.rows();
    let aug = task::augmented(g, model, canon, ee, kind, &spec.constraints);
    let scales = task_scales(g, model, ee, &aug, m);
    let names: Vec<&str> = spec.constraints.iter().map(|c| c.name.as_str()).collect();
    let notes = constraint_notes(model, &spec.constraints);
    let mut out = vec![
        Function {
            name: "task",
            doc: format!(
                "The augmented task `x = [x_e; x_c]`: end-effector position, rotation (root ← ee) and the constraint values {names:?}."
            ),
            notes: notes.clone(),
            args: vec![Arg::Q],
            outputs: vec![
                Output {
                    name: "position",
                    shape: Shape::Vector(3),
                    roots: aug.position.to_vec(),
                },
                Output {
                    name: "rotation",
                    shape: Shape::Matrix(3, 3),
                    roots: aug.rotation.iter().flatten().copied().collect(),
                },
                Output {
                    name: "constraints",
                    shape: Shape::Vector(r),
                    roots: aug.constraints.clone(),
                },
            ],
            ret: Ret::Arrays,
        },
        Function {
            name: "task_jacobian",
            doc: format!(
                "The augmented Jacobian `J = [J_e; J_c]` ({} x {n}): the {} task rows then one row per constraint, `J_c = ∂f_c/∂q`.",
                m + r,
                kind.name()
            ),
            notes: notes.clone(),
            args: vec![Arg::Q],
            outputs: vec![Output {
                name: "jacobian",
                shape: Shape::Matrix(m + r, n),
                roots: aug.jacobian.iter().flatten().copied().collect(),
            }],
            ret: Ret::Arrays,
        },
        Function {
            name: "task_jdot_qd",
            doc: "The augmented drift `J̇ q̇` (task rows, then constraint rows `q̇ᵀ ∇²f_c q̇`).".into(),
            notes: notes.clone(),
            args: vec![Arg::Q, Arg::Qd],
            outputs: vec![Output {
                name: "jdot_qd",
                shape: Shape::Vector(m + r),
                roots: aug.jdot_qd.clone(),
            }],
            ret: Ret::Arrays,
        },
    ];
    let mut laws = spec.laws.clone();
    laws.sort();
    laws.dedup();
    if laws.is_empty() {
        return (out, scales);
    }
    let q: Vec<Id> = (0..nq).map(|i| g.var(Var::Q(i as u16))).collect();
    let qd: Vec<Id> = (0..n).map(|i| g.var(Var::Qd(i as u16))).collect();
    // The task-space and the joint-space structs both start at the first
    // struct slot: no law takes both.
    let (t, target_arg, gains_arg) = task_inputs(g, kind, r, FIRST_STRUCT_INPUT);
    let (joint, joint_target_arg, joint_gains_arg, next) = joint_inputs(g, n, FIRST_STRUCT_INPUT);
    let (adaptation, adaptation_arg) = match identification {
        Some(id) if laws.contains(&Law::SlotineLi) => {
            let (inputs, arg) = adaptation_inputs(g, &id.base.columns, next);
            (Some(inputs), Some(arg))
        }
        _ => (None, None),
    };
    let e = task_error(g, kind, &aug, &t);
    let ke: Vec<Id> = e.iter().zip(&t.kp).map(|(&e, &k)| g.mul(e, k)).collect();
    let velocity_ref: Vec<Id> = t
        .velocity
        .iter()
        .zip(&ke)
        .map(|(&v, &k)| g.add(v, k))
        .collect();
    let jqd = solve::mat_vec(g, &aug.jacobian, &qd);
    let accel_ref: Vec<Id> = (0..m + r)
        .map(|i| {
            let verr = g.sub(t.velocity[i], jqd[i]);
            let d = g.mul(t.kd[i], verr);
            g.linear(
                0.0,
                &[
                    (t.acceleration[i], 1.0),
                    (d, 1.0),
                    (ke[i], 1.0),
                    (aug.jdot_qd[i], -1.0),
                ],
            )
        })
        .collect();
    // The end-effector rows' measures, shared by every law's report.
    let je = &aug.jacobian[..m];
    let a = solve::mul_transposed(g, je, je);
    let det = Ldlt::new(g, &a).determinant(g);
    let zero = g.constant(0.0);
    let det = g.max(det, zero);
    let manipulability = g.sqrt(det);
    let task = Dls::new(g, je.to_vec(), &scales[..m], t.damping, t.threshold);
    let infinity = g.constant(f64::INFINITY);
    let mut cx = LawContext {
        g,
        canon,
        n,
        m,
        r,
        aug: &aug,
        t: &t,
        joint: &joint,
        q: &q,
        qd: &qd,
        ke,
        velocity_ref,
        accel_ref,
        jqd,
        scales: scales.clone(),
        manipulability,
        task_singular_value: task.singular_value,
        infinity,
        adaptation: adaptation.as_ref(),
        model,
    };
    for law in laws {
        let entry = law.entry();
        let built = (entry.build)(&mut cx);
        let args = entry
            .args
            .iter()
            .map(|a| match a {
                LawArg::Q => Arg::Q,
                LawArg::Qd => Arg::Qd,
                LawArg::Target => target_arg.clone(),
                LawArg::Gains => gains_arg.clone(),
                LawArg::JointTarget => joint_target_arg.clone(),
                LawArg::JointGains => joint_gains_arg.clone(),
                LawArg::Tau0 => Arg::Inputs {
                    name: "tau0",
                    first: 0,
                },
                LawArg::Adaptation => adaptation_arg
                    .clone()
                    .expect("the adaptive law is built with its identification"),
            })
            .collect();
        let value = Output {
            name: "value",
            shape: Shape::Vector(n),
            roots: built.value,
        };
        let rates = built.rates;
        let (outputs, ret) = match (entry.returns, built.report) {
            (Returns::Command, Some(report)) => (
                vec![
                    value,
                    Output {
                        name: "conditioning",
                        shape: Shape::Vector(CONDITIONING_FIELDS.len()),
                        roots: report.roots(),
                    },
                ],
                Ret::Command,
            ),
            (Returns::Adaptive, _) => {
                let rates = rates.unwrap_or_default();
                (
                    vec![
                        Output {
                            name: "tau",
                            ..value
                        },
                        Output {
                            name: "parameter_rate",
                            shape: Shape::Vector(rates.len()),
                            roots: rates,
                        },
                    ],
                    Ret::Arrays,
                )
            }
            _ => (
                vec![Output {
                    name: "tau",
                    ..value
                }],
                Ret::Arrays,
            ),
        };
        out.push(Function {
            name: entry.name,
            doc: entry.doc.into(),
            // The constraints are rows of the target's task.
            notes: if entry.args.contains(&LawArg::Target) {
                notes.clone()
            } else {
                Vec::new()
            },
            args,
            outputs,
            ret,
        });
    }
    (out, scales)
}

/// The parameter estimate and gains struct of the adaptive law
/// (`kinodyn::control::Adaptation<P>`), from input slot `base`.
fn adaptation_inputs(g: &mut Graph, columns: &[usize], base: u16) -> (AdaptationInputs, Arg) {
    let p = columns.len();
    let ty = ControlType {
        name: "Adaptation",
        size: p,
    };
    let mut layout = Layout::new("estimate", ty, base);
    let parameters = layout.array(g, "parameters", &[], p);
    let gain = layout.array(g, "gain", &[], p);
    let inputs = AdaptationInputs {
        parameters,
        gain,
        columns: columns.to_vec(),
    };
    (inputs, layout.arg())
}

/// The joint-space reference and gains structs of computed torque, and the
/// next free input slot.
fn joint_inputs(g: &mut Graph, n: usize, base: u16) -> (JointInputs, Arg, Arg, u16) {
    let joint = |name| ControlType { name, size: n };
    let mut jt = Layout::new("reference", joint("JointTarget"), base);
    let q = jt.array(g, "q", &[], n);
    let qd = jt.array(g, "qd", &[], n);
    let qdd = jt.array(g, "qdd", &[], n);
    let mut jg = Layout::new("gains", joint("JointGains"), jt.next);
    let kp = jg.array(g, "kp", &[], n);
    let kd = jg.array(g, "kd", &[], n);
    let next = jg.next;
    (JointInputs { q, qd, qdd, kp, kd }, jt.arg(), jg.arg(), next)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `Report::roots` lists the fields in `CONDITIONING_FIELDS` order, the
    /// names the emitter gives them.
    #[test]
    fn report_roots_follow_the_conditioning_fields() {
        let mut g = Graph::new();
        let [a, b, c, d] = [0, 1, 2, 3].map(|i| g.var(Var::Input(i)));
        let report = Report {
            manipulability: a,
            singular_value: b,
            damping: c,
            constraint_conditioning: d,
        };
        assert_eq!(
            CONDITIONING_FIELDS,
            [
                "manipulability",
                "singular_value",
                "damping",
                "constraint_conditioning"
            ]
        );
        assert_eq!(report.roots(), [a, b, c, d]);
    }
}
