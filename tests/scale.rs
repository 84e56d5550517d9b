//! Scale: how generation grows with the robot, and the tool behind
//! `tools/scale.sh` (which also measures rustc on the emitted files).
//!
//! The robots are [`scale_urdf`]: seeded synthetic chains and trees without
//! fixed joints, an end-effector link at the last body. The measured table,
//! and the size limits derived from it, are in `tests/README.md`
//! ("Scale").
//!
//! ```sh
//! # one generation, for tools/scale.sh (time and RSS measured outside):
//! KINODYN_SCALE="chain 50" KINODYN_SCALE_FUNCTIONS=mass_matrix \
//!   KINODYN_SCALE_OUT=/tmp/chain50.rs \
//!   cargo test --release -p kinodyn-tests --test scale -- --ignored --exact scale_generate
//! ```

use std::time::Instant;

use kinodyn::Rng;
use kinodyn::synthetic::{EE_LINK, SyntheticSpec, random_urdf};
use kinodyn_codegen::functions::{Functions, Kind};
use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
use kinodyn_codegen::stats::OpCount;
use kinodyn_model::Model;

/// The URDF of the scale robot `shape` (`chain` or `tree`) with `joints` moving joints.
fn scale_urdf(shape: &str, joints: usize) -> String {
    let mut spec = match shape {
        "chain" => SyntheticSpec::chain(joints),
        "tree" => SyntheticSpec::tree(joints),
        other => panic!("unknown shape {other:?} (chain or tree)"),
    };
    spec.fixed = 0.0;
    spec.quirks = false;
    random_urdf(&mut Rng::new(42), &spec)
}

fn scale_model(shape: &str, joints: usize) -> Model {
    Model::from_urdf_str(&scale_urdf(shape, joints), &format!("{shape}{joints}.urdf"))
        .expect("the synthetic generator writes valid URDFs")
}

/// What one generation measured.
struct Measured {
    ops: Vec<(&'static str, OpCount)>,
    nodes: usize,
    lines: usize,
    bytes: usize,
    build_seconds: f64,
    total_seconds: f64,
    file: String,
}

fn measure(model: &Model, kinds: &[Kind]) -> Measured {
    let start = Instant::now();
    let functions = Functions::build(model, EE_LINK, kinds).expect("the end effector exists");
    let build_seconds = start.elapsed().as_secs_f64();
    let ops = functions
        .functions
        .iter()
        .map(|f| (f.name, OpCount::of(&functions.graph, &f.roots())))
        .collect();
    let nodes = functions.graph.len();
    drop(functions);
    let mut spec = RobotSpec::new("Scaled", EE_LINK);
    spec.functions = kinds.to_vec();
    let code = generate(model, &spec, &UrdfEmbed::Inline(String::new())).expect("generates");
    let file = code.to_file();
    Measured {
        ops,
        nodes,
        lines: file.lines().count(),
        bytes: file.len(),
        build_seconds,
        total_seconds: start.elapsed().as_secs_f64(),
        file,
    }
}

/// The tool: one generation described by the environment (see the module doc).
/// Prints one line `dof links nodes ops lines bytes build_s total_s`.
#[test]
#[ignore = "a measuring tool for tools/scale.sh"]
fn scale_generate() {
    let what = std::env::var("KINODYN_SCALE").unwrap_or_else(|_| "chain 10".into());
    let (shape, joints) = what
        .split_once(' ')
        .expect("KINODYN_SCALE=\"chain|tree N\"");
    let joints: usize = joints.trim().parse().expect("a joint count");
    let kinds: Vec<Kind> = match std::env::var("KINODYN_SCALE_FUNCTIONS") {
        Ok(list) if list != "all" => list
            .split(',')
            .map(|k| Kind::from_name(k).unwrap_or_else(|| panic!("unknown function {k}")))
            .collect(),
        _ => Kind::defaults(),
    };
    let model = scale_model(shape, joints);
    let m = measure(&model, &kinds);
    let ops: usize = m.ops.iter().map(|(_, c)| c.total()).sum();
    if let Ok(out) = std::env::var("KINODYN_SCALE_OUT") {
        std::fs::write(out, &m.file).expect("KINODYN_SCALE_OUT is writable");
    }
    println!(
        "SCALE\t{}\t{}\t{}\t{}\t{}\t{}\t{:.2}\t{:.2}",
        model.dof(),
        model.frames.len(),
        m.nodes,
        ops,
        m.lines,
        m.bytes,
        m.build_seconds,
        m.total_seconds
    );
}

/// `tests/fixtures/scale/` holds the robots `build.rs` compiles (their cheap
/// functions) for `generated.rs` to check; they must be what [`scale_urdf`]
/// writes. `KINODYN_BLESS=1` rewrites them.
#[test]
fn scale_fixtures_are_current() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/scale");
    for (shape, joints) in [("chain", 50), ("tree", 198)] {
        let path = format!("{dir}/{shape}{joints}.urdf");
        let text = scale_urdf(shape, joints);
        if std::env::var_os("KINODYN_BLESS").is_some() {
            std::fs::write(&path, &text).expect("writable");
        }
        let stored = std::fs::read_to_string(&path).expect("the fixture exists");
        assert!(
            stored == text,
            "{path} is stale: KINODYN_BLESS=1 cargo test --test scale"
        );
    }
}

/// The 200-link tree generates its cheap functions quickly and with op
/// counts in the measured range (guards against a complexity regression).
#[test]
fn tree_of_200_links_generates() {
    let model = scale_model("tree", 198);
    assert!(model.frames.len() >= 200, "{} links", model.frames.len());
    assert_eq!(model.dof(), 198);
    let kinds = [
        Kind::FkJacobian,
        Kind::JdotQd,
        Kind::Gravity,
        Kind::InverseDynamics,
    ];
    let m = measure(&model, &kinds);
    let total: usize = m.ops.iter().map(|(_, c)| c.total()).sum();
    assert!(total < 100_000, "{total} ops");
    assert!(m.total_seconds < 120.0, "{:.1} s", m.total_seconds);
}
