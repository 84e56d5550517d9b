//! End-to-end tests of `--base` and of `eval` on floating and planar bases
//! (the URDF's root joint or the option): the input layout (q of nq, the
//! velocities of nv, the base's coordinates first), the outputs (`com`,
//! `centroidal_map`; the reference's derivatives, nv x nv, against
//! Pinocchio's; no regressor on a moving base, and from the generated engine
//! only the derivatives its generator builds there), both engines, `check`, `stats`, `info` and the refusals (`identify`, a base
//! option on a URDF with a floating root joint, a wrong length).
//!
//! `eval_generated_*` and `check_*` compile scratch crates (a few seconds
//! each once the shared dependencies are built).

mod common;

use common::*;

use kinodyn::Reference;
use kinodyn::nalgebra::{Dim, Matrix, RawStorage};
use kinodyn_codegen::functions::Kind;
use kinodyn_model::{BaseKind, Model};
use serde_json::{Value, json};

/// Relative error above 1, absolute below, against Pinocchio.
const TOLERANCE: f64 = 1e-9;

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Worst `|a − b| / max(1, |b|)`.
fn error(ours: &[f64], truth: &[f64]) -> f64 {
    assert_eq!(ours.len(), truth.len());
    ours.iter()
        .zip(truth)
        .map(|(a, b)| (a - b).abs() / b.abs().max(1.0))
        .fold(0.0, f64::max)
}

fn row_major<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(m: &Matrix<f64, R, C, S>) -> Vec<f64> {
    (0..m.nrows())
        .flat_map(|r| (0..m.ncols()).map(move |c| m[(r, c)]))
        .collect()
}

fn model(path: &str) -> Model {
    Model::from_urdf_file(workspace().join(path)).unwrap()
}

/// A deterministic sequence in [-1, 1).
struct Numbers(u64);

impl Numbers {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    fn take(&mut self, n: usize) -> Vec<f64> {
        (0..n).map(|_| self.next()).collect()
    }
}

/// A state of `model` in model order: q (a unit quaternion on a floating
/// base), v, v̇, τ.
fn state(model: &Model, seed: u64) -> [Vec<f64>; 4] {
    let mut x = Numbers(0x9e37_79b9_7f4a_7c15 ^ seed.wrapping_mul(0x2545_f491_4f6c_dd1d));
    let mut q = x.take(model.nq());
    if model.base.kind == BaseKind::Floating {
        let norm = q[3..7].iter().map(|c| c * c).sum::<f64>().sqrt();
        q[3..7].iter_mut().for_each(|c| *c /= norm);
    }
    let nv = model.nv();
    [q, x.take(nv), x.take(nv), x.take(nv)]
}

/// `perm[k]` = model DoF index of file joint `k`; the velocity-sized
/// version with the `base` coordinates first.
fn velocity_perm(base: usize, perm: &[usize]) -> Vec<usize> {
    (0..base).chain(perm.iter().map(|&m| base + m)).collect()
}

fn pick(v: &[f64], perm: &[usize]) -> Vec<f64> {
    perm.iter().map(|&i| v[i]).collect()
}

/// Rows and columns of an n × n row-major matrix in `perm`.
fn square(m: &[f64], perm: &[usize]) -> Vec<f64> {
    let n = perm.len();
    perm.iter()
        .flat_map(|&r| perm.iter().map(move |&c| m[r * n + c]))
        .collect()
}

/// Columns of a 6 × n row-major matrix in `perm`.
fn columns(m: &[f64], perm: &[usize]) -> Vec<f64> {
    let n = perm.len();
    (0..6)
        .flat_map(|r| perm.iter().map(move |&c| m[r * n + c]))
        .collect()
}

/// The keys of a moving-base sample of both engines: no derivatives, no
/// regressor.
const MOVING_KEYS: [&str; 11] = [
    "ee_pos",
    "ee_rot",
    "jacobian",
    "jdot_qd",
    "H",
    "C",
    "g",
    "tau",
    "fd_qdd",
    "com",
    "centroidal_map",
];

/// The derivatives' keys (the reference engine gives them on every base,
/// the last three with τ only) and the generated function of each.
const DERIVATIVE_KEYS: [(&str, &str); 6] = [
    ("dtau_dq", "inverse_dynamics_derivatives"),
    ("dtau_dqd", "inverse_dynamics_derivatives"),
    ("dg_dq", "gravity_derivatives"),
    ("dqdd_dq", "forward_dynamics_derivatives"),
    ("dqdd_dqd", "forward_dynamics_derivatives"),
    ("dqdd_dtau", "forward_dynamics_derivatives"),
];

/// The keys of a moving-base sample of the reference engine, with τ.
fn reference_keys() -> Vec<&'static str> {
    MOVING_KEYS
        .iter()
        .chain(DERIVATIVE_KEYS.iter().map(|(k, _)| k))
        .copied()
        .collect()
}

fn keys(sample: &Value) -> Vec<String> {
    let mut keys: Vec<String> = sample.as_object().unwrap().keys().cloned().collect();
    keys.sort();
    keys
}

fn sorted(keys: &[&str]) -> Vec<String> {
    let mut keys: Vec<String> = keys.iter().map(|k| k.to_string()).collect();
    keys.sort();
    keys
}

/// The eval input of `states` (model order) with the joints in `perm`.
fn input(model: &Model, states: &[[Vec<f64>; 4]], perm: &[usize]) -> String {
    let qperm = velocity_perm(model.base.kind.nq(), perm);
    let vperm = velocity_perm(model.base.kind.nv(), perm);
    let samples: Vec<Value> = states
        .iter()
        .map(|[q, v, a, t]| {
            json!({"q": pick(q, &qperm), "qd": pick(v, &vperm), "qdd": pick(a, &vperm),
                   "tau": pick(t, &vperm)})
        })
        .collect();
    let names: Vec<&str> = perm.iter().map(|&i| model.dofs[i].name.as_str()).collect();
    json!({"joint_names": names, "samples": samples}).to_string()
}

/// `eval --base floating` on the UR5, joints reversed, is
/// `kinodyn::Reference` on `with_base(Floating)`, exactly (the same
/// arithmetic, printed shortest-round-trip), the derivatives (nv x nv)
/// included; the regressor is left out.
#[test]
fn eval_floating_ur5_is_the_reference_on_with_base() {
    let model = model("robots/ur5.urdf")
        .with_base(BaseKind::Floating)
        .unwrap();
    let frame = model.frame_index("tool0").unwrap();
    let states: Vec<[Vec<f64>; 4]> = (0..4).map(|k| state(&model, k)).collect();
    let perm: Vec<usize> = (0..model.dof()).rev().collect();
    let out = json_of(
        &[
            "eval",
            "robots/ur5.urdf",
            "--ee",
            "tool0",
            "--base",
            "floating",
            "--input",
            "-",
        ],
        &input(&model, &states, &perm),
    );
    let names: Vec<&str> = perm.iter().map(|&i| model.dofs[i].name.as_str()).collect();
    assert_eq!(out["joint_names"], json!(names));
    let vperm = velocity_perm(6, &perm);
    let mut r = Reference::new(&model);
    for (k, ([q, v, a, t], o)) in states
        .iter()
        .zip(out["samples"].as_array().unwrap())
        .enumerate()
    {
        assert_eq!(keys(o), sorted(&reference_keys()), "sample {k}");
        let pose = r.frame_transform(q, frame);
        let (dq, dv) = r.inverse_dynamics_derivatives(q, v, a);
        let (fq, fv, minv) = r.forward_dynamics_derivatives(q, v, t);
        let want: [(&str, Vec<f64>); 17] = [
            ("ee_pos", pose.translation.iter().copied().collect()),
            ("ee_rot", row_major(&pose.rotation)),
            (
                "jacobian",
                columns(&row_major(&r.jacobian(q, frame)), &vperm),
            ),
            ("jdot_qd", r.jdot_qd(q, v, frame).iter().copied().collect()),
            ("H", square(&row_major(&r.mass_matrix(q)), &vperm)),
            ("C", square(&row_major(&r.coriolis(q, v)), &vperm)),
            ("g", pick(r.gravity(q).as_slice(), &vperm)),
            ("tau", pick(r.inverse_dynamics(q, v, a).as_slice(), &vperm)),
            (
                "fd_qdd",
                pick(r.forward_dynamics(q, v, t).as_slice(), &vperm),
            ),
            ("com", r.center_of_mass(q).iter().copied().collect()),
            (
                "centroidal_map",
                columns(&row_major(&r.centroidal_map(q)), &vperm),
            ),
            ("dtau_dq", square(&row_major(&dq), &vperm)),
            ("dtau_dqd", square(&row_major(&dv), &vperm)),
            (
                "dg_dq",
                square(&row_major(&r.gravity_derivatives(q)), &vperm),
            ),
            ("dqdd_dq", square(&row_major(&fq), &vperm)),
            ("dqdd_dqd", square(&row_major(&fv), &vperm)),
            ("dqdd_dtau", square(&row_major(&minv), &vperm)),
        ];
        for (key, want) in &want {
            assert_eq!(&floats(&o[*key]), want, "sample {k}: {key}");
        }
        assert_eq!(floats(&o["dtau_dq"]).len(), 12 * 12);
        assert_eq!(floats(&o["jacobian"]).len(), 6 * 12);
        assert_eq!(floats(&o["H"]).len(), 12 * 12);
    }
}

/// The Pinocchio fixtures of `tests/fixtures/pinocchio/base` (floating and
/// planar, from the URDF or the option), joints reversed, through `eval`
/// (the reference engine): every quantity, and the derivatives on the
/// samples that carry them (Pinocchio's tangent-space derivatives).
#[test]
fn eval_matches_the_pinocchio_moving_base_fixtures() {
    for (name, base) in [
        ("g1_legs", None),
        ("panda_planar", None),
        ("solo12", Some("floating")),
        ("anymal_kinova", Some("floating")),
    ] {
        let text = std::fs::read_to_string(
            workspace().join(format!("tests/fixtures/pinocchio/base/{name}.json")),
        )
        .unwrap();
        let fx: Value = serde_json::from_str(&text).unwrap();
        let urdf = format!("robots/extra/base/{name}.urdf");
        assert_eq!(
            std::fs::read_to_string(workspace().join(&urdf)).unwrap(),
            fx["urdf"]["content"].as_str().unwrap(),
            "{urdf} is the fixture's URDF"
        );
        let mut model = model(&urdf);
        if let Some(b) = base {
            model = model.with_base(BaseKind::from_name(b).unwrap()).unwrap();
        }
        assert_eq!(model.base.kind.name(), fx["base"], "{name}");
        let (nbq, nbv) = (model.base.kind.nq(), model.base.kind.nv());
        // The fixture's joints (Pinocchio's order) reversed; `fperm[k]` =
        // fixture index of input joint k.
        let fnames: Vec<&str> = fx["joint_names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| n.as_str().unwrap())
            .collect();
        let fperm: Vec<usize> = (0..fnames.len()).rev().collect();
        let qperm = velocity_perm(nbq, &fperm);
        let vperm = velocity_perm(nbv, &fperm);
        let frame = fx["frame_names"][0].as_str().unwrap();
        let samples: Vec<Value> = fx["samples"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| {
                json!({"q": pick(&floats(&s["q"]), &qperm), "qd": pick(&floats(&s["v"]), &vperm),
                       "qdd": pick(&floats(&s["vdot"]), &vperm), "tau": pick(&floats(&s["tau"]), &vperm)})
            })
            .collect();
        let names: Vec<&str> = fperm.iter().map(|&i| fnames[i]).collect();
        let input =
            json!({"joint_names": names, "gravity": fx["gravity"], "samples": samples}).to_string();
        let mut args = vec!["eval", &urdf, "--ee", frame, "--input", "-"];
        if let Some(b) = base {
            args.extend(["--base", b]);
        }
        let out = json_of(&args, &input);
        assert_eq!(out["joint_names"], json!(names), "{name}");
        let mut worst = 0.0f64;
        let mut worst_derivatives = 0.0f64;
        let mut with_derivatives = 0;
        for (k, (s, o)) in fx["samples"]
            .as_array()
            .unwrap()
            .iter()
            .zip(out["samples"].as_array().unwrap())
            .enumerate()
        {
            assert_eq!(keys(o), sorted(&reference_keys()), "{name}: sample {k}");
            let f = &s["frames"][0];
            let want: [(&str, Vec<f64>); 11] = [
                ("ee_pos", floats(&f["pos"])),
                ("ee_rot", floats(&f["rot"])),
                ("jacobian", columns(&floats(&f["jacobian"]), &vperm)),
                ("jdot_qd", floats(&f["jdot_qd"])),
                ("H", square(&floats(&s["H"]), &vperm)),
                ("C", square(&floats(&s["C"]), &vperm)),
                ("g", pick(&floats(&s["g"]), &vperm)),
                ("tau", pick(&floats(&s["tau"]), &vperm)),
                ("fd_qdd", pick(&floats(&s["aba_vdot"]), &vperm)),
                ("com", floats(&s["com"])),
                (
                    "centroidal_map",
                    columns(&floats(&s["centroidal_map"]), &vperm),
                ),
            ];
            for (key, want) in &want {
                let e = error(&floats(&o[*key]), want);
                assert!(e <= TOLERANCE, "{name}: sample {k}: {key} off by {e:e}");
                worst = worst.max(e);
            }
            if s.get("dtau_dq").is_none() {
                continue;
            }
            with_derivatives += 1;
            for (key, _) in DERIVATIVE_KEYS {
                let e = error(&floats(&o[key]), &square(&floats(&s[key]), &vperm));
                assert!(e <= TOLERANCE, "{name}: sample {k}: {key} off by {e:e}");
                worst_derivatives = worst_derivatives.max(e);
            }
        }
        assert!(with_derivatives > 0, "{name}: no sample with derivatives");
        eprintln!(
            "{name}: worst error {worst:.1e}, derivatives {worst_derivatives:.1e} \
             ({with_derivatives} samples)"
        );
    }
}

/// The G1 legs (a `floating` URDF joint) need no `--base`: q of 19, v of 18.
#[test]
fn eval_of_a_floating_urdf_joint_needs_no_option() {
    let model = model("robots/extra/base/g1_legs.urdf");
    assert_eq!(model.base.kind, BaseKind::Floating);
    let states: Vec<[Vec<f64>; 4]> = (0..2).map(|k| state(&model, k)).collect();
    let perm: Vec<usize> = (0..model.dof()).collect();
    let out = json_of(
        &[
            "eval",
            "robots/extra/base/g1_legs.urdf",
            "--ee",
            "left_ankle_roll_link",
            "--input",
            "-",
        ],
        &input(&model, &states, &perm),
    );
    assert_eq!(out["joint_names"], json!(model.dof_names()));
    let mut r = Reference::new(&model);
    for ([q, v, _, _], o) in states.iter().zip(out["samples"].as_array().unwrap()) {
        assert_eq!(keys(o), sorted(&reference_keys()));
        for (key, len) in [
            ("dtau_dq", 18 * 18),
            ("dg_dq", 18 * 18),
            ("dqdd_dtau", 18 * 18),
            ("jacobian", 6 * 18),
            ("jdot_qd", 6),
            ("H", 18 * 18),
            ("C", 18 * 18),
            ("g", 18),
            ("tau", 18),
            ("fd_qdd", 18),
            ("com", 3),
            ("centroidal_map", 6 * 18),
        ] {
            assert_eq!(floats(&o[key]).len(), len, "{key}");
        }
        assert_eq!(floats(&o["H"]), row_major(&r.mass_matrix(q)));
        assert_eq!(floats(&o["C"]), row_major(&r.coriolis(q, v)));
        assert_eq!(
            floats(&o["com"]),
            r.center_of_mass(q).iter().copied().collect::<Vec<f64>>()
        );
    }
}

/// A fixed-base eval has `com` and `centroidal_map` too (6 × n), the
/// reference's, in the input's joint order.
#[test]
fn eval_on_a_fixed_base_adds_com_and_the_centroidal_map() {
    let model = model("robots/ur5.urdf");
    let states: Vec<[Vec<f64>; 4]> = (0..2).map(|k| state(&model, k)).collect();
    let perm: Vec<usize> = (0..model.dof()).rev().collect();
    let args = ["eval", "robots/ur5.urdf", "--ee", "tool0", "--input", "-"];
    let out = json_of(&args, &input(&model, &states, &perm));
    let mut r = Reference::new(&model);
    for ([q, ..], o) in states.iter().zip(out["samples"].as_array().unwrap()) {
        for key in ["dtau_dq", "dg_dq", "dqdd_dtau", "regressor"] {
            assert!(o.get(key).is_some(), "{key} on a fixed base");
        }
        assert_eq!(
            floats(&o["com"]),
            r.center_of_mass(q).iter().copied().collect::<Vec<f64>>()
        );
        assert_eq!(
            floats(&o["centroidal_map"]),
            columns(&row_major(&r.centroidal_map(q)), &perm)
        );
    }
    // `--base fixed` on a fixed robot is the same command.
    let fixed = json_of(
        &[&args[..], &["--base", "fixed"]].concat(),
        &input(&model, &states, &perm),
    );
    assert_eq!(fixed, out);
}

/// A wrong length names the sample, the field, the expected and the given
/// lengths and the layout.
#[test]
fn a_wrong_length_on_a_moving_base_is_one_line() {
    let model = model("robots/extra/base/g1_legs.urdf");
    let [q, v, a, _] = state(&model, 1);
    let good = json!({"q": q, "qd": v, "qdd": a});
    let args = [
        "eval",
        "robots/extra/base/g1_legs.urdf",
        "--ee",
        "pelvis",
        "--input",
        "-",
    ];
    let short_q = json!({"q": &q[..18], "qd": v, "qdd": a});
    assert_error(
        &args,
        &json!({"samples": [good, good, good, short_q]}).to_string(),
        "<stdin>: samples[3].q has 18 numbers; a floating base with 12 joints needs 19 (x, y, z, qx, qy, qz, qw, then the joints)",
    );
    // The joint count, 12, as a velocity: one short of the base's 6 + 12.
    let q_sized_qd = json!({"q": q, "qd": &q[..12], "qdd": a});
    assert_error(
        &args,
        &json!({"samples": [q_sized_qd]}).to_string(),
        "<stdin>: samples[0].qd has 12 numbers; a floating base with 12 joints needs 18 (vx, vy, vz, wx, wy, wz, then the joints)",
    );
    let long_tau = json!({"q": q, "qd": v, "qdd": a, "tau": q});
    assert_error(
        &args,
        &json!({"samples": [good, long_tau]}).to_string(),
        "<stdin>: samples[1].tau has 19 numbers; a floating base with 12 joints needs 18 (vx, vy, vz, wx, wy, wz, then the joints)",
    );
    // The fixed-base q of the UR5 with --base planar.
    assert_error(
        &[
            "eval",
            "robots/ur5.urdf",
            "--ee",
            "tool0",
            "--base",
            "planar",
            "--input",
            "-",
        ],
        &json!({"samples": [{"q": vec![0.0; 6], "qd": vec![0.0; 9], "qdd": vec![0.0; 9]}]})
            .to_string(),
        "<stdin>: samples[0].q has 6 numbers; a planar base with 6 joints needs 9 (x, y, theta, then the joints)",
    );
}

/// A base option on a URDF whose root joint is already floating is the
/// model's error, on every command that takes `--base`.
#[test]
fn a_base_option_on_a_floating_urdf_joint_is_refused() {
    let g1 = "robots/extra/base/g1_legs.urdf";
    let message = "robots/extra/base/g1_legs.urdf: base planar given, but the URDF's root joint \"base_floating\" is already floating; drop the base option";
    let ee = ["--ee", "pelvis"];
    let input = r#"{"samples": []}"#;
    for args in [
        vec!["eval", g1, "--input", "-"],
        vec!["check", g1, "--samples", "1"],
        vec!["stats", g1],
        vec!["gen", g1],
        vec!["identify", g1, "--input", "-"],
    ] {
        let args = [&args[..], &ee, &["--base", "planar"]].concat();
        assert_error(&args, input, message);
    }
    assert_error(&["info", g1, "--base", "planar"], "", message);
    assert_error_contains(
        &["info", g1, "--base", "fixed"],
        "",
        "base fixed given, but the URDF's root joint \"base_floating\" is already floating",
    );
    assert_error_contains(
        &[
            "eval",
            "robots/ur5.urdf",
            "--ee",
            "tool0",
            "--base",
            "rolling",
            "--input",
            "-",
        ],
        input,
        "invalid value 'rolling' for '--base <BASE>': unknown base \"rolling\" (fixed, floating or planar)",
    );
}

/// `identify` is fixed-base only: a floating URDF joint or a moving
/// `--base` is one line, before the input is read.
#[test]
fn identify_refuses_a_moving_base() {
    assert_error(
        &[
            "identify",
            "robots/extra/base/g1_legs.urdf",
            "--ee",
            "pelvis",
            "--input",
            "-",
        ],
        "",
        "robots/extra/base/g1_legs.urdf: identify needs a fixed base, but the URDF's root joint \"base_floating\" is floating (its regressor, τ = Y π, is fixed-base only)",
    );
    for base in ["floating", "planar"] {
        assert_error(
            &[
                "identify",
                "robots/ur5.urdf",
                "--ee",
                "tool0",
                "--base",
                base,
                "--input",
                "-",
            ],
            "",
            &format!(
                "robots/ur5.urdf: identify needs a fixed base, not --base {base} (its regressor, τ = Y π, is fixed-base only)"
            ),
        );
    }
}

/// `info --base` adds the base's layout; every robot has a `base`.
#[test]
fn info_reports_the_base() {
    let info = json_of(&["info", "robots/ur5.urdf", "--base", "floating"], "");
    let model = model("robots/ur5.urdf")
        .with_base(BaseKind::Floating)
        .unwrap();
    assert_eq!(
        info["base"],
        json!({"kind": "floating", "joint": null, "nq": 13, "nv": 12,
               "configuration_names": model.configuration_names(),
               "velocity_names": model.velocity_names()})
    );
    assert_eq!(info["dof"], 6);
    let g1 = json_of(&["info", "robots/extra/base/g1_legs.urdf"], "");
    assert_eq!(g1["base"]["kind"], "floating");
    assert_eq!(g1["base"]["joint"], "base_floating");
    assert_eq!(g1["base"]["configuration_names"][6], "base_floating.qw");
    let fixed = json_of(&["info", "robots/ur5.urdf"], "");
    assert_eq!(fixed["base"]["kind"], "fixed");
    assert_eq!(fixed["base"]["nq"], 6);
}

/// `stats --base` counts the functions of the moving base: those of
/// `kinodyn gen --base` (the centroidal group by default, no derivatives).
#[test]
fn stats_counts_the_moving_base_functions() {
    let stats = json_of(
        &[
            "stats",
            "robots/ur5.urdf",
            "--ee",
            "tool0",
            "--base",
            "floating",
            "--json",
        ],
        "",
    );
    assert_eq!(
        (&stats["base"], &stats["nq"], &stats["nv"]),
        (&json!("floating"), &json!(13), &json!(12))
    );
    let names: Vec<&str> = stats["functions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["name"].as_str().unwrap())
        .collect();
    let expected: Vec<&str> = kinodyn_codegen::functions::Kind::defaults_for(BaseKind::Floating)
        .iter()
        .map(|k| k.name())
        .collect();
    assert_eq!(names, expected);
    assert!(names.contains(&"centroidal_map") && !names.contains(&"gravity_derivatives"));
    // The counts are the generator's on the floating UR5, not the fixed one's.
    let model = model("robots/ur5.urdf");
    let mut spec = kinodyn_codegen::robot::RobotSpec::new("Ur5", "tool0");
    spec.base = Some(BaseKind::Floating);
    let text = std::fs::read_to_string(workspace().join("robots/ur5.urdf")).unwrap();
    let code = kinodyn_codegen::robot::generate(
        &model,
        &spec,
        &kinodyn_codegen::robot::UrdfEmbed::Inline(text),
    )
    .unwrap();
    for (f, counts) in stats["functions"]
        .as_array()
        .unwrap()
        .iter()
        .zip(&code.counts)
    {
        assert_eq!(f["total"].as_u64(), Some(counts.total() as u64), "{f}");
    }
    let fixed = json_of(&["stats", "robots/ur5.urdf", "--ee", "tool0", "--json"], "");
    assert_eq!(fixed["base"], "fixed");
    assert_ne!(
        fixed["functions"][0]["total"], stats["functions"][0]["total"],
        "fk counts the base's pose"
    );
    let table = kinodyn(&[
        "stats",
        "robots/ur5.urdf",
        "--ee",
        "tool0",
        "--base",
        "planar",
    ]);
    assert!(table.status.success(), "{}", stderr(&table));
    assert!(
        stdout(&table).starts_with(
            "robots/ur5.urdf: robot \"ur5\", 6 DoF on a planar base (q: 9 entries, v: 9), end effector \"tool0\"\n"
        ),
        "{}",
        stdout(&table)
    );
    // The functions a moving base cannot serve are the generator's error.
    assert_error_contains(
        &[
            "stats",
            "robots/ur5.urdf",
            "--ee",
            "tool0",
            "--base",
            "planar",
            "--functions",
            "regressor",
        ],
        "",
        "regressor not generated on a planar base yet",
    );
}

// ------------------------------------------- generated engine (compiles)

/// Both engines agree on the floating UR5 and the planar Panda (its URDF
/// joint), the joints reversed, with and without τ, on the keys the
/// generated engine gives: those of [`MOVING_KEYS`] and the derivatives
/// whose function the generator builds on a moving base (the registry's
/// `moving_base`; the reference gives every derivative).
#[test]
fn eval_generated_agrees_with_the_reference_on_moving_bases() {
    for (urdf, ee, base) in [
        ("robots/ur5.urdf", "tool0", Some(BaseKind::Floating)),
        (
            "robots/extra/base/panda_planar.urdf",
            "panda_hand_tcp",
            None,
        ),
    ] {
        let mut model = model(urdf);
        if let Some(kind) = base {
            model = model.with_base(kind).unwrap();
        }
        let states: Vec<[Vec<f64>; 4]> = (0..5).map(|k| state(&model, 10 + k)).collect();
        let perm: Vec<usize> = (0..model.dof()).rev().collect();
        let mut input: Value = serde_json::from_str(&input(&model, &states, &perm)).unwrap();
        input["samples"][1].as_object_mut().unwrap().remove("tau");
        let input = input.to_string();
        let mut args = vec!["eval", urdf, "--ee", ee, "--input", "-"];
        if let Some(kind) = base {
            args.extend(["--base", kind.name()]);
        }
        let reference = json_of(&args, &input);
        let generated = json_of(&[&args[..], &["--engine", "generated"]].concat(), &input);
        assert_eq!(generated["joint_names"], reference["joint_names"]);
        let (rs, gs) = (
            reference["samples"].as_array().unwrap(),
            generated["samples"].as_array().unwrap(),
        );
        assert_eq!(rs.len(), 5);
        let mut worst = 0.0f64;
        let with_tau =
            |k: usize, key: &str| k != 1 || !(key == "fd_qdd" || key.starts_with("dqdd"));
        for (k, (r, g)) in rs.iter().zip(gs).enumerate() {
            let expected: Vec<&str> = reference_keys()
                .into_iter()
                .filter(|&key| with_tau(k, key))
                .collect();
            assert_eq!(keys(r), sorted(&expected), "{urdf}: sample {k}");
            let generated_keys: Vec<&str> = MOVING_KEYS
                .iter()
                .copied()
                .chain(
                    DERIVATIVE_KEYS
                        .iter()
                        .filter(|(_, f)| Kind::from_name(f).unwrap().entry().moving_base)
                        .map(|(key, _)| *key),
                )
                .filter(|&key| with_tau(k, key))
                .collect();
            assert_eq!(keys(g), sorted(&generated_keys), "{urdf}: sample {k}");
            for key in generated_keys {
                let e = error(&floats(&g[key]), &floats(&r[key]));
                assert!(e <= 1e-10, "{urdf}: sample {k}: {key} off by {e:e}");
                worst = worst.max(e);
            }
        }
        eprintln!("{urdf} (generated vs reference): worst error {worst:.1e}");
    }
}

/// `check --base planar` compiles the generated planar robot and runs
/// `check_nq` on it, the centroidal functions included.
#[test]
fn check_passes_on_a_planar_base() {
    let out = kinodyn(&[
        "check",
        "robots/double_pendulum_continuous.urdf",
        "--ee",
        "link2",
        "--base",
        "planar",
        "--samples",
        "200",
    ]);
    let text = stdout(&out);
    assert_eq!(out.status.code(), Some(0), "{text}{}", stderr(&out));
    assert!(
        text.starts_with(
            "robots/double_pendulum_continuous.urdf: robot \"2dof_planar\", 2 DoF on a planar base, end effector \"link2\""
        ),
        "{text}"
    );
    for quantity in [
        "mass_matrix",
        "forward_dynamics",
        "center_of_mass",
        "centroidal_map",
    ] {
        assert!(text.contains(quantity), "{quantity} missing from {text}");
    }
    assert!(!text.contains("regressor"), "{text}");
    assert!(text.trim_end().ends_with("passed"), "{text}");
}
