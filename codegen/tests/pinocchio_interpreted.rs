//! The symbolic algorithms, evaluated by the graph interpreter, against the
//! Pinocchio fixtures (no code is compiled here).

use kinodyn_codegen::functions::{Functions, Kind};
use kinodyn_model::Model;
use serde_json::Value;

fn fixtures() -> Vec<(String, Value)> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/fixtures/pinocchio");
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "json") {
            let v: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
            out.push((path.file_name().unwrap().to_string_lossy().into_owned(), v));
        }
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn worst(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / y.abs().max(1.0))
        .fold(0.0, f64::max)
}

#[test]
fn interpreted_graph_matches_pinocchio() {
    for (name, fx) in fixtures() {
        let urdf = fx["urdf"]["content_locked"]
            .as_str()
            .or(fx["urdf"]["content"].as_str())
            .unwrap();
        let mut model = Model::from_urdf_str(urdf, &name).unwrap();
        let gravity = floats(&fx["gravity"]);
        model.gravity = [gravity[0], gravity[1], gravity[2]];
        let ee = fx["ee_frame"].as_str().unwrap();
        let f = Functions::build(&model, ee, &Kind::ALL).unwrap();
        let n = model.dof();
        // Pinocchio's joint order → model order.
        let names: Vec<&str> = fx["joint_names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_str().unwrap())
            .collect();
        let perm: Vec<usize> = model
            .dof_names()
            .iter()
            .map(|m| names.iter().position(|x| x == m).unwrap())
            .collect();
        let to_model = |v: &[f64]| -> Vec<f64> { perm.iter().map(|&k| v[k]).collect() };
        let mat_to_model = |v: &[f64]| -> Vec<f64> {
            let mut out = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..n {
                    out[i * n + j] = v[perm[i] * n + perm[j]];
                }
            }
            out
        };
        let jac_to_model = |v: &[f64]| -> Vec<f64> {
            let mut out = vec![0.0; 6 * n];
            for r in 0..6 {
                for j in 0..n {
                    out[r * n + j] = v[r * n + perm[j]];
                }
            }
            out
        };
        // Regressor column blocks: ours (DoF bodies, then mimic bodies) → the fixture's, by joint name.
        let block_joints: Vec<&str> = fx["regressor_joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_str().unwrap())
            .collect();
        let blocks: Vec<usize> = kinodyn_codegen::regressor::blocks(&model)
            .into_iter()
            .map(|b| {
                let name = &model.joints[b].name;
                block_joints.iter().position(|x| x == name).unwrap()
            })
            .collect();
        let p = 10 * blocks.len();
        let params_to_model = |v: &[f64]| -> Vec<f64> {
            blocks
                .iter()
                .flat_map(|&b| (0..10).map(move |k| v[b * 10 + k]))
                .collect()
        };
        let regressor_to_model = |v: &[f64]| -> Vec<f64> {
            (0..n)
                .flat_map(|r| {
                    let row = &v[perm[r] * p..(perm[r] + 1) * p];
                    params_to_model(row)
                })
                .collect()
        };
        let identification = f.identification.as_ref().unwrap();
        assert!(
            worst(
                &identification.parameters,
                &params_to_model(&floats(&fx["dynamic_parameters"]))
            ) < 1e-12,
            "{name}: dynamic parameters"
        );
        let base = identification.base_values();
        let mut errs = std::collections::BTreeMap::<&str, f64>::new();
        for s in fx["samples"].as_array().unwrap() {
            let q = to_model(&floats(&s["q"]));
            let qd = to_model(&floats(&s["qd"]));
            let qdd = to_model(&floats(&s["qdd"]));
            let tau = to_model(&floats(&s["tau"]));
            let mut check = |what: &'static str, got: &[f64], want: Vec<f64>| {
                let e = worst(got, &want);
                let slot = errs.entry(what).or_insert(0.0);
                *slot = slot.max(e);
            };
            let fk = f.eval(f.get("fk").unwrap(), &[&q]);
            check("ee_pos", &fk[0], floats(&s["ee_pos"]));
            check("ee_rot", &fk[1], floats(&s["ee_rot"]));
            let j = f.eval(f.get("jacobian").unwrap(), &[&q]);
            check("jacobian", &j[0], jac_to_model(&floats(&s["jacobian"])));
            let fj = f.eval(f.get("fk_jacobian").unwrap(), &[&q]);
            check("fk_jacobian", &fj[2], jac_to_model(&floats(&s["jacobian"])));
            let a = f.eval(f.get("jdot_qd").unwrap(), &[&q, &qd]);
            check("jdot_qd", &a[0], floats(&s["jdot_qd"]));
            let h = f.eval(f.get("mass_matrix").unwrap(), &[&q]);
            check("H", &h[0], mat_to_model(&floats(&s["H"])));
            let c = f.eval(f.get("coriolis").unwrap(), &[&q, &qd]);
            check("C", &c[0], mat_to_model(&floats(&s["C"])));
            let gr = f.eval(f.get("gravity").unwrap(), &[&q]);
            check("g", &gr[0], to_model(&floats(&s["g"])));
            let t = f.eval(f.get("inverse_dynamics").unwrap(), &[&q, &qd, &qdd]);
            check("tau", &t[0], tau.clone());
            let fd = f.eval(f.get("forward_dynamics").unwrap(), &[&q, &qd, &tau]);
            check("fd_qdd", &fd[0], qdd.clone());
            let m = |key: &str| mat_to_model(&floats(&s[key]));
            let dg = f.eval(f.get("gravity_derivatives").unwrap(), &[&q]);
            check("dg_dq", &dg[0], m("dg_dq"));
            let did = f.eval(
                f.get("inverse_dynamics_derivatives").unwrap(),
                &[&q, &qd, &qdd],
            );
            check("dtau_dq", &did[0], m("dtau_dq"));
            check("dtau_dqd", &did[1], m("dtau_dqd"));
            let hinv = f.eval(f.get("inverse_mass_matrix").unwrap(), &[&q]);
            check("inverse_mass_matrix", &hinv[0], m("dqdd_dtau"));
            let dfd = f.eval(
                f.get("forward_dynamics_derivatives").unwrap(),
                &[&q, &qd, &tau],
            );
            check("dqdd_dq", &dfd[0], m("dqdd_dq"));
            check("dqdd_dqd", &dfd[1], m("dqdd_dqd"));
            check("dqdd_dtau", &dfd[2], m("dqdd_dtau"));
            let y = f.eval(f.get("regressor").unwrap(), &[&q, &qd, &qdd]);
            check(
                "regressor",
                &y[0],
                regressor_to_model(&floats(&s["regressor"])),
            );
            let yb = f.eval(f.get("base_regressor").unwrap(), &[&q, &qd, &qdd]);
            let pb = base.len();
            let yb_pi: Vec<f64> = (0..n)
                .map(|r| (0..pb).map(|c| yb[0][r * pb + c] * base[c]).sum())
                .collect();
            check("base_regressor_times_base_parameters", &yb_pi, tau.clone());
        }
        eprintln!("{name}: {errs:?}");
        for (what, e) in errs {
            assert!(e < 1e-9, "{name}: {what} off by {e:e}");
        }
    }
}
