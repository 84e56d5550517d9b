// `constraint(<name> = <expression>)`, one per option.
#[kinodyn::derive_robot(
    "../../robots/ur5.urdf",
    ee = "tool0",
    task = position,
    constraint = q[0],
    constraint(type = q[0]),
    constraint("height" = pos("forearm_link").z),
    constraint(a = q[0], b = q[1]),
    constraint(c q[0]),
    constraint(d = ),
    constraint(),
    constraint,
)]
struct Ur5;

fn main() {}
