//! The check harness: every generated function of a robot against the
//! generic reference on the robot's own model.
//!
//! ```ignore
//! let report = kinodyn::check::<Panda, 7>(&Samples::random::<Panda, 7>(1000, 42), Tolerance::default());
//! println!("{report}");
//! assert!(report.passed());
//! ```
//!
//! Errors are measured per scalar as `|generated − reference| / max(1, |reference|)`:
//! absolute for values up to 1, relative above.

use std::fmt;

use crate::{Reference, Rng, Robot};

/// Joint-space samples to evaluate at.
#[derive(Clone, Debug, PartialEq)]
pub struct Samples<const N: usize> {
    /// Positions.
    pub q: Vec<[f64; N]>,
    /// Velocities.
    pub qd: Vec<[f64; N]>,
    /// Accelerations.
    pub qdd: Vec<[f64; N]>,
    /// Torques (input of forward dynamics).
    pub tau: Vec<[f64; N]>,
}

impl<const N: usize> Samples<N> {
    /// `count` seeded random samples: `q` uniform within the joint limits
    /// (`[−π, π]` where a joint has none or they are degenerate), `q̇`, `q̈`
    /// uniform in `[−2, 2]`, `τ` uniform in `[−10, 10]`.
    pub fn random<R: Robot<N>>(count: usize, seed: u64) -> Samples<N> {
        Samples::random_within(&R::LOWER_LIMITS, &R::UPPER_LIMITS, count, seed)
    }

    /// As [`Samples::random`], with explicit limits.
    pub fn random_within(
        lower: &[f64; N],
        upper: &[f64; N],
        count: usize,
        seed: u64,
    ) -> Samples<N> {
        let mut rng = Rng::new(seed);
        let mut s = Samples {
            q: Vec::with_capacity(count),
            qd: Vec::with_capacity(count),
            qdd: Vec::with_capacity(count),
            tau: Vec::with_capacity(count),
        };
        for _ in 0..count {
            s.q.push(std::array::from_fn(|i| {
                let (lo, hi) = (lower[i], upper[i]);
                if lo.is_finite() && hi.is_finite() && hi > lo {
                    rng.uniform(lo, hi)
                } else {
                    rng.uniform(-std::f64::consts::PI, std::f64::consts::PI)
                }
            }));
            s.qd.push(std::array::from_fn(|_| rng.uniform(-2.0, 2.0)));
            s.qdd.push(std::array::from_fn(|_| rng.uniform(-2.0, 2.0)));
            s.tau
                .push(std::array::from_fn(|_| rng.uniform(-10.0, 10.0)));
        }
        s
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.q.len()
    }

    /// True when there is no sample.
    pub fn is_empty(&self) -> bool {
        self.q.is_empty()
    }
}

/// The largest error allowed per quantity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance(pub f64);

impl Default for Tolerance {
    /// `1e-10`.
    fn default() -> Self {
        Tolerance(1e-10)
    }
}

/// The worst error of one quantity over all samples.
#[derive(Clone, Debug, PartialEq)]
pub struct QuantityReport {
    /// The function (`mass_matrix`, …) and output (`fk.rotation`).
    pub name: String,
    /// Worst `|generated − reference| / max(1, |reference|)`.
    pub worst: f64,
    /// Index of the sample where it occurred.
    pub sample: usize,
    /// Index of the scalar (row-major) where it occurred.
    pub entry: usize,
    /// True when any generated or reference value was not finite while the other was.
    pub non_finite: bool,
}

/// The outcome of a check.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// One row per checked output.
    pub quantities: Vec<QuantityReport>,
    /// Samples evaluated.
    pub samples: usize,
    /// The tolerance used.
    pub tolerance: Tolerance,
}

impl Report {
    /// True when every quantity is finite and within tolerance.
    pub fn passed(&self) -> bool {
        self.quantities
            .iter()
            .all(|q| !q.non_finite && q.worst <= self.tolerance.0)
    }

    /// The worst error over every quantity.
    pub fn worst(&self) -> f64 {
        self.quantities.iter().map(|q| q.worst).fold(0.0, f64::max)
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{:<28} {:>12}  {:>7}  verdict (tolerance {:e}, {} samples)",
            "quantity", "worst error", "sample", self.tolerance.0, self.samples
        )?;
        for q in &self.quantities {
            let ok = !q.non_finite && q.worst <= self.tolerance.0;
            writeln!(
                f,
                "{:<28} {:>12.3e}  {:>7}  {}",
                q.name,
                q.worst,
                q.sample,
                if q.non_finite {
                    "NON-FINITE"
                } else if ok {
                    "ok"
                } else {
                    "FAIL"
                }
            )?;
        }
        Ok(())
    }
}

/// The reference values of the generated function `name` at sample `k`, as
/// `(output name, flattened row-major values)`; `None` for an unknown name.
pub fn reference_outputs<const N: usize>(
    reference: &mut Reference,
    frame: usize,
    name: &str,
    args: &[&[f64; N]],
) -> Option<Vec<(&'static str, Vec<f64>)>> {
    let row_major =
        |m: &nalgebra::DMatrix<f64>| -> Vec<f64> { m.transpose().iter().copied().collect() };
    let pose = |reference: &mut Reference, q: &[f64]| {
        let x = reference.frame_transform(q, frame);
        (
            x.translation.iter().copied().collect::<Vec<f64>>(),
            x.rotation.transpose().iter().copied().collect::<Vec<f64>>(),
        )
    };
    let jacobian = |reference: &mut Reference, q: &[f64]| -> Vec<f64> {
        reference
            .compute_jacobian(q, frame)
            .transpose()
            .iter()
            .copied()
            .collect()
    };
    Some(match (name, args) {
        ("fk", [q]) => {
            let (p, r) = pose(reference, *q);
            vec![("position", p), ("rotation", r)]
        }
        ("jacobian", [q]) => vec![("jacobian", jacobian(reference, *q))],
        ("fk_jacobian", [q]) => {
            let (p, r) = pose(reference, *q);
            vec![
                ("position", p),
                ("rotation", r),
                ("jacobian", jacobian(reference, *q)),
            ]
        }
        ("jdot_qd", [q, qd]) => vec![(
            "jdot_qd",
            reference
                .compute_jdot_qd(*q, *qd, frame)
                .iter()
                .copied()
                .collect(),
        )],
        ("mass_matrix", [q]) => vec![("mass_matrix", row_major(reference.compute_mass_matrix(*q)))],
        ("coriolis", [q, qd]) => vec![("coriolis", row_major(reference.compute_coriolis(*q, *qd)))],
        ("gravity", [q]) => vec![(
            "gravity",
            reference.compute_gravity(*q).iter().copied().collect(),
        )],
        ("inverse_dynamics", [q, qd, qdd]) => vec![(
            "tau",
            reference
                .compute_inverse_dynamics(*q, *qd, *qdd)
                .iter()
                .copied()
                .collect(),
        )],
        ("nonlinear_effects", [q, qd]) => vec![(
            "nonlinear_effects",
            reference
                .compute_nonlinear_effects(*q, *qd)
                .iter()
                .copied()
                .collect(),
        )],
        ("forward_dynamics", [q, qd, tau]) => vec![(
            "qdd",
            reference
                .compute_forward_dynamics(*q, *qd, *tau)
                .iter()
                .copied()
                .collect(),
        )],
        _ => return None,
    })
}

/// The arguments of the standard function `name` at sample `k`.
fn arguments<'a, const N: usize>(name: &str, s: &'a Samples<N>, k: usize) -> Vec<&'a [f64; N]> {
    match name {
        "fk" | "jacobian" | "fk_jacobian" | "mass_matrix" | "gravity" => vec![&s.q[k]],
        "jdot_qd" | "coriolis" | "nonlinear_effects" => vec![&s.q[k], &s.qd[k]],
        "inverse_dynamics" => vec![&s.q[k], &s.qd[k], &s.qdd[k]],
        "forward_dynamics" => vec![&s.q[k], &s.qd[k], &s.tau[k]],
        _ => Vec::new(),
    }
}

/// A by-name evaluator of generated functions, as [`Robot::evaluate`].
pub type Evaluator<'a, const N: usize> = &'a dyn Fn(&str, &[&[f64; N]]) -> Option<Vec<Vec<f64>>>;

/// Checks every generated function of `R` against the reference built from
/// `R::model()`.
pub fn check<R: Robot<N>, const N: usize>(samples: &Samples<N>, tolerance: Tolerance) -> Report {
    check_with(
        R::model(),
        R::END_EFFECTOR,
        R::FUNCTIONS,
        &R::evaluate,
        samples,
        tolerance,
    )
}

/// [`check`] for code reached through an evaluator (for tools that load the
/// generated robot dynamically).
pub fn check_with<const N: usize>(
    model: crate::Model,
    end_effector: &str,
    functions: &[&str],
    evaluate: Evaluator<'_, N>,
    samples: &Samples<N>,
    tolerance: Tolerance,
) -> Report {
    let frame = model.frame_index(end_effector).ok();
    let mut reference = Reference::new(&model);
    let mut rows: Vec<QuantityReport> = Vec::new();
    for &name in functions {
        let Some(frame) = frame else { break };
        for k in 0..samples.len() {
            let args = arguments(name, samples, k);
            let (Some(generated), Some(expected)) = (
                evaluate(name, &args),
                reference_outputs(&mut reference, frame, name, &args),
            ) else {
                continue;
            };
            for ((output, want), got) in expected.iter().zip(&generated) {
                let label = if expected.len() > 1 {
                    format!("{name}.{output}")
                } else {
                    name.to_string()
                };
                let row = match rows.iter_mut().position(|r| r.name == label) {
                    Some(i) => &mut rows[i],
                    None => {
                        rows.push(QuantityReport {
                            name: label,
                            worst: 0.0,
                            sample: 0,
                            entry: 0,
                            non_finite: false,
                        });
                        rows.last_mut().expect("just pushed")
                    }
                };
                for (entry, (g, r)) in got.iter().zip(want).enumerate() {
                    if g.is_finite() != r.is_finite() {
                        row.non_finite = true;
                        continue;
                    }
                    let e = (g - r).abs() / r.abs().max(1.0);
                    if e > row.worst {
                        row.worst = e;
                        row.sample = k;
                        row.entry = entry;
                    }
                }
            }
        }
    }
    Report {
        quantities: rows,
        samples: samples.len(),
        tolerance,
    }
}
