//! The robots generated with `scalar = f32`, compiled and held against the
//! `f64` reference on 1000 random samples within the joint limits: the
//! kinematics, H, C, g, τ, the nonlinear effects and the energies to 1e-4
//! (relative above 1); forward dynamics, which divides by the pivots of H,
//! to 1e-4 times the condition number of H at the sample (its worst ratio is
//! printed).

use kinodyn::{Reference, Robot, Samples, Tolerance, check};

fn check_single<R: Robot<N>, const N: usize>(name: &str) {
    let samples = Samples::random::<R>(1000, 0x5eed);
    let report = check::<R, N>(&samples, Tolerance(f64::INFINITY));
    assert!(!report.quantities.is_empty(), "{name}: nothing checked");
    for f in R::FUNCTIONS {
        let prefix = format!("{}.", f.name);
        assert!(
            report
                .quantities
                .iter()
                .any(|q| q.name == f.name || q.name.starts_with(&prefix)),
            "{name}: {} was not compared",
            f.name
        );
    }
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
        let Some(got) = R::evaluate("forward_dynamics", &[q, qd, tau]) else {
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
