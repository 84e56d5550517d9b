//! Hostile names for the injection tests and the `names` fuzz target: a
//! small URDF whose every name (robot, links, joints, the end effector) and
//! whose path are chosen by an attacker, and the audit of the file generated
//! from it.
//!
//! The audit holds the file against the same robot with plain names: the
//! same header lines, the same items in the same order (a struct and its
//! impls, nothing else), and string constants whose values are exactly the
//! hostile names, path and URDF text.

use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
use kinodyn_model::Model;
use kinodyn_model::text::is_hazard;

/// The names of the two-joint robot of [`urdf`].
#[derive(Clone, Debug)]
pub struct Names {
    /// `<robot name>`.
    pub robot: String,
    /// Links: base, arm, tip (the end effector).
    pub links: [String; 3],
    /// Joints: shoulder, elbow.
    pub joints: [String; 2],
    /// The path the URDF is said to come from.
    pub path: String,
}

impl Names {
    /// Plain names of the same robot.
    pub fn plain() -> Names {
        Names {
            robot: "arm".into(),
            links: ["base".into(), "upper".into(), "tip".into()],
            joints: ["shoulder".into(), "elbow".into()],
            path: "robots/arm.urdf".into(),
        }
    }

    /// Whether the names can stand in a URDF: links and joints distinct,
    /// every character one XML can carry (as a character reference).
    pub fn usable(&self) -> bool {
        let xml_char = |c: char| {
            matches!(c, '\t' | '\n' | '\r') || (c >= ' ' && !matches!(c, '\u{fffe}' | '\u{ffff}'))
        };
        let all = std::iter::once(&self.robot)
            .chain(&self.links)
            .chain(&self.joints);
        all.clone()
            .all(|n| n.len() <= 256 && n.chars().all(xml_char))
            && self.links[0] != self.links[1]
            && self.links[1] != self.links[2]
            && self.links[0] != self.links[2]
            && self.joints[0] != self.joints[1]
            && !self.path.contains('\0')
    }
}

/// `text` as an XML attribute value: every character but ASCII letters and
/// digits as a character reference, so the parser hands back `text` exactly.
pub fn attr(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_string()
            } else {
                format!("&#x{:x};", c as u32)
            }
        })
        .collect()
}

/// A two-joint arm with these names.
pub fn urdf(n: &Names) -> String {
    let [base, upper, tip] = n.links.each_ref().map(|l| attr(l));
    let [shoulder, elbow] = n.joints.each_ref().map(|j| attr(j));
    let inertial = r#"<inertial><origin xyz="0 0 0.2"/><mass value="1.5"/><inertia ixx="0.02" iyy="0.02" izz="0.004" ixy="0" ixz="0" iyz="0"/></inertial>"#;
    format!(
        r#"<?xml version="1.0"?>
<robot name="{robot}">
  <link name="{base}"/>
  <link name="{upper}">{inertial}</link>
  <link name="{tip}">{inertial}</link>
  <joint name="{shoulder}" type="revolute"><parent link="{base}"/><child link="{upper}"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
  <joint name="{elbow}" type="continuous"><parent link="{upper}"/><child link="{tip}"/>
    <origin xyz="0 0 0.4" rpy="0.3 0 0"/><axis xyz="0 1 0"/></joint>
</robot>
"#,
        robot = attr(&n.robot)
    )
}

/// The file `kinodyn gen` writes for these names (every function), or
/// `None` when the model or the generator refuses them.
pub fn generated(n: &Names) -> Option<(Model, String, String)> {
    let text = urdf(n);
    let model = Model::from_urdf_str(&text, &n.path).ok()?;
    let code = generate(
        &model,
        &RobotSpec::new("Arm", &n.links[2]),
        &UrdfEmbed::Tracked {
            path: n.path.clone(),
            text: text.clone(),
        },
    )
    // Refused options (an empty end-effector name) are an error, not a file.
    .ok()?;
    Some((model, text, code.to_file()))
}

/// The shape of a file: header line count, then per item its kind, its
/// trait and the names of what it holds.
fn shape(file: &syn::File) -> Vec<String> {
    file.items
        .iter()
        .map(|item| match item {
            syn::Item::Struct(s) => format!("struct {}", s.ident),
            syn::Item::Impl(i) => {
                let t = i.trait_.as_ref().map(|(p, _)| {
                    p.segments
                        .iter()
                        .map(|s| s.ident.to_string())
                        .collect::<Vec<_>>()
                        .join("::")
                });
                let names: Vec<String> = i
                    .items
                    .iter()
                    .map(|it| match it {
                        syn::ImplItem::Const(c) => format!("const {}", c.ident),
                        syn::ImplItem::Fn(f) => format!("fn {}", f.sig.ident),
                        syn::ImplItem::Type(t) => format!("type {}", t.ident),
                        _ => "other".to_string(),
                    })
                    .collect();
                format!("impl {t:?} {names:?}")
            }
            _ => "unexpected item".to_string(),
        })
        .collect()
}

/// The value of the inherent string constant `name`.
fn constant(file: &syn::File, name: &str) -> Option<String> {
    file.items.iter().find_map(|item| match item {
        syn::Item::Impl(i) if i.trait_.is_none() => i.items.iter().find_map(|it| match it {
            syn::ImplItem::Const(c) if c.ident == name => match &c.expr {
                syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) => Some(s.value()),
                _ => None,
            },
            _ => None,
        }),
        _ => None,
    })
}

/// The values of `JOINT_NAMES`.
fn joint_names(file: &syn::File) -> Vec<String> {
    let mut out = Vec::new();
    for item in &file.items {
        if let syn::Item::Impl(i) = item
            && i.trait_.is_none()
        {
            for it in &i.items {
                if let syn::ImplItem::Const(c) = it
                    && c.ident == "JOINT_NAMES"
                    && let syn::Expr::Array(a) = &c.expr
                {
                    for e in &a.elems {
                        if let syn::Expr::Lit(syn::ExprLit {
                            lit: syn::Lit::Str(s),
                            ..
                        }) = e
                        {
                            out.push(s.value());
                        }
                    }
                }
            }
        }
    }
    out
}

/// The header: the comment lines before the first blank line.
fn header(file: &str) -> Vec<&str> {
    file.lines().take_while(|l| !l.is_empty()).collect()
}

/// Holds the file generated from `names` against the plain robot's.
/// `Ok(false)` when the model refused the names (nothing generated).
pub fn audit(names: &Names) -> Result<bool, String> {
    let Some((model, text, file)) = generated(names) else {
        return Ok(false);
    };
    check(names, &model, &text, &file).map(|()| true)
}

/// Holds `file`, generated from `text` (parsed as `model`), against the
/// plain robot's file.
pub fn check(names: &Names, model: &Model, text: &str, file: &str) -> Result<(), String> {
    static PLAIN: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    let plain = PLAIN.get_or_init(|| {
        let (_, _, plain) = generated(&Names::plain()).expect("the plain robot generates");
        plain
    });
    if let Some(c) = file.chars().find(|&c| c != '\n' && is_hazard(c)) {
        return Err(format!("raw {c:?} in the generated file"));
    }
    let (head, plain_head) = (header(file), header(plain));
    if head.len() != plain_head.len() || !head.iter().all(|l| l.starts_with("// ")) {
        return Err(format!(
            "the header is not {} comment lines: {head:?}",
            plain_head.len()
        ));
    }
    let parsed = syn::parse_file(file).map_err(|e| format!("does not parse: {e}"))?;
    let plain_parsed = syn::parse_file(plain).expect("the plain file parses");
    if shape(&parsed) != shape(&plain_parsed) {
        return Err(format!(
            "other items than the plain robot's:\n{:?}\n{:?}",
            shape(&parsed),
            shape(&plain_parsed)
        ));
    }
    let expect = |what: &str, got: Option<String>, want: &str| {
        if got.as_deref() == Some(want) {
            Ok(())
        } else {
            Err(format!("{what} is {got:?}, not {want:?}"))
        }
    };
    expect(
        "END_EFFECTOR",
        constant(&parsed, "END_EFFECTOR"),
        &names.links[2],
    )?;
    expect("URDF_PATH", constant(&parsed, "URDF_PATH"), &names.path)?;
    expect("URDF", constant(&parsed, "URDF"), text)?;
    let dofs: Vec<String> = model.dof_names().iter().map(|s| s.to_string()).collect();
    if joint_names(&parsed) != dofs || dofs != names.joints {
        return Err(format!("JOINT_NAMES are {:?}", joint_names(&parsed)));
    }
    Ok(())
}
