#[kinodyn::derive_robot("../../robots/ur5.urdf", functions = [kinematics])]
struct Ur5;

fn main() {}
