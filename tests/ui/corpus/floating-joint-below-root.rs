#[kinodyn::derive_robot("../../corpus/bad/floating-joint-below-root.urdf", ee = "drone")]
struct Robot;

fn main() {}
