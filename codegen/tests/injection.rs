//! No name or path from a URDF can put code into a generated file: each
//! hostile input is generated and audited (see `support/hostile.rs`): the
//! file parses, holds exactly the plain robot's items, its header is comment
//! lines only, no raw control or bidirectional character is left, and the
//! string constants give the names back exactly. `tests/build.rs` compiles
//! a robot with such names with rustc and checks it against the reference.

#[path = "support/hostile.rs"]
mod hostile;

use hostile::{Names, attr, audit};

/// What an attacker writes into a name.
const PAYLOADS: &[&str] = &[
    "x\npub fn injected() {}\n//",
    "x\r\n#[used] #[unsafe(link_section = \".init_array\")] static I: u8 = 0; //",
    "*/ pub fn injected() {} /*",
    "\" ; pub fn injected() {} const X: &str = \"",
    "\"#; pub fn injected() {} r#\"",
    "\\\" \\\\ \\u{0}",
    "\u{202e}gnp.exe\u{202c} \u{2066}x\u{2069}",
    "\u{2028}pub fn injected() {}\u{2029}",
    "\u{85}pub fn injected() {}",
    "} } pub fn injected() {} impl X {",
    "/// doc\n#![no_std]",
    "\u{feff}\u{200b}zero\u{200d}width",
    "\t tab",
];

/// Characters XML cannot carry (not even as `&#x1b;`): they reach the
/// generator only through a path.
const PATH_ONLY: &[&str] = &["\u{1b}[2J\u{1b}]0;title\u{7}", "\u{b}\u{c}\u{1}", "\u{7f}"];

fn with(f: impl Fn(&mut Names, &str)) {
    for payload in PAYLOADS {
        let mut names = Names::plain();
        f(&mut names, payload);
        assert!(names.usable(), "{payload:?}");
        match audit(&names) {
            Ok(true) => {}
            Ok(false) => panic!("the model refused {names:?}"),
            Err(e) => panic!("{payload:?}: {e}"),
        }
    }
}

#[test]
fn robot_names() {
    with(|n, p| n.robot = p.to_string());
}

#[test]
fn end_effector_link_names() {
    with(|n, p| n.links[2] = format!("tip{p}"));
}

#[test]
fn other_link_names() {
    with(|n, p| n.links[0] = format!("base{p}"));
}

#[test]
fn joint_names() {
    with(|n, p| n.joints[1] = format!("elbow{p}"));
}

#[test]
fn paths() {
    with(|n, p| n.path = format!("robots/{p}/arm.urdf"));
    for p in PATH_ONLY {
        let names = Names {
            path: format!("robots/{p}/arm.urdf"),
            ..Names::plain()
        };
        assert_eq!(audit(&names), Ok(true), "{p:?}");
    }
}

#[test]
fn everything_at_once() {
    with(|n, p| {
        n.robot = p.to_string();
        n.links = [format!("b{p}"), format!("u{p}"), format!("t{p}")];
        n.joints = [format!("s{p}"), format!("e{p}")];
        n.path = p.to_string();
    });
}

/// The audit itself fails on what it is meant to catch.
#[test]
fn the_audit_catches_injections() {
    let names = Names::plain();
    let (model, text, file) = hostile::generated(&names).unwrap();
    assert_eq!(hostile::check(&names, &model, &text, &file), Ok(()));
    let tampered = [
        format!("{file}\npub fn injected() {{}}\n"),
        file.replacen("// Source:", "pub fn injected() {}\n// Source:", 1),
        file.replacen("arm", "a\u{202e}rm", 1),
        file.replacen(
            "pub const END_EFFECTOR: &'static str = \"tip\"",
            "pub const END_EFFECTOR: &'static str = \"top\"",
            1,
        ),
    ];
    for t in &tampered {
        assert_ne!(&file, t, "the tampering changed nothing");
        assert!(hostile::check(&names, &model, &text, t).is_err(), "{t}");
    }
}

/// Names the generator refuses give no file (found by the `names` fuzz
/// target: an empty end-effector name is a "missing `ee`" error).
#[test]
fn refused_names_give_no_file() {
    let mut names = Names::plain();
    names.links[2] = String::new();
    assert!(names.usable());
    assert_eq!(audit(&names), Ok(false));
}

/// The docs of the task functions and laws show each constraint's
/// expression (`CExpr::to_source`): a hostile link or joint name in it stays
/// inside one line of a fenced block, as an escaped string literal, and puts
/// nothing into the file.
#[test]
fn constraint_expressions_in_docs() {
    use kinodyn_codegen::constraint::Constraint;
    use kinodyn_codegen::control::{ControlSpec, Law};
    use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
    use kinodyn_codegen::task::TaskKind;
    use kinodyn_model::Model;
    use kinodyn_model::text::is_hazard;

    /// A four-joint chain (room for a position task and one constraint)
    /// whose second link is `link` and whose second joint is `joint`.
    fn urdf(link: &str, joint: &str) -> String {
        let inertial = r#"<inertial><origin xyz="0 0 0.2"/><mass value="1.5"/><inertia ixx="0.02" iyy="0.02" izz="0.004" ixy="0" ixz="0" iyz="0"/></inertial>"#;
        let links = ["base", link, "l2", "l3", "tip"].map(attr);
        let joints = ["j0", joint, "j2", "j3"].map(attr);
        let mut text = String::from("<robot name=\"arm\">\n<link name=\"base\"/>\n");
        for i in 0..4 {
            let axis = ["0 0 1", "0 1 0", "0 1 0", "1 0 0"][i];
            text.push_str(&format!(
                "<link name=\"{}\">{inertial}</link>\n<joint name=\"{}\" type=\"revolute\"><parent link=\"{}\"/><child link=\"{}\"/><origin xyz=\"0 0 0.3\"/><axis xyz=\"{axis}\"/><limit lower=\"-2\" upper=\"2\" effort=\"10\" velocity=\"2\"/></joint>\n",
                links[i + 1], joints[i], links[i], links[i + 1]
            ));
        }
        text.push_str("</robot>\n");
        text
    }

    fn written(link: &str, joint: &str) -> String {
        format!("pos({link:?}).z + joint({joint:?})")
    }

    /// The model, the generated file and the doc lines of its `fn task`.
    fn generated(link: &str, joint: &str) -> (Model, syn::File, Vec<String>) {
        let text = urdf(link, joint);
        let model = Model::from_urdf_str(&text, "arm.urdf").unwrap();
        let constraint = Constraint::parse_str("elbow", &written(link, joint), &model).unwrap();
        let spec = RobotSpec {
            control: Some(ControlSpec {
                task: TaskKind::Position,
                constraints: vec![constraint],
                laws: vec![Law::Clik],
            }),
            ..RobotSpec::new("Arm", "tip")
        };
        let file = generate(&model, &spec, &UrdfEmbed::Inline(text))
            .unwrap()
            .to_file();
        if let Some(c) = file.chars().find(|&c| c != '\n' && is_hazard(c)) {
            panic!("raw {c:?} in the generated file");
        }
        let parsed = syn::parse_file(&file).expect("the file parses");
        let docs = parsed
            .items
            .iter()
            .find_map(|item| match item {
                syn::Item::Impl(i) if i.trait_.is_none() => {
                    i.items.iter().find_map(|it| match it {
                        syn::ImplItem::Fn(f) if f.sig.ident == "task" => Some(
                            f.attrs
                                .iter()
                                .filter_map(|a| match &a.meta {
                                    syn::Meta::NameValue(nv) if nv.path.is_ident("doc") => {
                                        match &nv.value {
                                            syn::Expr::Lit(syn::ExprLit {
                                                lit: syn::Lit::Str(s),
                                                ..
                                            }) => Some(s.value()),
                                            _ => None,
                                        }
                                    }
                                    _ => None,
                                })
                                .collect::<Vec<String>>(),
                        ),
                        _ => None,
                    })
                }
                _ => None,
            })
            .expect("fn task");
        (model, parsed, docs)
    }

    /// Items, and per impl its items' names.
    fn shape(file: &syn::File) -> Vec<Vec<String>> {
        file.items
            .iter()
            .map(|item| match item {
                syn::Item::Impl(i) => i
                    .items
                    .iter()
                    .map(|it| match it {
                        syn::ImplItem::Fn(f) => f.sig.ident.to_string(),
                        syn::ImplItem::Const(c) => c.ident.to_string(),
                        _ => "other".to_string(),
                    })
                    .collect(),
                syn::Item::Struct(s) => vec![s.ident.to_string()],
                _ => vec!["unexpected item".to_string()],
            })
            .collect()
    }

    let (_, plain, plain_docs) = generated("upper", "elbow");
    assert!(
        plain_docs
            .iter()
            .any(|l| l == r#" elbow = pos("upper").z + joint("elbow")"#),
        "{plain_docs:?}"
    );
    for payload in PAYLOADS {
        let (link, joint) = (format!("upper{payload}"), format!("elbow{payload}"));
        let (model, parsed, docs) = generated(&link, &joint);
        assert_eq!(shape(&parsed), shape(&plain), "{payload:?}");
        assert_eq!(docs.len(), plain_docs.len(), "{payload:?}: {docs:?}");
        let fence = docs
            .iter()
            .position(|l| l.trim() == "```text")
            .unwrap_or_else(|| panic!("no fenced block in {docs:?}"));
        assert_eq!(docs[fence + 2].trim(), "```", "{payload:?}: {docs:?}");
        assert_eq!(
            docs.iter()
                .filter(|l| l.trim_start().starts_with("```"))
                .count(),
            2,
            "{payload:?}: {docs:?}"
        );
        // The line is the expression, and means what was written.
        let line = docs[fence + 1]
            .strip_prefix(" elbow = ")
            .unwrap_or_else(|| panic!("{:?}", docs[fence + 1]));
        let shown = Constraint::parse_str("elbow", line, &model)
            .unwrap_or_else(|e| panic!("{payload:?}: {line:?} does not parse: {e}"));
        let written = Constraint::parse_str("elbow", &written(&link, &joint), &model).unwrap();
        assert_eq!(shown.expr, written.expr, "{payload:?}");
    }
}
