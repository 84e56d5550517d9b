//! Typed errors for URDF parsing, validation and model queries.
//!
//! Every error names the file and, when it comes from the document, the line
//! and the element, so a message reads like
//! `arm.urdf:42: joint "elbow": axis must not be zero on a revolute joint`.

use std::fmt;

/// What went wrong, and where.
#[derive(Clone, Debug, PartialEq)]
pub struct Error {
    /// The file as the user named it (or `<string>`).
    pub file: String,
    /// 1-based line of the offending element, when known.
    pub line: Option<u32>,
    /// The element, e.g. `joint "elbow"` or `link "base"`, when there is one.
    pub element: Option<String>,
    /// The defect.
    pub kind: ErrorKind,
}

/// The defect itself, independent of where it was found.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The file could not be read.
    Io {
        /// The operating system's message.
        message: String,
    },
    /// The text is not well-formed XML.
    Xml {
        /// The XML parser's message.
        message: String,
    },
    /// The document's root element is not `<robot>`.
    NotARobot {
        /// The root element's tag.
        found: String,
    },
    /// A required attribute is absent.
    MissingAttribute {
        /// The attribute's name.
        attribute: String,
    },
    /// A required child element is absent.
    MissingElement {
        /// The element's tag.
        element: String,
    },
    /// A number or list of numbers does not parse, or has the wrong count.
    BadNumber {
        /// The attribute holding it.
        attribute: String,
        /// The text as written.
        value: String,
        /// How many numbers were expected.
        expected: usize,
    },
    /// A number is NaN or infinite.
    NonFinite {
        /// The attribute holding it.
        attribute: String,
        /// The text as written.
        value: String,
    },
    /// A length, mass, inertia or mimic multiplier is finite but so large
    /// that the dynamics would overflow.
    OutOfRange {
        /// The attribute holding it.
        attribute: String,
        /// The text as written.
        value: String,
        /// The largest accepted magnitude.
        limit: f64,
    },
    /// An element that may appear once appears twice (two `<mass>` in one
    /// `<inertial>`, two `<axis>` in one joint, …).
    DuplicateElement {
        /// The repeated element's tag.
        element: String,
        /// Line of the first one.
        first_line: u32,
    },
    /// A name (or another string attribute) is longer than
    /// [`crate::urdf::MAX_NAME_BYTES`].
    NameTooLong {
        /// The attribute holding it.
        attribute: String,
        /// Its length in bytes.
        length: usize,
        /// The limit in bytes.
        limit: usize,
    },
    /// Two links or two joints share a name.
    DuplicateName {
        /// The repeated name.
        name: String,
    },
    /// A joint names a link that does not exist.
    UnknownLink {
        /// `parent` or `child`.
        role: &'static str,
        /// The missing link.
        link: String,
    },
    /// A link is the child of two joints.
    TwoParents {
        /// The link.
        link: String,
        /// The first joint that has it as child.
        first: String,
        /// The second one.
        second: String,
    },
    /// The joints form a cycle.
    Cycle {
        /// Links on the cycle, in order.
        links: Vec<String>,
    },
    /// No link is without a parent (every link has one, or the robot is empty).
    ///
    /// [`crate::tree::build`] reports the first case as the [`ErrorKind::Cycle`]
    /// that causes it (more precise: it names the links) and the second as
    /// [`ErrorKind::NoLinks`]; this variant is kept for other producers.
    NoRoot,
    /// The `<robot>` has no `<link>` at all.
    NoLinks,
    /// More than one link has no parent.
    SeveralRoots {
        /// The parentless links.
        roots: Vec<String>,
    },
    /// A `floating` or `planar` joint whose parent is not the root link,
    /// or a root link with other joints besides it.
    BaseJointNotAtRoot {
        /// `floating` or `planar`.
        kind: String,
        /// What is wrong.
        reason: String,
    },
    /// A `planar` base joint whose axis is not `0 0 1`.
    PlanarAxis {
        /// The axis as written (normalised).
        axis: [f64; 3],
    },
    /// A base option on a model whose URDF has a floating or planar root.
    BaseAlreadyMoving {
        /// The URDF's base joint.
        joint: String,
        /// Its type.
        kind: String,
        /// The base option given.
        option: String,
    },
    /// The joint type is not revolute, continuous, prismatic or fixed.
    UnsupportedJoint {
        /// The type as written.
        kind: String,
    },
    /// A moving joint has a zero (or non-normalisable) axis.
    ZeroAxis,
    /// `lower > upper` in `<limit>`.
    BadLimits {
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// A negative mass in `<inertial>`.
    NegativeMass {
        /// The mass as written.
        mass: f64,
    },
    /// The inertia tensor is not positive semi-definite.
    InertiaNotPositive {
        /// Its eigenvalues (principal moments), ascending.
        principal: [f64; 3],
    },
    /// The principal moments violate the triangle inequality (`a + b >= c`).
    InertiaTriangle {
        /// The principal moments, ascending.
        principal: [f64; 3],
    },
    /// `<mimic joint="...">` names a joint that does not exist.
    MimicUnknownJoint {
        /// The missing joint.
        target: String,
    },
    /// `<mimic>` follows a fixed joint, or mimic joints follow each other in a loop.
    BadMimic {
        /// Why the mimic cannot be resolved.
        reason: String,
    },
    /// A link asked for as a frame (e.g. the end effector) does not exist.
    UnknownFrame {
        /// The name asked for.
        name: String,
        /// The closest existing link names, best first.
        suggestions: Vec<String>,
    },
    /// A joint name given by the user does not exist (or is fixed / a mimic).
    UnknownJoint {
        /// The name asked for.
        name: String,
        /// The closest existing DoF names, best first.
        suggestions: Vec<String>,
    },
    /// A joint order (a list of DoF names) that does not name every DoF
    /// exactly once ([`crate::Model::with_joint_order`]).
    BadJointOrder {
        /// The position in the list of the entry at fault (from 0); `None`
        /// when the list as a whole is (it leaves DoFs out).
        entry: Option<usize>,
        /// What is wrong.
        reason: String,
    },
    /// Generation options that do not fit the model (e.g. more constraints
    /// than redundant degrees of freedom).
    Spec {
        /// What is wrong.
        message: String,
    },
    /// The model is too large for the requested operation.
    TooLarge {
        /// What limit was exceeded.
        what: String,
    },
}

impl Error {
    /// An error about the whole file (no element).
    pub fn file(file: impl Into<String>, kind: ErrorKind) -> Error {
        Error {
            file: file.into(),
            line: None,
            element: None,
            kind,
        }
    }
}

impl fmt::Display for Error {
    /// One line: names and values taken from the document may hold newlines,
    /// other control characters or bidirectional overrides
    /// (`name="a&#10;b"`); they are shown escaped (`a\nb`, see
    /// [`crate::text`]), so the message is always a single line and shows
    /// what the file holds.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut text = self.file.clone();
        if let Some(line) = self.line {
            text.push_str(&format!(":{line}"));
        }
        text.push_str(": ");
        if let Some(element) = &self.element {
            text.push_str(&format!("{element}: "));
        }
        text.push_str(&self.kind.to_string());
        f.write_str(&crate::text::escape_hazards(&text))
    }
}

impl fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ErrorKind::Io { message } => write!(f, "cannot read the file: {message}"),
            ErrorKind::Xml { message } => write!(f, "malformed XML: {message}"),
            ErrorKind::NotARobot { found } => {
                write!(f, "the root element is <{found}>, expected <robot>")
            }
            ErrorKind::MissingAttribute { attribute } => {
                write!(f, "missing attribute `{attribute}`")
            }
            ErrorKind::MissingElement { element } => write!(f, "missing element <{element}>"),
            ErrorKind::BadNumber {
                attribute,
                value,
                expected,
            } => {
                let what = if *expected == 1 {
                    "a number".to_string()
                } else {
                    format!("{expected} numbers")
                };
                write!(f, "`{attribute}=\"{value}\"` is not {what}")
            }
            ErrorKind::NonFinite { attribute, value } => {
                write!(f, "`{attribute}=\"{value}\"` is not a finite number")
            }
            ErrorKind::OutOfRange {
                attribute,
                value,
                limit,
            } => write!(
                f,
                "`{attribute}=\"{value}\"` is out of range: magnitudes above {limit:e} would overflow the dynamics"
            ),
            ErrorKind::DuplicateElement {
                element,
                first_line,
            } => write!(
                f,
                "a second <{element}> (the first is on line {first_line}); only one is allowed"
            ),
            ErrorKind::NameTooLong {
                attribute,
                length,
                limit,
            } => write!(
                f,
                "`{attribute}` is {length} bytes long, above the limit of {limit} bytes"
            ),
            ErrorKind::DuplicateName { name } => write!(f, "the name \"{name}\" is used twice"),
            ErrorKind::UnknownLink { role, link } => {
                write!(f, "{role} link \"{link}\" does not exist")
            }
            ErrorKind::TwoParents {
                link,
                first,
                second,
            } => write!(
                f,
                "link \"{link}\" has two parents: it is the child of joints \"{first}\" and \"{second}\""
            ),
            ErrorKind::Cycle { links } => {
                write!(f, "the joints form a cycle: {}", links.join(" -> "))
            }
            ErrorKind::NoRoot => write!(f, "no root link: every link has a parent joint"),
            ErrorKind::NoLinks => write!(f, "the robot has no links"),
            ErrorKind::SeveralRoots { roots } => write!(
                f,
                "the links form several trees, with roots {}; a robot needs exactly one",
                quoted_list(roots)
            ),
            ErrorKind::BaseJointNotAtRoot { kind, reason } => write!(
                f,
                "a {kind} joint must join the root link to the base (kinodyn supports one floating or planar base joint, at the root): {reason}"
            ),
            ErrorKind::PlanarAxis { axis } => write!(
                f,
                "the planar base joint's axis is {} {} {}; kinodyn's planar base moves in the x-y plane (axis 0 0 1)",
                axis[0], axis[1], axis[2]
            ),
            ErrorKind::BaseAlreadyMoving {
                joint,
                kind,
                option,
            } => write!(
                f,
                "base {option} given, but the URDF's root joint \"{joint}\" is already {kind}; drop the base option"
            ),
            ErrorKind::UnsupportedJoint { kind } => write!(
                f,
                "joint type \"{kind}\" is not supported (kinodyn handles revolute, continuous, prismatic and fixed joints, and one floating or planar joint at the root)"
            ),
            ErrorKind::ZeroAxis => write!(f, "the joint axis is zero"),
            ErrorKind::BadLimits { lower, upper } => {
                write!(f, "lower limit {lower} is above upper limit {upper}")
            }
            ErrorKind::NegativeMass { mass } => write!(f, "negative mass {mass}"),
            ErrorKind::InertiaNotPositive { principal } => write!(
                f,
                "the inertia tensor is not positive semi-definite (principal moments {principal:?})"
            ),
            ErrorKind::InertiaTriangle { principal } => write!(
                f,
                "the principal moments {principal:?} violate the triangle inequality (no rigid body has them)"
            ),
            ErrorKind::MimicUnknownJoint { target } => {
                write!(f, "<mimic> names joint \"{target}\", which does not exist")
            }
            ErrorKind::BadMimic { reason } => write!(f, "<mimic> cannot be resolved: {reason}"),
            ErrorKind::UnknownFrame { name, suggestions } => {
                write!(f, "no link named \"{name}\"")?;
                did_you_mean(f, suggestions)
            }
            ErrorKind::UnknownJoint { name, suggestions } => {
                write!(f, "no moving joint named \"{name}\"")?;
                did_you_mean(f, suggestions)
            }
            ErrorKind::BadJointOrder {
                entry: Some(k),
                reason,
            } => write!(f, "joint order, entry {k}: {reason}"),
            ErrorKind::BadJointOrder {
                entry: None,
                reason,
            } => write!(f, "joint order: {reason}"),
            ErrorKind::Spec { message } => f.write_str(message),
            ErrorKind::TooLarge { what } => write!(f, "model too large: {what}"),
        }
    }
}

fn quoted_list(names: &[String]) -> String {
    names
        .iter()
        .map(|n| format!("\"{n}\""))
        .collect::<Vec<_>>()
        .join(", ")
}

fn did_you_mean(f: &mut fmt::Formatter<'_>, suggestions: &[String]) -> fmt::Result {
    if !suggestions.is_empty() {
        write!(f, "; did you mean {}?", quoted_list(suggestions))?;
    }
    Ok(())
}

impl std::error::Error for Error {}
