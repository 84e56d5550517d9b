//! kinodyn's generator: Model → expression graph → simplified graph → Rust.
#![warn(missing_docs)]

pub mod expr;
pub mod simplify;

pub mod algebra;

pub use expr::{Graph, Id, Node, Var};
pub mod builder;
pub mod canonical;
pub mod dynamics;
pub mod emit;
pub mod error;
pub mod functions;
pub mod kinematics;
pub mod options;
pub mod output;
pub mod robot;
pub mod solve;
pub mod stats;
pub mod vec3;

pub use builder::Builder;
pub use error::Error;
pub mod constraint;
pub mod control;
pub mod differentiate;
pub mod registry;
pub mod reuse;
pub mod task;
pub mod text;
