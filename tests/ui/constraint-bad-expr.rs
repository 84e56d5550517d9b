// Expressions outside the constraint language: each error is on the
// offending part of the expression.
#[kinodyn::derive_robot(
    "../../robots/ur5.urdf",
    ee = "tool0",
    task = position,
    constraint(a = q[0] % 2.0),
    constraint(b = q[6]),
    constraint(c = pos("forearm_link").w),
)]
struct Operators;

#[kinodyn::derive_robot(
    "../../robots/ur5.urdf",
    ee = "tool0",
    task = position,
    constraint(d = tan(q[0])),
    constraint(e = q[1].abs()),
    constraint(h = rot("tool0")[0] * 2.0),
    constraint(f = q[2].powi(0.5)),
)]
struct Functions;

// Not a Rust expression at all.
#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", constraint(g = pos("tool0").))]
struct Syntax;

fn main() {}
