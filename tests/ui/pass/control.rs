// The task-space options on the UR5 (n = 6): a position task (m = 3), two
// constraints (r = 2 ≤ n − m = 3) and two laws; only `fk` of the joint-space
// functions, to keep the compile short.
#[kinodyn::derive_robot(
    "../../../robots/ur5.urdf",
    ee = "tool0",
    functions = [fk],
    task = position,
    constraint(elbow_height = pos("forearm_link").z),
    constraint(wrist = joint("wrist_3_joint")),
    control = [clik, task_priority],
)]
pub struct Ur5;

use kinodyn::control::{Gains, Target};

fn main() {
    let mut q = [0.1, -1.2, 1.4, -1.6, -1.5, 0.3];
    let (_, _, c) = Ur5::task(&q);
    let j: [[f64; 6]; 5] = Ur5::task_jacobian(&q);
    assert!(j.iter().flatten().all(|v| v.is_finite()));

    // A reachable target: the task of a nearby configuration with the same
    // elbow height and wrist angle (`shoulder_lift` and `wrist_3` unchanged).
    let (p, r, c_goal) = Ur5::task(&[0.3, -1.2, 1.2, -1.4, -1.4, 0.3]);
    assert_eq!(c, c_goal);
    let target = Target::at(p, r, c_goal);
    let gains = Gains::uniform(5.0, 0.0);
    let start = dist(Ur5::fk(&q).0, p);
    for _ in 0..400 {
        let qd = Ur5::clik(&q, &target, &gains).value;
        for i in 0..6 {
            q[i] += 0.01 * qd[i];
        }
    }
    let end = dist(Ur5::fk(&q).0, p);
    assert!(end < 1e-4 * start, "CLIK: {start} -> {end}");
    let (_, _, c_end) = Ur5::task(&q);
    assert!((c_end[0] - c[0]).abs() < 1e-9 && (c_end[1] - c[1]).abs() < 1e-9);

    // At the target, task priority commands (almost) nothing.
    let command = Ur5::task_priority(&q, &target, &gains);
    assert!(command.value.iter().all(|v| v.abs() < 1e-3), "{command:?}");
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt()
}
