//! kinodyn runtime: what a crate with a generated robot depends on.
//!
//! # Features
//!
//! * `std` (default): everything — the [`Robot`], [`Kinematics`] and
//!   [`Dynamics`] traits, the numeric [`Reference`], the [`check`](mod@check) harness,
//!   [`JointMap`] (another tool's joint order ↔ the robot's),
//!   [`sim`], [`synthetic`] robots, [`trajectory`], [`Rng`],
//!   [`control::reference`], the [`derive_robot`] macro and the re-exports
//!   of [`nalgebra`] and the [`model`] (`kinodyn-model`).
//!
//! Without `std` (`kinodyn = { version = "0.1", default-features = false }`)
//! the crate is `#![no_std]`, needs no allocator and depends on `libm` only.
//! It offers what the *inherent* plain-array functions of a generated robot
//! call, so that they compile in a `#![no_std]` crate (a Cortex-M
//! controller, say):
//!
//! * [`math`]: [`sin_cos`](math::sin_cos), [`sin_cos_2`](math::sin_cos_2),
//!   [`sin_cos_4`](math::sin_cos_4), [`sin_cos_f32`](math::sin_cos_f32),
//!   [`sqrt`](math::sqrt) and [`sqrt_f32`](math::sqrt_f32);
//! * [`batch`]: [`Lanes`](batch::Lanes) (what `_batch` functions compute on),
//!   [`pack`](batch::pack), [`unpack`](batch::unpack);
//! * [`control`]: [`Target`](control::Target), [`Gains`](control::Gains),
//!   [`JointTarget`](control::JointTarget),
//!   [`JointGains`](control::JointGains), [`Command`](control::Command),
//!   [`Conditioning`](control::Conditioning) and their constructors.
//!
//! The trait impls a generator emits next to the inherent functions
//! (`Robot`, `Kinematics`, `Dynamics`) need `std`.
//!
//! Results are the same bits with and without `std` (the SIMD paths are
//! chosen by `cfg(target_feature)` at compile time, the square roots are
//! correctly rounded either way), except [`math::sin_cos`] beyond `8.2e5` rad
//! — far outside joint ranges — which falls back to the platform's
//! `sin`/`cos` with `std` and to `libm`'s without: on x86-64 Linux the two
//! differ by one ulp for about 6% of such arguments.
//!
//! `libm` is a plain dependency rather than a feature, so that
//! `default-features = false` alone gives a working crate; with `std` it is
//! compiled but not called.
#![cfg_attr(not(any(feature = "std", test)), no_std)]
#![warn(missing_docs)]

pub mod batch;
pub mod control;
pub mod math;
pub mod real;

#[cfg(feature = "std")]
pub mod check;
#[cfg(feature = "std")]
pub mod joints;
#[cfg(feature = "std")]
pub mod reference;
#[cfg(any(feature = "std", test))]
pub mod rng;
#[cfg(feature = "std")]
pub mod robot;
#[cfg(feature = "std")]
pub mod sim;
#[cfg(feature = "std")]
pub mod synthetic;
#[cfg(feature = "std")]
pub mod trajectory;

#[cfg(feature = "std")]
pub use check::{Report, Samples, Tolerance, check};
#[cfg(feature = "std")]
pub use joints::JointMap;
#[cfg(feature = "std")]
pub use kinodyn_macros::derive_robot;
#[cfg(feature = "std")]
pub use kinodyn_model as model;
#[cfg(feature = "std")]
pub use kinodyn_model::{JointOrder, Model};
#[cfg(feature = "std")]
pub use nalgebra;
pub use real::Real;
#[cfg(feature = "std")]
pub use reference::Reference;
#[cfg(any(feature = "std", test))]
pub use rng::Rng;
#[cfg(feature = "std")]
pub use robot::{Dynamics, Kinematics, Robot};
