//! `kinodyn`: inspect a URDF, evaluate its kinematics and dynamics, generate
//! unrolled Rust for it, check and measure the generated code.
//!
//! Every failure is one line `error: ...` on stderr and exit status 2 (a
//! check out of tolerance exits with 1). See `cli/README.md`.

mod check;
mod child;
mod error;
mod eval;
mod fsio;
mod generate;
mod identify;
mod inertial;
mod info;
mod input;
mod output;
mod robot;
mod scratch;
mod stats;

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::OnceLock;
use std::time::Duration;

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
    /// The largest URDF or JSON input read, in bytes (a larger one is refused unread).
    #[arg(long, global = true, value_name = "N", default_value_t = DEFAULT_MAX_INPUT_BYTES)]
    max_input_bytes: u64,
    /// The most DoFs `eval` accepts (the reference engine builds n × n matrices); `identify`
    /// takes at most 64 and this.
    #[arg(long, global = true, value_name = "N", default_value_t = DEFAULT_MAX_DOF)]
    max_dof: usize,
    /// The most numbers `eval` prints: samples × (8n² + 15n + 21 + 10nB) for n DoFs and B moving
    /// bodies (the regressor); on a floating or planar base samples × (8nv² + 15nv + 21).
    #[arg(long, global = true, value_name = "N", default_value_t = DEFAULT_MAX_OUTPUT_VALUES)]
    max_output_values: u64,
    /// Seconds the cargo build of generated code may take before it is stopped.
    #[arg(long, global = true, value_name = "SECS", default_value_t = 900.0, value_parser = parse_seconds)]
    build_timeout: f64,
    /// Seconds a compiled generated program may run before it is killed.
    #[arg(long, global = true, value_name = "SECS", default_value_t = 300.0, value_parser = parse_seconds)]
    run_timeout: f64,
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
        /// The base, as Pinocchio's root_joint: fixed, floating (q = [x, y, z, qx, qy, qz, qw,
        /// joints], v = [v, ω, joints] in the base frame) or planar (q = [x, y, θ, joints])
        /// [default: the URDF's].
        #[arg(long, value_name = "BASE", value_parser = robot::parse_base)]
        base: Option<kinodyn_codegen::model::BaseKind>,
    },
    /// Evaluate pose, Jacobian, J̇q̇, H, C, g, τ, forward dynamics, the derivatives, the
    /// regressor, the centre of mass and the centroidal map on the samples of a JSON file; print
    /// JSON.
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
        /// The order of the DoFs, of every vector and matrix index: document (the URDF's:
        /// depth-first, children in <joint> order; the default), pinocchio (depth-first,
        /// children by joint name), or every DoF's name once, comma-separated.
        #[arg(long, value_name = "ORDER", value_parser = robot::parse_joint_order)]
        joint_order: Option<robot::JointOrderArg>,
        /// The base, as Pinocchio's root_joint: fixed, floating (q = [x, y, z, qx, qy, qz, qw,
        /// joints], qd, qdd, tau = [v, ω, joints] in the base frame) or planar (q = [x, y, θ,
        /// joints], qd = [vx, vy, ω, joints]) [default: the URDF's]; on a moving base the
        /// derivatives and the regressor are left out.
        #[arg(long, value_name = "BASE", value_parser = robot::parse_base)]
        base: Option<kinodyn_codegen::model::BaseKind>,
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
        /// Comma-separated functions or groups [default: all but the derivatives and the
        /// regressors]: fk, jacobian, fk_jacobian, jdot_qd, mass_matrix, coriolis, gravity,
        /// inverse_dynamics, nonlinear_effects, forward_dynamics, kinetic_energy,
        /// potential_energy, gravity_derivatives, inverse_dynamics_derivatives,
        /// inverse_mass_matrix, forward_dynamics_derivatives, regressor, base_regressor,
        /// adaptive_regressor, center_of_mass, centroidal_map; kinematics, dynamics, energy,
        /// derivatives, identification, centroidal (the default on a floating or planar base).
        #[arg(long, value_name = "LIST", value_parser = robot::parse_functions)]
        functions: Option<robot::FunctionList>,
        /// The number type of every argument, constant, operation and result: f64, f32
        /// (constants rounded once, kinodyn::math::sin_cos_f32) or generic (every function
        /// generic over T: kinodyn::Real).
        #[arg(long, value_name = "TYPE", default_value = "f64", value_parser = robot::parse_scalar)]
        scalar: kinodyn_codegen::robot::Scalar,
        /// Also every function as <function>_batch, L configurations per call in SIMD lanes
        /// (1 to 16; arguments and results get a trailing lane index).
        #[arg(long, value_name = "L")]
        batch: Option<usize>,
        /// The base, as Pinocchio's root_joint: fixed, floating (q = [x, y, z, qx, qy, qz, qw,
        /// joints], v = [v, ω, joints] in the base frame) or planar (q = [x, y, θ, joints])
        /// [default: the URDF's].
        #[arg(long, value_name = "BASE", value_parser = robot::parse_base)]
        base: Option<kinodyn_codegen::model::BaseKind>,
        /// Straight-line or looped code: auto (unrolled, looped instead of refused above
        /// --max-ops), unrolled, or looped (every function with a looped form:
        /// the dynamics but the energies, the derivatives, the regressors and
        /// centroidal_map; fixed base, f64).
        #[arg(long, value_name = "HOW", default_value = "auto", value_parser = robot::parse_emission)]
        emission: kinodyn_codegen::robot::Emission,
        /// Code for a #![no_std] crate (kinodyn without its std feature): the inherent
        /// functions and constants only, no kinodyn::Robot impl.
        #[arg(long)]
        no_std: bool,
        /// The end-effector task of the control laws: position (m = 3 rows) or pose (m = 6)
        /// [default: pose, when --constraint or --control is given]. Any of --task,
        /// --constraint, --control also adds task, task_jacobian and task_jdot_qd.
        #[arg(long, value_name = "TASK", value_parser = robot::parse_task)]
        task: Option<kinodyn_codegen::task::TaskKind>,
        /// A constraint function x_c = f_c(q) appended to the task, as the macro's
        /// constraint(NAME = EXPR); repeatable, in priority order, at most n − m. EXPR: q[i],
        /// joint("name"), pos("link").x/.y/.z, rot("link")[i][j], distance("link", [x, y, z]),
        /// joint_limits(), manipulability(), numbers, + - * /, powi, sqrt, sin, cos.
        #[arg(long = "constraint", value_name = "NAME=EXPR", value_parser = robot::parse_constraint)]
        constraints: Vec<robot::ConstraintArg>,
        /// Comma-separated control laws, or all: clik_transpose, clik, task_priority, clik2,
        /// computed_torque, decoupling, slotine_li, operational_space.
        #[arg(long, value_name = "LIST", value_parser = robot::parse_laws)]
        control: Option<robot::LawList>,
        /// The largest operation count of one generated function; larger ones are refused
        /// (rustc needs about a millisecond per operation).
        #[arg(long, value_name = "N", default_value_t = kinodyn_codegen::robot::DEFAULT_MAX_OPS)]
        max_ops: usize,
        /// The order of the DoFs, of every vector and matrix index: document (the URDF's:
        /// depth-first, children in <joint> order; the default), pinocchio (depth-first,
        /// children by joint name), or every DoF's name once, comma-separated.
        #[arg(long, value_name = "ORDER", value_parser = robot::parse_joint_order)]
        joint_order: Option<robot::JointOrderArg>,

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
        /// The order of the DoFs, of every vector and matrix index: document (the URDF's:
        /// depth-first, children in <joint> order; the default), pinocchio (depth-first,
        /// children by joint name), or every DoF's name once, comma-separated.
        #[arg(long, value_name = "ORDER", value_parser = robot::parse_joint_order)]
        joint_order: Option<robot::JointOrderArg>,
        /// The base, as Pinocchio's root_joint: fixed, floating (q = [x, y, z, qx, qy, qz, qw,
        /// joints], v = [v, ω, joints] in the base frame) or planar (q = [x, y, θ, joints])
        /// [default: the URDF's].
        #[arg(long, value_name = "BASE", value_parser = robot::parse_base)]
        base: Option<kinodyn_codegen::model::BaseKind>,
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
        /// Comma-separated functions or groups [default: all but the derivatives and the regressors] (as for `gen`).
        #[arg(long, value_name = "LIST", value_parser = robot::parse_functions)]
        functions: Option<robot::FunctionList>,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// The base, as Pinocchio's root_joint: fixed, floating (q = [x, y, z, qx, qy, qz, qw,
        /// joints], v = [v, ω, joints] in the base frame) or planar (q = [x, y, θ, joints])
        /// [default: the URDF's].
        #[arg(long, value_name = "BASE", value_parser = robot::parse_base)]
        base: Option<kinodyn_codegen::model::BaseKind>,
    },
    /// Identify the base inertial parameters by least squares from measured torques; print
    /// JSON (estimates, standard deviations, residual, condition number).
    Identify {
        /// The robot description.
        urdf: PathBuf,
        /// The end-effector link (the generator needs one; it does not change the result).
        #[arg(long, value_name = "LINK")]
        ee: String,
        /// {"joint_names": [...] (optional), "gravity": [x, y, z] (optional), "samples":
        /// [{"q", "qd", "qdd", "tau"}]}, tau the measured joint torques; `-` reads stdin.
        #[arg(long, value_name = "FILE")]
        input: PathBuf,
        /// Also write the URDF with the inertial of every body whose 10 parameters the base
        /// parameters determine replaced by the estimate (never the URDF or the input).
        #[arg(short, long, value_name = "FILE.urdf")]
        output: Option<PathBuf>,
        /// The order of the DoFs, of every vector and matrix index: document (the URDF's:
        /// depth-first, children in <joint> order; the default), pinocchio (depth-first,
        /// children by joint name), or every DoF's name once, comma-separated.
        #[arg(long, value_name = "ORDER", value_parser = robot::parse_joint_order)]
        joint_order: Option<robot::JointOrderArg>,
        /// The base: only fixed (the regressor is fixed-base only; floating and planar are
        /// refused) [default: the URDF's].
        #[arg(long, value_name = "BASE", value_parser = robot::parse_base)]
        base: Option<kinodyn_codegen::model::BaseKind>,
    },
    /// The cache of compiled generated code (the scratch crates).
    Cache {
        #[command(subcommand)]
        action: CacheCmd,
    },
}

#[derive(Subcommand, Debug)]
enum CacheCmd {
    /// Remove every cached scratch crate, its program and the shared build directory.
    Clean,
}

/// Default of `--max-input-bytes`: 64 MiB.
const DEFAULT_MAX_INPUT_BYTES: u64 = 64 << 20;
/// Default of `--max-dof`.
const DEFAULT_MAX_DOF: usize = 1024;
/// Default of `--max-output-values`.
const DEFAULT_MAX_OUTPUT_VALUES: u64 = 100_000_000;

/// The resource limits of this run (global options).
#[derive(Clone, Debug)]
pub struct Limits {
    /// `--max-input-bytes`.
    pub max_input_bytes: u64,
    /// `--max-dof`.
    pub max_dof: usize,
    /// `--max-output-values`.
    pub max_output_values: u64,
    /// `--build-timeout`.
    pub build_timeout: Duration,
    /// `--run-timeout`.
    pub run_timeout: Duration,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            max_input_bytes: DEFAULT_MAX_INPUT_BYTES,
            max_dof: DEFAULT_MAX_DOF,
            max_output_values: DEFAULT_MAX_OUTPUT_VALUES,
            build_timeout: Duration::from_secs(900),
            run_timeout: Duration::from_secs(300),
        }
    }
}

static LIMITS: OnceLock<Limits> = OnceLock::new();

/// The limits of this run (the defaults until the command line is parsed).
pub fn limits() -> &'static Limits {
    LIMITS.get_or_init(Limits::default)
}

/// A positive, finite number of seconds (clap value parser).
fn parse_seconds(text: &str) -> std::result::Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(x) if x.is_finite() && x > 0.0 && x <= 1e9 => Ok(x),
        _ => Err(format!(
            "\"{text}\" is not a number of seconds (more than 0, at most 1e9)"
        )),
    }
}

fn main() -> ExitCode {
    // Before any file is opened (see `output`).
    output::init();
    std::panic::set_hook(Box::new(|info| {
        let message = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "panic".to_string());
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
    let _ = LIMITS.set(Limits {
        max_input_bytes: cli.max_input_bytes,
        max_dof: cli.max_dof,
        max_output_values: cli.max_output_values,
        build_timeout: Duration::from_secs_f64(cli.build_timeout),
        run_timeout: Duration::from_secs_f64(cli.run_timeout),
    });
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
        Cmd::Info { urdf, base } => info::run(urdf, *base)?,
        Cmd::Eval {
            urdf,
            ee,
            input,
            engine,
            joint_order,
            base,
        } => eval::run(&eval::Options {
            urdf,
            ee,
            input,
            engine: *engine,
            joint_order: joint_order.as_ref(),
            base: *base,
            verbose,
        })?,
        Cmd::Gen {
            urdf,
            ee,
            name,
            gravity,
            functions,
            scalar,
            batch,
            base,
            emission,
            no_std,
            task,
            constraints,
            control,
            max_ops,
            joint_order,
            output,
        } => generate::run(&generate::Options {
            urdf,
            ee,
            name: name.as_deref(),
            gravity: *gravity,
            functions: functions.as_ref().map(|f| f.0.as_slice()),
            scalar: *scalar,
            batch: *batch,
            base: *base,
            emission: *emission,
            no_std: *no_std,
            task: *task,
            constraints,
            laws: control.as_ref().map_or(&[], |l| l.0.as_slice()),
            max_ops: *max_ops,
            joint_order: joint_order.as_ref(),
            output: output.as_deref(),
        })?,
        Cmd::Check {
            urdf,
            ee,
            samples,
            seed,
            tolerance,
            joint_order,
            base,
        } => {
            let passed = check::run(&check::Options {
                urdf,
                ee,
                samples: *samples,
                seed: *seed,
                tolerance: *tolerance,
                joint_order: joint_order.as_ref(),
                base: *base,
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
            base,
        } => stats::run(&stats::Options {
            urdf,
            ee,
            gravity: *gravity,
            functions: functions.as_ref().map(|f| f.0.as_slice()),
            json: *json,
            base: *base,
        })?,
        Cmd::Identify {
            urdf,
            ee,
            input,
            output,
            joint_order,
            base,
        } => identify::run(&identify::Options {
            urdf,
            ee,
            input,
            output: output.as_deref(),
            joint_order: joint_order.as_ref(),
            base: *base,
        })?,
        Cmd::Cache {
            action: CacheCmd::Clean,
        } => output::write(scratch::clean()?.as_bytes())?,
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
                "error: a command is required: info, eval, gen, check, stats, identify or cache (see 'kinodyn --help')"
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
    output::write(format!("{text}\n").as_bytes())
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    /// `gen --help` names every function and group of the registry.
    #[test]
    fn help_names_every_registered_function() {
        let mut cli = super::Cli::command();
        let gen_help = cli
            .find_subcommand_mut("gen")
            .expect("gen")
            .render_long_help()
            .to_string();
        let names = kinodyn_codegen::functions::Kind::ALL.map(|k| k.name());
        let groups = kinodyn_codegen::registry::Group::ALL.map(|g| g.name());
        for name in names.iter().chain(&groups) {
            assert!(gen_help.contains(name), "`kinodyn gen --help` lacks {name}");
        }
    }

    /// `gen --help` names every control law and task.
    #[test]
    fn help_names_every_law_and_task() {
        let mut cli = super::Cli::command();
        let gen_help = cli
            .find_subcommand_mut("gen")
            .expect("gen")
            .render_long_help()
            .to_string();
        let laws = kinodyn_codegen::control::Law::ALL.map(|l| l.name());
        let tasks = crate::robot::TASKS.map(|t| t.name());
        for name in laws.iter().chain(&tasks) {
            assert!(gen_help.contains(name), "`kinodyn gen --help` lacks {name}");
        }
    }
}
