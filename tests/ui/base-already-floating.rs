// A base option on a URDF whose root joint is floating already: the error
// is on the `base = …` option.
#[kinodyn::derive_robot(
    "../../robots/extra/base/g1_legs.urdf",
    ee = "left_ankle_roll_link",
    base = planar
)]
struct G1Legs;

fn main() {}
