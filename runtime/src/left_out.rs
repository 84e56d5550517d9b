//! What makes calling a function the robot was generated without a compile
//! error that names the option.
//!
//! For every function of the registry that the `functions = [...]` option
//! (`Builder::functions`, `kinodyn gen --functions`) leaves out, a generated
//! robot has a hidden placeholder of the same name and signature whose first
//! argument must implement [`LeftOut`]. No type does (the trait is sealed),
//! so a call never compiles, and the compiler's message is the one written
//! on the trait instead of "no function or associated item named …":
//!
//! ```text
//! error[E0277]: this function was not generated for the robot: the `functions = [...]` option left it out
//!   --> src/main.rs:11:45
//!    |
//! 11 |     let h: [[f64; 6]; 6] = Ur5::mass_matrix(&q);
//!    |                            ---------------- ^^ not generated: add it to `functions = [...]`
//!    |
//!    = note: name the function or its group (`kinematics`, `dynamics`, `energy`, `derivatives`) in …
//! ```
//!
//! (The `kinodyn-tests` UI test `ui/left-out-function.rs` pins the whole
//! message.)

/// The bound of the placeholders of left-out functions: implemented by no
/// type, so that calling one is a compile error naming the `functions`
/// option.
#[diagnostic::on_unimplemented(
    message = "this function was not generated for the robot: the `functions = [...]` option left it out",
    label = "not generated: add it to `functions = [...]`",
    note = "name the function or its group (`kinematics`, `dynamics`, `energy`, `derivatives`) in `functions = [...]` of `#[derive_robot]` (`Builder::functions` in a build script, `--functions` of `kinodyn gen`); without the option every function but the group `derivatives` is generated"
)]
pub trait LeftOut: sealed::Sealed {
    /// Never called: no type implements the trait.
    fn unreachable(self) -> !;
}

mod sealed {
    /// Keeps [`LeftOut`](super::LeftOut) unimplementable outside this module.
    pub trait Sealed {}
}
