//! The generated regressors through the graph interpreter: `Y π = τ`,
//! `Y_b π_b = τ`, the Slotine–Li identity, columns against finite mass
//! changes, and the published base-parameter counts (the comparison with
//! Pinocchio is in `pinocchio_interpreted.rs`).
use kinodyn_codegen::base;
use kinodyn_codegen::functions::{Functions, Kind};
use kinodyn_codegen::regressor::{blocks, dynamic_parameters};
use kinodyn_model::Model;

/// Bundled robots with revolute, continuous, prismatic and mimic joints,
/// arbitrary axes, trees, and a joint-order permutation.
fn robots() -> Vec<(Model, &'static str)> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/");
    let read = |file: &str| Model::from_urdf_file(format!("{dir}{file}")).expect(file);
    let panda = read("panda.urdf");
    let reversed: Vec<String> = panda
        .dof_names()
        .iter()
        .rev()
        .map(|s| s.to_string())
        .collect();
    let reversed: Vec<&str> = reversed.iter().map(String::as_str).collect();
    vec![
        (panda.clone(), "panda_hand_tcp"),
        (
            panda.with_joint_order(&reversed).expect("permutation"),
            "panda_hand_tcp",
        ),
        (read("ur5.urdf"), "tool0"),
        (read("double_pendulum_continuous.urdf"), "link2"),
        (read("extra/panda_mimic.urdf"), "panda_hand"),
        (read("extra/kinova_j2s6s200.urdf"), "j2s6s200_end_effector"),
        (read("extra/tiago_pro.urdf"), "arm_right_7_link"),
        (read("extra/order_tree.urdf"), "world"),
    ]
}

fn state(n: usize, seed: u64) -> [Vec<f64>; 4] {
    std::array::from_fn(|k| {
        (0..n)
            .map(|i| base::uniform(seed * 97 + (k * 1000 + i) as u64, -1.5, 1.5))
            .collect()
    })
}

fn close(a: &[f64], b: &[f64], tol: f64) -> f64 {
    assert_eq!(a.len(), b.len());
    let worst = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / y.abs().max(1.0))
        .fold(0.0, f64::max);
    assert!(worst < tol, "{worst:e}: {a:?} vs {b:?}");
    worst
}

fn times(y: &[f64], pi: &[f64]) -> Vec<f64> {
    y.chunks(pi.len())
        .map(|row| row.iter().zip(pi).map(|(a, b)| a * b).sum())
        .collect()
}

#[test]
fn the_regressor_times_the_parameters_is_the_inverse_dynamics() {
    for (model, ee) in robots() {
        let kinds = [Kind::InverseDynamics, Kind::Regressor, Kind::BaseRegressor];
        let f = Functions::build(&model, ee, &kinds).expect("builds");
        let id = f.identification.as_ref().expect("identification");
        let n = model.dof();
        assert_eq!(id.parameters.len(), 10 * model.joints.len());
        let base = id.base_values();
        for s in 0..5 {
            let [q, qd, qdd, _] = state(n, s);
            let args: [&[f64]; 3] = [&q, &qd, &qdd];
            let tau = &f.eval(f.get("inverse_dynamics").expect("tau"), &args)[0];
            let y = &f.eval(f.get("regressor").expect("Y"), &args)[0];
            let yb = &f.eval(f.get("base_regressor").expect("Yb"), &args)[0];
            close(&times(y, &id.parameters), tau, 1e-10);
            close(&times(yb, &base), tau, 1e-10);
            // The base regressor is the regressor's kept columns.
            let p = id.parameters.len();
            let picked: Vec<f64> = (0..n)
                .flat_map(|r| id.base.columns.iter().map(move |&c| y[r * p + c]))
                .collect();
            assert_eq!(&picked, yb);
        }
    }
}

#[test]
fn the_adaptive_regressor_is_h_qdd_r_plus_c_qd_r_plus_g() {
    for (model, ee) in robots() {
        let kinds = [
            Kind::MassMatrix,
            Kind::Coriolis,
            Kind::Gravity,
            Kind::BaseRegressor,
            Kind::AdaptiveRegressor,
        ];
        let f = Functions::build(&model, ee, &kinds).expect("builds");
        let base = f
            .identification
            .as_ref()
            .expect("identification")
            .base_values();
        let n = model.dof();
        for s in 0..4 {
            let [q, qd, qd_r, qdd_r] = state(n, 10 + s);
            let h = &f.eval(f.get("mass_matrix").expect("H"), &[&q])[0];
            let c = &f.eval(f.get("coriolis").expect("C"), &[&q, &qd])[0];
            let g = &f.eval(f.get("gravity").expect("g"), &[&q])[0];
            let want: Vec<f64> = (0..n)
                .map(|r| {
                    g[r] + (0..n)
                        .map(|k| h[r * n + k] * qdd_r[k] + c[r * n + k] * qd_r[k])
                        .sum::<f64>()
                })
                .collect();
            let args: [&[f64]; 4] = [&q, &qd, &qd_r, &qdd_r];
            let y = &f.eval(f.get("adaptive_regressor").expect("Y"), &args)[0];
            close(&times(y, &base), &want, 1e-10);
            // At q̇_r = q̇ it is the base regressor at q̈ = q̈_r.
            let same: [&[f64]; 4] = [&q, &qd, &qd, &qdd_r];
            let y = &f.eval(f.get("adaptive_regressor").expect("Y"), &same)[0];
            let plain: [&[f64]; 3] = [&q, &qd, &qdd_r];
            let yb = &f.eval(f.get("base_regressor").expect("Yb"), &plain)[0];
            close(y, yb, 1e-12);
        }
    }
}

#[test]
fn each_column_is_the_torque_of_its_parameter_alone() {
    // Column k of Y is τ of a model whose only parameter is π_k, against
    // a finite difference of the URDF's π: Y π is linear, so perturbing
    // one body's mass by δ changes τ by δ·Y[:, m] exactly.
    let (model, ee) = robots().swap_remove(2);
    let f =
        Functions::build(&model, ee, &[Kind::InverseDynamics, Kind::Regressor]).expect("builds");
    let n = model.dof();
    let [q, qd, qdd, _] = state(n, 3);
    let args: [&[f64]; 3] = [&q, &qd, &qdd];
    let y = f.eval(f.get("regressor").expect("Y"), &args).remove(0);
    let tau = f
        .eval(f.get("inverse_dynamics").expect("tau"), &args)
        .remove(0);
    for b in 0..model.joints.len() {
        let mut heavier = model.clone();
        let body = &mut heavier.joints[blocks(&model)[b]].body;
        body.mass += 0.5;
        // With the centre of mass kept, m, m c and I about the origin all change.
        let g = Functions::build(&heavier, ee, &[Kind::InverseDynamics]).expect("builds");
        let tau2 = g
            .eval(g.get("inverse_dynamics").expect("tau"), &args)
            .remove(0);
        let p = dynamic_parameters(&model);
        let p2 = dynamic_parameters(&heavier);
        let p_len = p.len();
        let predicted: Vec<f64> = (0..n)
            .map(|r| {
                tau[r]
                    + (0..p_len)
                        .map(|c| y[r * p_len + c] * (p2[c] - p[c]))
                        .sum::<f64>()
            })
            .collect();
        close(&predicted, &tau2, 1e-10);
    }
}

#[test]
fn the_base_sets_have_the_published_sizes() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/");
    let count = |file: &str, ee: &str| {
        let model = Model::from_urdf_file(format!("{dir}{file}")).expect(file);
        let f = Functions::build(&model, ee, &[Kind::BaseRegressor]).expect("builds");
        f.identification.expect("identification").base.columns.len()
    };
    // The Panda: 43, as identified by Gaz, Cognetti, Oliva, Robuffo
    // Giordano and De Luca (RA-L 2019, without friction).
    assert_eq!(count("panda.urdf", "panda_hand_tcp"), 43);
    // A planar 2R arm under gravity in its plane: ZZ₁ + m₂l², m c_x₁ + m₂l,
    // m c_y₁, ZZ₂, m c_x₂, m c_y₂ (Khalil & Dombre, ch. 12).
    assert_eq!(count("double_pendulum_continuous.urdf", "link2"), 6);
}

/// The regressor alone brings `π` and the parameter names its documentation
/// points at (`DYNAMIC_PARAMETERS`, `PARAMETER_NAMES`), without the base set
/// (the base-parameter functions add `BASE_*`).
#[test]
fn the_regressor_alone_brings_the_parameters_without_the_base_set() {
    let urdf = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/ur5.urdf");
    let source = |kinds: &[Kind]| {
        kinodyn_codegen::Builder::new(urdf)
            .end_effector("tool0")
            .functions(kinds)
            .source()
            .unwrap()
    };
    let alone = source(&[Kind::Regressor]);
    for item in [
        "pub const PARAMETERS: usize = 60;",
        "pub const DYNAMIC_PARAMETERS: [f64; 60]",
        "pub const PARAMETER_NAMES: [&'static str; 60]",
        "pub const fn dynamic_parameters() -> [f64; 60]",
    ] {
        assert!(alone.contains(item), "{item} missing");
    }
    assert!(!alone.contains("BASE_PARAMETERS"));
    let based = source(&[Kind::Regressor, Kind::BaseRegressor]);
    assert!(based.contains("pub const BASE_PARAMETERS: [f64; 36]"));
    assert_eq!(based.matches("pub const DYNAMIC_PARAMETERS").count(), 1);
}
