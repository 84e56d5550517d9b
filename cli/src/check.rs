//! `kinodyn check URDF --ee LINK [--samples N] [--seed S] [--tolerance T]`:
//! the generated code, compiled, against the reference on random samples.
//!
//! The comparison runs inside the compiled scratch program
//! (`kinodyn::check::check` on the generated robot), so it is exactly the
//! harness a user crate runs; the table is its [`kinodyn::Report`].

use std::path::Path;

use crate::error::Result;
use crate::robot;
use crate::scratch::Program;

/// Options of the command.
pub struct Options<'a> {
    /// The URDF.
    pub urdf: &'a Path,
    /// The end-effector link.
    pub ee: &'a str,
    /// Number of random samples.
    pub samples: usize,
    /// Seed of the samples.
    pub seed: u64,
    /// Largest error allowed per quantity.
    pub tolerance: f64,
    /// Show cargo's output on failures.
    pub verbose: bool,
}

/// Runs the command; `Ok(true)` when every quantity is within tolerance.
pub fn run(opts: &Options) -> Result<bool> {
    let samples = robot::positive("--samples", opts.samples)?;
    if !(opts.tolerance.is_finite() && opts.tolerance >= 0.0) {
        crate::fail!(
            "--tolerance must be a finite non-negative number, not {}",
            opts.tolerance
        );
    }
    let loaded = robot::load(opts.urdf)?;
    robot::end_effector(&loaded.model, opts.ee)?;
    let program = Program::build(&loaded.model, &loaded.text, opts.ee, opts.verbose)?;
    let (passed, table) = program.check(samples, opts.seed, opts.tolerance)?;
    let model = &loaded.model;
    println!(
        "{}: robot \"{}\", {} DoF, end effector \"{}\": generated code vs reference, seed {}",
        opts.urdf.display(),
        model.name,
        model.dof(),
        opts.ee,
        opts.seed
    );
    print!("{table}");
    println!(
        "{}",
        if passed {
            "passed"
        } else {
            "FAILED: out of tolerance"
        }
    );
    Ok(passed)
}
