#[kinodyn::derive_robot("../corpus/bad/planar-joint-tilted.urdf", ee = "slider")]
struct Planar;

#[kinodyn::derive_robot("../corpus/bad/unknown-joint-type.urdf", ee = "arm")]
struct Hinge;

fn main() {}
