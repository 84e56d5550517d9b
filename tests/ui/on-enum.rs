#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0")]
enum Ur5 {
    Left,
    Right,
}

fn main() {
    // The enum is still emitted.
    let _ = Ur5::Left;
}
