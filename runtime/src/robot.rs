//! The traits a generated robot implements.
//!
//! `#[derive_robot]` (or a build script) attaches to a unit struct:
//!
//! * inherent plain-array functions — `Panda::mass_matrix(&[f64; 7]) ->
//!   [[f64; 7]; 7]` — the fastest form, no conversion;
//! * [`Robot`]: what the robot is (DoF, joint names, limits, end effector,
//!   gravity, the [`Model`] it came from) and a by-name evaluator the check
//!   harness uses;
//! * [`Kinematics`] and [`Dynamics`]: the same functions with nalgebra types,
//!   implemented when all of a group's functions were generated.
//!
//! `N` is the number of degrees of freedom: of velocity coordinates `nv`,
//! the base's included on a floating or planar base; `NQ` (`N` unless said)
//! the number of configuration coordinates `nq` (floating: `7 + n`).

use nalgebra::{Isometry3, SMatrix, SVector, Vector6};

use crate::Model;

/// A generated function as [`Robot::evaluate`] takes it: its name and the
/// names of its arguments (`q`, `qd`, `qdd`, `tau`, or a control law's
/// `target` and `gains`), in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Signature {
    /// The function's name.
    pub name: &'static str,
    /// Its arguments' names, in order.
    pub args: &'static [&'static str],
}

/// A generated robot: its description and a by-name evaluator.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a kinodyn robot with this number of degrees of freedom",
    note = "`#[derive_robot]`, `kinodyn_codegen::Builder` and `kinodyn gen` implement `kinodyn::Robot<N>` for the robot type, `N` its DoF (`Name::DOF`), and `kinodyn::Robot<NV, NQ>` on a floating or planar base (`Name::NV`, `Name::NQ`); not with `Builder::no_std()`"
)]
pub trait Robot<const N: usize, const NQ: usize = N> {
    /// Names of the velocity coordinates, in the order of every vector and
    /// matrix index: the joint names on a fixed base, the base's
    /// coordinates first on a moving one (`root_joint.vx`, …).
    const JOINT_NAMES: [&'static str; N];
    /// Lower limits of the configuration `q` (`-inf` for joints without
    /// limits and the base's coordinates).
    const LOWER_LIMITS: [f64; NQ];
    /// Upper limits of the configuration `q` (`inf` for joints without
    /// limits and the base's coordinates).
    const UPPER_LIMITS: [f64; NQ];
    /// The end-effector link the kinematic functions refer to.
    const END_EFFECTOR: &'static str;
    /// Gravity in the root frame, baked into the dynamics.
    const GRAVITY: [f64; 3];
    /// The generated functions: names and argument names, in emission order.
    const FUNCTIONS: &'static [Signature];

    /// The model the code was generated from (with the generation's
    /// gravity), for the reference and the check harness.
    fn model() -> Model;

    /// Evaluates the generated function `name` on `args` (in the function's
    /// argument order: `q` of `NQ` entries, then `qd`, `qdd` or `tau` of `N`
    /// as it takes them); returns its outputs, each flattened row-major, or
    /// `None` when no such function was generated or an argument has the
    /// wrong length.
    fn evaluate(name: &str, args: &[&[f64]]) -> Option<Vec<Vec<f64>>>;
}

/// The end-effector kinematics with nalgebra types.
#[diagnostic::on_unimplemented(
    message = "`{Self}` does not implement `kinodyn::Kinematics`: not all of its kinematics functions were generated",
    note = "a generated robot implements `Kinematics<N>` (`N` its DoF) when `fk`, `jacobian`, `fk_jacobian` and `jdot_qd` are all generated, in `f64`: add them or the group `kinematics` to `functions = [...]` (`Builder::functions`, `kinodyn gen --functions`); not with `scalar = f32` or `Builder::no_std()`"
)]
pub trait Kinematics<const N: usize>: Robot<N> {
    /// Pose of the end effector in the root frame (root ← ee).
    fn fk(q: &SVector<f64, N>) -> Isometry3<f64>;
    /// Geometric Jacobian: rows linear then angular velocity, root coordinates.
    fn jacobian(q: &SVector<f64, N>) -> SMatrix<f64, 6, N>;
    /// Pose and Jacobian together (sharing the forward kinematics).
    fn fk_jacobian(q: &SVector<f64, N>) -> (Isometry3<f64>, SMatrix<f64, 6, N>);
    /// `J̇ q̇`: classical acceleration `[p̈; ω̇]` of the end effector at `q̈ = 0`.
    fn jdot_qd(q: &SVector<f64, N>, qd: &SVector<f64, N>) -> Vector6<f64>;
}

/// The joint-space dynamics with nalgebra types.
#[diagnostic::on_unimplemented(
    message = "`{Self}` does not implement `kinodyn::Dynamics`: not all of its dynamics functions were generated",
    note = "a generated robot implements `Dynamics<N>` (`N` its DoF) when `mass_matrix`, `coriolis`, `gravity`, `inverse_dynamics`, `nonlinear_effects` and `forward_dynamics` are all generated, in `f64`: add them or the group `dynamics` to `functions = [...]` (`Builder::functions`, `kinodyn gen --functions`); not with `scalar = f32` or `Builder::no_std()`"
)]
pub trait Dynamics<const N: usize>: Robot<N> {
    /// Mass matrix `H(q)`.
    fn mass_matrix(q: &SVector<f64, N>) -> SMatrix<f64, N, N>;
    /// Christoffel-consistent Coriolis matrix `C(q, q̇)`.
    fn coriolis(q: &SVector<f64, N>, qd: &SVector<f64, N>) -> SMatrix<f64, N, N>;
    /// Gravity torques `g(q)`.
    fn gravity(q: &SVector<f64, N>) -> SVector<f64, N>;
    /// Inverse dynamics `τ = H q̈ + C q̇ + g`.
    fn inverse_dynamics(
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> SVector<f64, N>;
    /// `C q̇ + g`.
    fn nonlinear_effects(q: &SVector<f64, N>, qd: &SVector<f64, N>) -> SVector<f64, N>;
    /// Forward dynamics `q̈ = H⁻¹ (τ − C q̇ − g)`.
    fn forward_dynamics(
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
    ) -> SVector<f64, N>;
}

/// Conversions between the generated plain arrays and nalgebra types, used
/// by generated trait impls.
pub mod convert {
    use nalgebra::{Isometry3, Matrix3, Rotation3, SMatrix, SVector, Translation3, UnitQuaternion};

    /// A pose from a position and a row-major rotation matrix.
    #[inline]
    pub fn pose(p: [f64; 3], r: [[f64; 3]; 3]) -> Isometry3<f64> {
        let m = Matrix3::from_fn(|i, j| r[i][j]);
        Isometry3::from_parts(
            Translation3::new(p[0], p[1], p[2]),
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m)),
        )
    }

    /// A matrix from row-major rows.
    #[inline]
    pub fn matrix<const R: usize, const C: usize>(m: [[f64; C]; R]) -> SMatrix<f64, R, C> {
        SMatrix::from_fn(|i, j| m[i][j])
    }

    /// A vector from an array.
    #[inline]
    pub fn vector<const N: usize>(v: [f64; N]) -> SVector<f64, N> {
        SVector::from(v)
    }

    /// An array from a vector.
    #[inline]
    pub fn array<const N: usize>(v: &SVector<f64, N>) -> [f64; N] {
        v.data.0[0]
    }

    /// Row-major flattening of a matrix given as rows (of `f64` or `f32`),
    /// in `f64`.
    pub fn flatten<T: Copy + Into<f64>, const R: usize, const C: usize>(
        m: &[[T; C]; R],
    ) -> Vec<f64> {
        m.iter().flatten().map(|&x| x.into()).collect()
    }

    /// An `f32` array in `f64`.
    pub fn widen<const N: usize>(v: &[f32; N]) -> Vec<f64> {
        v.iter().map(|&x| f64::from(x)).collect()
    }

    /// An `f64` array rounded to `f32` (the arguments of `f32` code).
    pub fn narrow<const N: usize>(v: &[f64; N]) -> [f32; N] {
        v.map(|x| x as f32)
    }
}
