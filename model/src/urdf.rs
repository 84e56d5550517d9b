//! URDF XML → plain element records, every number checked.
//!
//! This is only the reading half: [`parse`] turns the text into a
//! [`Document`] of `<link>` and `<joint>` records with their line numbers,
//! and rejects what is wrong *locally* (malformed XML, a missing attribute or
//! element, a number that does not parse, NaN or infinity). Whether the
//! records form a valid tree is [`crate::tree`]'s business.
//!
//! Only what the kinematics and dynamics need is read: `<link name>` with its
//! `<inertial>`, and `<joint>` with `<origin>`, `<parent>`, `<child>`,
//! `<axis>`, `<limit>` and `<mimic>`. Everything else (`<visual>`,
//! `<collision>`, meshes, `<material>`, `<gazebo>`, `<transmission>`,
//! `<dynamics>`, `<safety_controller>`, elements in other namespaces such as
//! `xacro:`, comments) is skipped without being looked at; no file named in
//! the document is ever opened.
//!
//! Numbers are read strictly: a list is split at runs of XML whitespace
//! (spaces, tabs, newlines), must have exactly the expected count, and every
//! token must be a valid `f64`; `rpy="1 x 0 0"` is an error, not `[1, 0, 0]`.

use roxmltree::Node;

use crate::error::{Error, ErrorKind};
use crate::pose::Vec3;

/// The records of one URDF document, in document order.
///
/// Line numbers are 1-based; `0` means not known (records converted from
/// another parser's types: `kinodyn_model::urdf_rs`, feature `urdf-rs`),
/// and errors then name no line.
#[derive(Clone, Debug, PartialEq)]
pub struct Document {
    /// The `<robot name="...">` attribute.
    pub name: String,
    /// Line of the `<robot>` element.
    pub line: u32,
    /// The `<link>` elements, in document order.
    pub links: Vec<Link>,
    /// The `<joint>` elements, in document order.
    pub joints: Vec<Joint>,
}

impl Document {
    /// The records as URDF text that [`parse`] reads back to the same
    /// records (line numbers aside): only `<link>` with its `<inertial>` and
    /// `<joint>` with `<origin>`, `<parent>`, `<child>`, `<axis>`, `<limit>`
    /// (when present) and `<mimic>`; every number in Rust's shortest
    /// round-trip form, every name escaped for XML. It is what generated
    /// code embeds for a robot that came from urdf-rs (`kinodyn_model::urdf_rs`).
    ///
    /// A name holding a character XML 1.0 cannot carry (a control character
    /// other than tab, line feed and carriage return) gives text that
    /// [`parse`] refuses; `kinodyn_model::urdf_rs::document` refuses such names
    /// first.
    pub fn to_urdf(&self) -> String {
        use std::fmt::Write as _;
        let num = |x: f64| format!("{x:?}");
        let vec = |v: Vec3| format!("{} {} {}", num(v[0]), num(v[1]), num(v[2]));
        let mut out = String::new();
        let _ = writeln!(out, "<robot name=\"{}\">", xml_escape(&self.name));
        for link in &self.links {
            let name = xml_escape(&link.name);
            let Some(inertial) = &link.inertial else {
                let _ = writeln!(out, "  <link name=\"{name}\"/>");
                continue;
            };
            let [ixx, ixy, ixz, iyy, iyz, izz] = inertial.inertia.map(num);
            let _ = writeln!(
                out,
                "  <link name=\"{name}\">\n    <inertial>\n      <origin xyz=\"{}\" rpy=\"{}\"/>\n      <mass value=\"{}\"/>\n      <inertia ixx=\"{ixx}\" ixy=\"{ixy}\" ixz=\"{ixz}\" iyy=\"{iyy}\" iyz=\"{iyz}\" izz=\"{izz}\"/>\n    </inertial>\n  </link>",
                vec(inertial.origin.xyz),
                vec(inertial.origin.rpy),
                num(inertial.mass),
            );
        }
        for joint in &self.joints {
            let _ = writeln!(
                out,
                "  <joint name=\"{}\" type=\"{}\">\n    <origin xyz=\"{}\" rpy=\"{}\"/>\n    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n    <axis xyz=\"{}\"/>",
                xml_escape(&joint.name),
                xml_escape(&joint.kind),
                vec(joint.origin.xyz),
                vec(joint.origin.rpy),
                xml_escape(&joint.parent),
                xml_escape(&joint.child),
                vec(joint.axis),
            );
            if let Some(l) = &joint.limit {
                let _ = writeln!(
                    out,
                    "    <limit lower=\"{}\" upper=\"{}\" effort=\"{}\" velocity=\"{}\"/>",
                    num(l.lower),
                    num(l.upper),
                    num(l.effort),
                    num(l.velocity)
                );
            }
            if let Some(m) = &joint.mimic {
                let _ = writeln!(
                    out,
                    "    <mimic joint=\"{}\" multiplier=\"{}\" offset=\"{}\"/>",
                    xml_escape(&m.joint),
                    num(m.multiplier),
                    num(m.offset)
                );
            }
            out.push_str("  </joint>\n");
        }
        out.push_str("</robot>\n");
        out
    }
}

/// `text` as an XML attribute value in double quotes: markup characters as
/// entities, tab and line breaks as character references (a literal one
/// would be read back as a space).
fn xml_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\t' | '\n' | '\r' => out.push_str(&format!("&#{};", u32::from(c))),
            c => out.push(c),
        }
    }
    out
}

#[cfg_attr(not(feature = "urdf-rs"), allow(dead_code))]
/// True when XML 1.0 can hold `c` (in text or, as a character reference, in
/// an attribute).
pub(crate) fn is_xml_char(c: char) -> bool {
    matches!(c, '\t' | '\n' | '\r') || (c >= ' ' && !matches!(c, '\u{fffe}' | '\u{ffff}'))
}

/// A `<link>` element.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// Its `name`.
    pub name: String,
    /// Line of the `<link>` element.
    pub line: u32,
    /// Its `<inertial>`, when present.
    pub inertial: Option<Inertial>,
}

/// An `<inertial>` element.
#[derive(Clone, Debug, PartialEq)]
pub struct Inertial {
    /// `<origin>`: the centre of mass (`xyz`) and the inertia axes (`rpy`) in the link frame.
    pub origin: Origin,
    /// `<mass value>` in kg, as written (not yet checked for sign).
    pub mass: f64,
    /// `<inertia>`: `[ixx, ixy, ixz, iyy, iyz, izz]`, about the centre of mass,
    /// in the axes of `origin`.
    pub inertia: [f64; 6],
    /// Line of the `<inertial>` element.
    pub line: u32,
    /// Line of the `<mass>` element.
    pub mass_line: u32,
    /// Line of the `<inertia>` element.
    pub inertia_line: u32,
}

/// An `<origin xyz=".." rpy="..">`; both default to zeros.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Origin {
    /// Translation (m).
    pub xyz: Vec3,
    /// Roll, pitch, yaw (rad), applied as `Rz(yaw) Ry(pitch) Rx(roll)`.
    pub rpy: Vec3,
}

/// A `<joint>` element.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Its `name`.
    pub name: String,
    /// Its `type` as written (checked by [`crate::tree`]).
    pub kind: String,
    /// `<parent link>`.
    pub parent: String,
    /// `<child link>`.
    pub child: String,
    /// `<origin>`: the child link frame in the parent link frame.
    pub origin: Origin,
    /// `<axis xyz>` as written (not normalised); `1 0 0` when absent, as in the URDF spec.
    pub axis: Vec3,
    /// `<limit>`, when present.
    pub limit: Option<Limit>,
    /// `<mimic>`, when present.
    pub mimic: Option<Mimic>,
    /// Line of the `<joint>` element.
    pub line: u32,
    /// Line of the `<parent>` element.
    pub parent_line: u32,
    /// Line of the `<child>` element.
    pub child_line: u32,
    /// Line of the `<axis>` element (of the `<joint>` when absent).
    pub axis_line: u32,
}

/// A `<limit>` element; absent attributes are `0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limit {
    /// `lower`.
    pub lower: f64,
    /// `upper`.
    pub upper: f64,
    /// `effort`.
    pub effort: f64,
    /// `velocity`.
    pub velocity: f64,
    /// Line of the `<limit>` element.
    pub line: u32,
}

/// A `<mimic joint=".." multiplier=".." offset="..">` element.
#[derive(Clone, Debug, PartialEq)]
pub struct Mimic {
    /// The joint followed.
    pub joint: String,
    /// `multiplier`, default `1`.
    pub multiplier: f64,
    /// `offset`, default `0`.
    pub offset: f64,
    /// Line of the `<mimic>` element.
    pub line: u32,
}

/// Reads URDF text into element records; `path` is only used in errors.
pub fn parse(text: &str, path: &str) -> Result<Document, Error> {
    let xml = roxmltree::Document::parse(text).map_err(|e| xml_error(path, text, &e))?;
    let reader = Reader {
        path,
        lines: LineIndex::new(text),
    };
    let root = xml.root_element();
    let ns = root.tag_name().namespace();
    let line = reader.line(root);
    if root.tag_name().name() != "robot" {
        return Err(reader.error(
            line,
            None,
            ErrorKind::NotARobot {
                found: root.tag_name().name().to_string(),
            },
        ));
    }
    let robot = Element::Robot;
    let name = reader.required(root, "name", &robot)?.to_string();
    let mut document = Document {
        name,
        line,
        links: Vec::new(),
        joints: Vec::new(),
    };
    for node in root
        .children()
        .filter(|n| n.is_element() && n.tag_name().namespace() == ns)
    {
        match node.tag_name().name() {
            "link" => document.links.push(reader.link(node)?),
            "joint" => document.joints.push(reader.joint(node)?),
            _ => {}
        }
    }
    Ok(document)
}

/// The element an error is about, as shown in messages.
enum Element<'a> {
    Robot,
    Link(Option<&'a str>),
    Joint(Option<&'a str>),
}

impl Element<'_> {
    fn label(&self) -> String {
        match self {
            Element::Robot => "<robot>".to_string(),
            Element::Link(Some(name)) => format!("link \"{name}\""),
            Element::Link(None) => "<link>".to_string(),
            Element::Joint(Some(name)) => format!("joint \"{name}\""),
            Element::Joint(None) => "<joint>".to_string(),
        }
    }
}

struct Reader<'p> {
    path: &'p str,
    lines: LineIndex,
}

impl Reader<'_> {
    fn line(&self, node: Node) -> u32 {
        self.lines.line(node.range().start)
    }

    fn error(&self, line: u32, element: Option<&Element>, kind: ErrorKind) -> Error {
        Error {
            file: self.path.to_string(),
            line: Some(line),
            element: element.map(Element::label),
            kind,
        }
    }

    fn link(&self, node: Node) -> Result<Link, Error> {
        let line = self.line(node);
        let name = self.required(node, "name", &Element::Link(None))?;
        let element = Element::Link(Some(name));
        let inertial = match self.child(node, "inertial", &element)? {
            Some(inertial) => Some(self.inertial(inertial, &element)?),
            None => None,
        };
        Ok(Link {
            name: name.to_string(),
            line,
            inertial,
        })
    }

    fn inertial(&self, node: Node, element: &Element) -> Result<Inertial, Error> {
        let line = self.line(node);
        let origin = self.origin(node, element)?;
        let mass_node = self.required_child(node, "mass", element)?;
        let mass = self.number(mass_node, "value", None, Range::Physical, element)?;
        let inertia_node = self.required_child(node, "inertia", element)?;
        let mut inertia = [0.0; 6];
        for (value, attribute) in inertia
            .iter_mut()
            .zip(["ixx", "ixy", "ixz", "iyy", "iyz", "izz"])
        {
            *value = self.number(inertia_node, attribute, None, Range::Physical, element)?;
        }
        Ok(Inertial {
            origin,
            mass,
            inertia,
            line,
            mass_line: self.line(mass_node),
            inertia_line: self.line(inertia_node),
        })
    }

    fn joint(&self, node: Node) -> Result<Joint, Error> {
        let line = self.line(node);
        let name = self.required(node, "name", &Element::Joint(None))?;
        let element = Element::Joint(Some(name));
        let kind = self.required(node, "type", &element)?;
        let parent_node = self.required_child(node, "parent", &element)?;
        let parent = self.required(parent_node, "link", &element)?;
        let child_node = self.required_child(node, "child", &element)?;
        let child_link = self.required(child_node, "link", &element)?;
        let origin = self.origin(node, &element)?;
        let (axis, axis_line) = match self.child(node, "axis", &element)? {
            Some(axis) => (
                self.vector(axis, "xyz", Some([1.0, 0.0, 0.0]), Range::Any, &element)?,
                self.line(axis),
            ),
            None => ([1.0, 0.0, 0.0], line),
        };
        let limit = match self.child(node, "limit", &element)? {
            Some(limit) => Some(Limit {
                lower: self.number(limit, "lower", Some(0.0), Range::Any, &element)?,
                upper: self.number(limit, "upper", Some(0.0), Range::Any, &element)?,
                effort: self.number(limit, "effort", Some(0.0), Range::Any, &element)?,
                velocity: self.number(limit, "velocity", Some(0.0), Range::Any, &element)?,
                line: self.line(limit),
            }),
            None => None,
        };
        let mimic = match self.child(node, "mimic", &element)? {
            Some(mimic) => Some(Mimic {
                joint: self.required(mimic, "joint", &element)?.to_string(),
                multiplier: self.number(
                    mimic,
                    "multiplier",
                    Some(1.0),
                    Range::Physical,
                    &element,
                )?,
                offset: self.number(mimic, "offset", Some(0.0), Range::Any, &element)?,
                line: self.line(mimic),
            }),
            None => None,
        };
        Ok(Joint {
            name: name.to_string(),
            kind: kind.to_string(),
            parent: parent.to_string(),
            child: child_link.to_string(),
            origin,
            axis,
            limit,
            mimic,
            line,
            parent_line: self.line(parent_node),
            child_line: self.line(child_node),
            axis_line,
        })
    }

    /// The `<origin>` child of `node`, identity when absent.
    fn origin(&self, node: Node, element: &Element) -> Result<Origin, Error> {
        match self.child(node, "origin", element)? {
            Some(origin) => Ok(Origin {
                xyz: self.vector(origin, "xyz", Some([0.0; 3]), Range::Physical, element)?,
                rpy: self.vector(origin, "rpy", Some([0.0; 3]), Range::Any, element)?,
            }),
            None => Ok(Origin::default()),
        }
    }

    /// The child element of `node` called `tag` (same namespace as `node`),
    /// if any; a second one is an error (URDF allows one `<mass>`, one
    /// `<axis>`, …, and silently taking the first would hide a typo).
    fn child<'a, 'i>(
        &self,
        node: Node<'a, 'i>,
        tag: &str,
        element: &Element,
    ) -> Result<Option<Node<'a, 'i>>, Error> {
        let ns = node.tag_name().namespace();
        let mut found = node.children().filter(|n| {
            n.is_element() && n.tag_name().name() == tag && n.tag_name().namespace() == ns
        });
        let first = found.next();
        if let (Some(first), Some(second)) = (first, found.next()) {
            return Err(self.error(
                self.line(second),
                Some(element),
                ErrorKind::DuplicateElement {
                    element: tag.to_string(),
                    first_line: self.line(first),
                },
            ));
        }
        Ok(first)
    }

    fn required<'a>(
        &self,
        node: Node<'a, '_>,
        attribute: &str,
        element: &Element,
    ) -> Result<&'a str, Error> {
        let value = node.attribute(attribute).ok_or_else(|| {
            self.error(
                self.line(node),
                Some(element),
                ErrorKind::MissingAttribute {
                    attribute: attribute.to_string(),
                },
            )
        })?;
        check_name(value, attribute)
            .map_err(|kind| self.error(self.line(node), Some(element), kind))?;
        Ok(value)
    }

    fn required_child<'a, 'i>(
        &self,
        node: Node<'a, 'i>,
        tag: &str,
        element: &Element,
    ) -> Result<Node<'a, 'i>, Error> {
        self.child(node, tag, element)?.ok_or_else(|| {
            self.error(
                self.line(node),
                Some(element),
                ErrorKind::MissingElement {
                    element: tag.to_string(),
                },
            )
        })
    }

    /// One number; `default` when the attribute is absent (`None`: required).
    fn number(
        &self,
        node: Node,
        attribute: &str,
        default: Option<f64>,
        range: Range,
        element: &Element,
    ) -> Result<f64, Error> {
        let default = default.map(|d| [d]);
        let [x] = self.numbers::<1>(node, attribute, default, range, element)?;
        Ok(x)
    }

    /// Three numbers; `default` when the attribute is absent.
    fn vector(
        &self,
        node: Node,
        attribute: &str,
        default: Option<Vec3>,
        range: Range,
        element: &Element,
    ) -> Result<Vec3, Error> {
        self.numbers::<3>(node, attribute, default, range, element)
    }

    fn numbers<const N: usize>(
        &self,
        node: Node,
        attribute: &str,
        default: Option<[f64; N]>,
        range: Range,
        element: &Element,
    ) -> Result<[f64; N], Error> {
        let Some(text) = node.attribute(attribute) else {
            return match default {
                Some(d) => Ok(d),
                None => Err(self.error(
                    self.line(node),
                    Some(element),
                    ErrorKind::MissingAttribute {
                        attribute: attribute.to_string(),
                    },
                )),
            };
        };
        parse_numbers::<N>(text, range).map_err(|defect| {
            let kind = number_error(defect, attribute, shown(text), N);
            self.error(self.line(node), Some(element), kind)
        })
    }
}

/// The error of a number list with `defect`; `value` is its text as shown.
pub(crate) fn number_error(
    defect: Defect,
    attribute: &str,
    value: String,
    expected: usize,
) -> ErrorKind {
    let attribute = attribute.to_string();
    match defect {
        Defect::Bad => ErrorKind::BadNumber {
            attribute,
            value,
            expected,
        },
        Defect::NonFinite => ErrorKind::NonFinite { attribute, value },
        Defect::TooLarge => ErrorKind::OutOfRange {
            attribute,
            value,
            limit: MAX_MAGNITUDE,
        },
    }
}

/// A name (or other string attribute) of at most [`MAX_NAME_BYTES`].
pub(crate) fn check_name(value: &str, attribute: &str) -> Result<(), ErrorKind> {
    if value.len() > MAX_NAME_BYTES {
        return Err(ErrorKind::NameTooLong {
            attribute: attribute.to_string(),
            length: value.len(),
            limit: MAX_NAME_BYTES,
        });
    }
    Ok(())
}

/// The longest name (and joint type, link reference, …) accepted, in bytes.
/// ROS names are a few dozen characters; the limit keeps every message, the
/// generated code's string constants and the suggestion search over names
/// small whatever the input.
pub const MAX_NAME_BYTES: usize = 1024;

/// The largest magnitude accepted for a length, a mass, an inertia entry
/// or a mimic multiplier. Far beyond any robot (a light year is 9.5e15 m),
/// it keeps the products the dynamics form (m·l², and products of two such
/// in the factorization of H) finite: with `1e300` in the URDF every
/// dynamics quantity would silently be NaN.
pub const MAX_MAGNITUDE: f64 = 1e50;

/// Which values an attribute may hold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Range {
    /// Any finite number (angles, axis directions, limits).
    Any,
    /// A length, mass, inertia or scale factor: `|x| <= MAX_MAGNITUDE`.
    Physical,
}

/// Why a number list was rejected.
#[derive(Debug, PartialEq)]
pub(crate) enum Defect {
    /// A token is not a number, or the count is wrong.
    Bad,
    /// Every token is a number but one is NaN or infinite.
    NonFinite,
    /// Every number is finite but one exceeds [`MAX_MAGNITUDE`] where the
    /// range is [`Range::Physical`].
    TooLarge,
}

/// Exactly `N` finite numbers in `range`, separated by runs of XML whitespace.
fn parse_numbers<const N: usize>(text: &str, range: Range) -> Result<[f64; N], Defect> {
    let mut out = [0.0; N];
    let mut count = 0;
    let mut non_finite = false;
    for token in text
        .split([' ', '\t', '\n', '\r'])
        .filter(|t| !t.is_empty())
    {
        let x: f64 = token.parse().map_err(|_| Defect::Bad)?;
        if let Some(slot) = out.get_mut(count) {
            *slot = x;
        }
        non_finite |= !x.is_finite();
        count += 1;
    }
    if count != N {
        return Err(Defect::Bad);
    }
    if non_finite {
        return Err(Defect::NonFinite);
    }
    check_range(&out, range)?;
    Ok(out)
}

/// Numbers read by other means (urdf-rs) held to the same rules: finite,
/// and within [`MAX_MAGNITUDE`] where the range is [`Range::Physical`].
pub(crate) fn check_range(values: &[f64], range: Range) -> Result<(), Defect> {
    if values.iter().any(|x| !x.is_finite()) {
        Err(Defect::NonFinite)
    } else if range == Range::Physical && values.iter().any(|x| x.abs() > MAX_MAGNITUDE) {
        Err(Defect::TooLarge)
    } else {
        Ok(())
    }
}

/// An attribute value as shown in a one-line message: control characters
/// become spaces, and a very long value is cut.
fn shown(text: &str) -> String {
    const MAX: usize = 80;
    let mut s: String = text
        .chars()
        .take(MAX)
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect();
    if text.chars().nth(MAX).is_some() {
        s.push('…');
    }
    s
}

/// The error for malformed XML. An element left open (closed by another
/// element's end tag, or open at the end of the text) is reported at its
/// own start tag, which roxmltree does not say: the line of the error is the
/// `<link>` that lacks its `</link>`, not the `</robot>` or the end of the
/// file where the parser noticed.
fn xml_error(path: &str, text: &str, e: &roxmltree::Error) -> Error {
    use roxmltree::Error as X;
    let unclosed = match e {
        X::UnexpectedCloseTag(expected, actual, pos) => match first_unclosed(text) {
            Some((open, Some(close))) if open.name == expected && close.name == actual => {
                Some((open, format!("found </{}> at {pos}", shown(actual))))
            }
            _ => None,
        },
        X::UnclosedRootNode | X::UnexpectedEndOfStream => match first_unclosed(text) {
            Some((open, None)) => Some((open, "not closed before the end of the file".into())),
            _ => None,
        },
        _ => None,
    };
    if let Some((open, problem)) = unclosed {
        let lines = LineIndex::new(text);
        let (line, column) = lines.position(text, open.offset);
        let message = if problem.starts_with("found") {
            format!(
                "<{name}> opened at {line}:{column} is not closed: {problem}, expected </{name}>",
                name = shown(open.name)
            )
        } else {
            format!(
                "<{}> opened at {line}:{column} is {problem}",
                shown(open.name)
            )
        };
        return Error {
            file: path.to_string(),
            line: Some(line),
            element: None,
            kind: ErrorKind::Xml { message },
        };
    }
    let positioned = !matches!(
        e,
        X::NoRootNode
            | X::UnclosedRootNode
            | X::DtdDetected
            | X::NodesLimitReached
            | X::AttributesLimitReached
            | X::NamespacesLimitReached
            | X::UnexpectedEndOfStream
    );
    Error {
        file: path.to_string(),
        line: positioned.then(|| e.pos().row),
        element: None,
        kind: ErrorKind::Xml {
            // roxmltree quotes the offending character, which may be a newline.
            message: e
                .to_string()
                .chars()
                .flat_map(|c| {
                    let escaped: Vec<char> = if c.is_control() {
                        c.escape_default().collect()
                    } else {
                        vec![c]
                    };
                    escaped
                })
                .collect(),
        },
    }
}

/// A start tag: the element's name (with its prefix) and the byte offset of
/// its `<`.
#[derive(Debug, PartialEq)]
struct Tag<'t> {
    name: &'t str,
    offset: usize,
}

/// The first element of `text` that is not closed, by one linear scan of
/// its tags (comments, CDATA, processing instructions and declarations
/// skipped, `>` inside quoted attribute values ignored): the open element
/// and the end tag of another element that came instead, or `None` with it
/// when the text ends first (also inside its start tag). `None` when every
/// element is closed, or the text goes wrong otherwise first (an end tag
/// without a start, a comment cut off): then roxmltree's own message stands.
fn first_unclosed(text: &str) -> Option<(Tag<'_>, Option<Tag<'_>>)> {
    fn name(after: &str) -> &str {
        let end = after
            .find(|c: char| c.is_whitespace() || c == '/' || c == '>')
            .unwrap_or(after.len());
        &after[..end]
    }
    let bytes = text.as_bytes();
    let mut open: Vec<Tag> = Vec::new();
    let mut i = 0;
    while let Some(found) = text[i..].find('<') {
        let start = i + found;
        let rest = &text[start..];
        let skip = [
            ("<!--", "-->"),
            ("<![CDATA[", "]]>"),
            ("<?", "?>"),
            ("<!", ">"),
        ]
        .into_iter()
        .find(|(opening, _)| rest.starts_with(opening));
        if let Some((opening, closing)) = skip {
            i = start + opening.len() + rest[opening.len()..].find(closing)? + closing.len();
            continue;
        }
        if let Some(after) = rest.strip_prefix("</") {
            let tag = Tag {
                name: name(after),
                offset: start,
            };
            let Some(end) = rest.find('>') else {
                // An end tag cut off by the end of the text.
                return open.pop().map(|o| (o, None));
            };
            match open.pop() {
                Some(o) if o.name == tag.name => {}
                Some(o) => return Some((o, Some(tag))),
                None => return None,
            }
            i = start + end + 1;
            continue;
        }
        let tag = Tag {
            name: name(&rest[1..]),
            offset: start,
        };
        // The start tag's `>`, outside quoted attribute values.
        let mut quote = None;
        let mut end = None;
        for (j, &b) in bytes[start + 1..].iter().enumerate() {
            match (quote, b) {
                (Some(q), _) if b == q => quote = None,
                (Some(_), _) => {}
                (None, b'"' | b'\'') => quote = Some(b),
                (None, b'>') => {
                    end = Some(start + 1 + j);
                    break;
                }
                _ => {}
            }
        }
        let Some(end) = end else {
            return Some((tag, None));
        };
        if bytes[end - 1] != b'/' {
            open.push(tag);
        }
        i = end + 1;
    }
    open.pop().map(|o| (o, None))
}

/// Byte offset → 1-based line, in `O(log n)` (roxmltree's `text_pos_at`
/// rescans the text from the start, quadratic over a large document).
struct LineIndex {
    newlines: Vec<usize>,
}

impl LineIndex {
    fn new(text: &str) -> LineIndex {
        LineIndex {
            newlines: text
                .bytes()
                .enumerate()
                .filter(|&(_, b)| b == b'\n')
                .map(|(i, _)| i)
                .collect(),
        }
    }

    fn line(&self, offset: usize) -> u32 {
        let before = self.newlines.partition_point(|&n| n < offset);
        u32::try_from(before + 1).unwrap_or(u32::MAX)
    }

    /// 1-based line and column (in characters, as roxmltree counts them) of
    /// the byte `offset` of `text`.
    fn position(&self, text: &str, offset: usize) -> (u32, u32) {
        let before = self.newlines.partition_point(|&n| n < offset);
        let line_start = if before == 0 {
            0
        } else {
            self.newlines[before - 1] + 1
        };
        let column = text
            .get(line_start..offset)
            .map_or(0, |s| s.chars().count());
        (
            u32::try_from(before + 1).unwrap_or(u32::MAX),
            u32::try_from(column + 1).unwrap_or(u32::MAX),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::approx_constant)] // 1.57079632679 as real URDFs write it
    fn number_lists_are_strict() {
        assert_eq!(parse_numbers::<3>("1 2 3", Range::Any), Ok([1.0, 2.0, 3.0]));
        assert_eq!(
            parse_numbers::<3>("  1\t\t2 \n\r 3  ", Range::Any),
            Ok([1.0, 2.0, 3.0])
        );
        assert_eq!(parse_numbers::<1>("4e-15", Range::Any), Ok([4e-15]));
        assert_eq!(
            parse_numbers::<1>("1.57079632679", Range::Any),
            Ok([1.57079632679])
        );
        assert_eq!(parse_numbers::<1>("-.5", Range::Any), Ok([-0.5]));
        assert_eq!(parse_numbers::<3>("1 x 0 0", Range::Any), Err(Defect::Bad));
        assert_eq!(parse_numbers::<3>("1 2", Range::Any), Err(Defect::Bad));
        assert_eq!(parse_numbers::<3>("1 2 3 4", Range::Any), Err(Defect::Bad));
        assert_eq!(parse_numbers::<3>("1,2,3", Range::Any), Err(Defect::Bad));
        assert_eq!(parse_numbers::<3>("", Range::Any), Err(Defect::Bad));
        assert_eq!(parse_numbers::<1>("0x10", Range::Any), Err(Defect::Bad));
        assert_eq!(
            parse_numbers::<3>("0 nan 0", Range::Any),
            Err(Defect::NonFinite)
        );
        assert_eq!(
            parse_numbers::<1>("inf", Range::Any),
            Err(Defect::NonFinite)
        );
        assert_eq!(
            parse_numbers::<1>("1e999", Range::Any),
            Err(Defect::NonFinite)
        );
        assert_eq!(parse_numbers::<1>("1e300", Range::Any), Ok([1e300]));
        assert_eq!(
            parse_numbers::<1>("-1e51", Range::Physical),
            Err(Defect::TooLarge)
        );
        assert_eq!(parse_numbers::<1>("1e50", Range::Physical), Ok([1e50]));
        assert_eq!(
            parse_numbers::<3>("0 nan 1e300", Range::Physical),
            Err(Defect::NonFinite)
        );
        assert_eq!(parse_numbers::<3>("nan nan", Range::Any), Err(Defect::Bad));
    }

    fn xml(text: &str) -> String {
        parse(text, "r.urdf").unwrap_err().to_string()
    }

    /// An element left open is reported at its start tag, not where the
    /// parser noticed (the parent's end tag, the end of the file).
    #[test]
    fn an_unclosed_element_is_reported_where_it_opens() {
        assert_eq!(
            xml("<robot name=\"r\">\n  <link name=\"a\">\n</robot>"),
            "r.urdf:2: malformed XML: <link> opened at 2:3 is not closed: found </robot> at 3:1, expected </link>"
        );
        assert_eq!(
            xml("<robot name=\"r\">\n<link name=\"a\"><inertial></link></robot>"),
            "r.urdf:2: malformed XML: <inertial> opened at 2:16 is not closed: found </link> at 2:26, expected </inertial>"
        );
        // At the end of the file: the innermost open element, also one whose
        // start tag is cut off, or whose parent's end tag is.
        let eof = [
            ("<robot name=\"r\">", "1:1", "robot"),
            ("<robot name=\"r\">\n<link name=\"a\">\n", "2:1", "link"),
            ("<robot name=\"r\">\n<link name=\"a\"", "2:1", "link"),
            (
                "<robot name=\"r\">\n<link name=\"a\"></link>\n</robo",
                "1:1",
                "robot",
            ),
            (
                "<?xml version=\"1.0\"?>\n<!-- <a> -->\n<robot name=\"r\"><link name=\"a>\"/>\n  <joint name=\"j\">",
                "4:3",
                "joint",
            ),
        ];
        for (text, at, name) in eof {
            let line = at.split(':').next().unwrap();
            assert_eq!(
                xml(text),
                format!(
                    "r.urdf:{line}: malformed XML: <{name}> opened at {at} is not closed before the end of the file"
                ),
                "{text:?}"
            );
        }
        // Columns count characters, as roxmltree's do.
        assert_eq!(
            xml("<robot name=\"r\"><link name=\"ä\"/>\u{e9}<joint name=\"j\"></robot>"),
            "r.urdf:1: malformed XML: <joint> opened at 1:34 is not closed: found </robot> at 1:50, expected </joint>"
        );
        // Other defects keep roxmltree's message and position.
        assert_eq!(
            xml("<robot name=\"r\">\n<link name=\"a\"/>\n<!-- x"),
            "r.urdf:3: malformed XML: expected '-->' at 3:7"
        );
    }

    #[test]
    fn the_scan_finds_the_first_unclosed_element() {
        let tag = |name, offset| Tag { name, offset };
        assert_eq!(first_unclosed("<a><b/><c x='>' y=\"/>\"></c></a>"), None);
        assert_eq!(
            first_unclosed("<a><![CDATA[</a>]]><b></a>"),
            Some((tag("b", 19), Some(tag("a", 22))))
        );
        assert_eq!(first_unclosed("</a>"), None);
        assert_eq!(first_unclosed("<a><!-- </a>"), None);
        // Linear: deep nesting costs no more than its length.
        let deep = "<g>".repeat(200_000);
        assert_eq!(
            first_unclosed(&deep),
            Some((tag("g", deep.len() - 3), None))
        );
    }

    #[test]
    fn lines_are_one_based() {
        let index = LineIndex::new("a\nb\n\nc");
        assert_eq!(index.line(0), 1);
        assert_eq!(index.line(1), 1);
        assert_eq!(index.line(2), 2);
        assert_eq!(index.line(5), 4);
        assert_eq!(index.line(999), 4);
    }

    #[test]
    fn long_values_are_cut() {
        let long = "1 ".repeat(100);
        let s = shown(&long);
        assert!(s.ends_with('…'));
        assert_eq!(s.chars().count(), 81);
        assert_eq!(shown("1\n2"), "1 2");
    }
}
