// The smallest use: the path is relative to this file.
#[kinodyn::derive_robot("../../../robots/double_pendulum_continuous.urdf", ee = "link2")]
struct Pendulum;

fn main() {
    let q = [0.3, -0.2];
    let qd = [0.1, 0.4];
    let (p, r) = Pendulum::fk(&q);
    let h: [[f64; 2]; 2] = Pendulum::mass_matrix(&q);
    let tau = Pendulum::inverse_dynamics(&q, &qd, &[0.0; 2]);
    let nle = Pendulum::nonlinear_effects(&q, &qd);
    assert!(p.iter().chain(r.iter().flatten()).all(|x| x.is_finite()));
    assert_eq!(h[0][1], h[1][0]);
    assert_eq!(tau, nle);
    assert_eq!(Pendulum::DOF, 2);
    assert_eq!(Pendulum::END_EFFECTOR, "link2");

    // The check harness, against the reference on the robot's own model.
    let samples = kinodyn::Samples::random::<Pendulum>(50, 3);
    let report = kinodyn::check::<Pendulum, 2>(&samples, kinodyn::Tolerance::default());
    assert!(report.passed(), "{report}");
}
