// The synthetic robots of the scaling table, shared by build.rs and the
// binary (`include!`d by both): name, moving joints, branching probability
// (0 = serial chain), seed of `kinodyn::Rng`.
//
// Every robot is `kinodyn::synthetic::random_urdf` with `spec()` below:
// revolute joints only (no continuous, prismatic nor mimic joints), no
// massless links, every joint limited (urdfdom, and so Pinocchio, refuses a
// revolute joint without `<limit>`), no fixed joints between the moving ones,
// and the fixed chain to the end-effector link `ee` on the last body (fixed
// joints are merged into their parent body by both kinodyn and Pinocchio).
// Axes and origins stay random: axis-aligned of either sign, arbitrary unit
// or unnormalised axes; zero, quarter-turn or arbitrary rpy.
pub const SCALING_ROBOTS: &[(&str, usize, f64, u64)] = &[
    ("chain2", 2, 0.0, 1302),
    ("chain4", 4, 0.0, 1304),
    ("chain8", 8, 0.0, 1308),
    ("chain16", 16, 0.0, 1316),
    ("chain32", 32, 0.0, 1332),
    ("chain64", 64, 0.0, 1364),
    ("chain128", 128, 0.0, 13128),
    ("chain200", 200, 0.0, 13200),
    ("tree32", 32, 0.5, 2332),
    ("tree64", 64, 0.5, 2364),
    ("tree128", 128, 0.5, 23128),
];

/// The `SyntheticSpec` of a robot of the table.
pub fn scaling_spec(joints: usize, branching: f64) -> kinodyn::synthetic::SyntheticSpec {
    kinodyn::synthetic::SyntheticSpec {
        joints,
        branching,
        prismatic: 0.0,
        continuous: 0.0,
        fixed: 0.0,
        mimic: 0.0,
        massless: 0.0,
        limitless: 0.0,
        ee_chain: true,
        quirks: false,
    }
}
