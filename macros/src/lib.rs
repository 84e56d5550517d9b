//! `#[derive_robot]`: the attribute that turns a URDF into a robot type.
//!
//! Users depend on the `kinodyn` crate, which re-exports it as
//! `kinodyn::derive_robot`; see [`derive_robot`] for the options.
//!
//! The crate is a shell: the work is in plain modules that tests call
//! without a compiler, one stage each — `attr` parses the attribute into
//! typed values that keep their spans (keywords in `symbol`), `valid`
//! checks what they mean and the item, `urdf` finds and loads the file,
//! `expand` checks the options against the URDF with
//! `kinodyn_codegen::options` (the one check the `Builder` also runs; each
//! defect's `Where` tag names the token its error goes on) and calls
//! `kinodyn_codegen::robot::generate`; every error goes to a `ctxt` and all
//! of them are reported together. The modules form no cycle: `symbol` and
//! `ctxt` depend on none, `attr` on those two, `valid` on `attr`, `urdf` on
//! `ctxt`, `expand` on all of them.

mod attr;
mod ctxt;
mod expand;
mod symbol;
mod urdf;
mod valid;

#[cfg(test)]
mod tests;

/// Generates a robot's kinematics and dynamics from its URDF, at compile
/// time, as associated functions and trait impls of a unit struct.
///
/// ```ignore
/// // src/lib.rs; the URDF is `urdf/panda.urdf` beside `src/`
/// #[kinodyn::derive_robot("../urdf/panda.urdf", ee = "panda_hand_tcp")]
/// pub struct Panda;
///
/// let q = [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8];
/// let h: [[f64; 7]; 7] = Panda::mass_matrix(&q);
/// let (p, r) = Panda::fk(&q);
/// ```
///
/// (The same example, compiled and run as a doctest, opens the documentation
/// of the `kinodyn` crate and the README.)
///
/// # Arguments
///
/// ```text
/// #[derive_robot("path/to/robot.urdf", ee = "link", gravity = [x, y, z], functions = [name, …],
///                scalar = f32, base = floating, joint_order = pinocchio, task = pose,
///                constraint(name = <expr>), …,
///                control = [law, …])]
/// ```
///
/// - **the URDF path** (first, a string literal, required). A relative path
///   is resolved like `include_str!`: against the directory of the source
///   file that contains the attribute. Only when the compiler knows no
///   source file on disk for the attribute is it resolved against
///   `CARGO_MANIFEST_DIR` instead. The file is read once and the text
///   validated is embedded as a literal; an unused
///   `include_bytes!("<absolute path>")` makes cargo rebuild the crate when
///   the URDF changes.
/// - **`ee = "link"`** (required): the end-effector link, the frame of `fk`,
///   `jacobian`, `fk_jacobian` and `jdot_qd`. Any link, also one behind fixed
///   joints (`"tool0"`, `"panda_hand_tcp"`).
/// - **`gravity = [x, y, z]`**: gravity in the root frame, m/s² (default
///   `[0, 0, -9.81]`). Integer and negative literals are fine.
/// - **`functions = [..]`**: which functions to emit (default: all but the
///   derivatives and the regressors; fewer compile faster). Names: `fk`,
///   `jacobian`, `fk_jacobian`, `jdot_qd`, `mass_matrix`, `coriolis`,
///   `gravity`, `inverse_dynamics`, `nonlinear_effects`, `forward_dynamics`,
///   `kinetic_energy`, `potential_energy`, `gravity_derivatives`,
///   `inverse_dynamics_derivatives`, `inverse_mass_matrix`,
///   `forward_dynamics_derivatives`, `regressor`, `base_regressor`,
///   `adaptive_regressor`, `center_of_mass`, `centroidal_map`, and the
///   groups `kinematics` (`fk` to `jdot_qd`), `dynamics` (`mass_matrix` to
///   `forward_dynamics`), `energy` (`kinetic_energy`, `potential_energy`),
///   `derivatives` (`∂g/∂q`, `(∂τ/∂q, ∂τ/∂q̇)`, `H⁻¹`,
///   `(∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ)`), `identification` (the three regressors)
///   and `centroidal` (`center_of_mass`, `centroidal_map`); derivatives and
///   identification are not in the default, since they are the largest
///   functions, nor is `centroidal` on a fixed base (it is on a floating or
///   planar one: a URDF whose root joint is `floating` or `planar` gets
///   `q` and `v` of `NQ` and `NV` entries, the base's first).
/// - **`scalar = f32`** or **`scalar = f64`** (default): the number type of
///   every generated function's arguments, constants, arithmetic and
///   results. With `f32` the constants are rounded once, `sin`/`cos` come
///   from `kinodyn::math::sin_cos_f32` (bit-reproducible across targets and
///   flags; `sin_cos_f32_4` takes four angles in SSE2 lanes, same bits) and the robot implements `kinodyn::Robot` through `f64 → f32 →
///   f64` conversions (so `kinodyn::check` measures its error against the
///   `f64` reference), not the nalgebra traits; the control laws take
///   `Target<R, f32>` and friends. **`scalar = generic`**: every function
///   generic over `T: kinodyn::Real` (`f64`, `f32`, `kinodyn::batch::Lanes`,
///   or your own number type such as a dual number); the trait impls use
///   `T = f64`, bit for bit the `f64` code.
/// - **`batch = L`** (1 to 16): every function also as `<function>_batch`,
///   `L` configurations per call, one per SIMD lane (`kinodyn::batch`):
///   `q: &[[f64; L]; N]` is `q[joint][lane]`, results get a trailing lane
///   index; lane `k` is bit-identical to the scalar function. No laws.
/// - **`emission = looped`**, **`emission = unrolled`** or **`emission =
///   auto`** (the default): straight-line code, or the functions with a
///   looped form (every function but the kinematics and the energies:
///   `mass_matrix`, `coriolis`, `gravity`, `inverse_dynamics`,
///   `nonlinear_effects`, `forward_dynamics`, the four derivatives, the
///   three regressors and `centroidal_map`; fixed base, `f64`) as loops
///   over the bodies; `auto` loops the
///   quadratic ones above 32 DoF and any where unrolled it would be refused
///   (`kinodyn_codegen::robot::Emission`).
/// - **`base = floating`**, **`base = planar`** or **`base = fixed`**
///   (default: the URDF's own base): the root link becomes a floating or
///   planar base body (Pinocchio's `root_joint`, what
///   `kinodyn_codegen::Builder::base` does); refused on a URDF whose root
///   joint is already floating or planar. `q = [x, y, z, qx, qy, qz, qw,
///   joints…]` with `v` in the base frame (`[vx, vy, vz, wx, wy, wz,
///   joints…]`), planar `q = [x, y, θ, joints…]`, sized by the constants
///   `NQ`, `NV`, with `BASE`, `CONFIGURATION_NAMES` and `VELOCITY_NAMES`
///   (docs/conventions.md, Bases). A moving base serves the `kinematics`,
///   `dynamics`, `energy` and `centroidal` groups (the default adds
///   `centroidal`), no derivatives, regressors or laws, and no trait impls.
/// - **`joint_order = pinocchio`**, **`joint_order = ["j1", "j2", …]`** or
///   **`joint_order = document`** (default): the order of the DoFs, of
///   every vector and matrix index and of `JOINT_NAMES`. `document` is
///   depth-first from the root link with the children of a link in the
///   order of their `<joint>` elements; `pinocchio` is Pinocchio's order
///   (depth-first, the children of a link sorted by joint name); a list
///   names every DoF (moving joint that is not a `<mimic>`) exactly once, in
///   any order (`kinodyn_model::order`). `q[i]` in a constraint counts in
///   this order.
/// - **`task = pose`** or **`task = position`**: the end-effector part of the
///   augmented task, m = 6 or 3 rows (default `pose` when any of the
///   task-space options is given).
/// - **`constraint(name = <expr>)`**, repeatable, in priority order: a
///   scalar constraint function `x_c = f_c(q)` written in the constraint
///   language of `kinodyn_codegen::constraint` (`q[i]`, `joint("name")`,
///   `pos("link").x/.y/.z`, `rot("link")[i][j]`, `distance("link", [x, y,
///   z])`, `joint_limits()`, `manipulability()`, numbers, `+ - * /`, `powi`,
///   `sqrt`, `sin`, `cos`). The name is an identifier, unique in the
///   attribute. With r constraints, r ≤ n − m must hold.
/// - **`control = [law, …]`** or **`control = all`**: the control laws to
///   emit, named as `kinodyn_codegen::control::Law::name`: `clik_transpose`,
///   `clik`, `task_priority`, `clik2`, `computed_torque`, `decoupling`,
///   `slotine_li`, `operational_space`. Order and repeats do not matter.
///
/// Any of `task`, `constraint` and `control` adds the task functions `task`,
/// `task_jacobian` and `task_jdot_qd` of `x = [x_e; x_c]`; constraints
/// without `control` and `control` without constraints (r = 0) are fine.
///
/// # What it emits
///
/// The struct unchanged, then:
///
/// - `impl Name`: constants `DOF`, `JOINT_NAMES`, `LOWER_LIMITS`,
///   `UPPER_LIMITS`, `END_EFFECTOR`, `GRAVITY`, `URDF`, `URDF_PATH`, and one
///   plain-array function per generated function, e.g.
///   `Name::mass_matrix(&[f64; N]) -> [[f64; N]; N]`, and one per law, e.g.
///   `Name::clik(&q, &kinodyn::control::Target<R>, &kinodyn::control::Gains<R>)
///   -> kinodyn::control::Command<N>` (R: the number of constraints);
/// - `impl kinodyn::Robot<N> for Name` (what the check harness uses), and
///   `kinodyn::Kinematics<N>` / `kinodyn::Dynamics<N>` (nalgebra types) when
///   all of the group's functions were generated.
///
/// This is exactly what `kinodyn_codegen::Builder` writes from a build
/// script for the same options. The generated code names the runtime as
/// `::kinodyn`, so the crate must depend on it under that name.
///
/// # Errors
///
/// Every defect of the attribute is reported in the same compile, each on
/// the span of what caused it: a URDF that is not found (with the path it
/// resolved to) or does not load (the model's message, naming file, line
/// and element), an unknown end-effector link (with the closest names), an
/// unknown, duplicate or missing option, a bad value, an unknown link or
/// joint in a constraint (on its string literal, with the closest names), a
/// constraint expression outside the language (on the offending part), an
/// unknown law or task, a repeated constraint name, a joint order that
/// names an unknown, fixed or mimic joint or repeats one (on its literal,
/// with the closest names) or leaves a DoF out (on the list), more constraints than
/// the robot has room for (on the first that does not fit), an unknown base
/// (on its value, with the closest name), a base option on a URDF whose root
/// joint is already floating or planar (on `base = …`), functions or laws a
/// moving base does not serve yet (on the `functions` list, on the first
/// task-space option), or an item that is not a unit struct. The struct itself is still emitted, so the rest of the
/// crate does not add errors about a missing type.
#[proc_macro_attribute]
pub fn derive_robot(
    attr: proc_macro::TokenStream,
    item: proc_macro::TokenStream,
) -> proc_macro::TokenStream {
    expand::derive_robot(attr.into(), item.into()).into()
}
