//! Every generated robot — bundled, Pinocchio fixture arms, synthetic trees
//! of 1–12 joints — compiled and checked against the reference on 1000
//! random samples, each quantity to 1e-10 (relative above 1).

use kinodyn::{Robot, Samples, Tolerance, check, check_nq};
use kinodyn_tests::median_ns;

fn check_robot<R: Robot<N>, const N: usize>(name: &str) {
    let report = check::<R, N>(&Samples::random::<R>(1000, 0x5eed), Tolerance(1e-10));
    assert!(report.passed(), "{name}\n{report}");
    assert!(!report.quantities.is_empty(), "{name}: nothing checked");
    kinodyn_tests::assert_every_function_compared::<R, N, N>(name, &report);
}

/// [`check_robot`] on a robot whose `H` is ill-conditioned: every quantity
/// to 1e-10 but those of the functions in `loose`, which take `tolerance`.
/// The 60-joint chain (cond(H) ≈ 7.5e5): its `∂q̈ = −H⁻¹ ∂τ` multiplies the
/// two engines' ∂τ, which agree to 5e-11, by an `H⁻¹` of large norm, and
/// they differ by up to 1.6e-9 (their H⁻¹ and ∂τ each within 1e-10). The
/// 120-joint tree's differ by up to 1.15e-10 where the build fuses
/// multiply–adds (`-C target-cpu=native`; its ∂τ within 1.9e-11, H⁻¹
/// 1.4e-12): 1e-9 there.
fn check_robot_conditioned<R: Robot<N>, const N: usize>(
    name: &str,
    loose: &[&str],
    tolerance: f64,
) {
    let report = check::<R, N>(&Samples::random::<R>(1000, 0x5eed), Tolerance(1e-10));
    assert!(report.problems.is_empty(), "{name}\n{report}");
    assert!(!report.quantities.is_empty(), "{name}: nothing checked");
    for q in &report.quantities {
        let function = q.name.split('.').next().unwrap_or_default();
        let limit = if loose.contains(&function) {
            tolerance
        } else {
            1e-10
        };
        assert!(
            !q.non_finite && q.worst <= limit,
            "{name}: {} {:e} > {limit:e}\n{report}",
            q.name,
            q.worst
        );
    }
    kinodyn_tests::assert_every_function_compared::<R, N, N>(name, &report);
}

/// Runs `f` on a thread with a 64 MB stack: the 120-joint tree's
/// regressor alone is 1 MB (109 × 1200 values, returned by value), more
/// than half a test thread's 2 MB.
fn on_a_large_stack(f: impl FnOnce() + Send + 'static) {
    let thread = std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(f)
        .expect("a thread");
    if let Err(panic) = thread.join() {
        std::panic::resume_unwind(panic);
    }
}

/// [`check_robot`] on a floating or planar base: `q` of `NQ` entries (the
/// samples' quaternions are not of unit length: both sides normalise).
fn check_robot_nq<R: Robot<N, NQ>, const N: usize, const NQ: usize>(name: &str) {
    let report = check_nq::<R, N, NQ>(&Samples::random::<R>(1000, 0x5eed), Tolerance(1e-10));
    assert!(report.passed(), "{name}\n{report}");
    kinodyn_tests::assert_every_function_compared::<R, N, NQ>(name, &report);
}

/// Scalars and nested arrays of them, flattened (row-major, the lane index
/// of a batch value innermost).
trait Flat {
    fn flat(&self, out: &mut Vec<u64>);
}

impl Flat for f64 {
    fn flat(&self, out: &mut Vec<u64>) {
        out.push(self.to_bits());
    }
}

impl<T: Flat, const K: usize> Flat for [T; K] {
    fn flat(&self, out: &mut Vec<u64>) {
        for x in self {
            x.flat(out);
        }
    }
}

/// Lane `lane` of the batch value `b` has the bits of the scalar value `o`.
fn same(b: &impl Flat, o: &impl Flat, lane: usize) {
    let (mut bb, mut oo) = (Vec::new(), Vec::new());
    b.flat(&mut bb);
    o.flat(&mut oo);
    let lanes = bb.len() / oo.len().max(1);
    assert_eq!(bb.len(), oo.len() * lanes);
    for (i, &x) in oo.iter().enumerate() {
        assert_eq!(
            bb[i * lanes + lane],
            x,
            "lane {lane}, entry {i}: {} vs {}",
            f64::from_bits(bb[i * lanes + lane]),
            f64::from_bits(x)
        );
    }
}

type Pose = ([f64; 3], [[f64; 3]; 3]);
type Tau<const N: usize> = fn(&[f64; N], &[f64; N], &[f64; N]) -> [f64; N];
type Mass<const N: usize> = fn(&[f64; N]) -> [[f64; N]; N];

/// Prints one row of the run-time scaling table: generated vs reference.
fn time_robot<R: Robot<N>, const N: usize>(
    name: &str,
    fk: fn(&[f64; N]) -> Pose,
    tau: Tau<N>,
    h: Option<Mass<N>>,
) {
    use std::hint::black_box;
    let s = Samples::random::<R>(64, 3);
    let model = R::model();
    let ee = model.frame_index(R::END_EFFECTOR).unwrap();
    let mut r = kinodyn::Reference::new(&model);
    let k = |i: usize| i % s.len();
    let fk_g = median_ns(15, 2000, |i| {
        black_box(fk(black_box(&s.q[k(i)])));
    });
    let fk_r = median_ns(15, 2000, |i| {
        black_box(r.frame_transform(black_box(&s.q[k(i)]), ee));
    });
    let tau_g = median_ns(15, 2000, |i| {
        black_box(tau(black_box(&s.q[k(i)]), &s.qd[k(i)], &s.qdd[k(i)]));
    });
    let tau_r = median_ns(15, 2000, |i| {
        black_box(r.compute_inverse_dynamics(black_box(&s.q[k(i)]), &s.qd[k(i)], &s.qdd[k(i)]));
    });
    let h_cells = match h {
        Some(h) => {
            let g = median_ns(15, 2000, |i| {
                black_box(h(black_box(&s.q[k(i)])));
            });
            let rr = median_ns(15, 2000, |i| {
                black_box(r.compute_mass_matrix(black_box(&s.q[k(i)])));
            });
            format!("{g:.0} | {rr:.0} | {:.1}x", rr / g)
        }
        None => "— | — | —".to_string(),
    };
    println!(
        "| {name} | {N} | {fk_g:.0} | {fk_r:.0} | {:.1}x | {tau_g:.0} | {tau_r:.0} | {:.1}x | {h_cells} |",
        fk_r / fk_g,
        tau_r / tau_g
    );
}

/// `inverse_dynamics_derivatives`' signature.
type TauDerivatives<const N: usize> =
    fn(&[f64; N], &[f64; N], &[f64; N]) -> ([[f64; N]; N], [[f64; N]; N]);

/// The Coriolis matrix's signature.
type Coriolis<const N: usize> = fn(&[f64; N], &[f64; N]) -> [[f64; N]; N];

/// Prints one row of the looped-emission table: τ, H, C, forward
/// dynamics and ∂τ/∂q, ∂τ/∂q̇, generated vs reference (ns per call, and reference /
/// generated).
fn time_looped<R: Robot<N>, const N: usize>(
    name: &str,
    (tau, h, c, fd): (Tau<N>, Mass<N>, Coriolis<N>, Tau<N>),
    dtau: TauDerivatives<N>,
) {
    use std::hint::black_box;
    let s = Samples::random::<R>(64, 3);
    let mut r = kinodyn::Reference::new(&R::model());
    let k = |i: usize| i % s.len();
    let calls = (200_000 / (N * N)).max(20);
    let pair = |g: f64, r: f64| format!("{g:.0} ({:.1}x)", r / g);
    let tau_g = median_ns(15, calls, |i| {
        black_box(tau(black_box(&s.q[k(i)]), &s.qd[k(i)], &s.qdd[k(i)]));
    });
    let tau_r = median_ns(15, calls, |i| {
        black_box(r.compute_inverse_dynamics(black_box(&s.q[k(i)]), &s.qd[k(i)], &s.qdd[k(i)]));
    });
    let h_g = median_ns(15, calls, |i| {
        black_box(h(black_box(&s.q[k(i)])));
    });
    let h_r = median_ns(15, calls, |i| {
        black_box(r.compute_mass_matrix(black_box(&s.q[k(i)])));
    });
    let c_g = median_ns(15, calls, |i| {
        black_box(c(black_box(&s.q[k(i)]), &s.qd[k(i)]));
    });
    let c_r = median_ns(15, calls, |i| {
        black_box(r.compute_coriolis(black_box(&s.q[k(i)]), &s.qd[k(i)]));
    });
    let fd_g = median_ns(15, calls, |i| {
        black_box(fd(black_box(&s.q[k(i)]), &s.qd[k(i)], &s.qdd[k(i)]));
    });
    let fd_r = median_ns(15, calls, |i| {
        black_box(r.compute_forward_dynamics(black_box(&s.q[k(i)]), &s.qd[k(i)], &s.qdd[k(i)]));
    });
    let d_g = median_ns(5, (calls / N).max(4), |i| {
        black_box(dtau(black_box(&s.q[k(i)]), &s.qd[k(i)], &s.qdd[k(i)]));
    });
    let d_r = median_ns(5, (calls / N).max(4), |i| {
        black_box(r.inverse_dynamics_derivatives(black_box(&s.q[k(i)]), &s.qd[k(i)], &s.qdd[k(i)]));
    });
    println!(
        "| {name}, looped | {} | {} | {} | {} | {} |",
        pair(tau_g, tau_r),
        pair(h_g, h_r),
        pair(c_g, c_r),
        pair(fd_g, fd_r),
        pair(d_g, d_r)
    );
}

include!(concat!(env!("OUT_DIR"), "/robots.rs"));
