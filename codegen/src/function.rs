//! One generated function as the stages after the algorithms see it: its
//! arguments, its outputs as roots on the graph, and how it returns them.
//! Built by [`crate::functions`] (from the registry) and [`crate::control`]
//! (the laws); lowered, emitted and counted from here on.

use crate::expr::{Id, Var};
use crate::registry::Param;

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
        /// Its type, e.g. `::kinodyn::control::Target<1>`.
        ty: ControlType,
        /// `(input slot, field)`, in evaluation order.
        fields: Vec<(u16, Field)>,
    },
}

/// The most DoFs generated code supports (input variables are indexed by `u16`;
/// well before this, [`crate::robot::generate`]'s size guard applies).
pub const MAX_DOF: usize = 4096;

/// The first input slot of struct fields: after every slot a joint-space
/// array (`tau`, `first = 0`) can take.
pub const FIRST_STRUCT_INPUT: u16 = MAX_DOF as u16;

pub use crate::registry::SECOND_INPUT_ARRAY;

// The second joint-space array starts at half of the slots the arrays share.
const _: () = assert!(SECOND_INPUT_ARRAY as usize == MAX_DOF / 2);

/// A control type of the runtime, `::kinodyn::control::<name><size>`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ControlType {
    /// The type's name in `kinodyn::control` (`Target`, `Gains`, …).
    pub name: &'static str,
    /// Its const generic: the number of constraints, or the DoF.
    pub size: usize,
}

/// One scalar field of a struct argument: a field name and the indices
/// into it (`rotation[1][2]` is `("rotation", [1, 2])`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Field {
    /// The field's name.
    pub name: &'static str,
    /// Indices into it, outermost first.
    pub index: Vec<usize>,
}

impl Field {
    /// The access path flattened into an identifier part: `rotation_1_2`.
    pub fn flat(&self) -> String {
        std::iter::once(self.name.to_string())
            .chain(self.index.iter().map(usize::to_string))
            .collect::<Vec<_>>()
            .join("_")
    }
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
    pub(crate) fn bind(&self, v: Var, values: &[f64]) -> Option<f64> {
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
            Param::QdR => Arg::Inputs {
                name: "qd_r",
                first: 0,
            },
            Param::QddR => Arg::Inputs {
                name: "qdd_r",
                first: SECOND_INPUT_ARRAY,
            },
        }
    }
}

/// The fields of `kinodyn::control::Conditioning`, in the order of a
/// [`Ret::Command`] function's second output.
pub const CONDITIONING_FIELDS: [&str; 4] = [
    "manipulability",
    "singular_value",
    "damping",
    "constraint_conditioning",
];

/// How a generated function returns its outputs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Ret {
    /// One array, or a tuple of arrays.
    Arrays,
    /// `::kinodyn::control::Command { value, conditioning }` from two outputs:
    /// the command (N) and the conditioning report, one scalar per
    /// [`CONDITIONING_FIELDS`] entry.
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
    /// Further doc lines after it (Markdown; each written on its own line
    /// through `text::comment`, so none can hold a line break).
    pub notes: Vec<String>,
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
