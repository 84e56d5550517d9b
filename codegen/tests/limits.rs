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
    assert!(err.to_string().contains("198 DoF: mass_matrix"), "{err}");
}
