//! The generated functions of one robot: each is a named set of roots on a
//! single shared graph, so work common to several functions (the forward
//! kinematics under the Jacobian, the mass matrix under forward dynamics) is
//! built once.

use crate::canonical::Canonical;
use crate::expr::{Graph, Id, Var};
use crate::kinematics::{self, JointValues};
use crate::registry::{Context, Dims, Param};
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

impl From<Param> for Arg {
    fn from(p: Param) -> Arg {
        match p {
            Param::Q => Arg::Q,
            Param::Qd => Arg::Qd,
            Param::Qdd => Arg::Qdd,
            Param::Tau => Arg::TAU,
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
    /// One `f64`.
    Scalar,
    /// `[f64; n]`.
    Vector(usize),
    /// `[[f64; cols]; rows]`, row-major.
    Matrix(usize, usize),
}

impl Shape {
    /// Number of scalars.
    pub fn len(&self) -> usize {
        match *self {
            Shape::Scalar => 1,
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

pub use crate::registry::Kind;

impl Kind {
    /// The function's name in emitted code and in options.
    pub fn name(self) -> &'static str {
        self.entry().name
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
        let ee = &model.frames[frame].name;
        let mut functions = Vec::new();
        for kind in kinds {
            let entry = kind.entry();
            let mut cx = Context {
                graph: &mut g,
                model,
                canon: &canon,
                placement: &placement,
                on_path: &on_path,
                full: &jv,
                velocity: &jv_velocity,
                position: &jv_static,
            };
            let roots = (entry.build)(&mut cx);
            let outputs = entry
                .outputs
                .iter()
                .zip(roots)
                .map(|(&(name, dims), roots)| {
                    let shape = match dims {
                        Dims::Scalar => Shape::Scalar,
                        Dims::Vector(len) => Shape::Vector(len.of(n)),
                        Dims::Matrix(r, c) => Shape::Matrix(r.of(n), c.of(n)),
                    };
                    debug_assert_eq!(shape.len(), roots.len(), "{name}");
                    Output { name, shape, roots }
                })
                .collect();
            functions.push(Function {
                ret: Ret::Arrays,
                name: entry.name,
                doc: entry.doc_for(ee, n),
                args: entry.params.iter().map(|&p| Arg::from(p)).collect(),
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
