#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool")]
struct Ur5;

// No suggestion close enough: the links are listed instead.
#[kinodyn::derive_robot("../../robots/double_pendulum_continuous.urdf", ee = "gripper")]
struct Pendulum;

fn main() {}
