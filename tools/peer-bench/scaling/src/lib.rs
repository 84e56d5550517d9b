//! The generated synthetic robots (build.rs) and what they were generated with.

/// One robot as build.rs generated it.
pub struct RobotInfo {
    /// `chain<N>` or `tree<N>`.
    pub name: &'static str,
    /// Moving (revolute) joints = DoF.
    pub joints: usize,
    /// `SyntheticSpec::branching` (0: a serial chain).
    pub branching: f64,
    /// Seed of `kinodyn::Rng`.
    pub seed: u64,
    /// `SCALING_EMISSION` at build time.
    pub emission: &'static str,
    /// Size of the generated file in bytes.
    pub source_bytes: usize,
    /// Size of the looped variant's file (τ, H, forward dynamics) in bytes.
    pub looped_source_bytes: usize,
    /// Seconds build.rs spent generating it.
    pub generate_s: f64,
    /// Per function: name, `looped` or `unrolled`, the header's line about it.
    pub functions: &'static [(&'static str, &'static str, &'static str)],
}

include!(concat!(env!("OUT_DIR"), "/scaling_robots.rs"));
