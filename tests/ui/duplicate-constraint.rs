// Constraint names are unique within an attribute.
#[kinodyn::derive_robot(
    "../../robots/ur5.urdf",
    ee = "tool0",
    task = position,
    constraint(height = pos("forearm_link").z),
    constraint(wrist = joint("wrist_1_joint")),
    constraint(height = pos("wrist_2_link").z),
)]
struct Ur5;

fn main() {}
