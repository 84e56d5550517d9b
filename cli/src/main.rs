//! `kinodyn`: inspect a URDF, evaluate its kinematics and dynamics, generate
//! unrolled Rust for it, check and measure the generated code.
//!
//! Every failure is one line `error: ...` on stderr and exit status 2 (a
//! check out of tolerance exits with 1). See `cli/README.md`.

mod check;
mod error;
mod eval;
mod generate;
mod info;
mod input;
mod robot;
mod scratch;
mod stats;

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::error::{CliError, Result};

/// Exit status of bad input and every other failure.
const EXIT_ERROR: u8 = 2;

/// kinodyn: URDF → unrolled, simplified Rust for kinematics and dynamics, checked
/// against a generic numeric reference.
#[derive(Parser, Debug)]
#[command(name = "kinodyn", version, max_term_width = 100)]
struct Cli {
    /// On failures of the generated engine, show cargo's output; report the scratch crate used.
    #[arg(short, long, global = true)]
    verbose: bool,
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Subcommand, Debug)]
enum Cmd {
    /// The model as JSON: name, DoF, joints (type, limits, mimic) in model order, links,
    /// fixed joints, root link.
    Info {
        /// The robot description.
        urdf: PathBuf,
    },
    /// Evaluate pose, Jacobian, J̇q̇, H, C, g, τ (and forward dynamics) on the samples of a JSON
    /// file; print JSON.
    Eval {
        /// The robot description.
        urdf: PathBuf,
        /// The end-effector link (any link, also one behind fixed joints).
        #[arg(long, value_name = "LINK")]
        ee: String,
        /// {"joint_names": [...] (optional), "gravity": [x, y, z] (optional), "samples":
        /// [{"q", "qd", "qdd", "tau" (optional)}]}; `-` reads stdin.
        #[arg(long, value_name = "FILE")]
        input: PathBuf,
        /// `reference`: the generic numeric reference; `generated`: the generated code,
        /// compiled (cached per robot and gravity).
        #[arg(long, value_enum, default_value = "reference")]
        engine: eval::Engine,
    },
    /// Write the generated Rust source of a robot: a standalone file for any crate that
    /// depends on `kinodyn`.
    Gen {
        /// The robot description.
        urdf: PathBuf,
        /// The end-effector link.
        #[arg(long, value_name = "LINK")]
        ee: String,
        /// The type name [default: the robot's name in UpperCamelCase].
        #[arg(long, value_parser = robot::parse_type_name)]
        name: Option<String>,
        /// Gravity in the root frame, baked into the dynamics [default: 0,0,-9.81].
        #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, value_parser = robot::parse_gravity)]
        gravity: Option<[f64; 3]>,
        /// Comma-separated functions [default: all]: fk, jacobian, fk_jacobian, jdot_qd,
        /// mass_matrix, coriolis, gravity, inverse_dynamics, nonlinear_effects, forward_dynamics.
        #[arg(long, value_name = "LIST", value_parser = robot::parse_functions)]
        functions: Option<robot::FunctionList>,
        /// The largest operation count of one generated function; larger ones are refused
        /// (rustc needs about a millisecond per operation).
        #[arg(long, value_name = "N", default_value_t = kinodyn_codegen::robot::DEFAULT_MAX_OPS)]
        max_ops: usize,
        /// Output file; stdout when absent or `-`.
        #[arg(short, long, value_name = "FILE.rs")]
        output: Option<PathBuf>,
    },
    /// Check the generated code (compiled) against the reference on random samples; exit 0
    /// within tolerance, 1 out of it.
    Check {
        /// The robot description.
        urdf: PathBuf,
        /// The end-effector link.
        #[arg(long, value_name = "LINK")]
        ee: String,
        /// Number of random samples.
        #[arg(long, default_value_t = 1000)]
        samples: usize,
        /// Seed of the random samples.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Largest error per quantity: |generated − reference| / max(1, |reference|).
        #[arg(long, default_value_t = 1e-10)]
        tolerance: f64,
    },
    /// Operation counts (add, mul, div, sqrt, sin_cos) and emitted lines of each generated
    /// function, and the generation time.
    Stats {
        /// The robot description.
        urdf: PathBuf,
        /// The end-effector link.
        #[arg(long, value_name = "LINK")]
        ee: String,
        /// Gravity in the root frame [default: 0,0,-9.81].
        #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, value_parser = robot::parse_gravity)]
        gravity: Option<[f64; 3]>,
        /// Comma-separated functions [default: all].
        #[arg(long, value_name = "LIST", value_parser = robot::parse_functions)]
        functions: Option<robot::FunctionList>,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
}

fn main() -> ExitCode {
    std::panic::set_hook(Box::new(|info| {
        let message = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "panic".to_string());
        // `kinodyn stats … | head`: the reader went away; that is not an error.
        if message.starts_with("failed printing to stdout") && message.contains("Broken pipe") {
            std::process::exit(0);
        }
        let place = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        let line = CliError::new(format!(
            "internal error (a bug in kinodyn, please report it): {message}{place}"
        ));
        eprintln!("error: {line}");
    }));
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return usage_error(&e),
    };
    let verbose = cli.verbose;
    match std::panic::catch_unwind(move || run(cli)) {
        Ok(Ok(code)) => code,
        Ok(Err(e)) => {
            if let Some(detail) = &e.detail {
                eprintln!("{}", detail.trim_end());
            }
            let _ = verbose;
            eprintln!("error: {e}");
            ExitCode::from(EXIT_ERROR)
        }
        // The hook printed the one-line message.
        Err(_) => ExitCode::from(EXIT_ERROR),
    }
}

fn run(cli: Cli) -> Result<ExitCode> {
    let verbose = cli.verbose;
    match &cli.command {
        Cmd::Info { urdf } => info::run(urdf)?,
        Cmd::Eval {
            urdf,
            ee,
            input,
            engine,
        } => eval::run(&eval::Options {
            urdf,
            ee,
            input,
            engine: *engine,
            verbose,
        })?,
        Cmd::Gen {
            urdf,
            ee,
            name,
            gravity,
            functions,
            max_ops,
            output,
        } => generate::run(&generate::Options {
            urdf,
            ee,
            name: name.as_deref(),
            gravity: *gravity,
            functions: functions.as_ref().map(|f| f.0.as_slice()),
            max_ops: *max_ops,
            output: output.as_deref(),
        })?,
        Cmd::Check {
            urdf,
            ee,
            samples,
            seed,
            tolerance,
        } => {
            let passed = check::run(&check::Options {
                urdf,
                ee,
                samples: *samples,
                seed: *seed,
                tolerance: *tolerance,
                verbose,
            })?;
            if !passed {
                return Ok(ExitCode::from(1));
            }
        }
        Cmd::Stats {
            urdf,
            ee,
            gravity,
            functions,
            json,
        } => stats::run(&stats::Options {
            urdf,
            ee,
            gravity: *gravity,
            functions: functions.as_ref().map(|f| f.0.as_slice()),
            json: *json,
        })?,
    }
    Ok(ExitCode::SUCCESS)
}

/// clap's errors as one line (`--help` and `--version` print normally).
fn usage_error(e: &clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            eprintln!(
                "error: a command is required: info, eval, gen, check or stats (see 'kinodyn --help')"
            );
            return ExitCode::from(EXIT_ERROR);
        }
        _ => {}
    }
    eprintln!("{}", one_line(&e.render().to_string()));
    ExitCode::from(EXIT_ERROR)
}

/// `error: ...` lines, tips and the usage of a clap message folded into one line.
fn one_line(rendered: &str) -> String {
    let mut message = Vec::new();
    let mut usage = None;
    for line in rendered.lines().map(str::trim).filter(|l| !l.is_empty()) {
        if let Some(u) = line.strip_prefix("Usage: ") {
            usage = Some(u.to_string());
        } else if line.starts_with("For more information") {
            continue;
        } else {
            message.push(line.to_string());
        }
    }
    let mut out = message.join(" ");
    if !out.starts_with("error:") {
        out.insert_str(0, "error: ");
    }
    if let Some(u) = usage {
        out.push_str(&format!(" (usage: {u})"));
    }
    out
}

/// Pretty JSON on stdout.
fn print_json<T: serde::Serialize>(value: &T) -> Result<()> {
    let text = serde_json::to_string_pretty(value)
        .map_err(|e| CliError::new(format!("cannot serialise the output: {e}")))?;
    let mut out = std::io::stdout().lock();
    writeln!(out, "{text}")
        .and_then(|()| out.flush())
        .map_err(|e| CliError::new(format!("cannot write the output: {e}")))
}
