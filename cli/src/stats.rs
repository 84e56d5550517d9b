//! `kinodyn stats URDF --ee LINK [--base fixed|floating|planar] [--json]`:
//! operation counts of each generated function, its multiply–adds and
//! critical path, emitted lines and generation time (on a floating or planar
//! base, of the functions generated there: by default the kinematics,
//! dynamics, energy and centroidal groups).

use std::path::Path;
use std::time::Instant;

use kinodyn_codegen::functions::Kind;
use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
use kinodyn_codegen::stats::Schedule;
use serde::Serialize;

use crate::error::Result;
use crate::robot;

/// Options of the command.
pub struct Options<'a> {
    /// The URDF.
    pub urdf: &'a Path,
    /// The end-effector link.
    pub ee: &'a str,
    /// Gravity baked into the dynamics (default: the model's).
    pub gravity: Option<[f64; 3]>,
    /// The functions (default: `Kind::defaults()`, all but the derivatives and the regressors).
    pub functions: Option<&'a [Kind]>,
    /// JSON instead of a table.
    pub json: bool,
    /// `--base`, when given.
    pub base: Option<kinodyn_model::BaseKind>,
}

#[derive(Serialize)]
struct Stats<'a> {
    robot: &'a str,
    dof: usize,
    /// `fixed`, `floating` or `planar`.
    base: &'static str,
    /// Entries of q (the base's, then the DoFs).
    nq: usize,
    /// Entries of v.
    nv: usize,
    ee: &'a str,
    /// Model → simplified graph → tokens, seconds.
    generation_seconds: f64,
    /// Tokens → formatted file (prettyplease), seconds.
    format_seconds: f64,
    /// Lines of the whole emitted file.
    lines: usize,
    functions: Vec<FunctionStats>,
}

#[derive(Serialize)]
struct FunctionStats {
    name: &'static str,
    /// `unrolled` (straight-line code: the counts below are what it
    /// executes) or `looped` (loops over the bodies: the counts are null).
    emission: &'static str,
    add: Option<usize>,
    mul: Option<usize>,
    div: Option<usize>,
    sqrt: Option<usize>,
    sin_cos: Option<usize>,
    total: Option<usize>,
    /// Multiply–adds written as one `mul_add` (fused with FMA; each also
    /// one of `add` and one of `mul`).
    mul_add: Option<usize>,
    /// Critical path in cycles of the latency model (add, mul 4; div 14;
    /// sqrt 18; sin_cos 80), without FMA.
    critical_path: Option<u32>,
    /// The same with FMA (a `mul_add` one operation of 4).
    critical_path_fma: Option<u32>,
    /// Lines of the function in the emitted file (doc comment included).
    lines: usize,
}

/// Runs the command.
pub fn run(opts: &Options) -> Result<()> {
    let loaded = robot::load(opts.urdf)?;
    let model = &robot::with_base(loaded.model, opts.base)?;
    robot::end_effector(model, opts.ee)?;
    let name = kinodyn_codegen::robot::type_name(&model.name);
    let mut spec = RobotSpec::new(&name, opts.ee);
    spec.gravity = opts.gravity;
    spec.base = robot::base_option(model);
    if let Some(kinds) = opts.functions {
        spec.functions = kinds.to_vec();
    }
    let start = Instant::now();
    let code = generate(model, &spec, &UrdfEmbed::Inline(loaded.text.clone()))?;
    let generation = start.elapsed().as_secs_f64();
    let start = Instant::now();
    let file = code.to_file();
    let format = start.elapsed().as_secs_f64();
    let functions: Vec<FunctionStats> = code
        .functions
        .functions
        .iter()
        .zip(&code.counts)
        .zip(&code.looped)
        .map(|((f, c), &looped)| {
            // A looped function's counts are not what it executes.
            let known = |x| (!looped).then_some(x);
            let s = (!looped).then(|| Schedule::of(&code.functions.graph, &f.roots()));
            FunctionStats {
                name: f.name,
                emission: if looped { "looped" } else { "unrolled" },
                add: known(c.add),
                mul: known(c.mul),
                div: known(c.div),
                sqrt: known(c.sqrt),
                sin_cos: known(c.sin_cos),
                total: known(c.total()),
                mul_add: s.map(|s| s.mul_add),
                critical_path: s.map(|s| s.path),
                critical_path_fma: s.map(|s| s.path_fma),
                lines: function_lines(&file, f.name),
            }
        })
        .collect();
    let stats = Stats {
        robot: &model.name,
        dof: model.dof(),
        base: model.base.kind.name(),
        nq: model.nq(),
        nv: model.nv(),
        ee: opts.ee,
        generation_seconds: generation,
        format_seconds: format,
        lines: file.lines().count(),
        functions,
    };
    if opts.json {
        return crate::print_json(&stats);
    }
    let mut out = crate::output::Text::default();
    let base = if model.base.kind.is_moving() {
        format!(
            " on {} (q: {} entries, v: {})",
            robot::base_phrase(model.base.kind),
            stats.nq,
            stats.nv
        )
    } else {
        String::new()
    };
    out.line(format!(
        "{}: robot \"{}\", {} DoF{base}, end effector \"{}\"",
        opts.urdf.display(),
        stats.robot,
        stats.dof,
        stats.ee
    ));
    out.line(format!(
        "generation {:.3} s, formatting {:.3} s, {} lines emitted",
        stats.generation_seconds, stats.format_seconds, stats.lines
    ));
    out.line(format!(
        "{:<18} {:>7} {:>7} {:>5} {:>5} {:>7} {:>7} {:>7} {:>7} {:>8} {:>7}",
        "function",
        "add",
        "mul",
        "div",
        "sqrt",
        "sin_cos",
        "total",
        "mul_add",
        "path",
        "path_fma",
        "lines"
    ));
    for f in &stats.functions {
        let Some(total) = f.total else {
            out.line(format!(
                "{:<18} {:>57} {:>7}",
                f.name, "looped over the bodies (no straight-line count)", f.lines
            ));
            continue;
        };
        let n = |x: Option<usize>| x.unwrap_or_default();
        let p = |x: Option<u32>| x.unwrap_or_default();
        out.line(format!(
            "{:<18} {:>7} {:>7} {:>5} {:>5} {:>7} {:>7} {:>7} {:>7} {:>8} {:>7}",
            f.name,
            n(f.add),
            n(f.mul),
            n(f.div),
            n(f.sqrt),
            n(f.sin_cos),
            total,
            n(f.mul_add),
            p(f.critical_path),
            p(f.critical_path_fma),
            f.lines
        ));
    }
    out.flush()
}

/// Lines of the inherent function `name` in the formatted file: from its
/// doc comment and attributes to its closing brace (0 when not found).
fn function_lines(file: &str, name: &str) -> usize {
    let lines: Vec<&str> = file.lines().collect();
    let signature = format!("    pub fn {name}(");
    let Some(start) = lines.iter().position(|l| l.starts_with(&signature)) else {
        return 0;
    };
    // Doc comments, attributes and attribute continuation lines above it.
    let mut first = start;
    while first > 0 {
        let l = lines[first - 1];
        if l.starts_with("    ///")
            || l.starts_with("    #[")
            || l.starts_with("    )]")
            || l.starts_with("        ")
        {
            first -= 1;
        } else {
            break;
        }
    }
    match lines[start..].iter().position(|l| *l == "    }") {
        Some(end) => start + end + 1 - first,
        None => 0,
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn counts_doc_attributes_and_body() {
        let file = "impl X {\n    pub const A: usize = 1;\n    /// Doc.\n    #[allow(\n        clippy::x\n    )]\n    pub fn f(q: &[f64; 1]) -> f64 {\n        q[0]\n    }\n    /// G.\n    pub fn g() {}\n}\n";
        assert_eq!(super::function_lines(file, "f"), 7);
        assert_eq!(super::function_lines(file, "h"), 0);
    }
}
