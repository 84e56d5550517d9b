//! kinodyn's generator: Model → expression graph → simplified graph → Rust.
#![warn(missing_docs)]

pub mod expr;
pub mod simplify;

pub use expr::{Graph, Id, Node, Var};
pub mod canonical;
pub mod dynamics;
pub mod functions;
pub mod kinematics;
pub mod solve;
pub mod vec3;
