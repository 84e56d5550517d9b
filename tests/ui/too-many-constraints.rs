// r ≤ n − m: the error is on the first constraint that does not fit.
// UR5: n = 6, a position task (m = 3) leaves room for three.
#[kinodyn::derive_robot(
    "../../robots/ur5.urdf",
    ee = "tool0",
    task = position,
    constraint(a = q[0]),
    constraint(b = q[1]),
    constraint(c = q[2]),
    constraint(d = q[3]),
)]
struct Ur5;

// Panda: n = 7, a pose task (the default, m = 6) leaves room for one.
#[kinodyn::derive_robot(
    "../../robots/panda.urdf",
    ee = "panda_hand_tcp",
    constraint(elbow_side = pos("panda_link4").y),
    constraint(limits = joint_limits()),
    control = [clik, task_priority],
)]
struct Panda;

// A double pendulum (n = 2) cannot follow even a position task.
#[kinodyn::derive_robot(
    "../../robots/double_pendulum_continuous.urdf",
    ee = "link2",
    task = position,
    control = [clik],
)]
struct Pendulum;

fn main() {}
