// What README tells a newcomer: depend on `kinodyn`, point the attribute at
// a URDF (relative to this file), call the functions.
#[kinodyn::derive_robot("../../../robots/panda.urdf", ee = "panda_hand_tcp")]
pub struct Panda;

fn main() {
    let q = [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8];
    let h: [[f64; 7]; 7] = Panda::mass_matrix(&q);
    let (p, r) = Panda::fk(&q);
    println!("H[0][0] = {}, p = {p:?}, R = {r:?}", h[0][0]);
    assert!(h[0][0] > 0.0);
}
