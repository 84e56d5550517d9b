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
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
use kinodyn_model::{Model, fnv1a64};
use serde_json::{Map, Value};

use crate::error::{CliError, Result};
use crate::fail;
use crate::input::Sample;

/// The type name of the generated robot inside the scratch crate.
pub const TYPE_NAME: &str = "ScratchRobot";

/// The driver program.
const MAIN_RS: &str = include_str!("../scratch/main.rs");

/// The functions `eval` asks for.
const EVAL_FUNCTIONS: [&str; 8] = [
    "fk",
    "jacobian",
    "jdot_qd",
    "mass_matrix",
    "coriolis",
    "gravity",
    "inverse_dynamics",
    "forward_dynamics",
];

/// Outputs of the generated functions for one sample: function name → its
/// outputs, each flattened row-major.
pub type Results = BTreeMap<String, Vec<Vec<f64>>>;

/// A compiled scratch program.
#[derive(Debug)]
pub struct Program {
    /// The executable.
    exe: PathBuf,
}

/// The source file the scratch crate compiles: `kinodyn gen` output for
/// `model` (with its gravity), every function, type [`TYPE_NAME`].
pub fn source(model: &Model, urdf_text: &str, ee: &str) -> Result<String> {
    let spec = RobotSpec {
        gravity: Some(model.gravity),
        ..RobotSpec::new(TYPE_NAME, ee)
    };
    let code = generate(model, &spec, &UrdfEmbed::Inline(urdf_text.to_string()))?;
    Ok(code.to_file())
}

impl Program {
    /// Generates the code for `model` (its gravity baked in) and compiles it,
    /// or finds the cached build.
    pub fn build(model: &Model, urdf_text: &str, ee: &str, verbose: bool) -> Result<Program> {
        Program::from_source(&source(model, urdf_text, ee)?, verbose)
    }

    /// Compiles `robot_rs` (a file defining [`TYPE_NAME`]) or finds the cached build.
    pub fn from_source(robot_rs: &str, verbose: bool) -> Result<Program> {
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
        let program = Program { exe: exe.clone() };
        note(verbose, format!("scratch crate {}", dir.display()));
        if exe.is_file() {
            note(verbose, format!("using the cached build {}", exe.display()));
            return Ok(program);
        }

        create_dir(&dir.join("src"))?;
        let lock_path = root.join(format!("{key}.lock"));
        let lock = fs::File::create(&lock_path).map_err(|e| io_error(&lock_path, e))?;
        lock.lock().map_err(|e| io_error(&lock_path, e))?;
        if exe.is_file() {
            note(verbose, format!("using the cached build {}", exe.display()));
            return Ok(program);
        }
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
        let output = Command::new(&cargo)
            .arg("build")
            .arg("--release")
            .arg("--manifest-path")
            .arg(dir.join("Cargo.toml"))
            .arg("--target-dir")
            .arg(&target)
            .env_remove("CARGO_TARGET_DIR")
            .env_remove("CARGO_BUILD_TARGET")
            .stdin(Stdio::null())
            .output()
            .map_err(|e| {
                CliError::new(format!(
                    "cannot run cargo ({}) to compile the generated code: {e}",
                    Path::new(&cargo).display()
                ))
            })?;
        let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
        if !output.status.success() {
            let first = stderr
                .lines()
                .find(|l| l.starts_with("error"))
                .unwrap_or("no error message")
                .trim();
            let mut e = CliError::new(format!(
                "compiling the generated code failed ({}, in {}): {first}{}",
                output.status,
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
        drop(lock);
        Ok(program)
    }

    /// Evaluates the generated functions of `eval` on `samples` (model order).
    pub fn evaluate(&self, samples: &[Sample]) -> Result<Vec<Results>> {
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
        top.insert(
            "functions".into(),
            Value::Array(EVAL_FUNCTIONS.iter().map(|&f| Value::from(f)).collect()),
        );
        top.insert("samples".into(), Value::Array(samples_json));
        let input = Value::Object(top).to_string();
        let stdout = self.run(&["eval"], input.as_bytes(), &[0])?.1;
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
    pub fn check(&self, samples: usize, seed: u64, tolerance: f64) -> Result<(bool, String)> {
        let (code, stdout) = self.run(
            &[
                "check",
                &samples.to_string(),
                &seed.to_string(),
                &format!("{tolerance:e}"),
            ],
            b"",
            &[0, 1],
        )?;
        Ok((code == 0, String::from_utf8_lossy(&stdout).into_owned()))
    }

    /// Runs the program; an exit status outside `ok` is an error.
    fn run(&self, args: &[&str], stdin: &[u8], ok: &[i32]) -> Result<(i32, Vec<u8>)> {
        let mut child = Command::new(&self.exe)
            .args(args)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| io_error(&self.exe, e))?;
        if let Some(mut pipe) = child.stdin.take() {
            // The program reads all of stdin before writing anything.
            pipe.write_all(stdin).map_err(|e| io_error(&self.exe, e))?;
        }
        let output = child
            .wait_with_output()
            .map_err(|e| io_error(&self.exe, e))?;
        match output.status.code() {
            Some(code) if ok.contains(&code) => Ok((code, output.stdout)),
            _ => {
                let stderr = String::from_utf8_lossy(&output.stderr);
                let last = stderr.lines().rev().find(|l| !l.trim().is_empty());
                Err(CliError::new(format!(
                    "the compiled generated code failed ({}): {}",
                    output.status,
                    last.unwrap_or("no message")
                ))
                .with_detail(stderr.into_owned()))
            }
        }
    }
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
    let tmp = path.with_extension(format!("tmp{}", std::process::id()));
    fs::write(&tmp, bytes).map_err(|e| io_error(&tmp, e))?;
    fs::rename(&tmp, path).map_err(|e| io_error(path, e))
}

fn io_error(path: &Path, e: std::io::Error) -> CliError {
    CliError::new(format!("{}: {e}", path.display()))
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
