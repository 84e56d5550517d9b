#[kinodyn::derive_robot("../../corpus/bad/not-a-robot.urdf", ee = "arm")]
struct Robot;

fn main() {}
