//! The five control scenarios of the demo on the 7-joint Panda with a pose
//! task and the constraint function `elbow_side = pos("panda_link4").y`.

use std::hint::black_box;

use crate::timing::time_ns;
use generated_example::panda_control::PandaControl as P;
use generated_example::reference_task;
use kinodyn::control::reference as law;
use kinodyn::control::{Adaptation, Command, Gains, JointGains, JointTarget, Target};
use kinodyn::nalgebra::{DVector, Matrix3};
use kinodyn::sim::{Simulator, scaled_masses};
use kinodyn::trajectory::Circle;
use kinodyn::{Reference, Robot};

const N: usize = 7;
/// Control period (1 kHz).
pub const DT: f64 = 0.001;
/// Duration of every scenario (two turns of the circle).
pub const DURATION: f64 = 8.0;
/// The Panda's usual home configuration.
pub const HOME: [f64; N] = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];

/// What one scenario measured.
#[derive(Clone, Debug, Default)]
pub struct Summary {
    pub key: &'static str,
    pub title: String,
    pub max_position_error: f64,
    pub final_position_error: f64,
    pub max_orientation_error: f64,
    pub final_orientation_error: f64,
    pub max_constraint_error: f64,
    pub final_constraint_error: f64,
    pub max_priority_residual: Option<f64>,
    pub joint_limits_respected: bool,
    pub any_nan: bool,
    pub ns_generated: f64,
    pub ns_reference: f64,
    /// A controller run alongside for comparison: its name and its maximum
    /// and final position errors over the last turn (m).
    pub baseline: Option<(&'static str, f64, f64)>,
    /// Curves for the plot: (label, (t, value) points).
    pub curves: Vec<(&'static str, Vec<(f64, f64)>)>,
    /// What the constraint error measures (`elbow-side error (m)` when empty).
    pub constraint_label: &'static str,
    /// Further figures: (name, value).
    pub extra: Vec<(&'static str, f64)>,
}

impl Summary {
    pub fn ratio(&self) -> f64 {
        self.ns_reference / self.ns_generated
    }
}

/// Errors of the actual configuration against the desired pose and constraint.
struct Tracker {
    summary: Summary,
    position: Vec<(f64, f64)>,
    orientation: Vec<(f64, f64)>,
    constraint: Vec<(f64, f64)>,
    residual: Vec<(f64, f64)>,
}

impl Tracker {
    fn new(key: &'static str, title: &str) -> Tracker {
        Tracker {
            summary: Summary {
                key,
                title: title.to_string(),
                joint_limits_respected: true,
                ..Summary::default()
            },
            position: Vec::new(),
            orientation: Vec::new(),
            constraint: Vec::new(),
            residual: Vec::new(),
        }
    }

    fn record(&mut self, t: f64, q: &[f64; N], target: &Target<1>) {
        let (p, r, c) = P::task(q);
        let ep = (0..3)
            .map(|i| (p[i] - target.position[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        let eo = angle_between(&r, &target.rotation);
        let ec = (c[0] - target.constraints[0]).abs();
        let s = &mut self.summary;
        s.max_position_error = s.max_position_error.max(ep);
        s.max_orientation_error = s.max_orientation_error.max(eo);
        s.max_constraint_error = s.max_constraint_error.max(ec);
        s.final_position_error = ep;
        s.final_orientation_error = eo;
        s.final_constraint_error = ec;
        s.any_nan |= q.iter().any(|x| !x.is_finite());
        s.joint_limits_respected &=
            (0..N).all(|i| q[i] >= P::LOWER_LIMITS[i] && q[i] <= P::UPPER_LIMITS[i]);
        self.position.push((t, ep));
        self.orientation.push((t, eo));
        self.constraint.push((t, ec));
    }

    fn finish(mut self, ns_generated: f64, ns_reference: f64) -> Summary {
        self.summary.ns_generated = ns_generated;
        self.summary.ns_reference = ns_reference;
        self.summary.curves = vec![
            ("position error (m)", self.position),
            ("orientation error (rad)", self.orientation),
            ("elbow-side error (m)", self.constraint),
        ];
        if !self.residual.is_empty() {
            self.summary
                .curves
                .push(("|J_e q̇ − ẋ_e,ref|", self.residual));
        }
        self.summary
    }
}

fn angle_between(r: &[[f64; 3]; 3], rd: &[[f64; 3]; 3]) -> f64 {
    let r = Matrix3::from_fn(|i, j| r[i][j]);
    let rd = Matrix3::from_fn(|i, j| rd[i][j]);
    (((r.transpose() * rd).trace() - 1.0) / 2.0)
        .clamp(-1.0, 1.0)
        .acos()
}

/// The circle every scenario tracks: 10 cm radius in the vertical y–z plane,
/// one turn in 4 s, starting at the home pose.
fn circle(p0: [f64; 3]) -> Circle {
    let (u, w) = ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
    let radius = 0.1;
    Circle {
        center: [
            p0[0] - radius * u[0],
            p0[1] - radius * u[1],
            p0[2] - radius * u[2],
        ],
        radius,
        u,
        w,
        period: 4.0,
    }
}

fn target_at(c: &Circle, t: f64, rotation: [[f64; 3]; 3], elbow: f64) -> Target<1> {
    let s = c.at(t);
    let mut target = Target::at(s.p, rotation, [elbow]);
    target.velocity[..3].copy_from_slice(&s.v);
    target.acceleration[..3].copy_from_slice(&s.a);
    target
}

struct Context {
    reference: Reference,
    ee: usize,
    home_rotation: [[f64; 3]; 3],
    home_position: [f64; 3],
    home_elbow: f64,
}

impl Context {
    fn new() -> Context {
        let model = <P as Robot<N>>::model();
        let ee = model
            .frame_index(P::END_EFFECTOR)
            .expect("generated for this link");
        let (p, r, c) = P::task(&HOME);
        Context {
            reference: Reference::new(&model),
            ee,
            home_rotation: r,
            home_position: p,
            home_elbow: c[0],
        }
    }
}

/// A kinematic CLIK-type scenario (velocity-controlled joints).
fn kinematic(
    ctx: &mut Context,
    mut tracker: Tracker,
    elbow: f64,
    gains: Gains<1>,
    law_fn: fn(&[f64; N], &Target<1>, &Gains<1>) -> Command<N>,
    reference_fn: fn(
        &law::TaskState,
        &Target<1>,
        &Gains<1>,
    ) -> (DVector<f64>, kinodyn::control::Conditioning),
    track_priority: bool,
) -> Summary {
    let c = circle(ctx.home_position);
    let mut q = HOME;
    let mut states = Vec::new();
    let steps = (DURATION / DT) as usize;
    for k in 0..=steps {
        let t = k as f64 * DT;
        let target = target_at(&c, t, ctx.home_rotation, elbow);
        tracker.record(t, &q, &target);
        if k == steps {
            break;
        }
        let cmd = law_fn(&q, &target, &gains);
        if track_priority {
            let (p, r, x) = P::task(&q);
            let s = law::TaskState {
                position: p.into(),
                rotation: Matrix3::from_fn(|i, j| r[i][j]),
                constraints: x.to_vec(),
                jacobian: kinodyn::nalgebra::DMatrix::zeros(7, N),
                jdot_qd: DVector::zeros(7),
                task_rows: 6,
                scales: P::TASK_SCALES.to_vec(),
            };
            let e = law::task_error(&s, &target);
            let je = P::task_jacobian(&q);
            let worst = (0..6)
                .map(|r| {
                    let got: f64 = (0..N).map(|j| je[r][j] * cmd.value[j]).sum();
                    (got - (target.velocity[r] + gains.kp[r] * e[r])).abs()
                })
                .fold(0.0, f64::max);
            tracker.residual.push((t, worst));
            let best = tracker
                .summary
                .max_priority_residual
                .unwrap_or(0.0)
                .max(worst);
            tracker.summary.max_priority_residual = Some(best);
        }
        if k % 97 == 0 {
            states.push((q, target));
        }
        for i in 0..N {
            q[i] += DT * cmd.value[i];
        }
    }
    let g = time_ns(|k| {
        let (q, t) = &states[k % states.len()];
        black_box(law_fn(black_box(q), t, &gains));
    });
    let (reference, ee) = (&mut ctx.reference, ctx.ee);
    let r = time_ns(|k| {
        let (q, t) = &states[k % states.len()];
        let s = reference_task(reference, ee, black_box(q), &[0.0; N]);
        black_box(reference_fn(&s, t, &gains));
    });
    tracker.finish(g, r)
}

/// (a) CLIK tracking a circle with the elbow swung 10 cm sideways by the augmented constraint.
pub fn clik_circle() -> Summary {
    let mut ctx = Context::new();
    let elbow = ctx.home_elbow + 0.1;
    let gains = Gains::uniform(50.0, 0.0);
    kinematic(
        &mut ctx,
        Tracker::new(
            "a_clik_circle",
            "(a) CLIK (damped pseudoinverse of the augmented Jacobian), circle, elbow swung 10 cm sideways",
        ),
        elbow,
        gains,
        P::clik,
        law::clik,
        false,
    )
}

/// (b) Task priority with a constraint that conflicts with the task.
pub fn priority_conflict() -> Summary {
    let mut ctx = Context::new();
    let elbow = ctx.home_elbow + 0.8; // out of reach while the hand tracks the circle
    let mut gains = Gains::uniform(50.0, 0.0);
    gains.kp_constraints = [2.0];
    kinematic(
        &mut ctx,
        Tracker::new(
            "b_priority_conflict",
            "(b) task priority, circle, elbow asked 80 cm sideways: the constraint gives way",
        ),
        elbow,
        gains,
        P::task_priority,
        law::task_priority,
        true,
    )
}

/// (c) Computed torque on a plant with 10 % more mass, tracking the joint
/// references of second-order CLIK.
pub fn computed_torque() -> Summary {
    let mut ctx = Context::new();
    let c = circle(ctx.home_position);
    let elbow = ctx.home_elbow + 0.1;
    let model = <P as Robot<N>>::model();
    let mut plant = Simulator::<N>::new(&scaled_masses(&model, 1.1), HOME, DT);
    let clik_gains = Gains::uniform(100.0, 20.0).null_space(5.0);
    let joint_gains = JointGains {
        kp: [400.0; N],
        kd: [40.0; N],
    };
    let (mut qd_ref, mut qdot_ref) = (HOME, [0.0; N]);
    let mut tracker = Tracker::new(
        "c_computed_torque",
        "(c) computed torque, 10 % mass error, references from second-order CLIK",
    );
    let mut states = Vec::new();
    let steps = (DURATION / DT) as usize;
    for k in 0..=steps {
        let t = k as f64 * DT;
        let target = target_at(&c, t, ctx.home_rotation, elbow);
        tracker.record(t, &plant.q, &target);
        if k == steps {
            break;
        }
        let qdd_ref = P::clik2(&qd_ref, &qdot_ref, &target, &clik_gains).value;
        let reference = JointTarget {
            q: qd_ref,
            qd: qdot_ref,
            qdd: qdd_ref,
        };
        let tau = P::computed_torque(&plant.q, &plant.qd, &reference, &joint_gains);
        if k % 97 == 0 {
            states.push((plant.q, plant.qd, reference));
        }
        plant.step_torque(&tau);
        for i in 0..N {
            qdot_ref[i] += DT * qdd_ref[i];
            qd_ref[i] += DT * qdot_ref[i];
        }
    }
    let g = time_ns(|k| {
        let (q, qd, r) = &states[k % states.len()];
        black_box(P::computed_torque(black_box(q), qd, r, &joint_gains));
    });
    let reference = &mut ctx.reference;
    let r = time_ns(|k| {
        let (q, qd, jt) = &states[k % states.len()];
        black_box(law::computed_torque(
            black_box(q),
            qd,
            jt,
            &joint_gains,
            |u| reference.inverse_dynamics(q, qd, u),
        ));
    });
    tracker.finish(g, r)
}

/// (d) Task-space nonlinear decoupling on the augmented task.
pub fn decoupling() -> Summary {
    let mut ctx = Context::new();
    let c = circle(ctx.home_position);
    let elbow = ctx.home_elbow + 0.1;
    let model = <P as Robot<N>>::model();
    let mut plant = Simulator::<N>::new(&model, HOME, DT);
    let gains = Gains::uniform(100.0, 20.0).null_space(5.0);
    let mut tracker = Tracker::new(
        "d_decoupling",
        "(d) task-space nonlinear decoupling on the augmented task (eq. 23), circle, elbow swung 10 cm sideways",
    );
    let mut states = Vec::new();
    let steps = (DURATION / DT) as usize;
    for k in 0..=steps {
        let t = k as f64 * DT;
        let target = target_at(&c, t, ctx.home_rotation, elbow);
        tracker.record(t, &plant.q, &target);
        if k == steps {
            break;
        }
        let cmd = P::decoupling(&plant.q, &plant.qd, &target, &gains);
        if k % 97 == 0 {
            states.push((plant.q, plant.qd, target));
        }
        plant.step_torque(&cmd.value);
    }
    let g = time_ns(|k| {
        let (q, qd, t) = &states[k % states.len()];
        black_box(P::decoupling(black_box(q), qd, t, &gains));
    });
    let (reference, ee) = (&mut ctx.reference, ctx.ee);
    let r = time_ns(|k| {
        let (q, qd, t) = &states[k % states.len()];
        let s = reference_task(reference, ee, black_box(q), qd);
        let (y, _) = law::decoupling_acceleration(&s, &DVector::from_column_slice(qd), t, &gains);
        black_box(reference.inverse_dynamics(q, qd, y.as_slice()));
    });
    tracker.finish(g, r)
}

/// The plant of scenario (e): every mass and inertia 30 % above the URDF's,
/// and a 2 kg point payload at the tool centre point.
fn heavier_with_payload(model: &kinodyn::Model) -> kinodyn::Model {
    let mut plant = scaled_masses(model, 1.3);
    let tcp = model
        .frame_index("panda_hand_tcp")
        .map(|f| model.frames[f].placement.translation)
        .unwrap_or([0.0; 3]);
    let payload = kinodyn::model::Inertia {
        mass: 2.0,
        com: tcp,
        inertia: [[0.0; 3]; 3],
    };
    if let Some(last) = plant.joints.last_mut() {
        last.body = last.body.combine(&payload);
    }
    plant
}

/// (e) Slotine–Li adaptive computed torque against plain computed torque,
/// both starting from the URDF's model, on a plant 30 % heavier that carries
/// an unknown 2 kg payload; references from second-order CLIK.
pub fn adaptive() -> Summary {
    let mut ctx = Context::new();
    let c = circle(ctx.home_position);
    let elbow = ctx.home_elbow + 0.1;
    let model = <P as Robot<N>>::model();
    let truth = heavier_with_payload(&model);
    let clik_gains = Gains::uniform(100.0, 20.0).null_space(5.0);
    // Computed torque at ω = 20 rad/s, ζ = 1. Slotine–Li with Λ = 20 and
    // K_D = 40 s⁻¹ times the diagonal of H at home (a fixed K_D in N m s/rad
    // that suits the shoulder is too stiff for the wrist at 1 kHz), and the
    // same adaptation gain for every base parameter.
    let ct_gains = JointGains {
        kp: [400.0; N],
        kd: [40.0; N],
    };
    let h = P::mass_matrix(&HOME);
    let sl_gains = JointGains {
        kp: [20.0; N],
        kd: std::array::from_fn(|i| 40.0 * h[i][i]),
    };
    let mut estimate = Adaptation {
        parameters: P::BASE_PARAMETERS,
        gain: [ADAPTATION_GAIN; P::BASE_PARAMETER_COUNT],
    };
    let mut adaptive_plant = Simulator::<N>::new(&truth, HOME, DT);
    let mut fixed_plant = Simulator::<N>::new(&truth, HOME, DT);
    let (mut q_ref, mut qd_ref) = (HOME, [0.0; N]);
    let mut tracker = Tracker::new(
        "e_adaptive",
        "(e) Slotine–Li adaptive control, plant +30 % mass and an unknown 2 kg payload",
    );
    let mut fixed_error = Vec::new();
    let (mut fixed_max, mut fixed_final) = (0.0f64, 0.0f64);
    let mut states = Vec::new();
    let steps = (DURATION / DT) as usize;
    let last_turn = steps / 2;
    for k in 0..=steps {
        let t = k as f64 * DT;
        let target = target_at(&c, t, ctx.home_rotation, elbow);
        tracker.record(t, &adaptive_plant.q, &target);
        let (p, _, _) = P::task(&fixed_plant.q);
        let e = (0..3)
            .map(|i| (p[i] - target.position[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        fixed_error.push((t, e));
        if k >= last_turn {
            fixed_max = fixed_max.max(e);
        }
        fixed_final = e;
        if k == steps {
            break;
        }
        let qdd_ref = P::clik2(&q_ref, &qd_ref, &target, &clik_gains).value;
        let reference = JointTarget {
            q: q_ref,
            qd: qd_ref,
            qdd: qdd_ref,
        };
        let (tau, rate) = P::slotine_li(
            &adaptive_plant.q,
            &adaptive_plant.qd,
            &reference,
            &sl_gains,
            &estimate,
        );
        if k % 97 == 0 {
            states.push((adaptive_plant.q, adaptive_plant.qd, reference, estimate));
        }
        adaptive_plant.step_torque(&tau);
        for (p, r) in estimate.parameters.iter_mut().zip(rate) {
            *p += DT * r;
        }
        let tau = P::computed_torque(&fixed_plant.q, &fixed_plant.qd, &reference, &ct_gains);
        fixed_plant.step_torque(&tau);
        for i in 0..N {
            qd_ref[i] += DT * qdd_ref[i];
            q_ref[i] += DT * qd_ref[i];
        }
    }
    let g = time_ns(|k| {
        let (q, qd, r, e) = &states[k % states.len()];
        black_box(P::slotine_li(black_box(q), qd, r, &sl_gains, e));
    });
    let reference = &mut ctx.reference;
    let r = time_ns(|k| {
        let (q, qd, jt, e) = &states[k % states.len()];
        black_box(law::slotine_li(
            black_box(q),
            qd,
            jt,
            &sl_gains,
            e,
            |qd_r, qdd_r| {
                reference
                    .adaptive_regressor(q, qd, qd_r, qdd_r)
                    .select_columns(P::BASE_COLUMNS.iter())
            },
        ));
    });
    let mut summary = tracker.finish(g, r);
    summary.baseline = Some(("computed torque, same model", fixed_max, fixed_final));
    summary
        .curves
        .push(("computed torque, same model (m)", fixed_error));
    summary
}

/// The adaptation gain `Γ` of every base parameter in scenario (e).
const ADAPTATION_GAIN: f64 = 10.0;
