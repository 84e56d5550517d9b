//! kinodyn generated code vs the kinodyn reference vs the `k` crate, one binary.
//!
//! Every timing cycles through the same 64 configurations (see
//! `kinodyn_peer_bench::inputs`), so branch predictors and caches see what
//! they would in a control loop fed with changing states, not one repeated
//! input. Benchmark ids are `<robot>/<function>/<engine>`.
//!
//! `k` is checked against kinodyn before it is timed (FK position and
//! rotation, Jacobian; the run aborts if they disagree beyond 1e-9).
use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use kinodyn::{Reference, Robot};
use kinodyn_peer_bench::anymal_kinova::AnymalKinova;
use kinodyn_peer_bench::panda::Panda;
use kinodyn_peer_bench::solo12::Solo12;
use kinodyn_peer_bench::ur5::Ur5;
use kinodyn_peer_bench::{
    BASE_ROBOTS, BaseSamples, KArm, ROBOTS, SAMPLES, base_generated_results, base_model,
    base_reference_results, base_worst, check_k, inputs, urdf_path,
};

/// Times `f` on sample `i`, `i` cycling through the input set. The result
/// stays where the call put it and `black_box` gets a reference to it: every
/// entry is stored, as Pinocchio's harness leaves its results in `data`, but
/// not copied a second time (handing criterion the value moved the Solo12's
/// 2.6 KB mass matrix once more per call: ~50 ns of its ~250 on Zen 3).
macro_rules! cycled {
    ($g:expr, $id:expr, |$i:ident| $body:expr) => {{
        let mut $i = 0usize;
        $g.bench_function($id, |b| {
            b.iter(|| {
                $i = ($i + 1) % SAMPLES;
                let result = $body;
                black_box(&result);
            })
        });
    }};
}

macro_rules! robot_benches {
    ($c:expr, $robot:ty, $n:literal, $label:literal) => {{
        let (_, urdf, ee) = ROBOTS.iter().find(|r| r.0 == $label).unwrap();
        let s = inputs::<$robot, $n>();
        let (q, qd, qdd, tau) = (&s.q, &s.qd, &s.qdd, &s.tau);
        let model = <$robot as Robot<$n>>::model();
        let frame = model.frame_index(ee).unwrap();
        let mut r = Reference::new(&model);
        let arm = KArm::<$n>::new(&urdf_path(urdf), ee, &<$robot>::JOINT_NAMES);
        let (report, worst) = check_k::<$robot, $n>(&arm, &s);
        println!("{}: {report}", $label);
        println!(
            "{}: k conventions: FK = world transform of the end node of a k::SerialChain \
             (the fixed joint of `{ee}`), root frame = URDF root link, same as kinodyn; \
             k::jacobian = [linear velocity of that node's origin; angular velocity], \
             world axes = kinodyn's (Pinocchio LOCAL_WORLD_ALIGNED)",
            $label
        );
        assert!(worst <= 1e-9, "k disagrees with kinodyn: {report}");

        let mut g = $c.benchmark_group($label);
        cycled!(g, "fk/generated", |i| <$robot>::fk(black_box(&q[i])));
        cycled!(g, "fk/reference", |i| r
            .frame_transform(black_box(&q[i]), frame));
        cycled!(g, "fk/k", |i| arm.fk(black_box(&q[i])));

        cycled!(g, "jacobian/generated", |i| <$robot>::jacobian(black_box(
            &q[i]
        )));
        cycled!(g, "jacobian/reference", |i| r
            .compute_jacobian(black_box(&q[i]), frame)[(0, 0)]);
        cycled!(g, "jacobian/k", |i| arm.jacobian(black_box(&q[i])));

        cycled!(g, "fk_jacobian/generated", |i| <$robot>::fk_jacobian(
            black_box(&q[i])
        ));
        cycled!(g, "fk_jacobian/reference", |i| {
            // The Jacobian pass computes every body pose; the frame pose is one
            // composition on top (what `frame_transform` would recompute).
            let j00 = r.compute_jacobian(black_box(&q[i]), frame)[(0, 0)];
            let att = &r.spatial().frames[frame];
            let x = match att.body {
                Some(b) => r.data().world_from_body[b].compose(&att.placement),
                None => att.placement,
            };
            (j00, x)
        });

        cycled!(g, "jdot_qd/generated", |i| <$robot>::jdot_qd(
            black_box(&q[i]),
            black_box(&qd[i])
        ));
        cycled!(g, "jdot_qd/reference", |i| *r.compute_jdot_qd(
            black_box(&q[i]),
            black_box(&qd[i]),
            frame
        ));

        cycled!(g, "mass_matrix/generated", |i| <$robot>::mass_matrix(
            black_box(&q[i])
        ));
        cycled!(g, "mass_matrix/reference", |i| r
            .compute_mass_matrix(black_box(&q[i]))[(0, 0)]);

        cycled!(g, "coriolis/generated", |i| <$robot>::coriolis(
            black_box(&q[i]),
            black_box(&qd[i])
        ));
        cycled!(g, "coriolis/reference", |i| r
            .compute_coriolis(black_box(&q[i]), black_box(&qd[i]))[(0, 0)]);

        cycled!(g, "gravity/generated", |i| <$robot>::gravity(black_box(
            &q[i]
        )));
        cycled!(g, "gravity/reference", |i| r
            .compute_gravity(black_box(&q[i]))[0]);

        cycled!(g, "inverse_dynamics/generated", |i| {
            <$robot>::inverse_dynamics(black_box(&q[i]), black_box(&qd[i]), black_box(&qdd[i]))
        });
        cycled!(g, "inverse_dynamics/reference", |i| r
            .compute_inverse_dynamics(
                black_box(&q[i]),
                black_box(&qd[i]),
                black_box(&qdd[i])
            )[0]);

        cycled!(g, "nonlinear_effects/generated", |i| {
            <$robot>::nonlinear_effects(black_box(&q[i]), black_box(&qd[i]))
        });
        cycled!(g, "nonlinear_effects/reference", |i| r
            .compute_nonlinear_effects(black_box(&q[i]), black_box(&qd[i]))
            [0]);

        cycled!(g, "forward_dynamics/generated", |i| {
            <$robot>::forward_dynamics(black_box(&q[i]), black_box(&qd[i]), black_box(&tau[i]))
        });
        cycled!(g, "forward_dynamics/reference", |i| r
            .compute_forward_dynamics(
                black_box(&q[i]),
                black_box(&qd[i]),
                black_box(&tau[i])
            )[0]);

        // Derivatives: the generated functions return every matrix by value;
        // the reference writes them into its workspace (`compute_*`, no
        // allocation) and one entry of each is returned.
        cycled!(g, "gravity_derivatives/generated", |i| {
            <$robot>::gravity_derivatives(black_box(&q[i]))
        });
        cycled!(g, "gravity_derivatives/reference", |i| r
            .compute_gravity_derivatives(black_box(&q[i]))[(0, 0)]);

        cycled!(g, "inverse_dynamics_derivatives/generated", |i| {
            <$robot>::inverse_dynamics_derivatives(
                black_box(&q[i]),
                black_box(&qd[i]),
                black_box(&qdd[i]),
            )
        });
        cycled!(g, "inverse_dynamics_derivatives/reference", |i| {
            let (dq, dqd) = r.compute_inverse_dynamics_derivatives(
                black_box(&q[i]),
                black_box(&qd[i]),
                black_box(&qdd[i]),
            );
            dq[(0, 0)] + dqd[(0, 0)]
        });

        cycled!(g, "inverse_mass_matrix/generated", |i| {
            <$robot>::inverse_mass_matrix(black_box(&q[i]))
        });
        cycled!(g, "inverse_mass_matrix/reference", |i| r
            .compute_inverse_mass_matrix(black_box(&q[i]))[(0, 0)]);

        cycled!(g, "forward_dynamics_derivatives/generated", |i| {
            <$robot>::forward_dynamics_derivatives(
                black_box(&q[i]),
                black_box(&qd[i]),
                black_box(&tau[i]),
            )
        });
        cycled!(g, "forward_dynamics_derivatives/reference", |i| {
            let (dq, dqd, dtau) = r.compute_forward_dynamics_derivatives(
                black_box(&q[i]),
                black_box(&qd[i]),
                black_box(&tau[i]),
            );
            dq[(0, 0)] + dqd[(0, 0)] + dtau[(0, 0)]
        });

        // Identification: the generated regressors return n × 10·B (base:
        // n × base parameters) arrays by value; the reference's `regressor`
        // allocates its DMatrix on every call (it has no `compute_*` form).
        cycled!(g, "regressor/generated", |i| {
            <$robot>::regressor(black_box(&q[i]), black_box(&qd[i]), black_box(&qdd[i]))
        });
        cycled!(g, "regressor/reference", |i| r.regressor(
            black_box(&q[i][..]),
            black_box(&qd[i][..]),
            black_box(&qdd[i][..])
        )[(0, 0)]);
        cycled!(g, "base_regressor/generated", |i| {
            <$robot>::base_regressor(black_box(&q[i]), black_box(&qd[i]), black_box(&qdd[i]))
        });
        // q̇_r, q̈_r: the next sample's q̇ and q̈ (any values: straight-line code).
        cycled!(g, "adaptive_regressor/generated", |i| {
            let j = (i + 1) % SAMPLES;
            <$robot>::adaptive_regressor(
                black_box(&q[i]),
                black_box(&qd[i]),
                black_box(&qd[j]),
                black_box(&qdd[j]),
            )
        });
        g.finish();
    }};
}

/// A floating-base robot (issue #16): the generated inherent functions
/// (q of NQ, v of NV) and `kinodyn::Reference` (slices) on the same inputs,
/// checked against each other first (1e-9).
macro_rules! base_robot_benches {
    ($c:expr, $robot:ty, $label:literal) => {{
        let (_, urdf, _) = BASE_ROBOTS.iter().find(|r| r.0 == $label).unwrap();
        let s = BaseSamples::<{ <$robot>::NQ }, { <$robot>::NV }>::random(
            &<$robot>::LOWER_LIMITS,
            &<$robot>::UPPER_LIMITS,
        );
        let model = base_model(<$robot>::URDF, urdf);
        let mut r = Reference::new(&model);
        let worst = base_worst(
            &base_generated_results!($robot, &s),
            &base_reference_results(&mut r, &s),
        );
        assert!(
            worst.iter().all(|(_, w)| *w <= 1e-9),
            "{}: generated disagrees with the reference: {worst:?}",
            $label
        );
        let (q, v, a, tau) = (&s.q, &s.v, &s.a, &s.tau);
        let mut g = $c.benchmark_group($label);
        cycled!(g, "inverse_dynamics/generated", |i| {
            <$robot>::inverse_dynamics(black_box(&q[i]), black_box(&v[i]), black_box(&a[i]))
        });
        cycled!(g, "inverse_dynamics/reference", |i| r
            .compute_inverse_dynamics(
                black_box(&q[i][..]),
                black_box(&v[i][..]),
                black_box(&a[i][..])
            )[0]);
        cycled!(g, "mass_matrix/generated", |i| <$robot>::mass_matrix(
            black_box(&q[i])
        ));
        cycled!(g, "mass_matrix/reference", |i| r
            .compute_mass_matrix(black_box(&q[i][..]))[(0, 0)]);
        cycled!(g, "forward_dynamics/generated", |i| {
            <$robot>::forward_dynamics(black_box(&q[i]), black_box(&v[i]), black_box(&tau[i]))
        });
        cycled!(g, "forward_dynamics/reference", |i| r
            .compute_forward_dynamics(
                black_box(&q[i][..]),
                black_box(&v[i][..]),
                black_box(&tau[i][..])
            )[0]);
        cycled!(g, "centroidal_map/generated", |i| <$robot>::centroidal_map(
            black_box(&q[i])
        ));
        cycled!(g, "centroidal_map/reference", |i| r
            .compute_centroidal_map(black_box(&q[i][..]))[(0, 0)]);
        cycled!(g, "nonlinear_effects/generated", |i| {
            <$robot>::nonlinear_effects(black_box(&q[i]), black_box(&v[i]))
        });
        cycled!(g, "nonlinear_effects/reference", |i| r
            .compute_nonlinear_effects(
                black_box(&q[i][..]),
                black_box(&v[i][..])
            )[0]);
        cycled!(g, "coriolis/generated", |i| <$robot>::coriolis(
            black_box(&q[i]),
            black_box(&v[i])
        ));
        cycled!(g, "coriolis/reference", |i| r
            .compute_coriolis(black_box(&q[i][..]), black_box(&v[i][..]))
            [(0, 0)]);
        cycled!(g, "gravity/generated", |i| <$robot>::gravity(black_box(
            &q[i]
        )));
        cycled!(g, "gravity/reference", |i| r
            .compute_gravity(black_box(&q[i][..]))[0]);
        g.finish();
    }};
}

fn benches(c: &mut Criterion) {
    // PEER_BENCH_ROBOTS=a,b,...: only these robots' groups are set up (the
    // others' cross-checks and k would cost seconds for nothing).
    let robots = std::env::var("PEER_BENCH_ROBOTS").unwrap_or_default();
    let wanted = |name: &str| robots.is_empty() || robots.split(',').any(|r| r == name);
    if wanted("panda") {
        robot_benches!(c, Panda, 7, "panda");
    }
    if wanted("ur5") {
        robot_benches!(c, Ur5, 6, "ur5");
    }
    if wanted("solo12") {
        base_robot_benches!(c, Solo12, "solo12");
    }
    if wanted("anymal_kinova") {
        base_robot_benches!(c, AnymalKinova, "anymal_kinova");
    }
}

fn config() -> Criterion {
    let secs = |var: &str, default: u64| {
        std::env::var(var)
            .ok()
            .and_then(|v| v.parse::<u64>().ok())
            .map_or(Duration::from_millis(default), Duration::from_millis)
    };
    // PEER_BENCH_WARMUP_MS / PEER_BENCH_MEASURE_MS shorten or lengthen a run.
    Criterion::default()
        .warm_up_time(secs("PEER_BENCH_WARMUP_MS", 300))
        .measurement_time(secs("PEER_BENCH_MEASURE_MS", 1500))
        .sample_size(100)
}

criterion_group! {
    name = peers;
    config = config();
    targets = benches
}
criterion_main!(peers);
