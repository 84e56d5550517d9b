//! Joint orders end to end, against Pinocchio.
//!
//! `robots/extra/order_tree.urdf` is a branched tree whose DoF order in the
//! URDF's document order differs from Pinocchio's (children by joint name).
//! Its fixture `fixtures/pinocchio/order_tree.json` holds Pinocchio's
//! numbers in Pinocchio's order. Here:
//! - a robot generated with `joint_order = pinocchio` takes the fixture's
//!   arrays as they are, index for index;
//! - the same robot in document order gives other numbers for them (the
//!   silent mistake the option prevents), and right ones through a
//!   `kinodyn::JointMap`;
//! - an order where children come before their parents works too;
//! - on every fixture, Pinocchio's order as kinodyn computes it is the
//!   fixture's `joint_names`.

use kinodyn::{JointMap, JointOrder, Robot, Samples, Tolerance, check};
use kinodyn_tests::fixtures::{self, Fixture, Sample};

#[kinodyn::derive_robot(
    "../robots/extra/order_tree.urdf",
    ee = "tip",
    joint_order = pinocchio
)]
struct PinocchioOrder;

#[kinodyn::derive_robot(
    "../robots/extra/order_tree.urdf",
    ee = "tip",
    functions = [kinematics, mass_matrix, gravity, inverse_dynamics, forward_dynamics]
)]
struct DocumentOrder;

/// Children before parents (`elbow_a` before `z_shoulder`, `finger_1` before `y_wrist`).
#[kinodyn::derive_robot(
    "../robots/extra/order_tree.urdf",
    ee = "tip",
    joint_order = ["a9", "a10", "A_tool", "finger_1", "y_wrist", "elbow_a", "elbow_b", "z_shoulder", "Ω_spin"],
    functions = [kinematics, mass_matrix, gravity, inverse_dynamics, forward_dynamics]
)]
struct ChildrenFirst;

const N: usize = 9;

fn fixture() -> Fixture {
    let path = fixtures::dir().join("order_tree.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn arr(v: &[f64]) -> [f64; N] {
    v.try_into().expect("9 values")
}

fn flat<const R: usize>(m: &[[f64; N]; R]) -> Vec<f64> {
    m.iter().flatten().copied().collect()
}

/// Worst |ours − truth| / max(1, |truth|).
fn worst(ours: &[f64], truth: &[f64]) -> f64 {
    assert_eq!(ours.len(), truth.len());
    ours.iter()
        .zip(truth)
        .map(|(a, b)| (a - b).abs() / b.abs().max(1.0))
        .fold(0.0, f64::max)
}

/// Pose, Jacobian, J̇q̇, H, g, τ and forward dynamics of one sample, each
/// as `(name, ours, truth)`; `eval` computes ours (in the fixture's order).
type Outputs = Vec<(&'static str, Vec<f64>, Vec<f64>)>;

fn pairs(s: &Sample, ours: [Vec<f64>; 7]) -> Outputs {
    let truth = [
        &s.ee_pos,
        &s.jacobian,
        &s.jdot_qd,
        &s.h,
        &s.g,
        &s.tau,
        &s.aba_qdd,
    ];
    let names = ["ee_pos", "jacobian", "jdot_qd", "H", "g", "tau", "aba_qdd"];
    names
        .into_iter()
        .zip(ours)
        .zip(truth)
        .map(|((n, o), t)| (n, o, t.clone()))
        .collect()
}

fn assert_close(what: &str, outputs: &[Outputs], tolerance: f64) {
    for (s, sample) in outputs.iter().enumerate() {
        for (name, ours, truth) in sample {
            let e = worst(ours, truth);
            assert!(e <= tolerance, "{what}, sample {s}: {name} off by {e:e}");
        }
    }
}

#[test]
fn pinocchio_order_takes_pinocchio_arrays_as_they_are() {
    let f = fixture();
    assert_eq!(PinocchioOrder::JOINT_NAMES.to_vec(), f.joint_names);
    let outputs: Vec<Outputs> = f
        .samples
        .iter()
        .map(|s| {
            let (q, qd, qdd, tau) = (arr(&s.q), arr(&s.qd), arr(&s.qdd), arr(&s.tau));
            let (p, _) = PinocchioOrder::fk(&q);
            pairs(
                s,
                [
                    p.to_vec(),
                    flat(&PinocchioOrder::jacobian(&q)),
                    PinocchioOrder::jdot_qd(&q, &qd).to_vec(),
                    flat(&PinocchioOrder::mass_matrix(&q)),
                    PinocchioOrder::gravity(&q).to_vec(),
                    PinocchioOrder::inverse_dynamics(&q, &qd, &qdd).to_vec(),
                    PinocchioOrder::forward_dynamics(&q, &qd, &tau).to_vec(),
                ],
            )
        })
        .collect();
    assert_close("joint_order = pinocchio", &outputs, 1e-9);
    // Its model (what the check harness uses) is in the same order.
    assert_eq!(
        PinocchioOrder::model().dof_names(),
        PinocchioOrder::JOINT_NAMES
    );
    let report =
        check::<PinocchioOrder, N>(&Samples::random::<PinocchioOrder>(200, 7), Tolerance(1e-10));
    assert!(report.passed(), "{report}");
}

#[test]
fn document_order_needs_the_map() {
    let f = fixture();
    assert_ne!(DocumentOrder::JOINT_NAMES.to_vec(), f.joint_names);
    // Unmapped, Pinocchio's arrays give other numbers, and no error.
    let s = &f.samples[0];
    let h = flat(&DocumentOrder::mass_matrix(&arr(&s.q)));
    assert!(worst(&h, &s.h) > 1e-3, "the orders should disagree");
    // Through the map, the right ones.
    let map = JointMap::new(&f.joint_names, DocumentOrder::JOINT_NAMES).unwrap();
    assert!(!map.is_identity());
    let outputs: Vec<Outputs> = f
        .samples
        .iter()
        .map(|s| {
            let [q, qd, qdd, tau] = [&s.q, &s.qd, &s.qdd, &s.tau].map(|v| map.to_robot(&arr(v)));
            let (p, _) = DocumentOrder::fk(&q);
            pairs(
                s,
                [
                    p.to_vec(),
                    flat(&map.columns_from_robot(&DocumentOrder::jacobian(&q))),
                    DocumentOrder::jdot_qd(&q, &qd).to_vec(),
                    flat(&map.matrix_from_robot(&DocumentOrder::mass_matrix(&q))),
                    map.from_robot(&DocumentOrder::gravity(&q)).to_vec(),
                    map.from_robot(&DocumentOrder::inverse_dynamics(&q, &qd, &qdd))
                        .to_vec(),
                    map.from_robot(&DocumentOrder::forward_dynamics(&q, &qd, &tau))
                        .to_vec(),
                ],
            )
        })
        .collect();
    assert_close("document order through JointMap", &outputs, 1e-9);
}

#[test]
fn children_may_come_before_their_parents() {
    let f = fixture();
    let map = JointMap::new(&f.joint_names, ChildrenFirst::JOINT_NAMES).unwrap();
    let outputs: Vec<Outputs> = f
        .samples
        .iter()
        .map(|s| {
            let [q, qd, qdd, tau] = [&s.q, &s.qd, &s.qdd, &s.tau].map(|v| map.to_robot(&arr(v)));
            let (p, _) = ChildrenFirst::fk(&q);
            pairs(
                s,
                [
                    p.to_vec(),
                    flat(&map.columns_from_robot(&ChildrenFirst::jacobian(&q))),
                    ChildrenFirst::jdot_qd(&q, &qd).to_vec(),
                    flat(&map.matrix_from_robot(&ChildrenFirst::mass_matrix(&q))),
                    map.from_robot(&ChildrenFirst::gravity(&q)).to_vec(),
                    map.from_robot(&ChildrenFirst::inverse_dynamics(&q, &qd, &qdd))
                        .to_vec(),
                    map.from_robot(&ChildrenFirst::forward_dynamics(&q, &qd, &tau))
                        .to_vec(),
                ],
            )
        })
        .collect();
    assert_close("children first", &outputs, 1e-9);
    let report =
        check::<ChildrenFirst, N>(&Samples::random::<ChildrenFirst>(200, 8), Tolerance(1e-10));
    assert!(report.passed(), "{report}");
}

#[test]
fn pinocchio_order_is_every_fixtures_order() {
    let all = fixtures::load_all();
    assert!(all.len() >= 13, "only {} fixtures", all.len());
    for (name, f) in all {
        let model =
            kinodyn::Model::from_urdf_str_ordered(f.urdf_text(), &name, &JointOrder::Pinocchio)
                .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(model.dof_names(), f.joint_names, "{name}");
    }
}
