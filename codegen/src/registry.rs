//! The one list of what can be generated.
//!
//! Each entry of the `registry!` table below names a function, its option group, its typed
//! signature (arguments and output shapes), its doc line and the algorithm
//! that builds its outputs on the graph. Everything else is derived from
//! this table: [`Kind`] and its names, the option groups of the macro and
//! `kinodyn gen --functions`, the generated signatures and docs, the
//! `Robot::evaluate` arms and `kinodyn::Robot::FUNCTIONS` that the check
//! harness reads, and the `kinodyn::Kinematics` / `kinodyn::Dynamics` impls.
//! Adding a function is one entry here and its algorithm (plus, as the
//! independent check requires, its reference in the runtime crate).
//!
//! The control laws have a table of the same form in [`crate::control`]
//! (`laws!`: name, doc, typed arguments, what it returns, build), since
//! they are built from the task and the constraints rather than the
//! model alone.

use kinodyn_model::Model;

use crate::canonical::{Canonical, FramePlacement};
use crate::dynamics;
use crate::expr::{Graph, Id, Var};
use crate::kinematics::{self, JointValues};
use crate::vec3::{M3, V3};

/// A group of functions: an option name that selects all of them, and the
/// runtime trait implemented when all of them are generated.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Group {
    /// Pose, Jacobian and drift of the end effector (`kinodyn::Kinematics`).
    Kinematics,
    /// Joint-space dynamics (`kinodyn::Dynamics`).
    Dynamics,
    /// Kinetic and potential energy (no trait).
    Energy,
}

impl Group {
    /// Every group.
    pub const ALL: [Group; 3] = [Group::Kinematics, Group::Dynamics, Group::Energy];

    /// The option name (`functions = [kinematics]`).
    pub fn name(self) -> &'static str {
        match self {
            Group::Kinematics => "kinematics",
            Group::Dynamics => "dynamics",
            Group::Energy => "energy",
        }
    }

    /// The runtime trait the group's functions implement together, if any.
    pub fn runtime_trait(self) -> Option<&'static str> {
        match self {
            Group::Kinematics => Some("Kinematics"),
            Group::Dynamics => Some("Dynamics"),
            Group::Energy => None,
        }
    }

    /// The group called `name`.
    pub fn from_name(name: &str) -> Option<Group> {
        Group::ALL.into_iter().find(|g| g.name() == name)
    }

    /// Its functions, in emission order.
    pub fn kinds(self) -> Vec<Kind> {
        Kind::ALL
            .into_iter()
            .filter(|k| k.entry().group == self)
            .collect()
    }
}

/// An argument of a registered function: a joint-space array.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Param {
    /// Joint positions `q`.
    Q,
    /// Joint velocities `qd`.
    Qd,
    /// Joint accelerations `qdd`.
    Qdd,
    /// Joint torques `tau`.
    Tau,
}

impl Param {
    /// The parameter's name in generated code and in `Robot::FUNCTIONS`.
    pub fn name(self) -> &'static str {
        match self {
            Param::Q => "q",
            Param::Qd => "qd",
            Param::Qdd => "qdd",
            Param::Tau => "tau",
        }
    }
}

/// One size of an output: a fixed number or the robot's DoF.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Dim {
    /// This many.
    Fixed(usize),
    /// `N`, the degrees of freedom.
    Dof,
}

impl Dim {
    /// The size for `n` DoF.
    pub fn of(self, n: usize) -> usize {
        match self {
            Dim::Fixed(k) => k,
            Dim::Dof => n,
        }
    }
}

/// The shape of an output, in sizes that may be the DoF.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Dims {
    /// One `f64`.
    Scalar,
    /// `[f64; len]`.
    Vector(Dim),
    /// `[[f64; cols]; rows]`, row-major.
    Matrix(Dim, Dim),
}

/// How an entry's operation count grows with the DoF `n`: the generator
/// refuses the quadratic (and cubic) ones above
/// [`crate::robot::MAX_DOF_QUADRATIC`], before building them.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Size {
    /// About linear in `n` (recursions over the bodies).
    Linear,
    /// Quadratic or worse (an `n × n` matrix, a factorisation).
    Quadratic,
}

/// What the algorithms of an entry work on: the model, the shared graph
/// and the symbolic inputs, built once for all entries of a robot.
pub struct Context<'a> {
    /// The graph every function is built on.
    pub graph: &'a mut Graph,
    /// The model (for its gravity and frames).
    pub model: &'a Model,
    /// The model in canonical body frames.
    pub canon: &'a Canonical,
    /// Where the end-effector frame sits.
    pub placement: &'a FramePlacement,
    /// The bodies on the end effector's path to the root.
    pub on_path: &'a [bool],
    /// Joint values at `(q, q̇, q̈)`.
    pub full: &'a JointValues,
    /// Joint values at `(q, q̇, 0)`.
    pub velocity: &'a JointValues,
    /// Joint values at `(q, 0, 0)`.
    pub position: &'a JointValues,
}

impl Context<'_> {
    /// The end-effector pose `(R, p)`.
    fn pose(&mut self) -> (M3, V3) {
        let poses = kinematics::body_poses(self.graph, self.canon, self.full, self.on_path);
        kinematics::frame_pose(self.graph, self.placement, &poses)
    }

    /// The end-effector Jacobian, row-major.
    fn jacobian(&mut self) -> Vec<Id> {
        let poses = kinematics::body_poses(self.graph, self.canon, self.full, self.on_path);
        let (_, p) = kinematics::frame_pose(self.graph, self.placement, &poses);
        let columns = kinematics::jacobian(self.graph, self.canon, &poses, p, self.placement.body);
        (0..6)
            .flat_map(|row| columns.iter().map(move |c| c[row]))
            .collect()
    }

    /// The input variables `τ`.
    fn tau(&mut self) -> Vec<Id> {
        (0..self.canon.dof)
            .map(|i| self.graph.var(Var::Input(i as u16)))
            .collect()
    }
}

/// Everything the registry knows of one function.
#[derive(Clone, Copy, Debug)]
pub struct Entry {
    /// The function's name in generated code, options and reports.
    pub name: &'static str,
    /// Its option group.
    pub group: Group,
    /// Its arguments, in order.
    pub params: &'static [Param],
    /// Its outputs (a tuple when more than one): names and shapes.
    pub outputs: &'static [(&'static str, Dims)],
    /// How its cost grows with the DoF.
    pub size: Size,
    /// Its doc line; `{ee}` stands for the end-effector link, `{n}` for the DoF.
    pub doc: &'static str,
    /// Builds its outputs, each row-major.
    pub build: fn(&mut Context) -> Vec<Vec<Id>>,
}

impl Entry {
    /// The doc line for this robot.
    pub fn doc_for(&self, ee: &str, n: usize) -> String {
        self.doc.replace("{ee}", ee).replace("{n}", &n.to_string())
    }
}

/// Declares [`Kind`] and its [`Entry`] table from one list.
macro_rules! registry {
    ($( $(#[$meta:meta])* $kind:ident => $entry:expr, )*) => {
        /// The kinds of generated function, in emission order (one per
        /// registry entry).
        #[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Kind {
            $( $(#[$meta])* $kind, )*
        }

        impl Kind {
            /// Every kind, in emission order.
            pub const ALL: [Kind; [$(Kind::$kind),*].len()] = [$(Kind::$kind),*];

            /// The registry entry of this kind.
            pub fn entry(self) -> &'static Entry {
                match self {
                    $( Kind::$kind => { const E: Entry = $entry; &E } )*
                }
            }
        }
    };
}

use Dim::{Dof, Fixed};
use Dims::{Matrix, Scalar, Vector};
use Param::{Q, Qd, Qdd, Tau};

registry! {
    /// End-effector pose `(p, R)`.
    Fk => Entry {
        name: "fk",
        size: Size::Linear,
        group: Group::Kinematics,
        params: &[Q],
        outputs: &[("position", Vector(Fixed(3))), ("rotation", Matrix(Fixed(3), Fixed(3)))],
        doc: "Pose of `{ee}` in the root frame: position and rotation (root ← ee).",
        build: |cx| {
            let (r, p) = cx.pose();
            vec![p.to_vec(), r.concat()]
        },
    },
    /// End-effector Jacobian.
    Jacobian => Entry {
        name: "jacobian",
        size: Size::Linear,
        group: Group::Kinematics,
        params: &[Q],
        outputs: &[("jacobian", Matrix(Fixed(6), Dof))],
        doc: "Geometric Jacobian of `{ee}` (6 x {n}): rows linear then angular velocity, root coordinates.",
        build: |cx| vec![cx.jacobian()],
    },
    /// Pose and Jacobian together.
    FkJacobian => Entry {
        name: "fk_jacobian",
        size: Size::Linear,
        group: Group::Kinematics,
        params: &[Q],
        outputs: &[
            ("position", Vector(Fixed(3))),
            ("rotation", Matrix(Fixed(3), Fixed(3))),
            ("jacobian", Matrix(Fixed(6), Dof)),
        ],
        doc: "Pose and geometric Jacobian of `{ee}` together, sharing the forward kinematics.",
        build: |cx| {
            let (r, p) = cx.pose();
            vec![p.to_vec(), r.concat(), cx.jacobian()]
        },
    },
    /// `J̇q̇`.
    JdotQd => Entry {
        name: "jdot_qd",
        size: Size::Linear,
        group: Group::Kinematics,
        params: &[Q, Qd],
        outputs: &[("jdot_qd", Vector(Fixed(6)))],
        doc: "Drift `J̇ q̇` of `{ee}`: its classical acceleration `[p̈; ω̇]` at `q̈ = 0`, root coordinates.",
        build: |cx| {
            let poses = kinematics::body_poses(cx.graph, cx.canon, cx.full, cx.on_path);
            let (_, p) = kinematics::frame_pose(cx.graph, cx.placement, &poses);
            let acc = kinematics::jdot_qd(cx.graph, cx.canon, cx.full, &poses, p, cx.placement.body);
            vec![acc.to_vec()]
        },
    },
    /// Mass matrix `H(q)`.
    MassMatrix => Entry {
        name: "mass_matrix",
        size: Size::Quadratic,
        group: Group::Dynamics,
        params: &[Q],
        outputs: &[("mass_matrix", Matrix(Dof, Dof))],
        doc: "Joint-space mass matrix `H(q)` (symmetric positive definite).",
        build: |cx| vec![dynamics::mass_matrix(cx.graph, cx.canon, cx.position).concat()],
    },
    /// Coriolis matrix `C(q, q̇)`.
    Coriolis => Entry {
        name: "coriolis",
        size: Size::Quadratic,
        group: Group::Dynamics,
        params: &[Q, Qd],
        outputs: &[("coriolis", Matrix(Dof, Dof))],
        doc: "Coriolis matrix `C(q, q̇)`, Christoffel-consistent: `Ḣ − 2C` is skew-symmetric.",
        build: |cx| {
            let cols = dynamics::coriolis_columns(cx.graph, cx.canon, cx.velocity);
            let n = cols.len();
            vec![(0..n).flat_map(|i| cols.iter().map(move |c| c[i])).collect()]
        },
    },
    /// Gravity torques `g(q)`.
    Gravity => Entry {
        name: "gravity",
        size: Size::Linear,
        group: Group::Dynamics,
        params: &[Q],
        outputs: &[("gravity", Vector(Dof))],
        doc: "Gravity torques `g(q)`.",
        build: |cx| vec![dynamics::inverse_dynamics(cx.graph, cx.canon, cx.position, true)],
    },
    /// Inverse dynamics `τ`.
    InverseDynamics => Entry {
        name: "inverse_dynamics",
        size: Size::Linear,
        group: Group::Dynamics,
        params: &[Q, Qd, Qdd],
        outputs: &[("tau", Vector(Dof))],
        doc: "Inverse dynamics `τ = H(q) q̈ + C(q, q̇) q̇ + g(q)` (Newton–Euler).",
        build: |cx| vec![dynamics::inverse_dynamics(cx.graph, cx.canon, cx.full, true)],
    },
    /// `C q̇ + g`.
    NonlinearEffects => Entry {
        name: "nonlinear_effects",
        size: Size::Linear,
        group: Group::Dynamics,
        params: &[Q, Qd],
        outputs: &[("nonlinear_effects", Vector(Dof))],
        doc: "Nonlinear effects `C(q, q̇) q̇ + g(q)`.",
        build: |cx| vec![dynamics::inverse_dynamics(cx.graph, cx.canon, cx.velocity, true)],
    },
    /// Forward dynamics `q̈ = H⁻¹(τ − C q̇ − g)`.
    ForwardDynamics => Entry {
        name: "forward_dynamics",
        size: Size::Quadratic,
        group: Group::Dynamics,
        params: &[Q, Qd, Tau],
        outputs: &[("qdd", Vector(Dof))],
        doc: "Forward dynamics `q̈ = H⁻¹ (τ − C q̇ − g)` by an unrolled LDLᵀ solve of `H` (NaN if `H` is not positive definite).",
        build: |cx| {
            let h = dynamics::mass_matrix(cx.graph, cx.canon, cx.position);
            let nle = dynamics::inverse_dynamics(cx.graph, cx.canon, cx.velocity, true);
            let tau = cx.tau();
            let rhs: Vec<Id> = tau.iter().zip(&nle).map(|(&t, &b)| cx.graph.sub(t, b)).collect();
            vec![crate::solve::ldlt_solve(cx.graph, &h, &rhs)]
        },
    },
    /// Kinetic energy `½ q̇ᵀ H q̇`.
    KineticEnergy => Entry {
        name: "kinetic_energy",
        size: Size::Linear,
        group: Group::Energy,
        params: &[Q, Qd],
        outputs: &[("kinetic_energy", Scalar)],
        doc: "Kinetic energy `T = ½ q̇ᵀ H(q) q̇` (J), from the body velocities.",
        build: |cx| vec![vec![dynamics::kinetic_energy(cx.graph, cx.canon, cx.velocity)]],
    },
    /// Potential energy `U(q)`.
    PotentialEnergy => Entry {
        name: "potential_energy",
        size: Size::Linear,
        group: Group::Energy,
        params: &[Q],
        outputs: &[("potential_energy", Scalar)],
        doc: "Potential energy `U(q) = −Σ mᵢ gᵀ cᵢ(q)` of the bodies in the gravity field (J; zero at the root origin), so that `g(q) = ∂U/∂q`.",
        build: |cx| vec![vec![dynamics::potential_energy(cx.graph, cx.canon, cx.position)]],
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_groups_are_unique_and_found() {
        for (i, k) in Kind::ALL.iter().enumerate() {
            assert_eq!(Kind::from_name(k.name()), Some(*k));
            assert!(Kind::ALL[..i].iter().all(|o| o.name() != k.name()));
            assert!(
                Group::from_name(k.name()).is_none(),
                "{} is a group",
                k.name()
            );
        }
        let grouped: usize = Group::ALL.iter().map(|g| g.kinds().len()).sum();
        assert_eq!(grouped, Kind::ALL.len());
    }

    #[test]
    fn kinds_are_in_emission_order() {
        let mut sorted = Kind::ALL;
        sorted.sort();
        assert_eq!(sorted, Kind::ALL);
    }
}
