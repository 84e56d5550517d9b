//! Generation from a build script.
//!
//! ```no_run
//! // build.rs
//! kinodyn_codegen::Builder::new("urdf/ur5.urdf")
//!     .name("Ur5")
//!     .end_effector("tool0")
//!     .write(std::env::var("OUT_DIR").unwrap())
//!     .unwrap();
//! // src/lib.rs: include!(concat!(env!("OUT_DIR"), "/ur5.rs"));
//! ```
//!
//! The file holds `pub struct Ur5;` and exactly the impls
//! `#[derive_robot]` emits for the same options.
//!
//! The URDF is untrusted input: it is read once (at most
//! [`kinodyn_model::MAX_URDF_BYTES`]), and its names and path reach the file
//! only through [`crate::text`]; the output is written atomically and never
//! over the URDF.

use std::path::{Path, PathBuf};

use kinodyn_model::{Error, ErrorKind, Model};

use crate::constraint::Constraint;
use crate::control::{ControlSpec, Law};
use crate::functions::Kind;
use crate::output::{same_file, write_atomic};
use crate::robot::{RobotSpec, UrdfEmbed, generate, type_name};
use crate::task::TaskKind;
use crate::text;

/// Options for one robot generated from a build script.
#[derive(Clone, Debug)]
pub struct Builder {
    urdf: PathBuf,
    spec: RobotSpec,
    file_name: Option<String>,
    task: Option<TaskKind>,
    constraints: Vec<(String, String)>,
    laws: Vec<Law>,
}

impl Builder {
    /// A builder for the URDF at `urdf` (relative paths are resolved against
    /// `CARGO_MANIFEST_DIR`, the crate being built).
    pub fn new(urdf: impl AsRef<Path>) -> Builder {
        let urdf = urdf.as_ref().to_path_buf();
        let stem = urdf
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "robot".into());
        Builder {
            urdf,
            spec: RobotSpec::new(&type_name(&stem), ""),
            file_name: None,
            task: None,
            constraints: Vec::new(),
            laws: Vec::new(),
        }
    }

    /// The struct's name (default: the URDF file stem in CamelCase).
    pub fn name(mut self, name: &str) -> Builder {
        self.spec.name = name.to_string();
        self
    }

    /// The end-effector link (required).
    pub fn end_effector(mut self, link: &str) -> Builder {
        self.spec.ee = link.to_string();
        self
    }

    /// Gravity in the root frame (default `(0, 0, −9.81)`).
    pub fn gravity(mut self, g: [f64; 3]) -> Builder {
        self.spec.gravity = Some(g);
        self
    }

    /// Only these functions (default: all).
    pub fn functions(mut self, kinds: &[Kind]) -> Builder {
        self.spec.functions = kinds.to_vec();
        self
    }

    /// The largest operation count of one generated function (default
    /// [`crate::robot::DEFAULT_MAX_OPS`]).
    pub fn max_ops(mut self, ops: usize) -> Builder {
        self.spec.max_ops = ops;
        self
    }

    /// The end-effector task of the control laws (default: pose).
    pub fn task(mut self, task: TaskKind) -> Builder {
        self.task = Some(task);
        self
    }

    /// Declares a constraint function `name = expr` (see
    /// [`crate::constraint`] for the language), in priority order.
    pub fn constraint(mut self, name: &str, expr: &str) -> Builder {
        self.constraints.push((name.to_string(), expr.to_string()));
        self
    }

    /// Control laws to generate.
    pub fn control(mut self, laws: &[Law]) -> Builder {
        self.laws.extend_from_slice(laws);
        self
    }

    /// The output file name in the directory (default: the name in snake case + `.rs`).
    pub fn file_name(mut self, name: &str) -> Builder {
        self.file_name = Some(name.to_string());
        self
    }

    /// The spec this builder will generate.
    pub fn spec(&self) -> &RobotSpec {
        &self.spec
    }

    /// The URDF path, resolved.
    pub fn resolved_urdf(&self) -> PathBuf {
        match std::env::var_os("CARGO_MANIFEST_DIR") {
            Some(dir) if self.urdf.is_relative() => Path::new(&dir).join(&self.urdf),
            _ => self.urdf.clone(),
        }
    }

    /// Generates the source text (without writing it).
    pub fn source(&self) -> Result<String, Error> {
        let path = self.resolved_urdf();
        // Canonical, as `#[derive_robot]` reads it: `URDF_PATH` and the
        // `include_bytes!` path then match the macro's for the same file.
        let path = std::fs::canonicalize(&path).unwrap_or(path);
        let shown = path.display().to_string();
        // Read once: the text validated is the text embedded.
        let text = kinodyn_model::read_urdf(&path, kinodyn_model::MAX_URDF_BYTES)?;
        let model = Model::from_urdf_str(&text, &shown)?;
        let mut spec = self.spec.clone();
        if self.task.is_some() || !self.constraints.is_empty() || !self.laws.is_empty() {
            let mut constraints: Vec<Constraint> = Vec::new();
            for (name, expr) in &self.constraints {
                text::ident(name, "constraint name")
                    .map_err(|message| model.error(ErrorKind::Spec { message }))?;
                if constraints.iter().any(|c| c.name == *name) {
                    return Err(model.error(ErrorKind::Spec {
                        message: format!("constraint `{name}` is declared twice"),
                    }));
                }
                let c = Constraint::parse_str(name, expr, &model)
                    .map_err(|e| model.error(ErrorKind::Spec { message: e.message }))?;
                constraints.push(c);
            }
            spec.control = Some(ControlSpec {
                task: self.task.unwrap_or(TaskKind::Pose),
                constraints,
                laws: self.laws.clone(),
            });
        }
        let embed = UrdfEmbed::Tracked { path: shown, text };
        Ok(generate(&model, &spec, &embed)?.to_file())
    }

    /// Generates into `dir` and tells cargo to rerun when the URDF changes;
    /// returns the written file's path.
    ///
    /// The file is written whole or not at all (a temporary file in `dir`,
    /// then a rename): a failed build keeps the previous output. A target
    /// that is the URDF itself (the same file, also through a link) is
    /// refused, and so is a URDF path with a line break, which cargo could
    /// not be told to watch (it would read the rest as another directive).
    pub fn write(&self, dir: impl AsRef<Path>) -> Result<PathBuf, Error> {
        let urdf = self.resolved_urdf();
        let shown = urdf.display().to_string();
        if shown.contains(['\n', '\r']) {
            return Err(Error::file(
                text::comment(&shown),
                ErrorKind::Spec {
                    message: "the URDF path contains a line break, which cargo cannot watch (cargo::rerun-if-changed)".into(),
                },
            ));
        }
        let text = self.source()?;
        let name = self
            .file_name
            .clone()
            .unwrap_or_else(|| format!("{}.rs", snake_case(&self.spec.name)));
        let out = dir.as_ref().join(name);
        let io = |e: std::io::Error| {
            Error::file(
                out.display().to_string(),
                ErrorKind::Io {
                    message: e.to_string(),
                },
            )
        };
        if same_file(&out, &urdf) {
            return Err(io(std::io::Error::other(
                "the output would replace the URDF it is generated from",
            )));
        }
        write_atomic(&out, text.as_bytes()).map_err(io)?;
        println!("cargo::rerun-if-changed={shown}");
        Ok(out)
    }
}

/// `Ur5Robot` → `ur5_robot`.
fn snake_case(name: &str) -> String {
    let mut out = String::new();
    for (i, c) in name.chars().enumerate() {
        if c.is_uppercase() && i > 0 {
            out.push('_');
        }
        out.extend(c.to_lowercase());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::Builder;

    #[test]
    fn the_default_type_name_comes_from_the_file_stem() {
        assert_eq!(Builder::new("urdf/ur5_robot.urdf").spec().name, "Ur5Robot");
        assert_eq!(Builder::new("2dof.urdf").spec().name, "R2dof");
        // A keyword stem must not name the struct `Self`.
        assert_eq!(Builder::new("self.urdf").spec().name, "SelfRobot");
    }
}
