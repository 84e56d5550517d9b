//! The generated functions (through the graph interpreter) against
//! Pinocchio 4.1 on robots on floating, planar and fixed bases: Solo12 and
//! ANYmal + Kinova on free flyers given as an option, Unitree G1 legs with a
//! floating URDF joint at a non-identity origin, the Panda on a planar URDF
//! joint, and the fixed Panda (`tests/fixtures/pinocchio/base/`, made by
//! `tools/pinocchio/make_base_fixture.py`). Every sample, every frame of
//! the fixture, every quantity, to 1e-9 (absolute, relative above 1). The
//! model takes the fixture's joint order, so vectors compare as stored.
//! The derivatives (∂/∂q in the tangent space) on the samples that carry
//! Pinocchio's.
use kinodyn_codegen::functions::{Functions, Kind};
use kinodyn_codegen::registry::Group;
use kinodyn_model::{BaseKind, Model};
use serde_json::Value;

const TOLERANCE: f64 = 1e-9;

fn floats(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(items) => items.iter().flat_map(floats).collect(),
        Value::Number(x) => vec![x.as_f64().unwrap()],
        other => panic!("not a number: {other}"),
    }
}

fn error(ours: &[f64], truth: &[f64]) -> f64 {
    assert_eq!(ours.len(), truth.len());
    ours.iter()
        .zip(truth)
        .map(|(a, b)| (a - b).abs() / b.abs().max(1.0))
        .fold(0.0, f64::max)
}

#[test]
fn generated_functions_match_pinocchio_on_moving_bases() {
    let dir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/fixtures/pinocchio/base"
    );
    let mut paths: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    paths.sort();
    assert!(paths.len() >= 5, "fixtures missing in {dir}");
    let mut report = Vec::new();
    for path in &paths {
        let fixture: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let name = fixture["robot"].as_str().unwrap().to_string();
        let kind = BaseKind::from_name(fixture["base"].as_str().unwrap()).unwrap();
        let urdf = fixture["urdf"]["content"].as_str().unwrap();
        let mut model = Model::from_urdf_str(urdf, &name).unwrap();
        if fixture["base_from"] == "option" && kind.is_moving() {
            model = model.with_base(kind).unwrap();
        }
        let order: Vec<&str> = fixture["joint_names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| n.as_str().unwrap())
            .collect();
        let mut model = model.with_joint_order(&order).unwrap();
        model.gravity = floats(&fixture["gravity"]).try_into().unwrap();
        assert_eq!(model.base.kind, kind, "{name}");
        let mut worst: Vec<(String, f64)> = Vec::new();
        let mut note = |what: &str, e: f64| match worst.iter_mut().find(|(w, _)| w == what) {
            Some((_, x)) => *x = x.max(e),
            None => worst.push((what.to_string(), e)),
        };
        for (k, frame) in fixture["frame_names"]
            .as_array()
            .unwrap()
            .iter()
            .enumerate()
        {
            let ee = frame.as_str().unwrap();
            let f = Functions::build(&model, ee, &Kind::defaults_for(BaseKind::Floating)).unwrap();
            let call = |n: &str, args: &[&[f64]]| f.eval(f.get(n).unwrap(), args);
            for s in fixture["samples"].as_array().unwrap() {
                let (q, v, vd) = (floats(&s["q"]), floats(&s["v"]), floats(&s["vdot"]));
                let fr = &s["frames"][k];
                let pose = call("fk", &[&q]);
                note("position", error(&pose[0], &floats(&fr["pos"])));
                note("rotation", error(&pose[1], &floats(&fr["rot"])));
                let j = call("jacobian", &[&q]).remove(0);
                note("jacobian", error(&j, &floats(&fr["jacobian"])));
                let fj = call("fk_jacobian", &[&q]);
                note("fk_jacobian", error(&fj[2], &j));
                note(
                    "jdot_qd",
                    error(&call("jdot_qd", &[&q, &v])[0], &floats(&fr["jdot_qd"])),
                );
                if k > 0 {
                    continue;
                }
                note("H", error(&call("mass_matrix", &[&q])[0], &floats(&s["H"])));
                note(
                    "C",
                    error(&call("coriolis", &[&q, &v])[0], &floats(&s["C"])),
                );
                note("g", error(&call("gravity", &[&q])[0], &floats(&s["g"])));
                note(
                    "nle",
                    error(&call("nonlinear_effects", &[&q, &v])[0], &floats(&s["nle"])),
                );
                let tau = floats(&s["tau"]);
                note(
                    "tau",
                    error(&call("inverse_dynamics", &[&q, &v, &vd])[0], &tau),
                );
                let fd = call("forward_dynamics", &[&q, &v, &tau]).remove(0);
                note("forward_dynamics", error(&fd, &floats(&s["aba_vdot"])));
                note(
                    "com",
                    error(&call("center_of_mass", &[&q])[0], &floats(&s["com"])),
                );
                note(
                    "centroidal_map",
                    error(
                        &call("centroidal_map", &[&q])[0],
                        &floats(&s["centroidal_map"]),
                    ),
                );
                note(
                    "kinetic_energy",
                    error(
                        &call("kinetic_energy", &[&q, &v])[0],
                        &floats(&s["kinetic_energy"]),
                    ),
                );
                note(
                    "potential_energy",
                    error(
                        &call("potential_energy", &[&q])[0],
                        &floats(&s["potential_energy"]),
                    ),
                );
            }
        }
        // The derivatives (the fixtures carry them on their first samples).
        let ee = fixture["frame_names"][0].as_str().unwrap();
        let f = Functions::build(&model, ee, &Group::Derivatives.kinds()).unwrap();
        let call = |n: &str, args: &[&[f64]]| f.eval(f.get(n).unwrap(), args);
        let with = fixture["samples"].as_array().unwrap().iter();
        let with: Vec<&Value> = with.filter(|s| s.get("dtau_dq").is_some()).collect();
        assert!(!with.is_empty(), "{name}: no derivatives in the fixture");
        for s in with {
            let (q, v, vd) = (floats(&s["q"]), floats(&s["v"]), floats(&s["vdot"]));
            let tau = floats(&s["tau"]);
            let id = call("inverse_dynamics_derivatives", &[&q, &v, &vd]);
            note("dtau_dq", error(&id[0], &floats(&s["dtau_dq"])));
            note("dtau_dqd", error(&id[1], &floats(&s["dtau_dqd"])));
            let dg = call("gravity_derivatives", &[&q]).remove(0);
            note("dg_dq", error(&dg, &floats(&s["dg_dq"])));
            let fd = call("forward_dynamics_derivatives", &[&q, &v, &tau]);
            note("dqdd_dq", error(&fd[0], &floats(&s["dqdd_dq"])));
            note("dqdd_dqd", error(&fd[1], &floats(&s["dqdd_dqd"])));
            note("dqdd_dtau", error(&fd[2], &floats(&s["dqdd_dtau"])));
            let hinv = call("inverse_mass_matrix", &[&q]).remove(0);
            note(
                "inverse_mass_matrix",
                error(&hinv, &floats(&s["dqdd_dtau"])),
            );
        }
        report.push((name, worst));
    }
    let mut failures = Vec::new();
    for (name, worst) in &report {
        let line: Vec<String> = worst.iter().map(|(w, e)| format!("{w} {e:.1e}")).collect();
        println!("{name}: {}", line.join(", "));
        for (w, e) in worst {
            if e.is_nan() || *e > TOLERANCE {
                failures.push(format!("{name} {w}: {e:e}"));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
