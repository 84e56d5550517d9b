//! The robots of both routes (build script and `#[derive_robot]`) against
//! the reference on 1000 samples each.
use generated_example::macro_robots::{PandaMacro, Ur5Macro};
use generated_example::{panda::Panda, ur5::Ur5};
use kinodyn::{Samples, Tolerance, check};

#[test]
fn panda_matches_reference() {
    let report = check::<Panda, 7>(&Samples::random::<Panda>(1000, 1), Tolerance::default());
    println!("{report}");
    assert!(report.passed(), "{report}");
    assert_eq!(report.quantities.len(), 15);
}

#[test]
fn ur5_matches_reference() {
    let report = check::<Ur5, 6>(&Samples::random::<Ur5>(1000, 2), Tolerance::default());
    println!("{report}");
    assert!(report.passed(), "{report}");
}

#[test]
fn panda_macro_matches_reference() {
    let report = check::<PandaMacro, 7>(
        &Samples::random::<PandaMacro>(1000, 1),
        Tolerance::default(),
    );
    println!("{report}");
    assert!(report.passed(), "{report}");
    assert_eq!(report.quantities.len(), 15);
}

#[test]
fn ur5_macro_matches_reference() {
    let report = check::<Ur5Macro, 6>(&Samples::random::<Ur5Macro>(1000, 2), Tolerance::default());
    println!("{report}");
    assert!(report.passed(), "{report}");
}

#[test]
fn both_routes_agree() {
    let q = [0.3, -0.4, 0.2, -1.9, 0.1, 1.5, 0.7];
    assert_eq!(Panda::mass_matrix(&q), PandaMacro::mass_matrix(&q));
    assert_eq!(Panda::fk(&q), PandaMacro::fk(&q));
    assert_eq!(Panda::JOINT_NAMES, PandaMacro::JOINT_NAMES);
    assert_eq!(Panda::URDF_PATH, PandaMacro::URDF_PATH);
    let q = [0.3, -0.4, 0.2, -1.9, 0.1, 1.5];
    assert_eq!(Ur5::jacobian(&q), Ur5Macro::jacobian(&q));
}
