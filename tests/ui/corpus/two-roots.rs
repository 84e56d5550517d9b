#[kinodyn::derive_robot("../../corpus/bad/two-roots.urdf", ee = "arm")]
struct Robot;

fn main() {}
