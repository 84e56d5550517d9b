#[kinodyn::derive_robot("../../corpus/bad/floating-joint.urdf", ee = "arm")]
struct Robot;

fn main() {}
