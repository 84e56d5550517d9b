//! Robot kinematics and dynamics generated from a URDF at compile time, as
//! unrolled, straight-line Rust on plain arrays; this crate is what the
//! generated code depends on.
// The example needs the macro (`std`): without it, no doctest to fail.
#![cfg_attr(
    feature = "std",
    doc = r#"
```
// src/main.rs; the URDF is robots/panda.urdf beside src/ (the path is
// relative to this file, like include_str!)
#[kinodyn::derive_robot("../robots/panda.urdf", ee = "panda_hand_tcp")]
pub struct Panda;

fn main() {
    let q = [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8];
    let h: [[f64; 7]; 7] = Panda::mass_matrix(&q);
    let (p, r) = Panda::fk(&q);
    println!("H[0][0] = {}, p = {p:?}, R = {r:?}", h[0][0]);
}
```
"#
)]
//!
//! [`derive_robot`] lists every option (functions, gravity, `f32`, batches,
//! a task with constraint functions, control laws); `kinodyn_codegen::Builder`
//! emits the same code from a build script, and the `kinodyn` command
//! (crate `kinodyn-cli`) as a standalone file. Besides the plain-array
//! functions, a generated robot implements [`Robot`] (and [`Kinematics`],
//! [`Dynamics`] with nalgebra types), which [`check()`] compares against the
//! independent numeric [`Reference`] built from the same URDF.
//!
//! # Features
//!
//! * `std` (default): everything — the [`Robot`], [`Kinematics`] and
//!   [`Dynamics`] traits, the numeric [`Reference`], the [`check`](mod@check) harness,
//!   [`JointMap`] (another tool's joint order ↔ the robot's),
//!   [`sim`], [`synthetic`] robots, [`trajectory`], [`Rng`],
//!   [`control::reference`], the [`derive_robot`] macro and the re-exports
//!   of [`nalgebra`] and the [`model`] (`kinodyn-model`).
//! * `parallel` (default, needs `std`): [`batch::par_run`] and
//!   [`batch::par_map`], batch functions over every core through `rayon`.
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
//!   [`pack`](batch::pack), [`unpack`](batch::unpack), [`run`](batch::run)
//!   (a batch function over slices of samples, no allocation);
//! * [`control`]: [`Target`](control::Target), [`Gains`](control::Gains),
//!   [`JointTarget`](control::JointTarget),
//!   [`JointGains`](control::JointGains), [`Command`](control::Command),
//!   [`Conditioning`](control::Conditioning) and their constructors;
//! * [`left_out`]: the bound that makes calling a function the `functions`
//!   option left out a compile error naming the option;
//! * [`configuration`](mod@configuration): [`integrate`](configuration::integrate),
//!   [`difference`](configuration::difference) and
//!   [`normalize`](configuration::normalize) of floating- and planar-base
//!   configurations, and the [`BaseKind`](configuration::BaseKind) they take
//!   (the model crate's with `std`, the same enum defined there without).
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
pub mod configuration;
pub mod control;
pub mod left_out;
pub mod looped;
pub mod math;
pub mod real;

#[cfg(feature = "std")]
pub mod check;
#[cfg(feature = "std")]
pub mod identification;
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
pub use check::{Report, Samples, Tolerance, check, check_nq};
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

/// The README's examples as doctests (`README.md` here is a link to the
/// repository's, so the packaged crate carries it). The build script's
/// `src/lib.rs` block is `ignore`d: its `env!("OUT_DIR")` needs a build
/// script, which this crate does not have (`generated-example` compiles the
/// same lines).
#[cfg(all(doctest, feature = "std"))]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;

#[cfg(test)]
mod tests {
    /// The first block fenced as Rust (` ``` ` or ` ```rust `) of a Markdown
    /// text, `//! ` prefixes removed.
    fn first_rust_block(text: &str) -> String {
        let mut lines = text.lines().map(|l| {
            l.strip_prefix("//!")
                .map_or(l, |l| l.strip_prefix(' ').unwrap_or(l))
                .trim_end()
        });
        while let Some(line) = lines.next() {
            let Some(info) = line.strip_prefix("```") else {
                continue;
            };
            let body: Vec<&str> = lines.by_ref().take_while(|l| *l != "```").collect();
            if info.is_empty() || info == "rust" {
                return body.join("\n");
            }
        }
        panic!("no Rust block")
    }

    #[test]
    fn the_front_page_starts_with_the_readme_example() {
        let front = first_rust_block(include_str!("lib.rs"));
        let readme = include_str!("../README.md");
        let routes = readme
            .split("## Three ways")
            .nth(1)
            .expect("the README's routes");
        let readme = first_rust_block(routes);
        assert!(front.contains("derive_robot"), "{front}");
        assert_eq!(front, readme);
    }
}
