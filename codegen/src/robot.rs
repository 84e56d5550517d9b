//! What to generate for one robot, and the generated code.
//!
//! A [`RobotSpec`] names the URDF's end-effector link, the gravity vector and
//! the functions wanted; [`generate`] runs the pipeline and returns the
//! tokens of an inherent `impl` block (for the macro) and a formatted source
//! file (for `kinodyn gen` and build scripts).

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::control::ControlSpec;
use crate::emit;
use crate::error::{Defect, Where};
use crate::functions::{Arg, Function, Functions, Kind, Shape};
use crate::looped;
use crate::lower::Program;
use crate::registry::{Group, Size};
use crate::stats::OpCount;
use crate::task::TaskKind;
use crate::text;
use kinodyn_model::{Error, Model};

/// Generator version written into headers.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// Options of one generation.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotSpec {
    /// The type the code is attached to (`Panda`).
    pub name: String,
    /// The end-effector link.
    pub ee: String,
    /// Gravity in the root frame; the model's (`0, 0, −9.81`) when `None`.
    pub gravity: Option<[f64; 3]>,
    /// The functions to emit.
    pub functions: Vec<Kind>,
    /// Task, constraint functions and control laws, if any.
    pub control: Option<crate::control::ControlSpec>,
    /// The largest operation count one generated function may have (see
    /// [`DEFAULT_MAX_OPS`]); larger functions are refused with an error
    /// rather than emitted for rustc to choke on.
    pub max_ops: usize,
    /// The number type of every generated function's arguments, arithmetic
    /// and results.
    pub scalar: Scalar,
    /// Only the inherent functions and constants, no `kinodyn::Robot`
    /// (and nalgebra trait) impls: code for a `#![no_std]` crate that
    /// depends on `kinodyn` without its `std` feature.
    pub no_std: bool,
    /// With `Some(L)`, every function also as `<function>_batch`, `L`
    /// configurations per call in SIMD lanes (`1 ≤ L ≤` [`MAX_LANES`]).
    pub batch: Option<usize>,
    /// The base, when given as an option (Pinocchio's `root_joint`): the
    /// root link becomes a floating or planar base body. `None` keeps the
    /// URDF's (fixed, or its floating/planar root joint).
    pub base: Option<kinodyn_model::BaseKind>,
    /// Straight-line or looped code ([`Emission`]).
    pub emission: Emission,
}

/// How a function is emitted: unrolled straight-line code, or loops over
/// the bodies ([`crate::looped`]) for the functions that have a looped form
/// (`looped::SERVED`; fixed base, `f64`, no batch).
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, Hash)]
pub enum Emission {
    /// Unrolled, and looped instead of refused where the unrolled function
    /// would exceed [`RobotSpec::max_ops`]; a quadratic function with a
    /// looped form is looped outright above [`LOOP_QUADRATIC_ABOVE_DOF`],
    /// and where unrolled it would exceed [`LOOP_QUADRATIC_ABOVE_OPS`]
    /// (the default).
    #[default]
    Auto,
    /// Always unrolled (a function above `max_ops` is refused).
    Unrolled,
    /// Looped wherever a looped form exists.
    Looped,
}

impl Emission {
    /// Every choice.
    pub const ALL: [Emission; 3] = [Emission::Auto, Emission::Unrolled, Emission::Looped];

    /// The option value (`auto`, `unrolled`, `looped`).
    pub fn name(self) -> &'static str {
        match self {
            Emission::Auto => "auto",
            Emission::Unrolled => "unrolled",
            Emission::Looped => "looped",
        }
    }

    /// The choice called `name`.
    pub fn from_name(name: &str) -> Option<Emission> {
        Emission::ALL.into_iter().find(|e| e.name() == name)
    }
}

/// The most lanes of a batch.
pub const MAX_LANES: usize = 16;

/// The number type generated code computes in.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, Hash)]
pub enum Scalar {
    /// `f64` (the default).
    #[default]
    F64,
    /// `f32`: constants rounded once, `kinodyn::math::sin_cos_f32`, single
    /// precision throughout (controllers with an `f32` FPU). The robot
    /// implements `kinodyn::Robot` through `f64 → f32 → f64` conversions, so
    /// the check harness measures its error against the `f64` reference; it
    /// does not implement the nalgebra traits (`Kinematics`, `Dynamics`).
    F32,
    /// Generic over `T: kinodyn::Real` (`f64`, `f32`, the lane types, or
    /// the user's own number type, e.g. a dual number): every function takes
    /// a type parameter; the trait impls use `T = f64`.
    Generic,
}

impl Scalar {
    /// Every scalar type.
    pub const ALL: [Scalar; 3] = [Scalar::F64, Scalar::F32, Scalar::Generic];

    /// The option value and Rust type name (`f64`, `f32`).
    pub fn name(self) -> &'static str {
        match self {
            Scalar::F64 => "f64",
            Scalar::F32 => "f32",
            Scalar::Generic => "generic",
        }
    }

    /// The scalar type called `name`.
    pub fn from_name(name: &str) -> Option<Scalar> {
        Scalar::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The emission backend.
    fn backend(self) -> &'static dyn crate::backend::Backend {
        match self {
            Scalar::F64 => &crate::backend::F64,
            Scalar::F32 => &crate::backend::F32,
            Scalar::Generic => &crate::backend::Generic,
        }
    }
}

/// Default of [`RobotSpec::max_ops`]: about 35 s and 400 MB of release
/// rustc for the function (measured: the 50-joint chain's mass matrix, 52k
/// operations; see tests/README.md, "Scale").
pub const DEFAULT_MAX_OPS: usize = 60_000;

/// Above this many DoFs the quadratic and cubic functions without a looped
/// form (the regressors) and control laws (`task_priority`, `decoupling`,
/// `slotine_li`, `operational_space`: `n × n` projections, `H`, `H⁻¹`)
/// are refused before their graph is built: the graph alone of a 198-DoF
/// tree's unrolled forward dynamics takes 6 GB. The laws linear in the size
/// (`clik_transpose`, `clik`, `clik2`, `computed_torque`) are built at
/// any size, within `max_ops`.
pub const MAX_DOF_QUADRATIC: usize = 64;

pub use crate::text::is_keyword;

/// The default type name for a robot or URDF file stem: UpperCamelCase
/// (`ur5_robot` → `Ur5Robot`), `R…` prefixed when it would start with a
/// digit, `…Robot` appended when it would be a keyword (`self` → `SelfRobot`).
///
/// ```
/// use kinodyn_codegen::robot::type_name;
/// assert_eq!(type_name("ur5_robot"), "Ur5Robot");
/// assert_eq!(type_name("2dof"), "R2dof");
/// assert_eq!(type_name("self"), "SelfRobot");
/// ```
pub fn type_name(stem: &str) -> String {
    let mut out = String::new();
    for part in stem
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|p| !p.is_empty())
    {
        let mut chars = part.chars();
        if let Some(first) = chars.next() {
            out.extend(first.to_uppercase());
            out.extend(chars);
        }
    }
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, 'R');
    }
    if is_keyword(&out) {
        out.push_str("Robot");
    }
    out
}

impl RobotSpec {
    /// Every function, default gravity.
    pub fn new(name: &str, ee: &str) -> RobotSpec {
        RobotSpec {
            name: name.to_string(),
            ee: ee.to_string(),
            gravity: None,
            functions: Kind::defaults(),
            control: None,
            max_ops: DEFAULT_MAX_OPS,
            scalar: Scalar::F64,
            no_std: false,
            batch: None,
            base: None,
            emission: Emission::Auto,
        }
    }
}

/// How the generated `Robot::model()` gets the URDF text. Either way the
/// text embedded is the text the model was validated from (read once): a
/// file changed after it was read cannot slip in unvalidated.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum UrdfEmbed {
    /// The text as a string literal, and `include_bytes!("<absolute path>")`
    /// in an unused constant so that cargo rebuilds when the file changes
    /// (the macro and build scripts).
    Tracked {
        /// The file's absolute path.
        path: String,
        /// The text the model was parsed from.
        text: String,
    },
    /// The text as a string literal (standalone files).
    Inline(String),
}

/// The generated code of one robot.
#[derive(Clone, Debug)]
pub struct RobotCode {
    /// The robot's type name (checked).
    pub name: proc_macro2::Ident,
    /// The operation count of each function, in [`RobotCode::functions`]
    /// order: as unrolled (for a looped function, what its unrolled form
    /// would emit, or zero where that form was not built).
    pub counts: Vec<OpCount>,
    /// Whether each function is emitted as loops over the bodies
    /// ([`crate::looped`]), in the same order.
    pub looped: Vec<bool>,
    /// The functions on their graph (for statistics and interpretation).
    pub functions: Functions,
    /// `impl Name { … }`: constants and the plain-array functions.
    pub inherent: TokenStream,
    /// `impl kinodyn::Robot<N> for Name` and the Kinematics/Dynamics impls
    /// whose functions were all generated.
    pub traits: TokenStream,
    /// One-line-per-fact description of where the code came from (names and
    /// paths as read: [`RobotCode::to_file`] writes each line through
    /// [`text::comment`]).
    pub header: Vec<String>,
}

/// Every defect of `spec` against `model`, each worded as `#[derive_robot]`
/// words it (`file`: the URDF as the user named it): the type name, the
/// end-effector link, gravity, whether the task and the constraints fit the
/// degrees of freedom (`m ≤ n`, `r ≤ n − m`; [`Where::Constraint`] indexes
/// `spec.control`'s constraints) and the DoF limit of the quadratic
/// functions. `options::resolve` turns the options as written into a
/// spec and calls this; [`generate`] calls it too, for callers that build a
/// spec themselves.
pub fn check(model: &Model, spec: &RobotSpec, file: &str) -> Vec<Defect> {
    use kinodyn_model::ErrorKind;
    let spec_error = |message: &str| {
        model.error(ErrorKind::Spec {
            message: message.to_string(),
        })
    };
    let mut defects = Vec::new();
    if let Err(message) = text::ident(&spec.name, "Rust type name") {
        let e = spec_error(&message);
        defects.push(Defect::with_model(Where::Name, message, e));
    }
    if spec.ee.is_empty() {
        let message = "missing `ee = \"<link>\"`: name the end-effector link, the frame `fk`, \
                       `jacobian` and `jdot_qd` refer to (e.g. `ee = \"tool0\"`)";
        defects.push(Defect::with_model(
            Where::EndEffector,
            message,
            spec_error(message),
        ));
    } else if let Err(e) = model.frame_index(&spec.ee) {
        defects.push(Defect::with_model(
            Where::EndEffector,
            unknown_ee(model, &e, file),
            e,
        ));
    }
    if let Some(g) = spec.gravity
        && !g.iter().all(|x| x.is_finite())
    {
        let message = format!("gravity {g:?} is not finite: give 3 finite numbers in m/s²");
        let e = spec_error(&message);
        defects.push(Defect::with_model(Where::Gravity, message, e));
    }
    if let Some(lanes) = spec.batch
        && !(1..=MAX_LANES).contains(&lanes)
    {
        let message = format!("a batch has 1 to {MAX_LANES} lanes, not {lanes}");
        let e = spec_error(&message);
        defects.push(Defect::with_model(Where::Batch, message, e));
    }
    if spec.batch.is_some() && spec.scalar == Scalar::Generic {
        let message = "a generic robot has no batch version: instantiate it with `kinodyn::batch::Lanes` instead, or leave out `batch`";
        let e = spec_error(message);
        defects.push(Defect::with_model(Where::Batch, message, e));
    }
    let based = match spec.base {
        None => Ok(std::borrow::Cow::Borrowed(model)),
        Some(kind) => model.with_base(kind).map(std::borrow::Cow::Owned),
    };
    match &based {
        Err(e) => defects.push(Defect::with_model(
            Where::Base,
            e.kind.to_string(),
            e.clone(),
        )),
        Ok(model) if model.base.kind.is_moving() => {
            defects.extend(moving_base_defects(model, spec, &spec_error));
        }
        Ok(_) => {}
    }
    if let Some(control) = &spec.control {
        let nv = based.as_ref().map_or(model.nv(), |m| m.nv());
        defects.extend(fit(nv, control, |message| spec_error(message)));
    }
    let heavy = spec
        .functions
        .iter()
        .find(|&&k| k.entry().size == Size::Quadratic && !looped_unbuilt(model, spec, k))
        .map(|k| (Where::Functions, k.name()));
    let heavy = heavy.or(spec.control.as_ref().and_then(|control| {
        control
            .laws
            .iter()
            .find(|law| law.entry().size == Size::Quadratic)
            .map(|law| (Where::Control, law.name()))
    }));
    if let (true, Some((at, what))) = (model.dof() > MAX_DOF_QUADRATIC, heavy) {
        let what = format!(
            "{} DoF: {what} would unroll beyond what rustc can compile (at most {MAX_DOF_QUADRATIC} DoF for {} and the laws {}); generate only the kinematics and the functions with a looped form (functions = [kinematics, {}]) and the laws linear in the size ({})",
            model.dof(),
            Kind::ALL
                .iter()
                .filter(|&&k| k.entry().size == Size::Quadratic && !looped_unbuilt(model, spec, k))
                .map(|k| k.name())
                .collect::<Vec<_>>()
                .join(", "),
            laws_of(Size::Quadratic),
            looped::SERVED
                .iter()
                .map(|k| k.name())
                .collect::<Vec<_>>()
                .join(", "),
            laws_of(Size::Linear),
        );
        let e = model.error(ErrorKind::TooLarge { what: what.clone() });
        defects.push(Defect::with_model(at, e.kind.to_string(), e));
    }
    defects
}

/// The names of the control laws of `size`, comma-separated.
fn laws_of(size: Size) -> String {
    crate::control::Law::ALL
        .iter()
        .filter(|law| law.entry().size == size)
        .map(|law| law.name())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Whether `kind` can be looped for `model` under `spec` (fixed base,
/// `f64`, no batch, a looped form).
fn loopable(model: &Model, spec: &RobotSpec, kind: Kind) -> bool {
    let fixed = !model.base.kind.is_moving()
        && spec
            .base
            .is_none_or(|b| b == kinodyn_model::BaseKind::Fixed);
    fixed && spec.scalar == Scalar::F64 && spec.batch.is_none() && looped::serves(kind)
}

/// Above this many DoFs [`Emission::Auto`] loops a quadratic function
/// with a looped form without building its unrolled graph. There the
/// unrolled form is near or above `max_ops` and rustc takes about a
/// minute over it (a 50-joint chain's H is 52k operations; its
/// derivatives, which grow faster, 145k already at 60 joints), while the
/// loop compiles in a second; building the graph only to refuse it took
/// half a minute per function.
pub const LOOP_QUADRATIC_ABOVE_DOF: usize = 32;

/// Above this many operations [`Emission::Auto`] loops a quadratic function
/// with a looped form even below [`LOOP_QUADRATIC_ABOVE_DOF`]: measured by
/// tools/peer-bench/scaling.sh (docs/scaling.md), the 32-joint chain's H
/// (23k operations) took 3.7 µs unrolled and 1.7 µs looped, its forward
/// dynamics (43k) 6.6 and 3.7 µs, while the 32-joint tree's H (7.2k) and
/// forward dynamics (13.9k) and the 16-joint chain's H (6.6k) were faster
/// unrolled (0.76 against 1.7 µs, 2.5 against 3.7, 0.58 against 0.97).
pub const LOOP_QUADRATIC_ABOVE_OPS: usize = 20_000;

/// Whether `kind` is looped without its unrolled form being built: asked
/// for, or a quadratic function above [`LOOP_QUADRATIC_ABOVE_DOF`] DoFs
/// under [`Emission::Auto`].
fn looped_unbuilt(model: &Model, spec: &RobotSpec, kind: Kind) -> bool {
    loopable(model, spec, kind)
        && match spec.emission {
            Emission::Looped => true,
            Emission::Auto => {
                kind.entry().size == Size::Quadratic && model.dof() > LOOP_QUADRATIC_ABOVE_DOF
            }
            Emission::Unrolled => false,
        }
}

/// What a floating or planar base cannot serve yet: the functions whose
/// registry entry is not built for it (the regressors) and the
/// joint-space and dynamics control laws.
fn moving_base_defects(
    model: &Model,
    spec: &RobotSpec,
    spec_error: &dyn Fn(&str) -> Error,
) -> Vec<Defect> {
    let kind = model.base.kind.name();
    let mut defects = Vec::new();
    let unserved: Vec<&str> = spec
        .functions
        .iter()
        .filter(|k| !k.entry().moving_base)
        .map(|k| k.name())
        .collect();
    if !unserved.is_empty() {
        let served: Vec<&str> = crate::registry::Group::ALL
            .into_iter()
            .filter(|g| g.kinds().iter().all(|k| k.entry().moving_base))
            .map(|g| g.name())
            .collect();
        let message = format!(
            "{} not generated on a {kind} base yet; leave them out of `functions` (a {kind} base serves the {} groups)",
            unserved.join(", "),
            served.join(", ")
        );
        let e = spec_error(&message);
        defects.push(Defect::with_model(Where::Functions, message, e));
    }
    if let Some(control) = &spec.control {
        use crate::control::Law;
        let unserved: Vec<&str> = control
            .laws
            .iter()
            .filter(|l| !l.entry().moving_base)
            .map(|l| l.name())
            .collect();
        if !unserved.is_empty() {
            let message = format!(
                "{} not generated on a {kind} base yet: the task-space velocity and acceleration laws ({}) are",
                unserved.join(", "),
                Law::ALL
                    .into_iter()
                    .filter(|l| l.entry().moving_base)
                    .map(Law::name)
                    .collect::<Vec<_>>()
                    .join(", ")
            );
            let e = spec_error(&message);
            defects.push(Defect::with_model(Where::Control, message, e));
        }
    }
    defects
}

/// The end-effector message: the closest names, or the links when none is close.
fn unknown_ee(model: &Model, e: &Error, file: &str) -> String {
    match &e.kind {
        kinodyn_model::ErrorKind::UnknownFrame { name, suggestions } if !suggestions.is_empty() => {
            format!(
                "no link named \"{name}\" in {file}; did you mean {}?",
                quoted(suggestions)
            )
        }
        kinodyn_model::ErrorKind::UnknownFrame { name, .. } => {
            const SHOWN: usize = 12;
            let links: Vec<String> = model.frames.iter().map(|f| f.name.clone()).collect();
            let more = if links.len() > SHOWN { ", …" } else { "" };
            format!(
                "no link named \"{name}\" in {file}; its links are {}{more}",
                quoted(&links[..links.len().min(SHOWN)])
            )
        }
        _ => format!("{file}: {}", e.kind),
    }
}

fn quoted(names: &[String]) -> String {
    names
        .iter()
        .map(|n| format!("\"{n}\""))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Whether the task and the constraints fit the robot's `n` degrees of
/// freedom: `m ≤ n` ([`Where::Task`]) and `r ≤ n − m` (on the first
/// constraint that does not fit).
fn fit(n: usize, control: &ControlSpec, spec_error: impl Fn(&str) -> Error) -> Option<Defect> {
    let task = control.task;
    let (m, r) = (task.rows(), control.constraints.len());
    if m > n {
        let hint = if task == TaskKind::Pose && n >= TaskKind::Position.rows() {
            "; `task = position` (m = 3) fits"
        } else {
            ""
        };
        let message = format!(
            "a {} task has m = {m} rows, more than the robot's n = {n} degrees of freedom \
             (m + r ≤ n){hint}",
            task.name()
        );
        let e = spec_error(&message);
        return Some(Defect::with_model(Where::Task, message, e));
    }
    if r > n - m {
        let free = n - m;
        let hint = if task == TaskKind::Pose && r <= n.saturating_sub(TaskKind::Position.rows()) {
            let all = if r == 2 {
                "both".to_string()
            } else {
                format!("all {r}")
            };
            format!("; with `task = position` (m = 3) {all} fit")
        } else {
            String::new()
        };
        let message = format!(
            "too many constraints: {r} declared, but a {} task (m = {m}) on a robot with \
             n = {n} degrees of freedom leaves room for n − m = {free} (r ≤ n − m); `{}` is \
             the first that does not fit{hint}",
            task.name(),
            control.constraints[free].name
        );
        let e = spec_error(&message);
        return Some(Defect::with_model(Where::Constraint(free), message, e));
    }
    None
}

/// Runs the pipeline: model → graph → simplified graph → tokens.
///
/// The spec is [`check`]ed first; its defects come back as one
/// [`kinodyn_model::Error`] (see [`crate::error::Error::into_model_error`]).
pub fn generate(model: &Model, spec: &RobotSpec, urdf: &UrdfEmbed) -> Result<RobotCode, Error> {
    let defects = check(model, spec, &model.source.path);
    if !defects.is_empty() {
        return Err(crate::error::Error::new(model.source.path.clone(), defects).into_model_error());
    }
    let name = text::ident(&spec.name, "Rust type name")
        .map_err(|message| model.error(kinodyn_model::ErrorKind::Spec { message }))?;
    let mut model = match spec.base {
        None => model.clone(),
        Some(kind) => model.with_base(kind)?,
    };
    if let Some(g) = spec.gravity {
        model.gravity = g;
    }
    // The default list on a moving base adds the centroidal group.
    let kinds = if spec.functions == Kind::defaults() {
        Kind::defaults_for(model.base.kind)
    } else {
        spec.functions.clone()
    };
    // The looped functions whose unrolled form is not even built (their
    // signatures only, for the trait impls), and the others.
    let (unbuilt, built): (Vec<Kind>, Vec<Kind>) = kinds
        .iter()
        .partition(|&&k| looped_unbuilt(&model, spec, k));
    let mut functions = Functions::build_with(&model, &spec.ee, &built, spec.control.as_ref())?;
    // A looped function of the base parameters needs the base set, which
    // the unbuilt ones did not ask for.
    let needs_base = |k: &Kind| k.entry().outputs.iter().any(|(_, d)| d.needs_base());
    if functions.identification.is_none() && unbuilt.iter().any(needs_base) {
        let id = crate::regressor::Identification::of(&model);
        functions.sizes.base_parameters = Some(id.base.columns.len());
        functions.identification = Some(id);
    }
    let at = functions
        .functions
        .iter()
        .position(|f| Kind::from_name(f.name).is_none())
        .unwrap_or(functions.functions.len());
    let signatures: Vec<Function> = unbuilt
        .iter()
        .map(|&k| functions.signature(k, &spec.ee))
        .collect();
    functions.functions.splice(at..at, signatures);
    // Each function lowered once: its count guards the size, heads the
    // file and is what emission prints.
    let programs: Vec<Program> = functions
        .functions
        .iter()
        .map(|f| Program::new(&functions.graph, &f.roots()))
        .collect();
    let counts: Vec<OpCount> = programs.iter().map(OpCount::of_program).collect();
    // Looped where asked for, or where unrolled would be too large.
    let looped: Vec<bool> = functions
        .functions
        .iter()
        .zip(&counts)
        .map(|(f, count)| {
            Kind::from_name(f.name).is_some_and(|k| {
                loopable(&model, spec, k)
                    && match spec.emission {
                        Emission::Looped => true,
                        Emission::Auto => {
                            unbuilt.contains(&k)
                                || count.total() > spec.max_ops
                                || (k.entry().size == Size::Quadratic
                                    && count.total() > LOOP_QUADRATIC_ABOVE_OPS)
                        }
                        Emission::Unrolled => false,
                    }
            })
        })
        .collect();
    for ((f, count), &looped) in functions.functions.iter().zip(&counts).zip(&looped) {
        let ops = count.total();
        if ops > spec.max_ops && !looped {
            return Err(model.error(kinodyn_model::ErrorKind::TooLarge {
                what: format!(
                    "`{}` would emit {ops} operations, above the limit of {} (rustc needs about a millisecond per operation); leave it out of `functions` or raise `max_ops`",
                    f.name, spec.max_ops
                ),
            }));
        }
    }
    let n = model.dof();
    let n_lit = proc_macro2::Literal::usize_unsuffixed(n);
    let (nq, nv) = (model.nq(), model.nv());
    let canon = looped
        .contains(&true)
        .then(|| crate::canonical::Canonical::new(&model));
    let mut fns: Vec<TokenStream> = functions
        .functions
        .iter()
        .zip(&programs)
        .zip(&looped)
        .map(|((f, program), &looped)| match (&canon, looped) {
            (Some(canon), true) => {
                let kind = Kind::from_name(f.name).expect("a looped function is registered");
                let base = functions
                    .identification
                    .as_ref()
                    .map_or(&[][..], |id| &id.base.columns[..]);
                looped::function(spec.scalar.backend(), canon, &model, base, kind, &f.doc)
            }
            _ => emit::lowered_with(spec.scalar.backend(), program, f, nv, nq),
        })
        .collect();
    if let Some(canon) = &canon {
        fns.push(looped::table(canon));
        let kinds: Vec<Kind> = functions
            .functions
            .iter()
            .zip(&looped)
            .filter(|&(_, &looped)| looped)
            .filter_map(|(f, _)| Kind::from_name(f.name))
            .collect();
        fns.push(looped::shared(spec.scalar.backend(), canon, &kinds));
    }
    if let Some(lanes) = spec.batch {
        let batch = crate::backend::Batch {
            inner: spec.scalar.backend(),
            lanes,
        };
        fns.extend(
            functions
                .functions
                .iter()
                .zip(&programs)
                .map(|(f, program)| emit::lowered_with(&batch, program, f, nv, nq)),
        );
    }
    // Placeholders of the registered functions left out: calling one is a
    // compile error naming the option (plain functions only, no `_batch`).
    fns.extend(
        Kind::ALL
            .into_iter()
            .filter(|k| !kinds.contains(k))
            .map(|k| emit::left_out(spec.scalar.backend(), k, &functions.sizes)),
    );
    let joint_names = model.dof_names().into_iter().map(text::string_literal);
    let limits = model.dof_limits();
    let lower = limits
        .iter()
        .map(|l| emit::literal(l.map_or(f64::NEG_INFINITY, |l| l.lower)));
    let upper = limits
        .iter()
        .map(|l| emit::literal(l.map_or(f64::INFINITY, |l| l.upper)));
    let ee = text::string_literal(&spec.ee);
    let [gx, gy, gz] = model.gravity.map(emit::literal);
    let (urdf_text, tracked) = match urdf {
        UrdfEmbed::Tracked { path, text } => {
            let path = text::string_literal(path);
            (
                text::string_literal(text),
                quote! {
                    /// The URDF file, read by the compiler only so that cargo
                    /// rebuilds when it changes (the code embeds the text it
                    /// was generated from, `URDF`).
                    const _URDF_FILE: &[u8] = include_bytes!(#path);
                },
            )
        }
        UrdfEmbed::Inline(text) => (text::string_literal(text), TokenStream::new()),
    };
    let source_path = text::string_literal(&model.source.path);
    let task_scales = if functions.task_scales.is_empty() {
        TokenStream::new()
    } else {
        let k = proc_macro2::Literal::usize_unsuffixed(functions.task_scales.len());
        let scales = functions.task_scales.iter().map(|&x| emit::literal(x));
        quote! {
            /// The fixed row scales `s` of the augmented task that the laws'
            /// damping divides by (`kinodyn_codegen::control`): the reach of
            /// the arm (m) for the position rows, 1 for the rotation rows, and
            /// for each constraint the RMS norm of its gradient over 32 fixed
            /// configurations within the joint limits.
            pub const TASK_SCALES: [f64; #k] = [#(#scales),*];
        }
    };
    // The regressor alone gets `π` and the names its documentation points
    // at, without the base set (which costs a numeric analysis).
    let identification = match &functions.identification {
        Some(id) => identification_constants(&id.parameters, &id.names, Some(&id.base)),
        None if kinds.contains(&Kind::Regressor) => identification_constants(
            &crate::regressor::dynamic_parameters(&model),
            &crate::regressor::parameter_names(&model),
            None,
        ),
        None => TokenStream::new(),
    };
    let base = if model.base.kind.is_moving() {
        let (nq_lit, nv_lit) = (Literal::usize_unsuffixed(nq), Literal::usize_unsuffixed(nv));
        let kind = text::string_literal(model.base.kind.name());
        let q_names = model.configuration_names();
        let v_names = model.velocity_names();
        let q_names = q_names.iter().map(|n| text::string_literal(n));
        let v_names = v_names.iter().map(|n| text::string_literal(n));
        quote! {
            /// The base: `floating` or `planar`.
            pub const BASE: &'static str = #kind;
            /// Entries of the configuration `q`: the base's, then `DOF`.
            pub const NQ: usize = #nq_lit;
            /// Entries of the velocity `v` (and of `v̇`, `τ`, each side of `H`).
            pub const NV: usize = #nv_lit;
            /// Names of the entries of `q`.
            pub const CONFIGURATION_NAMES: [&'static str; #nq_lit] = [#(#q_names),*];
            /// Names of the entries of `v`.
            pub const VELOCITY_NAMES: [&'static str; #nv_lit] = [#(#v_names),*];
        }
    } else {
        quote! {
            /// Entries of the configuration `q` (`DOF` on a fixed base).
            pub const NQ: usize = #n_lit;
            /// Entries of the velocity `v` (`DOF` on a fixed base).
            pub const NV: usize = #n_lit;
        }
    };
    let inherent = quote! {
        #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal)]
        impl #name {
            #base
            /// Degrees of freedom of the joints (the base's not counted).
            pub const DOF: usize = #n_lit;
            /// Joint names, in the order of every vector and matrix index.
            pub const JOINT_NAMES: [&'static str; #n_lit] = [#(#joint_names),*];
            /// Lower position limits (`-inf` for joints without limits).
            pub const LOWER_LIMITS: [f64; #n_lit] = [#(#lower),*];
            /// Upper position limits (`inf` for joints without limits).
            pub const UPPER_LIMITS: [f64; #n_lit] = [#(#upper),*];
            /// The end-effector link.
            pub const END_EFFECTOR: &'static str = #ee;
            /// Gravity in the root frame (m/s²), baked into the dynamics functions.
            pub const GRAVITY: [f64; 3] = [#gx, #gy, #gz];
            /// The URDF text the code was generated from (what `Robot::model()` parses).
            #[doc(hidden)]
            pub const URDF: &'static str = #urdf_text;
            /// Where the URDF was read from.
            pub const URDF_PATH: &'static str = #source_path;
            #tracked
            #task_scales
            #identification
            #(#fns)*
        }
    };
    let traits = if spec.no_std {
        TokenStream::new()
    } else {
        trait_impls(
            &name,
            (nv, nq),
            &functions,
            spec.scalar,
            (!model.is_document_order(), spec.base),
            &limits,
        )
    };
    let mut header = vec![
        format!("Generated by kinodyn-codegen {VERSION}; do not edit."),
        format!(
            "Source: {} (fnv1a64 {:016x}), robot \"{}\", {} DoF, end effector \"{}\".",
            model.source.path, model.source.hash, model.name, n, spec.ee
        ),
        format!("Gravity: {:?} m/s².", model.gravity),

        "Multiply–adds through `mul_add`: fused where the build enables FMA (`-C target-cpu=native`), `a * b + c` otherwise; the two builds' results differ in the last bits.".to_string(),
    ];
    if model.base.kind.is_moving() {
        header.push(format!(
            "Base: {} (q: {nq} entries, v: {nv}; the base's coordinates first).",
            model.base.kind.name()
        ));
    }
    if !model.is_document_order() {
        header.push("Joint order: JOINT_NAMES, not the URDF's document order.".to_string());
    }
    if spec.scalar != Scalar::F64 {
        header.push(format!(
            "Scalar: {} (arguments, arithmetic and results).",
            spec.scalar.name()
        ));
    }
    if spec.no_std {
        header.push("no_std: the inherent functions only (no kinodyn::Robot impl).".to_string());
    }
    if let Some(lanes) = spec.batch {
        header.push(format!(
            "Batch: every function also as `<function>_batch`, {lanes} lanes."
        ));
    }
    header.push("Operation counts:".to_string());
    for ((f, count), &looped) in functions.functions.iter().zip(&counts).zip(&looped) {
        if looped && count.total() == 0 {
            header.push(format!("  {:<18} looped over the bodies", f.name));
        } else if looped {
            header.push(format!(
                "  {:<18} looped over the bodies (unrolled it would be {count})",
                f.name
            ));
        } else {
            header.push(format!("  {:<18} {count}", f.name));
        }
    }
    Ok(RobotCode {
        name,
        counts,
        looped,
        functions,
        inherent,
        traits,
        header,
    })
}

/// The inertial parameters `π` and their names as constants with
/// `dynamic_parameters()` (the regressor), and the base set `base` of the
/// base-parameter functions and the adaptive law when they are generated.
fn identification_constants(
    parameters: &[f64],
    names: &[String],
    base: Option<&crate::base::BaseParameters>,
) -> TokenStream {
    let p = Literal::usize_unsuffixed(parameters.len());
    let values = parameters.iter().map(|&x| emit::literal(x));
    let names = names.iter().map(|name| text::string_literal(name));
    let (base_constants, base_function) = base.map_or_else(Default::default, |base| {
        let pb = Literal::usize_unsuffixed(base.columns.len());
        let columns = base.columns.iter().map(|&c| Literal::usize_unsuffixed(c));
        let values = base.of(parameters).into_iter().map(emit::literal);
        let combinations = base.combinations.iter().map(|terms| {
            let terms = terms.iter().map(|&(k, c)| {
                let k = Literal::usize_unsuffixed(k);
                let c = emit::literal(c);
                quote! { (#k, #c) }
            });
            quote! { &[#(#terms),*] }
        });
        let constants = quote! {
            /// Number of base parameters (the rank of the regressor).
            pub const BASE_PARAMETER_COUNT: usize = #pb;
            /// The regressor columns that make the base regressor.
            pub const BASE_COLUMNS: [usize; #pb] = [#(#columns),*];
            /// The base parameters of the URDF: `τ = Y_b π_b`.
            pub const BASE_PARAMETERS: [f64; #pb] = [#(#values),*];
            /// Each base parameter as `Σ coefficient · π[index]` over the full
            /// parameters: its own column's parameter and those grouped into it.
            pub const BASE_COMBINATIONS: [&'static [(usize, f64)]; #pb] = [#(#combinations),*];
        };
        let function = quote! {
            /// The base parameters of the URDF (`BASE_PARAMETERS`).
            pub const fn base_parameters() -> [f64; #pb] {
                Self::BASE_PARAMETERS
            }
        };
        (constants, function)
    });
    quote! {
        /// Number of inertial parameters: ten per moving body.
        pub const PARAMETERS: usize = #p;
        /// The inertial parameters `π` of the URDF, in the regressor's column
        /// order (`PARAMETER_NAMES`).
        pub const DYNAMIC_PARAMETERS: [f64; #p] = [#(#values),*];
        /// The name of each inertial parameter: `m`, `mc_x`, `mc_y`, `mc_z`,
        /// `I_xx`, `I_xy`, `I_yy`, `I_xz`, `I_yz`, `I_zz` of a body (inertia
        /// about its origin, in its joint's URDF link frame), with the link.
        pub const PARAMETER_NAMES: [&'static str; #p] = [#(#names),*];
        #base_constants

        /// The inertial parameters `π` of the URDF (`DYNAMIC_PARAMETERS`).
        pub const fn dynamic_parameters() -> [f64; #p] {
            Self::DYNAMIC_PARAMETERS
        }
        #base_function
    }
}

impl RobotCode {
    /// A standalone source file: header comment, `pub struct Name;` and the impl.
    pub fn to_file(&self) -> String {
        let ident = &self.name;
        let inherent = &self.inherent;
        let traits = &self.traits;
        let tokens = quote! {
            /// A robot generated by kinodyn.
            #[derive(Clone, Copy, Debug, Default)]
            pub struct #ident;
            #inherent
            #traits
        };
        let body = emit::format_file(tokens).expect("generated tokens parse as a file");
        let mut out = String::new();
        for line in &self.header {
            out.push_str("// ");
            out.push_str(&text::comment(line));
            out.push('\n');
        }
        out.push('\n');
        out.push_str(&body);
        out
    }
}

/// The `kinodyn::Robot` impl and, for each registry group whose functions
/// were all generated, its runtime trait with nalgebra types; `reordered`:
/// the DoFs are not in document order, so `model()` puts them in
/// `JOINT_NAMES` order.
fn trait_impls(
    name: &proc_macro2::Ident,
    (n, nq): (usize, usize),
    functions: &Functions,
    scalar: Scalar,
    (reordered, base): (bool, Option<kinodyn_model::BaseKind>),
    limits: &[Option<kinodyn_model::Limits>],
) -> TokenStream {
    let n_lit = proc_macro2::Literal::usize_unsuffixed(n);
    let nq_lit = proc_macro2::Literal::usize_unsuffixed(nq);
    // On a moving base: `Robot<NV, NQ>`, the velocity names, the limits of q.
    let moving = functions.sizes.dof != functions.dof;
    let signatures = functions.functions.iter().map(|f| {
        let fname = f.name;
        let args = f.args.iter().map(Arg::name);
        quote! { ::kinodyn::robot::Signature { name: #fname, args: &[#(#args),*] } }
    });
    let arms = functions
        .functions
        .iter()
        .filter(|f| f.args.iter().all(Arg::is_array))
        .map(|f| {
            let Call {
                fname,
                args,
                outs,
                pattern,
            } = Call::of(f);
            let conv = quote! { ::kinodyn::robot::convert };
            let fname_str = f.name;
            // In f32: f64 in, f32 arithmetic, f64 out (what the check harness compares).
            let single = scalar == Scalar::F32;
            // Slices to arrays: a wrong length is `None`.
            let sized = f.args.iter().zip(&args).map(|(arg, a)| {
                let len = if matches!(arg, Arg::Q) {
                    &nq_lit
                } else {
                    &n_lit
                };
                quote! { let #a: &[f64; #len] = (*#a).try_into().ok()?; }
            });
            let narrow = args
                .iter()
                .filter(|_| single)
                .map(|a| quote! { let #a = #conv::narrow(#a); });
            let call = args.iter().map(|a| {
                if single {
                    quote! { &#a }
                } else {
                    quote! { #a }
                }
            });
            let flat = f
                .outputs
                .iter()
                .zip(&outs)
                .map(|(o, v)| match (&o.shape, single) {
                    (Shape::Scalar, true) => quote! { vec![f64::from(#v)] },
                    (Shape::Scalar, false) => quote! { vec![#v] },
                    (Shape::Vector(_), true) => quote! { #conv::widen(&#v) },
                    (Shape::Vector(_), false) => quote! { #v.to_vec() },
                    (Shape::Matrix(..), _) => quote! { #conv::flatten(&#v) },
                });
            quote! {
                (#fname_str, [#(#args),*]) => {
                    #(#sized)*
                    #(#narrow)*
                    let #pattern = Self::#fname(#(#call),*);
                    Some(vec![#(#flat),*])
                }
            }
        });
    let mut reorder = if reordered {
        quote! { .and_then(|model| model.with_joint_order(&#name::JOINT_NAMES)) }
    } else {
        TokenStream::new()
    };
    // A base given as an option, as the generation applied it.
    if let Some(kind) = base {
        let variant = format_ident!("{}", format!("{kind:?}"));
        reorder.extend(quote! {
            .and_then(|model| model.with_base(::kinodyn::model::BaseKind::#variant))
        });
    }
    let (sizes, names, (lower, upper), allow) = if moving {
        // The limits of q: none on the base's coordinates, then the joints'.
        let base = nq - limits.len();
        let bound = |pick: fn(&kinodyn_model::Limits) -> f64, none: f64| {
            let values = std::iter::repeat_n(none, base)
                .chain(limits.iter().map(|l| l.as_ref().map_or(none, pick)))
                .map(emit::literal);
            quote! { [#(#values),*] }
        };
        let lower = bound(|l| l.lower, f64::NEG_INFINITY);
        let upper = bound(|l| l.upper, f64::INFINITY);
        // Literals such as ±2π, as the inherent impl's allow.
        let allow = quote! {
            #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal)]
        };
        (
            quote! { #n_lit, #nq_lit },
            quote! { #name::VELOCITY_NAMES },
            (lower, upper),
            allow,
        )
    } else {
        (
            quote! { #n_lit },
            quote! { #name::JOINT_NAMES },
            (
                quote! { #name::LOWER_LIMITS },
                quote! { #name::UPPER_LIMITS },
            ),
            TokenStream::new(),
        )
    };
    let robot = quote! {
        #allow
        impl ::kinodyn::Robot<#sizes> for #name {
            const JOINT_NAMES: [&'static str; #n_lit] = #names;
            const LOWER_LIMITS: [f64; #nq_lit] = #lower;
            const UPPER_LIMITS: [f64; #nq_lit] = #upper;
            const END_EFFECTOR: &'static str = #name::END_EFFECTOR;
            const GRAVITY: [f64; 3] = #name::GRAVITY;
            const FUNCTIONS: &'static [::kinodyn::robot::Signature] = &[#(#signatures),*];

            fn model() -> ::kinodyn::Model {
                let mut model = ::kinodyn::Model::from_urdf_str(#name::URDF, #name::URDF_PATH)
                    #reorder
                    .expect("the URDF was validated when this code was generated");
                model.gravity = #name::GRAVITY;
                model
            }

            fn evaluate(name: &str, args: &[&[f64]]) -> Option<Vec<Vec<f64>>> {
                match (name, args) {
                    #(#arms)*
                    _ => None,
                }
            }
        }
    };
    let groups = Group::ALL.into_iter().filter_map(|group| {
        if scalar != Scalar::F64 || moving {
            return None; // the nalgebra traits are in f64, one size for q and v
        }
        let path = format_ident!("{}", group.runtime_trait()?);
        let members: Vec<&Function> = group
            .kinds()
            .iter()
            .map(|k| functions.get(k.name()))
            .collect::<Option<_>>()?;
        let methods = members.iter().map(|f| typed_method(name, n, f));
        Some(quote! {
            impl ::kinodyn::#path<#n_lit> for #name {
                #(#methods)*
            }
        })
    });
    quote! { #robot #(#groups)* }
}

/// A trait method with nalgebra types over the plain-array function `f`:
/// each argument an `SVector`, a `position` and `rotation` pair an
/// `Isometry3`, a vector an `SVector`, a matrix an `SMatrix`, a scalar `f64`.
fn typed_method(name: &proc_macro2::Ident, n: usize, f: &Function) -> TokenStream {
    let n_lit = proc_macro2::Literal::usize_unsuffixed(n);
    let conv = quote! { ::kinodyn::robot::convert };
    let na = quote! { ::kinodyn::nalgebra };
    let Call {
        fname,
        args,
        outs,
        pattern,
    } = Call::of(f);
    let (mut types, mut values) = (Vec::new(), Vec::new());
    let mut k = 0;
    while k < f.outputs.len() {
        let (o, v) = (&f.outputs[k], &outs[k]);
        let pose =
            o.name == "position" && f.outputs.get(k + 1).is_some_and(|r| r.name == "rotation");
        if pose {
            let r = &outs[k + 1];
            types.push(quote! { #na::Isometry3<f64> });
            values.push(quote! { #conv::pose(#v, #r) });
            k += 2;
            continue;
        }
        match o.shape {
            Shape::Scalar => {
                types.push(quote! { f64 });
                values.push(quote! { #v });
            }
            Shape::Vector(len) => {
                let len = proc_macro2::Literal::usize_unsuffixed(len);
                types.push(quote! { #na::SVector<f64, #len> });
                values.push(quote! { #conv::vector(#v) });
            }
            Shape::Matrix(r, c) => {
                let (r, c) = (
                    proc_macro2::Literal::usize_unsuffixed(r),
                    proc_macro2::Literal::usize_unsuffixed(c),
                );
                types.push(quote! { #na::SMatrix<f64, #r, #c> });
                values.push(quote! { #conv::matrix(#v) });
            }
        }
        k += 1;
    }
    let (ret, value) = if types.len() == 1 {
        (types.remove(0), values.remove(0))
    } else {
        (quote! { (#(#types),*) }, quote! { (#(#values),*) })
    };
    quote! {
        #[inline]
        fn #fname(#(#args: &#na::SVector<f64, #n_lit>),*) -> #ret {
            let #pattern = #name::#fname(#(&#conv::array(#args)),*);
            #value
        }
    }
}

/// The pieces of a call of a generated function: its name, its argument
/// names, one name per output (`o0`, `o1`, …) and the pattern binding them.
struct Call {
    fname: proc_macro2::Ident,
    args: Vec<proc_macro2::Ident>,
    outs: Vec<proc_macro2::Ident>,
    pattern: TokenStream,
}

impl Call {
    fn of(f: &Function) -> Call {
        let args = f
            .args
            .iter()
            .map(|a| format_ident!("{}", a.name()))
            .collect();
        let outs: Vec<proc_macro2::Ident> = (0..f.outputs.len())
            .map(|i| format_ident!("o{}", i))
            .collect();
        let pattern = if outs.len() == 1 {
            quote! { #(#outs)* }
        } else {
            quote! { (#(#outs),*) }
        };
        Call {
            fname: format_ident!("{}", f.name),
            args,
            outs,
            pattern,
        }
    }
}
