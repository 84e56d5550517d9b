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

use kinodyn_model::{JointOrder, Model};

use crate::control::Law;
use crate::error::{Defect, Error, Where};
use crate::functions::Kind;
use crate::options::{Declared, Options, resolve};
use crate::output::{same_file, write_atomic};
use crate::robot::{RobotSpec, Scalar, UrdfEmbed, generate, type_name};
use crate::task::TaskKind;
use crate::text;

/// Options for one robot generated from a build script.
///
/// Nothing is checked until [`Builder::source`] or [`Builder::write`]: then
/// every defect of the options is reported at once, each worded as
/// `#[derive_robot]` words it ([`crate::options`]), in an [`Error`] whose
/// `Display` and `Debug` print one defect per line.
#[derive(Clone, Debug)]
pub struct Builder {
    urdf: PathBuf,
    /// The URDF text when it does not come from the file `urdf` (a
    /// urdf-rs robot rendered by the model crate), or why it could not be
    /// rendered.
    text: Option<Result<String, kinodyn_model::Error>>,
    options: Options,
    joint_order: JointOrder,
    file_name: Option<String>,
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
            text: None,
            options: Options::new(RobotSpec::new(&type_name(&stem), "")),
            joint_order: JointOrder::Document,
            file_name: None,
        }
    }

    /// A builder for a robot urdf-rs has read (feature `urdf-rs`; the type
    /// the `k` and openrr crates pass around); `name` stands for it in
    /// messages and the header. The robot is validated as text is
    /// ([`kinodyn_model::urdf_rs`], which also lists what urdf-rs hides) and
    /// the code is the one its URDF text gives, embedding kinodyn's rendering
    /// of its records ([`kinodyn_model::urdf_rs::to_urdf_text`]). The default
    /// struct name is the robot's name in CamelCase; [`Builder::write`]
    /// watches no file.
    #[cfg(feature = "urdf-rs")]
    pub fn from_urdf_rs(robot: &urdf_rs::Robot, name: &str) -> Builder {
        let mut builder = Builder::new(name);
        builder.options.spec.name = type_name(&robot.name);
        builder.text = Some(kinodyn_model::urdf_rs::to_urdf_text(robot, name));
        builder
    }

    /// The struct's name (default: the URDF file stem in CamelCase).
    pub fn name(mut self, name: &str) -> Builder {
        self.options.spec.name = name.to_string();
        self
    }

    /// The end-effector link (required).
    pub fn end_effector(mut self, link: &str) -> Builder {
        self.options.spec.ee = link.to_string();
        self
    }

    /// Gravity in the root frame (default `(0, 0, −9.81)`).
    pub fn gravity(mut self, g: [f64; 3]) -> Builder {
        self.options.spec.gravity = Some(g);
        self
    }

    /// Only these functions (default: all).
    pub fn functions(mut self, kinds: &[Kind]) -> Builder {
        self.options.spec.functions = kinds.to_vec();
        self
    }

    /// The number type of the generated functions (default `f64`): with
    /// [`Scalar::F32`] every argument, constant, operation and result is
    /// `f32`.
    pub fn scalar(mut self, scalar: Scalar) -> Builder {
        self.options.spec.scalar = scalar;
        self
    }

    /// Code for a `#![no_std]` crate (`kinodyn = { default-features = false }`):
    /// the inherent functions and constants only, without the
    /// `kinodyn::Robot`, `Kinematics` and `Dynamics` impls (they need `std`;
    /// check the same robot generated without this in a host test).
    pub fn no_std(mut self) -> Builder {
        self.options.spec.no_std = true;
        self
    }

    /// Also every function as `<function>_batch`, `lanes` configurations
    /// per call in SIMD lanes (`kinodyn::batch`; 1 to 16, 4 and 8 are the
    /// usual widths).
    pub fn batch(mut self, lanes: usize) -> Builder {
        self.options.spec.batch = Some(lanes);
        self
    }

    /// The base (Pinocchio's `root_joint`): the root link becomes a
    /// floating or planar base body, `q` and `v` start with its
    /// coordinates (`NQ`, `NV`; docs/conventions.md). Refused on a URDF
    /// whose root joint is already floating or planar.
    pub fn base(mut self, kind: kinodyn_model::BaseKind) -> Builder {
        self.options.spec.base = Some(kind);
        self
    }

    /// Straight-line or looped code (default [`Emission::Auto`]: looped
    /// where the unrolled function would exceed `max_ops`).
    ///
    /// [`Emission::Auto`]: crate::robot::Emission::Auto
    pub fn emission(mut self, emission: crate::robot::Emission) -> Builder {
        self.options.spec.emission = emission;
        self
    }

    /// The largest operation count of one generated function (default
    /// [`crate::robot::DEFAULT_MAX_OPS`]).
    pub fn max_ops(mut self, ops: usize) -> Builder {
        self.options.spec.max_ops = ops;
        self
    }

    /// The end-effector task of the control laws (default: pose).
    pub fn task(mut self, task: TaskKind) -> Builder {
        self.options.task = Some(task);
        self
    }

    /// Declares a constraint function `name = expr` (see
    /// [`crate::constraint`] for the language), in priority order.
    pub fn constraint(mut self, name: &str, expr: &str) -> Builder {
        self.options.constraints.push(Declared::text(name, expr));
        self
    }

    /// Control laws to generate.
    pub fn control(mut self, laws: &[Law]) -> Builder {
        self.options.laws.extend_from_slice(laws);
        self
    }

    /// The order of the DoFs, of every vector and matrix index and of
    /// `JOINT_NAMES` (default: the URDF's document order): e.g.
    /// [`JointOrder::Pinocchio`], or [`JointOrder::names`] of every DoF
    /// once (checked when generating; `q[i]` in a constraint counts in this
    /// order too).
    pub fn joint_order(mut self, order: JointOrder) -> Builder {
        self.joint_order = order;
        self
    }

    /// The output file name in the directory (default: the name in snake case + `.rs`).
    pub fn file_name(mut self, name: &str) -> Builder {
        self.file_name = Some(name.to_string());
        self
    }

    /// The spec this builder will generate (before the task, constraints
    /// and laws are resolved against the URDF).
    pub fn spec(&self) -> &RobotSpec {
        &self.options.spec
    }

    /// The URDF path, resolved (for `Builder::from_urdf_rs`: the name given).
    pub fn resolved_urdf(&self) -> PathBuf {
        if self.text.is_some() {
            return self.urdf.clone();
        }
        match std::env::var_os("CARGO_MANIFEST_DIR") {
            Some(dir) if self.urdf.is_relative() => Path::new(&dir).join(&self.urdf),
            _ => self.urdf.clone(),
        }
    }

    /// Generates the source text (without writing it); every defect of the
    /// options at once when they do not fit the URDF.
    pub fn source(&self) -> Result<String, Error> {
        if let Some(text) = &self.text {
            let text = text.clone()?;
            let shown = self.urdf.display().to_string();
            let model = Model::from_urdf_str_ordered(&text, &shown, &self.joint_order)?;
            let spec = resolve(&model, &shown, &self.options)?;
            return Ok(generate(&model, &spec, &UrdfEmbed::Inline(text))?.to_file());
        }
        let path = self.resolved_urdf();
        // Canonical, as `#[derive_robot]` reads it: `URDF_PATH` and the
        // `include_bytes!` path then match the macro's for the same file.
        let path = std::fs::canonicalize(&path).unwrap_or(path);
        let shown = path.display().to_string();
        // Read once: the text validated is the text embedded.
        let text = kinodyn_model::read_urdf(&path, kinodyn_model::MAX_URDF_BYTES)?;
        let model = Model::from_urdf_str_ordered(&text, &shown, &self.joint_order)?;
        let spec = resolve(&model, &shown, &self.options)?;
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
        let from_file = self.text.is_none();
        let urdf = self.resolved_urdf();
        let shown = urdf.display().to_string();
        if from_file && shown.contains(['\n', '\r']) {
            return Err(Error::new(
                text::comment(&shown),
                vec![Defect::new(
                    Where::Urdf,
                    format!(
                        "{}: the URDF path contains a line break, which cargo cannot watch (cargo::rerun-if-changed)",
                        text::comment(&shown)
                    ),
                )],
            ));
        }
        let text = self.source()?;
        let name = self
            .file_name
            .clone()
            .unwrap_or_else(|| format!("{}.rs", snake_case(&self.options.spec.name)));
        let out = dir.as_ref().join(name);
        let io = |e: std::io::Error| {
            let shown = out.display().to_string();
            Error::new(
                shown.clone(),
                vec![Defect::new(
                    Where::Output,
                    format!("{shown}: cannot write the file: {e}"),
                )],
            )
        };
        if from_file && same_file(&out, &urdf) {
            return Err(io(std::io::Error::other(
                "the output would replace the URDF it is generated from",
            )));
        }
        write_atomic(&out, text.as_bytes()).map_err(io)?;
        if from_file {
            println!("cargo::rerun-if-changed={shown}");
        }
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

    /// The Panda, by absolute path (the tests run with the crate's directory
    /// as `CARGO_MANIFEST_DIR`).
    fn panda() -> Builder {
        Builder::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/panda.urdf")).name("Panda")
    }

    #[test]
    fn every_defect_is_reported_at_once_as_the_macro_words_it() {
        use crate::error::Where;
        let e = panda()
            .end_effector("panda_hand_tcpp")
            .constraint("elbow", r#"pos("panda_link44").z"#)
            .constraint("elbow", "q[0]")
            .constraint("2nd", "q[1]")
            .source()
            .unwrap_err();
        let at: Vec<Where> = e.defects.iter().map(|d| d.at).collect();
        assert_eq!(
            at,
            [
                Where::ConstraintExpr(0),
                Where::ConstraintName(1),
                Where::ConstraintName(2),
                Where::EndEffector
            ],
            "{e}"
        );
        let text = e.to_string();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 4, "{text}");
        assert!(
            lines[0].contains(
                "panda.urdf: constraint `elbow`: no link named \"panda_link44\"; did you mean \"panda_link4\""
            ),
            "{text}"
        );
        assert!(
            lines[1].contains("duplicate constraint name `elbow`"),
            "{text}"
        );
        assert!(
            lines[2].contains("`2nd` is not a valid constraint name"),
            "{text}"
        );
        assert!(
            lines[3].starts_with("no link named \"panda_hand_tcpp\" in /")
                && lines[3].contains("panda.urdf; did you mean \"panda_hand_tcp\""),
            "{text}"
        );
        // `.unwrap()` in a build script prints the same lines, not a struct.
        assert_eq!(format!("{e:?}"), text);
    }

    #[test]
    fn constraints_that_do_not_fit_are_reported_with_the_bad_ones() {
        use crate::error::Where;
        let e = panda()
            .end_effector("panda_hand_tcp")
            .constraint("a", "q[0]")
            .constraint("b", "q[7]")
            .source()
            .unwrap_err();
        let at: Vec<Where> = e.defects.iter().map(|d| d.at).collect();
        assert_eq!(at, [Where::ConstraintExpr(1), Where::Constraint(1)], "{e}");
        assert!(
            e.defects[1].message.starts_with(
                "too many constraints: 2 declared, but a pose task (m = 6) on a robot with n = 7"
            ),
            "{e}"
        );
    }

    #[test]
    fn a_missing_end_effector_is_named() {
        let e = panda().source().unwrap_err();
        assert!(e.to_string().contains("missing `ee = \"<link>\"`"), "{e}");
    }

    #[test]
    fn the_error_is_send_and_sync_for_question_marks_into_any_error() {
        fn is<T: Send + Sync + std::error::Error + 'static>() {}
        is::<crate::Error>();
    }
}
