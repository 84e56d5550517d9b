//! The pillar of scenario (f), shared by `build.rs` (which writes the
//! constraint `intrusion` of `PandaMobile` from it) and the demo (which
//! measures the clearance): a vertical cylinder beside the path the base
//! takes without it.
//!
//! The base is taken as a disc of radius [`FOOTPRINT`] around its origin
//! (`panda_link0`, at `(q[0], q[1], 0)` on the planar base). Its clearance
//! from the pillar is `d − RADIUS − FOOTPRINT`, `d` the distance of the
//! base's origin from the pillar's axis. The constraint function is the
//! squared intrusion into a band of width [`MARGIN`] outside the pillar,
//! in units of the band,
//!
//! `intrusion = max(0, (INFLUENCE − d) / MARGIN)²`,
//! `INFLUENCE = RADIUS + FOOTPRINT + MARGIN`,
//!
//! written with `max(0, u) ≈ (u + √(u² + ε²))/2`, `ε = 1e-9` m (the
//! constraint language has no `max`; the `ε²` keeps the square root and its
//! derivative `u / √(u² + ε²)` finite where `d = INFLUENCE`, so no state
//! gives a NaN): 0 while the disc keeps at least `MARGIN` from the pillar
//! (to `ε²/(2|u|)`, below 1e-16 of a band there), 1 when it touches it, at
//! most `(INFLUENCE / MARGIN)²` on the axis. Its gradient is continuous, and
//! outside the band value and row are 0 to rounding (≤ 1e-30), which the
//! constraint levels' damping reduces to nothing: there the row takes no
//! DoF from the centring below it. Its `TASK_SCALES` entry is the
//! generator's fallback 1 (the generator samples the gradient with the base
//! at the origin, outside the band, where it is 0), so the damping compares
//! `‖J_c N‖` itself with `σ₀`; in units of the band, the row passes
//! `σ₀ = 0.05` within a fraction of a millimetre of the band's edge.
//!
//! Why not a repulsive potential such as `1/d²` driven to 0: a
//! velocity-level priority row is an equality, `J_c v = −k c`, so a
//! function that is nowhere zero prescribes `c(t) = c₀ e^{−kt}` over the
//! whole run, and a potential of `d` alone then prescribes `d(t)`, growing
//! from the start. Tried on the reference's law (`1/d²`, `1/d⁴`, `1/d⁸`,
//! gains 0.1 to 3): the base never came closer to the axis than where it
//! starts (0.62 m); with `1/d⁴` and gain 0.1 it passed the pillar on its far
//! side, 0.8 m off its path at t = 3.5 s; with `1/d²` and gains 1 and 3 the
//! joints left their limits. Inside the band this row is such an equality
//! too: it holds the intrusion where it is and undoes it at the rate of its
//! gain, so the base slides along the band's edge.

/// The pillar's axis in the world (m): 0.198 m from the base origin's path
/// without the pillar, where it passes at t = 4.50 s (base at
/// (0.497, 0.458)).
pub const AXIS: [f64; 2] = [0.56, 0.27];
/// The pillar's radius (m).
pub const RADIUS: f64 = 0.15;
/// The base's footprint radius (m): the disc whose clearance is measured.
pub const FOOTPRINT: f64 = 0.25;
/// The band outside the pillar the disc is kept out of (m).
pub const MARGIN: f64 = 0.05;
/// Where the constraint starts: the distance of the base's origin from the
/// axis at which the disc is [`MARGIN`] from the pillar (m).
pub const INFLUENCE: f64 = RADIUS + FOOTPRINT + MARGIN;

/// `ε²` (m²) under the square root of the constraint's `max(0, u)`.
pub const SMOOTHING: f64 = 1e-18;

/// The constraint `intrusion` in the constraint language:
/// `((u + √(u² + ε²)) / (2 MARGIN))²` with `u = INFLUENCE − d` (m).
pub fn intrusion() -> String {
    let u = format!(
        "({INFLUENCE:?} - distance(\"panda_link0\", [{:?}, {:?}, 0.0]))",
        AXIS[0], AXIS[1]
    );
    format!(
        "(({u} + ({u}.powi(2) + {SMOOTHING:?}).sqrt()) / {:?}).powi(2)",
        2.0 * MARGIN
    )
}
