#[kinodyn::derive_robot("../../corpus/bad/nan-origin.urdf", ee = "arm")]
struct Robot;

fn main() {}
