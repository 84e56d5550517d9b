//! The bundled robots load with the expected joints, DoFs, frames and masses.

use kinodyn_model::{JointKind, Model};

fn robot(name: &str) -> Model {
    let path = format!("{}/../robots/{name}", env!("CARGO_MANIFEST_DIR"));
    Model::from_urdf_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// Sum of every `<mass value>` in the file (a crude scan, independent of the parser).
fn mass_in_text(name: &str) -> f64 {
    let path = format!("{}/../robots/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).unwrap();
    text.split("<mass")
        .skip(1)
        .map(|rest| {
            let value = rest.split("value=\"").nth(1).unwrap();
            value.split('"').next().unwrap().parse::<f64>().unwrap()
        })
        .sum()
}

fn total_mass(model: &Model) -> f64 {
    model.base_inertia.mass + model.joints.iter().map(|j| j.body.mass).sum::<f64>()
}

fn assert_close(a: f64, b: f64, tol: f64) {
    assert!((a - b).abs() <= tol, "{a} vs {b}");
}

#[test]
fn panda_locked_fingers() {
    let m = robot("panda.urdf");
    assert_eq!(m.name, "panda");
    assert_eq!(m.root_link, "panda_link0");
    assert_eq!(m.dof(), 7);
    let names: Vec<String> = (1..=7).map(|i| format!("panda_joint{i}")).collect();
    assert_eq!(m.dof_names(), names);
    assert!(
        m.joints
            .iter()
            .all(|j| j.kind == JointKind::Revolute && !j.is_mimic())
    );
    for (i, j) in m.joints.iter().enumerate() {
        assert_eq!(j.parent, i.checked_sub(1));
        assert_eq!(j.dof, i);
        assert_eq!(j.axis, [0.0, 0.0, 1.0]);
    }
    let tcp = m.frame("panda_hand_tcp").unwrap();
    assert_eq!(tcp.body, Some(6));
    // link7 -0.107-> link8 -rot z -pi/4-> hand -0.1034-> tcp: along z of link7.
    assert_close(tcp.placement.translation[2], 0.107 + 0.1034, 1e-15);
    assert_close(tcp.placement.translation[0], 0.0, 1e-15);
    let c = std::f64::consts::FRAC_PI_4.cos();
    assert_close(tcp.placement.rotation[0][0], c, 1e-15);
    assert_close(tcp.placement.rotation[0][1], c, 1e-15);
    assert_eq!(m.frame("panda_link0").unwrap().body, None);
    assert_eq!(m.frames[0].name, "panda_link0");
    assert_eq!(m.frames.len(), 13);
    assert_eq!(
        m.fixed_joints,
        [
            "panda_joint8",
            "panda_hand_joint",
            "panda_hand_tcp_joint",
            "panda_finger_joint1",
            "panda_finger_joint2"
        ]
    );
    // Hand (0.73) and both fingers (0.015 each) lumped into link7 (0.735522).
    assert_close(m.joints[6].body.mass, 0.735522 + 0.73 + 0.03, 1e-12);
    assert_close(m.base_inertia.mass, 0.629769, 1e-15);
    assert_close(total_mass(&m), mass_in_text("panda.urdf"), 1e-12);
    let limits = m.dof_limits();
    let l4 = limits[3].unwrap();
    assert_eq!(
        (l4.lower, l4.upper, l4.effort, l4.velocity),
        (-3.0718, -0.0698, 87.0, 2.175)
    );
}

#[test]
fn panda_with_mimic_fingers() {
    let m = robot("panda_fingers.urdf");
    assert_eq!(m.joints.len(), 9);
    assert_eq!(m.dof(), 8);
    let mut names: Vec<String> = (1..=7).map(|i| format!("panda_joint{i}")).collect();
    names.push("panda_finger_joint1".into());
    assert_eq!(m.dof_names(), names);
    let f1 = &m.joints[7];
    let f2 = &m.joints[8];
    assert_eq!(
        (f1.name.as_str(), f2.name.as_str()),
        ("panda_finger_joint1", "panda_finger_joint2")
    );
    assert_eq!(f1.kind, JointKind::Prismatic);
    assert_eq!(f2.kind, JointKind::Prismatic);
    assert_eq!((f1.parent, f2.parent), (Some(6), Some(6)));
    assert_eq!(f2.mimic.as_deref(), Some("panda_finger_joint1"));
    assert_eq!((f2.dof, f2.multiplier, f2.offset), (7, 1.0, 0.0));
    assert_eq!(f2.axis, [0.0, -1.0, 0.0]);
    assert!(!f1.is_mimic() && f2.is_mimic());
    assert_eq!(m.frame("panda_hand_tcp").unwrap().body, Some(6));
    assert_eq!(m.frame("panda_leftfinger").unwrap().body, Some(7));
    assert_eq!(m.frame("panda_rightfinger").unwrap().body, Some(8));
    assert_close(f1.body.mass, 0.015, 0.0);
    assert_close(m.joints[6].body.mass, 0.735522 + 0.73, 1e-12);
    assert_close(total_mass(&m), mass_in_text("panda_fingers.urdf"), 1e-12);
    // Finger joints sit at the hand's origin + 0.0584 along z, hand at link7 z 0.107.
    assert_close(f1.placement.translation[2], 0.107 + 0.0584, 1e-15);
}

#[test]
fn ur5() {
    let m = robot("ur5.urdf");
    assert_eq!(m.root_link, "world");
    assert_eq!(m.dof(), 6);
    assert_eq!(
        m.dof_names(),
        [
            "shoulder_pan_joint",
            "shoulder_lift_joint",
            "elbow_joint",
            "wrist_1_joint",
            "wrist_2_joint",
            "wrist_3_joint"
        ]
    );
    assert_eq!(m.frame("tool0").unwrap().body, Some(5));
    assert_eq!(m.frame("ee_link").unwrap().body, Some(5));
    assert_eq!(m.frame("base_link").unwrap().body, None);
    assert_eq!(m.frame("base").unwrap().body, None);
    // Depth-first, children in document order: base_link's arm comes before `base`.
    let order: Vec<&str> = m.frames.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(
        order,
        [
            "world",
            "base_link",
            "shoulder_link",
            "upper_arm_link",
            "forearm_link",
            "wrist_1_link",
            "wrist_2_link",
            "wrist_3_link",
            "ee_link",
            "tool0",
            "base"
        ]
    );
    // The root link has no mass, base_link (4 kg) is fixed to it.
    assert_close(m.base_inertia.mass, 4.0, 0.0);
    assert_close(total_mass(&m), mass_in_text("ur5.urdf"), 1e-12);
    // The `<transmission><joint name=...>` elements are not joints.
    assert_eq!(m.joints.len(), 6);
}

#[test]
fn double_pendulum_continuous() {
    let m = robot("double_pendulum_continuous.urdf");
    assert_eq!(m.name, "2dof_planar");
    assert_eq!(m.dof_names(), ["joint1", "joint2"]);
    assert!(m.joints.iter().all(|j| j.kind == JointKind::Continuous));
    // lower = upper = 0 on a continuous joint: no position limits.
    assert_eq!(m.dof_limits(), [None, None]);
    let link2 = m.frame("link2").unwrap();
    assert_eq!(link2.body, Some(1));
    assert_eq!(m.joints[1].parent, Some(0));
    assert_eq!(m.joints[1].placement.translation, [0.023, 0.0, 0.1]);
    assert_close(m.base_inertia.mass, 0.10159, 0.0);
    assert_close(m.joints[1].body.com[2], 0.10088, 0.0);
    assert_close(
        total_mass(&m),
        mass_in_text("double_pendulum_continuous.urdf"),
        1e-15,
    );
}

#[test]
fn source_is_recorded() {
    let m = robot("ur5.urdf");
    assert!(m.source.path.ends_with("robots/ur5.urdf"));
    let text = std::fs::read_to_string(&m.source.path).unwrap();
    assert_eq!(m.source.hash, kinodyn_model::fnv1a64(text.as_bytes()));
    assert_eq!(m.gravity, kinodyn_model::STANDARD_GRAVITY);
}
