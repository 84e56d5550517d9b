//! `kinodyn check URDF --ee LINK [--samples N] [--seed S] [--tolerance T]
//! [--joint-order ORDER] [--base fixed|floating|planar]`:
//! the generated code, compiled, against the reference on random samples.
//! On a floating or planar base the program runs `kinodyn::check_nq` on the
//! functions the generator serves there (q of nq entries).
//!
//! The comparison runs inside the compiled scratch program
//! (`kinodyn::check::check` on the generated robot), so it is exactly the
//! harness a user crate runs; the table is its [`kinodyn::Report`].

use std::path::Path;

use crate::error::Result;
use crate::robot;
use crate::scratch::Program;

/// The largest `--samples`.
pub const MAX_SAMPLES: usize = 10_000_000;

/// Memory the samples of the harness may take (a robot with many DoFs gets
/// fewer than [`MAX_SAMPLES`]).
const MAX_SAMPLE_BYTES: usize = 1 << 30;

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
    /// `--joint-order`, when given.
    pub joint_order: Option<&'a robot::JointOrderArg>,
    /// `--base`, when given.
    pub base: Option<kinodyn_model::BaseKind>,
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
    if samples > MAX_SAMPLES {
        crate::fail!("--samples {samples} is more than the maximum, {MAX_SAMPLES}");
    }
    let loaded = robot::load_ordered(opts.urdf, opts.joint_order)?;
    let model = &robot::with_base(loaded.model, opts.base)?;
    robot::end_effector(model, opts.ee)?;
    let base = if model.base.kind.is_moving() {
        format!(" on {}", robot::base_phrase(model.base.kind))
    } else {
        String::new()
    };
    // The harness keeps q, q̇, q̈ and τ of every sample: nq + 3 · nv f64
    // (4 · n on a fixed base).
    let numbers = model.nq() + 3 * model.nv();
    let most = (MAX_SAMPLE_BYTES / (8 * numbers.max(4))).min(MAX_SAMPLES);
    if samples > most {
        let each = if model.base.kind.is_moving() {
            format!("{} + 3 x {}", model.nq(), model.nv())
        } else {
            format!("4 x {}", model.dof())
        };
        crate::fail!(
            "--samples {samples} is more than the maximum for a robot of {} DoFs{base}, {most} (the samples take {each} numbers each, at most {} MiB in all)",
            model.dof(),
            MAX_SAMPLE_BYTES >> 20
        );
    }
    let mut program = Program::build(model, &loaded.text, opts.ee, opts.verbose)?;
    let (passed, table) = program.check(samples, opts.seed, opts.tolerance)?;
    let mut out = crate::output::Text::default();
    out.line(format!(
        "{}: robot \"{}\", {} DoF{base}, end effector \"{}\": generated code vs reference, seed {}",
        opts.urdf.display(),
        model.name,
        model.dof(),
        opts.ee,
        opts.seed
    ));
    out.0.push_str(&table);
    out.line(if passed {
        "passed"
    } else {
        "FAILED: out of tolerance"
    });
    out.flush()?;
    Ok(passed)
}
