//! The build-script route: Panda and UR5 generated into OUT_DIR.
fn main() {
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    let robots = [
        ("../robots/panda.urdf", "Panda", "panda_hand_tcp"),
        ("../robots/ur5.urdf", "Ur5", "tool0"),
    ];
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
