//! The bundled robots, for the reference's unit tests.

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
