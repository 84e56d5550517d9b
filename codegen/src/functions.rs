//! The generated functions of one robot: each is a named set of roots on a
//! single shared graph, so work common to several functions (the forward
//! kinematics under the Jacobian, the mass matrix under forward dynamics) is
//! built once.

use crate::canonical::Canonical;
use crate::dynamics;
use crate::expr::{Graph, Id, Var};
use crate::kinematics::{self, JointValues};
use kinodyn_model::{Error, Model};

/// One argument of a generated function.
#[derive(Clone, Debug, PartialEq)]
pub enum Arg {
    /// Joint positions `q: &[f64; N]`.
    Q,
    /// Joint velocities `qd: &[f64; N]`.
    Qd,
    /// Joint accelerations `qdd: &[f64; N]`.
    Qdd,
    /// An array `name: &[f64; N]` bound to `Var::Input(first..first + N)` (e.g. `tau`).
    Inputs {
        /// The parameter name.
        name: &'static str,
        /// The input slot of element 0.
        first: u16,
    },
    /// A struct passed by reference whose scalar fields are inputs.
    Struct {
        /// The parameter name.
        name: &'static str,
        /// Its Rust type, e.g. `::kinodyn::control::Target<1>`.
        ty: String,
        /// `(input slot, field access such as "position[0]")`, in evaluation order.
        fields: Vec<(u16, String)>,
    },
}

impl Arg {
    /// The argument's name in emitted code.
    pub fn name(&self) -> &'static str {
        match self {
            Arg::Q => "q",
            Arg::Qd => "qd",
            Arg::Qdd => "qdd",
            Arg::Inputs { name, .. } | Arg::Struct { name, .. } => name,
        }
    }

    /// The `tau` argument of forward dynamics.
    pub const TAU: Arg = Arg::Inputs {
        name: "tau",
        first: 0,
    };

    /// True when the argument is a plain `&[f64; N]` array.
    pub fn is_array(&self) -> bool {
        !matches!(self, Arg::Struct { .. })
    }

    /// True when this argument supplies input variable `v` (for `n` DoFs).
    pub fn binds(&self, v: Var, n: usize) -> bool {
        match (self, v) {
            (Arg::Q, Var::Q(_)) | (Arg::Qd, Var::Qd(_)) | (Arg::Qdd, Var::Qdd(_)) => true,
            (Arg::Inputs { first, .. }, Var::Input(i)) => i >= *first && usize::from(i - first) < n,
            (Arg::Struct { fields, .. }, Var::Input(i)) => {
                fields.iter().any(|(slot, _)| *slot == i)
            }
            _ => false,
        }
    }

    /// The value bound to input variable `v` from this argument's values, if it binds `v`.
    fn bind(&self, v: Var, values: &[f64]) -> Option<f64> {
        match (self, v) {
            (Arg::Q, Var::Q(i)) | (Arg::Qd, Var::Qd(i)) | (Arg::Qdd, Var::Qdd(i)) => {
                values.get(i as usize).copied()
            }
            (Arg::Inputs { first, .. }, Var::Input(i)) if i >= *first => {
                values.get((i - first) as usize).copied()
            }
            (Arg::Struct { fields, .. }, Var::Input(i)) => fields
                .iter()
                .position(|(slot, _)| *slot == i)
                .and_then(|k| values.get(k).copied()),
            _ => None,
        }
    }
}

/// How a generated function returns its outputs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Ret {
    /// One array, or a tuple of arrays.
    Arrays,
    /// `::kinodyn::control::Command { value, conditioning }` from two outputs:
    /// the command (N) and the conditioning report (4).
    Command,
}

/// The shape of one returned value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Shape {
    /// `[f64; n]`.
    Vector(usize),
    /// `[[f64; cols]; rows]`, row-major.
    Matrix(usize, usize),
}

impl Shape {
    /// Number of scalars.
    pub fn len(&self) -> usize {
        match *self {
            Shape::Vector(n) => n,
            Shape::Matrix(r, c) => r * c,
        }
    }

    /// True for a zero-sized value.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// One returned value: its shape and its scalars (row-major) as graph roots.
#[derive(Clone, Debug)]
pub struct Output {
    /// Name of the value (used in docs and tuple order).
    pub name: &'static str,
    /// Array shape.
    pub shape: Shape,
    /// One root per scalar, row-major.
    pub roots: Vec<Id>,
}

/// One generated function.
#[derive(Clone, Debug)]
pub struct Function {
    /// Its name (`mass_matrix`, …); shared with the reference's method names.
    pub name: &'static str,
    /// One-line description for the doc comment.
    pub doc: String,
    /// Arguments, in order.
    pub args: Vec<Arg>,
    /// Returned values (a tuple when more than one).
    pub outputs: Vec<Output>,
    /// How they are returned.
    pub ret: Ret,
}

impl Function {
    /// Every root of every output.
    pub fn roots(&self) -> Vec<Id> {
        self.outputs
            .iter()
            .flat_map(|o| o.roots.iter().copied())
            .collect()
    }
}

/// The kinds of generated function, in emission order.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Kind {
    /// End-effector pose `(p, R)`.
    Fk,
    /// End-effector Jacobian.
    Jacobian,
    /// Pose and Jacobian together.
    FkJacobian,
    /// `J̇q̇`.
    JdotQd,
    /// Mass matrix `H(q)`.
    MassMatrix,
    /// Coriolis matrix `C(q, q̇)`.
    Coriolis,
    /// Gravity torques `g(q)`.
    Gravity,
    /// Inverse dynamics `τ`.
    InverseDynamics,
    /// `C q̇ + g`.
    NonlinearEffects,
    /// Forward dynamics `q̈ = H⁻¹(τ − C q̇ − g)`.
    ForwardDynamics,
}

impl Kind {
    /// Every kind, in emission order.
    pub const ALL: [Kind; 10] = [
        Kind::Fk,
        Kind::Jacobian,
        Kind::FkJacobian,
        Kind::JdotQd,
        Kind::MassMatrix,
        Kind::Coriolis,
        Kind::Gravity,
        Kind::InverseDynamics,
        Kind::NonlinearEffects,
        Kind::ForwardDynamics,
    ];

    /// The functions of `kinodyn::Kinematics` (the option group `kinematics`).
    pub const KINEMATICS: [Kind; 4] = [Kind::Fk, Kind::Jacobian, Kind::FkJacobian, Kind::JdotQd];

    /// The functions of `kinodyn::Dynamics` (the option group `dynamics`).
    pub const DYNAMICS: [Kind; 6] = [
        Kind::MassMatrix,
        Kind::Coriolis,
        Kind::Gravity,
        Kind::InverseDynamics,
        Kind::NonlinearEffects,
        Kind::ForwardDynamics,
    ];

    /// The function's name in emitted code and in options.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Fk => "fk",
            Kind::Jacobian => "jacobian",
            Kind::FkJacobian => "fk_jacobian",
            Kind::JdotQd => "jdot_qd",
            Kind::MassMatrix => "mass_matrix",
            Kind::Coriolis => "coriolis",
            Kind::Gravity => "gravity",
            Kind::InverseDynamics => "inverse_dynamics",
            Kind::NonlinearEffects => "nonlinear_effects",
            Kind::ForwardDynamics => "forward_dynamics",
        }
    }

    /// The kind called `name`.
    pub fn from_name(name: &str) -> Option<Kind> {
        Kind::ALL.into_iter().find(|k| k.name() == name)
    }
}

/// The most DoFs generated code supports (input variables are indexed by `u16`;
/// well before this, [`crate::robot::generate`]'s size guard applies).
pub const MAX_DOF: usize = 4096;

/// Every generated function of a robot, on one graph.
#[derive(Clone, Debug)]
pub struct Functions {
    /// The shared expression graph.
    pub graph: Graph,
    /// The functions, in emission order.
    pub functions: Vec<Function>,
    /// Degrees of freedom.
    pub dof: usize,
}

impl Functions {
    /// Builds the functions `kinds` of `model` for the end-effector link `ee`.
    pub fn build(model: &Model, ee: &str, kinds: &[Kind]) -> Result<Functions, Error> {
        Functions::build_with(model, ee, kinds, None)
    }

    /// As [`Functions::build`], plus the task functions and control laws of `control`.
    pub fn build_with(
        model: &Model,
        ee: &str,
        kinds: &[Kind],
        control: Option<&crate::control::ControlSpec>,
    ) -> Result<Functions, Error> {
        let frame = model.frame_index(ee)?;
        if model.dof() > MAX_DOF {
            return Err(model.error(kinodyn_model::ErrorKind::TooLarge {
                what: format!(
                    "{} DoF; generated code supports at most {MAX_DOF}",
                    model.dof()
                ),
            }));
        }
        let canon = Canonical::new(model);
        let n = model.dof();
        let mut g = Graph::new();
        let dof_vars = |g: &mut Graph, v: fn(u16) -> Var| -> Vec<Id> {
            (0..n).map(|i| g.var(v(i as u16))).collect()
        };
        let q = dof_vars(&mut g, Var::Q);
        let qd = dof_vars(&mut g, Var::Qd);
        let qdd = dof_vars(&mut g, Var::Qdd);
        let zeros = vec![g.constant(0.0); n];
        let jv = JointValues::new(&mut g, &canon, &q, &qd, &qdd);
        let jv_velocity = JointValues::new(&mut g, &canon, &q, &qd, &zeros);
        let jv_static = JointValues::new(&mut g, &canon, &q, &zeros, &zeros);

        let placement = canon.frame(model, frame);
        let on_path = kinematics::path_to_root(&canon, placement.body);
        let mut kinds = kinds.to_vec();
        kinds.sort();
        kinds.dedup();
        let mut functions = Vec::new();
        for kind in kinds {
            let (doc, args, outputs): (String, Vec<Arg>, Vec<Output>) = match kind {
                Kind::Fk | Kind::Jacobian | Kind::FkJacobian => {
                    let poses = kinematics::body_poses(&mut g, &canon, &jv, &on_path);
                    let (r, p) = kinematics::frame_pose(&mut g, &placement, &poses);
                    let pose = vec![
                        Output {
                            name: "position",
                            shape: Shape::Vector(3),
                            roots: p.to_vec(),
                        },
                        Output {
                            name: "rotation",
                            shape: Shape::Matrix(3, 3),
                            roots: r.iter().flatten().copied().collect(),
                        },
                    ];
                    let columns = kinematics::jacobian(&mut g, &canon, &poses, p, placement.body);
                    let jac = Output {
                        name: "jacobian",
                        shape: Shape::Matrix(6, n),
                        roots: (0..6)
                            .flat_map(|row| columns.iter().map(move |c| c[row]))
                            .collect(),
                    };
                    match kind {
                        Kind::Fk => (
                            format!(
                                "Pose of `{ee}` in the root frame: position and rotation (root ← ee)."
                            ),
                            vec![Arg::Q],
                            pose,
                        ),
                        Kind::Jacobian => (
                            format!(
                                "Geometric Jacobian of `{ee}` (6 x {n}): rows linear then angular velocity, root coordinates."
                            ),
                            vec![Arg::Q],
                            vec![jac],
                        ),
                        _ => (
                            format!(
                                "Pose and geometric Jacobian of `{ee}` together, sharing the forward kinematics."
                            ),
                            vec![Arg::Q],
                            [pose, vec![jac]].concat(),
                        ),
                    }
                }
                Kind::JdotQd => {
                    let poses = kinematics::body_poses(&mut g, &canon, &jv, &on_path);
                    let (_, p) = kinematics::frame_pose(&mut g, &placement, &poses);
                    let acc = kinematics::jdot_qd(&mut g, &canon, &jv, &poses, p, placement.body);
                    (
                        format!(
                            "Drift `J̇ q̇` of `{ee}`: its classical acceleration `[p̈; ω̇]` at `q̈ = 0`, root coordinates."
                        ),
                        vec![Arg::Q, Arg::Qd],
                        vec![Output {
                            name: "jdot_qd",
                            shape: Shape::Vector(6),
                            roots: acc.to_vec(),
                        }],
                    )
                }
                Kind::MassMatrix => {
                    let h = dynamics::mass_matrix(&mut g, &canon, &jv_static);
                    (
                        "Joint-space mass matrix `H(q)` (symmetric positive definite).".into(),
                        vec![Arg::Q],
                        vec![matrix("mass_matrix", &h)],
                    )
                }
                Kind::Coriolis => {
                    let cols = dynamics::coriolis_columns(&mut g, &canon, &jv_velocity);
                    let rows: Vec<Vec<Id>> = (0..n)
                        .map(|i| cols.iter().map(|c| c[i]).collect())
                        .collect();
                    ("Coriolis matrix `C(q, q̇)`, Christoffel-consistent: `Ḣ − 2C` is skew-symmetric.".into(), vec![Arg::Q, Arg::Qd], vec![matrix("coriolis", &rows)])
                }
                Kind::Gravity => {
                    let tau = dynamics::inverse_dynamics(&mut g, &canon, &jv_static, true);
                    (
                        "Gravity torques `g(q)`.".into(),
                        vec![Arg::Q],
                        vec![vector("gravity", tau)],
                    )
                }
                Kind::InverseDynamics => {
                    let tau = dynamics::inverse_dynamics(&mut g, &canon, &jv, true);
                    (
                        "Inverse dynamics `τ = H(q) q̈ + C(q, q̇) q̇ + g(q)` (Newton–Euler).".into(),
                        vec![Arg::Q, Arg::Qd, Arg::Qdd],
                        vec![vector("tau", tau)],
                    )
                }
                Kind::NonlinearEffects => {
                    let tau = dynamics::inverse_dynamics(&mut g, &canon, &jv_velocity, true);
                    (
                        "Nonlinear effects `C(q, q̇) q̇ + g(q)`.".into(),
                        vec![Arg::Q, Arg::Qd],
                        vec![vector("nonlinear_effects", tau)],
                    )
                }
                Kind::ForwardDynamics => {
                    let h = dynamics::mass_matrix(&mut g, &canon, &jv_static);
                    let nle = dynamics::inverse_dynamics(&mut g, &canon, &jv_velocity, true);
                    let tau: Vec<Id> = (0..n).map(|i| g.var(Var::Input(i as u16))).collect();
                    let rhs: Vec<Id> = (0..n).map(|i| g.sub(tau[i], nle[i])).collect();
                    let qdd = crate::solve::cholesky_solve(&mut g, &h, &rhs);
                    ("Forward dynamics `q̈ = H⁻¹ (τ − C q̇ − g)` by an unrolled Cholesky solve (NaN if `H` is not positive definite).".into(), vec![Arg::Q, Arg::Qd, Arg::TAU], vec![vector("qdd", qdd)])
                }
            };
            functions.push(Function {
                ret: Ret::Arrays,
                name: kind.name(),
                doc,
                args,
                outputs,
            });
        }
        if let Some(spec) = control {
            functions.extend(crate::control::build(&mut g, model, &canon, frame, spec));
        }
        Ok(Functions {
            graph: g,
            functions,
            dof: n,
        })
    }

    /// The function called `name`.
    pub fn get(&self, name: &str) -> Option<&Function> {
        self.functions.iter().find(|f| f.name == name)
    }

    /// Evaluates a function with the graph interpreter: `args` in the
    /// function's argument order (a struct argument as its fields, flat, in
    /// [`Arg::Struct`] order); returns each output's scalars, row-major.
    pub fn eval(&self, function: &Function, args: &[&[f64]]) -> Vec<Vec<f64>> {
        let lookup = |v: Var| -> f64 {
            function
                .args
                .iter()
                .zip(args)
                .find_map(|(a, values)| a.bind(v, values))
                .unwrap_or(f64::NAN)
        };
        let values = self.graph.eval(&function.roots(), &lookup);
        let mut rest = values.as_slice();
        function
            .outputs
            .iter()
            .map(|o| {
                let (head, tail) = rest.split_at(o.roots.len());
                rest = tail;
                head.to_vec()
            })
            .collect()
    }
}

fn vector(name: &'static str, roots: Vec<Id>) -> Output {
    Output {
        name,
        shape: Shape::Vector(roots.len()),
        roots,
    }
}

fn matrix(name: &'static str, rows: &[Vec<Id>]) -> Output {
    let n = rows.len();
    let m = rows.first().map_or(0, Vec::len);
    Output {
        name,
        shape: Shape::Matrix(n, m),
        roots: rows.iter().flatten().copied().collect(),
    }
}
