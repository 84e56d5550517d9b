// `task` and `control` are given once (only `constraint` repeats).
#[kinodyn::derive_robot(
    "../../robots/ur5.urdf",
    ee = "tool0",
    task = position,
    control = [clik],
    task = pose,
    control = [task_priority],
)]
struct Ur5;

fn main() {}
