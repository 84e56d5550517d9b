//! URDF element records → a validated [`Model`].
//!
//! [`build`] checks, in this order, and stops at the first defect:
//!
//! 1. names: no two links, no two joints share a name;
//! 2. each joint on its own: a supported type (revolute, continuous,
//!    prismatic, fixed, and floating or planar for the base), a non-zero
//!    axis on a moving joint, `lower <= upper`;
//! 3. each link on its own: mass `>= 0`, an inertia tensor that is positive
//!    semi-definite (eigenvalues `>= -PSD_TOLERANCE · largest`) and whose
//!    principal moments satisfy the triangle inequality
//!    (`a + b >= c · (1 − TRIANGLE_TOLERANCE)`);
//! 4. topology: joints name existing links, no link has two parent joints,
//!    no cycle, exactly one root. A robot without links is
//!    [`ErrorKind::NoLinks`]; when every link has a parent the links must
//!    form a cycle, and that [`ErrorKind::Cycle`] is reported (it names them);
//! 5. the base: a `floating` or `planar` joint must have the root link as
//!    parent and be its only joint; it becomes the model's [`Base`] (its
//!    child the root link, its origin [`Base::placement`]) and the world
//!    link is dropped; a planar joint's axis must be `0 0 1`;
//! 6. `<mimic>` (on moving joints; on a fixed joint it is ignored): the
//!    followed joint exists, is not fixed, and following does not loop.
//!    A mimic joint gets the DoF of the non-mimic joint at the end of its
//!    chain, with `multiplier` and `offset` composed along the chain.
//!
//! Every error names the element (`joint "elbow"`, `link "base"`,
//! `<robot>`) and the line of the innermost element at fault (the `<axis>`,
//! `<limit>`, `<mass>`, `<inertia>`, `<mimic>`, `<parent>` or `<child>`
//! when there is one).
//!
//! It then walks the tree depth-first from the root, the children of a link
//! in the document order of their `<joint>` elements, numbering the moving
//! joints as it meets them and merging fixed joints (see [`crate::model`]).
//! Every walk uses an explicit stack: a 100 000-link chain is fine.

use std::collections::HashMap;

use crate::error::{Error, ErrorKind};
use crate::model::{
    Base, BaseKind, Dof, Frame, Inertia, Joint, JointKind, Limits, Model, STANDARD_GRAVITY, Source,
};
use crate::pose::{Mat3, Pose, Vec3, rpy_to_matrix, symmetric_eigenvalues};
use crate::urdf::{self, Document};

/// Eigenvalues of an inertia tensor may be this far below zero, relative to
/// the largest one in magnitude (round-off, not bad data).
pub const PSD_TOLERANCE: f64 = 1e-12;

/// The triangle inequality of principal moments `a + b >= c` may be missed
/// by this fraction of `c`: the moments of an exactly flat plate, rounded to
/// 8 significant digits (7 in nearly all cases), still pass; a swapped or
/// mistyped moment does not.
pub const TRIANGLE_TOLERANCE: f64 = 1e-6;

/// How a URDF joint type is modelled.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Moving(JointKind),
    Fixed,
    Base(BaseKind),
}

/// Checks the records and builds the model; `path` and `hash` go into [`Source`].
pub fn build(doc: &Document, path: &str, hash: u64) -> Result<Model, Error> {
    let at = |line: u32, element: String, kind: ErrorKind| Error {
        file: path.to_string(),
        // 0: records without lines (converted from urdf-rs).
        line: (line > 0).then_some(line),
        element: Some(element),
        kind,
    };
    let joint_label = |j: &urdf::Joint| format!("joint \"{}\"", j.name);
    let link_label = |l: &urdf::Link| format!("link \"{}\"", l.name);
    let robot_label = || "<robot>".to_string();

    // 1. Names.
    let mut link_index: HashMap<&str, usize> = HashMap::with_capacity(doc.links.len());
    for (i, link) in doc.links.iter().enumerate() {
        if link_index.insert(&link.name, i).is_some() {
            let name = link.name.clone();
            return Err(at(
                link.line,
                link_label(link),
                ErrorKind::DuplicateName { name },
            ));
        }
    }
    let mut joint_index: HashMap<&str, usize> = HashMap::with_capacity(doc.joints.len());
    for (i, joint) in doc.joints.iter().enumerate() {
        if joint_index.insert(&joint.name, i).is_some() {
            let name = joint.name.clone();
            return Err(at(
                joint.line,
                joint_label(joint),
                ErrorKind::DuplicateName { name },
            ));
        }
    }

    // 2. Each joint on its own.
    let mut kinds = Vec::with_capacity(doc.joints.len());
    let mut axes = Vec::with_capacity(doc.joints.len());
    let mut limits = Vec::with_capacity(doc.joints.len());
    for joint in &doc.joints {
        let kind = match joint.kind.as_str() {
            "revolute" => Kind::Moving(JointKind::Revolute),
            "continuous" => Kind::Moving(JointKind::Continuous),
            "prismatic" => Kind::Moving(JointKind::Prismatic),
            "fixed" => Kind::Fixed,
            "floating" => Kind::Base(BaseKind::Floating),
            "planar" => Kind::Base(BaseKind::Planar),
            other => {
                let kind = other.to_string();
                return Err(at(
                    joint.line,
                    joint_label(joint),
                    ErrorKind::UnsupportedJoint { kind },
                ));
            }
        };
        let axis = match kind {
            Kind::Fixed | Kind::Base(BaseKind::Floating | BaseKind::Fixed) => [1.0, 0.0, 0.0],
            Kind::Moving(_) | Kind::Base(BaseKind::Planar) => normalised(joint.axis)
                .ok_or_else(|| at(joint.axis_line, joint_label(joint), ErrorKind::ZeroAxis))?,
        };
        let limit = match (kind, joint.limit) {
            (Kind::Moving(JointKind::Revolute | JointKind::Prismatic), Some(l)) => {
                if l.lower > l.upper {
                    let (lower, upper) = (l.lower, l.upper);
                    return Err(at(
                        l.line,
                        joint_label(joint),
                        ErrorKind::BadLimits { lower, upper },
                    ));
                }
                Some(Limits {
                    lower: l.lower,
                    upper: l.upper,
                    effort: l.effort,
                    velocity: l.velocity,
                })
            }
            // Continuous joints have no position limits, whatever <limit> says
            // (exporters write lower="0" upper="0"); fixed joints have no DoF.
            _ => None,
        };
        kinds.push(kind);
        axes.push(axis);
        limits.push(limit);
    }

    // 3. Each link on its own.
    let mut link_inertia = Vec::with_capacity(doc.links.len());
    for link in &doc.links {
        link_inertia.push(match &link.inertial {
            None => Inertia::ZERO,
            Some(inertial) => {
                let label = link_label(link);
                checked_inertia(inertial).map_err(|(line, kind)| at(line, label, kind))?
            }
        });
    }

    // 4. Topology.
    let mut parent_joint: Vec<Option<usize>> = vec![None; doc.links.len()];
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); doc.links.len()];
    let mut ends = Vec::with_capacity(doc.joints.len());
    for (j, joint) in doc.joints.iter().enumerate() {
        let find = |name: &str, role: &'static str, line: u32| {
            link_index.get(name).copied().ok_or_else(|| {
                let link = name.to_string();
                at(
                    line,
                    joint_label(joint),
                    ErrorKind::UnknownLink { role, link },
                )
            })
        };
        let parent = find(&joint.parent, "parent", joint.parent_line)?;
        let child = find(&joint.child, "child", joint.child_line)?;
        if let Some(first) = parent_joint[child] {
            let first = doc.joints[first].name.clone();
            return Err(at(
                joint.line,
                joint_label(joint),
                ErrorKind::TwoParents {
                    link: joint.child.clone(),
                    first,
                    second: joint.name.clone(),
                },
            ));
        }
        parent_joint[child] = Some(j);
        children[parent].push(j);
        ends.push((parent, child));
    }
    let roots: Vec<usize> = (0..doc.links.len())
        .filter(|&l| parent_joint[l].is_none())
        .collect();
    if doc.links.is_empty() {
        return Err(at(doc.line, robot_label(), ErrorKind::NoLinks));
    }
    // Every link reachable from a root, or one is on (or hangs below) a cycle.
    let mut reached = vec![false; doc.links.len()];
    let mut stack = roots.clone();
    while let Some(l) = stack.pop() {
        reached[l] = true;
        stack.extend(children[l].iter().map(|&j| ends[j].1));
    }
    if let Some(start) = reached.iter().position(|r| !r) {
        let (links, closing) = cycle_from(start, &parent_joint, &ends);
        let names = links.iter().map(|&l| doc.links[l].name.clone()).collect();
        let joint = &doc.joints[closing];
        return Err(at(
            joint.line,
            joint_label(joint),
            ErrorKind::Cycle { links: names },
        ));
    }
    let root = match roots.as_slice() {
        [root] => *root,
        _ => {
            let roots = roots.iter().map(|&l| doc.links[l].name.clone()).collect();
            return Err(at(
                doc.line,
                robot_label(),
                ErrorKind::SeveralRoots { roots },
            ));
        }
    };

    // The base: a floating or planar joint joins the root (the world link)
    // to the base link, which becomes the root of the model.
    let mut base = Base::FIXED;
    let mut root = root;
    for (j, joint) in doc.joints.iter().enumerate() {
        let Kind::Base(kind) = kinds[j] else { continue };
        let not_at_root = |reason: String| {
            at(
                joint.line,
                joint_label(joint),
                ErrorKind::BaseJointNotAtRoot {
                    kind: kind.name().to_string(),
                    reason,
                },
            )
        };
        if base.kind.is_moving() {
            let first = base.joint.clone().unwrap_or_default();
            return Err(not_at_root(format!(
                "joint \"{first}\" is the base joint already"
            )));
        }
        let (parent, child) = ends[j];
        if parent != root {
            let parent = &doc.links[parent].name;
            let root = &doc.links[root].name;
            return Err(not_at_root(format!(
                "its parent link \"{parent}\" is not the root link \"{root}\""
            )));
        }
        if let Some(&other) = children[root].iter().find(|&&k| k != j) {
            let other = &doc.joints[other].name;
            return Err(not_at_root(format!(
                "the root link \"{}\" also has joint \"{other}\"",
                doc.links[root].name
            )));
        }
        if kind == BaseKind::Planar && axes[j] != [0.0, 0.0, 1.0] {
            return Err(at(
                joint.axis_line,
                joint_label(joint),
                ErrorKind::PlanarAxis { axis: axes[j] },
            ));
        }
        base = Base {
            kind,
            joint: Some(joint.name.clone()),
            world_link: Some(doc.links[root].name.clone()),
            placement: Pose::from_xyz_rpy(joint.origin.xyz, joint.origin.rpy),
        };
        root = child;
    }

    // 6. Mimic, resolved to (followed non-mimic joint, multiplier, offset).
    let drivers = resolve_mimics(doc, &kinds, &joint_index)
        .map_err(|(j, line, kind)| at(line, joint_label(&doc.joints[j]), kind))?;

    // Depth-first walk: number moving joints, place frames, lump inertias.
    let mut joints: Vec<Joint> = Vec::new();
    let mut model_joint: Vec<Option<usize>> = vec![None; doc.joints.len()];
    let mut doc_joint: Vec<usize> = Vec::new();
    let mut frames = Vec::with_capacity(doc.links.len());
    let mut fixed_joints = Vec::new();
    let mut base_inertia = Inertia::ZERO;
    // (link, the joint reaching it, the parent body, the parent link in that body)
    let mut stack: Vec<(usize, Option<usize>, Option<usize>, Pose)> =
        vec![(root, None, None, Pose::IDENTITY)];
    while let Some((link, via, parent_body, parent_pose)) = stack.pop() {
        let (body, pose) = match via {
            None => (None, Pose::IDENTITY),
            Some(j) => {
                let joint = &doc.joints[j];
                let origin = Pose::from_xyz_rpy(joint.origin.xyz, joint.origin.rpy);
                let placed = parent_pose.compose(&origin);
                match kinds[j] {
                    // Only the base joint is of this kind, and the walk
                    // starts below it.
                    Kind::Fixed | Kind::Base(_) => {
                        fixed_joints.push(joint.name.clone());
                        (parent_body, placed)
                    }
                    Kind::Moving(kind) => {
                        let k = joints.len();
                        model_joint[j] = Some(k);
                        doc_joint.push(j);
                        joints.push(Joint {
                            name: joint.name.clone(),
                            kind,
                            parent: parent_body,
                            placement: placed,
                            axis: axes[j],
                            limits: limits[j],
                            dof: 0,
                            multiplier: 1.0,
                            offset: 0.0,
                            mimic: None,
                            child_link: joint.child.clone(),
                            body: Inertia::ZERO,
                        });
                        (Some(k), Pose::IDENTITY)
                    }
                }
            }
        };
        frames.push(Frame {
            name: doc.links[link].name.clone(),
            body,
            placement: pose,
        });
        let lumped = link_inertia[link].transformed(&pose);
        let target = match body {
            None => &mut base_inertia,
            Some(k) => &mut joints[k].body,
        };
        *target = target.combine(&lumped);
        for &j in children[link].iter().rev() {
            stack.push((ends[j].1, Some(j), body, pose));
        }
    }

    // DoFs: the non-mimic joints in joint order; a mimic joint shares its driver's.
    // Every moving joint was reached (all links are), so `model_joint` of a
    // moving joint is set, and a driver is never a mimic: the lookups hold.
    let mut dofs = Vec::new();
    let mut dof_of: Vec<usize> = vec![usize::MAX; joints.len()];
    for (k, &j) in doc_joint.iter().enumerate() {
        if drivers[j].is_none() {
            dof_of[k] = dofs.len();
            dofs.push(Dof {
                name: joints[k].name.clone(),
                joint: k,
            });
        }
    }
    for (k, &j) in doc_joint.iter().enumerate() {
        let joint = &mut joints[k];
        match drivers[j] {
            None => joint.dof = dof_of[k],
            Some(driver) => {
                let driver_k = model_joint[driver.joint]
                    .expect("invariant: every moving joint is in the tree");
                joint.dof = dof_of[driver_k];
                joint.multiplier = driver.multiplier;
                joint.offset = driver.offset;
                joint.mimic = doc.joints[j].mimic.as_ref().map(|m| m.joint.clone());
            }
        }
    }

    Ok(Model {
        name: doc.name.clone(),
        source: Source {
            path: path.to_string(),
            hash,
        },
        root_link: doc.links[root].name.clone(),
        joints,
        dofs,
        frames,
        fixed_joints,
        base_inertia,
        base,
        gravity: STANDARD_GRAVITY,
    })
}

/// `v / |v|`, or `None` for a zero vector (scaled first: no underflow).
fn normalised(v: Vec3) -> Option<Vec3> {
    let m = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    if m == 0.0 || !m.is_finite() {
        return None;
    }
    let s = v.map(|x| x / m);
    let n = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
    Some(s.map(|x| x / n))
}

/// The symmetric tensor of `[ixx, ixy, ixz, iyy, iyz, izz]`.
fn tensor(i: &[f64; 6]) -> Mat3 {
    let [ixx, ixy, ixz, iyy, iyz, izz] = *i;
    [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]
}

/// The link's checked mass properties in the link frame, or (line, defect).
fn checked_inertia(inertial: &urdf::Inertial) -> Result<Inertia, (u32, ErrorKind)> {
    if inertial.mass < 0.0 {
        let mass = inertial.mass;
        return Err((inertial.mass_line, ErrorKind::NegativeMass { mass }));
    }
    let tensor = tensor(&inertial.inertia);
    let principal = symmetric_eigenvalues(&tensor);
    let [a, b, c] = principal;
    // Shown rounded to 12 significant digits: `-1`, not `-0.9999999999999998`.
    let principal = principal.map(|x| format!("{x:.11e}").parse().unwrap_or(x));
    let largest = a.abs().max(c.abs());
    // Written so that NaN principal moments fail both checks.
    let positive = a >= -PSD_TOLERANCE * largest;
    let triangle = a + b >= c * (1.0 - TRIANGLE_TOLERANCE);
    if !positive {
        return Err((
            inertial.inertia_line,
            ErrorKind::InertiaNotPositive { principal },
        ));
    }
    if !triangle {
        return Err((
            inertial.inertia_line,
            ErrorKind::InertiaTriangle { principal },
        ));
    }
    let axes = Pose {
        rotation: rpy_to_matrix(inertial.origin.rpy),
        translation: inertial.origin.xyz,
    };
    let local = Inertia {
        mass: inertial.mass,
        com: [0.0; 3],
        inertia: tensor,
    };
    Ok(local.transformed(&axes))
}

/// Walks parent pointers up from `start` (a link no root reaches) until a
/// link repeats. Returns the cycle in parent → child order, starting and
/// ending at its first link in document order, and the joint into that link.
fn cycle_from(
    start: usize,
    parent_joint: &[Option<usize>],
    ends: &[(usize, usize)],
) -> (Vec<usize>, usize) {
    let mut position = vec![usize::MAX; parent_joint.len()];
    let mut path = Vec::new();
    let mut link = start;
    loop {
        if position.get(link).is_none_or(|&p| p != usize::MAX) {
            break;
        }
        position[link] = path.len();
        path.push(link);
        // A link no root reaches always has a parent (else it would be a root).
        match parent_joint.get(link).copied().flatten() {
            Some(j) => link = ends.get(j).map_or(link, |e| e.0),
            None => break,
        }
    }
    let from = position.get(link).copied().unwrap_or(0).min(path.len());
    // Walking up gives child → parent order; reverse it.
    let mut cycle: Vec<usize> = path[from..].iter().rev().copied().collect();
    if let Some(first) = (0..cycle.len()).min_by_key(|&i| cycle[i]) {
        cycle.rotate_left(first);
    }
    let head = cycle.first().copied().unwrap_or(start);
    cycle.push(head);
    let closing = parent_joint.get(head).copied().flatten().unwrap_or(0);
    (cycle, closing)
}

/// What drives a mimic joint: a non-mimic moving joint (document index) and
/// the composed `value = multiplier * q[driver] + offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Driver {
    joint: usize,
    multiplier: f64,
    offset: f64,
}

/// For each document joint, `Some(driver)` when it is a moving joint with a
/// `<mimic>` (chains composed), else `None`. A `<mimic>` on a fixed joint is
/// ignored. Errors carry the document index of the joint at fault.
fn resolve_mimics(
    doc: &Document,
    kinds: &[Kind],
    joint_index: &HashMap<&str, usize>,
) -> Result<Vec<Option<Driver>>, (usize, u32, ErrorKind)> {
    #[derive(Clone, Copy, PartialEq)]
    enum State {
        Todo,
        OnPath,
        Done,
    }
    let n = doc.joints.len();
    let mut state = vec![State::Todo; n];
    let mut driver: Vec<Option<Driver>> = vec![None; n];
    let mimic_of = |j: usize| match kinds.get(j) {
        Some(Kind::Moving(_)) => doc.joints.get(j).and_then(|joint| joint.mimic.as_ref()),
        _ => None,
    };
    for start in 0..n {
        if state[start] == State::Done {
            continue;
        }
        // Follow the chain until a non-mimic or an already resolved joint.
        let mut path = Vec::new();
        let mut j = start;
        let base = loop {
            let Some(mimic) = mimic_of(j) else {
                break Driver {
                    joint: j,
                    multiplier: 1.0,
                    offset: 0.0,
                };
            };
            if state[j] == State::Done {
                break driver[j].unwrap_or(Driver {
                    joint: j,
                    multiplier: 1.0,
                    offset: 0.0,
                });
            }
            if state[j] == State::OnPath {
                let from = path.iter().position(|&p| p == j).unwrap_or(0);
                let mut names: Vec<&str> = path[from..]
                    .iter()
                    .map(|&p: &usize| doc.joints[p].name.as_str())
                    .collect();
                names.push(&doc.joints[j].name);
                let reason = format!(
                    "the mimic joints follow each other in a loop: {}",
                    names.join(" -> ")
                );
                return Err((j, mimic.line, ErrorKind::BadMimic { reason }));
            }
            state[j] = State::OnPath;
            path.push(j);
            let Some(&target) = joint_index.get(mimic.joint.as_str()) else {
                let target = mimic.joint.clone();
                return Err((j, mimic.line, ErrorKind::MimicUnknownJoint { target }));
            };
            if let Some(Kind::Base(kind)) = kinds.get(target) {
                let reason = format!("joint \"{}\" is the {} base", mimic.joint, kind.name());
                return Err((j, mimic.line, ErrorKind::BadMimic { reason }));
            }
            if kinds.get(target) == Some(&Kind::Fixed) {
                let reason = format!("joint \"{}\" is fixed", mimic.joint);
                return Err((j, mimic.line, ErrorKind::BadMimic { reason }));
            }
            j = target;
        };
        // Unwind: value(p) = m_p * value(next) + o_p, innermost first.
        let mut acc = base;
        for &p in path.iter().rev() {
            if let Some(mimic) = mimic_of(p) {
                acc = Driver {
                    joint: acc.joint,
                    multiplier: mimic.multiplier * acc.multiplier,
                    offset: mimic.multiplier * acc.offset + mimic.offset,
                };
            }
            driver[p] = Some(acc);
            state[p] = State::Done;
        }
        if path.is_empty() {
            state[start] = State::Done;
        }
    }
    Ok(driver)
}
