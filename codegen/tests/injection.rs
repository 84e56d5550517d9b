//! No name or path from a URDF can put code into a generated file: each
//! hostile input is generated and audited (see `support/hostile.rs`): the
//! file parses, holds exactly the plain robot's items, its header is comment
//! lines only, no raw control or bidirectional character is left, and the
//! string constants give the names back exactly. `tests/build.rs` compiles
//! a robot with such names with rustc and checks it against the reference.

#[path = "support/hostile.rs"]
mod hostile;

use hostile::{Names, audit};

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
