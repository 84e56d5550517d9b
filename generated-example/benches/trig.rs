//! `kinodyn::math::sin_cos` against the platform's `f64::sin_cos`, seven angles.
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
}

criterion_group!(benches, trig);
criterion_main!(benches);
