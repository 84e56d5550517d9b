#[kinodyn::derive_robot("../../corpus/bad/two-parents.urdf", ee = "arm")]
struct Robot;

fn main() {}
