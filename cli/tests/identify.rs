//! End-to-end tests of `kinodyn identify`: torques simulated by the
//! reference engine on a perturbed robot (every mass and inertia scaled by
//! a seeded factor in [0.8, 1.2]) at random states, with Gaussian noise of
//! known σ, are identified from the unperturbed URDF; the estimates are
//! compared with the perturbed robot's base parameters.

mod common;

use std::path::{Path, PathBuf};

use common::*;
use kinodyn::Reference;
use kinodyn_codegen::regressor::Identification;
use kinodyn_model::Model;
use serde_json::{Value, json};

/// splitmix64: a seeded stream of uniform and Gaussian numbers.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next() >> 11) as f64 / (1u64 << 53) as f64)
    }

    /// Box–Muller.
    fn gaussian(&mut self) -> f64 {
        let u = self.uniform(f64::MIN_POSITIVE, 1.0);
        let v = self.uniform(0.0, 1.0);
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    }
}

fn tmp(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("identify");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn read(robot: &str) -> String {
    std::fs::read_to_string(workspace().join("robots").join(robot)).unwrap()
}

/// Replaces the number in `attribute="…"` within `text[from..to]` by `f(number)`.
fn scale_attribute(text: &mut String, from: usize, to: usize, attribute: &str, factor: f64) {
    let key = format!("{attribute}=\"");
    let Some(at) = text[from..to].find(&key) else {
        return;
    };
    let start = from + at + key.len();
    let end = start + text[start..].find('"').unwrap();
    let value: f64 = text[start..end].trim().parse().unwrap();
    text.replace_range(start..end, &format!("{:?}", value * factor));
}

/// `urdf` with every link's mass and inertia scaled by factors in [0.8, 1.2]
/// (inertia: one factor for all six, so it stays physical).
fn perturbed(urdf: &str, seed: u64) -> String {
    let mut rng = Rng(seed);
    let mut text = urdf.to_string();
    let mut from = 0;
    while let Some(at) = text[from..].find("<inertial>") {
        let start = from + at;
        let end = start + text[start..].find("</inertial>").unwrap();
        let (mass, inertia) = (rng.uniform(0.8, 1.2), rng.uniform(0.8, 1.2));
        scale_attribute(&mut text, start, end, "value", mass);
        for a in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"] {
            // The element's end moves as numbers change length.
            let end = start + text[start..].find("</inertial>").unwrap();
            scale_attribute(&mut text, start, end, a, inertia);
        }
        from = start + text[start..].find("</inertial>").unwrap() + 1;
    }
    assert_ne!(text, urdf);
    text
}

/// `samples` random states of `model` with the reference engine's τ plus
/// Gaussian noise of standard deviation `sigma`.
fn simulate(model: &Model, samples: usize, sigma: f64, seed: u64) -> Value {
    let mut rng = Rng(seed);
    let mut reference = Reference::new(model);
    let n = model.dof();
    let list: Vec<Value> = (0..samples)
        .map(|_| {
            let q: Vec<f64> = (0..n).map(|_| rng.uniform(-3.0, 3.0)).collect();
            let qd: Vec<f64> = (0..n).map(|_| rng.uniform(-2.0, 2.0)).collect();
            let qdd: Vec<f64> = (0..n).map(|_| rng.uniform(-4.0, 4.0)).collect();
            let tau: Vec<f64> = reference
                .inverse_dynamics(&q, &qd, &qdd)
                .iter()
                .map(|t| t + sigma * rng.gaussian())
                .collect();
            json!({"q": q, "qd": qd, "qdd": qdd, "tau": tau})
        })
        .collect();
    json!({"samples": list})
}

/// The perturbed robot: its URDF path, model and true base parameters (on
/// the original's base columns, which are the same set).
fn truth(robot: &str, seed: u64) -> (Model, Vec<f64>) {
    let original = Model::from_urdf_str(&read(robot), robot).unwrap();
    let text = perturbed(&read(robot), seed);
    let model = Model::from_urdf_str(&text, "perturbed.urdf").unwrap();
    let id = Identification::of(&model);
    assert_eq!(
        id.base.columns,
        Identification::of(&original).base.columns,
        "perturbing changed the base set"
    );
    (model, id.base_values())
}

fn identify(robot: &str, ee: &str, input: &Value, extra: &[&str]) -> Value {
    static COUNT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let k = COUNT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let file = tmp(&format!("{robot}.{k}.json"));
    std::fs::write(&file, input.to_string()).unwrap();
    let urdf = format!("robots/{robot}");
    let mut args = vec![
        "identify",
        &urdf,
        "--ee",
        ee,
        "--input",
        file.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    json_of(&args, "")
}

fn floats(v: &Value, key: &str) -> Vec<f64> {
    v["base_parameters"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p[key].as_f64().unwrap())
        .collect()
}

#[test]
fn noisy_panda_torques_give_estimates_within_four_stated_deviations() {
    let sigma = 0.05;
    let (model, truth) = truth("panda.urdf", 7);
    let input = simulate(&model, 400, sigma, 11);
    let out = identify("panda.urdf", "panda_hand_tcp", &input, &[]);
    assert_eq!(out["parameters"], 43);
    assert_eq!(out["rows"], 400 * 7);
    let (estimate, std) = (floats(&out, "estimate"), floats(&out, "std"));
    assert_eq!(estimate.len(), truth.len());
    let ratios: Vec<f64> = (0..truth.len())
        .map(|k| (estimate[k] - truth[k]).abs() / std[k])
        .collect();
    let worst = ratios.iter().copied().fold(0.0, f64::max);
    let mean_square = ratios.iter().map(|r| r * r).sum::<f64>() / ratios.len() as f64;
    let noise = out["noise_std"].as_f64().unwrap();
    eprintln!(
        "panda, σ = {sigma}: worst |estimate − truth| / std = {worst:.2}, mean square {mean_square:.2}, σ̂ = {noise:.5} ({:+.2} %), condition {:.3e} (scaled {:.3e})",
        100.0 * (noise / sigma - 1.0),
        out["condition_number"].as_f64().unwrap(),
        out["condition_number_scaled"].as_f64().unwrap()
    );
    for (k, r) in ratios.iter().enumerate() {
        assert!(
            *r <= 4.0,
            "{}: estimate {} truth {} std {}",
            out["base_parameters"][k]["name"],
            estimate[k],
            truth[k],
            std[k]
        );
    }
    assert!((noise / sigma - 1.0).abs() < 0.2, "σ̂ = {noise}");
    // The stated URDF values are the unperturbed URDF's base parameters.
    let original = Model::from_urdf_file(workspace().join("robots/panda.urdf")).unwrap();
    let urdf = Identification::of(&original).base_values();
    assert_eq!(floats(&out, "urdf"), urdf);
    let first = &out["base_parameters"][0];
    assert!(
        first["definition"]
            .as_str()
            .unwrap()
            .starts_with(first["name"].as_str().unwrap())
    );
    // No body of a revolute chain is identified whole: the mass of a
    // revolute joint's body is always grouped into its parent's parameters.
    for body in out["bodies"].as_array().unwrap() {
        assert!(
            body["not_identified"]
                .as_array()
                .unwrap()
                .contains(&json!("m"))
        );
    }
}

#[test]
fn noiseless_torques_recover_the_base_parameters() {
    for (robot, ee) in [("ur5.urdf", "tool0"), ("panda.urdf", "panda_hand_tcp")] {
        let (model, truth) = truth(robot, 3);
        let input = simulate(&model, 60, 0.0, 5);
        let out = identify(robot, ee, &input, &[]);
        let estimate = floats(&out, "estimate");
        let scale = truth.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let worst = (0..truth.len())
            .map(|k| (estimate[k] - truth[k]).abs() / truth[k].abs().max(1e-3 * scale))
            .fold(0.0, f64::max);
        eprintln!(
            "{robot}: noiseless worst relative error {worst:.2e}, residual rms {:.2e}",
            out["residual_rms"].as_f64().unwrap()
        );
        assert!(worst < 1e-8, "{robot}: {worst:e}");

        // The same samples in another joint order give the same estimates.
        let mut names: Vec<String> = model.dof_names().iter().map(|s| s.to_string()).collect();
        names.reverse();
        let permuted: Vec<Value> = input["samples"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| {
                let rev = |key: &str| {
                    let mut v = s[key].as_array().unwrap().clone();
                    v.reverse();
                    Value::Array(v)
                };
                json!({"q": rev("q"), "qd": rev("qd"), "qdd": rev("qdd"), "tau": rev("tau")})
            })
            .collect();
        let again = identify(
            robot,
            ee,
            &json!({"joint_names": names, "samples": permuted}),
            &[],
        );
        for (a, b) in floats(&again, "estimate").iter().zip(&estimate) {
            assert!(
                (a - b).abs() <= 1e-9 * b.abs().max(1e-3 * scale),
                "{a} vs {b}"
            );
        }
    }
}

#[test]
fn output_writes_a_urdf_and_names_the_bodies_kept() {
    let (model, _) = truth("ur5.urdf", 3);
    let input = simulate(&model, 60, 0.0, 5);
    let out_file = tmp("ur5.identified.urdf");
    let _ = std::fs::remove_file(&out_file);
    let samples = tmp("ur5.output.json");
    std::fs::write(&samples, input.to_string()).unwrap();
    let output = kinodyn(&[
        "identify",
        "robots/ur5.urdf",
        "--ee",
        "tool0",
        "--input",
        samples.to_str().unwrap(),
        "--output",
        out_file.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let err = stderr(&output);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("note: ") && err.contains("0 of 6 bodies"),
        "{err}"
    );
    let report: Value = serde_json::from_str(&stdout(&output)).unwrap();
    assert_eq!(report["output"]["kept"].as_array().unwrap().len(), 6);
    assert!(report["output"]["written"].as_array().unwrap().is_empty());
    // Nothing could be written individually: the file is the URDF as it was.
    assert_eq!(
        std::fs::read_to_string(&out_file).unwrap(),
        read("ur5.urdf")
    );
}

fn write_input(name: &str, input: &Value) -> PathBuf {
    let file = tmp(name);
    std::fs::write(&file, input.to_string()).unwrap();
    file
}

#[test]
fn bad_inputs_are_one_error_line() {
    let urdf = "robots/ur5.urdf";
    let run = |file: &Path, extra: &[&str]| {
        let mut args = vec![
            "identify",
            urdf,
            "--ee",
            "tool0",
            "--input",
            file.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        kinodyn(&args)
    };
    let model = Model::from_urdf_file(workspace().join(urdf)).unwrap();

    // A sample without tau.
    let mut input = simulate(&model, 30, 0.0, 1);
    input["samples"][4].as_object_mut().unwrap().remove("tau");
    let file = write_input("no_tau.json", &input);
    let out = run(&file, &[]);
    assert_one_error(&out, "no_tau.json: samples[4].tau is missing");
    assert!(out.stdout.is_empty());

    // Too few samples: 6 rows for the UR5's base parameters.
    let file = write_input("few.json", &simulate(&model, 1, 0.0, 1));
    let out = run(&file, &[]);
    assert_one_error(
        &out,
        "few.json: too few samples: 1 sample × 6 DoFs = 6 rows, not more than the",
    );

    // Every sample at the same state: rank deficient.
    let one = simulate(&model, 1, 0.0, 2)["samples"][0].clone();
    let same = json!({"samples": vec![one; 50]});
    let file = write_input("same.json", &same);
    let out = run(&file, &[]);
    assert_one_error(
        &out,
        "same.json: the samples do not excite the dynamics enough: the 300 × ",
    );
    assert_one_error(&out, "base parameters are not excited");

    // The output may be neither the URDF nor the input.
    let file = write_input("ok.json", &simulate(&model, 30, 0.0, 3));
    let out = run(&file, &["--output", urdf]);
    assert_one_error(&out, "refusing to overwrite it");
    let absolute = workspace().join(urdf);
    let out = run(&file, &["--output", absolute.to_str().unwrap()]);
    assert_one_error(&out, "refusing to overwrite it");
    let out = run(&file, &["--output", file.to_str().unwrap()]);
    assert_one_error(&out, "refusing to overwrite it");
    assert!(
        std::fs::read_to_string(&file)
            .unwrap()
            .starts_with("{\"samples\"")
    );
    let out = run(&file, &["--output", "-"]);
    assert_one_error(&out, "--output -: the URDF cannot go to stdout");
}

/// Calibration of the stated deviations over 20 seeds on the UR5:
/// the mean of (estimate − truth)² / std² should be about 1.
#[test]
fn stated_deviations_are_calibrated() {
    let mut all = Vec::new();
    for seed in 0..20 {
        let (model, truth) = truth("ur5.urdf", 100 + seed);
        let input = simulate(&model, 200, 0.05, 200 + seed);
        let out = identify("ur5.urdf", "tool0", &input, &[]);
        let (estimate, std) = (floats(&out, "estimate"), floats(&out, "std"));
        let z: Vec<f64> = (0..truth.len())
            .map(|k| (estimate[k] - truth[k]) / std[k])
            .collect();
        let worst = z.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let ms = z.iter().map(|x| x * x).sum::<f64>() / z.len() as f64;
        eprintln!("seed {seed}: worst {worst:.2}, mean square {ms:.2}");
        all.extend(z);
    }
    let ms = all.iter().map(|x| x * x).sum::<f64>() / all.len() as f64;
    eprintln!("{} values: mean square {ms:.3}", all.len());
    assert!((ms - 1.0).abs() < 0.2, "{ms}");
}
