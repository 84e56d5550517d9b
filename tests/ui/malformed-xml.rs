#[kinodyn::derive_robot("../corpus/bad/malformed-xml.urdf", ee = "a")]
struct Robot;

fn main() {}
