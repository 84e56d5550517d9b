//! `kinodyn::math::sin_cos` (one, two or four angles per call) against the
//! platform's `f64::sin_cos`, seven angles.
use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};

fn trig(c: &mut Criterion) {
    let q: [f64; 7] = [0.1, -0.5, 1.2, -2.0, 0.7, 1.9, -0.3];
    c.bench_function("sin_cos_x7/std", |b| {
        b.iter(|| black_box(&q).map(f64::sin_cos))
    });
    c.bench_function("sin_cos_x7/kinodyn", |b| {
        b.iter(|| black_box(&q).map(kinodyn::math::sin_cos))
    });
    c.bench_function("sin_cos_x7/kinodyn_pairs", |b| {
        b.iter(|| {
            let q = black_box(&q);
            let a = kinodyn::math::sin_cos_2(q[0], q[1]);
            let b2 = kinodyn::math::sin_cos_2(q[2], q[3]);
            let c2 = kinodyn::math::sin_cos_2(q[4], q[5]);
            let d = kinodyn::math::sin_cos(q[6]);
            (a, b2, c2, d)
        })
    });
    c.bench_function("sin_cos_x7/kinodyn_fours", |b| {
        b.iter(|| {
            let q = black_box(&q);
            let a = kinodyn::math::sin_cos_4(q[0], q[1], q[2], q[3]);
            let b4 = kinodyn::math::sin_cos_4(q[4], q[5], q[6], 0.0);
            (a, b4)
        })
    });
}

criterion_group!(benches, trig);
criterion_main!(benches);
