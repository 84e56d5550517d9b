//! The order of the generalised coordinates: the URDF's document order,
//! Pinocchio's, or a list of names.
//!
//! [`crate::tree::build`] numbers the DoFs depth-first from the root link,
//! the children of a link in the document order of their `<joint>` elements.
//! Pinocchio (through urdfdom, which keeps the joints in a map sorted by
//! name) walks the same tree depth-first but visits the children of a link
//! sorted **by joint name** (byte-wise, fixed joints included: a fixed
//! joint's name places everything below it). On a branched tree the two
//! differ; [`JointOrder`] picks one, and [`Model::with_joint_order`] applies
//! any order given by names.
//!
//! Reordering permutes the DoFs only ([`Model::dofs`] and each
//! [`crate::Joint::dof`]): the bodies ([`Model::joints`]) stay in the
//! depth-first document order, parents before children, which is all the
//! generator and the reference rely on (they index every vector and matrix
//! by `Joint::dof`). So any permutation of the DoFs is valid, not only
//! parent-first ones.
//!
//! ```
//! use kinodyn_model::{JointOrder, Model};
//! // base ─┬─ "b" ── left
//! //       └─ "a" ── right    (document order b, a; Pinocchio's a, b)
//! let urdf = r#"<robot name="v">
//!   <link name="base"/><link name="left"/><link name="right"/>
//!   <joint name="b" type="continuous"><parent link="base"/><child link="left"/></joint>
//!   <joint name="a" type="continuous"><parent link="base"/><child link="right"/></joint>
//! </robot>"#;
//! let document = Model::from_urdf_str(urdf, "v.urdf")?;
//! assert_eq!(document.dof_names(), ["b", "a"]);
//! let pinocchio = Model::from_urdf_str_ordered(urdf, "v.urdf", &JointOrder::Pinocchio)?;
//! assert_eq!(pinocchio.dof_names(), ["a", "b"]);
//! assert_eq!(document.with_joint_order(&["a", "b"])?, pinocchio);
//! # Ok::<(), kinodyn_model::Error>(())
//! ```

use std::collections::HashMap;

use crate::error::{Error, ErrorKind};
use crate::model::{Model, closest};
use crate::urdf::Document;

/// Which order the generalised coordinates (every vector and matrix index,
/// `JOINT_NAMES`) follow.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub enum JointOrder {
    /// Depth-first from the root link, the children of a link in the
    /// document order of their `<joint>` elements (the default).
    #[default]
    Document,
    /// Pinocchio's: depth-first from the root link, the children of a link
    /// sorted by joint name (byte-wise; fixed joints count by their own
    /// name), mimic joints left out.
    Pinocchio,
    /// These names, each DoF (moving, non-mimic joint) exactly once.
    Names(Vec<String>),
}

impl JointOrder {
    /// [`JointOrder::Names`] of `names`.
    pub fn names<S: AsRef<str>>(names: &[S]) -> JointOrder {
        JointOrder::Names(names.iter().map(|s| s.as_ref().to_string()).collect())
    }

    /// `model` (built from `document` in document order) in this order.
    pub fn apply(&self, model: Model, document: &Document) -> Result<Model, Error> {
        match self {
            JointOrder::Document => Ok(model),
            JointOrder::Names(names) => model.with_joint_order(names),
            JointOrder::Pinocchio => {
                let names = pinocchio_dof_order(&model, document);
                model.with_joint_order(&names)
            }
        }
    }
}

/// The model's DoF names in Pinocchio's order (see [`JointOrder::Pinocchio`]);
/// `document` is the one the model was built from.
pub fn pinocchio_dof_order(model: &Model, document: &Document) -> Vec<String> {
    let rank: HashMap<&str, usize> = pinocchio_joint_order(document, &model.root_link)
        .into_iter()
        .enumerate()
        .map(|(i, j)| (document.joints[j].name.as_str(), i))
        .collect();
    let mut names: Vec<&str> = model.dofs.iter().map(|d| d.name.as_str()).collect();
    names.sort_by_key(|n| rank.get(n).copied().unwrap_or(usize::MAX));
    names.into_iter().map(str::to_string).collect()
}

/// Every joint of a valid document (indices into `document.joints`) in the
/// order Pinocchio's URDF parser creates them: depth-first from the link
/// `root`, the children of each link by joint name. An explicit stack, so a
/// long chain is fine; on a document that is not a tree (which
/// [`crate::tree::build`] refuses first) it returns what it reaches.
fn pinocchio_joint_order(document: &Document, root: &str) -> Vec<usize> {
    let link_index: HashMap<&str, usize> = document
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| (l.name.as_str(), i))
        .collect();
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); document.links.len()];
    for (j, joint) in document.joints.iter().enumerate() {
        if let Some(&p) = link_index.get(joint.parent.as_str()) {
            children[p].push(j);
        }
    }
    for list in &mut children {
        list.sort_by(|&a, &b| document.joints[a].name.cmp(&document.joints[b].name));
    }
    let mut order = Vec::with_capacity(document.joints.len());
    let mut visited = vec![false; document.links.len()];
    // (link, the joint reaching it).
    let mut stack: Vec<(usize, Option<usize>)> = link_index
        .get(root)
        .map(|&l| (l, None))
        .into_iter()
        .collect();
    while let Some((link, via)) = stack.pop() {
        if std::mem::replace(&mut visited[link], true) {
            continue;
        }
        order.extend(via);
        for &j in children[link].iter().rev() {
            if let Some(&child) = link_index.get(document.joints[j].child.as_str()) {
                stack.push((child, Some(j)));
            }
        }
    }
    order
}

/// At most this many defects of single entries are reported (then the
/// missing DoFs): enough to fix a list, and bounded work on a huge wrong one.
pub const MAX_ENTRY_DEFECTS: usize = 16;

impl Model {
    /// The same model with its DoFs in the order of `names`, which must name
    /// every DoF (moving joint that is not a `<mimic>`) exactly once. Only
    /// the numbering changes: [`Model::dofs`], each joint's
    /// [`crate::Joint::dof`] and so [`Model::dof_names`]; bodies, frames and
    /// everything physical stay as they are.
    ///
    /// The error is the first of [`Model::joint_order_defects`].
    pub fn with_joint_order<S: AsRef<str>>(&self, names: &[S]) -> Result<Model, Error> {
        if let Some(first) = self.joint_order_defects(names).into_iter().next() {
            return Err(first);
        }
        let index = self.dof_name_index();
        let old: Vec<usize> = names
            .iter()
            .filter_map(|n| index.get(n.as_ref()).copied())
            .collect();
        let mut new_of_old = vec![0; self.dofs.len()];
        for (new, &o) in old.iter().enumerate() {
            new_of_old[o] = new;
        }
        let mut model = self.clone();
        model.dofs = old.iter().map(|&o| self.dofs[o].clone()).collect();
        for joint in &mut model.joints {
            joint.dof = new_of_old[joint.dof];
        }
        Ok(model)
    }

    /// Everything wrong with `names` as a joint order, in list order (empty:
    /// it names every DoF exactly once): an unknown name (with the closest
    /// DoF names), a fixed or `<mimic>` joint (no DoF of its own), a
    /// repeated name, and last the DoFs it leaves out. Each is an
    /// [`ErrorKind::BadJointOrder`] naming the entry at fault.
    pub fn joint_order_defects<S: AsRef<str>>(&self, names: &[S]) -> Vec<Error> {
        let index = self.dof_name_index();
        let mut defects = Vec::new();
        let bad = |defects: &mut Vec<Error>, entry: Option<usize>, reason: String| {
            defects.push(self.error(ErrorKind::BadJointOrder { entry, reason }));
        };
        let mut seen: Vec<Option<usize>> = vec![None; self.dofs.len()];
        for (k, name) in names.iter().enumerate() {
            if defects.len() >= MAX_ENTRY_DEFECTS {
                break;
            }
            let name = name.as_ref();
            match index.get(name) {
                Some(&i) => match seen[i] {
                    Some(first) => bad(
                        &mut defects,
                        Some(k),
                        format!("\"{name}\" is listed twice (also entry {first})"),
                    ),
                    None => seen[i] = Some(k),
                },
                None => bad(&mut defects, Some(k), self.not_a_dof(name)),
            }
        }
        let missing: Vec<String> = self
            .dofs
            .iter()
            .zip(&seen)
            .filter(|(_, s)| s.is_none())
            .map(|(d, _)| format!("\"{}\"", d.name))
            .collect();
        if !missing.is_empty() {
            let n = self.dofs.len();
            bad(
                &mut defects,
                None,
                format!(
                    "it lacks {}: name each of the robot's {n} DoF{} once",
                    missing.join(", "),
                    if n == 1 { "" } else { "s" }
                ),
            );
        }
        defects
    }

    /// DoF name → index.
    fn dof_name_index(&self) -> HashMap<&str, usize> {
        self.dofs
            .iter()
            .enumerate()
            .map(|(i, d)| (d.name.as_str(), i))
            .collect()
    }

    /// Why `name` is not a DoF, for messages.
    fn not_a_dof(&self, name: &str) -> String {
        if let Some(joint) = self.joints.iter().find(|j| j.name == name)
            && let Some(target) = &joint.mimic
        {
            return format!(
                "joint \"{name}\" is a <mimic> of \"{target}\" and has no DoF of its own"
            );
        }
        if self.fixed_joints.iter().any(|j| j == name) {
            return format!("joint \"{name}\" is fixed and has no DoF");
        }
        let kind = ErrorKind::UnknownJoint {
            name: name.to_string(),
            suggestions: closest(name, self.dofs.iter().map(|d| d.name.as_str())),
        };
        kind.to_string()
    }

    /// True when the DoFs are in the document order [`crate::tree::build`]
    /// gives them (the non-mimic joints in joint order), false after a
    /// reordering that changed it.
    pub fn is_document_order(&self) -> bool {
        self.dofs.windows(2).all(|w| w[0].joint < w[1].joint)
    }
}
