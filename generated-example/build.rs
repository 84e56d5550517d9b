//! The build-script route: Panda and UR5 generated into OUT_DIR.
use kinodyn_codegen::functions::Kind;

#[path = "src/pillar.rs"]
mod pillar;

fn main() {
    println!("cargo::rerun-if-changed=src/pillar.rs");
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    let robots = [
        ("../robots/panda.urdf", "Panda", "panda_hand_tcp"),
        ("../robots/ur5.urdf", "Ur5", "tool0"),
    ];
    // The demo's arm: the Panda with a pose task, one constraint function
    // (the elbow's sideways position) and every control law.
    let control = kinodyn_codegen::Builder::new("../robots/panda.urdf")
        .name("PandaControl")
        .end_effector("panda_hand_tcp")
        .task(kinodyn_codegen::task::TaskKind::Pose)
        .constraint("elbow_side", r#"pos("panda_link4").y"#)
        .control(&kinodyn_codegen::control::Law::ALL)
        .write(&out);
    if let Err(e) = control {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
    // Scenario (f): the Panda on a planar base (n = 10, a mobile
    // manipulator), the hand's pose first, then the base heading, the base
    // kept clear of a pillar (src/pillar.rs) and the joints' distance from
    // their range middles.
    let mobile = kinodyn_codegen::Builder::new("../robots/panda.urdf")
        .name("PandaMobile")
        .end_effector("panda_hand_tcp")
        .base(kinodyn_codegen::model::BaseKind::Planar)
        .functions(&[Kind::Fk, Kind::Jacobian, Kind::CenterOfMass])
        .task(kinodyn_codegen::task::TaskKind::Pose)
        .constraint("heading", "q[2]")
        .constraint("intrusion", &pillar::intrusion())
        .constraint("centring", "joint_limits()")
        .control(&[
            kinodyn_codegen::control::Law::Clik,
            kinodyn_codegen::control::Law::TaskPriority,
        ])
        .file_name("panda_mobile.rs")
        .write(&out);
    if let Err(e) = mobile {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
    // The same task in f32 with the laws an embedded controller runs.
    use kinodyn_codegen::control::Law;
    let single = kinodyn_codegen::Builder::new("../robots/panda.urdf")
        .name("PandaControlF32")
        .end_effector("panda_hand_tcp")
        .task(kinodyn_codegen::task::TaskKind::Pose)
        .constraint("elbow_side", r#"pos("panda_link4").y"#)
        .control(&[
            Law::Clik,
            Law::TaskPriority,
            Law::ComputedTorque,
            Law::SlotineLi,
        ])
        .scalar(kinodyn_codegen::robot::Scalar::F32)
        .write(&out);
    if let Err(e) = single {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
    // The batch benches' arms: the Panda's functions of the issue's
    // throughput targets (and forward dynamics, against Pinocchio's parallel
    // `aba`) in 4 and 8 lanes; only these, batch code compiles slowly.
    for lanes in [4, 8] {
        let batch = kinodyn_codegen::Builder::new("../robots/panda.urdf")
            .name(&format!("PandaBatch{lanes}"))
            .end_effector("panda_hand_tcp")
            .functions(&[
                Kind::FkJacobian,
                Kind::MassMatrix,
                Kind::InverseDynamics,
                Kind::ForwardDynamics,
            ])
            .batch(lanes)
            .file_name(&format!("panda_batch{lanes}.rs"))
            .write(&out);
        if let Err(e) = batch {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
    // The same in f32 over 8 lanes (one AVX register), against the f32
    // scalar functions of `PandaControlF32`.
    let batch_f32 = kinodyn_codegen::Builder::new("../robots/panda.urdf")
        .name("PandaBatch8F32")
        .end_effector("panda_hand_tcp")
        .functions(&[
            Kind::MassMatrix,
            Kind::InverseDynamics,
            Kind::ForwardDynamics,
        ])
        .scalar(kinodyn_codegen::robot::Scalar::F32)
        .batch(8)
        .file_name("panda_batch8_f32.rs")
        .write(&out);
    if let Err(e) = batch_f32 {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
    for (urdf, name, ee) in robots {
        if let Err(e) = kinodyn_codegen::Builder::new(urdf)
            .name(name)
            .end_effector(ee)
            .write(&out)
        {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}
