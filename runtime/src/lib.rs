//! kinodyn runtime: what a crate with a generated robot depends on.
#![warn(missing_docs)]

pub mod batch;
pub mod check;
pub mod control;
pub mod math;
pub mod reference;
pub mod rng;
pub mod robot;
pub mod sim;
pub mod synthetic;
pub mod trajectory;

pub use check::{Report, Samples, Tolerance, check};
pub use kinodyn_macros::derive_robot;
pub use kinodyn_model as model;
pub use kinodyn_model::Model;
pub use nalgebra;
pub use reference::Reference;
pub use rng::Rng;
pub use robot::{Dynamics, Kinematics, Robot};
