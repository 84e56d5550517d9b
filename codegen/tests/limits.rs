//! The size guard: functions too large for rustc are refused with a typed
//! error instead of being emitted.

use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
use kinodyn_model::{ErrorKind, Model};

fn model(path: &str) -> Model {
    Model::from_urdf_file(format!(
        "{}/../tests/fixtures/{path}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

#[test]
fn a_function_above_max_ops_is_refused_by_name() {
    let m = model("synthetic/chain12.urdf");
    let mut spec = RobotSpec::new("Chain", "ee");
    spec.max_ops = 10_000;
    spec.emission = kinodyn_codegen::robot::Emission::Unrolled;
    let err = generate(&m, &spec, &UrdfEmbed::Inline(String::new())).unwrap_err();
    assert!(matches!(err.kind, ErrorKind::TooLarge { .. }));
    assert!(err.to_string().contains("`coriolis` would emit"), "{err}");
    // Without the Coriolis matrix it fits.
    let mut without = spec.clone();
    without.functions.retain(|k| k.name() != "coriolis");
    assert!(generate(&m, &without, &UrdfEmbed::Inline(String::new())).is_ok());
    // With `Emission::Auto` (the default) it is looped instead.
    spec.emission = kinodyn_codegen::robot::Emission::Auto;
    let file = generate(&m, &spec, &UrdfEmbed::Inline(String::new()))
        .unwrap()
        .to_file();
    assert!(
        file.contains("//   coriolis           looped over the bodies"),
        "not looped"
    );
}

#[test]
fn quadratic_functions_of_huge_trees_are_refused_before_building() {
    let m = model("scale/tree198.urdf");
    let mut spec = RobotSpec::new("Tree", "ee");
    spec.functions
        .push(kinodyn_codegen::functions::Kind::Regressor);
    // The default functions and the regressor have a looped form or are
    // linear (`Emission::Auto`); unrolled, the first quadratic one is
    // refused before its graph is built.
    let code = generate(&m, &spec, &UrdfEmbed::Inline(String::new())).unwrap();
    assert!(
        code.to_file()
            .contains("//   regressor          looped over the bodies")
    );
    let mut unrolled = spec.clone();
    unrolled.emission = kinodyn_codegen::robot::Emission::Unrolled;
    let t = std::time::Instant::now();
    let err = generate(&m, &unrolled, &UrdfEmbed::Inline(String::new())).unwrap_err();
    assert!(
        t.elapsed().as_secs_f64() < 1.0,
        "refused before building the graph"
    );
    assert!(err.to_string().contains("198 DoF: mass_matrix"), "{err}");
}

#[test]
fn every_function_with_a_looped_form_is_looped_on_huge_trees() {
    use kinodyn_codegen::functions::Kind;
    let m = model("scale/tree198.urdf");
    let mut spec = RobotSpec::new("Tree", "ee");
    spec.functions.extend([
        Kind::GravityDerivatives,
        Kind::InverseDynamicsDerivatives,
        Kind::InverseMassMatrix,
        Kind::ForwardDynamicsDerivatives,
        Kind::CentroidalMap,
        Kind::Regressor,
    ]);
    let t = std::time::Instant::now();
    let code = generate(&m, &spec, &UrdfEmbed::Inline(String::new())).unwrap();
    let file = code.to_file();
    // The base-parameter regressors are looped too (checked on the
    // 120-joint tree in tests/build.rs): their base set takes 35 s to find
    // at this size.
    let quadratic = kinodyn_codegen::looped::SERVED.into_iter().filter(|k| {
        k.entry().size == kinodyn_codegen::registry::Size::Quadratic
            && !matches!(k, Kind::BaseRegressor | Kind::AdaptiveRegressor)
    });
    for name in quadratic.map(|k| k.name()) {
        assert!(
            file.contains(&format!("//   {name:<18} looped over the bodies")),
            "{name} not looped"
        );
    }
    assert!(file.contains("pub const LOOPED_BODIES: [::kinodyn::looped::Body; 198]"));
    println!(
        "generated in {:.2} s, {} bytes",
        t.elapsed().as_secs_f64(),
        file.len()
    );
}

/// A sum of hundreds of terms (the 198-joint tree's kinetic energy sums
/// 760) is emitted in runs added pairwise, not as one chain of `mul_add`s
/// nested hundreds deep: generating it fits the 2 MB stack of a test
/// thread (it overflowed before).
#[test]
fn long_sums_are_not_nested_deep() {
    use kinodyn_codegen::functions::Kind;
    let m = model("scale/tree198.urdf");
    let mut spec = RobotSpec::new("Tree", "ee");
    spec.functions = vec![Kind::KineticEnergy];
    let file = generate(&m, &spec, &UrdfEmbed::Inline(String::new()))
        .unwrap()
        .to_file();
    let mut depth = 0usize;
    let mut deepest = 0usize;
    for c in file.chars() {
        match c {
            '(' => {
                depth += 1;
                deepest = deepest.max(depth);
            }
            ')' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    assert!(deepest < 80, "parentheses nested {deepest} deep");
}

/// Above `MAX_DOF_QUADRATIC` the control laws linear in the size (one
/// Newton–Euler pass, products with the 6 × n Jacobian) are built, and a
/// quadratic one is refused by name before its graph is built.
#[test]
fn linear_laws_are_built_on_huge_trees_and_quadratic_ones_refused() {
    use kinodyn_codegen::control::{ControlSpec, Law};
    use kinodyn_codegen::functions::Kind;
    use kinodyn_codegen::task::TaskKind;
    let m = model("scale/tree198.urdf");
    let mut spec = RobotSpec::new("Tree", "ee");
    spec.functions = vec![Kind::Fk];
    let control = |laws: Vec<Law>| ControlSpec {
        task: TaskKind::Pose,
        constraints: Vec::new(),
        laws,
    };
    spec.control = Some(control(vec![
        Law::ClikTranspose,
        Law::Clik,
        Law::ComputedTorque,
    ]));
    let file = generate(&m, &spec, &UrdfEmbed::Inline(String::new()))
        .unwrap()
        .to_file();
    for law in ["clik_transpose", "clik", "computed_torque"] {
        assert!(
            file.contains(&format!("pub fn {law}(")),
            "{law} not generated"
        );
    }
    spec.control = Some(control(vec![Law::ComputedTorque, Law::OperationalSpace]));
    let t = std::time::Instant::now();
    let err = generate(&m, &spec, &UrdfEmbed::Inline(String::new())).unwrap_err();
    assert!(t.elapsed().as_secs_f64() < 1.0, "refused before building");
    assert!(
        err.to_string()
            .contains("198 DoF: operational_space would unroll"),
        "{err}"
    );
}
