//! Scenario (f): the paper's task priority on a redundant mobile
//! manipulator, the Panda on a planar base (n = 10,
//! `q = [x, y, θ, 7 joints]`, `v = [vx, vy, ω, …]` in the base frame).
//!
//! The hand keeps its home orientation and travels 1.2 m forward and 0.4 m
//! sideways in 8 s, far beyond the arm's reach from where the base stands:
//! the base has to carry it. Priority 1 is the hand's pose (exact), priority
//! 2 the base heading `θ = 0.3` rad (from 0: the base turns, the hand does
//! not), priority 3 the base's clearance from a pillar (the constraint
//! `intrusion` of [`generated_example::pillar`], target 0), priority 4 the
//! joints' distance from their range middles (`joint_limits()`, as small as
//! the rest allows), so the arm stays folded near its home while the base
//! drives. `q` moves by `kinodyn::configuration::integrate` (the SE(2)
//! exponential).
//!
//! **The pillar** ([`generated_example::pillar`]). Without it the base's
//! origin passes 0.198 m from the pillar's axis (at t = 4.50 s): a base disc
//! of 0.25 m around it would overlap the 0.15 m pillar by 0.20 m. The
//! pillar's constraint is one-sided, the squared intrusion into a 5 cm band
//! around the pillar, zero (its row too, to rounding) while the disc keeps
//! 5 cm away, so the run is unchanged until the base reaches the band (at
//! t = 2.85 s); inside the band the row holds
//! the intrusion and undoes it at the rate `KP_CONSTRAINTS[1]`, the base
//! slides along the band's edge (within 0.32 mm of it) and the arm makes up
//! for it. Nothing asks the base to leave the edge, so it ends the run there
//! (at (0.995, 0.384) instead of (0.984, 0.628)). A gain of 0
//! would not disable the row (it would freeze the intrusion instead), so the
//! run without it is the reference's law on the task with that row left out
//! (the generated law of today's three levels is that law to 1e-13).

use std::hint::black_box;

use crate::scenarios::{DT, DURATION, HOME, Summary};
use crate::timing::time_ns;
use generated_example::panda_mobile::PandaMobile as P;
use generated_example::{mobile_reference_task, pillar};
use kinodyn::configuration::{BaseKind, integrate};
use kinodyn::control::reference as law;
use kinodyn::control::{Gains, Target};
use kinodyn::nalgebra::Matrix3;
use kinodyn::{Reference, Robot};

const N: usize = 10;
/// How far the hand travels (m): forward, sideways.
const TRAVEL: [f64; 2] = [1.2, 0.4];
/// The base heading asked for (rad): the base turns while the hand does not.
const HEADING: f64 = 0.3;
/// The gains of the constraints (1/s): heading, pillar, centring.
const KP_CONSTRAINTS: [f64; 3] = [5.0, 2.0, 1.0];
/// The row of the pillar's constraint in the augmented task.
const PILLAR_ROW: usize = 7;

/// The distance of the base's origin from the pillar's axis (m).
fn pillar_distance(q: &[f64; N]) -> f64 {
    (q[0] - pillar::AXIS[0]).hypot(q[1] - pillar::AXIS[1])
}

/// The pillar's constraint value at that distance (`intrusion`, 1 when the
/// disc touches the pillar): for the run without the pillar's row.
fn band_intrusion(distance: f64) -> f64 {
    ((pillar::INFLUENCE - distance).max(0.0) / pillar::MARGIN).powi(2)
}

/// The configuration the scenario starts in: the base at the origin, the
/// arm at the Panda's home.
pub fn start() -> [f64; N] {
    let mut q = [0.0; N];
    q[3..].copy_from_slice(&HOME);
    q
}

/// The hand's reference at `t`: a smooth (cosine) ramp from `p0` by
/// [`TRAVEL`], with its velocity.
fn hand_at(p0: [f64; 3], t: f64) -> ([f64; 3], [f64; 3]) {
    let s = 0.5 * (1.0 - (std::f64::consts::PI * t / DURATION).cos());
    let ds = 0.5 * std::f64::consts::PI / DURATION * (std::f64::consts::PI * t / DURATION).sin();
    let p = [p0[0] + TRAVEL[0] * s, p0[1] + TRAVEL[1] * s, p0[2]];
    let v = [TRAVEL[0] * ds, TRAVEL[1] * ds, 0.0];
    (p, v)
}

/// (f) Task priority on the Panda on a planar base.
pub fn mobile_manipulator() -> Summary {
    let model = <P as Robot<N>>::model();
    let ee = model
        .frame_index(P::END_EFFECTOR)
        .expect("generated for this link");
    let mut reference = Reference::new(&model);
    let mut q = start();
    let (p0, r0, _) = P::task(&q);
    let mut gains = Gains::uniform(50.0, 0.0);
    gains.kp_constraints = KP_CONSTRAINTS;
    let mut summary = Summary {
        key: "f_mobile_manipulator",
        title: "(f) task priority on a planar base (n = 10): hand pose exact over its 1.26 m path while the base carries it, turns 0.3 rad and keeps its disc 5 cm clear of a pillar, joints centred".to_string(),
        joint_limits_respected: true,
        constraint_label: "heading error (rad)",
        ..Summary::default()
    };
    let (mut position, mut orientation, mut heading, mut residual, mut travel) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let (mut distance, mut intrusion) = (Vec::new(), Vec::new());
    let mut states = Vec::new();
    let steps = (DURATION / DT) as usize;
    let mut worst_law = 0.0f64;
    for k in 0..=steps {
        let t = k as f64 * DT;
        let (pd, vd) = hand_at(p0, t);
        let mut target = Target::at(pd, r0, [HEADING, 0.0, 0.0]);
        target.velocity[..3].copy_from_slice(&vd);
        let (p, r, c) = P::task(&q);
        let ep = (0..3).map(|i| (p[i] - pd[i]).powi(2)).sum::<f64>().sqrt();
        let rm = Matrix3::from_fn(|i, j| r[i][j]);
        let rd = Matrix3::from_fn(|i, j| r0[i][j]);
        let eo = (((rm.transpose() * rd).trace() - 1.0) / 2.0)
            .clamp(-1.0, 1.0)
            .acos();
        summary.max_position_error = summary.max_position_error.max(ep);
        summary.max_orientation_error = summary.max_orientation_error.max(eo);
        let eh = (c[0] - HEADING).abs();
        summary.max_constraint_error = summary.max_constraint_error.max(eh);
        summary.final_position_error = ep;
        summary.final_orientation_error = eo;
        summary.final_constraint_error = eh;
        summary.any_nan |= q.iter().any(|x| !x.is_finite());
        summary.joint_limits_respected &=
            (0..7).all(|i| q[3 + i] >= P::LOWER_LIMITS[i] && q[3 + i] <= P::UPPER_LIMITS[i]);
        position.push((t, ep));
        orientation.push((t, eo));
        heading.push((t, eh));
        travel.push((t, (q[0] * q[0] + q[1] * q[1]).sqrt()));
        distance.push((t, pillar_distance(&q)));
        intrusion.push((t, c[1]));
        if k == steps {
            break;
        }
        let cmd = P::task_priority(&q, &target, &gains);
        // The hand's rows are met exactly: J_e v = ẋ_d + K e.
        let s = mobile_reference_task(&mut reference, ee, &q);
        let e = law::task_error(&s, &target);
        let je = P::task_jacobian(&q);
        let worst = (0..6)
            .map(|row| {
                let got: f64 = (0..N).map(|j| je[row][j] * cmd.value[j]).sum();
                (got - (target.velocity[row] + gains.kp[row] * e[row])).abs()
            })
            .fold(0.0, f64::max);
        residual.push((t, worst));
        summary.max_priority_residual =
            Some(summary.max_priority_residual.unwrap_or(0.0).max(worst));
        if k % 97 == 0 {
            // The generated law against the reference law, on the way.
            let (want, _) = law::task_priority(&s, &target, &gains);
            let diff = (0..N)
                .map(|j| (cmd.value[j] - want[j]).abs() / want[j].abs().max(1.0))
                .fold(0.0, f64::max);
            worst_law = worst_law.max(diff);
            states.push((q, target));
        }
        q = integrate::<N, N>(BaseKind::Planar, &q, &cmd.value, DT);
    }
    let g = time_ns(|k| {
        let (q, t) = &states[k % states.len()];
        black_box(P::task_priority(black_box(q), t, &gains));
    });
    let r = time_ns(|k| {
        let (q, t) = &states[k % states.len()];
        let s = mobile_reference_task(&mut reference, ee, black_box(q));
        black_box(law::task_priority(&s, t, &gains));
    });
    let (_, _, c) = P::task(&q);
    let without = without_pillar_row(p0, r0);
    let clearance = |d: &[(f64, f64)]| {
        d.iter().map(|p| p.1).fold(f64::INFINITY, f64::min) - pillar::RADIUS - pillar::FOOTPRINT
    };
    summary.ns_generated = g;
    summary.ns_reference = r;
    summary.extra = vec![
        ("base travel (m)", (q[0] * q[0] + q[1] * q[1]).sqrt()),
        (
            "min clearance base disc (r 0.25 m) to pillar (m)",
            clearance(&distance),
        ),
        (
            "the same without the pillar's row (reference law) (m)",
            clearance(&without),
        ),
        ("final joint centring joint_limits()", c[2]),
        ("generated vs reference law, worst", worst_law),
    ];
    summary.curves = vec![
        ("position error (m)", position),
        ("orientation error (rad)", orientation),
        ("heading error (rad)", heading),
        ("|J_e v − ẋ_e,ref|", residual),
        ("base distance from start (m)", travel),
        ("pillar band intrusion", intrusion),
        (
            "same, no pillar row",
            without
                .iter()
                .map(|&(t, d)| (t, band_intrusion(d)))
                .collect(),
        ),
    ];
    summary
}

/// The run without the pillar's constraint: the reference's task-priority
/// law on the task with the pillar's row left out (hand, heading,
/// centring), the same gains and targets. Returns the distance of the base's
/// origin from the pillar's axis over time.
fn without_pillar_row(p0: [f64; 3], r0: [[f64; 3]; 3]) -> Vec<(f64, f64)> {
    let model = <P as Robot<N>>::model();
    let ee = model
        .frame_index(P::END_EFFECTOR)
        .expect("generated for this link");
    let mut reference = Reference::new(&model);
    let mut gains = Gains::uniform(50.0, 0.0);
    gains.kp_constraints = [KP_CONSTRAINTS[0], KP_CONSTRAINTS[2]];
    let keep: Vec<usize> = (0..9).filter(|&row| row != PILLAR_ROW).collect();
    let mut q = start();
    let mut distance = Vec::new();
    let steps = (DURATION / DT) as usize;
    for k in 0..=steps {
        let t = k as f64 * DT;
        distance.push((t, pillar_distance(&q)));
        if k == steps {
            break;
        }
        let (pd, vd) = hand_at(p0, t);
        let mut target = Target::at(pd, r0, [HEADING, 0.0]);
        target.velocity[..3].copy_from_slice(&vd);
        let mut s = mobile_reference_task(&mut reference, ee, &q);
        s.jacobian = s.jacobian.select_rows(&keep);
        s.jdot_qd = s.jdot_qd.select_rows(&keep);
        s.constraints.remove(PILLAR_ROW - 6);
        s.scales.remove(PILLAR_ROW);
        let (v, _) = law::task_priority(&s, &target, &gains);
        let v: [f64; N] = std::array::from_fn(|j| v[j]);
        q = integrate::<N, N>(BaseKind::Planar, &q, &v, DT);
    }
    distance
}
