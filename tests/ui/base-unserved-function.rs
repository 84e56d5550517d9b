// A moving base does not serve the derivatives yet: the error is on the
// `functions` list.
#[kinodyn::derive_robot(
    "../../robots/ur5.urdf",
    ee = "tool0",
    base = floating,
    functions = [kinematics, derivatives]
)]
struct FloatingUr5;

fn main() {}
