// A constraint names a link the URDF lacks: the error is on the string
// literal, with the close names.
#[kinodyn::derive_robot(
    "../../robots/ur5.urdf",
    ee = "tool0",
    task = position,
    constraint(elbow_height = pos("forearm").z),
    constraint(wrist_up = rot("wrist3_link")[2][2]),
    constraint(clearance = distance("tool", [0.4, 0.0, 0.2]) - 0.1),
)]
struct Ur5;

fn main() {}
