// A constraint names a joint that is not a moving joint of the URDF: the
// error is on the string literal, with the close names.
#[kinodyn::derive_robot(
    "../../robots/ur5.urdf",
    ee = "tool0",
    task = position,
    constraint(elbow = joint("elbow")),
    constraint(fixed = joint("ee_fixed_joint") * 2.0),
)]
struct Ur5;

fn main() {}
