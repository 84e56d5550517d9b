#[kinodyn::derive_robot("../../corpus/bad/cycle.urdf", ee = "arm")]
struct Robot;

fn main() {}
