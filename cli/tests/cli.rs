//! End-to-end tests of the `kinodyn` binary, run from the workspace root
//! (the path convention of `tests/corpus`).
//!
//! The generated-engine tests (`generated_*`, `check_*`) compile scratch
//! crates in release: the first one in a fresh target directory builds the
//! runtime and nalgebra once (about 25 s on 2 cores); the UR5 and double
//! pendulum crates then take a few seconds each and are cached afterwards.

mod common;

use std::path::{Path, PathBuf};

use common::*;

use serde::Deserialize;
use serde_json::{Value, json};

/// Relative error above 1, absolute below.
const TOLERANCE: f64 = 1e-9;

// ---------------------------------------------------------------- fixtures

#[derive(Deserialize)]
struct Urdf {
    content: String,
    content_locked: Option<String>,
}

#[derive(Deserialize, Clone)]
struct Sample {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    ee_pos: Vec<f64>,
    ee_rot: Vec<f64>,
    jacobian: Vec<f64>,
    jdot_qd: Vec<f64>,
    #[serde(rename = "H")]
    h: Vec<f64>,
    #[serde(rename = "C")]
    c: Vec<f64>,
    g: Vec<f64>,
    tau: Vec<f64>,
    aba_qdd: Vec<f64>,
    dtau_dq: Vec<f64>,
    dtau_dqd: Vec<f64>,
    dg_dq: Vec<f64>,
    dqdd_dq: Vec<f64>,
    dqdd_dqd: Vec<f64>,
    dqdd_dtau: Vec<f64>,
}

#[derive(Deserialize)]
struct Fixture {
    urdf: Urdf,
    ee_frame: String,
    joint_names: Vec<String>,
    gravity: [f64; 3],
    samples: Vec<Sample>,
}

/// Every fixture: (file stem, fixture, path of its URDF written to a temp dir).
fn fixtures() -> Vec<(String, Fixture, PathBuf)> {
    let dir = workspace().join("tests/fixtures/pinocchio");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    paths.sort();
    assert!(paths.len() >= 3, "fixtures missing in {}", dir.display());
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli-fixtures");
    std::fs::create_dir_all(&tmp).unwrap();
    paths
        .into_iter()
        .map(|p| {
            let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
            let fx: Fixture = serde_json::from_str(&std::fs::read_to_string(&p).unwrap())
                .unwrap_or_else(|e| panic!("{stem}: {e}"));
            let urdf = tmp.join(format!("{stem}.urdf"));
            let text = fx.urdf.content_locked.as_ref().unwrap_or(&fx.urdf.content);
            std::fs::write(&urdf, text).unwrap();
            (stem, fx, urdf)
        })
        .collect()
}

fn fixture(stem: &str) -> (Fixture, PathBuf) {
    let (_, fx, path) = fixtures().into_iter().find(|f| f.0 == stem).unwrap();
    (fx, path)
}

/// The fixture's joint order, reversed (so never the model order of a chain).
fn reversed(fx: &Fixture) -> Vec<usize> {
    (0..fx.joint_names.len()).rev().collect()
}

/// The eval input for the fixture's samples in the joint order `perm`
/// (`perm[k]` = fixture index of input joint `k`).
fn input_for(fx: &Fixture, perm: &[usize]) -> String {
    let pick = |v: &[f64]| perm.iter().map(|&i| v[i]).collect::<Vec<f64>>();
    let samples: Vec<Value> = fx
        .samples
        .iter()
        .map(|s| json!({"q": pick(&s.q), "qd": pick(&s.qd), "qdd": pick(&s.qdd), "tau": pick(&s.tau)}))
        .collect();
    let names: Vec<&str> = perm.iter().map(|&i| fx.joint_names[i].as_str()).collect();
    json!({"joint_names": names, "gravity": fx.gravity, "samples": samples}).to_string()
}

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

/// Compares an eval output (joint order `perm` of the fixture) with the
/// fixture; returns the worst error.
fn compare(name: &str, fx: &Fixture, perm: &[usize], out: &Value) -> f64 {
    let names: Vec<&str> = perm.iter().map(|&i| fx.joint_names[i].as_str()).collect();
    let out_names: Vec<&str> = out["joint_names"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert_eq!(out_names, names, "{name}: output joint order");
    let n = perm.len();
    let samples = out["samples"].as_array().unwrap();
    assert_eq!(samples.len(), fx.samples.len(), "{name}: sample count");
    let vector = |v: &[f64]| perm.iter().map(|&i| v[i]).collect::<Vec<f64>>();
    let square = |m: &[f64]| {
        perm.iter()
            .flat_map(|&r| perm.iter().map(move |&c| m[r * n + c]))
            .collect::<Vec<f64>>()
    };
    let mut worst = 0.0f64;
    for (k, (s, o)) in fx.samples.iter().zip(samples).enumerate() {
        let jacobian: Vec<f64> = (0..6)
            .flat_map(|r| perm.iter().map(move |&c| s.jacobian[r * n + c]))
            .collect();
        let truth: [(&str, Vec<f64>); 15] = [
            ("ee_pos", s.ee_pos.clone()),
            ("ee_rot", s.ee_rot.clone()),
            ("jacobian", jacobian),
            ("jdot_qd", s.jdot_qd.clone()),
            ("H", square(&s.h)),
            ("C", square(&s.c)),
            ("g", vector(&s.g)),
            ("tau", vector(&s.tau)),
            ("fd_qdd", vector(&s.aba_qdd)),
            ("dtau_dq", square(&s.dtau_dq)),
            ("dtau_dqd", square(&s.dtau_dqd)),
            ("dg_dq", square(&s.dg_dq)),
            ("dqdd_dq", square(&s.dqdd_dq)),
            ("dqdd_dqd", square(&s.dqdd_dqd)),
            ("dqdd_dtau", square(&s.dqdd_dtau)),
        ];
        for (key, want) in &truth {
            let e = error(&floats(&o[*key]), want);
            assert!(e <= TOLERANCE, "{name}: sample {k}: {key} off by {e:e}");
            worst = worst.max(e);
        }
    }
    worst
}

// ------------------------------------------------------------------- info

#[test]
fn info_describes_every_bundled_robot() {
    let mut urdfs: Vec<PathBuf> = ["robots", "robots/extra"]
        .iter()
        .flat_map(|d| std::fs::read_dir(workspace().join(d)).unwrap())
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    urdfs.sort();
    assert!(urdfs.len() >= 10);
    for path in urdfs {
        let model = kinodyn_model::Model::from_urdf_file(&path).unwrap();
        let info = json_of(&["info", path.to_str().unwrap()], "");
        let shown = path.display();
        assert_eq!(info["name"], model.name.as_str(), "{shown}");
        assert_eq!(info["dof"], model.dof(), "{shown}");
        assert_eq!(info["root_link"], model.root_link.as_str(), "{shown}");
        assert_eq!(info["joint_names"], json!(model.dof_names()), "{shown}");
        let joints = info["joints"].as_array().unwrap();
        assert_eq!(joints.len(), model.joints.len(), "{shown}");
        for (j, m) in joints.iter().zip(&model.joints) {
            assert_eq!(j["name"], m.name.as_str());
            assert_eq!(j["type"], m.kind.as_str());
            assert_eq!(j["child_link"], m.child_link.as_str());
            match m.limits {
                Some(l) => {
                    assert_eq!(j["limits"]["lower"].as_f64(), Some(l.lower));
                    assert_eq!(j["limits"]["upper"].as_f64(), Some(l.upper));
                }
                None => assert!(j["limits"].is_null()),
            }
            match &m.mimic {
                Some(target) => {
                    assert_eq!(j["mimic"]["joint"], target.as_str());
                    assert_eq!(j["mimic"]["multiplier"].as_f64(), Some(m.multiplier));
                }
                None => assert!(j.get("mimic").is_none()),
            }
        }
        let links: Vec<&str> = model.frames.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(info["links"], json!(links), "{shown}");
        assert_eq!(info["fixed_joints"], json!(model.fixed_joints), "{shown}");
    }
}

#[test]
fn info_of_the_double_pendulum() {
    let info = json_of(&["info", "robots/double_pendulum_continuous.urdf"], "");
    assert_eq!(info["dof"], 2);
    assert_eq!(info["joints"][0]["type"], "continuous");
    assert_eq!(info["joints"][0]["parent"], Value::Null);
    assert_eq!(info["joints"][1]["parent"], "joint1");
    assert_eq!(info["joints"][1]["axis"], json!([1.0, 0.0, 0.0]));
}

// -------------------------------------------------------- eval, reference

#[test]
fn eval_reference_matches_every_pinocchio_fixture_in_permuted_order() {
    let all = fixtures();
    for (stem, fx, urdf) in &all {
        let perm = reversed(fx);
        let input = input_for(fx, &perm);
        let out = json_of(
            &[
                "eval",
                urdf.to_str().unwrap(),
                "--ee",
                &fx.ee_frame,
                "--input",
                "-",
            ],
            &input,
        );
        let worst = compare(stem, fx, &perm, &out);
        eprintln!("{stem}: worst error {worst:.1e}");
    }
}

#[test]
fn eval_reference_in_fixture_order_from_a_file() {
    let (fx, urdf) = fixture("kinova_j2s6s200");
    let identity: Vec<usize> = (0..fx.joint_names.len()).collect();
    let file = Path::new(env!("CARGO_TARGET_TMPDIR")).join("kinova-input.json");
    std::fs::write(&file, input_for(&fx, &identity)).unwrap();
    let out = json_of(
        &[
            "eval",
            urdf.to_str().unwrap(),
            "--ee",
            &fx.ee_frame,
            "--input",
            file.to_str().unwrap(),
            "--engine",
            "reference",
        ],
        "",
    );
    compare("kinova_j2s6s200", &fx, &identity, &out);
}

/// A UR5 sample in model order with gravity `g` (or none).
fn ur5_input(gravity: Option<[f64; 3]>, with_tau: bool) -> String {
    let mut sample = json!({
        "q": [0.3, -1.1, 0.7, 0.2, -0.5, 1.3],
        "qd": [0.5, -0.2, 0.1, 0.9, -0.4, 0.3],
        "qdd": [0.1, 0.2, -0.3, 0.4, -0.5, 0.6],
    });
    if with_tau {
        sample["tau"] = json!([1.0, -2.0, 3.0, -0.5, 0.25, 0.1]);
    }
    let mut input = json!({"samples": [sample]});
    if let Some(g) = gravity {
        input["gravity"] = json!(g);
    }
    input.to_string()
}

#[test]
fn eval_honours_gravity() {
    let model = kinodyn_model::Model::from_urdf_file(workspace().join("robots/ur5.urdf")).unwrap();
    let q = [0.3, -1.1, 0.7, 0.2, -0.5, 1.3];
    let qd = [0.5, -0.2, 0.1, 0.9, -0.4, 0.3];
    let qdd = [0.1, 0.2, -0.3, 0.4, -0.5, 0.6];
    let args = ["eval", "robots/ur5.urdf", "--ee", "tool0", "--input", "-"];
    for gravity in [[0.0, 0.0, -9.81], [0.0, 0.0, 0.0], [1.5, -2.0, 3.25]] {
        let out = json_of(&args, &ur5_input(Some(gravity), false));
        let mut reference = kinodyn::Reference::new(&model);
        reference.set_gravity(gravity);
        let s = &out["samples"][0];
        let g = reference.gravity(&q);
        assert_eq!(floats(&s["g"]), g.as_slice(), "g with gravity {gravity:?}");
        let tau = reference.inverse_dynamics(&q, &qd, &qdd);
        assert_eq!(
            floats(&s["tau"]),
            tau.as_slice(),
            "tau with gravity {gravity:?}"
        );
        if gravity == [0.0; 3] {
            assert!(floats(&s["g"]).iter().all(|&x| x == 0.0));
        }
    }
    // No gravity key: the standard one.
    let default = json_of(&args, &ur5_input(None, false));
    let standard = json_of(&args, &ur5_input(Some([0.0, 0.0, -9.81]), false));
    assert_eq!(default, standard);
}

#[test]
fn eval_without_joint_names_uses_model_order_and_tau_is_optional() {
    let args = ["eval", "robots/ur5.urdf", "--ee", "tool0", "--input", "-"];
    let out = json_of(&args, &ur5_input(None, false));
    let model = kinodyn_model::Model::from_urdf_file(workspace().join("robots/ur5.urdf")).unwrap();
    assert_eq!(out["joint_names"], json!(model.dof_names()));
    let s = &out["samples"][0];
    assert!(s.get("fd_qdd").is_none(), "fd_qdd without tau");
    for (key, len) in [
        ("ee_pos", 3),
        ("ee_rot", 9),
        ("jacobian", 36),
        ("jdot_qd", 6),
        ("H", 36),
        ("C", 36),
        ("g", 6),
        ("tau", 6),
    ] {
        assert_eq!(floats(&s[key]).len(), len, "{key}");
    }
    let with_tau = json_of(&args, &ur5_input(None, true));
    assert_eq!(floats(&with_tau["samples"][0]["fd_qdd"]).len(), 6);
    let empty = json_of(&args, r#"{"samples": []}"#);
    assert_eq!(empty["samples"], json!([]));
}

#[test]
fn eval_output_round_trips_exactly() {
    // The reference's numbers, printed and parsed back, are the same bits.
    let model =
        kinodyn_model::Model::from_urdf_file(workspace().join("robots/panda.urdf")).unwrap();
    let q = [0.1234567890123, -0.5, 0.3, -2.0, 0.25, 1.9, -0.7];
    let zero = [0.0; 7];
    let input = json!({"samples": [{"q": q, "qd": zero, "qdd": zero}]}).to_string();
    let out = json_of(
        &[
            "eval",
            "robots/panda.urdf",
            "--ee",
            "panda_hand_tcp",
            "--input",
            "-",
        ],
        &input,
    );
    let mut reference = kinodyn::Reference::new(&model);
    let h = reference.mass_matrix(&q);
    let printed = floats(&out["samples"][0]["H"]);
    for r in 0..7 {
        for c in 0..7 {
            assert_eq!(printed[r * 7 + c].to_bits(), h[(r, c)].to_bits());
        }
    }
}

// ------------------------------------------------------------ bad input

#[test]
fn every_bad_corpus_robot_is_one_error_line() {
    let dir = workspace().join("tests/corpus/bad");
    let mut count = 0;
    let mut entries: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    entries.sort();
    for path in entries {
        let name = path.file_name().unwrap().to_str().unwrap();
        let relative = format!("tests/corpus/bad/{name}");
        let expected = std::fs::read_to_string(path.with_extension("err")).unwrap();
        let expected = expected.trim_end_matches('\n');
        assert_error(&["info", &relative], "", expected);
        count += 1;
    }
    assert!(count >= 40, "only {count} bad robots");
    // The other commands report the same line.
    let cycle = std::fs::read_to_string(dir.join("cycle.err")).unwrap();
    let cycle = cycle.trim_end_matches('\n');
    let path = "tests/corpus/bad/cycle.urdf";
    assert_error(&["gen", path, "--ee", "a"], "", cycle);
    assert_error(&["stats", path, "--ee", "a"], "", cycle);
    assert_error(&["check", path, "--ee", "a"], "", cycle);
    assert_error(
        &[
            "eval",
            path,
            "--ee",
            "a",
            "--input",
            "-",
            "--engine",
            "generated",
        ],
        "{}",
        cycle,
    );
}

#[test]
fn bad_input_files_name_the_problem() {
    let eval = ["eval", "robots/ur5.urdf", "--ee", "tool0", "--input", "-"];
    let sample = r#"{"q": [0,0,0,0,0,0], "qd": [0,0,0,0,0,0], "qdd": [0,0,0,0,0,0]}"#;
    assert_error_contains(
        &eval,
        "{\"samples\": [",
        "<stdin>: bad JSON: EOF while parsing",
    );
    assert_error(
        &eval,
        "not json",
        "<stdin>: bad JSON: expected ident at line 1 column 2",
    );
    assert_error(
        &eval,
        "[1, 2]",
        "<stdin>: expected a JSON object {\"samples\": [...]}, found an array",
    );
    assert_error(&eval, "{}", "<stdin>: \"samples\" is missing");
    assert_error(
        &eval,
        r#"{"samples": [{"q": [0,0,0,0,0], "qd": [0,0,0,0,0,0], "qdd": [0,0,0,0,0,0]}]}"#,
        "<stdin>: samples[0].q has 5 numbers, the robot has 6 DoFs",
    );
    assert_error(
        &eval,
        &format!(
            r#"{{"samples": [{sample}, {{"q": [0,0,0,0,0,0], "qd": [0,0,0,0,0,0], "qdd": [0,0,0,0,0,0], "tau": [1]}}]}}"#
        ),
        "<stdin>: samples[1].tau has 1 numbers, the robot has 6 DoFs",
    );
    assert_error(
        &eval,
        r#"{"samples": [{"q": [0,0,0,0,0,"x"], "qd": [0,0,0,0,0,0], "qdd": [0,0,0,0,0,0]}]}"#,
        "<stdin>: samples[0].q[5] is not a number but a string",
    );
    assert_error(
        &eval,
        r#"{"samples": [{"q": [0,0,0,0,0,0], "qdd": [0,0,0,0,0,0]}]}"#,
        "<stdin>: samples[0].qd is missing",
    );
    assert_error(
        &eval,
        &format!(r#"{{"gravity": [0, -9.81], "samples": [{sample}]}}"#),
        "<stdin>: gravity has 2 numbers, expected 3",
    );
    let names = |list: &str| format!(r#"{{"joint_names": [{list}], "samples": [{sample}]}}"#);
    assert_error(
        &eval,
        &names(
            r#""shoulder_pan_joint", "shoulder_lift_joint", "elbow", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint""#,
        ),
        "<stdin>: joint_names[2]: no moving joint named \"elbow\"; did you mean \"elbow_joint\"?",
    );
    assert_error(
        &eval,
        &names(r#""shoulder_pan_joint", "shoulder_pan_joint""#),
        "<stdin>: joint_names[1]: \"shoulder_pan_joint\" is already joint_names[0]",
    );
    assert_error(
        &eval,
        &names(r#""wrist_3_joint", "wrist_2_joint", "wrist_1_joint", "elbow_joint""#),
        "<stdin>: joint_names lacks \"shoulder_pan_joint\", \"shoulder_lift_joint\" (the robot has 6 DoFs)",
    );
    assert_error(
        &eval,
        &names(r#""world_joint""#),
        "<stdin>: joint_names[0]: joint \"world_joint\" is fixed and has no DoF",
    );
    assert_error(
        &[
            "eval",
            "robots/extra/panda_mimic.urdf",
            "--ee",
            "panda_hand",
            "--input",
            "-",
        ],
        r#"{"joint_names": ["panda_finger_joint2"], "samples": []}"#,
        "<stdin>: joint_names[0]: joint \"panda_finger_joint2\" is a mimic of \"panda_finger_joint1\" and has no DoF of its own",
    );
    assert_error_contains(
        &[
            "eval",
            "robots/ur5.urdf",
            "--ee",
            "tool0",
            "--input",
            "no/such/input.json",
        ],
        "",
        "no/such/input.json: cannot read the input file: ",
    );
}

#[test]
fn bad_command_lines_are_one_error_line() {
    assert_error(
        &["eval", "robots/ur5.urdf", "--ee", "tool", "--input", "-"],
        "{}",
        "robots/ur5.urdf: no link named \"tool\"; did you mean \"tool0\"?",
    );
    assert_error(
        &["gen", "robots/ur5.urdf", "--ee", "wrist3_link"],
        "",
        "robots/ur5.urdf: no link named \"wrist3_link\"; did you mean \"wrist_3_link\", \"wrist_1_link\", \"wrist_2_link\"?",
    );
    assert_error_contains(
        &["info", "robots/no-such-robot.urdf"],
        "",
        "robots/no-such-robot.urdf: cannot read the file: ",
    );
    assert_error_contains(
        &["eval", "robots/ur5.urdf", "--input", "-"],
        "{}",
        "the following required arguments were not provided: --ee <LINK>",
    );
    assert_error_contains(
        &[
            "gen",
            "robots/ur5.urdf",
            "--ee",
            "tool0",
            "--gravity",
            "0,0",
        ],
        "",
        "invalid value '0,0' for '--gravity <X,Y,Z>': expected three comma-separated numbers",
    );
    assert_error_contains(
        &[
            "gen",
            "robots/ur5.urdf",
            "--ee",
            "tool0",
            "--gravity",
            "0,0,up",
        ],
        "",
        "\"up\" is not a finite number",
    );
    assert_error_contains(
        &[
            "gen",
            "robots/ur5.urdf",
            "--ee",
            "tool0",
            "--functions",
            "fk,hessian",
        ],
        "",
        "unknown function \"hessian\"",
    );
    assert_error_contains(
        &[
            "gen",
            "robots/ur5.urdf",
            "--ee",
            "tool0",
            "--name",
            "my-robot",
        ],
        "",
        "is not a valid Rust type name",
    );
    assert_error_contains(
        &[
            "eval",
            "robots/ur5.urdf",
            "--ee",
            "tool0",
            "--input",
            "-",
            "--engine",
            "gpu",
        ],
        "",
        "invalid value 'gpu' for '--engine <ENGINE>'",
    );
    assert_error(
        &[
            "check",
            "robots/ur5.urdf",
            "--ee",
            "tool0",
            "--samples",
            "0",
        ],
        "",
        "--samples must be at least 1",
    );
    assert_error_contains(&["frobnicate"], "", "unrecognized subcommand 'frobnicate'");
    assert_error_contains(&[], "", "a command is required");
    let help = kinodyn(&["--help"]);
    assert!(help.status.success());
    assert!(stdout(&help).contains("eval"));
}

// -------------------------------------------------------------- gen, stats

#[test]
fn gen_is_deterministic_and_honours_its_options() {
    let args = ["gen", "robots/ur5.urdf", "--ee", "tool0"];
    let first = kinodyn(&args);
    let second = kinodyn(&args);
    assert!(first.status.success(), "{}", stderr(&first));
    assert_eq!(first.stdout, second.stdout, "two generations differ");
    let text = stdout(&first);
    assert!(text.starts_with("// Generated by kinodyn-codegen"));
    assert!(text.contains("pub struct Ur5;"));
    assert!(text.contains("impl ::kinodyn::Robot<6> for Ur5"));

    let file = Path::new(env!("CARGO_TARGET_TMPDIR")).join("ur5_gen.rs");
    let out = kinodyn(&[
        "gen",
        "robots/ur5.urdf",
        "--ee",
        "tool0",
        "-o",
        file.to_str().unwrap(),
    ]);
    assert!(out.status.success() && out.stdout.is_empty());
    assert_eq!(std::fs::read(&file).unwrap(), first.stdout);
    let dash = kinodyn(&["gen", "robots/ur5.urdf", "--ee", "tool0", "-o", "-"]);
    assert_eq!(dash.stdout, first.stdout);

    let some = stdout(&kinodyn(&[
        "gen",
        "robots/ur5.urdf",
        "--ee",
        "tool0",
        "--name",
        "Arm",
        "--gravity=0,-9.81,0",
        "--functions",
        "fk,gravity",
    ]));
    assert!(some.contains("pub struct Arm;"));
    assert!(some.contains("pub fn fk(") && some.contains("pub fn gravity("));
    assert!(!some.contains("pub fn mass_matrix("));
    assert!(
        some.contains("pub const GRAVITY: [f64; 3] = [0.0, -9.81, 0.0];"),
        "{some}"
    );
}

/// `gen` with `--task`, `--constraint` and `--control` emits exactly what the
/// Builder (and so the macro) emits for the same options; only the source
/// path and the Builder's rebuild tracking differ.
#[test]
fn gen_takes_the_task_space_options_of_the_macro() {
    use kinodyn_codegen::control::Law;
    use kinodyn_codegen::task::TaskKind;
    let out = kinodyn(&[
        "gen",
        "robots/ur5.urdf",
        "--ee",
        "tool0",
        "--task",
        "position",
        "--constraint",
        r#"elbow_height = pos("forearm_link").z"#,
        "--constraint",
        "wrist=q[4] * 0.5",
        "--control",
        "clik,task_priority",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let ours = stdout(&out);
    for f in [
        "task",
        "task_jacobian",
        "task_jdot_qd",
        "clik",
        "task_priority",
    ] {
        assert!(ours.contains(&format!("pub fn {f}(")), "no {f}");
    }
    assert!(!ours.contains("pub fn decoupling("));
    assert!(ours.contains("pub fn task_jacobian(q: &[f64; 6]) -> [[f64; 6]; 5]"));
    let builder = kinodyn_codegen::Builder::new(workspace().join("robots/ur5.urdf"))
        .name("Ur5")
        .end_effector("tool0")
        .task(TaskKind::Position)
        .constraint("elbow_height", r#"pos("forearm_link").z"#)
        .constraint("wrist", "q[4] * 0.5")
        .control(&[Law::Clik, Law::TaskPriority])
        .source()
        .unwrap();
    let after = |text: &str, marker: &str| -> String {
        let at = text.find(marker).unwrap_or_else(|| panic!("no {marker}"));
        let rest = &text[at..];
        rest[rest.find('\n').unwrap()..].to_string()
    };
    assert_eq!(
        after(&ours, "pub const URDF_PATH"),
        after(&builder, "include_bytes!("),
        "gen and the Builder differ"
    );

    // `--control all` is every law; any of the three options alone adds the
    // task functions (pose by default); groups and laws combine.
    let all = stdout(&kinodyn(&[
        "gen",
        "robots/panda.urdf",
        "--ee",
        "panda_hand_tcp",
        "--functions",
        "kinematics,energy",
        "--control",
        "all",
    ]));
    for law in Law::ALL {
        assert!(all.contains(&format!("pub fn {}(", law.name())), "{law:?}");
    }
    assert!(all.contains("pub fn kinetic_energy(") && all.contains("pub fn fk("));
    assert!(!all.contains("pub fn mass_matrix("));
    let task = stdout(&kinodyn(&[
        "gen",
        "robots/panda.urdf",
        "--ee",
        "panda_hand_tcp",
        "--constraint",
        r#"elbow=pos("panda_link4").y"#,
    ]));
    assert!(task.contains("pub fn task_jacobian(q: &[f64; 7]) -> [[f64; 7]; 7]"));
    assert!(!task.contains("pub fn clik("));
}

/// Bad task-space values: one error line naming the flag and what is
/// wrong, exit status 2; the constraint expressions are checked by codegen,
/// as the macro's, and every defect is on the line.
#[test]
fn gen_refuses_bad_task_space_values_naming_the_flag() {
    let ur5 = |extra: &[&str]| {
        let mut args = vec!["gen", "robots/ur5.urdf", "--ee", "tool0"];
        args.extend_from_slice(extra);
        kinodyn(&args)
    };
    let cases: &[(&[&str], &str)] = &[
        (
            &["--task", "poses"],
            "error: invalid value 'poses' for '--task <TASK>': unknown task \"poses\"; did you mean \"pose\"?",
        ),
        (
            &["--constraint", "q[0]"],
            "error: invalid value 'q[0]' for '--constraint <NAME=EXPR>': expected NAME=EXPR",
        ),
        (&["--constraint", "a="], "the expression after `=` is empty"),
        (
            &["--control", "clik,clk"],
            "error: invalid value 'clik,clk' for '--control <LIST>': unknown control law \"clk\"; did you mean \"clik\"?",
        ),
        (&["--control", "all,clik"], "give it alone (--control all)"),
        (&["--control", ""], "no law named"),
        (
            &[
                "--task",
                "position",
                "--constraint",
                r#"elbow=pos("forearm_lnk").z"#,
            ],
            "error: invalid value 'elbow=pos(\"forearm_lnk\").z' for '--constraint <NAME=EXPR>': robots/ur5.urdf: constraint `elbow`: no link named \"forearm_lnk\"; did you mean \"forearm_link\"",
        ),
        (
            &["--task", "position", "--constraint", "a=q[6]"],
            "for '--constraint <NAME=EXPR>': robots/ur5.urdf: constraint `a`: index 6 is out of range 0..6",
        ),
        (
            &["--task", "position", "--constraint", "a=q[0] ** 2"],
            "for '--constraint <NAME=EXPR>': robots/ur5.urdf: constraint `a`: expected a number",
        ),
        (
            &["--task", "position", "--constraint", "2nd=q[0]"],
            "error: invalid value '2nd=q[0]' for '--constraint <NAME=EXPR>': robots/ur5.urdf: `2nd` is not a valid constraint name",
        ),
        (
            &[
                "--task",
                "position",
                "--constraint",
                "a=q[0]",
                "--constraint",
                "a=q[1]",
            ],
            "error: invalid value 'a=q[1]' for '--constraint <NAME=EXPR>': robots/ur5.urdf: duplicate constraint name `a`",
        ),
        // The default pose task leaves the 6-DoF UR5 no room.
        (
            &["--constraint", "a=q[0]"],
            "error: invalid value 'a=q[0]' for '--constraint <NAME=EXPR>': robots/ur5.urdf: too many constraints: 1 declared, but a pose task (m = 6)",
        ),
    ];
    for (extra, part) in cases {
        let out = ur5(extra);
        assert!(out.stdout.is_empty(), "{extra:?}");
        assert_one_error(&out, part);
    }
    // Two defects on one line, in declaration order.
    let out = ur5(&[
        "--task",
        "position",
        "--constraint",
        r#"elbow=pos("forearm_lnk").z"#,
        "--constraint",
        "b=q[0]",
        "--constraint",
        "c=q[1]",
        "--constraint",
        "d=q[2]",
    ]);
    assert_one_error(&out, "no link named \"forearm_lnk\"");
    assert_one_error(
        &out,
        "; invalid value 'd=q[2]' for '--constraint <NAME=EXPR>': robots/ur5.urdf: too many constraints: 4 declared",
    );
    // A task the robot cannot hold names --task.
    let out = kinodyn(&[
        "gen",
        "robots/double_pendulum_continuous.urdf",
        "--ee",
        "link2",
        "--control",
        "clik",
    ]);
    assert_one_error(
        &out,
        "error: '--task <TASK>' (default pose): robots/double_pendulum_continuous.urdf: a pose task has m = 6 rows, more than the robot's n = 2",
    );
    let out = kinodyn(&[
        "gen",
        "robots/double_pendulum_continuous.urdf",
        "--ee",
        "link2",
        "--task",
        "position",
    ]);
    assert_one_error(&out, "error: invalid value 'position' for '--task <TASK>'");
}

#[test]
fn stats_counts_every_function() {
    let stats = json_of(&["stats", "robots/ur5.urdf", "--ee", "tool0", "--json"], "");
    assert_eq!(stats["dof"], 6);
    let functions = stats["functions"].as_array().unwrap();
    let names: Vec<&str> = functions
        .iter()
        .map(|f| f["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "fk",
            "jacobian",
            "fk_jacobian",
            "jdot_qd",
            "mass_matrix",
            "coriolis",
            "gravity",
            "inverse_dynamics",
            "nonlinear_effects",
            "forward_dynamics",
            "kinetic_energy",
            "potential_energy"
        ]
    );
    for f in functions {
        let sum: u64 = ["add", "mul", "div", "sqrt", "sin_cos"]
            .iter()
            .map(|k| f[*k].as_u64().unwrap())
            .sum();
        assert_eq!(f["total"].as_u64(), Some(sum));
        assert!(sum > 0 && f["lines"].as_u64().unwrap() > 0, "{f}");
        // Each mul_add is one add and one mul; FMA shortens the path.
        let get = |k: &str| f[k].as_u64().unwrap();
        assert!(get("mul_add") <= get("add").min(get("mul")), "{f}");
        assert!(get("critical_path_fma") <= get("critical_path"), "{f}");
        assert!(get("critical_path") > 0, "{f}");
    }
    assert!(stats["lines"].as_u64().unwrap() > 100);
    assert!(stats["generation_seconds"].as_f64().unwrap() >= 0.0);
    let table = kinodyn(&["stats", "robots/ur5.urdf", "--ee", "tool0"]);
    assert!(table.status.success());
    assert!(stdout(&table).contains("inverse_dynamics"));
}

/// `stats` on a robot too large to unroll its quadratic functions: those
/// are marked looped, without counts (they are not straight-line code);
/// the kinematics, unrolled, keep theirs.
#[test]
fn stats_marks_looped_functions() {
    let stats = json_of(
        &[
            "stats",
            "tests/fixtures/looped/chain60.urdf",
            "--ee",
            "fixed_link62",
            "--functions",
            "fk,mass_matrix,centroidal_map",
            "--json",
        ],
        "",
    );
    let functions = stats["functions"].as_array().unwrap();
    let of = |name: &str| functions.iter().find(|f| f["name"] == name).unwrap();
    assert_eq!(of("fk")["emission"], "unrolled");
    assert!(of("fk")["total"].as_u64().unwrap() > 1000);
    for name in ["mass_matrix", "centroidal_map"] {
        let f = of(name);
        assert_eq!(f["emission"], "looped", "{f}");
        assert!(f["total"].is_null() && f["critical_path"].is_null(), "{f}");
        assert!(f["lines"].as_u64().unwrap() > 100, "{f}");
    }
}

// ------------------------------------------- generated engine (compiles)

#[test]
fn generated_engine_matches_pinocchio_on_double_pendulum_and_ur5() {
    for stem in ["double_pendulum_continuous", "ur5"] {
        let (fx, urdf) = fixture(stem);
        let perm = reversed(&fx);
        let out = json_of(
            &[
                "eval",
                urdf.to_str().unwrap(),
                "--ee",
                &fx.ee_frame,
                "--input",
                "-",
                "--engine",
                "generated",
            ],
            &input_for(&fx, &perm),
        );
        let worst = compare(stem, &fx, &perm, &out);
        eprintln!("{stem} (generated): worst error {worst:.1e}");
    }
}

#[test]
fn generated_engine_compiles_exactly_the_gen_output() {
    let args = [
        "-v",
        "eval",
        "robots/ur5.urdf",
        "--ee",
        "tool0",
        "--input",
        "-",
        "--engine",
        "generated",
    ];
    let out = kinodyn_with(&args, &ur5_input(None, true));
    assert!(out.status.success(), "{}", stderr(&out));
    let err = stderr(&out);
    let dir = err
        .lines()
        .find_map(|l| l.strip_prefix("kinodyn: scratch crate "))
        .unwrap_or_else(|| panic!("no scratch crate in {err}"));
    let compiled = std::fs::read_to_string(Path::new(dir).join("src/robot.rs")).unwrap();
    let generated = kinodyn(&[
        "gen",
        "robots/ur5.urdf",
        "--ee",
        "tool0",
        "--name",
        "ScratchRobot",
        "--functions",
        "kinematics,dynamics,energy,derivatives,identification,centroidal",
    ]);
    assert_eq!(stdout(&generated), compiled);
    // A second run uses the cached build.
    let again = kinodyn_with(&args, &ur5_input(None, true));
    assert!(
        stderr(&again).contains("kinodyn: using the cached build"),
        "{}",
        stderr(&again)
    );
    assert_eq!(again.stdout, out.stdout);
    // And agrees with the reference engine.
    let reference = json_of(
        &["eval", "robots/ur5.urdf", "--ee", "tool0", "--input", "-"],
        &ur5_input(None, true),
    );
    let generated: Value = serde_json::from_str(&stdout(&out)).unwrap();
    for key in [
        "ee_pos",
        "ee_rot",
        "jacobian",
        "jdot_qd",
        "H",
        "C",
        "g",
        "tau",
        "fd_qdd",
        "dtau_dq",
        "dtau_dqd",
        "dg_dq",
        "dqdd_dq",
        "dqdd_dqd",
        "dqdd_dtau",
        "regressor",
        "com",
        "centroidal_map",
    ] {
        let e = error(
            &floats(&generated["samples"][0][key]),
            &floats(&reference["samples"][0][key]),
        );
        assert!(e <= 1e-10, "{key}: {e:e}");
    }
}

#[test]
fn generated_engine_bakes_in_the_input_gravity() {
    let args = [
        "eval",
        "robots/double_pendulum_continuous.urdf",
        "--ee",
        "link2",
        "--input",
        "-",
    ];
    let input = json!({"gravity": [0.0, 4.0, -2.0], "samples": [
        {"q": [0.3, -0.8], "qd": [0.4, 1.1], "qdd": [-0.2, 0.5], "tau": [0.1, -0.3]}]})
    .to_string();
    let reference = json_of(&args, &input);
    let generated = json_of(&[&args[..], &["--engine", "generated"]].concat(), &input);
    for key in [
        "g",
        "tau",
        "fd_qdd",
        "dg_dq",
        "dtau_dq",
        "dqdd_dq",
        "dqdd_dtau",
    ] {
        let e = error(
            &floats(&generated["samples"][0][key]),
            &floats(&reference["samples"][0][key]),
        );
        assert!(e <= 1e-12, "{key}: {e:e}");
    }
}

#[test]
fn check_passes_on_ur5_and_fails_at_zero_tolerance() {
    let out = kinodyn(&["check", "robots/ur5.urdf", "--ee", "tool0"]);
    let text = stdout(&out);
    assert_eq!(out.status.code(), Some(0), "{text}{}", stderr(&out));
    assert!(text.contains("1000 samples"), "{text}");
    for quantity in [
        "fk.position",
        "jacobian",
        "mass_matrix",
        "coriolis",
        "forward_dynamics",
    ] {
        assert!(text.contains(quantity), "{quantity} missing from {text}");
    }
    assert!(text.trim_end().ends_with("passed"));
    let strict = kinodyn(&[
        "check",
        "robots/ur5.urdf",
        "--ee",
        "tool0",
        "--samples",
        "50",
        "--seed",
        "7",
        "--tolerance",
        "0",
    ]);
    assert_eq!(strict.status.code(), Some(1), "{}", stdout(&strict));
    assert!(stdout(&strict).contains("FAIL"));
}

#[test]
fn gen_scalar_f32_is_the_builders_f32_file() {
    let out = kinodyn(&[
        "gen",
        "robots/ur5.urdf",
        "--ee",
        "tool0",
        "--name",
        "Ur5",
        "--scalar",
        "f32",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let built = kinodyn_codegen::Builder::new(workspace().join("robots/ur5.urdf"))
        .name("Ur5")
        .end_effector("tool0")
        .scalar(kinodyn_codegen::robot::Scalar::F32)
        .source()
        .unwrap();
    let text = stdout(&out);
    assert!(text.contains("// Scalar: f32"), "header");
    assert!(text.contains("pub fn mass_matrix(q: &[f32; 6]) -> [[f32; 6]; 6]"));
    // The same functions and Robot impl (the files differ in how they
    // embed the URDF: inline here, tracked by path in the Builder's).
    let functions = |t: &str| -> String {
        let start = t.find("    pub fn fk(").expect("fk");
        let end = t.find("    fn model()").expect("model()");
        t[start..end].to_string()
    };
    assert!(
        functions(&text) == functions(&built),
        "gen --scalar f32 and the Builder differ"
    );
    let bad = kinodyn(&["gen", "robots/ur5.urdf", "--ee", "tool0", "--scalar", "f16"]);
    assert_one_error(&bad, "unknown scalar type \"f16\" (f64, f32 or generic)");
    let generic = kinodyn(&[
        "gen",
        "robots/ur5.urdf",
        "--ee",
        "tool0",
        "--scalar",
        "generic",
    ]);
    assert!(
        generic.status.success(),
        "{}",
        String::from_utf8_lossy(&generic.stderr)
    );
    assert!(
        String::from_utf8_lossy(&generic.stdout)
            .contains("pub fn mass_matrix<T: ::kinodyn::Real>(q: &[T; 6]) -> [[T; 6]; 6]"),
        "gen --scalar generic emits generic functions"
    );
    let laws = kinodyn(&[
        "gen",
        "robots/ur5.urdf",
        "--ee",
        "tool0",
        "--scalar",
        "f32",
        "--control",
        "clik",
    ]);
    assert!(
        laws.status.success(),
        "{}",
        String::from_utf8_lossy(&laws.stderr)
    );
    let text = String::from_utf8_lossy(&laws.stdout);
    assert!(
        text.contains("target: &::kinodyn::control::Target<0, f32>")
            && text.contains("-> ::kinodyn::control::Command<6, f32>"),
        "the f32 law takes and returns f32 control types"
    );
}

// ------------------------------------------------------------ joint order

/// `--joint-order pinocchio` makes Pinocchio's order the model order: the
/// fixture's arrays go in as they are (no `joint_names` in the input).
#[test]
fn eval_in_pinocchio_order_takes_the_fixture_as_it_is() {
    let (fx, _) = fixture("order_tree");
    let identity: Vec<usize> = (0..fx.joint_names.len()).collect();
    let mut input: Value = serde_json::from_str(&input_for(&fx, &identity)).unwrap();
    input.as_object_mut().unwrap().remove("joint_names");
    let args = |order: &'static str| {
        [
            "eval",
            "robots/extra/order_tree.urdf",
            "--ee",
            "tip",
            "--input",
            "-",
            "--joint-order",
            order,
        ]
    };
    let out = json_of(&args("pinocchio"), &input.to_string());
    compare("order_tree", &fx, &identity, &out);
    // The same list written out.
    let names = fx.joint_names.join(",");
    let listed = [
        "eval",
        "robots/extra/order_tree.urdf",
        "--ee",
        "tip",
        "--input",
        "-",
        "--joint-order",
        &names,
    ];
    assert_eq!(json_of(&listed, &input.to_string()), out);
    // In document order the same arrays mean other joints.
    let document = json_of(&args("document"), &input.to_string());
    assert_ne!(document["joint_names"], out["joint_names"]);
}

#[test]
fn gen_in_pinocchio_order() {
    let generate = |extra: &[&str]| {
        let mut args = vec![
            "gen",
            "robots/extra/order_tree.urdf",
            "--ee",
            "tip",
            "--functions",
            "fk",
        ];
        args.extend_from_slice(extra);
        let out = kinodyn(&args);
        assert!(out.status.success(), "{}", stderr(&out));
        stdout(&out)
    };
    let pinocchio = generate(&["--joint-order", "pinocchio"]);
    assert!(
        pinocchio.contains(
            r#"pub const JOINT_NAMES: [&'static str; 9] = [
        "A_tool",
        "a10","#
        ),
        "{pinocchio}"
    );
    assert!(pinocchio.contains("// Joint order: JOINT_NAMES, not the URDF's document order."));
    assert!(pinocchio.contains(".and_then(|model| model.with_joint_order(&"));
    let document = generate(&[]);
    assert!(!document.contains("with_joint_order") && !document.contains("Joint order"));
    assert_eq!(generate(&["--joint-order", "document"]), document);
}

#[test]
fn a_bad_joint_order_is_one_error_line() {
    let cases: &[(&[&str], &str)] = &[
        (
            &[
                "gen",
                "robots/ur5.urdf",
                "--ee",
                "tool0",
                "--joint-order",
                "shoulder_pan_joint,elbow",
            ],
            "error: invalid value 'shoulder_pan_joint,elbow' for '--joint-order <ORDER>': robots/ur5.urdf: joint order, entry 1: no moving joint named \"elbow\"; did you mean \"elbow_joint\"?",
        ),
        (
            &[
                "eval",
                "robots/ur5.urdf",
                "--ee",
                "tool0",
                "--input",
                "-",
                "--joint-order",
                "shoulder_pan_joint",
            ],
            "robots/ur5.urdf: joint order: it lacks \"shoulder_lift_joint\", \"elbow_joint\", \"wrist_1_joint\", \"wrist_2_joint\", \"wrist_3_joint\": name each of the robot's 6 DoFs once",
        ),
        (
            &[
                "check",
                "robots/panda_fingers.urdf",
                "--ee",
                "panda_hand",
                "--joint-order",
                "pinocchio,panda_finger_joint2",
            ],
            "entry 0: no moving joint named \"pinocchio\"",
        ),
        (
            &[
                "check",
                "robots/ur5.urdf",
                "--ee",
                "tool0",
                "--joint-order",
                "a,,b",
            ],
            "error: invalid value 'a,,b' for '--joint-order <ORDER>': entry 1 is empty",
        ),
    ];
    for (args, part) in cases {
        let out = kinodyn_with(args, &ur5_input(None, false));
        assert!(out.stdout.is_empty(), "{args:?}");
        assert_one_error(&out, part);
    }
}

/// The compiled check in an order where the child comes first: the
/// generated `Robot::model()` is in the same order, or this would fail.
#[test]
fn check_in_another_order_passes() {
    let out = kinodyn(&[
        "check",
        "robots/double_pendulum_continuous.urdf",
        "--ee",
        "link2",
        "--samples",
        "200",
        "--joint-order",
        "joint2,joint1",
    ]);
    let text = stdout(&out);
    assert_eq!(out.status.code(), Some(0), "{text}{}", stderr(&out));
    assert!(text.trim_end().ends_with("passed"), "{text}");
}

/// `gen --emission looped` writes the dynamics as loops over the body
/// table; an unknown value is one error line.
#[test]
fn gen_emission_looped() {
    let out = kinodyn(&[
        "gen",
        "robots/ur5.urdf",
        "--ee",
        "tool0",
        "--emission",
        "looped",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("pub const LOOPED_BODIES: [::kinodyn::looped::Body; 6]"));
    assert!(text.contains("//   inverse_dynamics   looped over the bodies"));
    let bad = kinodyn(&[
        "gen",
        "robots/ur5.urdf",
        "--ee",
        "tool0",
        "--emission",
        "loop",
    ]);
    assert_one_error(&bad, "unknown emission \"loop\" (auto, unrolled or looped)");
}
