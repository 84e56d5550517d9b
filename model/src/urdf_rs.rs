//! A [`Model`] from a [`urdf_rs::Robot`] (feature `urdf-rs`): the type the
//! `k` and openrr crates pass around (urdf-rs 0.9).
//!
//! The robot is converted into the same element records the text parser
//! produces ([`Document`]), held to the same local rules (names at most
//! [`crate::urdf::MAX_NAME_BYTES`], every number finite, lengths, masses,
//! inertias and mimic multipliers at most [`crate::urdf::MAX_MAGNITUDE`]),
//! and then validated and built by the same [`crate::tree::build`]: the
//! model, and so the generated code, is the one the URDF text gives
//! (`codegen/tests/urdf_rs.rs` holds every robot in `robots/` to that).
//!
//! ```
//! let text = r#"<robot name="pendulum">
//!   <link name="base"/>
//!   <link name="arm"><inertial><mass value="1"/><origin xyz="0 0 -0.5"/>
//!     <inertia ixx="0.1" iyy="0.1" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
//!   <joint name="hinge" type="continuous"><parent link="base"/><child link="arm"/>
//!     <axis xyz="1 0 0"/></joint>
//! </robot>"#;
//! let robot = urdf_rs::read_from_string(text).unwrap();
//! let model = kinodyn_model::Model::from_urdf_rs(&robot, "pendulum.urdf")?;
//! let mut from_text = kinodyn_model::Model::from_urdf_str(text, "pendulum.urdf")?;
//! from_text.source = model.source.clone(); // the hash is of each one's text
//! assert_eq!(model, from_text);
//! # Ok::<(), kinodyn_model::Error>(())
//! ```
//!
//! # What urdf-rs hides
//!
//! Some defects the text parser reports are gone by the time urdf-rs hands
//! over a `Robot`, so they cannot be reported from it:
//!
//! - urdf-rs reads number lists leniently: `rpy="1 x 0 0"` is `[1, 0, 0]`
//!   (the word is dropped) where the text parser refuses it;
//! - an absent `<inertial>` is a zero mass at the origin, and an absent
//!   `<limit>` is `lower = upper = effort = velocity = 0`: a `<limit>` whose
//!   four values are all zero is taken here as absent (no position limits),
//!   so a revolute joint that really has the range [0, 0] loses it;
//! - a second `<mass>`, `<axis>`, `<origin>`, … in one element, a missing
//!   robot `name` (urdf-rs: empty), unknown joint types (urdf-rs refuses the
//!   file) and line numbers (errors here name the element, no line);
//! - `quat_xyzw` origins (URDF 1.1) arrive converted to `rpy`, which the
//!   text parser does not read (it ignores `quat_xyzw`).

use ::urdf_rs as rs;

use crate::error::{Error, ErrorKind};
use crate::model::Model;
use crate::order::JointOrder;
use crate::urdf::{
    Document, Inertial, Joint, Limit, Link, Mimic, Origin, Range, check_name, check_range,
    is_xml_char, number_error,
};

impl Model {
    /// Validates a urdf-rs robot as [`Model::from_urdf_str`] validates text;
    /// `path` is only used in messages and headers. The source hash is that
    /// of [`Document::to_urdf`] of its records, the text generated code
    /// embeds for it.
    pub fn from_urdf_rs(robot: &rs::Robot, path: &str) -> Result<Model, Error> {
        Model::from_urdf_rs_ordered(robot, path, &JointOrder::Document)
    }

    /// As [`Model::from_urdf_rs`], the DoFs in `order`.
    pub fn from_urdf_rs_ordered(
        robot: &rs::Robot,
        path: &str,
        order: &JointOrder,
    ) -> Result<Model, Error> {
        let document = document(robot, path)?;
        let hash = crate::fnv1a64(document.to_urdf().as_bytes());
        Model::from_document(&document, path, hash, order)
    }
}

/// The URDF text of a urdf-rs robot as kinodyn reads it
/// ([`Document::to_urdf`] of its checked records): what `Model::from_urdf_str`
/// turns into the model [`Model::from_urdf_rs`] gives, and what a build
/// script embeds for it.
pub fn to_urdf_text(robot: &rs::Robot, path: &str) -> Result<String, Error> {
    Ok(document(robot, path)?.to_urdf())
}

/// The element records of `robot`, each checked as the text parser checks
/// what it reads (line numbers 0: unknown).
pub fn document(robot: &rs::Robot, path: &str) -> Result<Document, Error> {
    let cx = Cx { path };
    cx.name(&robot.name, "name", "<robot>".to_string())?;
    let links = robot
        .links
        .iter()
        .map(|l| cx.link(l))
        .collect::<Result<_, _>>()?;
    let joints = robot
        .joints
        .iter()
        .map(|j| cx.joint(j))
        .collect::<Result<_, _>>()?;
    Ok(Document {
        name: robot.name.clone(),
        line: 0,
        links,
        joints,
    })
}

struct Cx<'p> {
    path: &'p str,
}

impl Cx<'_> {
    fn error(&self, element: String, kind: ErrorKind) -> Error {
        Error {
            file: self.path.to_string(),
            line: None,
            element: Some(element),
            kind,
        }
    }

    /// A name: at most `MAX_NAME_BYTES`, and only characters XML can hold
    /// (a robot built in code may have others; text never does).
    fn name(&self, value: &str, attribute: &str, element: String) -> Result<(), Error> {
        check_name(value, attribute).map_err(|kind| self.error(element.clone(), kind))?;
        if let Some(c) = value.chars().find(|&c| !is_xml_char(c)) {
            let message = format!(
                "`{attribute}` holds U+{:04X}, a character XML cannot hold",
                u32::from(c)
            );
            return Err(self.error(element, ErrorKind::Xml { message }));
        }
        Ok(())
    }

    /// Numbers under `range`, shown as Rust prints them in an error.
    fn numbers<const N: usize>(
        &self,
        values: [f64; N],
        attribute: &str,
        range: Range,
        element: &str,
    ) -> Result<[f64; N], Error> {
        check_range(&values, range).map_err(|defect| {
            let shown: Vec<String> = values.iter().map(|x| x.to_string()).collect();
            let kind = number_error(defect, attribute, shown.join(" "), N);
            self.error(element.to_string(), kind)
        })?;
        Ok(values)
    }

    fn origin(&self, pose: &rs::Pose, element: &str) -> Result<Origin, Error> {
        Ok(Origin {
            xyz: self.numbers(*pose.xyz, "xyz", Range::Physical, element)?,
            rpy: self.numbers(*pose.rpy, "rpy", Range::Any, element)?,
        })
    }

    fn link(&self, link: &rs::Link) -> Result<Link, Error> {
        self.name(&link.name, "name", "<link>".to_string())?;
        let element = format!("link \"{}\"", link.name);
        let i = &link.inertial;
        let [mass] = self.numbers([i.mass.value], "value", Range::Physical, &element)?;
        let n = &i.inertia;
        let inertia = [n.ixx, n.ixy, n.ixz, n.iyy, n.iyz, n.izz];
        for (value, attribute) in inertia
            .into_iter()
            .zip(["ixx", "ixy", "ixz", "iyy", "iyz", "izz"])
        {
            self.numbers([value], attribute, Range::Physical, &element)?;
        }
        Ok(Link {
            name: link.name.clone(),
            line: 0,
            // urdf-rs has no "absent": a missing <inertial> is zeros, which
            // the tree treats as no mass, as it treats an absent one.
            inertial: Some(Inertial {
                origin: self.origin(&i.origin, &element)?,
                mass,
                inertia,
                line: 0,
                mass_line: 0,
                inertia_line: 0,
            }),
        })
    }

    fn joint(&self, joint: &rs::Joint) -> Result<Joint, Error> {
        self.name(&joint.name, "name", "<joint>".to_string())?;
        let element = format!("joint \"{}\"", joint.name);
        self.name(&joint.parent.link, "link", element.clone())?;
        self.name(&joint.child.link, "link", element.clone())?;
        let kind = match joint.joint_type {
            rs::JointType::Revolute => "revolute",
            rs::JointType::Continuous => "continuous",
            rs::JointType::Prismatic => "prismatic",
            rs::JointType::Fixed => "fixed",
            rs::JointType::Floating => "floating",
            rs::JointType::Planar => "planar",
            rs::JointType::Spherical => "spherical",
        };
        let l = &joint.limit;
        let [lower, upper, effort, velocity] = self.numbers(
            [l.lower, l.upper, l.effort, l.velocity],
            "limit",
            Range::Any,
            &element,
        )?;
        // urdf-rs fills an absent <limit> with zeros: take those as absent.
        let limit = ([lower, upper, effort, velocity] != [0.0; 4]).then_some(Limit {
            lower,
            upper,
            effort,
            velocity,
            line: 0,
        });
        let mimic = match &joint.mimic {
            None => None,
            Some(m) => {
                self.name(&m.joint, "joint", element.clone())?;
                let [multiplier] = self.numbers(
                    [m.multiplier.unwrap_or(1.0)],
                    "multiplier",
                    Range::Physical,
                    &element,
                )?;
                let [offset] =
                    self.numbers([m.offset.unwrap_or(0.0)], "offset", Range::Any, &element)?;
                Some(Mimic {
                    joint: m.joint.clone(),
                    multiplier,
                    offset,
                    line: 0,
                })
            }
        };
        Ok(Joint {
            name: joint.name.clone(),
            kind: kind.to_string(),
            parent: joint.parent.link.clone(),
            child: joint.child.link.clone(),
            origin: self.origin(&joint.origin, &element)?,
            axis: self.numbers(*joint.axis.xyz, "xyz", Range::Any, &element)?,
            limit,
            mimic,
            line: 0,
            parent_line: 0,
            child_line: 0,
            axis_line: 0,
        })
    }
}
