#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", functions = [fk, mass_matrx, dynamic])]
struct Ur5;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", functions = [])]
struct Nothing;

fn main() {}
