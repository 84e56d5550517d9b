//! `kinodyn gen URDF --ee LINK [--name Name] [--gravity x,y,z] [--functions ...] [--scalar f32] [--batch L] [--emission looped] [--no-std] [--task
//! position|pose] [--constraint NAME=EXPR]... [--control LIST] [--max-ops N] [--joint-order ORDER] [-o FILE.rs]`.

use std::path::Path;

use kinodyn_codegen::control::Law;
use kinodyn_codegen::error::{Error, Where};
use kinodyn_codegen::functions::Kind;
use kinodyn_codegen::options::{Declared, Options as Declarations, resolve};
use kinodyn_codegen::robot::{RobotSpec, Scalar, UrdfEmbed, generate};
use kinodyn_codegen::task::TaskKind;

use crate::error::{CliError, Result};
use crate::robot::ConstraintArg;
use crate::{fsio, output, robot};

/// Options of the command.
pub struct Options<'a> {
    /// The URDF.
    pub urdf: &'a Path,
    /// The end-effector link.
    pub ee: &'a str,
    /// The type name (default: the robot's name in UpperCamelCase).
    pub name: Option<&'a str>,
    /// Gravity baked into the dynamics (default: the model's, 0, 0, −9.81).
    pub gravity: Option<[f64; 3]>,
    /// The functions (default: `Kind::defaults()`, all but the derivatives and the regressors).
    pub functions: Option<&'a [Kind]>,
    /// The number type of the generated code.
    pub scalar: Scalar,
    /// Lanes of the `_batch` functions, if any.
    pub batch: Option<usize>,
    /// `--base`, when given.
    pub base: Option<kinodyn_codegen::model::BaseKind>,
    /// `--emission`.
    pub emission: kinodyn_codegen::robot::Emission,
    /// Without the trait impls, for a `#![no_std]` crate.
    pub no_std: bool,
    /// The end-effector task of the control laws (`None`: pose when any
    /// of task, constraints, laws is given).
    pub task: Option<TaskKind>,
    /// Declared constraint functions, in priority order.
    pub constraints: &'a [ConstraintArg],
    /// The control laws.
    pub laws: &'a [Law],
    /// The largest operation count of one function.
    pub max_ops: usize,
    /// `--joint-order`, when given.
    pub joint_order: Option<&'a robot::JointOrderArg>,
    /// Output file; stdout when `None` or `-`.
    pub output: Option<&'a Path>,
}

/// Runs the command.
pub fn run(opts: &Options) -> Result<()> {
    let output = opts.output.filter(|p| *p != Path::new("-"));
    if let Some(p) = output {
        fsio::refuse_input_as_output(p, &[opts.urdf])?;
    }
    let loaded = robot::load_ordered(opts.urdf, opts.joint_order)?;
    robot::end_effector(&loaded.model, opts.ee)?;
    let name = match opts.name {
        Some(n) => n.to_string(),
        None => kinodyn_codegen::robot::type_name(&loaded.model.name),
    };
    let mut spec = RobotSpec::new(&name, opts.ee);
    spec.gravity = opts.gravity;
    spec.max_ops = opts.max_ops;
    spec.scalar = opts.scalar;
    spec.batch = opts.batch;
    spec.base = opts.base;
    spec.emission = opts.emission;
    spec.no_std = opts.no_std;
    if let Some(kinds) = opts.functions {
        spec.functions = kinds.to_vec();
    }
    // The task-space options are checked against the model by codegen, as
    // the macro's and the Builder's are.
    let mut declared = Declarations::new(spec);
    declared.task = opts.task;
    declared.constraints = opts
        .constraints
        .iter()
        .map(|c| Declared::text(&c.name, &c.expr))
        .collect();
    declared.laws = opts.laws.to_vec();
    let file = loaded.model.source.path.clone();
    let spec = resolve(&loaded.model, &file, &declared).map_err(|e| flag_error(e, opts))?;
    let code = generate(&loaded.model, &spec, &UrdfEmbed::Inline(loaded.text))?;
    let text = code.to_file();
    match output {
        None => output::write(text.as_bytes()),
        Some(p) => {
            // Checked again: the input may have been linked there meanwhile.
            fsio::refuse_input_as_output(p, &[opts.urdf])?;
            fsio::write_atomic(p, text.as_bytes())
        }
    }
}

/// The defects of the options as one line: each defect of a task-space
/// option names its flag and value (`invalid value 'VALUE' for '--constraint
/// <NAME=EXPR>': FILE: …`, as clap words a value it refuses), several are
/// joined by `; `. Without such a defect, the model's error as before.
fn flag_error(e: Error, opts: &Options) -> CliError {
    let flag = |at: Where| -> Option<String> {
        let task = || match opts.task {
            Some(kind) => format!("invalid value '{}' for '--task <TASK>'", kind.name()),
            None => "'--task <TASK>' (default pose)".to_string(),
        };
        match at {
            Where::Task => Some(task()),
            Where::Constraint(i) | Where::ConstraintName(i) | Where::ConstraintExpr(i) => opts
                .constraints
                .get(i)
                .map(|c| format!("invalid value '{}' for '--constraint <NAME=EXPR>'", c.given)),
            Where::Batch => opts
                .batch
                .map(|l| format!("invalid value '{l}' for '--batch <L>'")),
            Where::Control => Some(match opts.laws.len() {
                0 => "'--control <LIST>'".to_string(),
                _ => {
                    let laws: Vec<&str> = opts.laws.iter().map(|l| l.name()).collect();
                    format!("invalid value '{}' for '--control <LIST>'", laws.join(","))
                }
            }),
            _ => None,
        }
    };
    if e.defects.iter().all(|d| flag(d.at).is_none()) {
        return e.into_model_error().into();
    }
    let lines: Vec<String> = e
        .defects
        .iter()
        .map(|d| {
            let line = Error::new(e.file.clone(), vec![d.clone()]).to_string();
            match flag(d.at) {
                Some(flag) => format!("{flag}: {line}"),
                None => line,
            }
        })
        .collect();
    CliError::new(lines.join("; "))
}
