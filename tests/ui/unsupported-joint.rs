#[kinodyn::derive_robot("../corpus/bad/planar-joint.urdf", ee = "plate")]
struct Planar;

#[kinodyn::derive_robot("../corpus/bad/unknown-joint-type.urdf", ee = "arm")]
struct Hinge;

fn main() {}
