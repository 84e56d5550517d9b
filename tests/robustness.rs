//! Numeric robustness of generated code: the compiled Panda, UR5, the
//! scaled-inertia trees and the nearly-parallel-axes chain
//! (`tests/fixtures/robustness/`) against the reference at the inputs where
//! numerics break first.
//!
//! Errors are *normwise relative*: for one output (a vector or a matrix) at
//! one sample, `max |generated − reference| / max(‖reference‖∞, floor)`,
//! with `floor` 1e-3 of the largest `‖reference‖∞` over the run's samples
//! (so an output that passes through zero is not divided by zero, but a
//! robot whose masses are 1e-9 is measured relative to its own size, unlike
//! `kinodyn check`, whose error is absolute below 1). Each test prints its
//! worst error per quantity (`cargo test --release -p kinodyn-tests --test
//! robustness -- --nocapture`); the bounds are about 10x the measured worst
//! (`tests/README.md`, "Numeric robustness").
//!
//! Non-finite inputs: the generated functions are straight-line arithmetic,
//! they never panic. A NaN input makes every output entry that depends on it
//! NaN (checked entry by entry against the expression graph); entries that
//! do not depend on it (a constant axis column of the Jacobian, the mass
//! matrix entries of bodies before the joint) stay finite. An infinite input
//! gives non-finite dependent entries, except where the algebra takes a
//! reciprocal of it (an infinite prismatic offset can make a forward-dynamics
//! entry exactly 0): treat infinities as invalid input. The reference does
//! not panic either; it is NaN or infinite wherever the generated code is NaN.

#[allow(clippy::all, dead_code)]
mod robots {
    include!(concat!(env!("OUT_DIR"), "/robustness.rs"));
}

use kinodyn::check::reference_outputs;
use kinodyn::{Reference, Rng, Robot};
use kinodyn_codegen::expr::{Node, Var};
use kinodyn_codegen::function::SECOND_INPUT_ARRAY;
use kinodyn_codegen::functions::{Functions, Kind};
use kinodyn_model::JointKind;
use robots::*;

/// One sample of every argument.
#[derive(Clone, Copy)]
struct Input<const N: usize> {
    q: [f64; N],
    qd: [f64; N],
    qdd: [f64; N],
    tau: [f64; N],
}

impl<const N: usize> Input<N> {
    fn random(rng: &mut Rng, q: impl Fn(&mut Rng, usize) -> f64, tau_scale: f64) -> Input<N> {
        Input {
            q: std::array::from_fn(|i| q(rng, i)),
            qd: std::array::from_fn(|_| rng.uniform(-2.0, 2.0)),
            qdd: std::array::from_fn(|_| rng.uniform(-2.0, 2.0)),
            tau: std::array::from_fn(|_| tau_scale * rng.uniform(-10.0, 10.0)),
        }
    }

    /// The arguments of the standard function `name`.
    /// The arguments named `names` (a function's argument names).
    fn args<'a>(&self, names: impl IntoIterator<Item = &'a str>) -> Vec<&[f64]> {
        names
            .into_iter()
            .map(|name| match name {
                "q" => &self.q[..],
                "qd" => &self.qd[..],
                // The Slotine–Li regressor's references, as the check
                // harness feeds them: q̈ and τ stand in for q̇_r and q̈_r.
                "qdd" | "qd_r" => &self.qdd[..],
                _ => &self.tau[..],
            })
            .collect()
    }
}

/// Worst normwise relative error per quantity over `inputs` (see the module doc).
fn worst_errors<R: Robot<N>, const N: usize>(inputs: &[Input<N>]) -> Vec<(String, f64)> {
    let model = R::model();
    let frame = model
        .frame_index(R::END_EFFECTOR)
        .expect("the end effector");
    let mut reference = Reference::new(&model);
    let mut worst = Vec::new();
    for signature in R::FUNCTIONS {
        let name = signature.name;
        // (label, per-sample (max abs difference, ‖reference‖∞))
        let mut rows: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
        for input in inputs {
            let args = input.args(signature.args.iter().copied());
            let (Some(generated), Some(expected)) = (
                R::evaluate(name, &args),
                reference_outputs(&mut reference, frame, name, &args),
            ) else {
                continue;
            };
            for ((output, want), got) in expected.iter().zip(&generated) {
                let label = format!("{name}.{output}");
                if !rows.iter().any(|r| r.0 == label) {
                    rows.push((label.clone(), Vec::new()));
                }
                let row = rows.iter_mut().find(|r| r.0 == label).expect("pushed");
                let mut diff: f64 = 0.0;
                let mut size: f64 = 0.0;
                for (g, r) in got.iter().zip(want) {
                    diff = if g.is_finite() && r.is_finite() {
                        diff.max((g - r).abs())
                    } else {
                        f64::INFINITY
                    };
                    size = size.max(r.abs());
                }
                row.1.push((diff, size));
            }
        }
        for (label, samples) in rows {
            let largest = samples.iter().map(|s| s.1).fold(0.0, f64::max);
            let floor = (1e-3 * largest).max(f64::MIN_POSITIVE);
            let e = samples
                .iter()
                .map(|&(d, s)| d / s.max(floor))
                .fold(0.0, f64::max);
            worst.push((label, e));
        }
    }
    worst
}

/// Prints the errors and checks each against `bound`.
fn assert_within(what: &str, errors: &[(String, f64)], bound: f64) {
    assert!(!errors.is_empty(), "{what}: nothing measured");
    println!("{what}:");
    for (label, e) in errors {
        println!("  {label:<28} {e:.2e}");
    }
    let bad: Vec<_> = errors
        .iter()
        .filter(|(_, e)| e.is_nan() || *e > bound)
        .collect();
    assert!(bad.is_empty(), "{what}: above {bound:e}: {bad:?}");
}

fn dof_kinds<R: Robot<N>, const N: usize>() -> [JointKind; N] {
    let model = R::model();
    std::array::from_fn(|i| model.joints[model.dofs[i].joint].kind)
}

/// A random configuration inside `[-π, π]` (prismatic: `[-0.5, 0.5]` m).
fn ordinary<R: Robot<N>, const N: usize>() -> impl Fn(&mut Rng, usize) -> f64 {
    let kinds = dof_kinds::<R, N>();
    move |rng: &mut Rng, i: usize| match kinds[i] {
        JointKind::Prismatic => rng.uniform(-0.5, 0.5),
        _ => rng.uniform(-std::f64::consts::PI, std::f64::consts::PI),
    }
}

/// Samples around a configuration family: `fix(i)` pins joint `i` (else random).
fn around<R: Robot<N>, const N: usize>(
    seed: u64,
    count: usize,
    fix: impl Fn(usize) -> Option<f64>,
) -> Vec<Input<N>> {
    let mut rng = Rng::new(seed);
    let base = ordinary::<R, N>();
    (0..count)
        .map(|_| {
            Input::random(
                &mut rng,
                |rng, i| fix(i).unwrap_or_else(|| base(rng, i)),
                1.0,
            )
        })
        .collect()
}

#[test]
fn ur5_singularities() {
    // Joint order: shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3.
    assert_eq!(r_ur5::Robot::JOINT_NAMES[4], "wrist_2_joint");
    let mut inputs = Vec::new();
    for (k, eps) in [0.0, 1e-12, -1e-8, 1e-4].into_iter().enumerate() {
        // Wrist singularity: q5 = 0 (axes 4 and 6 aligned).
        inputs.extend(around::<r_ur5::Robot, 6>(k as u64, 50, |i| {
            (i == 4).then_some(eps)
        }));
        // Elbow stretched: q3 = 0.
        inputs.extend(around::<r_ur5::Robot, 6>(10 + k as u64, 50, |i| {
            (i == 2).then_some(eps)
        }));
        // Both, and the shoulder-lift straight up (wrist centre near axis 1).
        inputs.extend(around::<r_ur5::Robot, 6>(20 + k as u64, 50, |i| match i {
            1 => Some(-std::f64::consts::FRAC_PI_2 + eps),
            2 | 4 => Some(eps),
            _ => None,
        }));
    }
    assert_within(
        "UR5 at and near its singularities",
        &worst_errors::<r_ur5::Robot, 6>(&inputs),
        1e-11,
    );
}

#[test]
fn panda_aligned_axes() {
    let mut inputs = Vec::new();
    for (k, eps) in [0.0, 1e-10, -1e-6].into_iter().enumerate() {
        // q2 = q4 = q6 = 0: axes 1, 3, 5, 7 pairwise aligned (q4 = 0 is just
        // outside its limits; the functions do not care).
        inputs.extend(around::<r_panda::Robot, 7>(k as u64, 50, |i| {
            [1, 3, 5].contains(&i).then_some(eps)
        }));
        // Only q2 = 0 (axes 1 and 3), only q6 = 0 (axes 5 and 7).
        inputs.extend(around::<r_panda::Robot, 7>(10 + k as u64, 50, |i| {
            (i == 1).then_some(eps)
        }));
        inputs.extend(around::<r_panda::Robot, 7>(20 + k as u64, 50, |i| {
            (i == 5).then_some(eps)
        }));
    }
    assert_within(
        "Panda with aligned axes",
        &worst_errors::<r_panda::Robot, 7>(&inputs),
        1e-11,
    );
}

#[test]
fn nearly_parallel_axes() {
    let mut inputs = around::<r_parallel_axes::Robot, 6>(1, 300, |_| None);
    inputs.extend(around::<r_parallel_axes::Robot, 6>(2, 20, |_| Some(0.0)));
    assert_within(
        "nearly parallel axes",
        &worst_errors::<r_parallel_axes::Robot, 6>(&inputs),
        1e-11,
    );
}

/// Large angles: `|q|` in `[1e3, 1e4]` rad on every rotational joint.
///
/// The reference's `f64::sin_cos` reduces arguments exactly (libm); the
/// generated code's `kinodyn::math::sin_cos` uses a three-part Cody–Waite
/// reduction, exact for `|x| < 8.2e5` — see [`sin_cos_at_large_angles`] for
/// the function on its own.
fn large_angles<R: Robot<N>, const N: usize>(seed: u64) -> Vec<Input<N>> {
    let kinds = dof_kinds::<R, N>();
    let mut rng = Rng::new(seed);
    (0..300)
        .map(|_| {
            Input::random(
                &mut rng,
                |rng, i| match kinds[i] {
                    JointKind::Prismatic => rng.uniform(-0.5, 0.5),
                    _ => {
                        let m = 10f64.powf(rng.uniform(3.0, 4.0));
                        if rng.chance(0.5) { m } else { -m }
                    }
                },
                1.0,
            )
        })
        .collect()
}

#[test]
fn large_joint_values() {
    assert_within(
        "UR5, |q| up to 1e4 rad",
        &worst_errors::<r_ur5::Robot, 6>(&large_angles::<r_ur5::Robot, 6>(5)),
        1e-11,
    );
    assert_within(
        "Panda, |q| up to 1e4 rad",
        &worst_errors::<r_panda::Robot, 7>(&large_angles::<r_panda::Robot, 7>(6)),
        1e-11,
    );
}

/// ulp distance between two finite floats of the same sign.
fn ulps(a: f64, b: f64) -> u64 {
    if a == b {
        return 0;
    }
    let key = |x: f64| {
        let bits = x.to_bits() as i64;
        if bits < 0 { i64::MIN - bits } else { bits }
    };
    key(a).abs_diff(key(b))
}

/// `kinodyn::math::sin_cos` against a double-double argument reduction
/// (`x − k·π/2` with π/2 in three parts, each product exact by `mul_add`),
/// then libm on the reduced argument, up to `|x| = 1e4` and past the `8.2e5`
/// switch to `f64::sin_cos`.
#[test]
fn sin_cos_at_large_angles() {
    // π/2 = P1 + P2 + P3 to about 160 bits.
    const P1: f64 = std::f64::consts::FRAC_PI_2;
    const P2: f64 = 6.123_233_995_736_766e-17;
    const P3: f64 = -1.497_928_713_276_629_4e-33;
    let reduced = |x: f64| -> (f64, f64) {
        let k = (x / P1).round();
        // Exact products and sums as (hi, lo) pairs.
        let two_prod = |a: f64, b: f64| {
            let p = a * b;
            (p, a.mul_add(b, -p))
        };
        let (p1, e1) = two_prod(k, P1);
        let s = x - p1; // exact (Sterbenz): x and k·P1 are close
        let r = s - e1 - k * P2 - k * P3;
        let (sr, cr) = r.sin_cos();
        let q = (k as i64).rem_euclid(4);
        match q {
            0 => (sr, cr),
            1 => (cr, -sr),
            2 => (-sr, -cr),
            _ => (-cr, sr),
        }
    };
    let mut rng = Rng::new(9);
    let mut worst: (u64, f64) = (0, 0.0);
    let mut worst_abs: f64 = 0.0;
    for k in 0..200_000 {
        let magnitude = if k < 150_000 { 1e4 } else { 2e6 };
        let x = rng.uniform(-magnitude, magnitude);
        let (s, c) = kinodyn::math::sin_cos(x);
        let (ts, tc) = reduced(x);
        let (ls, lc) = x.sin_cos();
        worst_abs = worst_abs.max((s - ts).abs()).max((c - tc).abs());
        // libm agrees with the careful reduction (the truth) to an ulp or two.
        assert!((ls - ts).abs() <= 4.0 * f64::EPSILON, "libm sin({x})");
        assert!((lc - tc).abs() <= 4.0 * f64::EPSILON, "libm cos({x})");
        for (got, want) in [(s, ts), (c, tc)] {
            if want.abs() > 1e-3 {
                let u = ulps(got, want);
                if u > worst.0 {
                    worst = (u, x);
                }
            }
        }
    }
    println!(
        "kinodyn::math::sin_cos vs careful reduction, |x| <= 2e6: worst {} ulp (at x = {}), worst absolute {:.2e}",
        worst.0, worst.1, worst_abs
    );
    assert!(worst_abs <= 4.0 * f64::EPSILON, "{worst_abs:e}");
    assert!(worst.0 <= 4, "{} ulp at {}", worst.0, worst.1);
    // Non-finite arguments.
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let (s, c) = kinodyn::math::sin_cos(x);
        assert!(s.is_nan() && c.is_nan(), "sin_cos({x})");
    }
}

#[test]
fn tiny_and_huge_inertias() {
    let mut rng = Rng::new(3);
    let q = ordinary::<r_tiny_inertia::Robot, 7>();
    let tiny: Vec<Input<7>> = (0..300)
        .map(|_| Input::random(&mut rng, &q, 1e-9))
        .collect();
    assert_within(
        "masses and inertias x 1e-9",
        &worst_errors::<r_tiny_inertia::Robot, 7>(&tiny),
        1e-11,
    );
    let huge: Vec<Input<7>> = (0..300).map(|_| Input::random(&mut rng, &q, 1e9)).collect();
    assert_within(
        "masses and inertias x 1e9",
        &worst_errors::<r_huge_inertia::Robot, 7>(&huge),
        1e-11,
    );
}

/// For every function and every non-finite value at every input position:
/// no panic, NaN exactly where the expression graph says the output depends
/// on the input, and the reference non-finite there too.
fn non_finite_inputs<R: Robot<N>, const N: usize>() -> (usize, usize) {
    let model = R::model();
    let kinds: Vec<Kind> = R::FUNCTIONS
        .iter()
        .filter_map(|f| Kind::from_name(f.name))
        .collect();
    let functions = Functions::build(&model, R::END_EFFECTOR, &kinds).expect("builds");
    let frame = model
        .frame_index(R::END_EFFECTOR)
        .expect("the end effector");
    let mut reference = Reference::new(&model);
    let base = Input::<N>::random(&mut Rng::new(1), ordinary::<R, N>(), 1.0);
    let (mut checked, mut reference_finite) = (0, 0);
    for f in &functions.functions {
        // Which variables each output scalar depends on.
        let depends: Vec<Vec<Var>> = f
            .roots()
            .iter()
            .map(|&root| {
                let live = functions.graph.reachable(&[root]);
                functions
                    .graph
                    .nodes()
                    .iter()
                    .enumerate()
                    .filter_map(|(i, n)| match n {
                        Node::Var(v) if live[i] => Some(*v),
                        _ => None,
                    })
                    .collect()
            })
            .collect();
        let argc = f.args.len();
        for arg in 0..argc {
            for i in 0..N {
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let mut input = base;
                    let (slot, var) = match f.args[arg].name() {
                        "q" => (&mut input.q, Var::Q(i as u16)),
                        "qd" => (&mut input.qd, Var::Qd(i as u16)),
                        "qdd" => (&mut input.qdd, Var::Qdd(i as u16)),
                        "qd_r" => (&mut input.qdd, Var::Input(i as u16)),
                        "qdd_r" => (&mut input.tau, Var::Input(SECOND_INPUT_ARRAY + i as u16)),
                        _ => (&mut input.tau, Var::Input(i as u16)),
                    };
                    slot[i] = bad;
                    let args = input.args(f.args.iter().map(|a| a.name()));
                    let got: Vec<f64> = R::evaluate(f.name, &args).expect("generated").concat();
                    let want: Vec<f64> = reference_outputs(&mut reference, frame, f.name, &args)
                        .expect("a standard function")
                        .into_iter()
                        .flat_map(|(_, v)| v)
                        .collect();
                    assert_eq!(got.len(), depends.len());
                    for (e, g) in got.iter().enumerate() {
                        let dependent = depends[e].contains(&var);
                        if bad.is_nan() {
                            assert_eq!(
                                g.is_nan(),
                                dependent,
                                "{}[{e}] with {}[{i}] = NaN: {g}",
                                f.name,
                                f.args[arg].name()
                            );
                        } else if !dependent {
                            assert!(g.is_finite(), "{}[{e}] = {g}", f.name);
                        }
                        if g.is_nan() {
                            checked += 1;
                            if want[e].is_finite() {
                                reference_finite += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    (checked, reference_finite)
}

#[test]
fn non_finite_inputs_propagate() {
    for (name, (checked, reference_finite)) in [
        ("UR5", non_finite_inputs::<r_ur5::Robot, 6>()),
        ("Panda", non_finite_inputs::<r_panda::Robot, 7>()),
        ("tree", non_finite_inputs::<r_tiny_inertia::Robot, 7>()),
    ] {
        println!("{name}: {checked} NaN output entries, reference finite at {reference_finite}");
        assert!(checked > 0);
        assert_eq!(
            reference_finite, 0,
            "{name}: the reference is finite where the generated code is NaN"
        );
    }
}
