#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0")]
fn ur5() {}

fn main() {
    ur5();
}
