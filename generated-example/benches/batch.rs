//! Throughput over 4096 configurations of the Panda (`$BATCH_BENCH_COUNT`
//! changes the number), one run: the scalar
//! generated function in a loop, `kinodyn::batch::run` over its 4- and
//! 8-lane `_batch` versions (one core), and `kinodyn::batch::par_run` of
//! the 8-lane version on rayon pools of one and two threads. Also the
//! 8-lane function alone on inputs already in the lane layout (what packing
//! and unpacking cost). In `f32` (`<function>_f32` groups): the scalar
//! `f32` function in a loop against `run` over its 8-lane version. Meant
//! for `RUSTFLAGS="-C target-cpu=native"` (docs/performance.md).
use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use generated_example::panda::Panda;
use generated_example::panda_batch4::PandaBatch4 as P4;
use generated_example::panda_batch8::PandaBatch8 as P8;
use generated_example::panda_batch8_f32::PandaBatch8F32 as F8;
use generated_example::panda_control_f32::PandaControlF32 as F1;
use kinodyn::Samples;
use kinodyn::batch::{pack, par_run, run};

/// Configurations per iteration: 4096, or `$BATCH_BENCH_COUNT` (a multiple
/// of 8).
fn count() -> usize {
    std::env::var("BATCH_BENCH_COUNT")
        .ok()
        .and_then(|c| c.parse().ok())
        .filter(|c| c % 8 == 0 && *c > 0)
        .unwrap_or(4096)
}

/// The rayon pool of `threads` threads.
fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool")
}

/// The inputs of every eighth sample, in the 8-lane layout.
fn lanes8(s: &[[f64; 7]]) -> Vec<[[f64; 8]; 7]> {
    s.chunks(8).map(pack).collect()
}

/// The inputs of a batch helper: a slice for one argument, a tuple of them
/// for more.
macro_rules! inputs {
    ($one:expr) => {
        $one
    };
    ($($arg:expr),+) => {
        ($($arg),+)
    };
}

/// One group per function: `$scalar` is the per-sample call on
/// `$args` (sample vectors), `$batch4`/`$batch8` the batch functions.
macro_rules! group {
    ($c:expr, $name:literal, $out:expr, [$($arg:ident),+], $scalar:path, $batch4:path, $batch8:path) => {{
        let count = count();
        let s = Samples::<7>::random::<Panda>(count, 20240607);
        let (one, two) = (pool(1), pool(2));
        let mut out = vec![$out; count];
        let mut g = $c.benchmark_group(format!("panda_batch_{count}/{}", $name));
        g.throughput(Throughput::Elements(count as u64));
        g.bench_function("scalar", |b| {
            b.iter(|| {
                for (i, o) in out.iter_mut().enumerate() {
                    *o = $scalar($(black_box(&s.$arg[i])),+);
                }
            })
        });
        g.bench_function("batch4", |b| {
            b.iter(|| run($batch4, inputs!($(black_box(&s.$arg[..])),+), &mut out))
        });
        g.bench_function("batch8", |b| {
            b.iter(|| run($batch8, inputs!($(black_box(&s.$arg[..])),+), &mut out))
        });
        g.bench_function("batch8_par1", |b| {
            b.iter(|| one.install(|| par_run($batch8, inputs!($(black_box(&s.$arg[..])),+), &mut out)))
        });
        g.bench_function("batch8_par2", |b| {
            b.iter(|| two.install(|| par_run($batch8, inputs!($(black_box(&s.$arg[..])),+), &mut out)))
        });
        $(let $arg = lanes8(&s.$arg);)+
        let mut lanes_out = vec![$batch8($(&$arg[0]),+); count / 8];
        g.bench_function("batch8_lanes_only", |b| {
            b.iter(|| {
                for (i, o) in lanes_out.iter_mut().enumerate() {
                    *o = $batch8($(black_box(&$arg[i])),+);
                }
            })
        });
        g.finish();
    }};
}

/// One `f32` group: `$scalar` (the `f32` function) per sample against `run`
/// over `$batch8`, on the samples of the `f64` groups rounded to `f32`.
macro_rules! group_f32 {
    ($c:expr, $name:literal, $out:expr, [$($arg:ident),+], $scalar:path, $batch8:path) => {{
        let count = count();
        let s = Samples::<7>::random::<Panda>(count, 20240607);
        let f32s = |v: &[[f64; 7]]| -> Vec<[f32; 7]> { v.iter().map(|x| x.map(|e| e as f32)).collect() };
        $(let $arg = f32s(&s.$arg);)+
        let mut out = vec![$out; count];
        let mut g = $c.benchmark_group(format!("panda_batch_{count}/{}_f32", $name));
        g.throughput(Throughput::Elements(count as u64));
        g.bench_function("scalar", |b| {
            b.iter(|| {
                for (i, o) in out.iter_mut().enumerate() {
                    *o = $scalar($(black_box(&$arg[i])),+);
                }
            })
        });
        g.bench_function("batch8", |b| {
            b.iter(|| run($batch8, inputs!($(black_box(&$arg[..])),+), &mut out))
        });
        g.finish();
    }};
}

fn benches(c: &mut Criterion) {
    group!(
        c,
        "inverse_dynamics",
        [0.0; 7],
        [q, qd, qdd],
        Panda::inverse_dynamics,
        P4::inverse_dynamics_batch,
        P8::inverse_dynamics_batch
    );
    group!(
        c,
        "fk_jacobian",
        ([0.0; 3], [[0.0; 3]; 3], [[0.0; 7]; 6]),
        [q],
        Panda::fk_jacobian,
        P4::fk_jacobian_batch,
        P8::fk_jacobian_batch
    );
    group!(
        c,
        "mass_matrix",
        [[0.0; 7]; 7],
        [q],
        Panda::mass_matrix,
        P4::mass_matrix_batch,
        P8::mass_matrix_batch
    );
    group!(
        c,
        "forward_dynamics",
        [0.0; 7],
        [q, qd, tau],
        Panda::forward_dynamics,
        P4::forward_dynamics_batch,
        P8::forward_dynamics_batch
    );
    group_f32!(
        c,
        "inverse_dynamics",
        [0.0; 7],
        [q, qd, qdd],
        F1::inverse_dynamics,
        F8::inverse_dynamics_batch
    );
    group_f32!(
        c,
        "mass_matrix",
        [[0.0; 7]; 7],
        [q],
        F1::mass_matrix,
        F8::mass_matrix_batch
    );
    group_f32!(
        c,
        "forward_dynamics",
        [0.0; 7],
        [q, qd, tau],
        F1::forward_dynamics,
        F8::forward_dynamics_batch
    );
}

criterion_group! {
    name = batch;
    config = Criterion::default()
        .warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(2));
    targets = benches
}
criterion_main!(batch);
