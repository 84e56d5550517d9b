//! Property tests of the generic numeric reference on random handmade models.
//!
//! One algorithm is the oracle of another (RNEA vs CRBA + Coriolis, ABA vs
//! RNEA), and finite differences of the pose, the mass matrix and the
//! potential energy check the kinematics, Coriolis and gravity.

mod common;

mod aba;
mod base;
mod coriolis;
mod crba;
mod kinematics;
mod mimic;
mod pinocchio_base;
mod rnea;
