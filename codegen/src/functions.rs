//! The generated functions of one robot: each is a named set of roots on a
//! single shared graph, so work common to several functions (the forward
//! kinematics under the Jacobian, the mass matrix under forward dynamics) is
//! built once.

use crate::canonical::Canonical;
use crate::expr::{Graph, Id, Var};
pub use crate::function::{Arg, Function, MAX_DOF, Output, Ret, Shape};
use crate::kinematics::{self, JointValues};
use crate::registry::{Context, Dim, Dims, Sizes};
use crate::regressor::Identification;
use crate::root::Root;
use kinodyn_model::{Error, Model};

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

/// The doc note of a derivative by `q` on a moving base: which derivative
/// it is (none on a fixed base, or for a function without one).
fn tangent_note(root: Option<&Root>, kind: Kind) -> Vec<String> {
    let by_q = matches!(
        kind,
        Kind::GravityDerivatives
            | Kind::InverseDynamicsDerivatives
            | Kind::ForwardDynamicsDerivatives
    );
    match root {
        Some(root) if by_q => vec![
            String::new(),
            format!(
                "On this {} base `∂/∂q` is the tangent-space derivative (Pinocchio's): column `k` is `d/dε` at `ε = 0` of the function at `kinodyn::configuration::integrate(q, ε e_k)` (`NV` columns), `v` and `v̇` held in base-frame coordinates.",
                root.kind.name()
            ),
        ],
        _ => Vec::new(),
    }
}

impl Dims {
    /// The shape for these sizes.
    pub fn shape(self, sizes: &Sizes) -> Shape {
        match self {
            Dims::Scalar => Shape::Scalar,
            Dims::Vector(len) => Shape::Vector(len.of(sizes)),
            Dims::Matrix(r, c) => Shape::Matrix(r.of(sizes), c.of(sizes)),
        }
    }

    /// True when the shape needs the base-parameter count.
    pub fn needs_base(self) -> bool {
        match self {
            Dims::Scalar => false,
            Dims::Vector(d) => d == Dim::BaseParameters,
            Dims::Matrix(r, c) => r == Dim::BaseParameters || c == Dim::BaseParameters,
        }
    }
}

/// Every generated function of a robot, on one graph.
#[derive(Clone, Debug)]
pub struct Functions {
    /// The shared expression graph.
    pub graph: Graph,
    /// The functions, in emission order.
    pub functions: Vec<Function>,
    /// Degrees of freedom.
    pub dof: usize,
    /// The row scales of the augmented task (`TASK_SCALES`; empty without
    /// control laws), see [`crate::control`].
    pub task_scales: Vec<f64>,
    /// The inertial parameters and the base set, when a function uses them.
    pub identification: Option<Identification>,
    /// The sizes of the outputs.
    pub sizes: Sizes,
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
        let (nq, nv) = (model.nq(), model.nv());
        let (bq, bv) = (model.base.kind.nq(), model.base.kind.nv());
        let mut g = Graph::new();
        let vars = |g: &mut Graph, len: usize, v: fn(u16) -> Var| -> Vec<Id> {
            (0..len).map(|i| g.var(v(i as u16))).collect()
        };
        // The base's coordinates first, then the DoFs' (docs/conventions.md).
        let q = vars(&mut g, nq, Var::Q);
        let qd = vars(&mut g, nv, Var::Qd);
        let qdd = vars(&mut g, nv, Var::Qdd);
        let root = Root::new(&mut g, model, &q[..bq], &qd[..bv], &qdd[..bv]);
        let (q, qd, qdd) = (&q[bq..], &qd[bv..], &qdd[bv..]);
        let zeros = vec![g.constant(0.0); n];
        let jv = JointValues::new(&mut g, &canon, q, qd, qdd);
        let jv_velocity = JointValues::new(&mut g, &canon, q, qd, &zeros);
        let jv_static = JointValues::new(&mut g, &canon, q, &zeros, &zeros);

        let placement = canon.frame(model, frame);
        let on_path = kinematics::path_to_root(&canon, placement.body);
        let mut kinds = kinds.to_vec();
        kinds.sort();
        kinds.dedup();
        let ee = &model.frames[frame].name;
        let needs_identification = kinds
            .iter()
            .any(|k| k.entry().outputs.iter().any(|(_, d)| d.needs_base()))
            || control.is_some_and(|c| c.needs_identification());
        let identification = needs_identification.then(|| Identification::analyse(model, &canon));
        let mut sizes = Sizes::new(nv, canon.bodies.len());
        sizes.nq = nq;
        sizes.base_parameters = identification.as_ref().map(|i| i.base.columns.len());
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
                identification: identification.as_ref(),
                root: root.as_ref(),
            };
            let roots = (entry.build)(&mut cx);
            let outputs = entry
                .outputs
                .iter()
                .zip(roots)
                .map(|(&(name, dims), roots)| {
                    let shape = dims.shape(&sizes);
                    debug_assert_eq!(shape.len(), roots.len(), "{name}");
                    Output { name, shape, roots }
                })
                .collect();
            functions.push(Function {
                ret: Ret::Arrays,
                name: entry.name,
                doc: entry.doc_for(ee, nv),
                notes: tangent_note(root.as_ref(), kind),
                args: entry.params.iter().map(|&p| Arg::from(p)).collect(),
                outputs,
            });
        }
        let mut task_scales = Vec::new();
        if let Some(spec) = control {
            let (laws, scales) =
                crate::control::build(&mut g, model, &canon, frame, spec, identification.as_ref());
            functions.extend(laws);
            task_scales = scales;
        }
        Ok(Functions {
            graph: g,
            functions,
            dof: n,
            task_scales,
            identification,
            sizes,
        })
    }

    /// The signature of `kind` (name, doc, arguments, output shapes) with
    /// no roots: a function emitted another way than from this graph (the
    /// looped emission), for the trait impls and the header.
    pub fn signature(&self, kind: Kind, ee: &str) -> Function {
        let entry = kind.entry();
        Function {
            ret: Ret::Arrays,
            name: entry.name,
            doc: entry.doc_for(ee, self.dof),
            notes: Vec::new(),
            args: entry.params.iter().map(|&p| Arg::from(p)).collect(),
            outputs: entry
                .outputs
                .iter()
                .map(|&(name, dims)| Output {
                    name,
                    shape: dims.shape(&self.sizes),
                    roots: Vec::new(),
                })
                .collect(),
        }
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
