//! kinodyn's generator: Model → expression graph → simplified graph → Rust.
//! The stages and the module map are in `docs/DESIGN.md`.
#![warn(missing_docs)]

pub mod algebra;
pub mod backend;
pub mod builder;
pub mod canonical;
pub mod constraint;
pub mod control;
pub mod cost;
pub mod differentiate;
pub mod dynamics;
pub mod emit;
pub mod error;
pub mod expr;
pub mod function;
pub mod functions;
pub mod kinematics;
pub mod lower;
pub mod options;
pub mod output;
pub mod registry;
pub mod reuse;
pub mod robot;
pub mod simplify;
pub mod solve;
pub mod stats;
pub mod task;
pub mod text;
pub mod vec3;

pub use builder::Builder;
pub use error::Error;
pub use expr::{Graph, Id, Node, Var};
