#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", gravity = [0, -9.81])]
struct TwoNumbers;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", gravity = [0, 0, "-9.81"])]
struct AString;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", gravity = -9.81)]
struct NotAList;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", gravity = [0, 0, -1e999])]
struct Infinite;

fn main() {}
