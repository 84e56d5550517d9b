//! Inputs and outputs of the generated control laws, and their numeric
//! counterparts on the reference.
//!
//! A robot generated with `task`, `constraint(...)` and `control = [...]`
//! options gets functions such as
//! `Panda::clik(&q, &Target<R>, &Gains<R>) -> Command<N>` (joint velocities)
//! or `Panda::computed_torque(&q, &qd, &JointTarget<N>, &JointGains<N>) -> [f64; N]`;
//! `R` is the number of declared constraints. See `kinodyn_codegen::control`
//! for the laws and their equations.
//!
//! Every type takes its number type as a last parameter, `f64` by default
//! (`Target<R, f32>` for robots generated with `scalar = f32`).
//! The types and their constructors need neither `std` nor an allocator;
//! [`reference`](mod@reference) (nalgebra) needs the `std` feature.

#[cfg(feature = "std")]
pub mod reference;

/// The desired augmented task: end-effector pose, constraint values and
/// their derivatives. Fields a law does not use are ignored (the rotation
/// for position tasks, accelerations for first-order laws).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Target<const R: usize, T = f64> {
    /// Desired end-effector position (root frame).
    pub position: [T; 3],
    /// Desired end-effector rotation (root ← ee), row-major.
    pub rotation: [[T; 3]; 3],
    /// Desired constraint values `x_c,d`, in declaration order.
    pub constraints: [T; R],
    /// Desired end-effector velocity `[ṗ; ω]`.
    pub velocity: [T; 6],
    /// Desired constraint rates.
    pub constraint_velocity: [T; R],
    /// Desired end-effector acceleration `[p̈; ω̇]`.
    pub acceleration: [T; 6],
    /// Desired constraint accelerations.
    pub constraint_acceleration: [T; R],
}

impl<const R: usize, T: Real> Target<R, T> {
    /// A motionless target at a pose with constraint values.
    pub fn at(position: [T; 3], rotation: [[T; 3]; 3], constraints: [T; R]) -> Target<R, T> {
        Target {
            position,
            rotation,
            constraints,
            velocity: [T::ZERO; 6],
            constraint_velocity: [T::ZERO; R],
            acceleration: [T::ZERO; 6],
            constraint_acceleration: [T::ZERO; R],
        }
    }
}

/// Gains of the task-space laws. Per-row gains: the six task rows (only the
/// first three for position tasks) and one per constraint.
///
/// Damping is on by default ([`Gains::uniform`]) and has no units: each
/// level a law inverts is damped by `λ² = λ_max² · max(0, 1 − (σ̂/σ₀)²)`,
/// where `σ̂` estimates the smallest singular value of the level's Jacobian
/// with its rows divided by the robot's fixed `TASK_SCALES` (the reach for
/// position rows; see [`Conditioning::singular_value`]).
/// Away from singularities (`σ̂ ≥ σ₀`) the laws are exact; with
/// `λ_max ≥ σ₀` a command never exceeds `‖S (ẋ_d + K e)‖ / σ₀` (`S` the row
/// scaling), at a singularity too.
///
/// ```
/// use kinodyn::control::Gains;
/// let g = Gains::<1>::uniform(10.0, 2.0);
/// assert_eq!((g.damping, g.threshold), (kinodyn::control::DAMPING, kinodyn::control::THRESHOLD));
/// let exact = g.undamped(); // the plain pseudoinverse: unbounded at singularities
/// assert_eq!(exact.damping, 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains<const R: usize, T = f64> {
    /// Proportional gains of the task rows (`K` of CLIK, `K_P` of second-order laws).
    pub kp: [T; 6],
    /// Derivative gains of the task rows (`K_D`; second-order laws).
    pub kd: [T; 6],
    /// Proportional gains of the constraints.
    pub kp_constraints: [T; R],
    /// Derivative gains of the constraints.
    pub kd_constraints: [T; R],
    /// Null-space damping `k_n` (second-order and torque laws).
    pub null_space: T,
    /// Largest damping `λ_max` of the first level a law inverts (the
    /// augmented task for `clik`/`clik2`, the end-effector task for the
    /// others). Without units.
    pub damping: T,
    /// `σ₀`: the estimated scaled smallest singular value below which that
    /// damping rises (`0` disables it). Without units.
    pub threshold: T,
    /// `λ_max` of the constraint levels of the prioritised laws.
    pub constraint_damping: T,
    /// `σ₀` of the constraint levels: the projected constraint row's norm
    /// `‖J_c N‖ / s_c` (`s_c` its `TASK_SCALES` entry) below which its
    /// damping rises.
    pub constraint_threshold: T,
}

/// The default `λ_max` of the first level a law inverts (`2 σ₀`: at the
/// singularity itself the gain is at most `1/(2 λ_max)`).
pub const DAMPING: f64 = 0.01;
/// The default `σ₀` of the first level: a random configuration within the
/// limits of the bundled 6- and 7-joint arms has `σ̂ < 0.005` for the
/// end-effector pose in 2.5–8 % of cases (docs/guide.md).
pub const THRESHOLD: f64 = 0.005;
/// The default `λ_max` of the constraint levels of the prioritised laws:
/// larger, because a constraint that conflicts with the task settles where
/// its projected row vanishes (an algorithmic singularity) by construction;
/// the task above is exact whatever this damping.
pub const CONSTRAINT_DAMPING: f64 = 0.05;
/// The default `σ₀` of the constraint levels (of `‖J_c N‖ / s_c`).
pub const CONSTRAINT_THRESHOLD: f64 = 0.05;

impl<const R: usize, T: Real> Gains<R, T> {
    /// The same proportional gain `kp` and derivative gain `kd` on every row,
    /// no null-space damping, and the default damped least squares on every
    /// level ([`DAMPING`], [`THRESHOLD`]; for the constraint levels of
    /// prioritised laws [`CONSTRAINT_DAMPING`], [`CONSTRAINT_THRESHOLD`]).
    pub fn uniform(kp: T, kd: T) -> Gains<R, T> {
        Gains {
            kp: [kp; 6],
            kd: [kd; 6],
            kp_constraints: [kp; R],
            kd_constraints: [kd; R],
            null_space: T::ZERO,
            damping: T::from_f64(DAMPING),
            threshold: T::from_f64(THRESHOLD),
            constraint_damping: T::from_f64(CONSTRAINT_DAMPING),
            constraint_threshold: T::from_f64(CONSTRAINT_THRESHOLD),
        }
    }

    /// With damped least squares on the first level: `λ_max` and `σ₀`.
    pub fn damped(mut self, damping: T, threshold: T) -> Gains<R, T> {
        self.damping = damping;
        self.threshold = threshold;
        self
    }

    /// With damped constraint levels: `λ_max` and `σ₀` of `‖J_c N‖ / s_c`.
    pub fn damped_constraints(mut self, damping: T, threshold: T) -> Gains<R, T> {
        self.constraint_damping = damping;
        self.constraint_threshold = threshold;
        self
    }

    /// Without damping on any level: the exact pseudoinverses, which are
    /// unbounded at singularities.
    pub fn undamped(self) -> Gains<R, T> {
        self.damped(T::ZERO, T::ZERO)
            .damped_constraints(T::ZERO, T::ZERO)
    }

    /// With null-space damping `k_n`.
    pub fn null_space(mut self, k: T) -> Gains<R, T> {
        self.null_space = k;
        self
    }
}

/// Joint-space reference for computed torque.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointTarget<const N: usize, T = f64> {
    /// Desired positions.
    pub q: [T; N],
    /// Desired velocities.
    pub qd: [T; N],
    /// Desired accelerations.
    pub qdd: [T; N],
}

/// Joint-space gains for computed torque (per joint).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointGains<const N: usize, T = f64> {
    /// Position gains `K_p`.
    pub kp: [T; N],
    /// Velocity gains `K_v`.
    pub kd: [T; N],
}

/// The parameter estimate and adaptation gains of the Slotine–Li law
/// (`slotine_li`), `P` the robot's `BASE_PARAMETER_COUNT`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Adaptation<const P: usize, T = f64> {
    /// The estimate `π̂` of the base parameters (start from the robot's
    /// `BASE_PARAMETERS`, what the URDF says).
    pub parameters: [T; P],
    /// The adaptation gains `Γ` (diagonal, per base parameter): `π̂̇ = −Γ Yᵀ s`.
    /// Zero keeps the estimate fixed.
    pub gain: [T; P],
}

/// How well-posed the last command was: the same four numbers from every
/// law, so two laws at the same configuration report the same task measures.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Conditioning<T = f64> {
    /// `√det(J_e J_eᵀ)` of the end-effector task rows (Yoshikawa's
    /// manipulability; in the units of the Jacobian, so it depends on the
    /// robot's size): zero at a singularity.
    pub manipulability: T,
    /// `σ̂`: the smallest singular value of the end-effector task Jacobian
    /// with its position rows divided by the arm's reach (`TASK_SCALES`),
    /// estimated as `1/√tr((S J_e J_eᵀ S)⁻¹)` (between `σ_min/√m` and
    /// `σ_min`, tight near singularities). Without units: a median of
    /// 0.05–0.08 over random configurations of the bundled arms, towards `0`
    /// at a singularity.
    pub singular_value: T,
    /// The largest damping `λ²` any level of the law applied (0 away from
    /// singularities).
    pub damping: T,
    /// How well the constraints are posed beside the task, towards 0 as they
    /// conflict with it or with each other: `σ̂` of the scaled augmented
    /// Jacobian for the laws that invert it as one level (`clik`, `clik2`,
    /// `clik_transpose`), the smallest `‖J_c N‖ / s_c` of the projected
    /// constraint rows for the prioritised laws (`task_priority`,
    /// `decoupling`); `+∞` without constraints and for `operational_space`.
    pub constraint_conditioning: T,
}

/// A command (joint velocities, accelerations or torques) with its conditioning.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command<const N: usize, T = f64> {
    /// The command.
    pub value: [T; N],
    /// The conditioning report.
    pub conditioning: Conditioning<T>,
}

/// The number types of the control structs (`f64` by default).
pub use crate::real::Real;
