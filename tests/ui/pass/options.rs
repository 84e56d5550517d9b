// Every option; a subset of the functions; the trait of the complete group only.
use kinodyn::Kinematics;

#[kinodyn::derive_robot(
    "../../../robots/ur5.urdf",
    ee = "wrist_3_link",
    gravity = [0, 0, -1.62], // the Moon
    functions = [kinematics, gravity],
)]
#[derive(Debug, Clone, Copy)]
pub struct MoonUr5;

fn main() {
    let q = [0.1, -0.5, 0.3, 0.0, 1.0, 0.2];
    assert_eq!(MoonUr5::GRAVITY, [0.0, 0.0, -1.62]);
    assert_eq!(MoonUr5::END_EFFECTOR, "wrist_3_link");
    let g = MoonUr5::gravity(&q);
    let pose = <MoonUr5 as Kinematics<6>>::fk(&q.into());
    let (p, _) = MoonUr5::fk(&q);
    assert!((pose.translation.vector.x - p[0]).abs() < 1e-12);
    assert!(g.iter().all(|x| x.is_finite()));
    assert_eq!(
        <MoonUr5 as kinodyn::Robot<6>>::FUNCTIONS
            .iter()
            .map(|f| f.name)
            .collect::<Vec<_>>(),
        ["fk", "jacobian", "fk_jacobian", "jdot_qd", "gravity"]
    );
    println!("{:?}", MoonUr5);
}
