//! Tree building: joint order, frames, fixed-joint merging (checked against
//! a hand computation), mimic resolution, axes and limits.

use std::f64::consts::FRAC_1_SQRT_2;

use kinodyn_model::{Inertia, JointKind, Limits, Mat3, Model, Vec3};

fn good(name: &str) -> Model {
    let path = format!("{}/../tests/corpus/good/{name}", env!("CARGO_MANIFEST_DIR"));
    Model::from_urdf_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + b.abs())
}

fn assert_vec(a: Vec3, b: Vec3) {
    assert!(
        a.iter().zip(&b).all(|(x, y)| close(*x, *y)),
        "{a:?} vs {b:?}"
    );
}

fn assert_mat(a: Mat3, b: Mat3) {
    for (ra, rb) in a.iter().zip(&b) {
        assert!(
            ra.iter().zip(rb).all(|(x, y)| close(*x, *y)),
            "{a:?} vs {b:?}"
        );
    }
}

fn names(model: &Model) -> Vec<&str> {
    model.joints.iter().map(|j| j.name.as_str()).collect()
}

/// base -j(z 1)-> a -fixed(x 0.5, yaw 90°)-> b -k(z 0.2)-> c, and base -fixed-> d.
const LUMP: &str = r#"<robot name="lump">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="a">
    <inertial>
      <origin xyz="0.1 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <link name="b">
    <inertial>
      <origin xyz="0 0.2 0" rpy="1.5707963267948966 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.006"/>
    </inertial>
  </link>
  <link name="c"/>
  <link name="d">
    <inertial>
      <origin xyz="0 0 -0.5"/>
      <mass value="3"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="a"/>
    <origin xyz="0 0 1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1"/>
  </joint>
  <joint name="f" type="fixed">
    <parent link="a"/><child link="b"/>
    <origin xyz="0.5 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <joint name="k" type="continuous">
    <parent link="b"/><child link="c"/>
    <origin xyz="0 0 0.2"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="weld" type="fixed">
    <parent link="base"/><child link="d"/>
    <origin xyz="0 0 0.25"/>
  </joint>
</robot>"#;

#[test]
fn fixed_joint_merging_matches_a_hand_computation() {
    let m = Model::from_urdf_str(LUMP, "lump.urdf").unwrap();
    assert_eq!(names(&m), ["j", "k"]);
    assert_eq!(m.fixed_joints, ["f", "weld"]);

    // b in a: Rz(90°) (x_b = y_a, y_b = -x_a), at (0.5, 0, 0).
    let rz90 = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    let b = m.frame("b").unwrap();
    assert_eq!(b.body, Some(0));
    assert_vec(b.placement.translation, [0.5, 0.0, 0.0]);
    assert_mat(b.placement.rotation, rz90);

    // Body 0 = a + b, in a's frame.
    // b's com: Rz90 (0, 0.2, 0) + (0.5, 0, 0) = (0.3, 0, 0).
    // b's inertia axes: Rz90 Rx90 maps x_i -> y_a, y_i -> z_a, z_i -> x_a,
    // so diag(0.004, 0.005, 0.006) becomes diag(0.006, 0.004, 0.005) in a.
    // Mass 3, com x = (2 * 0.1 + 1 * 0.3) / 3 = 1/6; offsets along x:
    // a: 0.1 - 1/6 = -1/15, b: 0.3 - 1/6 = 2/15, adding
    // 2 (1/15)² + 1 (2/15)² = 6/225 to Iyy and Izz.
    let body = m.joints[0].body;
    assert!(close(body.mass, 3.0));
    assert_vec(body.com, [1.0 / 6.0, 0.0, 0.0]);
    let steiner = 6.0 / 225.0;
    assert_mat(
        body.inertia,
        [
            [0.01 + 0.006, 0.0, 0.0],
            [0.0, 0.02 + 0.004 + steiner, 0.0],
            [0.0, 0.0, 0.03 + 0.005 + steiner],
        ],
    );

    // k sits in body 0's frame at Rz90 (0, 0, 0.2) + (0.5, 0, 0), rotated Rz90.
    let k = &m.joints[1];
    assert_eq!(k.parent, Some(0));
    assert_vec(k.placement.translation, [0.5, 0.0, 0.2]);
    assert_mat(k.placement.rotation, rz90);
    assert_eq!(k.body, Inertia::ZERO);
    assert_eq!(k.limits, None);

    // Base: base (1 kg at 0) + d (3 kg at z = 0.25 - 0.5 = -0.25).
    // com z = -0.75 / 4; offsets: base 0.1875, d -0.0625 -> Ixx, Iyy get
    // 1 * 0.1875² + 3 * 0.0625² = 0.046875.
    let base = m.base_inertia;
    assert!(close(base.mass, 4.0));
    assert_vec(base.com, [0.0, 0.0, -0.1875]);
    let s = 0.046875;
    assert_mat(
        base.inertia,
        [[1.1 + s, 0.0, 0.0], [0.0, 1.1 + s, 0.0], [0.0, 0.0, 1.1]],
    );
    assert_eq!(m.frame("d").unwrap().body, None);
}

#[test]
fn inertia_is_rotated_into_the_body_axes() {
    // An inertial frame rotated by an arbitrary rpy: R I Rᵀ keeps the
    // eigenvalues (trace and determinant) and puts the com at xyz.
    let m = good("quirks.urdf");
    let base = m.base_inertia;
    assert!(close(base.mass, 3.5));
    assert_vec(base.com, [0.01, -0.02, 0.03]);
    let i = base.inertia;
    assert!(close(i[0][0] + i[1][1] + i[2][2], 0.09));
    for (r, row) in i.iter().enumerate() {
        for (c, x) in row.iter().enumerate() {
            assert!(close(*x, i[c][r]), "not symmetric: {i:?}");
        }
    }
    let det = i[0][0] * (i[1][1] * i[2][2] - i[1][2] * i[2][1])
        - i[0][1] * (i[1][0] * i[2][2] - i[1][2] * i[2][0])
        + i[0][2] * (i[1][0] * i[2][1] - i[1][1] * i[2][0]);
    assert!((det - 0.02 * 0.03 * 0.04).abs() < 1e-15, "{det}");
    assert!(
        i[0][1].abs() > 1e-4,
        "the off-diagonal terms of a rotated tensor: {i:?}"
    );
    // upper: inertial rpy Rx(90°) turns diag(0.01, 0.01, 0.02) into diag(0.01, 0.02, 0.01).
    let upper = m.joints[0].body;
    assert_vec(upper.com, [0.0, 0.0, 0.2]);
    assert_mat(
        upper.inertia,
        [[0.01, 0.0, 0.0], [0.0, 0.02, 0.0], [0.0, 0.0, 0.01]],
    );
}

#[test]
fn depth_first_order_follows_joint_document_order() {
    let m = good("tree-branches.urdf");
    assert_eq!(m.root_link, "torso");
    assert_eq!(
        names(&m),
        [
            "left_shoulder",
            "left_finger_joint",
            "left_thumb_joint",
            "neck",
            "right_shoulder"
        ]
    );
    let parents: Vec<Option<usize>> = m.joints.iter().map(|j| j.parent).collect();
    assert_eq!(parents, [None, Some(0), Some(0), None, None]);
    for (i, j) in m.joints.iter().enumerate() {
        assert!(j.parent.is_none_or(|p| p < i));
        assert_eq!(j.dof, i);
    }
    assert_eq!(m.dof_names(), names(&m));
    let frames: Vec<(&str, Option<usize>)> =
        m.frames.iter().map(|f| (f.name.as_str(), f.body)).collect();
    assert_eq!(
        frames,
        [
            ("torso", None),
            ("left_upper", Some(0)),
            ("left_finger", Some(1)),
            ("left_thumb", Some(2)),
            ("head", Some(3)),
            ("right_upper", Some(4)),
            ("right_hand", Some(4)),
        ]
    );
    assert_vec(
        m.frame("right_hand").unwrap().placement.translation,
        [0.0, 0.0, -0.3],
    );
    assert_eq!(m.joints[3].kind, JointKind::Continuous);
    assert_eq!(m.ancestors(Some(2)).collect::<Vec<_>>(), [2, 0]);
    assert_eq!(m.frame_index("head").unwrap(), 4);
}

#[test]
fn mimic_chains_compose() {
    let m = good("mimic-gripper.urdf");
    assert_eq!(names(&m), ["drive", "inner_joint", "outer_joint"]);
    assert_eq!(m.dof_names(), ["drive"]);
    let [drive, inner, outer] = [&m.joints[0], &m.joints[1], &m.joints[2]];
    assert_eq!(
        (
            drive.dof,
            drive.multiplier,
            drive.offset,
            drive.mimic.as_deref()
        ),
        (0, 1.0, 0.0, None)
    );
    assert_eq!(
        (inner.dof, inner.multiplier, inner.offset),
        (0, 20.0, -0.25)
    );
    assert_eq!(inner.mimic.as_deref(), Some("drive"));
    // outer = -0.5 * (20 q - 0.25) + 0.1 = -10 q + 0.225
    assert_eq!(outer.dof, 0);
    assert!(close(outer.multiplier, -10.0) && close(outer.offset, 0.225));
    assert_eq!(outer.mimic.as_deref(), Some("inner_joint"));
    assert!(inner.is_mimic() && outer.is_mimic() && !drive.is_mimic());
    // The <mimic> on the fixed camera_mount is ignored.
    assert_eq!(m.fixed_joints, ["camera_mount"]);
    assert_eq!(m.frame("camera").unwrap().body, None);
    assert!(m.dof_index("inner_joint").is_err());
    assert_eq!(m.dof_index("drive").unwrap(), 0);
}

#[test]
fn axes_are_normalised_and_limits_optional() {
    let m = good("prismatic-axes.urdf");
    assert_eq!(names(&m), ["slide", "rotate", "tilt", "default_axis"]);
    let kinds: Vec<JointKind> = m.joints.iter().map(|j| j.kind).collect();
    assert_eq!(
        kinds,
        [
            JointKind::Prismatic,
            JointKind::Revolute,
            JointKind::Prismatic,
            JointKind::Continuous
        ]
    );
    assert_vec(m.joints[0].axis, [0.0, 0.0, -1.0]);
    assert_vec(m.joints[1].axis, [FRAC_1_SQRT_2, FRAC_1_SQRT_2, 0.0]);
    assert_vec(m.joints[2].axis, [-1.0 / 3.0, 2.0 / 3.0, -2.0 / 3.0]);
    assert_vec(m.joints[3].axis, [1.0, 0.0, 0.0]);
    assert_eq!(m.joints[0].limits, None);
    assert_eq!(m.joints[1].limits, None);
    assert_eq!(
        m.joints[2].limits,
        Some(Limits {
            lower: -0.1,
            upper: 0.1,
            effort: 5.0,
            velocity: 0.5
        })
    );
    assert_eq!(m.joints[3].limits, None);
}

#[test]
fn end_effector_behind_fixed_chain() {
    let m = good("fixed-chain-ee.urdf");
    assert_eq!(names(&m), ["shoulder"]);
    assert_eq!(
        m.fixed_joints,
        ["pedestal_mount", "flange_mount", "tool_mount", "tcp_offset"]
    );
    // Root link with mass, and a link fixed to the root: both on the base.
    assert!(close(m.base_inertia.mass, 7.0));
    assert_vec(m.base_inertia.com, [0.0, 0.0, 2.0 * 0.3 / 7.0]);
    // The shoulder sits at pedestal (z 0.1) + 0.4.
    let shoulder = &m.joints[0];
    assert_eq!(shoulder.parent, None);
    assert_vec(shoulder.placement.translation, [0.0, 0.0, 0.5]);
    // Arm (1 kg at x 0.25) + tool (0.5 kg): flange at x 0.5 with Ry(90°), so
    // the tool's z is the arm's x: tool com at x = 0.5 + 0.02 + 0.05 = 0.57.
    assert!(close(shoulder.body.mass, 1.5));
    assert_vec(shoulder.body.com, [(0.25 + 0.5 * 0.57) / 1.5, 0.0, 0.0]);
    let tcp = m.frame("tcp").unwrap();
    assert_eq!(tcp.body, Some(0));
    assert!((tcp.placement.translation[0] - 0.62).abs() < 1e-10);
    assert!(tcp.placement.translation[2].abs() < 1e-10);
    assert_eq!(m.frames.last().unwrap().name, "tcp");
}

#[test]
fn a_single_link_has_no_dof() {
    let m = good("single-link.urdf");
    assert_eq!(m.dof(), 0);
    assert!(m.joints.is_empty());
    assert_eq!(m.frames.len(), 1);
    assert!(close(m.base_inertia.mass, 2.0));
}

#[test]
fn a_100000_link_chain_does_not_overflow_the_stack() {
    let n = 100_000;
    let mut urdf = String::from("<robot name=\"long\">\n<link name=\"l0\"/>\n");
    for i in 1..=n {
        let kind = if i % 3 == 0 { "fixed" } else { "revolute" };
        let inertial = if i % 10 == 0 {
            r#"<inertial><mass value="10"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>"#
        } else {
            ""
        };
        urdf.push_str(&format!(
            "<link name=\"l{i}\">{inertial}</link>\n\
             <joint name=\"j{i}\" type=\"{kind}\"><parent link=\"l{p}\"/><child link=\"l{i}\"/><origin xyz=\"0 0 0.1\"/></joint>\n",
            p = i - 1
        ));
    }
    urdf.push_str("</robot>\n");
    let m = Model::from_urdf_str(&urdf, "long.urdf").unwrap();
    assert_eq!(m.dof(), n - n / 3);
    assert_eq!(m.frames.len(), n + 1);
    assert_eq!(m.frames.last().unwrap().body, Some(m.dof() - 1));
    let total: f64 = m.joints.iter().map(|j| j.body.mass).sum();
    assert!(close(total, n as f64));
    // And a 100 000-link cycle is reported, not recursed into.
    let cyclic = urdf.replace("<parent link=\"l0\"/>", &format!("<parent link=\"l{n}\"/>"));
    let e = Model::from_urdf_str(&cyclic, "long.urdf").unwrap_err();
    assert!(
        e.to_string()
            .contains("the joints form a cycle: l1 -> l2 -> "),
        "{}",
        &e.to_string()[..200]
    );
}

#[test]
fn a_floating_root_joint_becomes_the_base() {
    let urdf = r#"<robot name="r">
      <link name="world"/>
      <link name="trunk"><inertial><mass value="4"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
      <link name="leg"/>
      <joint name="root" type="floating"><parent link="world"/><child link="trunk"/><origin xyz="0 0 0.5"/></joint>
      <joint name="hip" type="revolute"><parent link="trunk"/><child link="leg"/><axis xyz="0 1 0"/>
        <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    </robot>"#;
    let m = Model::from_urdf_str(urdf, "r.urdf").unwrap();
    assert_eq!(m.base.kind, kinodyn_model::BaseKind::Floating);
    assert_eq!(m.base.joint.as_deref(), Some("root"));
    assert_eq!(m.base.world_link.as_deref(), Some("world"));
    assert_eq!(m.base.placement.translation, [0.0, 0.0, 0.5]);
    assert_eq!(m.root_link, "trunk");
    assert_eq!((m.dof(), m.nq(), m.nv()), (1, 8, 7));
    assert_eq!(m.base_inertia.mass, 4.0);
    // The world link is gone; the base link is the root frame.
    assert!(m.frame_index("world").is_err());
    assert_eq!(m.frames[0].name, "trunk");
    assert_eq!(m.frames[0].body, None);
    assert_eq!(
        m.configuration_names(),
        [
            "root.x", "root.y", "root.z", "root.qx", "root.qy", "root.qz", "root.qw", "hip"
        ]
    );
    assert_eq!(
        m.velocity_names(),
        [
            "root.vx", "root.vy", "root.vz", "root.wx", "root.wy", "root.wz", "hip"
        ]
    );
}

#[test]
fn a_base_option_makes_the_root_link_the_base() {
    let urdf = r#"<robot name="r"><link name="a"/><link name="b"/>
      <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint></robot>"#;
    let fixed = Model::from_urdf_str(urdf, "r.urdf").unwrap();
    assert_eq!((fixed.nq(), fixed.nv()), (1, 1));
    let planar = fixed.with_base(kinodyn_model::BaseKind::Planar).unwrap();
    assert_eq!((planar.nq(), planar.nv()), (4, 4));
    assert_eq!(planar.root_link, "a");
    assert_eq!(
        planar.configuration_names(),
        ["root_joint.x", "root_joint.y", "root_joint.theta", "j"]
    );
    assert_eq!(planar.base.joint, None);
}
