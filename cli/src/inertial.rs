//! Rewriting `<inertial>` elements of a URDF text in place, for `kinodyn
//! identify --output`.
//!
//! Only the `<inertial>` elements of the links named are touched; every
//! other byte of the file (visuals, collisions, comments, formatting) is
//! kept. A body's parameters `π = (m, m c, I about the origin)` become
//! `<origin xyz="c" rpy="0 0 0"/>`, `<mass value="m"/>` and the inertia about
//! the centre of mass in the link frame's axes. A body that lumps links
//! fixed to it gets the lumped inertial in its joint's child link; the fixed
//! links' own `<inertial>` elements are replaced by a comment, so that the
//! mass is not counted twice.

use std::collections::HashMap;
use std::fmt::Write as _;

use kinodyn::nalgebra::{Matrix3, SymmetricEigen};
use kinodyn_model::urdf::MAX_MAGNITUDE;

/// Mass properties to write: mass, centre of mass and inertia about it, in
/// the link frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertial {
    /// kg.
    pub mass: f64,
    /// Centre of mass (m).
    pub com: [f64; 3],
    /// `[ixx, ixy, ixz, iyy, iyz, izz]` about the centre of mass (kg m²).
    pub inertia: [f64; 6],
}

/// A change to one link.
#[derive(Clone, Debug, PartialEq)]
pub enum Edit {
    /// Replace (or add) the link's `<inertial>`.
    Set {
        /// The link.
        link: String,
        /// Its new mass properties.
        inertial: Inertial,
    },
    /// Remove the link's `<inertial>` (its mass went into its body's link).
    Clear {
        /// The link.
        link: String,
    },
}

/// The mass properties of the ten parameters `m, m c_x, m c_y, m c_z, I_xx,
/// I_xy, I_yy, I_xz, I_yz, I_zz` (inertia about the body origin), or why
/// they describe no physical body: a negative mass, a first moment without
/// mass, an inertia about the centre of mass that is not positive
/// semi-definite or breaks the triangle inequality (the checks of
/// `kinodyn_model`), or a value out of the URDF range.
pub fn from_parameters(pi: &[f64; 10]) -> Result<Inertial, String> {
    let [m, hx, hy, hz, ixx, ixy, iyy, ixz, iyz, izz] = *pi;
    if pi.iter().any(|x| !x.is_finite()) {
        return Err("a parameter is not finite".to_string());
    }
    if m < 0.0 {
        return Err(format!("mass {m} < 0"));
    }
    let h = [hx, hy, hz];
    let origin = [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]];
    let (com, about_com) = if m == 0.0 {
        if h.iter().any(|&x| x != 0.0) {
            return Err("a first moment without mass".to_string());
        }
        ([0.0; 3], origin)
    } else {
        let c = h.map(|x| x / m);
        let cc: f64 = c.iter().map(|x| x * x).sum();
        // I_c = I_o − m(|c|²𝟙 − c cᵀ).
        let about = std::array::from_fn(|a| {
            std::array::from_fn(|b| {
                let delta = if a == b { cc } else { 0.0 };
                origin[a][b] - m * (delta - c[a] * c[b])
            })
        });
        (c, about)
    };
    let matrix = Matrix3::from_fn(|a, b| about_com[a][b]);
    let mut principal: Vec<f64> = SymmetricEigen::new(matrix)
        .eigenvalues
        .iter()
        .copied()
        .collect();
    principal.sort_by(f64::total_cmp);
    let largest = principal[0].abs().max(principal[2].abs());
    let shown: Vec<String> = principal.iter().map(|x| format!("{x:.3e}")).collect();
    let shown = shown.join(", ");
    if principal[0] < -kinodyn_model::tree::PSD_TOLERANCE * largest {
        return Err(format!(
            "the inertia about the centre of mass has principal moments {shown}, not positive semi-definite"
        ));
    }
    if principal[0] + principal[1] < principal[2] * (1.0 - kinodyn_model::tree::TRIANGLE_TOLERANCE)
    {
        return Err(format!(
            "the principal moments {shown} break the triangle inequality"
        ));
    }
    let inertia = [
        about_com[0][0],
        about_com[0][1],
        about_com[0][2],
        about_com[1][1],
        about_com[1][2],
        about_com[2][2],
    ];
    if com
        .iter()
        .chain(&inertia)
        .chain([&m])
        .any(|x| x.abs() > MAX_MAGNITUDE)
    {
        return Err(format!("a value is above {MAX_MAGNITUDE:e} in magnitude"));
    }
    Ok(Inertial {
        mass: m,
        com,
        inertia,
    })
}

/// `text` with the `edits` applied, or why they cannot be (the text is not
/// XML any more, or a link is missing).
pub fn apply(text: &str, edits: &[Edit]) -> Result<String, String> {
    if edits.is_empty() {
        return Ok(text.to_string());
    }
    let doc = roxmltree::Document::parse(text).map_err(|e| format!("cannot parse the XML: {e}"))?;
    let root = doc.root_element();
    let ns = root.tag_name().namespace();
    let mut links: HashMap<&str, roxmltree::Node> = HashMap::new();
    for node in root.children().filter(|n| {
        n.is_element() && n.tag_name().namespace() == ns && n.tag_name().name() == "link"
    }) {
        if let Some(name) = node.attribute("name") {
            links.entry(name).or_insert(node);
        }
    }
    // (start, end, replacement), applied back to front.
    let mut splices: Vec<(usize, usize, String)> = Vec::new();
    for edit in edits {
        let (name, inertial) = match edit {
            Edit::Set { link, inertial } => (link, Some(inertial)),
            Edit::Clear { link } => (link, None),
        };
        let Some(&link) = links.get(name.as_str()) else {
            return Err(format!("no link named \"{name}\" to write the inertial of"));
        };
        let prefix = prefix_of(text, link.range().start);
        let existing = link.children().find(|n| {
            n.is_element()
                && n.tag_name().namespace() == link.tag_name().namespace()
                && n.tag_name().name() == "inertial"
        });
        match (existing, inertial) {
            (Some(node), Some(i)) => {
                let indent = indent_at(text, node.range().start);
                splices.push((
                    node.range().start,
                    node.range().end,
                    element(&prefix, indent, i),
                ));
            }
            (Some(node), None) => splices.push((
                node.range().start,
                node.range().end,
                "<!-- kinodyn identify: this link's inertial is lumped into its body's link -->"
                    .to_string(),
            )),
            (None, None) => {}
            (None, Some(i)) => {
                let range = link.range();
                let tag = &text[range.clone()];
                let indent = format!("{}  ", indent_at(text, range.start));
                let outer = indent_at(text, range.start);
                let body = element(&prefix, &indent, i);
                if let Some(open) = tag.strip_suffix("/>") {
                    let open = open.trim_end();
                    let name = qualified_name(tag);
                    splices.push((
                        range.start,
                        range.end,
                        format!("{open}>\n{indent}{body}\n{outer}</{name}>"),
                    ));
                } else {
                    let Some(close) = tag.rfind("</") else {
                        return Err(format!("link \"{name}\" has no closing tag"));
                    };
                    let at = range.start + close;
                    splices.push((at, at, format!("  {body}\n{outer}")));
                }
            }
        }
    }
    splices.sort_by_key(|s| std::cmp::Reverse(s.0));
    let mut out = text.to_string();
    for (start, end, replacement) in splices {
        out.replace_range(start..end, &replacement);
    }
    Ok(out)
}

/// The `<inertial>` element, its first line at the current position and the
/// others indented by `indent` (+ 2 for the children).
fn element(prefix: &str, indent: &str, i: &Inertial) -> String {
    let num = |x: f64| format!("{x:?}");
    let [ixx, ixy, ixz, iyy, iyz, izz] = i.inertia.map(num);
    let mut s = String::new();
    let _ = write!(
        s,
        "<{prefix}inertial>\n{indent}  <{prefix}origin xyz=\"{} {} {}\" rpy=\"0 0 0\"/>\n{indent}  <{prefix}mass value=\"{}\"/>\n{indent}  <{prefix}inertia ixx=\"{ixx}\" ixy=\"{ixy}\" ixz=\"{ixz}\" iyy=\"{iyy}\" iyz=\"{iyz}\" izz=\"{izz}\"/>\n{indent}</{prefix}inertial>",
        num(i.com[0]),
        num(i.com[1]),
        num(i.com[2]),
        num(i.mass),
    );
    s
}

/// The whitespace before `at` on its line (empty when other text precedes it).
fn indent_at(text: &str, at: usize) -> &str {
    let line_start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    let before = &text[line_start..at];
    if before.chars().all(|c| c == ' ' || c == '\t') {
        before
    } else {
        ""
    }
}

/// The element name as written in the start tag at `text[..]` (`link`, `urdf:link`).
fn qualified_name(tag: &str) -> &str {
    let rest = tag.strip_prefix('<').unwrap_or(tag);
    let end = rest
        .find(|c: char| c.is_whitespace() || c == '/' || c == '>')
        .unwrap_or(rest.len());
    &rest[..end]
}

/// The namespace prefix with its colon of the element starting at `at` (`""` or `"urdf:"`).
fn prefix_of(text: &str, at: usize) -> String {
    let name = qualified_name(&text[at..]);
    match name.rfind(':') {
        Some(i) => name[..=i].to_string(),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinodyn_model::Model;

    const URDF: &str = r#"<?xml version="1.0"?>
<robot name="t">
  <link name="base"/>
  <link name="a">
    <visual><geometry><box size="1 1 1"/></geometry></visual>
    <inertial>
      <origin xyz="0.1 0 0"/>
      <mass value="2"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
  <link name="b"/>
  <link name="tool">
    <inertial><mass value="0.5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="f" type="fixed"><origin xyz="0 0 0.2"/><parent link="b"/><child link="tool"/></joint>
</robot>
"#;

    fn parameters(m: &Model) -> Vec<f64> {
        kinodyn_codegen::regressor::dynamic_parameters(m)
    }

    #[test]
    fn parameters_round_trip_through_the_written_urdf() {
        let model = Model::from_urdf_str(URDF, "t.urdf").unwrap();
        let mut pi = parameters(&model);
        // Body a: heavier and shifted; body b (lumps tool): a new mass at a new place.
        pi[0] = 3.0;
        pi[1] = 0.6;
        pi[2] = -0.3;
        let b: [f64; 10] = std::array::from_fn(|k| pi[10 + k] * if k < 4 { 1.5 } else { 1.2 });
        pi[10..20].copy_from_slice(&b);
        let a: [f64; 10] = std::array::from_fn(|k| pi[k]);
        let edits = vec![
            Edit::Set {
                link: "a".into(),
                inertial: from_parameters(&a).unwrap(),
            },
            Edit::Set {
                link: "b".into(),
                inertial: from_parameters(&b).unwrap(),
            },
            Edit::Clear {
                link: "tool".into(),
            },
        ];
        let text = apply(URDF, &edits).unwrap();
        assert!(text.contains("<visual><geometry><box size=\"1 1 1\"/></geometry></visual>"));
        assert!(text.contains("kinodyn identify"));
        let back = Model::from_urdf_str(&text, "out.urdf").unwrap();
        for (x, y) in parameters(&back).iter().zip(&pi) {
            assert!((x - y).abs() < 1e-12, "{x} vs {y}\n{text}");
        }
        // Nothing to do: the same text.
        assert_eq!(apply(URDF, &[]).unwrap(), URDF);
    }

    #[test]
    fn unphysical_parameters_are_refused() {
        let mut pi = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0];
        assert!(from_parameters(&pi).is_ok());
        pi[0] = -1.0;
        assert!(from_parameters(&pi).unwrap_err().contains("mass"));
        pi[0] = 1.0;
        pi[9] = 3.0;
        assert!(from_parameters(&pi).unwrap_err().contains("triangle"));
        // A first moment so far out that the inertia about the com goes negative.
        let pi = [1.0, 2.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0];
        assert!(from_parameters(&pi).unwrap_err().contains("positive"));
    }
}
