#[kinodyn::derive_robot(ee = "tool0")]
struct NoPath;

#[kinodyn::derive_robot]
struct NoArguments;

#[kinodyn::derive_robot(ee = "tool0", "../../robots/ur5.urdf")]
struct PathLast;

fn main() {}
