//! Reference trajectories for the controllers: position, velocity and
//! acceleration at a time.

use std::f64::consts::TAU;

/// A point of a trajectory: position and its first two derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample3 {
    /// Position.
    pub p: [f64; 3],
    /// Velocity.
    pub v: [f64; 3],
    /// Acceleration.
    pub a: [f64; 3],
}

/// A circle of `radius` about `center` in the plane spanned by the unit
/// vectors `u` and `w`, one turn per `period` seconds, starting at
/// `center + radius·u`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// Centre.
    pub center: [f64; 3],
    /// Radius (m).
    pub radius: f64,
    /// First in-plane axis (unit).
    pub u: [f64; 3],
    /// Second in-plane axis (unit, orthogonal to `u`).
    pub w: [f64; 3],
    /// Time of one turn (s).
    pub period: f64,
}

impl Circle {
    /// The point at time `t`.
    pub fn at(&self, t: f64) -> Sample3 {
        let omega = TAU / self.period;
        let (s, c) = (omega * t).sin_cos();
        let r = self.radius;
        Sample3 {
            p: [0, 1, 2].map(|k| self.center[k] + r * (c * self.u[k] + s * self.w[k])),
            v: [0, 1, 2].map(|k| r * omega * (-s * self.u[k] + c * self.w[k])),
            a: [0, 1, 2].map(|k| -r * omega * omega * (c * self.u[k] + s * self.w[k])),
        }
    }
}

/// A minimum-jerk (quintic) move from `from` to `to` in `duration`
/// seconds, at rest at both ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MinimumJerk {
    /// Start.
    pub from: [f64; 3],
    /// End.
    pub to: [f64; 3],
    /// Duration (s).
    pub duration: f64,
}

impl MinimumJerk {
    /// The point at time `t` (clamped to `[0, duration]`).
    pub fn at(&self, t: f64) -> Sample3 {
        let (s, ds, dds) = minimum_jerk_profile(t, self.duration);
        Sample3 {
            p: [0, 1, 2].map(|k| self.from[k] + (self.to[k] - self.from[k]) * s),
            v: [0, 1, 2].map(|k| (self.to[k] - self.from[k]) * ds),
            a: [0, 1, 2].map(|k| (self.to[k] - self.from[k]) * dds),
        }
    }
}

/// The normalised minimum-jerk profile `s(t) = 10τ³ − 15τ⁴ + 6τ⁵`,
/// `τ = t/T`, and its first two time derivatives.
pub fn minimum_jerk_profile(t: f64, duration: f64) -> (f64, f64, f64) {
    if duration <= 0.0 {
        return (1.0, 0.0, 0.0);
    }
    let tau = (t / duration).clamp(0.0, 1.0);
    let (t2, t3) = (tau * tau, tau * tau * tau);
    let s = t3 * (10.0 - 15.0 * tau + 6.0 * t2);
    let ds = 30.0 * t2 * (1.0 - tau) * (1.0 - tau) / duration;
    let dds = 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / (duration * duration);
    (s, ds, dds)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_are_consistent() {
        let c = Circle {
            center: [0.4, 0.0, 0.5],
            radius: 0.1,
            u: [1.0, 0.0, 0.0],
            w: [0.0, 1.0, 0.0],
            period: 3.0,
        };
        let m = MinimumJerk {
            from: [0.0; 3],
            to: [1.0, -2.0, 0.5],
            duration: 2.0,
        };
        let h = 1e-5;
        for t in [0.3, 1.1, 1.7] {
            for (a, b, c2) in [
                (c.at(t - h), c.at(t), c.at(t + h)),
                (m.at(t - h), m.at(t), m.at(t + h)),
            ] {
                for k in 0..3 {
                    assert!(((c2.p[k] - a.p[k]) / (2.0 * h) - b.v[k]).abs() < 1e-6);
                    assert!(((c2.v[k] - a.v[k]) / (2.0 * h) - b.a[k]).abs() < 1e-5);
                }
            }
        }
        assert_eq!(m.at(5.0).p, m.to);
        assert_eq!(m.at(0.0).v, [0.0; 3]);
    }
}
