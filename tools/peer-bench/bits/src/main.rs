//! A generated Panda and UR5 (`$GEN_DIR/panda.rs`, `$GEN_DIR/ur5.rs` at build
//! time, with every function: `kinodyn gen ... --functions
//! kinematics,dynamics,energy,derivatives --name Panda|Ur5`), two jobs:
//!
//! - `kinodyn-bits OUT.bin`: the bits of every function's outputs on 200
//!   fixed samples per robot (`OUT.bin`, little-endian f64, and
//!   `OUT.bin.names`, one label per value), to compare two generators or two
//!   builds byte for byte (`cmp`) or value by value;
//! - `kinodyn-bits time [REPS]`: per Panda function, the minimum and the
//!   median over REPS (2000) batches of the mean time of 64 calls on 64
//!   cycled samples, ns. The minimum of short batches stays put on a loaded
//!   machine, where criterion's medians move by ±10 %; run several builds
//!   alternately and compare minima.
//! - `kinodyn-bits offsets [REPS]`: the same minimum per Panda function with
//!   one fixed sample placed at 32 addresses, 128 bytes apart, across a
//!   4 KiB page (every argument at the same place in its own buffer): the
//!   fastest, median and slowest placement. Where the inputs lie against the
//!   stack (modulo 4 KiB) moved the Panda's `coriolis` by up to 3.5x on an
//!   AMD EPYC (Zen 3, tools/peer-bench/README.md); a difference between two
//!   builds smaller than this spread is not one.
//!
//! `GEN_DIR=DIR cargo build --release --manifest-path tools/peer-bench/bits/Cargo.toml`
//! (one `CARGO_TARGET_DIR` per variant).
use kinodyn::{Robot, Samples};
use std::io::Write;

// The constants and the functions not timed are not read by this binary.
#[allow(dead_code)]
mod panda {
    include!(concat!(env!("GEN_DIR"), "/panda.rs"));
}
#[allow(dead_code)]
mod ur5 {
    include!(concat!(env!("GEN_DIR"), "/ur5.rs"));
}

fn dump<R: Robot<N>, const N: usize>(out: &mut Vec<u8>, names: &mut Vec<String>) {
    let s = Samples::<N>::random::<R>(200, 7);
    for sig in R::FUNCTIONS {
        for i in 0..s.q.len() {
            let args: Vec<&[f64]> = sig
                .args
                .iter()
                .map(|a| match *a {
                    "q" => &s.q[i][..],
                    "qd" => &s.qd[i][..],
                    "qdd" => &s.qdd[i][..],
                    "tau" => &s.tau[i][..],
                    other => panic!("{other}"),
                })
                .collect();
            let r = R::evaluate(sig.name, &args).unwrap();
            for v in r.iter().flatten() {
                out.extend_from_slice(&v.to_bits().to_le_bytes());
                names.push(sig.name.to_string());
            }
        }
    }
}

/// Min over `reps` batches of 64 calls (cycling 64 samples) of the mean ns
/// per call, and the median of the batch means.
fn time(label: &str, reps: usize, f: impl FnMut(usize)) {
    let (min, median) = batches(reps, f);
    println!("{label} {min:.2} {median:.2}");
}

/// The minimum and the median over `reps` batches of 64 calls of the mean ns
/// per call.
fn batches(reps: usize, mut f: impl FnMut(usize)) -> (f64, f64) {
    let mut means = Vec::with_capacity(reps);
    for _ in 0..reps {
        let t = std::time::Instant::now();
        for i in 0..64 {
            f(i);
        }
        means.push(t.elapsed().as_nanos() as f64 / 64.0);
    }
    means.sort_by(|a, b| a.partial_cmp(b).unwrap());
    (means[0], means[reps / 2])
}

/// A copy of `x` at byte offset `at` (a multiple of 8) of a 4 KiB page, in
/// `buffer`.
fn placed<'a, const N: usize>(buffer: &'a mut Vec<f64>, x: &[f64; N], at: usize) -> &'a [f64; N] {
    buffer.clear();
    buffer.resize(1024 + N, 0.0);
    let start = (at + 4096 - buffer.as_ptr() as usize % 4096) % 4096 / 8;
    buffer[start..start + N].copy_from_slice(x);
    (&buffer[start..start + N]).try_into().unwrap()
}

/// The fastest, median and slowest of 32 placements (see the module doc).
fn offsets(label: &str, f: impl FnMut(usize) -> f64) {
    let mut mins: Vec<f64> = (0..32).map(|k| k * 128).map(f).collect();
    mins.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!("{label} {:.2} {:.2} {:.2}", mins[0], mins[16], mins[31]);
}

macro_rules! placed {
    ($r:ty, $n:literal, $robot:literal, $reps:expr, [$($f:ident($($a:ident),*)),* $(,)?]) => {{
        let s = Samples::<$n>::random::<$r>(1, 20_240_607);
        $(
            offsets(concat!($robot, "/", stringify!($f)), |at| {
                $(let mut $a = Vec::new(); let $a = placed(&mut $a, &s.$a[0], at);)*
                batches($reps, |_| {
                    std::hint::black_box(<$r>::$f($(std::hint::black_box($a)),*));
                })
                .0
            });
        )*
    }};
}

macro_rules! timed {
    ($r:ty, $n:literal, $robot:literal, $reps:expr, [$($f:ident($($a:ident),*)),* $(,)?]) => {{
        let s = Samples::<$n>::random::<$r>(64, 20_240_607);
        $(
            time(concat!($robot, "/", stringify!($f)), $reps, |i| {
                std::hint::black_box(<$r>::$f($(std::hint::black_box(&s.$a[i])),*));
            });
        )*
    }};
}

fn main() {
    if std::env::args().nth(1).as_deref() == Some("offsets") {
        let reps: usize = std::env::args().nth(2).map_or(300, |r| r.parse().unwrap());
        placed!(
            panda::Panda,
            7,
            "panda",
            reps,
            [
                fk(q),
                fk_jacobian(q),
                mass_matrix(q),
                coriolis(q, qd),
                inverse_dynamics(q, qd, qdd),
                forward_dynamics(q, qd, tau),
                inverse_dynamics_derivatives(q, qd, qdd),
                forward_dynamics_derivatives(q, qd, tau),
            ]
        );
        return;
    }
    if std::env::args().nth(1).as_deref() == Some("time") {
        let reps: usize = std::env::args().nth(2).map_or(2000, |r| r.parse().unwrap());
        {
            timed!(
                panda::Panda,
                7,
                "panda",
                reps,
                [
                    fk(q),
                    jacobian(q),
                    fk_jacobian(q),
                    jdot_qd(q, qd),
                    mass_matrix(q),
                    coriolis(q, qd),
                    gravity(q),
                    inverse_dynamics(q, qd, qdd),
                    nonlinear_effects(q, qd),
                    forward_dynamics(q, qd, tau),
                    gravity_derivatives(q),
                    inverse_dynamics_derivatives(q, qd, qdd),
                    inverse_mass_matrix(q),
                    forward_dynamics_derivatives(q, qd, tau),
                ]
            );
        }
        return;
    }
    let path = std::env::args().nth(1).unwrap();
    let mut out = Vec::new();
    let mut names = Vec::new();
    dump::<panda::Panda, 7>(&mut out, &mut names);
    let n_panda = names.len();
    dump::<ur5::Ur5, 6>(&mut out, &mut names);
    std::fs::File::create(&path)
        .unwrap()
        .write_all(&out)
        .unwrap();
    let labels: Vec<String> = names
        .iter()
        .enumerate()
        .map(|(i, n)| format!("{}/{n}", if i < n_panda { "panda" } else { "ur5" }))
        .collect();
    std::fs::write(format!("{path}.names"), labels.join("\n")).unwrap();
}
