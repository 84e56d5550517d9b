//! The build-script robots against the reference on 1000 samples each.
use generated_example::{panda::Panda, ur5::Ur5};
use kinodyn::{Samples, Tolerance, check};

#[test]
fn panda_matches_reference() {
    let report = check::<Panda, 7>(&Samples::random::<Panda>(1000, 1), Tolerance::default());
    println!("{report}");
    assert!(report.passed(), "{report}");
    assert_eq!(report.quantities.len(), 13);
}

#[test]
fn ur5_matches_reference() {
    let report = check::<Ur5, 6>(&Samples::random::<Ur5>(1000, 2), Tolerance::default());
    println!("{report}");
    assert!(report.passed(), "{report}");
}
