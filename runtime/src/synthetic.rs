//! Random robots as URDF text: fuzzing the parser and property-testing
//! everything downstream on shapes no bundled robot has.
//!
//! [`random_urdf`] writes a valid fixed-base URDF from a [`SyntheticSpec`]:
//! chains or trees of revolute, continuous and prismatic joints, fixed joints
//! in between (and a fixed chain to an end-effector link called
//! [`EE_LINK`]), optional `<mimic>` joints, random unit axes (axis-aligned,
//! negative, arbitrary, sometimes written unnormalised), random origins,
//! physically valid inertias written in rotated axes with a random inertial
//! `rpy`, massless links and limits. With [`SyntheticSpec::quirks`] it also
//! writes what real URDFs contain and the parser must take in its stride:
//! an XML header, comments, `<visual>`/`<collision>` with mesh names, links
//! in shuffled document order, runs of tabs and newlines inside number lists
//! and exponent notation.
//!
//! The same [`Rng`] seed gives the same text. Moving joints are named
//! `joint0`, `joint1`, … in creation order, which is not necessarily the
//! model's depth-first order.
//!
//! ```
//! use kinodyn::Rng;
//! use kinodyn::synthetic::{random_model, SyntheticSpec, EE_LINK};
//! let model = random_model(&mut Rng::new(7), &SyntheticSpec::tree(12));
//! assert_eq!(model.dof(), 12);
//! assert!(model.frame(EE_LINK).is_ok());
//! ```

use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt::Write as _;

use kinodyn_model::Model;
use kinodyn_model::pose::{Mat3, Vec3, rotate_tensor, rpy_to_matrix};

use crate::Rng;

/// Name of the end-effector link written when [`SyntheticSpec::ee_chain`] is set.
pub const EE_LINK: &str = "ee";

/// What kind of random robot [`random_urdf`] writes. Probabilities are per
/// joint (or per link) and are clamped to `[0, 1]`.
#[derive(Clone, Debug, PartialEq)]
pub struct SyntheticSpec {
    /// Number of moving joints (revolute, continuous, prismatic), mimic ones included.
    pub joints: usize,
    /// Probability that a joint hangs from a random earlier body (or the
    /// base) rather than from the last one: `0` gives a chain.
    pub branching: f64,
    /// Probability that a moving joint is prismatic.
    pub prismatic: f64,
    /// Probability that a moving joint is continuous (else revolute).
    pub continuous: f64,
    /// Probability of one or two fixed joints (with their links) inserted
    /// before a moving joint, and of a fixed chain hung at a leaf.
    pub fixed: f64,
    /// Probability that a joint (never the first) is a `<mimic>` of an
    /// earlier one, possibly itself a mimic; the DoF count is then
    /// `joints` minus the number of mimics.
    pub mimic: f64,
    /// Probability that a link has no mass (no `<inertial>`, or a zero one).
    pub massless: f64,
    /// Probability that a revolute or prismatic joint has no `<limit>`.
    pub limitless: f64,
    /// Hang a chain of 1 to 3 fixed joints ending in [`EE_LINK`] on the last body.
    pub ee_chain: bool,
    /// Write real-URDF noise (see the module documentation).
    pub quirks: bool,
}

impl Default for SyntheticSpec {
    /// Six joints, a few branches, every joint type, some fixed joints, no mimic.
    fn default() -> Self {
        SyntheticSpec {
            joints: 6,
            branching: 0.3,
            prismatic: 0.2,
            continuous: 0.2,
            fixed: 0.2,
            mimic: 0.0,
            massless: 0.1,
            limitless: 0.1,
            ee_chain: true,
            quirks: true,
        }
    }
}

impl SyntheticSpec {
    /// A serial chain of `joints` moving joints.
    pub fn chain(joints: usize) -> SyntheticSpec {
        SyntheticSpec {
            joints,
            branching: 0.0,
            ..SyntheticSpec::default()
        }
    }

    /// A branching tree of `joints` moving joints.
    pub fn tree(joints: usize) -> SyntheticSpec {
        SyntheticSpec {
            joints,
            branching: 0.5,
            ..SyntheticSpec::default()
        }
    }
}

/// The joint types written.
#[derive(Clone, Copy, PartialEq)]
enum Type {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
}

struct JointRecord {
    name: String,
    kind: Type,
    parent: usize,
    child: usize,
    mimic: Option<(String, f64, f64)>,
}

/// A random valid URDF text (see the module documentation).
pub fn random_urdf(rng: &mut Rng, spec: &SyntheticSpec) -> String {
    let p = |x: f64| x.clamp(0.0, 1.0);
    // Links by index: 0 is the root `base`.
    let mut links: Vec<String> = vec!["base".to_string()];
    let mut joints: Vec<JointRecord> = Vec::new();
    let mut moving_bodies: Vec<usize> = Vec::new(); // child link of each moving joint
    let mut moving_names: Vec<String> = Vec::new();
    let mut fixed_count = 0;
    let mut add_fixed =
        |links: &mut Vec<String>, joints: &mut Vec<JointRecord>, parent: usize, name: String| {
            let child = links.len();
            links.push(name);
            joints.push(JointRecord {
                name: format!("fixed_joint{fixed_count}"),
                kind: Type::Fixed,
                parent,
                child,
                mimic: None,
            });
            fixed_count += 1;
            child
        };

    for i in 0..spec.joints {
        let mut parent = match moving_bodies.last() {
            Some(&last) if !rng.chance(p(spec.branching)) => last,
            _ if moving_bodies.is_empty() => 0,
            _ => {
                // A random earlier body, or the base.
                let k = rng.below(moving_bodies.len() + 1);
                if k == moving_bodies.len() {
                    0
                } else {
                    moving_bodies[k]
                }
            }
        };
        if rng.chance(p(spec.fixed)) {
            for _ in 0..1 + rng.below(2) {
                let name = format!("fixed_link{}", links.len());
                parent = add_fixed(&mut links, &mut joints, parent, name);
            }
        }
        let u = rng.unit();
        let kind = if u < p(spec.prismatic) {
            Type::Prismatic
        } else if u < p(spec.prismatic) + p(spec.continuous) {
            Type::Continuous
        } else {
            Type::Revolute
        };
        let mimic = (i > 0 && rng.chance(p(spec.mimic))).then(|| {
            let leader = moving_names[rng.below(moving_names.len())].clone();
            (leader, rng.uniform(-2.0, 2.0), rng.uniform(-0.5, 0.5))
        });
        let child = links.len();
        links.push(format!("link{i}"));
        let name = format!("joint{i}");
        moving_names.push(name.clone());
        joints.push(JointRecord {
            name,
            kind,
            parent,
            child,
            mimic,
        });
        moving_bodies.push(child);
    }
    // Fixed chains at some leaves, and the end-effector chain on the last body.
    let has_children: Vec<bool> = (0..links.len())
        .map(|l| joints.iter().any(|j| j.parent == l))
        .collect();
    for &leaf in moving_bodies.iter().filter(|&&b| !has_children[b]) {
        if rng.chance(p(spec.fixed)) {
            let mut at = leaf;
            for _ in 0..1 + rng.below(3) {
                let name = format!("fixed_link{}", links.len());
                at = add_fixed(&mut links, &mut joints, at, name);
            }
        }
    }
    if spec.ee_chain {
        let mut at = moving_bodies.last().copied().unwrap_or(0);
        for k in 0..rng.below(3) {
            at = add_fixed(&mut links, &mut joints, at, format!("ee_mount{k}"));
        }
        add_fixed(&mut links, &mut joints, at, EE_LINK.to_string());
    }

    let mut w = Writer {
        rng,
        quirks: spec.quirks,
        out: String::new(),
    };
    w.robot(&links, &joints, p(spec.massless), p(spec.limitless));
    w.out
}

/// [`random_urdf`] parsed into a [`Model`].
///
/// # Panics
///
/// Only if the generator wrote an invalid URDF, which is a bug in this module.
pub fn random_model(rng: &mut Rng, spec: &SyntheticSpec) -> Model {
    let text = random_urdf(rng, spec);
    match Model::from_urdf_str(&text, "<synthetic>") {
        Ok(model) => model,
        Err(e) => panic!("kinodyn::synthetic wrote an invalid URDF ({e}):\n{text}"),
    }
}

struct Writer<'r> {
    rng: &'r mut Rng,
    quirks: bool,
    out: String,
}

impl Writer<'_> {
    fn robot(&mut self, links: &[String], joints: &[JointRecord], massless: f64, limitless: f64) {
        if self.quirks {
            self.out
                .push_str("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n");
            self.out.push_str(
                "<!-- generated by kinodyn::synthetic; <link name=\"not_a_link\"/> -->\n",
            );
            self.out.push_str(
                "<robot name=\"synthetic\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n",
            );
            self.out
                .push_str("  <material name=\"grey\"><color rgba=\"0.5 0.5 0.5 1\"/></material>\n");
        } else {
            self.out.push_str("<robot name=\"synthetic\">\n");
        }
        let mut order: Vec<usize> = (0..links.len()).collect();
        if self.quirks {
            // Document order of links does not matter (that of joints does).
            for i in (1..order.len()).rev() {
                let j = self.rng.below(i + 1);
                order.swap(i, j);
            }
        }
        for &l in &order {
            self.link(&links[l], massless);
        }
        for joint in joints {
            self.joint(joint, &links[joint.parent], &links[joint.child], limitless);
        }
        self.out.push_str("</robot>\n");
    }

    fn link(&mut self, name: &str, massless: f64) {
        let _ = writeln!(self.out, "  <link name=\"{name}\">");
        if self.quirks && self.rng.chance(0.3) {
            let _ = write!(
                self.out,
                "    <visual><geometry><mesh filename=\"package://synthetic/meshes/{name}.stl\"/></geometry><material name=\"grey\"/></visual>\n    <collision><geometry><box size=\"0.1 0.1 0.1\"/></geometry></collision>\n"
            );
        }
        if self.rng.chance(massless) {
            if self.rng.chance(0.5) {
                self.out.push_str(
                    "    <inertial><mass value=\"0\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial>\n",
                );
            }
        } else {
            let mass = self.rng.uniform(0.1, 5.0);
            // A box's principal moments: a + b - c = m z²/6 > 0, a margin
            // far above the parser's triangle tolerance.
            let [x, y, z] = [0, 1, 2].map(|_| self.rng.uniform(0.02, 0.5));
            let principal = [
                mass / 12.0 * (y * y + z * z),
                mass / 12.0 * (x * x + z * z),
                mass / 12.0 * (x * x + y * y),
            ];
            let diagonal: Mat3 = [
                [principal[0], 0.0, 0.0],
                [0.0, principal[1], 0.0],
                [0.0, 0.0, principal[2]],
            ];
            // Principal axes turned away from the inertial frame (off-diagonal
            // terms), and the inertial frame itself turned by its rpy.
            let t = if self.rng.chance(0.7) {
                rotate_tensor(&rpy_to_matrix(self.angles()), &diagonal)
            } else {
                diagonal
            };
            let com = [0, 1, 2].map(|_| self.rng.uniform(-0.2, 0.2));
            let rpy = if self.rng.chance(0.5) {
                self.angles()
            } else {
                [0.0; 3]
            };
            let origin = self.origin(com, rpy);
            let mass = self.number(mass);
            let i = [t[0][0], t[0][1], t[0][2], t[1][1], t[1][2], t[2][2]].map(|x| self.number(x));
            let _ = write!(
                self.out,
                "    <inertial>\n      {origin}\n      <mass value=\"{mass}\"/>\n      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>\n    </inertial>\n",
                i[0], i[1], i[2], i[3], i[4], i[5]
            );
        }
        self.out.push_str("  </link>\n");
    }

    fn joint(&mut self, joint: &JointRecord, parent: &str, child: &str, limitless: f64) {
        let kind = match joint.kind {
            Type::Revolute => "revolute",
            Type::Continuous => "continuous",
            Type::Prismatic => "prismatic",
            Type::Fixed => "fixed",
        };
        let _ = write!(
            self.out,
            "  <joint name=\"{}\" type=\"{kind}\">\n    <parent link=\"{parent}\"/>\n    <child link=\"{child}\"/>\n",
            joint.name
        );
        if joint.kind != Type::Fixed || self.rng.chance(0.9) {
            let xyz = [0, 1, 2].map(|_| self.rng.uniform(-0.5, 0.5));
            let rpy = self.angles();
            let origin = self.origin(xyz, rpy);
            let _ = writeln!(self.out, "    {origin}");
        }
        if joint.kind == Type::Fixed {
            if self.quirks && self.rng.chance(0.2) {
                // Meaningless on a fixed joint, and accepted.
                self.out.push_str("    <axis xyz=\"0 0 0\"/>\n");
            }
        } else {
            let axis = self.axis();
            let axis = self.list(axis);
            let _ = writeln!(self.out, "    <axis xyz=\"{axis}\"/>");
        }
        let (effort, velocity) = (self.rng.uniform(1.0, 200.0), self.rng.uniform(0.5, 5.0));
        let (effort, velocity) = (self.number(effort), self.number(velocity));
        let limits = match joint.kind {
            Type::Revolute if !self.rng.chance(limitless) => {
                Some((self.rng.uniform(-PI, -0.1), self.rng.uniform(0.1, PI)))
            }
            Type::Prismatic if !self.rng.chance(limitless) => {
                Some((self.rng.uniform(-0.3, 0.0), self.rng.uniform(0.01, 0.3)))
            }
            Type::Continuous if self.rng.chance(0.5) => {
                let _ = writeln!(
                    self.out,
                    "    <limit effort=\"{effort}\" velocity=\"{velocity}\"/>"
                );
                None
            }
            _ => None,
        };
        if let Some((lower, upper)) = limits {
            let (lower, upper) = (self.number(lower), self.number(upper));
            let _ = writeln!(
                self.out,
                "    <limit lower=\"{lower}\" upper=\"{upper}\" effort=\"{effort}\" velocity=\"{velocity}\"/>"
            );
        }
        if let Some((leader, multiplier, offset)) = &joint.mimic {
            let (multiplier, offset) = (self.number(*multiplier), self.number(*offset));
            let _ = writeln!(
                self.out,
                "    <mimic joint=\"{leader}\" multiplier=\"{multiplier}\" offset=\"{offset}\"/>"
            );
        }
        if self.quirks && self.rng.chance(0.3) {
            self.out
                .push_str("    <dynamics damping=\"0.1\" friction=\"0\"/>\n");
        }
        self.out.push_str("  </joint>\n");
    }

    /// Axis-aligned (either sign), arbitrary unit, or arbitrary unnormalised.
    fn axis(&mut self) -> Vec3 {
        let u = self.rng.unit();
        if u < 0.4 {
            let mut axis = [0.0; 3];
            axis[self.rng.below(3)] = if self.rng.chance(0.5) { 1.0 } else { -1.0 };
            axis
        } else if u < 0.85 {
            self.rng.unit_vector()
        } else {
            let s = self.rng.uniform(0.5, 3.0);
            self.rng.unit_vector().map(|x| x * s)
        }
    }

    /// Zero, quarter turns, or arbitrary angles.
    fn angles(&mut self) -> Vec3 {
        let u = self.rng.unit();
        if u < 0.2 {
            [0.0; 3]
        } else if u < 0.5 {
            [0, 1, 2].map(|_| (self.rng.below(5) as f64 - 2.0) * FRAC_PI_2)
        } else {
            [
                self.rng.uniform(-PI, PI),
                self.rng.uniform(-FRAC_PI_2, FRAC_PI_2),
                self.rng.uniform(-PI, PI),
            ]
        }
    }

    fn origin(&mut self, xyz: Vec3, rpy: Vec3) -> String {
        let xyz = self.list(xyz);
        if rpy == [0.0; 3] && self.rng.chance(0.5) {
            format!("<origin xyz=\"{xyz}\"/>")
        } else {
            let rpy = self.list(rpy);
            format!("<origin xyz=\"{xyz}\" rpy=\"{rpy}\"/>")
        }
    }

    /// Three numbers, separated by single spaces or (quirks) runs of whitespace.
    fn list(&mut self, v: Vec3) -> String {
        let [a, b, c] = v.map(|x| self.number(x));
        if self.quirks && self.rng.chance(0.2) {
            let separators = [" ", "  ", "\t", "\n          ", " \t "];
            let s = |rng: &mut Rng| separators[rng.below(separators.len())];
            let (lead, s1, s2, tail) = (s(self.rng), s(self.rng), s(self.rng), s(self.rng));
            format!("{lead}{a}{s1}{b}{s2}{c}{tail}")
        } else {
            format!("{a} {b} {c}")
        }
    }

    /// Shortest round-trip decimal, or (quirks) exponent notation.
    fn number(&mut self, x: f64) -> String {
        if self.quirks && self.rng.chance(0.1) {
            if self.rng.chance(0.5) {
                format!("{x:e}")
            } else {
                format!("{x:E}")
            }
        } else {
            format!("{x}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mimics(text: &str) -> usize {
        text.matches("<mimic ").count()
    }

    #[test]
    fn small_random_robots_parse_with_their_dof() {
        for seed in 0..200 {
            let mut rng = Rng::new(seed);
            let spec = SyntheticSpec {
                joints: 1 + rng.below(12),
                branching: rng.unit(),
                prismatic: rng.uniform(0.0, 0.5),
                continuous: rng.uniform(0.0, 0.5),
                fixed: rng.uniform(0.0, 0.6),
                mimic: if seed % 4 == 3 { 0.3 } else { 0.0 },
                massless: rng.uniform(0.0, 0.5),
                limitless: rng.uniform(0.0, 0.5),
                ee_chain: seed % 5 != 0,
                quirks: seed % 2 == 0,
            };
            let text = random_urdf(&mut rng, &spec);
            let model = Model::from_urdf_str(&text, "<synthetic>")
                .unwrap_or_else(|e| panic!("seed {seed}: {e}\n{text}"));
            assert_eq!(model.joints.len(), spec.joints, "seed {seed}");
            assert_eq!(model.dof(), spec.joints - mimics(&text), "seed {seed}");
            assert_eq!(model.frame(EE_LINK).is_ok(), spec.ee_chain, "seed {seed}");
            for (i, j) in model.joints.iter().enumerate() {
                assert!(j.parent.is_none_or(|p| p < i));
                assert!((j.axis.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn same_seed_same_text() {
        let spec = SyntheticSpec::tree(20);
        assert_eq!(
            random_urdf(&mut Rng::new(3), &spec),
            random_urdf(&mut Rng::new(3), &spec)
        );
        assert_ne!(
            random_urdf(&mut Rng::new(3), &spec),
            random_urdf(&mut Rng::new(4), &spec)
        );
    }

    #[test]
    fn a_200_joint_tree() {
        let mut rng = Rng::new(200);
        let model = random_model(&mut rng, &SyntheticSpec::tree(200));
        assert_eq!(model.dof(), 200);
        let roots = model.joints.iter().filter(|j| j.parent.is_none()).count();
        let branched = (0..model.joints.len())
            .filter(|&b| model.joints.iter().filter(|j| j.parent == Some(b)).count() > 1)
            .count();
        assert!(
            roots + branched > 10,
            "a tree, not a chain: {roots} roots, {branched} branch points"
        );
        let ee = model.frame(EE_LINK).unwrap();
        assert!(ee.body.is_some());
    }

    #[test]
    fn a_50_joint_chain() {
        let mut rng = Rng::new(50);
        let model = random_model(&mut rng, &SyntheticSpec::chain(50));
        assert_eq!(model.dof(), 50);
        for (i, j) in model.joints.iter().enumerate() {
            assert_eq!(j.parent, i.checked_sub(1), "a chain");
            assert_eq!(j.name, format!("joint{i}"));
        }
        assert_eq!(model.frame(EE_LINK).unwrap().body, Some(49));
    }

    #[test]
    fn mimic_chains() {
        let spec = SyntheticSpec {
            mimic: 0.5,
            ..SyntheticSpec::chain(30)
        };
        let text = random_urdf(&mut Rng::new(9), &spec);
        let model = Model::from_urdf_str(&text, "<synthetic>").unwrap();
        assert!(mimics(&text) > 5);
        assert_eq!(model.dof(), 30 - mimics(&text));
        for j in model.joints.iter().filter(|j| j.is_mimic()) {
            assert!(!model.joints[model.dofs[j.dof].joint].is_mimic());
        }
    }

    #[test]
    fn without_quirks_every_joint_type_occurs() {
        let spec = SyntheticSpec {
            quirks: false,
            fixed: 0.5,
            ..SyntheticSpec::tree(40)
        };
        let text = random_urdf(&mut Rng::new(1), &spec);
        for kind in ["revolute", "continuous", "prismatic", "fixed"] {
            assert!(text.contains(&format!("type=\"{kind}\"")), "{kind}");
        }
        assert!(!text.contains('\t'));
        let model = Model::from_urdf_str(&text, "<synthetic>").unwrap();
        assert!(model.fixed_joints.len() > 5);
        assert!(model.joints.iter().any(|j| j.body.mass == 0.0));
    }
}
