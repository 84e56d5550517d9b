#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0")]
struct Tuple(f64);

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0")]
struct Named {
    q: [f64; 6],
}

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0")]
struct Generic<T>;

fn main() {}
