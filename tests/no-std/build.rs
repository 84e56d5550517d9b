//! Generates, with `Builder::no_std`, the code this `#![no_std]` crate
//! compiles: the UR5 in `f64` with every function but the derivatives, the
//! UR5 in `f32`, both with the computed-torque law, and the double pendulum
//! with its derivatives in 4-lane batches; `lib.rs` includes them.

use kinodyn_codegen::Builder;
use kinodyn_codegen::control::Law;
use kinodyn_codegen::functions::Kind;
use kinodyn_codegen::robot::Scalar;

fn main() {
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let ur5 = root.join("robots/ur5.urdf");
    let pendulum = root.join("robots/double_pendulum_continuous.urdf");
    let write = |b: Builder| {
        b.write(&out).unwrap_or_else(|e| panic!("{e}"));
    };
    write(
        Builder::new(&ur5)
            .name("Ur5")
            .end_effector("tool0")
            .control(&[Law::ComputedTorque])
            .no_std()
            .file_name("ur5.rs"),
    );
    write(
        Builder::new(&ur5)
            .name("Ur5Single")
            .end_effector("tool0")
            .scalar(Scalar::F32)
            .control(&[Law::ComputedTorque])
            .no_std()
            .file_name("ur5_f32.rs"),
    );
    write(
        Builder::new(&pendulum)
            .name("PendulumBatch")
            .end_effector("link2")
            .functions(&Kind::ALL)
            .batch(4)
            .no_std()
            .file_name("pendulum_batch.rs"),
    );
}
