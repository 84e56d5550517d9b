// Calling a function that `functions = [...]` left out, or asking for the
// trait of a group not generated whole: each message names the option.
#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", functions = [kinematics])]
struct Ur5;

fn dynamics<R: kinodyn::Dynamics<6>>() {}

fn main() {
    let q = [0.0; 6];
    let (p, _) = Ur5::fk(&q);
    let h: [[f64; 6]; 6] = Ur5::mass_matrix(&q);
    let dg = Ur5::gravity_derivatives(&q);
    dynamics::<Ur5>();
    let _ = (p, h, dg);
}
