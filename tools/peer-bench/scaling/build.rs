//! Writes the synthetic robots of `robots.rs` as URDF (`kinodyn::synthetic`,
//! fixed seeds) into OUT_DIR and generates each with `kinodyn_codegen::Builder`:
//! `fk_jacobian`, `inverse_dynamics`, `mass_matrix`, `forward_dynamics`,
//! end effector `ee`, emission `SCALING_EMISSION` (`auto`, the default:
//! unrolled, the quadratic functions looped above 32 DoF and any function
//! looped where unrolled it would exceed `max_ops`; or `looped`, `unrolled`).
//!
//! Each robot is generated a second time as `<Name>Looped` with τ, H and
//! forward dynamics only, `Emission::Looped` (the looped column of the table
//! at the sizes where `auto` unrolls).
//!
//! `SCALING_ROBOTS=a,b,...` generates only these robots (default: all).
//! Also writes `scaling_robots.rs` (included by `src/lib.rs`): two modules per
//! robot, the macro `for_each_robot!` over them, and per robot the form each
//! function got (`looped` when its doc comment says "Looped over", else
//! `unrolled`), its cost line (operation counts; looped functions have
//! none) and the generated files' sizes.
use std::fmt::Write as _;
use std::path::Path;

use kinodyn_codegen::functions::Kind;
use kinodyn_codegen::robot::Emission;

include!("robots.rs");

const FUNCTIONS: [Kind; 4] = [
    Kind::FkJacobian,
    Kind::InverseDynamics,
    Kind::MassMatrix,
    Kind::ForwardDynamics,
];

/// The functions of the looped variant (`fk_jacobian` has no looped form).
const LOOPED: [Kind; 3] = [
    Kind::InverseDynamics,
    Kind::MassMatrix,
    Kind::ForwardDynamics,
];

/// The doc comment right above `pub fn <name>(` (its attributes skipped).
fn doc<'a>(text: &'a str, name: &str) -> Result<Vec<&'a str>, String> {
    let at = text
        .find(&format!("pub fn {name}("))
        .ok_or_else(|| format!("no `pub fn {name}(` in the generated file"))?;
    let mut doc = Vec::new();
    for line in text[..at].lines().rev() {
        let t = line.trim();
        if let Some(d) = t.strip_prefix("///") {
            doc.push(d.trim());
        } else if t.ends_with(';') || t.ends_with('}') || t.ends_with('{') {
            break; // the end of the previous item
        }
    }
    doc.reverse();
    if doc.is_empty() {
        return Err(format!("`{name}` has no doc comment"));
    }
    Ok(doc)
}

/// `looped` when the doc comment says "Looped over" (codegen/src/looped), else `unrolled`.
fn form(doc: &[&str]) -> &'static str {
    if doc.iter().any(|l| l.contains("Looped over")) {
        "looped"
    } else {
        "unrolled"
    }
}

/// The doc comment's `Cost:` line (operation counts), without the prefix.
fn cost(doc: &[&str]) -> String {
    doc.iter()
        .find_map(|l| l.strip_prefix("Cost:"))
        .map_or(String::new(), |c| {
            c.trim().trim_end_matches('.').replace('"', "'")
        })
}

/// Generates `functions` of the URDF at `urdf` as `ty` into `out/<file>.rs`;
/// returns the file's text and the seconds it took.
fn generate(
    urdf: &Path,
    ty: &str,
    file: &str,
    functions: &[Kind],
    emission: Emission,
    out: &str,
) -> (String, f64) {
    let t0 = std::time::Instant::now();
    if let Err(e) = kinodyn_codegen::Builder::new(urdf)
        .name(ty)
        .end_effector(kinodyn::synthetic::EE_LINK)
        .functions(functions)
        .emission(emission)
        .file_name(&format!("{file}.rs"))
        .write(out)
    {
        eprintln!("error: {file}: {e}");
        std::process::exit(1);
    }
    let secs = t0.elapsed().as_secs_f64();
    let path = Path::new(out).join(format!("{file}.rs"));
    let text = std::fs::read_to_string(&path).expect("read the generated file");
    (text, secs)
}

/// Per function of `functions`: its name, form and cost in the generated `text`.
fn forms(robot: &str, text: &str, functions: &[Kind]) -> Vec<(&'static str, &'static str, String)> {
    functions
        .iter()
        .map(|k| match doc(text, k.name()) {
            Ok(d) => (k.name(), form(&d), cost(&d)),
            Err(e) => {
                eprintln!("error: {robot}: {e}");
                std::process::exit(1);
            }
        })
        .collect()
}

fn main() {
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    println!("cargo::rerun-if-changed=robots.rs");
    println!("cargo::rerun-if-env-changed=SCALING_ROBOTS");
    println!("cargo::rerun-if-env-changed=SCALING_EMISSION");
    let wanted = std::env::var("SCALING_ROBOTS").unwrap_or_default();
    let wanted: Vec<&str> = wanted.split(',').filter(|s| !s.is_empty()).collect();
    for w in &wanted {
        if !SCALING_ROBOTS.iter().any(|r| r.0 == *w) {
            eprintln!("error: SCALING_ROBOTS names an unknown robot {w}");
            std::process::exit(1);
        }
    }
    let emission_name = std::env::var("SCALING_EMISSION").unwrap_or_else(|_| "auto".into());
    let Some(emission) = Emission::from_name(&emission_name) else {
        eprintln!("error: SCALING_EMISSION={emission_name}: auto, unrolled or looped");
        std::process::exit(1);
    };
    let mut dispatch = String::new();
    let mut each = String::new();
    let mut info = String::new();
    for &(name, joints, branching, seed) in SCALING_ROBOTS {
        if !wanted.is_empty() && !wanted.contains(&name) {
            continue;
        }
        let text = kinodyn::synthetic::random_urdf(
            &mut kinodyn::Rng::new(seed),
            &scaling_spec(joints, branching),
        );
        let urdf = Path::new(&out).join(format!("{name}.urdf"));
        std::fs::write(&urdf, &text).expect("write the URDF");
        let ty = format!("{}{}", name[..1].to_uppercase(), &name[1..]);
        let (generated, gen_s) = generate(&urdf, &ty, name, &FUNCTIONS, emission, &out);
        // The same robot with τ, H and forward dynamics looped (the form
        // `auto` gives above 32 DoF), for the `looped` column at every size.
        let looped_ty = format!("{ty}Looped");
        let looped_name = format!("{name}_looped");
        let (looped, _) = generate(
            &urdf,
            &looped_ty,
            &looped_name,
            &LOOPED,
            Emission::Looped,
            &out,
        );
        let _ = writeln!(
            dispatch,
            "/// `{name}`: {joints} revolute joints, branching {branching}, seed {seed}.\npub mod {name} {{ include!(concat!(env!(\"OUT_DIR\"), \"/{name}.rs\")); }}\n/// `{name}` with τ, H and forward dynamics looped.\npub mod {looped_name} {{ include!(concat!(env!(\"OUT_DIR\"), \"/{looped_name}.rs\")); }}"
        );
        let _ = writeln!(
            each,
            "        $m!({name}, {name}::{ty}, {looped_name}::{looped_ty}, {joints});"
        );
        let looped_forms = forms(name, &looped, &LOOPED);
        if looped_forms.iter().any(|(_, form, _)| *form != "looped") {
            eprintln!("error: {name}: Emission::Looped left a function unrolled: {looped_forms:?}");
            std::process::exit(1);
        }
        let list: Vec<String> = forms(name, &generated, &FUNCTIONS)
            .iter()
            .map(|(f, form, cost)| format!("(\"{f}\", \"{form}\", \"{cost}\")"))
            .collect();
        let _ = writeln!(
            info,
            "    RobotInfo {{ name: \"{name}\", joints: {joints}, branching: {branching:?}, seed: {seed}, emission: \"{emission_name}\", source_bytes: {}, looped_source_bytes: {}, generate_s: {gen_s:.3}, functions: &[{}] }},",
            generated.len(),
            looped.len(),
            list.join(", ")
        );
    }
    let file = format!(
        "{dispatch}\n/// Calls `$m!(name, Type, LoopedType, DOF)` for every generated robot.\n#[macro_export]\nmacro_rules! for_each_robot {{\n    ($m:ident) => {{\n{each}    }};\n}}\n\n/// What build.rs generated.\npub const GENERATED: &[RobotInfo] = &[\n{info}];\n"
    );
    std::fs::write(Path::new(&out).join("scaling_robots.rs"), file)
        .expect("write scaling_robots.rs");
}
