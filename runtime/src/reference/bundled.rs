//! The bundled robots and seeded synthetic ones, for the reference's unit
//! tests.

use crate::Rng;
use crate::model::{JointKind, Model};
use crate::synthetic::{SyntheticSpec, random_model};

/// The bundled URDFs: `robots/` and `robots/extra/`.
pub const URDFS: [(&str, &str); 13] = [
    ("panda", include_str!("../../../robots/panda.urdf")),
    (
        "panda_fingers",
        include_str!("../../../robots/panda_fingers.urdf"),
    ),
    ("ur5", include_str!("../../../robots/ur5.urdf")),
    (
        "double_pendulum_continuous",
        include_str!("../../../robots/double_pendulum_continuous.urdf"),
    ),
    (
        "allegro_right_hand",
        include_str!("../../../robots/extra/allegro_right_hand.urdf"),
    ),
    (
        "baxter_left_arm",
        include_str!("../../../robots/extra/baxter_left_arm.urdf"),
    ),
    (
        "kinova_j2s6s200",
        include_str!("../../../robots/extra/kinova_j2s6s200.urdf"),
    ),
    (
        "kuka_iiwa",
        include_str!("../../../robots/extra/kuka_iiwa.urdf"),
    ),
    (
        "panda_mimic",
        include_str!("../../../robots/extra/panda_mimic.urdf"),
    ),
    (
        "tiago_pro",
        include_str!("../../../robots/extra/tiago_pro.urdf"),
    ),
    ("ur10", include_str!("../../../robots/extra/ur10.urdf")),
    ("xarm7", include_str!("../../../robots/extra/xarm7.urdf")),
    ("z1", include_str!("../../../robots/extra/z1.urdf")),
];

/// The bundled URDFs as models.
pub fn bundled_models() -> Vec<(String, Model)> {
    URDFS
        .iter()
        .map(|(name, text)| {
            let model = Model::from_urdf_str(text, name).unwrap_or_else(|e| panic!("{name}: {e}"));
            (name.to_string(), model)
        })
        .collect()
}

/// `count` synthetic robots from seed `first` on, alternately chains of
/// `2 + seed % chain` joints and trees of `3 + seed % tree`, with prismatic
/// and continuous joints and, for every third, mimic joints; `spec` can
/// change the rest (e.g. no massless links). At least one has a mimic and
/// one a prismatic joint.
pub fn synthetic(
    first: u64,
    count: u64,
    (chain, tree): (usize, usize),
    adjust: impl Fn(SyntheticSpec) -> SyntheticSpec,
) -> Vec<(String, Model)> {
    let mut out = Vec::new();
    for seed in 0..count {
        let mut rng = Rng::new(first + seed);
        let base = if seed % 2 == 0 {
            SyntheticSpec::chain(2 + (seed as usize % chain))
        } else {
            SyntheticSpec::tree(3 + (seed as usize % tree))
        };
        let spec = adjust(SyntheticSpec {
            prismatic: 0.3,
            continuous: 0.2,
            mimic: if seed % 3 == 2 { 0.4 } else { 0.0 },
            ..base
        });
        out.push((format!("synthetic {seed}"), random_model(&mut rng, &spec)));
    }
    assert!(
        out.iter()
            .any(|(_, m)| m.joints.iter().any(|j| j.is_mimic()))
    );
    assert!(
        out.iter()
            .any(|(_, m)| m.joints.iter().any(|j| j.kind == JointKind::Prismatic))
    );
    out
}
