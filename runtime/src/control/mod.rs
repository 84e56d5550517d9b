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
//! The types and their constructors need neither `std` nor an allocator;
//! [`reference`](mod@reference) (nalgebra) needs the `std` feature.

#[cfg(feature = "std")]
pub mod reference;

/// The desired augmented task: end-effector pose, constraint values and
/// their derivatives. Fields a law does not use are ignored (the rotation
/// for position tasks, accelerations for first-order laws).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Target<const R: usize> {
    /// Desired end-effector position (root frame).
    pub position: [f64; 3],
    /// Desired end-effector rotation (root ← ee), row-major.
    pub rotation: [[f64; 3]; 3],
    /// Desired constraint values `x_c,d`, in declaration order.
    pub constraints: [f64; R],
    /// Desired end-effector velocity `[ṗ; ω]`.
    pub velocity: [f64; 6],
    /// Desired constraint rates.
    pub constraint_velocity: [f64; R],
    /// Desired end-effector acceleration `[p̈; ω̇]`.
    pub acceleration: [f64; 6],
    /// Desired constraint accelerations.
    pub constraint_acceleration: [f64; R],
}

impl<const R: usize> Target<R> {
    /// A motionless target at a pose with constraint values.
    pub fn at(position: [f64; 3], rotation: [[f64; 3]; 3], constraints: [f64; R]) -> Target<R> {
        Target {
            position,
            rotation,
            constraints,
            velocity: [0.0; 6],
            constraint_velocity: [0.0; R],
            acceleration: [0.0; 6],
            constraint_acceleration: [0.0; R],
        }
    }
}

/// Gains of the task-space laws. Per-row gains: the six task rows (only the
/// first three for position tasks) and one per constraint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains<const R: usize> {
    /// Proportional gains of the task rows (`K` of CLIK, `K_P` of second-order laws).
    pub kp: [f64; 6],
    /// Derivative gains of the task rows (`K_D`; second-order laws).
    pub kd: [f64; 6],
    /// Proportional gains of the constraints.
    pub kp_constraints: [f64; R],
    /// Derivative gains of the constraints.
    pub kd_constraints: [f64; R],
    /// Null-space damping `k_n` (second-order and torque laws).
    pub null_space: f64,
    /// Largest damping `λ_max` of the damped least-squares inverse of the
    /// (primary) task Jacobian.
    pub damping: f64,
    /// Manipulability `w₀` below which that damping rises (`0` disables it).
    pub threshold: f64,
    /// Largest damping of the constraint levels of prioritised laws.
    pub constraint_damping: f64,
    /// Norm of a projected constraint row below which its damping rises.
    pub constraint_threshold: f64,
}

impl<const R: usize> Gains<R> {
    /// The same proportional gain `kp` and derivative gain `kd` on every row.
    pub fn uniform(kp: f64, kd: f64) -> Gains<R> {
        Gains {
            kp: [kp; 6],
            kd: [kd; 6],
            kp_constraints: [kp; R],
            kd_constraints: [kd; R],
            null_space: 0.0,
            damping: 0.0,
            threshold: 0.0,
            constraint_damping: 0.0,
            constraint_threshold: 0.0,
        }
    }

    /// With damped least squares: `λ_max` and the threshold `w₀`.
    pub fn damped(mut self, damping: f64, threshold: f64) -> Gains<R> {
        self.damping = damping;
        self.threshold = threshold;
        self
    }

    /// With damped constraint levels: `λ_max` and the threshold on the
    /// projected row norm.
    pub fn damped_constraints(mut self, damping: f64, threshold: f64) -> Gains<R> {
        self.constraint_damping = damping;
        self.constraint_threshold = threshold;
        self
    }

    /// With null-space damping `k_n`.
    pub fn null_space(mut self, k: f64) -> Gains<R> {
        self.null_space = k;
        self
    }
}

/// Joint-space reference for computed torque.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointTarget<const N: usize> {
    /// Desired positions.
    pub q: [f64; N],
    /// Desired velocities.
    pub qd: [f64; N],
    /// Desired accelerations.
    pub qdd: [f64; N],
}

/// Joint-space gains for computed torque (per joint).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointGains<const N: usize> {
    /// Position gains `K_p`.
    pub kp: [f64; N],
    /// Velocity gains `K_v`.
    pub kd: [f64; N],
}

/// How well-posed the last command was.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Conditioning {
    /// `√det(J Jᵀ)` of the (primary) Jacobian: zero at a singularity.
    pub manipulability: f64,
    /// The damping `λ²` applied (0 away from singularities).
    pub damping: f64,
    /// `min/max` pivot of the `L D Lᵀ` factorisation of `J Jᵀ`: towards 0 as
    /// the Jacobian loses rank.
    pub pivot_ratio: f64,
    /// For prioritised laws, the smallest norm of a constraint row projected
    /// into the null space of the levels above: near zero the constraint
    /// became ill-posed (it conflicts with the task). `inf` without
    /// constraints, `0` for laws that do not prioritise.
    pub constraint_conditioning: f64,
}

/// A command (joint velocities, accelerations or torques) with its conditioning.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command<const N: usize> {
    /// The command.
    pub value: [f64; N],
    /// The conditioning report.
    pub conditioning: Conditioning,
}
