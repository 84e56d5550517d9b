//! What the fuzz targets run, as plain functions (a crash reproduces with
//! `cargo fuzz run TARGET artifacts/TARGET/crash-…`).
//!
//! Invariants checked on every input:
//!
//! - parsing returns a typed error or a model, never panics;
//! - an error's message is one line (the CLI prints it as `error: …`);
//! - a model answers every query (frames, DoF names, limits) and the
//!   reference evaluates it without panicking, also at NaN and infinite inputs;
//! - on a small model, generation of every function succeeds or returns a
//!   typed error, the emitted file parses, and the interpreter evaluates it.

use kinodyn::Reference;
use kinodyn_codegen::functions::{Functions, Kind};
use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
use kinodyn_model::Model;

/// Models up to this many DoF go through the reference.
pub const REFERENCE_DOF: usize = 64;
/// Models up to this many DoF go through generation (a few ms each).
pub const GENERATE_DOF: usize = 4;
/// ... and up to this many frames.
pub const GENERATE_FRAMES: usize = 24;

/// Parses `text`; checks the message of an error or queries the model.
pub fn parse(text: &str) -> Option<Model> {
    match Model::from_urdf_str(text, "fuzz.urdf") {
        Err(e) => {
            let message = e.to_string();
            assert!(!message.contains('\n'), "multi-line message: {message:?}");
            assert!(!message.contains('\r'), "multi-line message: {message:?}");
            None
        }
        Ok(model) => {
            query(&model);
            Some(model)
        }
    }
}

/// Every lookup the CLI and the generator make.
fn query(model: &Model) {
    let n = model.dof();
    assert_eq!(model.dof_names().len(), n);
    assert_eq!(model.dof_limits().len(), n);
    for frame in &model.frames {
        let _ = model
            .frame_index(&frame.name)
            .expect("a frame of the model is found");
    }
    for name in model.dof_names() {
        let _ = model.dof_index(name).expect("a DoF of the model is found");
    }
    let _ = model.frame_index("no such link \u{2603}");
    let _ = model.dof_index("");
}

/// The reference at ordinary, NaN and infinite inputs (outputs unchecked: no panic).
pub fn reference(model: &Model) {
    let n = model.dof();
    if n > REFERENCE_DOF {
        return;
    }
    let mut r = Reference::new(model);
    let ee = model.frames.len() - 1;
    for x in [0.3, f64::NAN, f64::INFINITY, 1e300] {
        let v = vec![x; n];
        let _ = r.frame_pose(&v, ee);
        let _ = r.jacobian(&v, ee);
        let _ = r.jdot_qd(&v, &v, ee);
        let _ = r.mass_matrix(&v);
        let _ = r.coriolis(&v, &v);
        let _ = r.gravity(&v);
        let _ = r.inverse_dynamics(&v, &v, &v);
        let _ = r.forward_dynamics(&v, &v, &v);
    }
}

/// Generation of every function for the last frame, when the model is small.
pub fn generate_small(model: &Model) {
    if model.dof() > GENERATE_DOF || model.frames.len() > GENERATE_FRAMES {
        return;
    }
    let ee = model.frames[model.frames.len() - 1].name.clone();
    let functions = match Functions::build(model, &ee, &Kind::ALL) {
        Ok(f) => f,
        Err(e) => {
            let message = e.to_string();
            assert!(!message.contains('\n'), "multi-line message: {message:?}");
            return;
        }
    };
    let n = model.dof();
    for f in &functions.functions {
        for x in [0.5, f64::NAN] {
            let v = vec![x; n];
            let args: Vec<&[f64]> = f.args.iter().map(|_| v.as_slice()).collect();
            let out = functions.eval(f, &args);
            assert_eq!(out.len(), f.outputs.len());
        }
    }
    let spec = RobotSpec::new("Fuzzed", &ee);
    match generate(model, &spec, &UrdfEmbed::Inline(String::new())) {
        Ok(code) => {
            let file = code.to_file();
            assert!(file.contains("pub struct Fuzzed;"));
        }
        Err(e) => {
            let message = e.to_string();
            assert!(!message.contains('\n'), "multi-line message: {message:?}");
        }
    }
}

/// The injection audit shared with `codegen/tests/injection.rs`.
#[path = "../../codegen/tests/support/hostile.rs"]
#[allow(dead_code)]
mod hostile;

/// Arbitrary names and path (the input split at `\u{0}`: robot, three
/// links, two joints, path) → the generated file parses, holds exactly the
/// plain robot's items, shows no raw hazard, and its string constants give
/// the names back (see `codegen/tests/support/hostile.rs`).
pub fn names(text: &str) {
    let mut parts = text.split('\u{0}').map(str::to_string);
    let mut next = || parts.next().unwrap_or_default();
    let names = hostile::Names {
        robot: next(),
        links: [next(), next(), next()],
        joints: [next(), next()],
        path: next(),
    };
    if !names.usable() {
        return;
    }
    if let Err(e) = hostile::audit(&names) {
        panic!("{names:?}: {e}");
    }
}
