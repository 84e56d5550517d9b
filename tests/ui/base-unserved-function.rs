// A moving base does not serve the regressors yet: the error is on the
// `functions` list.
#[kinodyn::derive_robot(
    "../../robots/ur5.urdf",
    ee = "tool0",
    base = floating,
    functions = [kinematics, identification]
)]
struct FloatingUr5;

fn main() {}
