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
    let err = generate(&m, &spec, &UrdfEmbed::Inline(String::new())).unwrap_err();
    assert!(matches!(err.kind, ErrorKind::TooLarge { .. }));
    assert!(err.to_string().contains("`coriolis` would emit"), "{err}");
    // Without the Coriolis matrix it fits.
    spec.functions.retain(|k| k.name() != "coriolis");
    assert!(generate(&m, &spec, &UrdfEmbed::Inline(String::new())).is_ok());
}

#[test]
fn quadratic_functions_of_huge_trees_are_refused_before_building() {
    let m = model("scale/tree198.urdf");
    let spec = RobotSpec::new("Tree", "ee");
    let t = std::time::Instant::now();
    let err = generate(&m, &spec, &UrdfEmbed::Inline(String::new())).unwrap_err();
    assert!(
        t.elapsed().as_secs_f64() < 1.0,
        "refused before building the graph"
    );
    // The mass matrix and forward dynamics are looped there (`Emission::Auto`):
    // the first refused is the Coriolis matrix.
    assert!(err.to_string().contains("198 DoF: coriolis"), "{err}");
    let mut unrolled = spec.clone();
    unrolled.emission = kinodyn_codegen::robot::Emission::Unrolled;
    let err = generate(&m, &unrolled, &UrdfEmbed::Inline(String::new())).unwrap_err();
    assert!(err.to_string().contains("198 DoF: mass_matrix"), "{err}");
}

#[test]
fn the_dynamics_of_huge_trees_are_looped() {
    use kinodyn_codegen::functions::Kind;
    let m = model("scale/tree198.urdf");
    let mut spec = RobotSpec::new("Tree", "ee");
    spec.functions = vec![
        Kind::Fk,
        Kind::MassMatrix,
        Kind::Gravity,
        Kind::InverseDynamics,
        Kind::NonlinearEffects,
        Kind::ForwardDynamics,
    ];
    let t = std::time::Instant::now();
    let code = generate(&m, &spec, &UrdfEmbed::Inline(String::new())).unwrap();
    let file = code.to_file();
    for name in ["mass_matrix", "forward_dynamics"] {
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
