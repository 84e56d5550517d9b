//! The reference against Pinocchio on the fixtures of robots on floating,
//! planar and fixed bases (`tests/fixtures/pinocchio/base/`, made by
//! `tools/pinocchio/make_base_fixture.py`; no Python needed here): frame
//! poses, Jacobians and J̇v of several frames, H, C, g, C v + g, τ, forward
//! dynamics, centre of mass, centroidal map, energies,
//! `configuration::{integrate, difference}`, and, on the samples that carry
//! them (the first few of each fixture), the dynamics derivatives ∂τ/∂q,
//! ∂τ/∂v, ∂g/∂q, ∂v̇/∂q, ∂v̇/∂v and H⁻¹ (Pinocchio's tangent-space
//! `computeRNEADerivatives`, `computeGeneralizedGravityDerivatives`,
//! `computeABADerivatives`), sample by sample, to 1e-9 (absolute, relative
//! above 1). Joints are matched by name (the fixtures follow Pinocchio's
//! joint order).

use std::path::{Path, PathBuf};

use kinodyn::Reference;
use kinodyn::configuration::{BaseKind, difference, difference_into, integrate, integrate_into};
use kinodyn::model::Model;
use kinodyn::nalgebra::DMatrix;
use serde_json::Value;

const TOLERANCE: f64 = 1e-9;

/// Quantities compared, in report order.
const QUANTITIES: [&str; 22] = [
    "pos",
    "rot",
    "jacobian",
    "jdot_qd",
    "H",
    "C",
    "g",
    "nle",
    "tau",
    "aba_vdot",
    "com",
    "centroidal_map",
    "kinetic_energy",
    "potential_energy",
    "integrate",
    "difference",
    "dtau_dq",
    "dtau_dqd",
    "dg_dq",
    "dqdd_dq",
    "dqdd_dqd",
    "dqdd_dtau",
];

/// The first index of the derivatives in [`QUANTITIES`].
const DERIVATIVES: usize = 16;

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/pinocchio/base")
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// `max |a − b| / max(1, |b|)`.
fn error(ours: &[f64], truth: &[f64]) -> f64 {
    assert_eq!(ours.len(), truth.len());
    ours.iter()
        .zip(truth)
        .map(|(a, b)| (a - b).abs() / b.abs().max(1.0))
        .fold(0.0, f64::max)
}

/// The fixture's model: its URDF text, the base given as an option when the
/// URDF has none.
fn model_of(fixture: &Value, name: &str) -> (Model, BaseKind) {
    let urdf = &fixture["urdf"];
    let content = urdf["content"].as_str().unwrap();
    let path = urdf["path"].as_str().unwrap_or("<fixture>");
    let kind = BaseKind::from_name(fixture["base"].as_str().unwrap()).unwrap();
    let mut model = Model::from_urdf_str(content, path).unwrap_or_else(|e| panic!("{name}: {e}"));
    if fixture["base_from"] == "option" && kind.is_moving() {
        model = model.with_base(kind).unwrap();
    }
    assert_eq!(model.base.kind, kind, "{name}");
    model.gravity = floats(&fixture["gravity"]).try_into().unwrap();
    if fixture["base_from"] == "urdf" {
        let h: Vec<f64> = fixture["base_placement"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(floats)
            .collect();
        let p = &model.base.placement;
        let ours: Vec<f64> = (0..3)
            .flat_map(|r| {
                (0..4).map(move |c| {
                    if c < 3 {
                        p.rotation[r][c]
                    } else {
                        p.translation[r]
                    }
                })
            })
            .collect();
        assert!(
            error(&ours, &h[..12]) < 1e-15,
            "{name}: placement {ours:?} vs {h:?}"
        );
    }
    (model, kind)
}

/// `map[k]` = the model's index of the fixture's entry `k` of a vector with
/// `base` leading base entries.
fn index_map(model: &Model, fixture: &Value, base: usize) -> Vec<usize> {
    let names = fixture["joint_names"].as_array().unwrap();
    let mut map: Vec<usize> = (0..base).collect();
    for n in names {
        map.push(base + model.dof_index(n.as_str().unwrap()).unwrap());
    }
    map
}

fn to_model(map: &[usize], v: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; v.len()];
    for (k, &m) in map.iter().enumerate() {
        out[m] = v[k];
    }
    out
}

fn to_fixture(map: &[usize], v: &[f64]) -> Vec<f64> {
    map.iter().map(|&m| v[m]).collect()
}

/// Rows and columns in fixture order, row-major.
fn square_to_fixture(map: &[usize], m: &DMatrix<f64>) -> Vec<f64> {
    map.iter()
        .flat_map(|&r| map.iter().map(move |&c| m[(r, c)]))
        .collect()
}

/// A 6 x nv matrix with its columns in fixture order, row-major.
fn wide_to_fixture(map: &[usize], rows: usize, m: impl Fn(usize, usize) -> f64) -> Vec<f64> {
    (0..rows)
        .flat_map(|r| map.iter().map(move |&c| (r, c)).collect::<Vec<_>>())
        .map(|(r, c)| m(r, c))
        .collect()
}

/// `integrate` through the const-generic function for the fixtures' sizes.
fn integrate_sized(base: BaseKind, q: &[f64], v: &[f64], dt: f64) -> Vec<f64> {
    macro_rules! sized {
        ($(($nq:literal, $nv:literal)),*) => {
            match (q.len(), v.len()) {
                $(($nq, $nv) => integrate::<$nq, $nv>(
                    base, q.try_into().unwrap(), v.try_into().unwrap(), dt).to_vec(),)*
                _ => panic!("no const-generic instance for nq = {}, nv = {}", q.len(), v.len()),
            }
        };
    }
    let out = sized!((19, 18), (25, 24), (10, 10), (7, 7));
    let mut slice = vec![0.0; q.len()];
    integrate_into(base, q, v, dt, &mut slice).unwrap();
    assert_eq!(out, slice);
    out
}

fn difference_sized(base: BaseKind, q0: &[f64], q1: &[f64], nv: usize) -> Vec<f64> {
    macro_rules! sized {
        ($(($nq:literal, $nv:literal)),*) => {
            match (q0.len(), nv) {
                $(($nq, $nv) => difference::<$nq, $nv>(
                    base, q0.try_into().unwrap(), q1.try_into().unwrap()).to_vec(),)*
                _ => panic!("no const-generic instance for nq = {}, nv = {nv}", q0.len()),
            }
        };
    }
    let out = sized!((19, 18), (25, 24), (10, 10), (7, 7));
    let mut slice = vec![0.0; nv];
    difference_into(base, q0, q1, &mut slice).unwrap();
    assert_eq!(out, slice);
    out
}

#[test]
fn reference_matches_pinocchio_on_moving_bases() {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir())
        .expect("tests/fixtures/pinocchio/base must be readable")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    paths.sort();
    assert!(paths.len() >= 5, "fixtures missing in {}", dir().display());
    let mut worst = [0.0f64; QUANTITIES.len()];
    let mut failures = Vec::new();
    let mut kinds = Vec::new();
    for path in &paths {
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(path).unwrap();
        let fixture: Value = serde_json::from_str(&text).unwrap();
        let (model, kind) = model_of(&fixture, &name);
        kinds.push(kind);
        let (bq, bv) = (kind.nq(), kind.nv());
        let qmap = index_map(&model, &fixture, bq);
        let vmap = index_map(&model, &fixture, bv);
        assert_eq!((qmap.len(), vmap.len()), (model.nq(), model.nv()), "{name}");
        let frames: Vec<usize> = fixture["frame_names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| model.frame_index(f.as_str().unwrap()).unwrap())
            .collect();
        let mut reference = Reference::new(&model);
        let mut here = [0.0f64; QUANTITIES.len()];
        let mut note = |k: usize, what: String, ours: &[f64], truth: &[f64]| {
            let e = error(ours, truth);
            here[k] = here[k].max(e);
            if e > TOLERANCE {
                failures.push(format!(
                    "{name} {what}: {} error {e:.3e}\n  ours  {ours:?}\n  truth {truth:?}",
                    QUANTITIES[k]
                ));
            }
        };
        let samples = fixture["samples"].as_array().unwrap();
        let mut with_derivatives = 0;
        for (s, sample) in samples.iter().enumerate() {
            let q = to_model(&qmap, &floats(&sample["q"]));
            let v = to_model(&vmap, &floats(&sample["v"]));
            let vdot = to_model(&vmap, &floats(&sample["vdot"]));
            let at = |what: &str| format!("sample {s} {what}");
            for (f, (&frame, truth)) in frames
                .iter()
                .zip(sample["frames"].as_array().unwrap())
                .enumerate()
            {
                let x = reference.frame_transform(&q, frame);
                let rot: Vec<f64> = (0..3)
                    .flat_map(|r| (0..3).map(move |c| x.rotation[(r, c)]))
                    .collect();
                note(
                    0,
                    at(&format!("frame {f}")),
                    x.translation.as_slice(),
                    &floats(&truth["pos"]),
                );
                note(1, at(&format!("frame {f}")), &rot, &floats(&truth["rot"]));
                let j = reference.jacobian(&q, frame);
                note(
                    2,
                    at(&format!("frame {f}")),
                    &wide_to_fixture(&vmap, 6, |r, c| j[(r, c)]),
                    &floats(&truth["jacobian"]),
                );
                let a = reference.jdot_qd(&q, &v, frame);
                note(
                    3,
                    at(&format!("frame {f}")),
                    a.as_slice(),
                    &floats(&truth["jdot_qd"]),
                );
            }
            let h = reference.mass_matrix(&q);
            note(
                4,
                at(""),
                &square_to_fixture(&vmap, &h),
                &floats(&sample["H"]),
            );
            let c = reference.coriolis(&q, &v);
            note(
                5,
                at(""),
                &square_to_fixture(&vmap, &c),
                &floats(&sample["C"]),
            );
            let g = reference.gravity(&q);
            note(
                6,
                at(""),
                &to_fixture(&vmap, g.as_slice()),
                &floats(&sample["g"]),
            );
            let nle = reference.nonlinear_effects(&q, &v);
            note(
                7,
                at(""),
                &to_fixture(&vmap, nle.as_slice()),
                &floats(&sample["nle"]),
            );
            let tau = reference.inverse_dynamics(&q, &v, &vdot);
            note(
                8,
                at(""),
                &to_fixture(&vmap, tau.as_slice()),
                &floats(&sample["tau"]),
            );
            let truth_tau = to_model(&vmap, &floats(&sample["tau"]));
            let fd = reference.forward_dynamics(&q, &v, &truth_tau);
            note(
                9,
                at(""),
                &to_fixture(&vmap, fd.as_slice()),
                &floats(&sample["aba_vdot"]),
            );
            let com = reference.center_of_mass(&q);
            note(10, at(""), com.as_slice(), &floats(&sample["com"]));
            let ag = reference.centroidal_map(&q);
            note(
                11,
                at(""),
                &wide_to_fixture(&vmap, 6, |r, c| ag[(r, c)]),
                &floats(&sample["centroidal_map"]),
            );
            let t = reference.kinetic_energy(&q, &v);
            note(
                12,
                at(""),
                &[t],
                &[sample["kinetic_energy"].as_f64().unwrap()],
            );
            let u = reference.potential_energy(&q);
            note(
                13,
                at(""),
                &[u],
                &[sample["potential_energy"].as_f64().unwrap()],
            );
            if sample.get("dtau_dq").is_none() {
                continue;
            }
            with_derivatives += 1;
            let (dq, dv) = reference.inverse_dynamics_derivatives(&q, &v, &vdot);
            let dg = reference.gravity_derivatives(&q);
            let (fq, fv, minv) = reference.forward_dynamics_derivatives(&q, &v, &truth_tau);
            for (k, m) in [dq, dv, dg, fq, fv, minv].iter().enumerate() {
                let field = QUANTITIES[DERIVATIVES + k];
                note(
                    DERIVATIVES + k,
                    at(""),
                    &square_to_fixture(&vmap, m),
                    &floats(&sample[field]),
                );
            }
        }
        assert!(with_derivatives > 0, "{name}: no sample with derivatives");
        for (s, step) in fixture["integrate"].as_array().unwrap().iter().enumerate() {
            let q = floats(&step["q"]);
            let v = floats(&step["v"]);
            let dt = step["dt"].as_f64().unwrap();
            let ours = integrate_sized(kind, &q, &v, dt);
            note(14, format!("step {s}"), &ours, &floats(&step["q_next"]));
        }
        for (s, pair) in fixture["difference"].as_array().unwrap().iter().enumerate() {
            let (q0, q1) = (floats(&pair["q0"]), floats(&pair["q1"]));
            let ours = difference_sized(kind, &q0, &q1, model.nv());
            note(15, format!("pair {s}"), &ours, &floats(&pair["v"]));
        }
        let line: Vec<String> = QUANTITIES
            .iter()
            .zip(here)
            .map(|(q, e)| format!("{q} {e:.1e}"))
            .collect();
        eprintln!(
            "{name} ({} base, {} samples, {with_derivatives} with derivatives, nq {}, nv {}): {}",
            kind.name(),
            samples.len(),
            model.nq(),
            model.nv(),
            line.join(", ")
        );
        for (w, e) in worst.iter_mut().zip(here) {
            *w = w.max(e);
        }
    }
    let line: Vec<String> = QUANTITIES
        .iter()
        .zip(worst)
        .map(|(q, e)| format!("{q} {e:.1e}"))
        .collect();
    eprintln!("worst over {} fixtures: {}", paths.len(), line.join(", "));
    for kind in BaseKind::ALL {
        assert!(
            kinds.contains(&kind),
            "no fixture with a {} base",
            kind.name()
        );
    }
    assert!(
        failures.is_empty(),
        "{} disagreements with Pinocchio:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
