// Every defect of the attribute (and of the item) in one compile.
#[kinodyn::derive_robot(
    "../../robots/ur5.urdf",
    ee = "tool",
    gravity = [0, -9.81],
    colour = "red",
    functions = [fk, mass_matrx],
    ee = "tool0",
)]
struct Ur5(u8);

fn main() {}
