// The task is `position` or `pose`.
#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", task = orientation)]
struct Unknown;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", task = poses)]
struct Misspelled;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", task = "pose")]
struct Quoted;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", task = [pose])]
struct List;

fn main() {}
