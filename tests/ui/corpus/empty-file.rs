#[kinodyn::derive_robot("../../corpus/bad/empty-file.urdf", ee = "arm")]
struct Robot;

fn main() {}
