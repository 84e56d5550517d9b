//! `Model::from_urdf_rs` (feature `urdf-rs`): the same model as from the
//! text on every bundled robot, the same checks, and what urdf-rs hides.
//!
//! `cargo test -p kinodyn-model --features urdf-rs --release --test urdf_rs`

use std::path::{Path, PathBuf};

use kinodyn_model::{JointOrder, Model, fnv1a64};

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Every URDF in `robots/` and `robots/extra/`, as (file name, text).
fn robots() -> Vec<(String, String)> {
    let mut paths: Vec<PathBuf> = ["robots", "robots/extra"]
        .iter()
        .flat_map(|d| std::fs::read_dir(workspace().join(d)).unwrap())
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect()
}

#[test]
fn every_bundled_robot_gives_the_same_model_as_its_text() {
    let all = robots();
    assert!(all.len() >= 14, "only {} robots", all.len());
    for (name, text) in &all {
        let robot = urdf_rs::read_from_string(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let from_text = Model::from_urdf_str(text, name).unwrap();
        let from_rs = Model::from_urdf_rs(&robot, name).unwrap_or_else(|e| panic!("{name}: {e}"));
        // The hash is of the text each came from: for urdf-rs, kinodyn's
        // rendering of the records, which parses back to the same model.
        let canonical = kinodyn_model::urdf_rs::to_urdf_text(&robot, name).unwrap();
        assert_eq!(from_rs.source.hash, fnv1a64(canonical.as_bytes()), "{name}");
        assert_eq!(
            Model::from_urdf_str(&canonical, name).unwrap(),
            from_rs,
            "{name}"
        );
        let mut same_source = from_rs.clone();
        same_source.source = from_text.source.clone();
        assert_eq!(same_source, from_text, "{name}");
        // And in Pinocchio's order.
        let ordered = Model::from_urdf_rs_ordered(&robot, name, &JointOrder::Pinocchio).unwrap();
        let text_ordered =
            Model::from_urdf_str_ordered(text, name, &JointOrder::Pinocchio).unwrap();
        assert_eq!(ordered.dof_names(), text_ordered.dof_names(), "{name}");
    }
}

fn one_link(inertial: &str) -> String {
    format!(
        r#"<robot name="t"><link name="a"><inertial><origin xyz="0 0 0"/>{inertial}</inertial></link></robot>"#
    )
}

/// The error of `from_urdf_rs` on what urdf-rs reads from `text`.
fn err(text: &str) -> String {
    let robot = urdf_rs::read_from_string(text).unwrap();
    Model::from_urdf_rs(&robot, "t.urdf")
        .unwrap_err()
        .to_string()
}

#[test]
fn the_text_parsers_checks_hold_without_line_numbers() {
    let inertia = r#"<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>"#;
    assert_eq!(
        err(&one_link(&format!(r#"<mass value="nan"/>{inertia}"#))),
        "t.urdf: link \"a\": `value=\"NaN\"` is not a finite number"
    );
    assert_eq!(
        err(&one_link(&format!(r#"<mass value="1e60"/>{inertia}"#))),
        "t.urdf: link \"a\": `value=\"1000000000000000000000000000000000000000000000000000000000000\"` is out of range: magnitudes above 1e50 would overflow the dynamics"
    );
    assert_eq!(
        err(&one_link(
            r#"<mass value="-1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>"#
        )),
        "t.urdf: link \"a\": negative mass -1"
    );
    assert_eq!(
        err(&one_link(
            r#"<mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="3"/>"#
        )),
        "t.urdf: link \"a\": the principal moments [1.0, 1.0, 3.0] violate the triangle inequality (no rigid body has them)"
    );
    let joint = |kind: &str, body: &str| {
        format!(
            r#"<robot name="t"><link name="a"/><link name="b"/>
               <joint name="j" type="{kind}"><parent link="a"/><child link="b"/>{body}</joint></robot>"#
        )
    };
    assert_eq!(
        err(&joint("spherical", "")),
        "t.urdf: joint \"j\": joint type \"spherical\" is not supported (kinodyn handles revolute, continuous, prismatic and fixed joints, and one floating or planar joint at the root)"
    );
    assert_eq!(
        err(&joint("revolute", r#"<axis xyz="0 0 0"/>"#)),
        "t.urdf: joint \"j\": the joint axis is zero"
    );
    assert_eq!(
        err(&joint(
            "revolute",
            r#"<limit lower="1" upper="-1" effort="1" velocity="1"/>"#
        )),
        "t.urdf: joint \"j\": lower limit 1 is above upper limit -1"
    );
    assert_eq!(
        err(&joint("revolute", r#"<origin xyz="0 inf 0"/>"#)),
        "t.urdf: joint \"j\": `xyz=\"0 inf 0\"` is not a finite number"
    );
    assert_eq!(
        err(&joint("revolute", r#"<mimic joint="k"/>"#)),
        "t.urdf: joint \"j\": <mimic> names joint \"k\", which does not exist"
    );
    assert_eq!(
        err(
            r#"<robot name="t"><link name="a"/><joint name="j" type="fixed"><parent link="a"/><child link="z"/></joint></robot>"#
        ),
        "t.urdf: joint \"j\": child link \"z\" does not exist"
    );
    let long = "x".repeat(2000);
    assert_eq!(
        err(&format!(r#"<robot name="t"><link name="{long}"/></robot>"#)),
        "t.urdf: <link>: `name` is 2000 bytes long, above the limit of 1024 bytes"
    );
}

#[test]
fn a_robot_built_in_code_is_checked_too() {
    let mut robot = urdf_rs::read_from_string(
        &std::fs::read_to_string(workspace().join("robots/ur5.urdf")).unwrap(),
    )
    .unwrap();
    robot.joints[1].name = "bad\u{1}name".to_string();
    let e = Model::from_urdf_rs(&robot, "ur5").unwrap_err().to_string();
    assert_eq!(
        e,
        "ur5: <joint>: malformed XML: `name` holds U+0001, a character XML cannot hold"
    );
    robot.joints[1].name = "a \"quoted\" <name> & a\nline".to_string();
    let model = Model::from_urdf_rs(&robot, "ur5").unwrap();
    // Escaped in the rendering, read back the same.
    let text = kinodyn_model::urdf_rs::to_urdf_text(&robot, "ur5").unwrap();
    assert_eq!(Model::from_urdf_str(&text, "ur5").unwrap(), model);
    assert_eq!(model.dofs[1].name, "a \"quoted\" <name> & a\nline");
}

/// Defects the text parser reports but urdf-rs drops before kinodyn sees
/// the robot (documented in `kinodyn_model::urdf_rs`).
#[test]
fn what_urdf_rs_hides() {
    let text = |origin: &str, limit: &str| {
        format!(
            r#"<robot name="t"><link name="a"/><link name="b"/>
               <joint name="j" type="revolute">{origin}<parent link="a"/><child link="b"/>{limit}</joint></robot>"#
        )
    };
    // A word in a number list: an error from text, dropped by urdf-rs.
    let bad = text(r#"<origin rpy="1 x 0 0"/>"#, "");
    assert!(Model::from_urdf_str(&bad, "t.urdf").is_err());
    let model = Model::from_urdf_rs(&urdf_rs::read_from_string(&bad).unwrap(), "t.urdf").unwrap();
    let good = Model::from_urdf_str(&text(r#"<origin rpy="1 0 0"/>"#, ""), "t.urdf").unwrap();
    assert_eq!(model.joints[0].placement, good.joints[0].placement);
    // An all-zero <limit> reads as no limit (urdf-rs writes that for none).
    let zero = text(
        "",
        r#"<limit lower="0" upper="0" effort="0" velocity="0"/>"#,
    );
    let model = Model::from_urdf_rs(&urdf_rs::read_from_string(&zero).unwrap(), "t.urdf").unwrap();
    assert_eq!(model.joints[0].limits, None);
    assert!(
        Model::from_urdf_str(&zero, "t.urdf").unwrap().joints[0]
            .limits
            .is_some()
    );
}
