//! The build-script route: Panda and UR5 generated into OUT_DIR.
fn main() {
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
    // The same task in f32 with the laws an embedded controller runs.
    use kinodyn_codegen::control::Law;
    let single = kinodyn_codegen::Builder::new("../robots/panda.urdf")
        .name("PandaControlF32")
        .end_effector("panda_hand_tcp")
        .task(kinodyn_codegen::task::TaskKind::Pose)
        .constraint("elbow_side", r#"pos("panda_link4").y"#)
        .control(&[Law::Clik, Law::TaskPriority, Law::ComputedTorque])
        .scalar(kinodyn_codegen::robot::Scalar::F32)
        .write(&out);
    if let Err(e) = single {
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
