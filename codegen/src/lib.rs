//! kinodyn's generator: Model → expression graph → simplified graph → Rust.
//! The stages and the module map are in `docs/DESIGN.md`.
//!
//! For a build script, [`Builder`] is the whole interface. The public
//! modules are what the `derive_robot` macro, the `kinodyn` command-line
//! tool and the test suites use besides: the registry of generated
//! functions and laws, the option check, `generate` and its output, the
//! interpreter over the graph ([`functions::Functions`]). The algorithms,
//! the simplifier, the lowering and the emission backends are internal.
#![warn(missing_docs)]

// The interface.
pub mod base;
pub mod builder;
pub mod constraint;
pub mod control;
pub mod emit;
pub mod error;
pub mod expr;
pub mod function;
pub mod functions;
pub mod looped;
pub mod options;
pub mod output;
pub mod registry;
pub mod regressor;
pub mod robot;
pub mod stats;
pub mod task;
pub mod text;

// The stages behind it.
mod algebra;
mod articulated;
mod backend;
mod canonical;
mod cost;
mod differentiate;
mod dynamics;
mod kinematics;
mod lower;
mod mass;
mod reuse;
mod root;
mod simplify;
mod solve;
mod vec3;

pub use builder::Builder;
pub use error::Error;
pub use expr::{Graph, Id, Node, Var};
/// The model stage (re-exported for the base option: `model::BaseKind`).
pub use kinodyn_model as model;
/// The order of the generalised coordinates ([`Builder::joint_order`]).
pub use kinodyn_model::JointOrder;

/// The README's build-script example, compiled as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
