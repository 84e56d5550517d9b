//! Every generated robot — bundled, Pinocchio fixture arms, synthetic trees
//! of 1–12 joints — compiled and checked against the reference on 1000
//! random samples, each quantity to 1e-10 (relative above 1).

use kinodyn::{Robot, Samples, Tolerance, check};

fn check_robot<R: Robot<N>, const N: usize>(name: &str) {
    let report = check::<R, N>(&Samples::random::<R>(1000, 0x5eed), Tolerance(1e-10));
    assert!(report.passed(), "{name}\n{report}");
    assert!(!report.quantities.is_empty(), "{name}: nothing checked");
}

include!(concat!(env!("OUT_DIR"), "/robots.rs"));
