#[kinodyn::derive_robot("../../corpus/bad/mimic-missing-joint.urdf", ee = "arm")]
struct Robot;

fn main() {}
