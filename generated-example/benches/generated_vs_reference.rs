//! Generated code against the generic reference, same inputs, one run.
use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use generated_example::{panda::Panda, ur5::Ur5};
use kinodyn::{Reference, Rng, Robot};

macro_rules! robot_benches {
    ($c:expr, $robot:ty, $n:literal, $label:literal) => {{
        let model = <$robot as Robot<$n>>::model();
        let ee = model.frame_index(<$robot>::END_EFFECTOR).unwrap();
        let mut reference = Reference::new(&model);
        let mut rng = Rng::new(7);
        let q: [f64; $n] = std::array::from_fn(|_| rng.uniform(-1.5, 1.5));
        let qd: [f64; $n] = std::array::from_fn(|_| rng.uniform(-2.0, 2.0));
        let qdd: [f64; $n] = std::array::from_fn(|_| rng.uniform(-2.0, 2.0));
        let mut g = $c.benchmark_group($label);
        g.bench_function("fk/generated", |b| b.iter(|| <$robot>::fk(black_box(&q))));
        g.bench_function("fk/reference", |b| {
            b.iter(|| reference.frame_pose(black_box(&q), ee))
        });
        g.bench_function("jacobian/generated", |b| {
            b.iter(|| <$robot>::jacobian(black_box(&q)))
        });
        g.bench_function("jacobian/reference", |b| {
            b.iter(|| reference.compute_jacobian(black_box(&q), ee)[0])
        });
        g.bench_function("fk_jacobian/generated", |b| {
            b.iter(|| <$robot>::fk_jacobian(black_box(&q)))
        });
        g.bench_function("jdot_qd/generated", |b| {
            b.iter(|| <$robot>::jdot_qd(black_box(&q), black_box(&qd)))
        });
        g.bench_function("jdot_qd/reference", |b| {
            b.iter(|| *reference.compute_jdot_qd(black_box(&q), black_box(&qd), ee))
        });
        g.bench_function("inverse_dynamics/generated", |b| {
            b.iter(|| <$robot>::inverse_dynamics(black_box(&q), black_box(&qd), black_box(&qdd)))
        });
        g.bench_function("inverse_dynamics/reference", |b| {
            b.iter(|| {
                reference.compute_inverse_dynamics(black_box(&q), black_box(&qd), black_box(&qdd))
                    [0]
            })
        });
        g.bench_function("mass_matrix/generated", |b| {
            b.iter(|| <$robot>::mass_matrix(black_box(&q)))
        });
        g.bench_function("mass_matrix/reference", |b| {
            b.iter(|| reference.compute_mass_matrix(black_box(&q))[0])
        });
        g.bench_function("coriolis/generated", |b| {
            b.iter(|| <$robot>::coriolis(black_box(&q), black_box(&qd)))
        });
        g.bench_function("coriolis/reference", |b| {
            b.iter(|| reference.compute_coriolis(black_box(&q), black_box(&qd))[0])
        });
        g.bench_function("gravity/generated", |b| {
            b.iter(|| <$robot>::gravity(black_box(&q)))
        });
        g.bench_function("gravity/reference", |b| {
            b.iter(|| reference.compute_gravity(black_box(&q))[0])
        });
        g.bench_function("forward_dynamics/generated", |b| {
            b.iter(|| <$robot>::forward_dynamics(black_box(&q), black_box(&qd), black_box(&qdd)))
        });
        g.bench_function("forward_dynamics/reference", |b| {
            b.iter(|| {
                reference.compute_forward_dynamics(black_box(&q), black_box(&qd), black_box(&qdd))
                    [0]
            })
        });
        g.finish();
    }};
}

fn benches(c: &mut Criterion) {
    robot_benches!(c, Panda, 7, "panda");
    robot_benches!(c, Ur5, 6, "ur5");
}

criterion_group! {
    name = generated;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(300)).measurement_time(std::time::Duration::from_secs(1));
    targets = benches
}
criterion_main!(generated);
