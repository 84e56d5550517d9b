//! The Panda and the UR5 generated into OUT_DIR with every function
//! (`Kind::ALL`: the default groups plus `derivatives` and `identification`),
//! as `generated-example` generates them but for the functions selected;
//! and two robots on a free flyer given as an option (issue #16: `kinodyn gen
//! URDF --ee LINK --base floating`, Pinocchio's `root_joint =
//! JointModelFreeFlyer()`) with the default functions of a moving base
//! (kinematics, dynamics, energy, centroidal: derivatives and regressors
//! refuse moving bases): Solo12 (18 DoF with the base) and ANYmal B +
//! Kinova JACO2 (24).
use kinodyn_codegen::model::BaseKind;

fn main() {
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    let robots = [
        ("../../../robots/panda.urdf", "Panda", "panda_hand_tcp"),
        ("../../../robots/ur5.urdf", "Ur5", "tool0"),
    ];
    for (urdf, name, ee) in robots {
        // (the Builder prints cargo::rerun-if-changed for the URDF)
        if let Err(e) = kinodyn_codegen::Builder::new(urdf)
            .name(name)
            .end_effector(ee)
            .functions(&kinodyn_codegen::functions::Kind::ALL)
            .write(&out)
        {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
    let floating = [
        (
            "../../../robots/extra/base/solo12.urdf",
            "Solo12",
            "FR_FOOT",
        ),
        (
            "../../../robots/extra/base/anymal_kinova.urdf",
            "AnymalKinova",
            "j2s6s200_end_effector",
        ),
    ];
    for (urdf, name, ee) in floating {
        if let Err(e) = kinodyn_codegen::Builder::new(urdf)
            .name(name)
            .end_effector(ee)
            .base(BaseKind::Floating)
            .write(&out)
        {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}
