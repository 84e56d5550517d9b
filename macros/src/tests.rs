//! Expansion tests, without a compiler in the loop: the expansion is called
//! on token streams. Paths resolve against `CARGO_MANIFEST_DIR`, this crate's
//! directory, as no source file is known outside the compiler; the
//! `Builder` resolves them against the same directory.
//!
//! The messages as a user sees them, on their spans, are the UI tests in
//! `tests/ui/` of the `kinodyn-tests` package.

use kinodyn_codegen::Builder;
use kinodyn_codegen::emit::format_file;
use kinodyn_codegen::functions::Kind;
use proc_macro2::TokenStream;
use quote::quote;

use crate::expand::derive_robot;

/// The items of a file except structs, formatted (twice, so that doc
/// attributes and `///` comments, trailing commas and the like come out in
/// one form whatever their origin).
fn impls(file: syn::File) -> String {
    let items = file
        .items
        .into_iter()
        .filter(|i| !matches!(i, syn::Item::Struct(_)));
    let once = format_file(quote!(#(#items)*)).expect("items format");
    let tokens: TokenStream = once.parse().expect("formatted items lex");
    format_file(tokens).expect("items format")
}

/// The first differing line of two texts, with its number.
fn first_difference(a: &str, b: &str) -> String {
    let mut lines = a.lines().zip(b.lines()).enumerate();
    match lines.find(|(_, (x, y))| x != y) {
        Some((i, (x, y))) => format!("line {}:\n  macro:   {x}\n  builder: {y}", i + 1),
        None => format!(
            "one is a prefix of the other ({} vs {} lines)",
            a.lines().count(),
            b.lines().count()
        ),
    }
}

/// The messages of the `compile_error!`s in an expansion.
fn errors(attr: TokenStream, item: TokenStream) -> Vec<String> {
    let file: syn::File = syn::parse2(derive_robot(attr, item)).expect("expansion parses");
    file.items
        .iter()
        .filter_map(|i| match i {
            syn::Item::Macro(m) if m.mac.path.segments.last()?.ident == "compile_error" => Some(
                syn::parse2::<syn::LitStr>(m.mac.tokens.clone())
                    .ok()?
                    .value(),
            ),
            _ => None,
        })
        .collect()
}

#[test]
fn macro_and_builder_emit_the_same_code_for_panda() {
    let expanded = derive_robot(
        quote!("../robots/panda.urdf", ee = "panda_hand_tcp"),
        quote!(
            pub struct Panda;
        ),
    );
    let expanded: syn::File = syn::parse2(expanded).expect("expansion parses");
    let built = Builder::new("../robots/panda.urdf")
        .name("Panda")
        .end_effector("panda_hand_tcp")
        .source()
        .expect("Panda generates");
    let built = syn::parse_file(&built).expect("the builder's file parses");
    let (expanded, built) = (impls(expanded), impls(built));
    assert!(expanded.contains("impl ::kinodyn::Dynamics<7> for Panda"));
    assert!(
        expanded == built,
        "the two routes differ:\n{}",
        first_difference(&expanded, &built)
    );
}

#[test]
fn macro_and_builder_agree_on_gravity_and_functions() {
    let expanded = derive_robot(
        quote!(
            "../robots/ur5.urdf",
            ee = "tool0",
            gravity = [0, -9.81, 0.5],
            functions = [kinematics, gravity]
        ),
        quote!(
            struct Ur5;
        ),
    );
    let expanded: syn::File = syn::parse2(expanded).expect("expansion parses");
    let built = Builder::new("../robots/ur5.urdf")
        .name("Ur5")
        .end_effector("tool0")
        .gravity([0.0, -9.81, 0.5])
        .functions(&[
            Kind::Fk,
            Kind::Jacobian,
            Kind::FkJacobian,
            Kind::JdotQd,
            Kind::Gravity,
        ])
        .source()
        .expect("UR5 generates");
    let built = syn::parse_file(&built).expect("the builder's file parses");
    let (expanded, built) = (impls(expanded), impls(built));
    assert!(expanded.contains("impl ::kinodyn::Kinematics<6> for Ur5"));
    assert!(!expanded.contains("Dynamics"));
    assert!(
        expanded == built,
        "the two routes differ:\n{}",
        first_difference(&expanded, &built)
    );
}

#[test]
fn the_item_comes_through_unchanged() {
    let item = quote!(
        /// Docs.
        #[derive(Debug)]
        pub(crate) struct Pendulum;
    );
    let out = derive_robot(
        quote!("../robots/double_pendulum_continuous.urdf", ee = "link2"),
        item.clone(),
    );
    assert!(out.to_string().starts_with(&item.to_string()));
    let out = derive_robot(quote!("nowhere.urdf", ee = "x"), item.clone());
    assert!(out.to_string().ends_with(&item.to_string()));
}

#[test]
fn every_error_of_an_attribute_is_reported() {
    let messages = errors(
        quote!(
            "../robots/ur5.urdf",
            ee = "tool",
            gravity = [0, -9.81],
            colour = "red",
            functions = [fk, mass_matrx],
            ee = "tool0"
        ),
        quote!(
            struct Ur5(u8);
        ),
    );
    let expected = [
        "unknown option `colour`",
        "`gravity` takes 3 numbers",
        "unknown function `mass_matrx`; did you mean `mass_matrix`",
        "duplicate option `ee`",
        "remove the fields",
        "no link named \"tool\" in ../robots/ur5.urdf; did you mean \"tool0\"",
    ];
    assert_eq!(messages.len(), expected.len(), "{messages:#?}");
    for (message, start) in messages.iter().zip(expected) {
        assert!(message.starts_with(start), "{message:?} vs {start:?}");
    }
}

#[test]
fn syntax_errors_do_not_hide_the_next_option() {
    let messages = errors(
        quote!("../robots/ur5.urdf", ee = tool0, gravity = [0, 0, "g"], functions fk),
        quote!(
            struct Ur5;
        ),
    );
    assert_eq!(messages.len(), 3, "{messages:#?}");
    assert_eq!(
        messages[0],
        "the end-effector link's name is a string literal: `ee = \"tool0\"`"
    );
    assert!(messages[1].contains("gravity components are numbers"));
    assert!(messages[2].starts_with("expected `=` after `functions`"));
}

#[test]
fn a_missing_path_and_ee_are_reported() {
    let messages = errors(
        quote!(functions = [fk]),
        quote!(
            struct R;
        ),
    );
    assert_eq!(messages.len(), 2, "{messages:#?}");
    assert!(messages[0].starts_with("the first argument is the URDF path"));
    assert!(messages[1].starts_with("missing `ee = \"<link>\"`"));
    let messages = errors(
        quote!(),
        quote!(
            struct R;
        ),
    );
    assert!(
        messages[0].starts_with("missing arguments"),
        "{messages:#?}"
    );
}

#[test]
fn trailing_commas_negative_and_integer_gravity_parse() {
    let messages = errors(
        quote!(
            "../robots/double_pendulum_continuous.urdf",
            ee = "link2",
            gravity = [-1, 2.5, -9.81,],
            functions = [dynamics,],
        ),
        quote!(
            struct R;
        ),
    );
    assert!(messages.is_empty(), "{messages:#?}");
}

#[test]
fn macro_and_builder_agree_on_task_constraints_and_laws() {
    use kinodyn_codegen::control::Law;
    use kinodyn_codegen::task::TaskKind;
    let expanded = derive_robot(
        quote!(
            "../robots/panda.urdf",
            ee = "panda_hand_tcp",
            task = pose,
            constraint(elbow_side = pos("panda_link4").y),
            control = [clik, task_priority, computed_torque],
        ),
        quote!(
            pub struct Panda;
        ),
    );
    let expanded: syn::File = syn::parse2(expanded).expect("expansion parses");
    // The constraint's text is spaced differently from the macro's tokens on
    // purpose: the text is not part of the emitted code. (Panda: n = 7, a
    // pose task leaves room for one constraint.)
    let built = Builder::new("../robots/panda.urdf")
        .name("Panda")
        .end_effector("panda_hand_tcp")
        .task(TaskKind::Pose)
        .constraint("elbow_side", r#"pos( "panda_link4" ).y"#)
        .control(&[Law::Clik, Law::TaskPriority, Law::ComputedTorque])
        .source()
        .expect("Panda generates");
    let built = syn::parse_file(&built).expect("the builder's file parses");
    let (expanded, built) = (impls(expanded), impls(built));
    for f in [
        "fn task(",
        "fn task_jacobian(",
        "fn task_jdot_qd(",
        "fn clik(",
        "fn task_priority(",
        "fn computed_torque(",
    ] {
        assert!(expanded.contains(f), "{f} missing");
    }
    assert!(expanded.contains("[\"elbow_side\"]"));
    assert!(
        expanded == built,
        "the two routes differ:\n{}",
        first_difference(&expanded, &built)
    );
}

#[test]
fn constraints_without_control_emit_the_task_functions_only() {
    let expanded = derive_robot(
        quote!(
            "../robots/ur5.urdf",
            ee = "tool0",
            functions = [fk],
            task = position,
            constraint(height = pos("forearm_link").z),
        ),
        quote!(
            struct Ur5;
        ),
    );
    let expanded = impls(syn::parse2(expanded).expect("expansion parses"));
    assert!(expanded.contains("fn task_jacobian("));
    assert!(
        expanded.contains("[[f64; 6]; 4]"),
        "3 task rows + 1 constraint row"
    );
    assert!(!expanded.contains("fn clik("));
}

#[test]
fn control_all_is_every_law_and_repeats_are_dropped() {
    use kinodyn_codegen::control::Law;
    let laws = |attr: TokenStream| {
        let cx = crate::ctxt::Ctxt::new();
        let options = crate::valid::options(crate::attr::parse(attr, &cx), &cx);
        assert!(cx.check().is_ok());
        options.control.expect("control options").laws
    };
    assert_eq!(
        laws(quote!("r.urdf", ee = "e", control = all)),
        Law::ALL.to_vec()
    );
    assert_eq!(
        laws(quote!(
            "r.urdf",
            ee = "e",
            control = [computed_torque, clik, clik,]
        )),
        [Law::ComputedTorque, Law::Clik]
    );
}

#[test]
fn every_control_error_of_an_attribute_is_reported() {
    let messages = errors(
        quote!(
            "../robots/ur5.urdf",
            ee = "tool0",
            task = orientation,
            constraint(a = pos("forearm").z),
            constraint(b = joint("elbow")),
            constraint(c = q[0] % 2.0),
            constraint(a = q[1]),
            constraint(d = q[2]),
            control = [clik, clk, all],
            task = position,
            control = all,
        ),
        quote!(
            struct Ur5;
        ),
    );
    // In the order found (the compiler sorts them by position): the
    // options, then what needs the model (kinodyn_codegen::options: the
    // constraints in declaration order, then whether they fit). The task is
    // bad, so it is a pose task, which leaves the UR5 (n = 6) no room for
    // constraints.
    let expected = [
        "unknown task `orientation`",
        "unknown control law `clk`; did you mean `clik` or `clik2`?",
        "`all` is not a law",
        "duplicate option `task`",
        "duplicate option `control`",
        "constraint `a`: no link named \"forearm\"; did you mean \"forearm_link\"",
        "constraint `b`: no moving joint named \"elbow\"; did you mean \"elbow_joint\"",
        "constraint `c`: only + - * / are allowed",
        "duplicate constraint name `a`",
        "too many constraints: 4 declared, but a pose task (m = 6)",
    ];
    assert_eq!(messages.len(), expected.len(), "{messages:#?}");
    for (message, start) in messages.iter().zip(expected) {
        assert!(message.starts_with(start), "{message:?} vs {start:?}");
    }
}

#[test]
fn constraints_that_do_not_fit_are_reported_on_the_first_extra_one() {
    // UR5: n = 6; a pose task leaves no room, a position task room for 3.
    let messages = errors(
        quote!(
            "../robots/ur5.urdf",
            ee = "tool0",
            constraint(a = q[0]),
            constraint(b = q[1]),
        ),
        quote!(
            struct Ur5;
        ),
    );
    assert_eq!(messages.len(), 1, "{messages:#?}");
    assert!(
        messages[0].starts_with(
            "too many constraints: 2 declared, but a pose task (m = 6) on a robot with n = 6 \
             degrees of freedom leaves room for n − m = 0 (r ≤ n − m); `a` is the first"
        ),
        "{messages:#?}"
    );
    assert!(messages[0].ends_with("with `task = position` (m = 3) both fit"));
    // The double pendulum (n = 2) has no room for a position task at all.
    let messages = errors(
        quote!(
            "../robots/double_pendulum_continuous.urdf",
            ee = "link2",
            task = position,
            control = [clik],
        ),
        quote!(
            struct R;
        ),
    );
    assert_eq!(
        messages,
        [
            "a position task has m = 3 rows, more than the robot's n = 2 degrees of freedom (m + r ≤ n)"
        ]
    );
}

#[test]
fn control_syntax_errors_do_not_hide_the_next_option() {
    let messages = errors(
        quote!(
            "../robots/ur5.urdf",
            ee = "tool0",
            task = "pose",
            constraint = q[0],
            constraint(type = q[0]),
            constraint(a = pos("x").),
            constraint(b = q[0], c = q[1]),
            constraint(d q[0]),
            control = clik,
            control = [clik 2],
        ),
        quote!(
            struct Ur5;
        ),
    );
    let expected = [
        "the task is a word, not a string literal: `task = pose`",
        "expected `(` after `constraint`",
        "`type` is a Rust keyword",
        "constraint `a`: unexpected end of input",
        "one constraint per `constraint(…)`",
        "expected `=` after the constraint's name: `constraint(d = <expression>)`",
        "the laws are a list in brackets, `control = [clik]`",
        "expected `,` between the entries",
        "duplicate option `control`",
    ];
    assert_eq!(messages.len(), expected.len(), "{messages:#?}");
    for (message, start) in messages.iter().zip(expected) {
        assert!(message.starts_with(start), "{message:?} vs {start:?}");
    }
}

/// The attribute's docs name every function and group of the registry, and
/// every law of the law table.
#[test]
fn docs_name_every_registered_function() {
    let docs = include_str!("lib.rs");
    let names = Kind::ALL.map(|k| k.name());
    let groups = kinodyn_codegen::registry::Group::ALL.map(|g| g.name());
    let laws = kinodyn_codegen::control::Law::ALL.map(|l| l.name());
    for name in names.iter().chain(&groups).chain(&laws) {
        assert!(
            docs.contains(&format!("`{name}`")),
            "macros/src/lib.rs lacks `{name}`"
        );
    }
}

/// `scalar = f32` emits what the Builder's `.scalar(Scalar::F32)` emits.
#[test]
fn macro_and_builder_agree_on_scalar_f32() {
    use kinodyn_codegen::robot::Scalar;
    let expanded = derive_robot(
        quote!("../robots/ur5.urdf", ee = "tool0", scalar = f32),
        quote!(
            struct Ur5;
        ),
    );
    let expanded: syn::File = syn::parse2(expanded).expect("expansion parses");
    let built = Builder::new("../robots/ur5.urdf")
        .name("Ur5")
        .end_effector("tool0")
        .scalar(Scalar::F32)
        .source()
        .expect("UR5 generates");
    let built = syn::parse_file(&built).expect("the builder's file parses");
    let (expanded, built) = (impls(expanded), impls(built));
    assert!(expanded.contains("q: &[f32; 6]"), "an f32 signature");
    assert!(!expanded.contains("impl ::kinodyn::Dynamics<6>"));
    assert!(
        expanded == built,
        "the two routes differ:\n{}",
        first_difference(&expanded, &built)
    );
}

/// A bad scalar value, a string for it, and laws in f32 are errors.
#[test]
fn scalar_errors() {
    let unknown = errors(
        quote!("../robots/ur5.urdf", ee = "tool0", scalar = f16),
        quote!(
            struct Ur5;
        ),
    );
    assert_eq!(unknown.len(), 1, "{unknown:#?}");
    assert!(
        unknown[0].starts_with("unknown scalar type `f16`; did you mean `f32`?"),
        "{unknown:?}"
    );
    let quoted = errors(
        quote!("../robots/ur5.urdf", ee = "tool0", scalar = "f32"),
        quote!(
            struct Ur5;
        ),
    );
    assert_eq!(
        quoted,
        ["the scalar type is a word, not a string literal: `scalar = f32`"]
    );
    let laws = errors(
        quote!(
            "../robots/ur5.urdf",
            ee = "tool0",
            scalar = f32,
            control = [clik]
        ),
        quote!(
            struct Ur5;
        ),
    );
    assert!(laws.is_empty(), "f32 laws are generated: {laws:#?}");
}

/// `batch = 4` emits what the Builder's `.batch(4)` emits; 0 lanes is an
/// error on the literal.
#[test]
fn macro_and_builder_agree_on_batch() {
    let expanded = derive_robot(
        quote!(
            "../robots/ur5.urdf",
            ee = "tool0",
            functions = [fk, gravity],
            batch = 4
        ),
        quote!(
            struct Ur5;
        ),
    );
    let expanded: syn::File = syn::parse2(expanded).expect("expansion parses");
    let built = Builder::new("../robots/ur5.urdf")
        .name("Ur5")
        .end_effector("tool0")
        .functions(&[Kind::Fk, Kind::Gravity])
        .batch(4)
        .source()
        .expect("UR5 generates");
    let built = syn::parse_file(&built).expect("the builder's file parses");
    let (expanded, built) = (impls(expanded), impls(built));
    assert!(expanded.contains("pub fn gravity_batch(q: &[[f64; 4]; 6]) -> [[f64; 4]; 6]"));
    assert!(
        expanded == built,
        "the two routes differ:\n{}",
        first_difference(&expanded, &built)
    );
    let zero = errors(
        quote!("../robots/ur5.urdf", ee = "tool0", batch = 0),
        quote!(
            struct Ur5;
        ),
    );
    assert_eq!(zero, ["a batch has 1 to 16 lanes, not 0"]);
}

/// `base = floating` emits what the Builder's `.base(BaseKind::Floating)`
/// emits: `q` of 13 entries (the base's 7 first), `v` of 12.
#[test]
fn macro_and_builder_agree_on_base_floating() {
    use kinodyn_codegen::model::BaseKind;
    let expanded = derive_robot(
        quote!("../robots/ur5.urdf", ee = "tool0", base = floating),
        quote!(
            struct Ur5;
        ),
    );
    let expanded: syn::File = syn::parse2(expanded).expect("expansion parses");
    let built = Builder::new("../robots/ur5.urdf")
        .name("Ur5")
        .end_effector("tool0")
        .base(BaseKind::Floating)
        .source()
        .expect("UR5 generates");
    let built = syn::parse_file(&built).expect("the builder's file parses");
    let (expanded, built) = (impls(expanded), impls(built));
    assert!(expanded.contains("pub const NQ: usize = 13;"));
    assert!(expanded.contains("pub const BASE: &'static str = \"floating\";"));
    // The signature is broken over lines by the formatter: compare it on one.
    let one_line = expanded
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .replace("( ", "(")
        .replace(", )", ")");
    assert!(
        one_line.contains(
            "pub fn inverse_dynamics(q: &[f64; 13], qd: &[f64; 12], qdd: &[f64; 12]) -> [f64; 12]"
        ),
        "the floating-base signature"
    );
    assert!(
        expanded == built,
        "the two routes differ:\n{}",
        first_difference(&expanded, &built)
    );
}

/// An unknown base, a string for it, a base on a URDF whose root joint is
/// already floating, and functions a moving base does not serve are errors.
#[test]
fn base_errors() {
    let unknown = errors(
        quote!("../robots/ur5.urdf", ee = "tool0", base = floaty),
        quote!(
            struct Ur5;
        ),
    );
    assert_eq!(unknown.len(), 1, "{unknown:#?}");
    assert!(
        unknown[0].starts_with("unknown base `floaty`; did you mean `floating`?"),
        "{unknown:?}"
    );
    for name in ["`fixed`", "`floating`", "`planar`"] {
        assert!(unknown[0].contains(name), "{unknown:?} lacks {name}");
    }
    let quoted = errors(
        quote!("../robots/ur5.urdf", ee = "tool0", base = "planar"),
        quote!(
            struct Ur5;
        ),
    );
    assert_eq!(
        quoted,
        ["the base is a word, not a string literal: `base = planar`"]
    );
    let twice = errors(
        quote!(
            "../robots/extra/base/g1_legs.urdf",
            ee = "left_ankle_roll_link",
            base = planar
        ),
        quote!(
            struct G1;
        ),
    );
    assert_eq!(twice.len(), 1, "{twice:#?}");
    assert!(
        twice[0].contains("already floating; drop the base option"),
        "{twice:?}"
    );
    let unserved = errors(
        quote!(
            "../robots/ur5.urdf",
            ee = "tool0",
            base = floating,
            functions = [fk, identification]
        ),
        quote!(
            struct Ur5;
        ),
    );
    assert_eq!(unserved.len(), 1, "{unserved:#?}");
    assert!(
        unserved[0].contains("not generated on a floating base yet"),
        "{unserved:?}"
    );
    let fixed = errors(
        quote!("../robots/ur5.urdf", ee = "tool0", base = fixed),
        quote!(
            struct Ur5;
        ),
    );
    assert!(fixed.is_empty(), "{fixed:#?}");
}

/// `emission = looped` emits what the Builder's `.emission(Looped)` emits:
/// the dynamics as loops over `LOOPED_BODIES`; an unknown value is an error
/// on it with the closest name.
#[test]
fn macro_and_builder_agree_on_emission_looped() {
    use kinodyn_codegen::robot::Emission;
    let expanded = derive_robot(
        quote!("../robots/ur5.urdf", ee = "tool0", emission = looped),
        quote!(
            struct Ur5;
        ),
    );
    let expanded: syn::File = syn::parse2(expanded).expect("expansion parses");
    let built = Builder::new("../robots/ur5.urdf")
        .name("Ur5")
        .end_effector("tool0")
        .emission(Emission::Looped)
        .source()
        .expect("UR5 generates");
    let built = syn::parse_file(&built).expect("the builder's file parses");
    let (expanded, built) = (impls(expanded), impls(built));
    assert!(expanded.contains("LOOPED_BODIES"), "looped");
    assert!(
        expanded == built,
        "the two routes differ:\n{}",
        first_difference(&expanded, &built)
    );
    let unknown = errors(
        quote!("../robots/ur5.urdf", ee = "tool0", emission = loop),
        quote!(
            struct Ur5;
        ),
    );
    assert_eq!(unknown.len(), 1, "{unknown:#?}");
    assert!(
        unknown[0].starts_with("unknown emission `loop`; did you mean `looped`?"),
        "{unknown:?}"
    );
}
