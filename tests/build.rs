//! Generates, at build time, every robot the compiled checks cover: the
//! bundled robots, the Pinocchio fixture arms and the synthetic trees.
//! `generated.rs` includes `OUT_DIR/robots.rs`: one module and one test per robot
//! (the scale robots with their cheap functions only);
//! `robustness.rs` includes `OUT_DIR/robustness.rs`.

use std::fmt::Write as _;
use std::path::Path;

use kinodyn_codegen::functions::Kind;

/// `(URDF relative to the workspace root, end-effector link)`.
const NAMED: &[(&str, &str)] = &[
    ("robots/panda.urdf", "panda_hand_tcp"),
    ("robots/panda_fingers.urdf", "panda_rightfinger"),
    ("robots/ur5.urdf", "tool0"),
    ("robots/double_pendulum_continuous.urdf", "link2"),
    ("robots/extra/allegro_right_hand.urdf", "link_15.0_tip"),
    (
        "robots/extra/baxter_left_arm.urdf",
        "l_gripper_r_finger_tip",
    ),
    ("robots/extra/kinova_j2s6s200.urdf", "j2s6s200_end_effector"),
    ("robots/extra/kuka_iiwa.urdf", "lbr_iiwa_link_7"),
    ("robots/extra/panda_mimic.urdf", "panda_rightfinger"),
    (
        "robots/extra/tiago_pro.urdf",
        "gripper_left_fingertip_left_link",
    ),
    ("robots/extra/ur10.urdf", "tool0"),
    ("robots/extra/xarm7.urdf", "link_eef"),
    ("robots/extra/z1.urdf", "gripperMover"),
    // Names that try to inject code (see the file); the end effector too.
    (
        "tests/fixtures/hostile/names.urdf",
        "tip\r\npub fn injected() {}\u{2028}\"#; r#\"\\",
    ),
];

/// The modules `tests/robustness.rs` includes (compiled a second time there).
const ROBUSTNESS: &[&str] = &[
    "r_panda",
    "r_ur5",
    "r_tiny_inertia",
    "r_huge_inertia",
    "r_parallel_axes",
];

/// What the scale robots compile: their kinematics, gravity and inverse
/// dynamics (seconds of rustc); H, C and forward dynamics of a 50-joint chain
/// take minutes (measured in tests/README.md, "Scale").
const SCALE_FUNCTIONS: &[Kind] = &[
    Kind::Fk,
    Kind::Jacobian,
    Kind::FkJacobian,
    Kind::JdotQd,
    Kind::Gravity,
    Kind::InverseDynamics,
];

/// The floating UR5's functions in `scalar = generic` (tests/generic.rs;
/// the same list as its `derive_robot` there).
const FLOATING_GENERIC: [Kind; 8] = [
    Kind::FkJacobian,
    Kind::MassMatrix,
    Kind::Coriolis,
    Kind::InverseDynamics,
    Kind::ForwardDynamics,
    Kind::CenterOfMass,
    Kind::CentroidalMap,
    Kind::InverseDynamicsDerivatives,
];

/// The functions of the looped 60-joint chain and 120-joint tree: those
/// with a looped form (every registered function but the kinematics and
/// the energies), and the kinematics (unrolled: linear in the size).
const LOOPED_LARGE: [Kind; 17] = [
    Kind::Fk,
    Kind::Jacobian,
    Kind::MassMatrix,
    Kind::Coriolis,
    Kind::GravityDerivatives,
    Kind::InverseDynamicsDerivatives,
    Kind::InverseMassMatrix,
    Kind::ForwardDynamicsDerivatives,
    Kind::Gravity,
    Kind::InverseDynamics,
    Kind::NonlinearEffects,
    Kind::ForwardDynamics,
    Kind::CenterOfMass,
    Kind::CentroidalMap,
    Kind::Regressor,
    Kind::BaseRegressor,
    Kind::AdaptiveRegressor,
];

/// The robots whose dynamics derivatives and regressors (groups
/// `derivatives` and `identification`, off by default) are compiled and
/// checked too: revolute, prismatic and mimic
/// joints, chains and trees, within a few seconds of rustc each. Every
/// Pinocchio fixture robot is checked through the graph interpreter in
/// `codegen/tests/pinocchio_interpreted.rs`.
const DERIVATIVES: &[&str] = &[
    "robots/panda.urdf",
    "robots/ur5.urdf",
    "robots/double_pendulum_continuous.urdf",
    "robots/extra/panda_mimic.urdf",
    "robots/extra/z1.urdf",
    "tests/fixtures/synthetic/chain02.urdf",
    "tests/fixtures/synthetic/chain04.urdf",
    "tests/fixtures/synthetic/chain05.urdf",
    "tests/fixtures/synthetic/mimic04.urdf",
    "tests/fixtures/synthetic/tree04.urdf",
    "tests/fixtures/synthetic/tree05.urdf",
    "tests/fixtures/synthetic/tree09.urdf",
];

/// The robots also generated in `f32` (`scalar = f32`) and checked against
/// the `f64` reference by `single.rs`: revolute, prismatic, continuous and
/// mimic joints, chains and trees.
const SINGLE: &[&str] = &[
    "robots/panda.urdf",
    "robots/ur5.urdf",
    "robots/double_pendulum_continuous.urdf",
    "robots/extra/kuka_iiwa.urdf",
    "robots/extra/panda_mimic.urdf",
    "robots/extra/z1.urdf",
    "tests/fixtures/synthetic/chain05.urdf",
    "tests/fixtures/synthetic/mimic04.urdf",
    "tests/fixtures/synthetic/tree09.urdf",
];

/// The robots also generated with `batch = L` (`<function>_batch`, L
/// configurations per call), as a second module `<module>_batch` with the
/// functions listed (batch code takes rustc longer than scalar code: the
/// Panda's Coriolis matrix takes 10.9 s, with its 4-lane batch 28.8 s, see
/// docs/guide.md): `generated.rs`
/// holds every lane of every batch function to the scalar function's bits.
const BATCH: &[(&str, usize, &[Kind])] = &[
    (
        "robots/panda.urdf",
        4,
        &[
            Kind::Fk,
            Kind::Jacobian,
            Kind::Gravity,
            Kind::InverseDynamics,
        ],
    ),
    ("robots/ur5.urdf", 8, &[Kind::FkJacobian, Kind::MassMatrix]),
    (
        "robots/double_pendulum_continuous.urdf",
        3,
        &[
            Kind::Fk,
            Kind::JdotQd,
            Kind::MassMatrix,
            Kind::Coriolis,
            Kind::ForwardDynamics,
            Kind::KineticEnergy,
            Kind::GravityDerivatives,
            Kind::ForwardDynamicsDerivatives,
        ],
    ),
    (
        "tests/fixtures/synthetic/mimic04.urdf",
        2,
        &[Kind::Fk, Kind::InverseDynamics, Kind::ForwardDynamics],
    ),
];

/// A test that every lane of each `_batch` function of `module` is the
/// scalar function of the same module (same function set) on that configuration.
fn batch_test(module: &str, batch: &str, lanes: usize, kinds: &[Kind]) -> String {
    let mut calls = String::new();
    for k in kinds {
        let e = k.entry();
        let args: Vec<&str> = e.params.iter().map(|p| p.name()).collect();
        let packed: Vec<String> = args.iter().map(|a| format!("&{a}")).collect();
        let single: Vec<String> = args.iter().map(|a| format!("&s.{a}[k]")).collect();
        let compare = if e.outputs.len() == 1 {
            "same(&b, &o, lane);".to_string()
        } else {
            (0..e.outputs.len())
                .map(|i| format!("same(&b.{i}, &o.{i}, lane);"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        writeln!(
            calls,
            "let b = B::{name}_batch({packed}); for lane in 0..{lanes} {{ let k = start + lane; let o = B::{name}({single}); {compare} }}",
            name = e.name,
            packed = packed.join(", "),
            single = single.join(", "),
        )
        .unwrap();
    }
    format!(
        "#[test] fn {batch}_lanes_are_the_scalar_bits() {{\n\
         use {module}::Robot as R;\n\
         use {batch}::Robot as B;\n\
         const N: usize = R::DOF;\n\
         use kinodyn::batch::pack;\n\
         let s = Samples::random::<R>({count}, 0xba7c);\n\
         for start in (0..{count}).step_by({lanes}) {{\n\
         let end = start + {lanes};\n\
         let pack = |v: &[[f64; N]]| -> [[f64; {lanes}]; N] {{ pack(v) }};\n\
         let (q, qd, qdd, tau) = (pack(&s.q[start..end]), pack(&s.qd[start..end]), pack(&s.qdd[start..end]), pack(&s.tau[start..end]));\n\
         let _ = (&q, &qd, &qdd, &tau);\n\
         {calls}}}\n}}\n",
        count = lanes * 50,
    )
}

fn main() {
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut robots: Vec<(String, String)> = NAMED
        .iter()
        .map(|(p, ee)| (p.to_string(), ee.to_string()))
        .collect();
    let synthetic = root.join("tests/fixtures/synthetic");
    println!("cargo::rerun-if-changed={}", synthetic.display());
    let mut files: Vec<_> = std::fs::read_dir(&synthetic)
        .expect("tests/fixtures/synthetic exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "urdf"))
        .collect();
    files.sort();
    // The numeric-robustness robots (scaled inertias, nearly parallel axes)
    // and the scale robots (a 50-joint chain, a 200-link tree).
    for dir in ["tests/fixtures/robustness", "tests/fixtures/scale"] {
        let dir = root.join(dir);
        println!("cargo::rerun-if-changed={}", dir.display());
        files.extend(
            std::fs::read_dir(&dir)
                .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "urdf")),
        );
    }
    files.sort();
    for f in files {
        let rel = f.strip_prefix(&root).unwrap_or(&f).display().to_string();
        robots.push((rel, "ee".to_string()));
    }
    // `robustness.rs` includes only the robots `tests/robustness.rs` drives.
    let mut robustness_index = String::new();
    let mut index = String::new();
    let mut single_index = String::new();
    for (rel, ee) in &robots {
        let path = root.join(rel);
        let stem = path
            .file_stem()
            .unwrap()
            .to_string_lossy()
            .replace(['.', '-'], "_");
        let module = format!("r_{}", stem.to_lowercase());
        let model = kinodyn_model::Model::from_urdf_file(&path).unwrap_or_else(|e| panic!("{e}"));
        let dof = model.dof();
        let mut builder = kinodyn_codegen::Builder::new(&path);
        if rel.starts_with("tests/fixtures/scale/") {
            builder = builder.functions(SCALE_FUNCTIONS);
        }
        if DERIVATIVES.contains(&rel.as_str()) {
            builder = builder.functions(&Kind::ALL);
        }
        let file = builder
            .name("Robot")
            .end_effector(ee)
            .file_name(&format!("{module}.rs"))
            .write(&out)
            .unwrap_or_else(|e| panic!("{e}"));
        // The robustness robots are checked by `robustness.rs` with a
        // scale-invariant error: the harness's absolute-below-1 error is not
        // meant for masses of 1e9 (C entries near zero among entries of 1e9).
        if let Some((_, lanes, kinds)) = BATCH.iter().find(|b| b.0 == rel.as_str()) {
            let batch = format!("{module}_batch");
            let file = kinodyn_codegen::Builder::new(&path)
                .name("Robot")
                .end_effector(ee)
                .functions(kinds)
                .batch(*lanes)
                .file_name(&format!("{batch}.rs"))
                .write(&out)
                .unwrap_or_else(|e| panic!("{e}"));
            writeln!(
                index,
                "#[allow(dead_code)] mod {batch} {{ include!({:?}); }}",
                file.display().to_string()
            )
            .unwrap();
            index.push_str(&batch_test(&module, &batch, *lanes, kinds));
        }
        if !rel.starts_with("tests/fixtures/robustness/") {
            writeln!(
                index,
                "#[allow(dead_code)] mod {module} {{ include!({:?}); }}\n\
                 #[test] fn {module}_matches_reference() {{ check_robot::<{module}::Robot, {dof}>({rel:?}); }}",
                file.display().to_string()
            )
            .unwrap();
        }
        // Run time against the reference for the chains (2–50 joints): an
        // ignored test, `cargo test --release -p kinodyn-tests --test generated
        // timing -- --ignored --nocapture --test-threads 1`.
        if module.starts_with("r_chain") {
            let h = if rel.starts_with("tests/fixtures/scale/") {
                "None::<fn(&[f64; 0]) -> [[f64; 0]; 0]>".replace('0', &dof.to_string())
            } else {
                format!("Some({module}::Robot::mass_matrix)")
            };
            writeln!(
                index,
                "#[test] #[ignore] fn {module}_timing() {{ time_robot::<{module}::Robot, {dof}>({rel:?}, {module}::Robot::fk, {module}::Robot::inverse_dynamics, {h}); }}"
            )
            .unwrap();
        }
        if SINGLE.contains(&rel.as_str()) {
            let single = format!("{module}_f32");
            let file = kinodyn_codegen::Builder::new(&path)
                .name("Robot")
                .end_effector(ee)
                .scalar(kinodyn_codegen::robot::Scalar::F32)
                .file_name(&format!("{single}.rs"))
                .write(&out)
                .unwrap_or_else(|e| panic!("{e}"));
            writeln!(
                single_index,
                "#[allow(dead_code)] mod {single} {{ include!({:?}); }}\n\
                 #[test] fn {single}_matches_reference() {{ check_single::<{single}::Robot, {dof}>({rel:?}); }}",
                file.display().to_string()
            )
            .unwrap();
        }
        if ROBUSTNESS.contains(&module.as_str()) {
            writeln!(
                robustness_index,
                "#[allow(dead_code)] pub mod {module} {{ include!({:?}); }}",
                file.display().to_string()
            )
            .unwrap();
        }
    }
    // The same hostile robot read from a file whose name holds a
    // bidirectional override, quotes and a backslash: the path reaches the
    // header, `URDF_PATH` and `include_bytes!`.
    let hostile_dir = Path::new(&out).join("hostile \u{202e}\"dir\"\\ */");
    std::fs::create_dir_all(&hostile_dir).expect("OUT_DIR is writable");
    let hostile = hostile_dir.join("a\u{2066}\"#.urdf");
    std::fs::copy(root.join("tests/fixtures/hostile/names.urdf"), &hostile)
        .expect("OUT_DIR is writable");
    let file = kinodyn_codegen::Builder::new(&hostile)
        .name("Robot")
        .end_effector(NAMED.last().expect("the hostile robot").1)
        .file_name("r_hostile_path.rs")
        .write(&out)
        .unwrap_or_else(|e| panic!("{e}"));
    writeln!(
        index,
        "#[allow(dead_code)] mod r_hostile_path {{ include!({:?}); }}\n\
         #[test] fn r_hostile_path_matches_reference() {{ check_robot::<r_hostile_path::Robot, 2>(\"hostile path\"); }}",
        file.display().to_string()
    )
    .unwrap();
    // Floating and planar bases (issue 16): every function they serve,
    // checked with `check_nq` (q of NQ entries, v of NV). Solo12 and the
    // planar UR5 take the base as an option; the G1 legs have a floating
    // URDF root joint at a non-identity origin.
    // The derivatives too (tangent space): all of them on the planar UR5,
    // Solo12's but the forward-dynamics ones (25,000 operations).
    // (URDF, end effector, base option, also in f32 and in 4 lanes,
    // derivatives)
    let solo_derivatives = [
        Kind::GravityDerivatives,
        Kind::InverseDynamicsDerivatives,
        Kind::InverseMassMatrix,
    ];
    let all_derivatives = kinodyn_codegen::registry::Group::Derivatives.kinds();
    type Based<'a> = (
        &'a str,
        &'a str,
        Option<kinodyn_model::BaseKind>,
        bool,
        &'a [Kind],
    );
    let based: [Based; 3] = [
        (
            "robots/extra/base/solo12.urdf",
            "FR_FOOT",
            Some(kinodyn_model::BaseKind::Floating),
            true,
            &solo_derivatives,
        ),
        (
            "robots/ur5.urdf",
            "tool0",
            Some(kinodyn_model::BaseKind::Planar),
            false,
            &all_derivatives,
        ),
        (
            "robots/extra/base/g1_legs.urdf",
            "left_ankle_roll_link",
            None,
            false,
            &[],
        ),
    ];
    for (rel, ee, base, variants, derivatives) in based {
        let path = root.join(rel);
        let mut model =
            kinodyn_model::Model::from_urdf_file(&path).unwrap_or_else(|e| panic!("{e}"));
        if let Some(kind) = base {
            model = model.with_base(kind).unwrap_or_else(|e| panic!("{e}"));
        }
        let kind = model.base.kind.name();
        let stem = path.file_stem().unwrap().to_string_lossy().to_lowercase();
        let module = format!("r_{stem}_{kind}");
        let mut builder = kinodyn_codegen::Builder::new(&path)
            .name("Robot")
            .end_effector(ee)
            .functions(
                &[
                    kinodyn_codegen::functions::Kind::defaults_for(model.base.kind),
                    derivatives.to_vec(),
                ]
                .concat(),
            );
        if let Some(kind) = base {
            builder = builder.base(kind);
        }
        let file = builder
            .file_name(&format!("{module}.rs"))
            .write(&out)
            .unwrap_or_else(|e| panic!("{e}"));
        let (nv, nq) = (model.nv(), model.nq());
        writeln!(
            index,
            "#[allow(dead_code)] mod {module} {{ include!({:?}); }}\n\
             #[test] fn {module}_matches_reference() {{ check_robot_nq::<{module}::Robot, {nv}, {nq}>({rel:?}); }}",
            file.display().to_string()
        )
        .unwrap();
        // Solo12 on its free flyer in f32 (single.rs) and in 4 lanes (its
        // lanes against its scalar bits, here), a derivative among them.
        if variants {
            let single = format!("{module}_f32");
            let kinds = [
                Kind::FkJacobian,
                Kind::MassMatrix,
                Kind::Gravity,
                Kind::InverseDynamics,
                Kind::CentroidalMap,
                Kind::GravityDerivatives,
            ];
            let file = kinodyn_codegen::Builder::new(&path)
                .name("Robot")
                .end_effector(ee)
                .base(model.base.kind)
                .functions(&kinds)
                .scalar(kinodyn_codegen::robot::Scalar::F32)
                .file_name(&format!("{single}.rs"))
                .write(&out)
                .unwrap_or_else(|e| panic!("{e}"));
            writeln!(
                single_index,
                "#[allow(dead_code)] mod {single} {{ include!({:?}); }}\n\
                 #[test] fn {single}_matches_reference() {{ check_single_nq::<{single}::Robot, {nv}, {nq}>({rel:?}); }}",
                file.display().to_string()
            )
            .unwrap();
            let batch = format!("{module}_batch");
            let file = kinodyn_codegen::Builder::new(&path)
                .name("Robot")
                .end_effector(ee)
                .base(model.base.kind)
                .functions(&kinds)
                .batch(4)
                .file_name(&format!("{batch}.rs"))
                .write(&out)
                .unwrap_or_else(|e| panic!("{e}"));
            writeln!(
                index,
                "#[allow(dead_code)] mod {batch} {{ include!({:?}); }}\n\
                 #[test] fn {batch}_lanes_are_the_scalar_bits() {{\n\
                 use {batch}::Robot as B;\n\
                 use kinodyn::batch::pack;\n\
                 let s = Samples::<{nv}, {nq}>::random::<B>(200, 0xba7c);\n\
                 for start in (0..200).step_by(4) {{\n\
                 let end = start + 4;\n\
                 let q: [[f64; 4]; {nq}] = pack(&s.q[start..end]);\n\
                 let qd: [[f64; 4]; {nv}] = pack(&s.qd[start..end]);\n\
                 let qdd: [[f64; 4]; {nv}] = pack(&s.qdd[start..end]);\n\
                 let b = B::inverse_dynamics_batch(&q, &qd, &qdd);\n\
                 let h = B::mass_matrix_batch(&q);\n\
                 let a = B::centroidal_map_batch(&q);\n\
                 let dg = B::gravity_derivatives_batch(&q);\n\
                 for lane in 0..4 {{ let k = start + lane;\n\
                 same(&dg, &B::gravity_derivatives(&s.q[k]), lane);\n\
                 same(&b, &B::inverse_dynamics(&s.q[k], &s.qd[k], &s.qdd[k]), lane);\n\
                 same(&h, &B::mass_matrix(&s.q[k]), lane);\n\
                 same(&a, &B::centroidal_map(&s.q[k]), lane); }}\n\
                 }}\n}}",
                file.display().to_string()
            )
            .unwrap();
        }
    }
    // `scalar = generic` (tests/generic.rs): the UR5 with every function and
    // three laws.
    kinodyn_codegen::Builder::new(root.join("robots/ur5.urdf"))
        .name("Ur5Generic")
        .end_effector("tool0")
        // All but one: the left-out placeholder is generic too.
        .functions(&Kind::ALL[..Kind::ALL.len() - 1])
        .control(&[
            kinodyn_codegen::control::Law::Clik,
            kinodyn_codegen::control::Law::ComputedTorque,
            kinodyn_codegen::control::Law::SlotineLi,
        ])
        .scalar(kinodyn_codegen::robot::Scalar::Generic)
        .file_name("ur5_generic.rs")
        .write(&out)
        .unwrap_or_else(|e| panic!("{e}"));
    // `scalar = generic` on a floating base (tests/generic.rs): NQ ≠ NV.
    kinodyn_codegen::Builder::new(root.join("robots/ur5.urdf"))
        .name("Ur5FloatingGeneric")
        .end_effector("tool0")
        .base(kinodyn_model::BaseKind::Floating)
        .functions(&FLOATING_GENERIC)
        .control(&[kinodyn_codegen::control::Law::Clik])
        .scalar(kinodyn_codegen::robot::Scalar::Generic)
        .file_name("ur5_floating_generic.rs")
        .write(&out)
        .unwrap_or_else(|e| panic!("{e}"));
    // The laws in 4 lanes (`batch = 4` with `control`), tests/generic.rs.
    kinodyn_codegen::Builder::new(root.join("robots/ur5.urdf"))
        .name("Ur5LawBatch")
        .end_effector("tool0")
        .functions(&[Kind::Fk])
        .task(kinodyn_codegen::task::TaskKind::Position)
        .constraint("wrist", "q[4] * 0.5")
        .control(&[
            kinodyn_codegen::control::Law::Clik,
            kinodyn_codegen::control::Law::TaskPriority,
            kinodyn_codegen::control::Law::ComputedTorque,
            kinodyn_codegen::control::Law::SlotineLi,
        ])
        .batch(4)
        .file_name("ur5_law_batch.rs")
        .write(&out)
        .unwrap_or_else(|e| panic!("{e}"));
    // Looped emission (issue #13): the Panda with its Newton–Euler, mass-matrix
    // and forward-dynamics functions looped (the rest unrolled), and a 60-joint chain and a 120-joint tree
    // with mimic joints, far beyond what unrolls well.
    let panda_kinds: Vec<Kind> = Kind::defaults()
        .into_iter()
        .chain(LOOPED_LARGE[4..8].iter().copied())
        .chain(LOOPED_LARGE[12..].iter().copied())
        .collect();
    let looped: [(&str, &str, &[Kind]); 3] = [
        ("robots/panda.urdf", "panda_hand_tcp", &panda_kinds),
        ("tests/fixtures/looped/chain60.urdf", "", &LOOPED_LARGE),
        ("tests/fixtures/looped/tree120.urdf", "", &LOOPED_LARGE),
    ];
    for (rel, ee, kinds) in looped {
        let path = root.join(rel);
        let model = kinodyn_model::Model::from_urdf_file(&path).unwrap_or_else(|e| panic!("{e}"));
        let ee = if ee.is_empty() {
            model.frames.last().expect("a link").name.clone()
        } else {
            ee.to_string()
        };
        let stem = path.file_stem().unwrap().to_string_lossy().to_lowercase();
        let module = format!("r_{stem}_looped");
        let file = kinodyn_codegen::Builder::new(&path)
            .name("Robot")
            .end_effector(&ee)
            .functions(kinds)
            .emission(kinodyn_codegen::robot::Emission::Looped)
            .file_name(&format!("{module}.rs"))
            .write(&out)
            .unwrap_or_else(|e| panic!("{e}"));
        let n = model.dof();
        // The chain's and the tree's H are ill-conditioned: see
        // `check_robot_conditioned`. The tree's ∂q̈/∂q reached 1.15e-10 with
        // `-C target-cpu=native` (FMA; 1.05e-10 with the fused sin_cos),
        // its ∂τ and H⁻¹ within 1.9e-11 and 1.4e-12.
        let loose = match stem.as_str() {
            "chain60" => Some(1e-8),
            "tree120" => Some(1e-9),
            _ => None,
        };
        let check = match loose {
            Some(tolerance) => format!(
                "check_robot_conditioned::<{module}::Robot, {n}>({rel:?}, &[\"forward_dynamics_derivatives\"], {tolerance:e});"
            ),
            None => format!("check_robot::<{module}::Robot, {n}>({rel:?});"),
        };
        writeln!(
            index,
            "#[allow(dead_code)] mod {module} {{ include!({:?}); }}\n\
             #[test] fn {module}_matches_reference() {{ on_a_large_stack(|| {{ {check} }}); }}\n\
             #[test] #[ignore] fn {module}_timing() {{ time_looped::<{module}::Robot, {n}>({rel:?}, ({module}::Robot::inverse_dynamics, {module}::Robot::mass_matrix, {module}::Robot::coriolis, {module}::Robot::forward_dynamics), {module}::Robot::inverse_dynamics_derivatives); }}",
            file.display().to_string()
        )
        .unwrap();
    }
    std::fs::write(Path::new(&out).join("robots.rs"), index).expect("OUT_DIR is writable");
    std::fs::write(Path::new(&out).join("robustness.rs"), robustness_index)
        .expect("OUT_DIR is writable");
    std::fs::write(Path::new(&out).join("single.rs"), single_index).expect("OUT_DIR is writable");
}
