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
use crate::solve::Ldlt;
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
    /// Derivatives of the dynamics and the inverse mass matrix (no trait;
    /// not generated unless asked for: they are the largest functions).
    Derivatives,
    /// The dynamics regressor and the base regressor (no trait; not
    /// generated unless asked for).
    Identification,
}

impl Group {
    /// Every group.
    pub const ALL: [Group; 5] = [
        Group::Kinematics,
        Group::Dynamics,
        Group::Energy,
        Group::Derivatives,
        Group::Identification,
    ];

    /// The option name (`functions = [kinematics]`).
    pub fn name(self) -> &'static str {
        match self {
            Group::Kinematics => "kinematics",
            Group::Dynamics => "dynamics",
            Group::Energy => "energy",
            Group::Derivatives => "derivatives",
            Group::Identification => "identification",
        }
    }

    /// Whether its functions are generated when no `functions` option is given.
    pub fn by_default(self) -> bool {
        !matches!(self, Group::Derivatives | Group::Identification)
    }

    /// The runtime trait the group's functions implement together, if any.
    pub fn runtime_trait(self) -> Option<&'static str> {
        match self {
            Group::Kinematics => Some("Kinematics"),
            Group::Dynamics => Some("Dynamics"),
            Group::Energy | Group::Derivatives | Group::Identification => None,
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
    /// The reference velocities `qd_r` of the Slotine–Li regressor.
    QdR,
    /// The reference accelerations `qdd_r` of the Slotine–Li regressor.
    QddR,
}

impl Param {
    /// The parameter's name in generated code and in `Robot::FUNCTIONS`.
    pub fn name(self) -> &'static str {
        match self {
            Param::Q => "q",
            Param::Qd => "qd",
            Param::Qdd => "qdd",
            Param::Tau => "tau",
            Param::QdR => "qd_r",
            Param::QddR => "qdd_r",
        }
    }
}

/// The first input slot of a function's second joint-space array argument
/// (`qdd_r` of the Slotine–Li regressor; the first, `tau` or `qd_r`,
/// starts at 0): half of `function::MAX_DOF` (asserted there), far above
/// the DoF of any function with two such arguments (the size guard refuses
/// them long before).
pub const SECOND_INPUT_ARRAY: u16 = 2048;

/// One size of an output: a fixed number, the robot's DoF or a number of
/// inertial parameters.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Dim {
    /// This many.
    Fixed(usize),
    /// `N`, the degrees of freedom.
    Dof,
    /// The inertial parameters, ten per moving body
    /// ([`crate::regressor`]).
    Parameters,
    /// The base parameters ([`crate::base`]).
    BaseParameters,
}

/// The sizes a [`Dim`] stands for, for one robot.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Sizes {
    /// Degrees of freedom.
    pub dof: usize,
    /// Inertial parameters, `10·B`.
    pub parameters: usize,
    /// Base parameters, when the set was computed (it is found numerically,
    /// only for robots that generate a function using it).
    pub base_parameters: Option<usize>,
}

impl Sizes {
    /// The sizes of a robot of `n` DoF and `bodies` moving bodies, without
    /// a base set.
    pub fn new(n: usize, bodies: usize) -> Sizes {
        Sizes {
            dof: n,
            parameters: crate::dynamics::PARAMETERS_PER_BODY * bodies,
            base_parameters: None,
        }
    }
}

impl Dim {
    /// The size for these sizes (0 for an uncomputed base set).
    pub fn of(self, sizes: &Sizes) -> usize {
        match self {
            Dim::Fixed(k) => k,
            Dim::Dof => sizes.dof,
            Dim::Parameters => sizes.parameters,
            Dim::BaseParameters => sizes.base_parameters.unwrap_or(0),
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

impl Kind {
    /// The kinds generated when no `functions` option is given: those of the
    /// groups on [by default](Group::by_default).
    pub fn defaults() -> Vec<Kind> {
        Kind::ALL
            .into_iter()
            .filter(|k| k.entry().group.by_default())
            .collect()
    }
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
    /// The parameters and base set, when a function of the
    /// [`Group::Identification`] (or the adaptive law) is generated.
    pub identification: Option<&'a crate::regressor::Identification>,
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

    /// The mass matrix `H(q)`.
    fn mass_matrix(&mut self) -> Vec<Vec<Id>> {
        dynamics::mass_matrix(self.graph, self.canon, self.position)
    }

    /// Forward dynamics `q̈ = H⁻¹ (τ − C q̇ − g)` and the factorisation of `H`.
    fn forward_dynamics(&mut self) -> (Vec<Id>, Ldlt<Id>) {
        let h = self.mass_matrix();
        let nle = dynamics::inverse_dynamics(self.graph, self.canon, self.velocity, true);
        let tau = self.tau();
        let rhs: Vec<Id> = tau
            .iter()
            .zip(&nle)
            .map(|(&t, &b)| self.graph.sub(t, b))
            .collect();
        let factors = Ldlt::new(self.graph, &h);
        (factors.solve(self.graph, &rhs), factors)
    }
}

/// The partial derivatives `∂roots/∂vars` as a row-major matrix (rows the
/// roots, columns the variables): one forward-mode pass over the graph per
/// variable ([`Graph::directional_all`]).
fn jacobian_of(g: &mut Graph, roots: &[Id], vars: &[Var]) -> Vec<Vec<Id>> {
    let one = g.constant(1.0);
    let columns: Vec<Vec<Id>> = vars
        .iter()
        .map(|&v| g.directional_all(roots, &|w| (w == v).then_some(one)))
        .collect();
    (0..roots.len())
        .map(|row| columns.iter().map(|c| c[row]).collect())
        .collect()
}

/// The DoF variables `make(0..n)`.
fn dof_vars(n: usize, make: fn(u16) -> Var) -> Vec<Var> {
    (0..n).map(|i| make(i as u16)).collect()
}

/// `∂τ/∂q` and `∂τ/∂q̇` of the Newton–Euler pass at `(q, q̇, q̈)`.
fn inverse_dynamics_partials(cx: &mut Context) -> (Vec<Vec<Id>>, Vec<Vec<Id>>) {
    let n = cx.canon.dof;
    let tau = dynamics::inverse_dynamics(cx.graph, cx.canon, cx.full, true);
    let dq = jacobian_of(cx.graph, &tau, &dof_vars(n, Var::Q));
    let dqd = jacobian_of(cx.graph, &tau, &dof_vars(n, Var::Qd));
    (dq, dqd)
}

/// The regressor `Y(q, q̇, q̈)` at the full joint values, row-major.
fn regressor(cx: &mut Context) -> Vec<Id> {
    let pass = crate::dynamics::RegressorPass::Plain(cx.full);
    crate::regressor::regressor(cx.graph, cx.canon, cx.model, &pass)
}

/// The base set's columns (none when it was not computed: no function
/// needing it is built then).
fn base_columns<'a>(cx: &Context<'a>) -> &'a [usize] {
    cx.identification.map_or(&[], |i| &i.base.columns)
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

use Dim::{BaseParameters, Dof, Fixed, Parameters};
use Dims::{Matrix, Scalar, Vector};
use Param::{Q, Qd, QdR, Qdd, QddR, Tau};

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
        build: |cx| vec![cx.forward_dynamics().0],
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
    /// `∂g/∂q`.
    GravityDerivatives => Entry {
        name: "gravity_derivatives",
        size: Size::Quadratic,
        group: Group::Derivatives,
        params: &[Q],
        outputs: &[("dg_dq", Matrix(Dof, Dof))],
        doc: "Gravity derivatives `∂g/∂q` (`[row][column]` = `∂g_row/∂q_column`), by forward-mode differentiation of the unrolled Newton–Euler pass.",
        build: |cx| {
            let n = cx.canon.dof;
            let g = dynamics::inverse_dynamics(cx.graph, cx.canon, cx.position, true);
            vec![jacobian_of(cx.graph, &g, &dof_vars(n, Var::Q)).concat()]
        },
    },
    /// `∂τ/∂q`, `∂τ/∂q̇`.
    InverseDynamicsDerivatives => Entry {
        name: "inverse_dynamics_derivatives",
        size: Size::Quadratic,
        group: Group::Derivatives,
        params: &[Q, Qd, Qdd],
        outputs: &[("dtau_dq", Matrix(Dof, Dof)), ("dtau_dqd", Matrix(Dof, Dof))],
        doc: "Inverse-dynamics derivatives `(∂τ/∂q, ∂τ/∂q̇)` (`[row][column]` = `∂τ_row/∂x_column`; `∂τ/∂q̈` is `H`), by forward-mode differentiation of the unrolled Newton–Euler pass.",
        build: |cx| {
            let (dq, dqd) = inverse_dynamics_partials(cx);
            vec![dq.concat(), dqd.concat()]
        },
    },
    /// `H⁻¹`.
    InverseMassMatrix => Entry {
        name: "inverse_mass_matrix",
        size: Size::Quadratic,
        group: Group::Derivatives,
        params: &[Q],
        outputs: &[("inverse_mass_matrix", Matrix(Dof, Dof))],
        doc: "Inverse mass matrix `H⁻¹(q) = L⁻ᵀ D⁻¹ L⁻¹` from the unrolled LDLᵀ factorisation of `H` (symmetric by construction; NaN if `H` is not positive definite).",
        build: |cx| {
            let h = cx.mass_matrix();
            vec![Ldlt::new(cx.graph, &h).inverse(cx.graph).concat()]
        },
    },
    /// `∂q̈/∂q`, `∂q̈/∂q̇`, `∂q̈/∂τ`.
    ForwardDynamicsDerivatives => Entry {
        name: "forward_dynamics_derivatives",
        size: Size::Quadratic,
        group: Group::Derivatives,
        params: &[Q, Qd, Tau],
        outputs: &[
            ("dqdd_dq", Matrix(Dof, Dof)),
            ("dqdd_dqd", Matrix(Dof, Dof)),
            ("dqdd_dtau", Matrix(Dof, Dof)),
        ],
        doc: "Forward-dynamics derivatives `(∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ = H⁻¹)` at `q̈ = H⁻¹ (τ − C q̇ − g)`: `∂q̈/∂x = −H⁻¹ ∂τ/∂x` with the inverse-dynamics derivatives taken at that `q̈`, through the unrolled LDLᵀ of `H`.",
        build: |cx| {
            let n = cx.canon.dof;
            let (qdd, factors) = cx.forward_dynamics();
            let (dq, dqd) = inverse_dynamics_partials(cx);
            // The partials hold q̈ as the variables Qdd: evaluate them at the solution.
            let flat = [dq.concat(), dqd.concat()].concat();
            let at = cx.graph.substitute(&flat, &|v| match v {
                Var::Qdd(i) => qdd.get(usize::from(i)).copied(),
                _ => None,
            });
            let g = &mut *cx.graph;
            let zero = g.constant(0.0);
            // −H⁻¹ D, column by column.
            let mut solve_columns = |d: &[Id]| -> Vec<Id> {
                let mut out = vec![vec![zero; n]; n];
                for col in 0..n {
                    let rhs: Vec<Id> = (0..n).map(|row| g.neg(d[row * n + col])).collect();
                    for (row, x) in factors.solve(g, &rhs).into_iter().enumerate() {
                        out[row][col] = x;
                    }
                }
                out.concat()
            };
            let dqdd_dq = solve_columns(&at[..n * n]);
            let dqdd_dqd = solve_columns(&at[n * n..]);
            let hinv = factors.inverse(cx.graph).concat();
            vec![dqdd_dq, dqdd_dqd, hinv]
        },
    },
    /// The dynamics regressor `Y(q, q̇, q̈)`.
    Regressor => Entry {
        name: "regressor",
        size: Size::Quadratic,
        group: Group::Identification,
        params: &[Q, Qd, Qdd],
        outputs: &[("regressor", Matrix(Dof, Parameters))],
        doc: "Dynamics regressor `Y(q, q̇, q̈)` with `τ = Y π` ({n} rows; ten columns per body in `PARAMETER_NAMES` order: `m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz`, inertia about the body origin in the joint's URDF link frame, as Pinocchio's `computeJointTorqueRegressor`); `π` of the URDF is `DYNAMIC_PARAMETERS`.",
        build: |cx| vec![regressor(cx)],
    },
    /// The base regressor.
    BaseRegressor => Entry {
        name: "base_regressor",
        size: Size::Quadratic,
        group: Group::Identification,
        params: &[Q, Qd, Qdd],
        outputs: &[("base_regressor", Matrix(Dof, BaseParameters))],
        doc: "Base regressor `Y_b(q, q̇, q̈)` with `τ = Y_b π_b`: the independent columns `BASE_COLUMNS` of the regressor, for the base parameters `π_b` (`BASE_PARAMETERS` of the URDF; each a combination of the full parameters, `BASE_COMBINATIONS`).",
        build: |cx| {
            let y = regressor(cx);
            vec![crate::regressor::pick_columns(&y, cx.canon.dof, base_columns(cx))]
        },
    },
    /// The Slotine–Li regressor on the base parameters.
    AdaptiveRegressor => Entry {
        name: "adaptive_regressor",
        size: Size::Quadratic,
        group: Group::Identification,
        params: &[Q, Qd, QdR, QddR],
        outputs: &[("adaptive_regressor", Matrix(Dof, BaseParameters))],
        doc: "Slotine–Li regressor on the base parameters, `Y(q, q̇, q̇_r, q̈_r) π_b = H(q) q̈_r + C(q, q̇) q̇_r + g(q)` with the Christoffel-consistent `C` of `coriolis` (so that `Ḣ − 2C` is skew-symmetric, as the adaptive law's proof needs); columns `BASE_COLUMNS`. With `q̇_r = q̇`, `q̈_r = q̈` it is `base_regressor`.",
        build: |cx| {
            let n = cx.canon.dof;
            let g = &mut *cx.graph;
            let vars = |g: &mut Graph, v: &dyn Fn(u16) -> Var| -> Vec<Id> {
                (0..n).map(|i| g.var(v(i as u16))).collect()
            };
            let q = vars(g, &Var::Q);
            let qd = vars(g, &Var::Qd);
            let qd_r = vars(g, &Var::Input);
            let qdd_r = vars(g, &|i| Var::Input(SECOND_INPUT_ARRAY + i));
            let y = crate::regressor::adaptive(g, cx.canon, cx.model, (&q, &qd), (&qd_r, &qdd_r));
            vec![crate::regressor::pick_columns(&y, n, base_columns(cx))]
        },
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
