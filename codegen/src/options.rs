//! The generation options as written, checked against the model once, for
//! `#[derive_robot]` and the `Builder` alike.
//!
//! [`resolve`] turns [`Options`] (constraint expressions still unresolved)
//! into a [`RobotSpec`], or returns every defect at once as an
//! [`Error`]: the constraint names (identifiers, unique), the constraint
//! expressions (they parse and name existing links and joints), and then
//! everything [`crate::robot::check`] checks on the spec (type name,
//! end-effector link, gravity, `m ≤ n` and `r ≤ n − m`, the DoF limit of the
//! quadratic functions). Each defect is worded as the macro words it and
//! tagged with a [`Where`]; [`resolve_spanned`] also gives the macro the span
//! of the offending part of a constraint expression written as tokens.
//!
//! ```
//! # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/panda.urdf");
//! # let model = kinodyn_model::Model::from_urdf_file(path).unwrap();
//! use kinodyn_codegen::error::Where;
//! use kinodyn_codegen::options::{Declared, Options, resolve};
//! use kinodyn_codegen::robot::RobotSpec;
//! let mut options = Options::new(RobotSpec::new("Panda", "panda_hand_tcpp"));
//! options.constraints.push(Declared::text("elbow", r#"pos("panda_link44").z"#));
//! let e = resolve(&model, "panda.urdf", &options).unwrap_err();
//! let at: Vec<Where> = e.defects.iter().map(|d| d.at).collect();
//! assert_eq!(at, [Where::ConstraintExpr(0), Where::EndEffector]);
//! ```

use std::fmt;

use kinodyn_model::Model;
use proc_macro2::Span;

use crate::constraint::{CExpr, Constraint};
use crate::control::{ControlSpec, Law};
use crate::error::{Defect, Error, Where};
use crate::robot::{RobotSpec, check};
use crate::task::TaskKind;
use crate::text;

/// The options as written.
#[derive(Clone, Debug)]
pub struct Options {
    /// Name, end effector, gravity, functions and operation limit; its
    /// `control` is ignored (it is built from the three fields below).
    pub spec: RobotSpec,
    /// The task (`None`: pose, when any of the three is given).
    pub task: Option<TaskKind>,
    /// The constraints, in declaration (priority) order.
    pub constraints: Vec<Declared>,
    /// The control laws.
    pub laws: Vec<Law>,
}

impl Options {
    /// `spec` without task, constraints or laws.
    pub fn new(spec: RobotSpec) -> Options {
        Options {
            spec,
            task: None,
            constraints: Vec::new(),
            laws: Vec::new(),
        }
    }

    /// True when the task-space part is asked for (any of task,
    /// constraints, laws).
    pub fn has_control(&self) -> bool {
        self.task.is_some() || !self.constraints.is_empty() || !self.laws.is_empty()
    }
}

/// One declared constraint, `name = expr`.
#[derive(Clone, Debug)]
pub struct Declared {
    /// Its name (checked: an identifier, unique).
    pub name: String,
    /// Its expression.
    pub expr: Written,
}

impl Declared {
    /// A constraint whose expression is text (the Builder).
    pub fn text(name: &str, expr: &str) -> Declared {
        Declared {
            name: name.to_string(),
            expr: Written::Text(expr.to_string()),
        }
    }
}

/// A constraint expression as written.
#[derive(Clone)]
pub enum Written {
    /// Tokens with their spans (the macro).
    Tokens(syn::Expr),
    /// Text, parsed as a Rust expression (the Builder).
    Text(String),
}

impl fmt::Debug for Written {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Written::Tokens(e) => write!(
                f,
                "Tokens({:?})",
                quote::ToTokens::to_token_stream(e).to_string()
            ),
            Written::Text(t) => write!(f, "Text({t:?})"),
        }
    }
}

/// An [`Error`] with the span of each defect when one is known (the
/// offending part of a constraint expression written as tokens), in the
/// same order as `error.defects`. The spans are kept apart so that
/// [`Error`] stays `Send` and `Sync`.
pub struct Spanned {
    /// The defects.
    pub error: Error,
    /// `spans[i]`: where in the tokens `error.defects[i]` is, if known.
    pub spans: Vec<Option<Span>>,
}

/// Checks `options` against `model` (`file`: the URDF as the user named
/// it): the spec, or every defect.
pub fn resolve(model: &Model, file: &str, options: &Options) -> Result<RobotSpec, Error> {
    resolve_spanned(model, file, options).map_err(|s| s.error)
}

/// As [`resolve`], with the spans of the defects found in tokens.
pub fn resolve_spanned(model: &Model, file: &str, options: &Options) -> Result<RobotSpec, Spanned> {
    let mut defects: Vec<(Defect, Option<Span>)> = Vec::new();
    let mut spec = options.spec.clone();
    spec.control = None;
    // The declaration index of each constraint of the spec.
    let mut kept: Vec<usize> = Vec::new();
    if options.has_control() {
        let mut constraints: Vec<Constraint> = Vec::new();
        for (i, declared) in options.constraints.iter().enumerate() {
            let name = &declared.name;
            if let Err(message) = text::ident(name, "constraint name") {
                defects.push((Defect::new(Where::ConstraintName(i), message), None));
                continue;
            }
            if constraints.iter().any(|c| c.name == *name) {
                let message = format!(
                    "duplicate constraint name `{name}`: an earlier `constraint({name} = …)` \
                     already declares it; give each constraint its own name"
                );
                defects.push((Defect::new(Where::ConstraintName(i), message), None));
                continue;
            }
            let parsed = match &declared.expr {
                Written::Tokens(expr) => Constraint::parse(name, expr, model)
                    .map_err(|e| (format!("constraint `{name}`: {}", e.message), Some(e.span))),
                // `parse_str` names the constraint itself; its spans are not the user's.
                Written::Text(text) => {
                    Constraint::parse_str(name, text, model).map_err(|e| (e.message, None))
                }
            };
            let constraint = parsed.unwrap_or_else(|(message, span)| {
                defects.push((Defect::new(Where::ConstraintExpr(i), message), span));
                // A stand-in, so that it still counts in `r ≤ n − m`.
                Constraint {
                    name: name.clone(),
                    expr: CExpr::Num(0.0),
                    text: String::new(),
                    span: Span::call_site(),
                }
            });
            constraints.push(constraint);
            kept.push(i);
        }
        spec.control = Some(ControlSpec {
            task: options.task.unwrap_or(TaskKind::Pose),
            constraints,
            laws: options.laws.clone(),
        });
    }
    for mut defect in check(model, &spec, file) {
        if let Where::Constraint(k) = defect.at {
            defect.at = Where::Constraint(kept[k]);
        }
        defects.push((defect, None));
    }
    if defects.is_empty() {
        return Ok(spec);
    }
    let (defects, spans) = defects.into_iter().unzip();
    Err(Spanned {
        error: Error::new(file, defects),
        spans,
    })
}
