//! Robots generated at build time by `build.rs` (see `OUT_DIR/panda.rs`).

/// The Franka Panda (fingers locked), end effector `panda_hand_tcp`.
pub mod panda {
    include!(concat!(env!("OUT_DIR"), "/panda.rs"));
}

/// The Universal Robots UR5, end effector `tool0`.
pub mod ur5 {
    include!(concat!(env!("OUT_DIR"), "/ur5.rs"));
}
