#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", functions = [fk], ee = "wrist_3_link")]
struct Ur5;

fn main() {}
