#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", colour = "red")]
struct Ur5;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", gravty = [0, 0, -9.81])]
struct Misspelled;

fn main() {}
