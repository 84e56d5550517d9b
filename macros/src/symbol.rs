//! The attribute's keywords, one constant each (as serde_derive's `symbol.rs`).
//!
//! To add an option: a constant here, an entry in [`OPTIONS`] (and in
//! [`REPEATABLE`] if it may be given more than once), a branch in
//! `attr::parse_option` (syntax) and one in `valid` (meaning). The
//! unknown-option message lists [`OPTIONS`], so it stays right by itself.

use std::fmt;

use kinodyn_codegen::control::Law;
use kinodyn_codegen::functions::Kind;
use proc_macro2::Ident;

/// One keyword of the attribute.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Symbol(pub &'static str);

/// `ee = "link"`: the end-effector link (required).
pub const EE: Symbol = Symbol("ee");
/// `gravity = [x, y, z]`: gravity in the root frame, m/s².
pub const GRAVITY: Symbol = Symbol("gravity");
/// `functions = [fk, dynamics, …]`: what to emit (default: everything).
pub const FUNCTIONS: Symbol = Symbol("functions");
/// `scalar = f64 | f32`: the number type of the generated functions.
pub const SCALAR: Symbol = Symbol("scalar");

/// `batch = L`: every function also in `L` SIMD lanes.
pub const BATCH: Symbol = Symbol("batch");

/// `base = fixed | floating | planar`: the base the root link is on
/// (default: the URDF's own).
pub const BASE: Symbol = Symbol("base");

/// `emission = auto | unrolled | looped`: straight-line or looped code.
pub const EMISSION: Symbol = Symbol("emission");

/// `task = pose | position`: the end-effector part of the augmented task.
pub const TASK: Symbol = Symbol("task");
/// `constraint(name = <expr>)`: one declared constraint function (repeatable).
pub const CONSTRAINT: Symbol = Symbol("constraint");
/// `control = [clik, …]` or `control = all`: the control laws to emit.
pub const CONTROL: Symbol = Symbol("control");

/// `joint_order = pinocchio` or `joint_order = ["j1", "j2", …]`: the order
/// of the DoFs (default: the URDF's document order).
pub const JOINT_ORDER: Symbol = Symbol("joint_order");

/// Every option, in the order the documentation and messages list them.
pub const OPTIONS: &[Symbol] = &[
    EE,
    GRAVITY,
    FUNCTIONS,
    SCALAR,
    BATCH,
    BASE,
    EMISSION,
    JOINT_ORDER,
    TASK,
    CONSTRAINT,
    CONTROL,
];

/// The options that may be given more than once (exempt from the
/// duplicate check).
pub const REPEATABLE: &[Symbol] = &[CONSTRAINT];

/// The options of the task-space part (task, constraints, laws): any of
/// them makes the generator emit the task functions.
pub const CONTROL_OPTIONS: &[Symbol] = &[TASK, CONSTRAINT, CONTROL];

/// `control = all`: every law.
pub const ALL: Symbol = Symbol("all");

/// `joint_order = pinocchio`: Pinocchio's order.
pub const PINOCCHIO: Symbol = Symbol("pinocchio");
/// `joint_order = document`: the URDF's document order (the default).
pub const DOCUMENT: Symbol = Symbol("document");

impl Symbol {
    /// The option `ident` names, if it is one.
    pub fn option(ident: &Ident) -> Option<Symbol> {
        OPTIONS.iter().copied().find(|s| ident == s)
    }

    /// True when the option may be given more than once.
    pub fn repeatable(self) -> bool {
        REPEATABLE.contains(&self)
    }
}

impl PartialEq<Symbol> for Ident {
    fn eq(&self, word: &Symbol) -> bool {
        self == word.0
    }
}

impl PartialEq<Symbol> for &Ident {
    fn eq(&self, word: &Symbol) -> bool {
        *self == word.0
    }
}

impl fmt::Display for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.0)
    }
}

/// `` `ee`, `gravity`, `functions` ``: names quoted for a message.
pub fn quoted<'a>(names: impl IntoIterator<Item = &'a str>) -> String {
    names
        .into_iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Every function name, quoted (for messages of `attr` and `valid`).
pub fn function_names() -> String {
    quoted(Kind::ALL.iter().map(|k| k.name()))
}

/// Every law's name, quoted (for messages of `attr` and `valid`).
pub fn law_names() -> String {
    quoted(Law::ALL.iter().map(|l| l.name()))
}
