//! Joint orders: the document order, Pinocchio's and lists of names, and
//! every defect of a list, by its exact message.

use kinodyn_model::{ErrorKind, JointOrder, Model};

/// The branched tree of `tools/pinocchio/order_tree.py` (its Pinocchio
/// fixture is `tests/fixtures/pinocchio/order_tree.json`).
const TREE: &str = include_str!("../../robots/extra/order_tree.urdf");

/// Depth-first, children in `<joint>` order.
const DOCUMENT: [&str; 9] = [
    "Ω_spin",
    "z_shoulder",
    "elbow_b",
    "elbow_a",
    "y_wrist",
    "finger_1",
    "A_tool",
    "a10",
    "a9",
];

/// What `pinocchio.buildModelFromXML(text, mimic=True)` (Pinocchio 4.1)
/// lists for the same file: depth-first, children by joint name, byte-wise
/// (the fixed `m_mount` placing `y_wrist`; `finger_2` is a mimic).
const PINOCCHIO: [&str; 9] = [
    "A_tool",
    "a10",
    "a9",
    "y_wrist",
    "finger_1",
    "z_shoulder",
    "elbow_a",
    "elbow_b",
    "Ω_spin",
];

fn tree() -> Model {
    Model::from_urdf_str(TREE, "order_tree.urdf").unwrap()
}

#[test]
fn document_and_pinocchio_orders_differ_on_a_branched_tree() {
    let document = tree();
    assert_eq!(document.dof_names(), DOCUMENT);
    assert!(document.is_document_order());
    let pinocchio =
        Model::from_urdf_str_ordered(TREE, "order_tree.urdf", &JointOrder::Pinocchio).unwrap();
    assert_eq!(pinocchio.dof_names(), PINOCCHIO);
    assert!(!pinocchio.is_document_order());
    // The same as listing the names.
    assert_eq!(document.with_joint_order(&PINOCCHIO).unwrap(), pinocchio);
    assert_eq!(
        Model::from_urdf_str_ordered(TREE, "order_tree.urdf", &JointOrder::names(&PINOCCHIO))
            .unwrap(),
        pinocchio
    );
    // Only the numbering moved: bodies, frames and parents are as they were.
    assert_eq!(pinocchio.joints.len(), document.joints.len());
    for (a, b) in pinocchio.joints.iter().zip(&document.joints) {
        assert_eq!(
            (&a.name, a.parent, &a.body, a.placement),
            (&b.name, b.parent, &b.body, b.placement)
        );
        assert_eq!(
            pinocchio.dofs[a.dof].name, document.dofs[b.dof].name,
            "{}",
            a.name
        );
    }
    assert_eq!(pinocchio.frames, document.frames);
    // The mimic joint follows its leader's DoF in either order.
    let finger_2 = |m: &Model| m.joints.iter().find(|j| j.name == "finger_2").unwrap().dof;
    assert_eq!(pinocchio.dofs[finger_2(&pinocchio)].name, "finger_1");
    assert_eq!(document.dofs[finger_2(&document)].name, "finger_1");
    // Back to the document order.
    assert_eq!(pinocchio.with_joint_order(&DOCUMENT).unwrap(), document);
}

#[test]
fn any_permutation_is_an_order_not_only_parents_first() {
    let document = tree();
    let reversed: Vec<&str> = DOCUMENT.iter().rev().copied().collect();
    let model = document.with_joint_order(&reversed).unwrap();
    assert_eq!(model.dof_names(), reversed);
    // elbow_a (child of z_shoulder) now comes before z_shoulder.
    let at = |n: &str| model.dof_index(n).unwrap();
    assert!(at("elbow_a") < at("z_shoulder"));
    assert_eq!(model.dof_limits()[at("elbow_a")].unwrap().upper, 0.2);
}

#[test]
fn a_chain_has_one_order() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/ur5.urdf"))
        .unwrap();
    let document = Model::from_urdf_str(&text, "ur5.urdf").unwrap();
    let pinocchio =
        Model::from_urdf_str_ordered(&text, "ur5.urdf", &JointOrder::Pinocchio).unwrap();
    assert_eq!(document, pinocchio);
}

/// The messages of every defect of `names`, one per line.
fn defects(names: &[&str]) -> Vec<String> {
    tree()
        .joint_order_defects(names)
        .iter()
        .map(ToString::to_string)
        .collect()
}

#[test]
fn every_defect_of_a_list_is_named() {
    let mut names = PINOCCHIO.to_vec();
    names[1] = "a11";
    names[3] = "m_mount";
    names[4] = "finger_2";
    names.push("A_tool");
    assert_eq!(
        defects(&names),
        [
            "order_tree.urdf: joint order, entry 1: no moving joint named \"a11\"; did you mean \"a10\", \"a9\"?",
            "order_tree.urdf: joint order, entry 3: joint \"m_mount\" is fixed and has no DoF",
            "order_tree.urdf: joint order, entry 4: joint \"finger_2\" is a <mimic> of \"finger_1\" and has no DoF of its own",
            "order_tree.urdf: joint order, entry 9: \"A_tool\" is listed twice (also entry 0)",
            "order_tree.urdf: joint order: it lacks \"y_wrist\", \"finger_1\", \"a10\": name each of the robot's 9 DoFs once",
        ]
    );
    assert!(defects(&PINOCCHIO).is_empty());
    // with_joint_order reports the first, as a BadJointOrder naming the entry.
    let e = tree().with_joint_order(&names).unwrap_err();
    assert!(
        matches!(e.kind, ErrorKind::BadJointOrder { entry: Some(1), .. }),
        "{e:?}"
    );
    let e = tree().with_joint_order(&["a9"]).unwrap_err();
    assert!(
        matches!(e.kind, ErrorKind::BadJointOrder { entry: None, .. }),
        "{e:?}"
    );
    assert!(tree().with_joint_order::<&str>(&[]).is_err());
}

#[test]
fn a_huge_wrong_list_reports_a_bounded_number_of_entries() {
    let names: Vec<String> = (0..100_000).map(|i| format!("nope{i}")).collect();
    let found = tree().joint_order_defects(&names);
    assert_eq!(found.len(), kinodyn_model::order::MAX_ENTRY_DEFECTS + 1);
}

#[test]
fn hostile_names_are_shown_escaped() {
    let mut names = PINOCCHIO.to_vec();
    names[0] = "A_tool\n\u{202e}x";
    let shown = defects(&names)[0].clone();
    assert!(
        !shown.contains('\n') && !shown.contains('\u{202e}'),
        "{shown}"
    );
}
