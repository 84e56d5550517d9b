//! Generation from a urdf-rs robot (feature `urdf-rs`) is generation from
//! its text: on every robot in `robots/`, `Builder::from_urdf_rs` writes the
//! file `kinodyn gen` writes for the URDF file, byte for byte, except the two
//! lines that name the text each one embeds (the header's hash and the
//! `URDF` literal: the file's own text there, kinodyn's rendering of the
//! urdf-rs records here, which parses to the same model).
//!
//! `cargo test -p kinodyn-codegen --features urdf-rs --release --test urdf_rs`

use std::path::Path;

use kinodyn_codegen::options::{Options, resolve};
use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
use kinodyn_codegen::{Builder, JointOrder};
use kinodyn_model::Model;

/// What `kinodyn gen URDF --ee EE --name NAME [--joint-order …]` writes.
fn gen_from_text(text: &str, label: &str, name: &str, ee: &str, order: &JointOrder) -> String {
    let model = Model::from_urdf_str_ordered(text, label, order).unwrap();
    let spec = resolve(&model, label, &Options::new(RobotSpec::new(name, ee))).unwrap();
    generate(&model, &spec, &UrdfEmbed::Inline(text.to_string()))
        .unwrap()
        .to_file()
}

/// The lines that name the embedded text, and the rest.
fn split(file: &str) -> (Vec<&str>, Vec<&str>) {
    file.lines().partition(|l| {
        l.starts_with("// Source: ")
            || l.trim_start()
                .starts_with("pub const URDF: &'static str = ")
    })
}

fn same_but_the_text(name: &str, from_text: &str, from_rs: &str) {
    let (text_lines, text_rest) = split(from_text);
    let (rs_lines, rs_rest) = split(from_rs);
    assert_eq!(text_lines.len(), 2, "{name}");
    assert_eq!(rs_lines.len(), 2, "{name}");
    assert!(text_rest.len() > 100, "{name}");
    assert!(text_rest == rs_rest, "{name}: the generated code differs");
}

#[test]
fn every_bundled_robot_generates_the_same_code_from_urdf_rs() {
    let robots = [
        ("panda.urdf", "Panda", "panda_hand_tcp"),
        ("panda_fingers.urdf", "PandaFingers", "panda_rightfinger"),
        ("ur5.urdf", "Ur5", "tool0"),
        ("double_pendulum_continuous.urdf", "Pendulum", "link2"),
    ];
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
    let on_disk = std::fs::read_dir(&dir)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "urdf")
        })
        .count();
    assert_eq!(
        on_disk,
        robots.len(),
        "a robot in robots/ is not in this test"
    );
    for (file, name, ee) in robots {
        let text = std::fs::read_to_string(dir.join(file)).unwrap();
        let label = format!("robots/{file}");
        let robot = urdf_rs::read_from_string(&text).unwrap();
        let from_text = gen_from_text(&text, &label, name, ee, &JointOrder::Document);
        let from_rs = Builder::from_urdf_rs(&robot, &label)
            .name(name)
            .end_effector(ee)
            .source()
            .unwrap_or_else(|e| panic!("{file}: {e}"));
        same_but_the_text(file, &from_text, &from_rs);
    }
}

#[test]
fn a_joint_order_applies_the_same_way() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../robots/extra/order_tree.urdf"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let robot = urdf_rs::read_from_string(&text).unwrap();
    let from_text = gen_from_text(
        &text,
        "order_tree.urdf",
        "Tree",
        "tip",
        &JointOrder::Pinocchio,
    );
    let from_rs = Builder::from_urdf_rs(&robot, "order_tree.urdf")
        .name("Tree")
        .end_effector("tip")
        .joint_order(JointOrder::Pinocchio)
        .source()
        .unwrap();
    same_but_the_text("order_tree", &from_text, &from_rs);
    assert!(from_rs.contains("\"A_tool\",\n        \"a10\""));
}

#[test]
fn defects_are_reported_as_for_a_file() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/ur5.urdf");
    let mut robot = urdf_rs::read_from_string(&std::fs::read_to_string(path).unwrap()).unwrap();
    // The default name is the robot's.
    let ok = Builder::from_urdf_rs(&robot, "ur5").end_effector("tool0");
    assert_eq!(ok.spec().name, "Ur5");
    let e = Builder::from_urdf_rs(&robot, "ur5")
        .end_effector("tool00")
        .source()
        .unwrap_err();
    assert!(
        e.to_string()
            .starts_with("no link named \"tool00\" in ur5; did you mean \"tool0\"?"),
        "{e}"
    );
    robot.links[2].inertial.mass.value = f64::NAN;
    let e = Builder::from_urdf_rs(&robot, "ur5")
        .end_effector("tool0")
        .source()
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        format!(
            "ur5: link \"{}\": `value=\"NaN\"` is not a finite number",
            robot.links[2].name
        )
    );
}
