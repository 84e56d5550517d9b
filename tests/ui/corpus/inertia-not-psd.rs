#[kinodyn::derive_robot("../../corpus/bad/inertia-not-psd.urdf", ee = "arm")]
struct Robot;

fn main() {}
