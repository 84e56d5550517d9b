// An unknown base: the error is on the value, with the closest name and the choices.
#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", base = floaty)]
struct Misspelled;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", base = wheeled)]
struct Unknown;

fn main() {}
