//! The robots generated with `scalar = f32`, compiled and held against the
//! `f64` reference on 1000 random samples within the joint limits: the
//! kinematics, H, C, g, τ, the nonlinear effects and the energies to 1e-4
//! (relative above 1); forward dynamics, which divides by the pivots of H,
//! to 1e-4 times the condition number of H at the sample (its worst ratio is
//! printed).

use kinodyn::{Reference, Robot, Samples, Tolerance, check_nq};
use kinodyn_tests::median_ns;

fn check_single<R: Robot<N>, const N: usize>(name: &str) {
    check_single_nq::<R, N, N>(name);
}

/// [`check_single`] with `q` of `NQ` entries (a floating or planar base).
fn check_single_nq<R: Robot<N, NQ>, const N: usize, const NQ: usize>(name: &str) {
    let samples = Samples::<N, NQ>::random::<R>(1000, 0x5eed);
    let report = check_nq::<R, N, NQ>(&samples, Tolerance(f64::INFINITY));
    assert!(!report.quantities.is_empty(), "{name}: nothing checked");
    kinodyn_tests::assert_every_function_compared::<R, N, NQ>(name, &report);
    for q in &report.quantities {
        assert!(
            !q.non_finite,
            "{name}: {} not finite where the reference is",
            q.name
        );
        eprintln!("{name}: {:<22} {:.1e}", q.name, q.worst);
        if q.name != "forward_dynamics" {
            assert!(q.worst <= 1e-4, "{name}: {} off by {:.1e}", q.name, q.worst);
        }
    }
    // Forward dynamics against the conditioning of H, sample by sample.
    let mut reference = Reference::new(&R::model());
    let mut worst_ratio = 0.0f64;
    for k in 0..samples.q.len() {
        let (q, qd, tau) = (&samples.q[k], &samples.qd[k], &samples.tau[k]);
        let Some(got) = R::evaluate("forward_dynamics", &[&q[..], &qd[..], &tau[..]]) else {
            continue;
        };
        let want = reference.forward_dynamics(q, qd, tau);
        let h = reference.mass_matrix(q);
        let sv = h.singular_values();
        let cond = sv.max() / sv.min();
        let e = got[0]
            .iter()
            .zip(want.iter())
            .map(|(g, w)| (g - w).abs() / w.abs().max(1.0))
            .fold(0.0, f64::max);
        worst_ratio = worst_ratio.max(e / cond);
        assert!(
            e <= 1e-4 * cond,
            "{name}: forward dynamics at sample {k} off by {e:.1e}, cond(H) {cond:.1e}"
        );
    }
    eprintln!("{name}: forward_dynamics error / cond(H) at most {worst_ratio:.1e}");
}

include!(concat!(env!("OUT_DIR"), "/single.rs"));

/// The `f64` Panda, for the timing comparison.
#[allow(dead_code)]
mod r_panda_f64 {
    include!(concat!(env!("OUT_DIR"), "/r_panda.rs"));
}

/// The Panda's functions in `f32` and `f64`, side by side (ns per call):
/// `cargo test --release -p kinodyn-tests --test single timing -- --ignored --nocapture`.
#[test]
#[ignore = "a measurement"]
fn timing_f32_vs_f64() {
    use r_panda_f32::Robot as P32;
    use r_panda_f64::Robot as P64;
    use std::hint::black_box;
    let s = Samples::random::<P64>(64, 3);
    let n32 = |v: &[f64; 7]| v.map(|x| x as f32);
    let (q32, qd32, tau32): (Vec<_>, Vec<_>, Vec<_>) = (
        s.q.iter().map(n32).collect(),
        s.qd.iter().map(n32).collect(),
        s.tau.iter().map(n32).collect(),
    );
    macro_rules! row {
        ($name:literal, |$k:ident| $f64:expr, $f32:expr) => {{
            let a = median_ns(21, 4000, |i| {
                let $k = i % 64;
                black_box($f64);
            });
            let b = median_ns(21, 4000, |i| {
                let $k = i % 64;
                black_box($f32);
            });
            println!(
                "{:<18} f64 {a:7.1} ns   f32 {b:7.1} ns   f64/f32 {:.2}",
                $name,
                a / b
            );
        }};
    }
    row!(
        "fk",
        |k| P64::fk(black_box(&s.q[k])),
        P32::fk(black_box(&q32[k]))
    );
    row!(
        "jacobian",
        |k| P64::jacobian(black_box(&s.q[k])),
        P32::jacobian(black_box(&q32[k]))
    );
    row!(
        "mass_matrix",
        |k| P64::mass_matrix(black_box(&s.q[k])),
        P32::mass_matrix(black_box(&q32[k]))
    );
    row!(
        "coriolis",
        |k| P64::coriolis(black_box(&s.q[k]), &s.qd[k]),
        P32::coriolis(black_box(&q32[k]), &qd32[k])
    );
    row!(
        "inverse_dynamics",
        |k| P64::inverse_dynamics(black_box(&s.q[k]), &s.qd[k], &s.qdd[k]),
        P32::inverse_dynamics(black_box(&q32[k]), &qd32[k], &qd32[k])
    );
    row!(
        "forward_dynamics",
        |k| P64::forward_dynamics(black_box(&s.q[k]), &s.qd[k], &s.tau[k]),
        P32::forward_dynamics(black_box(&q32[k]), &qd32[k], &tau32[k])
    );
}
