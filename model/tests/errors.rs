//! Every error the model stage produces, asserted by its exact message, and
//! a no-panic sweep over mangled input.

use kinodyn_model::{ErrorKind, Model};

fn err(text: &str) -> String {
    match Model::from_urdf_str(text, "r.urdf") {
        Ok(_) => panic!("loaded:\n{text}"),
        Err(e) => e.to_string(),
    }
}

/// `<robot>` on line 1, then one item per line.
fn robot(items: &[&str]) -> String {
    format!("<robot name=\"r\">\n{}\n</robot>", items.join("\n"))
}

fn joint(name: &str, kind: &str, parent: &str, child: &str, inner: &str) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>{inner}</joint>"#
    )
}

fn link(name: &str, inner: &str) -> String {
    format!(r#"<link name="{name}">{inner}</link>"#)
}

#[test]
fn io() {
    let e = Model::from_urdf_file("no/such/robot.urdf").unwrap_err();
    assert!(matches!(e.kind, ErrorKind::Io { .. }));
    assert!(
        e.to_string()
            .starts_with("no/such/robot.urdf: cannot read the file: "),
        "{e}"
    );
}

#[test]
fn xml() {
    assert_eq!(
        err(""),
        "r.urdf: malformed XML: the document does not have a root node"
    );
    assert_eq!(
        err("<robot name=\"r\">\n<link name=\"a\">\n</robot>"),
        "r.urdf:2: malformed XML: <link> opened at 2:1 is not closed: found </robot> at 3:1, expected </link>"
    );
    assert_eq!(
        err("<robot name=\"r\">"),
        "r.urdf:1: malformed XML: <robot> opened at 1:1 is not closed before the end of the file"
    );
}

#[test]
fn not_a_robot() {
    assert_eq!(
        err("<?xml version=\"1.0\"?>\n<sdf/>"),
        "r.urdf:2: the root element is <sdf>, expected <robot>"
    );
}

#[test]
fn missing_attributes() {
    assert_eq!(
        err("<robot/>"),
        "r.urdf:1: <robot>: missing attribute `name`"
    );
    assert_eq!(
        err(&robot(&["<link/>"])),
        "r.urdf:2: <link>: missing attribute `name`"
    );
    assert_eq!(
        err(&robot(&["<link name=\"a\"/>", "<joint type=\"fixed\"/>"])),
        "r.urdf:3: <joint>: missing attribute `name`"
    );
    assert_eq!(
        err(&robot(&["<joint name=\"j\"/>"])),
        "r.urdf:2: joint \"j\": missing attribute `type`"
    );
    assert_eq!(
        err(&robot(&[
            "<joint name=\"j\" type=\"fixed\">",
            "<parent/></joint>"
        ])),
        "r.urdf:3: joint \"j\": missing attribute `link`"
    );
    assert_eq!(
        err(&robot(&[&link("a", "<inertial><mass/></inertial>")])),
        "r.urdf:2: link \"a\": missing attribute `value`"
    );
    assert_eq!(
        err(&robot(&[&link(
            "a",
            "<inertial><mass value=\"1\"/><inertia ixx=\"1\"/></inertial>"
        )])),
        "r.urdf:2: link \"a\": missing attribute `ixy`"
    );
    assert_eq!(
        err(&robot(&[
            "<link name=\"a\"/>",
            "<link name=\"b\"/>",
            &joint("j", "revolute", "a", "b", "<mimic/>")
        ])),
        "r.urdf:4: joint \"j\": missing attribute `joint`"
    );
}

#[test]
fn missing_elements() {
    assert_eq!(
        err(&robot(&[
            "<joint name=\"j\" type=\"fixed\"><child link=\"a\"/></joint>"
        ])),
        "r.urdf:2: joint \"j\": missing element <parent>"
    );
    assert_eq!(
        err(&robot(&[
            "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/></joint>"
        ])),
        "r.urdf:2: joint \"j\": missing element <child>"
    );
    assert_eq!(
        err(&robot(&[&link("a", "<inertial/>")])),
        "r.urdf:2: link \"a\": missing element <mass>"
    );
    assert_eq!(
        err(&robot(&[&link(
            "a",
            "<inertial><mass value=\"1\"/></inertial>"
        )])),
        "r.urdf:2: link \"a\": missing element <inertia>"
    );
}

#[test]
fn bad_numbers() {
    let j = |inner: &str| {
        err(&robot(&[
            "<link name=\"a\"/>",
            "<link name=\"b\"/>",
            &joint("j", "revolute", "a", "b", inner),
        ]))
    };
    assert_eq!(
        j("<origin xyz=\"0 0\"/>"),
        "r.urdf:4: joint \"j\": `xyz=\"0 0\"` is not 3 numbers"
    );
    assert_eq!(
        j("<origin xyz=\"0 0 0 0\"/>"),
        "r.urdf:4: joint \"j\": `xyz=\"0 0 0 0\"` is not 3 numbers"
    );
    assert_eq!(
        j("<origin rpy=\"1 x 0 0\"/>"),
        "r.urdf:4: joint \"j\": `rpy=\"1 x 0 0\"` is not 3 numbers"
    );
    assert_eq!(
        j("<axis xyz=\"\"/>"),
        "r.urdf:4: joint \"j\": `xyz=\"\"` is not 3 numbers"
    );
    assert_eq!(
        j("<limit upper=\"1.0.0\"/>"),
        "r.urdf:4: joint \"j\": `upper=\"1.0.0\"` is not a number"
    );
    assert_eq!(
        j("<limit effort=\"1 2\"/>"),
        "r.urdf:4: joint \"j\": `effort=\"1 2\"` is not a number"
    );
    assert_eq!(
        j("<mimic joint=\"x\" offset=\"pi\"/>"),
        "r.urdf:4: joint \"j\": `offset=\"pi\"` is not a number"
    );
    assert_eq!(
        err(&robot(&[&link(
            "a",
            "<inertial><mass value=\"one\"/></inertial>"
        )])),
        "r.urdf:2: link \"a\": `value=\"one\"` is not a number"
    );
}

#[test]
fn non_finite_numbers() {
    let j = |inner: &str| {
        err(&robot(&[
            "<link name=\"a\"/>",
            "<link name=\"b\"/>",
            &joint("j", "revolute", "a", "b", inner),
        ]))
    };
    assert_eq!(
        j("<origin xyz=\"0 nan 0\"/>"),
        "r.urdf:4: joint \"j\": `xyz=\"0 nan 0\"` is not a finite number"
    );
    assert_eq!(
        j("<origin rpy=\"0 0 -inf\"/>"),
        "r.urdf:4: joint \"j\": `rpy=\"0 0 -inf\"` is not a finite number"
    );
    assert_eq!(
        j("<axis xyz=\"0 0 1e400\"/>"),
        "r.urdf:4: joint \"j\": `xyz=\"0 0 1e400\"` is not a finite number"
    );
    assert_eq!(
        j("<limit lower=\"-infinity\"/>"),
        "r.urdf:4: joint \"j\": `lower=\"-infinity\"` is not a finite number"
    );
    assert_eq!(
        err(&robot(&[&link(
            "a",
            "<inertial><mass value=\"1\"/><inertia ixx=\"NaN\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>"
        )])),
        "r.urdf:2: link \"a\": `ixx=\"NaN\"` is not a finite number"
    );
}

#[test]
fn duplicate_names() {
    assert_eq!(
        err(&robot(&["<link name=\"a\"/>", "<link name=\"a\"/>"])),
        "r.urdf:3: link \"a\": the name \"a\" is used twice"
    );
    assert_eq!(
        err(&robot(&[
            "<link name=\"a\"/>",
            "<link name=\"b\"/>",
            "<link name=\"c\"/>",
            &joint("j", "fixed", "a", "b", ""),
            &joint("j", "fixed", "b", "c", "")
        ])),
        "r.urdf:6: joint \"j\": the name \"j\" is used twice"
    );
}

#[test]
fn unknown_links() {
    assert_eq!(
        err(&robot(&[
            "<link name=\"a\"/>",
            &joint("j", "fixed", "nope", "a", "")
        ])),
        "r.urdf:3: joint \"j\": parent link \"nope\" does not exist"
    );
    assert_eq!(
        err(&robot(&[
            "<link name=\"a\"/>",
            &joint("j", "fixed", "a", "nope", "")
        ])),
        "r.urdf:3: joint \"j\": child link \"nope\" does not exist"
    );
}

#[test]
fn two_parents() {
    assert_eq!(
        err(&robot(&[
            "<link name=\"a\"/>",
            "<link name=\"b\"/>",
            "<link name=\"c\"/>",
            &joint("j1", "fixed", "a", "c", ""),
            &joint("j2", "fixed", "b", "c", "")
        ])),
        "r.urdf:6: joint \"j2\": link \"c\" has two parents: it is the child of joints \"j1\" and \"j2\""
    );
}

#[test]
fn cycles() {
    // Listed from the first link (in document order) on the loop, parent to child.
    assert_eq!(
        err(&robot(&[
            "<link name=\"root\"/>",
            "<link name=\"c\"/>",
            "<link name=\"a\"/>",
            "<link name=\"b\"/>",
            &joint("ab", "fixed", "a", "b", ""),
            &joint("bc", "fixed", "b", "c", ""),
            &joint("ca", "fixed", "c", "a", ""),
        ])),
        "r.urdf:7: joint \"bc\": the joints form a cycle: c -> a -> b -> c"
    );
    assert_eq!(
        err(&robot(&[
            "<link name=\"a\"/>",
            &joint("j", "continuous", "a", "a", "")
        ])),
        "r.urdf:3: joint \"j\": the joints form a cycle: a -> a"
    );
}

#[test]
fn roots() {
    assert_eq!(
        err("<robot name=\"r\">\n</robot>"),
        "r.urdf:1: <robot>: the robot has no links"
    );
    assert_eq!(
        err(&robot(&[
            "<link name=\"a\"/>",
            "<link name=\"b\"/>",
            "<link name=\"c\"/>"
        ])),
        "r.urdf:1: <robot>: the links form several trees, with roots \"a\", \"b\", \"c\"; a robot needs exactly one"
    );
}

#[test]
fn unsupported_joints() {
    for kind in ["spherical", "Revolute", ""] {
        assert_eq!(
            err(&robot(&[
                "<link name=\"a\"/>",
                "<link name=\"b\"/>",
                &joint("j", kind, "a", "b", "")
            ])),
            format!(
                "r.urdf:4: joint \"j\": joint type \"{kind}\" is not supported (kinodyn handles revolute, continuous, prismatic and fixed joints, and one floating or planar joint at the root)"
            )
        );
    }
}

#[test]
fn base_joints_only_at_the_root() {
    let chain = |kind: &str| {
        robot(&[
            "<link name=\"world\"/>",
            "<link name=\"a\"/>",
            "<link name=\"b\"/>",
            &joint("j0", "revolute", "world", "a", "<axis xyz=\"0 0 1\"/>"),
            &joint("j1", kind, "a", "b", ""),
        ])
    };
    for kind in ["floating", "planar"] {
        assert_eq!(
            err(&chain(kind)),
            format!(
                "r.urdf:6: joint \"j1\": a {kind} joint must join the root link to the base (kinodyn supports one floating or planar base joint, at the root): its parent link \"a\" is not the root link \"world\""
            )
        );
    }
    let sibling = robot(&[
        "<link name=\"world\"/>",
        "<link name=\"a\"/>",
        "<link name=\"camera\"/>",
        &joint("base", "floating", "world", "a", ""),
        &joint("mount", "fixed", "world", "camera", ""),
    ]);
    assert_eq!(
        err(&sibling),
        "r.urdf:5: joint \"base\": a floating joint must join the root link to the base (kinodyn supports one floating or planar base joint, at the root): the root link \"world\" also has joint \"mount\""
    );
    let tilted = robot(&[
        "<link name=\"world\"/>",
        "<link name=\"a\"/>",
        &joint("base", "planar", "world", "a", "<axis xyz=\"1 0 0\"/>"),
    ]);
    assert_eq!(
        err(&tilted),
        "r.urdf:4: joint \"base\": the planar base joint's axis is 1 0 0; kinodyn's planar base moves in the x-y plane (axis 0 0 1)"
    );
}

#[test]
fn a_base_option_on_a_floating_urdf() {
    let text = robot(&[
        "<link name=\"world\"/>",
        "<link name=\"a\"/>",
        &joint("root", "floating", "world", "a", ""),
    ]);
    let model = Model::from_urdf_str(&text, "r.urdf").expect("loads");
    let e = model
        .with_base(kinodyn_model::BaseKind::Planar)
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "r.urdf: base planar given, but the URDF's root joint \"root\" is already floating; drop the base option"
    );
}

#[test]
fn zero_axis() {
    for kind in ["revolute", "continuous", "prismatic"] {
        let text = robot(&[
            "<link name=\"a\"/>",
            "<link name=\"b\"/>",
            "<joint name=\"j\" type=\"_\">",
            "<parent link=\"a\"/><child link=\"b\"/>",
            "<axis xyz=\"0 0 -0\"/></joint>",
        ])
        .replace('_', kind);
        assert_eq!(err(&text), "r.urdf:6: joint \"j\": the joint axis is zero");
    }
}

#[test]
fn bad_limits() {
    for kind in ["revolute", "prismatic"] {
        let text = robot(&[
            "<link name=\"a\"/>",
            "<link name=\"b\"/>",
            &joint(
                "j",
                kind,
                "a",
                "b",
                "<axis xyz=\"0 0 1\"/>\n<limit lower=\"0.5\" upper=\"-0.5\"/>",
            ),
        ]);
        assert_eq!(
            err(&text),
            "r.urdf:5: joint \"j\": lower limit 0.5 is above upper limit -0.5"
        );
    }
}

#[test]
fn mass_and_inertia() {
    let l = |mass: &str, i: [&str; 6]| {
        let inertia = format!(
            r#"<inertia ixx="{}" ixy="{}" ixz="{}" iyy="{}" iyz="{}" izz="{}"/>"#,
            i[0], i[1], i[2], i[3], i[4], i[5]
        );
        err(&robot(&[&link(
            "a",
            &format!("<inertial>\n<mass value=\"{mass}\"/>\n{inertia}</inertial>"),
        )]))
    };
    assert_eq!(
        l("-1", ["1", "0", "0", "1", "0", "1"]),
        "r.urdf:3: link \"a\": negative mass -1"
    );
    assert_eq!(
        l("1", ["1", "0", "0", "-1", "0", "1"]),
        "r.urdf:4: link \"a\": the inertia tensor is not positive semi-definite (principal moments [-1.0, 1.0, 1.0])"
    );
    assert_eq!(
        l("1", ["1", "0", "1.5", "1", "0", "1"]),
        "r.urdf:4: link \"a\": the inertia tensor is not positive semi-definite (principal moments [-0.5, 1.0, 2.5])"
    );
    assert_eq!(
        l("1", ["0.1", "0", "0", "0.2", "0", "0.4"]),
        "r.urdf:4: link \"a\": the principal moments [0.1, 0.2, 0.4] violate the triangle inequality (no rigid body has them)"
    );
    // The triangle inequality is about principal moments, not the diagonal:
    // diag(1, 1, 1.9) with ixy = 0.5 has moments 0.5, 1.5, 1.9 (fine), and
    // diag(1, 1, 1.9) with ixy = 0.9 has 0.1, 1.9, 1.9 (also fine), but
    // diag(1, 1, 1.2) with ixy = 0.95 has 0.05, 1.2, 1.95: violated.
    assert_eq!(
        l("1", ["1", "0.95", "0", "1", "0", "1.2"]),
        "r.urdf:4: link \"a\": the principal moments [0.05, 1.2, 1.95] violate the triangle inequality (no rigid body has them)"
    );
    // The same tensor on a massless link is still checked.
    assert_eq!(
        l("0", ["0.1", "0", "0", "0.2", "0", "0.4"]),
        "r.urdf:4: link \"a\": the principal moments [0.1, 0.2, 0.4] violate the triangle inequality (no rigid body has them)"
    );
}

#[test]
fn mimic() {
    // Links a, b, c (and d when a fourth joint needs it) on lines 2 to 4.
    let with = |joints: &[String]| {
        let mut items = vec![
            "<link name=\"a\"/>",
            "<link name=\"b\"/>",
            "<link name=\"c\"/>",
        ];
        if joints.len() == 3 {
            items.push("<link name=\"d\"/>");
        }
        items.extend(joints.iter().map(String::as_str));
        err(&robot(&items))
    };
    assert_eq!(
        with(&[
            joint("j", "revolute", "a", "b", "<mimic joint=\"k\"/>"),
            joint("i", "revolute", "b", "c", ""),
        ]),
        "r.urdf:5: joint \"j\": <mimic> names joint \"k\", which does not exist"
    );
    assert_eq!(
        with(&[
            joint("f", "fixed", "a", "b", ""),
            joint("j", "revolute", "b", "c", "<mimic joint=\"f\"/>"),
        ]),
        "r.urdf:6: joint \"j\": <mimic> cannot be resolved: joint \"f\" is fixed"
    );
    assert_eq!(
        with(&[
            joint("j1", "revolute", "a", "b", "<mimic joint=\"j2\"/>"),
            joint("j2", "revolute", "b", "c", "<mimic joint=\"j3\"/>"),
            joint("j3", "revolute", "c", "d", "<mimic joint=\"j2\"/>"),
        ]),
        "r.urdf:7: joint \"j2\": <mimic> cannot be resolved: the mimic joints follow each other in a loop: j2 -> j3 -> j2"
    );
    // A chain ending at an unknown joint names the joint at fault.
    assert_eq!(
        with(&[
            joint("j1", "revolute", "a", "b", "<mimic joint=\"j2\"/>"),
            joint("j2", "revolute", "b", "c", "<mimic joint=\"gone\"/>"),
        ]),
        "r.urdf:6: joint \"j2\": <mimic> names joint \"gone\", which does not exist"
    );
}

#[test]
fn lookups_suggest_names() {
    let m = Model::from_urdf_file(format!(
        "{}/../robots/panda.urdf",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let e = m.frame_index("panda_hand_tpc").unwrap_err().to_string();
    assert!(
        e.contains(": no link named \"panda_hand_tpc\"; did you mean "),
        "{e}"
    );
    assert!(e.contains("\"panda_hand_tcp\""), "{e}");
    let e = m.dof_index("panda_joint8").unwrap_err().to_string();
    assert!(
        e.contains("no moving joint named \"panda_joint8\"; did you mean \"panda_joint1\""),
        "{e}"
    );
}

#[test]
fn mangled_input_never_panics() {
    let path = format!(
        "{}/../tests/corpus/good/quirks.urdf",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path).unwrap();
    // Every prefix (truncated files).
    for end in (0..text.len()).filter(|&i| text.is_char_boundary(i)) {
        let _ = Model::from_urdf_str(&text[..end], "cut.urdf");
    }
    // Every single-byte replacement by a few troublesome characters.
    let bytes = text.as_bytes();
    for i in 0..bytes.len() {
        for b in [b'"', b'<', b'0', b'x', b'/'] {
            let mut mangled = bytes.to_vec();
            mangled[i] = b;
            if let Ok(s) = std::str::from_utf8(&mangled)
                && let Err(e) = Model::from_urdf_str(s, "m.urdf")
            {
                assert!(!e.to_string().contains('\n'), "multi-line message: {e}");
            }
        }
    }
}

#[test]
fn deeply_nested_xml_does_not_overflow() {
    let depth = 100_000;
    let text = format!(
        "<robot name=\"r\"><link name=\"a\"/>{}{}</robot>",
        "<g>".repeat(depth),
        "</g>".repeat(depth)
    );
    let m = Model::from_urdf_str(&text, "deep.urdf").unwrap();
    assert_eq!(m.frames.len(), 1);
}
