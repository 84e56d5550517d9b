//! `kinodyn gen URDF --ee LINK [--name Name] [--gravity x,y,z] [--functions ...] [--max-ops N] [-o FILE.rs]`.

use std::path::Path;

use kinodyn_codegen::functions::Kind;
use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};

use crate::error::Result;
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
    /// The functions (default: all).
    pub functions: Option<&'a [Kind]>,
    /// The largest operation count of one function.
    pub max_ops: usize,
    /// Output file; stdout when `None` or `-`.
    pub output: Option<&'a Path>,
}

/// Runs the command.
pub fn run(opts: &Options) -> Result<()> {
    let output = opts.output.filter(|p| *p != Path::new("-"));
    if let Some(p) = output {
        fsio::refuse_input_as_output(p, &[opts.urdf])?;
    }
    let loaded = robot::load(opts.urdf)?;
    robot::end_effector(&loaded.model, opts.ee)?;
    let name = match opts.name {
        Some(n) => n.to_string(),
        None => kinodyn_codegen::robot::type_name(&loaded.model.name),
    };
    let mut spec = RobotSpec::new(&name, opts.ee);
    spec.gravity = opts.gravity;
    spec.max_ops = opts.max_ops;
    if let Some(kinds) = opts.functions {
        spec.functions = kinds.to_vec();
    }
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
