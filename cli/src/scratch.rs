//! Compiling and running generated code: the scratch crate behind
//! `kinodyn eval --engine generated` and `kinodyn check`.
//!
//! # Design
//!
//! The generated file (`kinodyn gen --name ScratchRobot`, every function, the
//! requested gravity) goes into a tiny binary crate next to a fixed driver
//! (`cli/scratch/main.rs`) that evaluates it through `Robot::evaluate` or runs
//! the check harness. Its only dependencies are this workspace's runtime
//! crate (a path dependency) and serde_json.
//!
//! * Location: `$KINODYN_SCRATCH`, else `<workspace>/target/kinodyn-scratch`.
//!   Each crate lives in `<root>/<key>/`, `<key>` being a 64-bit content hash
//!   of the generated file, the driver, the manifest and the sources of the
//!   runtime and model crates; every crate shares `<root>/target` so the
//!   dependencies (nalgebra, …) are compiled once.
//! * Cache: after a successful release build the binary is copied to
//!   `<root>/<key>/<bin>`; when it exists cargo is not run at all. A file
//!   lock (`<root>/<key>.lock`) serialises concurrent builds of one crate.
//! * The workspace is the one this binary was built from
//!   (`env!("CARGO_MANIFEST_DIR")/..` at build time), or `$KINODYN_WORKSPACE`.
//!   An installed `kinodyn` whose checkout has moved needs that variable.
//! * cargo is `$CARGO` or `cargo` on the PATH; the workspace's `Cargo.lock` is
//!   copied in, so the versions are the workspace's and no registry access is
//!   needed when they are already downloaded.
//! * Failures (no cargo, a compile error, a crashing program) are one-line
//!   errors; `--verbose` also prints cargo's output.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use kinodyn_codegen::functions::Kind;
use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
use kinodyn_model::{Model, fnv1a64};
use serde_json::{Map, Value};

use crate::child;
use crate::error::{CliError, Result};
use crate::fail;
use crate::fsio::describe;
use crate::input::Sample;

/// The type name of the generated robot inside the scratch crate.
pub const TYPE_NAME: &str = "ScratchRobot";

/// The driver program.
const MAIN_RS: &str = include_str!("../scratch/main.rs");

/// The functions `eval` asks for (on a floating or planar base those of
/// them that it generates, [`Entry::moving_base`](kinodyn_codegen::registry::Entry)).
const EVAL_FUNCTIONS: [&str; 14] = [
    "fk",
    "jacobian",
    "jdot_qd",
    "mass_matrix",
    "coriolis",
    "gravity",
    "inverse_dynamics",
    "forward_dynamics",
    "gravity_derivatives",
    "inverse_dynamics_derivatives",
    "forward_dynamics_derivatives",
    "regressor",
    "center_of_mass",
    "centroidal_map",
];

/// Whether the generator builds the function `name` (a [`Kind`] name) on a
/// floating or planar base ([`Entry::moving_base`](kinodyn_codegen::registry::Entry)):
/// the scratch crate of a moving-base robot has only these, and `eval`
/// reports only these.
pub fn served_on_moving_base(name: &str) -> bool {
    Kind::from_name(name).is_some_and(|k| k.entry().moving_base)
}

/// Outputs of the generated functions for one sample: function name → its
/// outputs, each flattened row-major.
pub type Results = BTreeMap<String, Vec<Vec<f64>>>;

/// A compiled scratch program.
#[derive(Debug)]
pub struct Program {
    /// The executable.
    exe: PathBuf,
    /// The generated source (to rebuild a cached program that fails to start).
    robot_rs: String,
    /// Show progress and cargo's output.
    verbose: bool,
    /// Moving bodies of the robot (the regressor's column blocks), for the
    /// bound on the program's output.
    bodies: usize,
    /// A floating or planar base: only the functions
    /// [`served_on_moving_base`] are generated.
    moving: bool,
    /// Velocity coordinates (0 for a program made with
    /// [`Program::from_source`]: the length of the samples' `qd` then).
    nv: usize,
}

/// Number of crate directories kept in the scratch root; after a successful
/// build the least recently used ones beyond it are removed.
pub const MAX_CACHED_CRATES: usize = 32;

/// Bytes of a child's stderr kept for messages and `--verbose` (its last
/// 1 MiB, and its first quarter of that).
const KEEP_STDERR: usize = 1 << 20;

/// Above this many velocity coordinates the scratch crate leaves out the
/// quadratic functions without a looped form (the regressors) from the
/// start: the generator's threshold for looping the quadratic functions
/// that have one (`robot::LOOP_QUADRATIC_ABOVE_DOF`). Unrolled they exceed
/// `max_ops` on every robot of that size tried (a 50-joint chain's
/// unrolled H is 52k operations, its forward-dynamics derivatives far
/// more), and building their graphs only to refuse them takes minutes.
const NARROW_ABOVE_NV: usize = kinodyn_codegen::robot::LOOP_QUADRATIC_ABOVE_DOF;

/// The source file the scratch crate compiles: `kinodyn gen` output for
/// `model` (with its gravity), every function (the derivatives too; on a
/// floating or planar base every function it can serve; on a robot too large
/// for some, those linear in its size and those with a looped form), type
/// [`TYPE_NAME`]. A moving base given as an option (`--base`, a model of
/// `Model::with_base`) is the generator's base option, so that the
/// generated `model()` is this model too.
pub fn source(model: &Model, urdf_text: &str, ee: &str) -> Result<String> {
    let moving = model.base.kind.is_moving();
    let spec = RobotSpec {
        gravity: Some(model.gravity),
        functions: Kind::ALL
            .into_iter()
            .filter(|k| !moving || k.entry().moving_base)
            .collect(),
        base: crate::robot::base_option(model),
        ..RobotSpec::new(TYPE_NAME, ee)
    };
    let embed = UrdfEmbed::Inline(urdf_text.to_string());
    let mut spec = spec;
    // A robot too large for some functions gets what it can have: first the
    // functions linear in its size and those with a looped form, then
    // without each function still refused as too large, by name.
    let narrow = |functions: &mut Vec<Kind>| {
        functions.retain(|&k| {
            k.entry().size == kinodyn_codegen::registry::Size::Linear
                || kinodyn_codegen::looped::serves(k)
        });
    };
    let mut narrowed = model.nv() > NARROW_ABOVE_NV;
    if narrowed {
        narrow(&mut spec.functions);
    }
    let code = loop {
        match generate(model, &spec, &embed) {
            Err(e) if matches!(e.kind, kinodyn_model::ErrorKind::TooLarge { .. }) => {
                let what = e.kind.to_string();
                let named = spec
                    .functions
                    .iter()
                    .position(|k| what.contains(&format!("`{}`", k.name())));
                if !narrowed {
                    narrowed = true;
                    narrow(&mut spec.functions);
                } else if let Some(i) = named {
                    spec.functions.remove(i);
                } else {
                    return Err(e.into());
                }
            }
            other => break other?,
        }
    };
    Ok(code.to_file())
}

/// Values one sample's `eval` outputs hold for `nv` velocity coordinates
/// (the DoFs on a fixed base) and `bodies` moving bodies: pose, Jacobian,
/// J̇q̇, H, C, g, τ, forward dynamics, the centre of mass, the 6 × nv
/// centroidal map and the six derivative matrices (nv × nv; on a moving
/// base the reference engine gives them, the generated one where the
/// generator builds them: this is a bound), and on a fixed base (`moving`
/// false) the n × 10·bodies regressor: `8n² + 15n + 21 + 10nB` (moving:
/// `8nv² + 15nv + 21`).
pub fn values_per_sample(nv: usize, bodies: usize, moving: bool) -> u64 {
    let (n, b) = (nv as u64, bodies as u64);
    let common = 3 + 9 + 6 * n + 6 + 8 * n * n + 3 * n + 3 + 6 * n;
    if moving { common } else { common + 10 * n * b }
}

impl Program {
    /// Generates the code for `model` (its gravity baked in) and compiles it,
    /// or finds the cached build.
    pub fn build(model: &Model, urdf_text: &str, ee: &str, verbose: bool) -> Result<Program> {
        let mut program = Program::from_source(&source(model, urdf_text, ee)?, verbose)?;
        program.bodies = model.joints.len();
        program.moving = model.base.kind.is_moving();
        program.nv = model.nv();
        Ok(program)
    }

    /// Compiles `robot_rs` (a file defining [`TYPE_NAME`]) or finds the
    /// cached build (a robot without regressor, as far as the bound on its
    /// output goes: [`Program::build`] sets it).
    pub fn from_source(robot_rs: &str, verbose: bool) -> Result<Program> {
        let exe = compile(robot_rs, verbose)?;
        Ok(Program {
            exe,
            robot_rs: robot_rs.to_string(),
            verbose,
            bodies: 0,
            moving: false,
            nv: 0,
        })
    }

    /// Whether the robot's base is floating or planar.
    pub fn moving(&self) -> bool {
        self.moving
    }

    /// Evaluates the generated functions of `eval` on `samples` (model order).
    pub fn evaluate(&mut self, samples: &[Sample]) -> Result<Vec<Results>> {
        let bits = |v: &[f64]| Value::Array(v.iter().map(|x| Value::from(x.to_bits())).collect());
        let samples_json: Vec<Value> = samples
            .iter()
            .map(|s| {
                let mut m = Map::new();
                m.insert("q".into(), bits(&s.q));
                m.insert("qd".into(), bits(&s.qd));
                m.insert("qdd".into(), bits(&s.qdd));
                m.insert("tau".into(), s.tau.as_deref().map_or(Value::Null, bits));
                Value::Object(m)
            })
            .collect();
        let mut top = Map::new();
        let served = |f: &&&str| !self.moving || served_on_moving_base(f);
        top.insert(
            "functions".into(),
            Value::Array(
                EVAL_FUNCTIONS
                    .iter()
                    .filter(served)
                    .map(|&f| Value::from(f))
                    .collect(),
            ),
        );
        top.insert("samples".into(), Value::Array(samples_json));
        let input = Value::Object(top).to_string();
        // Every value is at most 20 digits and a comma; names and brackets
        // take well under 512 bytes a sample.
        let n = match self.nv {
            0 => samples.first().map_or(0, |s| s.qd.len()),
            nv => nv,
        };
        let max_stdout = (samples.len() as u64)
            .saturating_mul(
                values_per_sample(n, self.bodies, self.moving)
                    .saturating_mul(21)
                    .saturating_add(512),
            )
            .saturating_add(1024);
        let max_stdout = usize::try_from(max_stdout).unwrap_or(usize::MAX);
        let stdout = self.run(&["eval"], input.into_bytes(), &[0], max_stdout)?.1;
        let text = String::from_utf8_lossy(&stdout);
        let bad = |what: &str| CliError::new(format!("the generated program's output is {what}"));
        let value: Value = serde_json::from_str(&text).map_err(|e| bad(&e.to_string()))?;
        let rows = value["samples"]
            .as_array()
            .ok_or_else(|| bad("without samples"))?;
        if rows.len() != samples.len() {
            return Err(bad("short of samples"));
        }
        rows.iter()
            .map(|row| {
                let row = row.as_object().ok_or_else(|| bad("malformed"))?;
                row.iter()
                    .map(|(name, outputs)| {
                        let outputs = outputs
                            .as_array()
                            .ok_or_else(|| bad("malformed"))?
                            .iter()
                            .map(|o| {
                                o.as_array()
                                    .ok_or_else(|| bad("malformed"))?
                                    .iter()
                                    .map(|x| {
                                        x.as_u64()
                                            .map(f64::from_bits)
                                            .ok_or_else(|| bad("malformed"))
                                    })
                                    .collect::<Result<Vec<f64>>>()
                            })
                            .collect::<Result<Vec<Vec<f64>>>>()?;
                        Ok((name.clone(), outputs))
                    })
                    .collect::<Result<Results>>()
            })
            .collect()
    }

    /// Runs the check harness in the program: `(passed, report table)`.
    pub fn check(&mut self, samples: usize, seed: u64, tolerance: f64) -> Result<(bool, String)> {
        let (code, stdout) = self.run(
            &[
                "check",
                &samples.to_string(),
                &seed.to_string(),
                &format!("{tolerance:e}"),
            ],
            Vec::new(),
            &[0, 1],
            1 << 20,
        )?;
        Ok((code == 0, String::from_utf8_lossy(&stdout).into_owned()))
    }

    /// Runs the program; an exit status outside `ok` is an error. A cached
    /// program that does not start is removed and rebuilt once; one that is
    /// killed by a signal or times out is removed from the cache.
    fn run(
        &mut self,
        args: &[&str],
        stdin: Vec<u8>,
        ok: &[i32],
        max_stdout: usize,
    ) -> Result<(i32, Vec<u8>)> {
        let timeout = crate::limits().run_timeout;
        let bounds = child::Bounds {
            timeout,
            max_stdout,
            keep_stderr: KEEP_STDERR,
            process_group: false,
        };
        let mut rebuilt = false;
        let outcome = loop {
            match child::run(Command::new(&self.exe).args(args), stdin.clone(), &bounds) {
                Ok(outcome) => break outcome,
                Err(e) if !rebuilt => {
                    note(
                        self.verbose,
                        format!(
                            "the cached program {} does not start ({}); rebuilding it",
                            self.exe.display(),
                            describe(&e)
                        ),
                    );
                    let _ = fs::remove_file(&self.exe);
                    self.exe = compile(&self.robot_rs, self.verbose)?;
                    rebuilt = true;
                }
                Err(e) => {
                    let _ = fs::remove_file(&self.exe);
                    fail!(
                        "{}: the compiled generated code does not start, even rebuilt: {}",
                        self.exe.display(),
                        describe(&e)
                    );
                }
            }
        };
        let evict = |why: String| -> CliError {
            let removed = fs::remove_file(&self.exe).is_ok();
            CliError::new(format!(
                "the compiled generated code {why}{}",
                if removed {
                    "; it was removed from the cache, the next run rebuilds it"
                } else {
                    ""
                }
            ))
            .with_detail(outcome.stderr.clone())
        };
        if outcome.timed_out {
            return Err(evict(format!(
                "did not finish within {} s (--run-timeout raises the limit)",
                timeout.as_secs_f64()
            )));
        }
        if outcome.stdout_overflow {
            return Err(evict(format!(
                "wrote more than {max_stdout} bytes on stdout, more than its output can be"
            )));
        }
        let Some(status) = outcome.status else {
            fail!("the compiled generated code could not be waited for");
        };
        match status.code() {
            Some(code) if ok.contains(&code) => Ok((code, outcome.stdout)),
            Some(_) => Err(CliError::new(format!(
                "the compiled generated code failed ({status}): {}",
                message_line(&outcome.stderr)
            ))
            .with_detail(outcome.stderr.clone())),
            None => Err(evict(format!(
                "crashed ({status}): {}",
                message_line(&outcome.stderr)
            ))),
        }
    }
}

/// The line of a child's stderr that says what happened: the driver's
/// `scratch program: ...` line, else the last line that is not a `note:`.
fn message_line(stderr: &str) -> &str {
    let lines = || stderr.lines().map(str::trim).filter(|l| !l.is_empty());
    lines()
        .rev()
        .find(|l| l.starts_with("scratch program:"))
        .or_else(|| lines().rev().find(|l| !l.starts_with("note:")))
        .unwrap_or("no message")
}

/// Compiles `robot_rs` in its scratch crate, or finds the cached build: the executable.
fn compile(robot_rs: &str, verbose: bool) -> Result<PathBuf> {
    let workspace = workspace()?;
    let root = scratch_root(&workspace);
    let manifest_tail = manifest_tail(&workspace);
    let mut keyed = String::new();
    for part in [
        env!("CARGO_PKG_VERSION"),
        robot_rs,
        MAIN_RS,
        &manifest_tail,
        &fingerprint(&workspace),
    ] {
        keyed.push_str(part);
        keyed.push('\u{0}');
    }
    let key = format!("{:016x}", fnv1a64(keyed.as_bytes()));
    let dir = root.join(&key);
    let bin = format!("kinodyn-scratch-{key}");
    let exe = dir.join(format!("{bin}{}", std::env::consts::EXE_SUFFIX));
    note(verbose, format!("scratch crate {}", dir.display()));
    if exe.is_file() {
        note(verbose, format!("using the cached build {}", exe.display()));
        touch(&dir);
        return Ok(exe);
    }

    create_dir(&dir.join("src"))?;
    let lock_path = root.join(format!("{key}.lock"));
    let lock = fs::File::create(&lock_path).map_err(|e| io_error(&lock_path, e))?;
    lock.lock().map_err(|e| io_error(&lock_path, e))?;
    if exe.is_file() {
        note(verbose, format!("using the cached build {}", exe.display()));
        touch(&dir);
        return Ok(exe);
    }
    // An eviction by another process may have removed the directory.
    create_dir(&dir.join("src"))?;
    let manifest = format!(
        "[package]\nname = \"{bin}\"\nversion = \"0.0.0\"\nedition = \"2024\"\npublish = false\n\n[[bin]]\nname = \"{bin}\"\npath = \"src/main.rs\"\n{manifest_tail}"
    );
    write_atomic(&dir.join("Cargo.toml"), manifest.as_bytes())?;
    write_atomic(&dir.join("src/main.rs"), MAIN_RS.as_bytes())?;
    write_atomic(&dir.join("src/robot.rs"), robot_rs.as_bytes())?;
    if !dir.join("Cargo.lock").is_file()
        && let Ok(lock_text) = fs::read(workspace.join("Cargo.lock"))
    {
        write_atomic(&dir.join("Cargo.lock"), &lock_text)?;
    }

    let target = root.join("target");
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    if std::io::IsTerminal::is_terminal(&std::io::stderr()) || verbose {
        eprintln!(
            "kinodyn: compiling the generated code in {} (once per robot and gravity)...",
            dir.display()
        );
    }
    let start = Instant::now();
    let timeout = crate::limits().build_timeout;
    let mut command = Command::new(&cargo);
    command
        .arg("build")
        .arg("--release")
        .arg("--manifest-path")
        .arg(dir.join("Cargo.toml"))
        .arg("--target-dir")
        .arg(&target)
        .env_remove("CARGO_TARGET_DIR")
        .env_remove("CARGO_BUILD_TARGET");
    let bounds = child::Bounds {
        timeout,
        max_stdout: KEEP_STDERR,
        keep_stderr: KEEP_STDERR,
        process_group: true,
    };
    let output = child::run(&mut command, Vec::new(), &bounds).map_err(|e| {
        CliError::new(format!(
            "cannot run cargo ({}) to compile the generated code: {}",
            Path::new(&cargo).display(),
            describe(&e)
        ))
    })?;
    let stderr = output.stderr;
    if output.timed_out {
        let mut e = CliError::new(format!(
            "compiling the generated code did not finish within {} s and was stopped (in {}; --build-timeout raises the limit)",
            timeout.as_secs_f64(),
            dir.display()
        ));
        if verbose {
            e = e.with_detail(stderr);
        }
        return Err(e);
    }
    let status = output.status;
    if !status.is_some_and(|s| s.success()) {
        let first = stderr
            .lines()
            .find(|l| l.starts_with("error"))
            .unwrap_or("no error message")
            .trim();
        let shown = status.map_or("killed".to_string(), |s| s.to_string());
        let mut e = CliError::new(format!(
            "compiling the generated code failed ({shown}, in {}): {first}{}",
            dir.display(),
            if verbose {
                ""
            } else {
                " (--verbose shows cargo's output)"
            }
        ));
        if verbose {
            e = e.with_detail(stderr);
        }
        return Err(e);
    }
    let built = target
        .join("release")
        .join(format!("{bin}{}", std::env::consts::EXE_SUFFIX));
    let tmp = dir.join(format!(".{bin}.tmp"));
    fs::copy(&built, &tmp).map_err(|e| io_error(&built, e))?;
    fs::rename(&tmp, &exe).map_err(|e| io_error(&exe, e))?;
    note(
        verbose,
        format!(
            "compiled in {:.1} s: {}",
            start.elapsed().as_secs_f64(),
            exe.display()
        ),
    );
    touch(&dir);
    drop(lock);
    for removed in evict(&root, MAX_CACHED_CRATES) {
        note(verbose, format!("evicted the cached crate {removed}"));
    }
    Ok(exe)
}

/// The file whose modification time records a crate's last use.
const LAST_USED: &str = "last-used";

/// Records the use of a crate directory (for the LRU eviction).
fn touch(dir: &Path) {
    let _ = fs::write(dir.join(LAST_USED), b"");
}

/// Whether `name` is a crate directory's name (a 16-digit hex key).
fn is_key(name: &str) -> bool {
    name.len() == 16 && name.bytes().all(|b| b.is_ascii_hexdigit())
}

/// The crate directories of `root`, least recently used first.
fn crates_by_age(root: &Path) -> Vec<(std::time::SystemTime, String)> {
    let Ok(entries) = fs::read_dir(root) else {
        return Vec::new();
    };
    let mut crates: Vec<(std::time::SystemTime, String)> = entries
        .flatten()
        .filter(|e| e.file_type().is_ok_and(|t| t.is_dir()))
        .filter_map(|e| {
            let name = e.file_name().to_str()?.to_string();
            if !is_key(&name) {
                return None;
            }
            let path = e.path();
            let used = fs::metadata(path.join(LAST_USED))
                .or_else(|_| fs::metadata(&path))
                .and_then(|m| m.modified())
                .unwrap_or(std::time::UNIX_EPOCH);
            Some((used, name))
        })
        .collect();
    crates.sort();
    crates
}

/// Removes one crate: its directory, lock file and build products in the
/// shared target directory. Skipped (false) when another process holds its lock.
fn remove_crate(root: &Path, key: &str) -> bool {
    let lock_path = root.join(format!("{key}.lock"));
    let lock = match fs::File::options().write(true).open(&lock_path) {
        Ok(lock) => match lock.try_lock() {
            Ok(()) => Some(lock),
            Err(_) => return false,
        },
        Err(_) => None,
    };
    let removed = fs::remove_dir_all(root.join(key)).is_ok();
    let release = root.join("target").join("release");
    let bin = format!("kinodyn-scratch-{key}");
    let stem = format!("kinodyn_scratch_{key}");
    let _ = fs::remove_file(release.join(format!("{bin}{}", std::env::consts::EXE_SUFFIX)));
    let _ = fs::remove_file(release.join(format!("{bin}.d")));
    for (sub, prefix) in [("deps", stem.as_str()), (".fingerprint", bin.as_str())] {
        if let Ok(entries) = fs::read_dir(release.join(sub)) {
            for entry in entries.flatten() {
                let name = entry.file_name();
                if name.to_string_lossy().starts_with(&format!("{prefix}-")) {
                    let path = entry.path();
                    let _ = if path.is_dir() {
                        fs::remove_dir_all(&path)
                    } else {
                        fs::remove_file(&path)
                    };
                }
            }
        }
    }
    if lock.is_some() {
        let _ = fs::remove_file(&lock_path);
    }
    removed
}

/// Removes the least recently used crates beyond `keep`; their keys.
fn evict(root: &Path, keep: usize) -> Vec<String> {
    let crates = crates_by_age(root);
    let excess = crates.len().saturating_sub(keep);
    crates
        .into_iter()
        .take(excess)
        .filter(|(_, key)| remove_crate(root, key))
        .map(|(_, key)| key)
        .collect()
}

/// `kinodyn cache clean`: removes every cached crate and the shared target
/// directory of the scratch root; a report of what was removed.
pub fn clean() -> Result<String> {
    let root = match std::env::var_os("KINODYN_SCRATCH") {
        Some(dir) if !dir.is_empty() => PathBuf::from(dir),
        _ => {
            let workspace = match std::env::var_os("KINODYN_WORKSPACE") {
                Some(dir) => PathBuf::from(dir),
                None => Path::new(env!("CARGO_MANIFEST_DIR")).join(".."),
            };
            let workspace = fs::canonicalize(&workspace).unwrap_or(workspace);
            workspace.join("target").join("kinodyn-scratch")
        }
    };
    if !root.is_dir() {
        return Ok(format!(
            "nothing to remove: the scratch root {} does not exist\n",
            root.display()
        ));
    }
    let crates = crates_by_age(&root);
    let mut removed = 0usize;
    let mut skipped = Vec::new();
    for (_, key) in &crates {
        if remove_crate(&root, key) {
            removed += 1;
        } else {
            skipped.push(key.clone());
        }
    }
    // Stale lock files of crates that are gone.
    if let Ok(entries) = fs::read_dir(&root) {
        for entry in entries.flatten() {
            let name = entry.file_name().to_string_lossy().into_owned();
            if let Some(key) = name.strip_suffix(".lock")
                && is_key(key)
                && !root.join(key).exists()
            {
                let _ = fs::remove_file(entry.path());
            }
        }
    }
    let mut report = format!(
        "removed {removed} cached crate{} from {}\n",
        if removed == 1 { "" } else { "s" },
        root.display()
    );
    if !skipped.is_empty() {
        report.push_str(&format!(
            "kept {} crate{} in use by another kinodyn: {}\n",
            skipped.len(),
            if skipped.len() == 1 { "" } else { "s" },
            skipped.join(", ")
        ));
    } else {
        let target = root.join("target");
        if target.is_dir() {
            fs::remove_dir_all(&target).map_err(|e| io_error(&target, e))?;
            report.push_str(&format!(
                "removed the shared build directory {}\n",
                target.display()
            ));
        }
    }
    Ok(report)
}

/// The kinodyn workspace the scratch crates depend on.
fn workspace() -> Result<PathBuf> {
    let built = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let built = fs::canonicalize(&built).unwrap_or(built);
    let dir = match std::env::var_os("KINODYN_WORKSPACE") {
        Some(dir) => PathBuf::from(dir),
        None => built.clone(),
    };
    let runtime = dir.join("runtime").join("Cargo.toml");
    if !runtime.is_file() {
        fail!(
            "the generated engine compiles against the kinodyn workspace, but {} is missing (this binary was built in {}; set KINODYN_WORKSPACE to a kinodyn checkout)",
            runtime.display(),
            built.display()
        );
    }
    Ok(fs::canonicalize(&dir).unwrap_or(dir))
}

/// `$KINODYN_SCRATCH`, else `<workspace>/target/kinodyn-scratch`.
fn scratch_root(workspace: &Path) -> PathBuf {
    match std::env::var_os("KINODYN_SCRATCH") {
        Some(dir) if !dir.is_empty() => PathBuf::from(dir),
        _ => workspace.join("target").join("kinodyn-scratch"),
    }
}

/// The manifest after the package and bin sections.
fn manifest_tail(workspace: &Path) -> String {
    let runtime = workspace.join("runtime");
    format!(
        "\n[dependencies]\nkinodyn = {{ path = {} }}\nserde_json = \"1\"\n\n[profile.release]\ndebug = false\nincremental = false\n\n# Not a member of the kinodyn workspace.\n[workspace]\n",
        toml_string(&runtime.display().to_string())
    )
}

/// A TOML basic string.
fn toml_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A hash of everything in the workspace the scratch program depends on
/// (the runtime and model crates, the workspace manifest and lock file), so a
/// change there makes a new build.
fn fingerprint(workspace: &Path) -> String {
    let mut files = Vec::new();
    for crate_dir in ["runtime", "model"] {
        files.push(workspace.join(crate_dir).join("Cargo.toml"));
        collect_files(&workspace.join(crate_dir).join("src"), &mut files);
    }
    files.push(workspace.join("Cargo.toml"));
    files.push(workspace.join("Cargo.lock"));
    files.sort();
    let mut bytes = Vec::new();
    for f in files {
        bytes.extend_from_slice(f.to_string_lossy().as_bytes());
        bytes.push(0);
        bytes.extend_from_slice(&fs::read(&f).unwrap_or_default());
        bytes.push(0);
    }
    format!("{:016x}", fnv1a64(&bytes))
}

fn collect_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            collect_files(&path, out);
        } else {
            out.push(path);
        }
    }
}

fn create_dir(dir: &Path) -> Result<()> {
    fs::create_dir_all(dir).map_err(|e| io_error(dir, e))
}

/// Writes `bytes` to `path` through a temporary file and a rename (readers
/// never see a partial file); skips the write when the content is already there.
fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    if fs::read(path).is_ok_and(|old| old == bytes) {
        return Ok(());
    }
    kinodyn_codegen::output::write_atomic(path, bytes).map_err(|e| io_error(path, e))
}

fn io_error(path: &Path, e: std::io::Error) -> CliError {
    CliError::new(format!("{}: {}", path.display(), describe(&e)))
}

/// A progress note on stderr (with `--verbose`).
fn note(verbose: bool, message: String) {
    if verbose {
        eprintln!("kinodyn: {message}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_message_line_skips_notes() {
        let old = "thread 'main' panicked at src/robot.rs:1:1:\nboom\nnote: run with `RUST_BACKTRACE=1` environment variable to display a backtrace\n";
        assert_eq!(message_line(old), "boom");
        let hooked = "scratch program: panic: boom at src/main.rs:3\n";
        assert_eq!(
            message_line(hooked),
            "scratch program: panic: boom at src/main.rs:3"
        );
        assert_eq!(message_line(""), "no message");
    }

    #[test]
    fn toml_strings_are_escaped() {
        assert_eq!(toml_string(r#"C:\a "b""#), r#""C:\\a \"b\"""#);
    }

    /// A compile error is one line naming rustc's first error (cargo runs, on
    /// the shared scratch target, so the dependencies are usually built).
    #[test]
    fn a_compile_error_is_one_line() {
        let broken = "pub struct ScratchRobot;\nimpl ScratchRobot {\n    pub const DOF: usize = 1;\n}\npub fn broken() -> u32 {\n    \"not a number\"\n}\n";
        let e = Program::from_source(broken, false).unwrap_err();
        assert!(
            e.message.starts_with("compiling the generated code failed"),
            "{}",
            e.message
        );
        assert!(e.message.contains(": error"), "{}", e.message);
        assert!(e.message.ends_with("(--verbose shows cargo's output)"));
        assert!(!e.message.contains('\n'));
        let verbose = Program::from_source(broken, true).unwrap_err();
        assert!(verbose.detail.is_some_and(|d| d.contains("not a number")));
    }
}
