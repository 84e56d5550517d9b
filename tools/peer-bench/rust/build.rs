//! The Panda and the UR5 generated into OUT_DIR with every function
//! (`Kind::ALL`: the default groups plus `derivatives` and `identification`),
//! as `generated-example` generates them but for the functions selected.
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
}
