//! The check harness: every generated function of a robot against the
//! generic reference on the robot's own model.
//!
//! ```ignore
//! let report = kinodyn::check::<Panda, 7>(&Samples::random::<Panda>(1000, 42), Tolerance::default());
//! println!("{report}");
//! assert!(report.passed());
//! ```
//!
//! Errors are measured per scalar as `|generated − reference| / max(1, |reference|)`:
//! absolute for values up to 1, relative above.
//!
//! A check that could not compare anything does not pass: an end effector
//! the model does not have, a model whose DoF is not `N`, samples of unequal
//! lengths, no sample, or no generated function with a reference are
//! [`Report::problems`], each printed as a `FAIL:` line. Generated functions
//! without a reference (`task`, …) are listed in [`Report::unchecked`].

use std::fmt;

use crate::identification::BaseSet;
use crate::robot::Signature;
use crate::{Reference, Rng, Robot};

/// Joint-space samples to evaluate at: `q` of `NQ` entries, the rest of
/// `N` (`NQ = N` unless the robot has a floating or planar base).
#[derive(Clone, Debug, PartialEq)]
pub struct Samples<const N: usize, const NQ: usize = N> {
    /// Positions (configurations).
    pub q: Vec<[f64; NQ]>,
    /// Velocities.
    pub qd: Vec<[f64; N]>,
    /// Accelerations.
    pub qdd: Vec<[f64; N]>,
    /// Torques (input of forward dynamics).
    pub tau: Vec<[f64; N]>,
}

impl<const N: usize, const NQ: usize> Samples<N, NQ> {
    /// `count` seeded random samples: `q` uniform within the joint limits
    /// (`[−π, π]` where a joint has none or they are degenerate, the base's
    /// coordinates too: a quaternion drawn so is not of unit length, which
    /// generated code and the reference both normalise), `q̇`, `q̈`
    /// uniform in `[−2, 2]`, `τ` uniform in `[−10, 10]`.
    pub fn random<R: Robot<N, NQ>>(count: usize, seed: u64) -> Samples<N, NQ> {
        Samples::random_within(&R::LOWER_LIMITS, &R::UPPER_LIMITS, count, seed)
    }

    /// As [`Samples::random`], with explicit limits.
    pub fn random_within(
        lower: &[f64; NQ],
        upper: &[f64; NQ],
        count: usize,
        seed: u64,
    ) -> Samples<N, NQ> {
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
    /// Why the check could not compare what it should have (unknown end
    /// effector, DoF mismatch, no sample, nothing compared, an output of
    /// the wrong length); any makes the check fail.
    pub problems: Vec<String>,
    /// Generated functions that were not compared, because the reference has
    /// no counterpart or the evaluator does not provide them.
    pub unchecked: Vec<String>,
}

impl Report {
    /// True when something was compared, nothing went wrong, and every
    /// quantity is finite and within tolerance.
    pub fn passed(&self) -> bool {
        self.problems.is_empty()
            && !self.quantities.is_empty()
            && self.samples > 0
            && self
                .quantities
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
        for problem in &self.problems {
            writeln!(f, "FAIL: {problem}")?;
        }
        if self.problems.is_empty() && (self.quantities.is_empty() || self.samples == 0) {
            writeln!(f, "FAIL: nothing was compared")?;
        }
        if !self.unchecked.is_empty() {
            writeln!(
                f,
                "not compared (no reference): {}",
                self.unchecked.join(", ")
            )?;
        }
        Ok(())
    }
}

/// The reference values of the generated function `name` at sample `k`, as
/// `(output name, flattened row-major values)`; `None` for an unknown name.
///
/// `base_regressor` needs the reference's own base set
/// ([`BaseSet`]), found here on every call: [`check`] keeps one with
/// [`reference_outputs_with`].
pub fn reference_outputs(
    reference: &mut Reference,
    frame: usize,
    name: &str,
    args: &[&[f64]],
) -> Option<Vec<(&'static str, Vec<f64>)>> {
    reference_outputs_with(reference, &mut None, frame, name, args)
}

/// States and seed of the base set the check compares `base_regressor` with.
const BASE_SET_SAMPLES: (usize, u64) = (32, 0x6261_7365);

/// The kept base set, found at the first call.
fn base_set_of<'a>(reference: &mut Reference, kept: &'a mut Option<BaseSet>) -> &'a BaseSet {
    let (samples, seed) = BASE_SET_SAMPLES;
    kept.get_or_insert_with(|| BaseSet::of(reference, samples, seed))
}

/// [`reference_outputs`] with a base set kept between calls (found at the
/// first `base_regressor`).
pub fn reference_outputs_with(
    reference: &mut Reference,
    base_set: &mut Option<BaseSet>,
    frame: usize,
    name: &str,
    args: &[&[f64]],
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
            let (p, r) = pose(reference, q);
            vec![("position", p), ("rotation", r)]
        }
        ("jacobian", [q]) => vec![("jacobian", jacobian(reference, q))],
        ("fk_jacobian", [q]) => {
            let (p, r) = pose(reference, q);
            vec![
                ("position", p),
                ("rotation", r),
                ("jacobian", jacobian(reference, q)),
            ]
        }
        ("jdot_qd", [q, qd]) => vec![(
            "jdot_qd",
            reference
                .compute_jdot_qd(q, qd, frame)
                .iter()
                .copied()
                .collect(),
        )],
        ("mass_matrix", [q]) => vec![("mass_matrix", row_major(reference.compute_mass_matrix(q)))],
        ("coriolis", [q, qd]) => vec![("coriolis", row_major(reference.compute_coriolis(q, qd)))],
        ("gravity", [q]) => vec![(
            "gravity",
            reference.compute_gravity(q).iter().copied().collect(),
        )],
        ("inverse_dynamics", [q, qd, qdd]) => vec![(
            "tau",
            reference
                .compute_inverse_dynamics(q, qd, qdd)
                .iter()
                .copied()
                .collect(),
        )],
        ("nonlinear_effects", [q, qd]) => vec![(
            "nonlinear_effects",
            reference
                .compute_nonlinear_effects(q, qd)
                .iter()
                .copied()
                .collect(),
        )],
        ("forward_dynamics", [q, qd, tau]) => vec![(
            "qdd",
            reference
                .compute_forward_dynamics(q, qd, tau)
                .iter()
                .copied()
                .collect(),
        )],
        ("inverse_dynamics_derivatives", [q, qd, qdd]) => {
            let (dq, dqd) = reference.compute_inverse_dynamics_derivatives(q, qd, qdd);
            vec![("dtau_dq", row_major(dq)), ("dtau_dqd", row_major(dqd))]
        }
        ("gravity_derivatives", [q]) => {
            vec![("dg_dq", row_major(reference.compute_gravity_derivatives(q)))]
        }
        ("forward_dynamics_derivatives", [q, qd, tau]) => {
            let (dq, dqd, dtau) = reference.compute_forward_dynamics_derivatives(q, qd, tau);
            vec![
                ("dqdd_dq", row_major(dq)),
                ("dqdd_dqd", row_major(dqd)),
                ("dqdd_dtau", row_major(dtau)),
            ]
        }
        ("inverse_mass_matrix", [q]) => vec![(
            "inverse_mass_matrix",
            row_major(reference.compute_inverse_mass_matrix(q)),
        )],
        ("kinetic_energy", [q, qd]) => {
            vec![("kinetic_energy", vec![reference.kinetic_energy(q, qd)])]
        }
        ("potential_energy", [q]) => {
            vec![("potential_energy", vec![reference.potential_energy(q)])]
        }
        ("center_of_mass", [q]) => {
            let c = reference.center_of_mass(q);
            vec![("com", c.iter().copied().collect())]
        }
        ("centroidal_map", [q]) => {
            let a = reference.centroidal_map(q);
            vec![("centroidal_map", a.transpose().iter().copied().collect())]
        }
        ("regressor", [q, qd, qdd]) => {
            vec![("regressor", row_major(&reference.regressor(q, qd, qdd)))]
        }
        ("base_regressor", [q, qd, qdd]) => {
            let set = base_set_of(reference, base_set);
            let y = reference.regressor(q, qd, qdd);
            vec![("base_regressor", row_major(&set.base_regressor(&y)))]
        }
        ("adaptive_regressor", [q, qd, qd_r, qdd_r]) => {
            let set = base_set_of(reference, base_set);
            let y = reference.adaptive_regressor(q, qd, qd_r, qdd_r);
            vec![("adaptive_regressor", row_major(&set.base_regressor(&y)))]
        }
        _ => return None,
    })
}

/// The arguments of a function at sample `k`, by their names in its
/// [`Signature`]; `None` for an argument the samples do not hold (a
/// control law's target).
fn arguments<'a, const N: usize, const NQ: usize>(
    signature: &Signature,
    s: &'a Samples<N, NQ>,
    k: usize,
) -> Option<Vec<&'a [f64]>> {
    signature
        .args
        .iter()
        .map(|&arg| match arg {
            "q" => Some(&s.q[k][..]),
            "qd" => Some(&s.qd[k][..]),
            "qdd" => Some(&s.qdd[k][..]),
            "tau" => Some(&s.tau[k][..]),
            // The Slotine–Li regressor's references: any values will do,
            // the samples' q̈ and τ stand in for them.
            "qd_r" => Some(&s.qdd[k][..]),
            "qdd_r" => Some(&s.tau[k][..]),
            _ => None,
        })
        .collect()
}

/// A by-name evaluator of generated functions, as [`Robot::evaluate`].
pub type Evaluator<'a> = &'a dyn Fn(&str, &[&[f64]]) -> Option<Vec<Vec<f64>>>;

/// Checks every generated function of `R` against the reference built from
/// `R::model()` (`N` its DoF; [`check_nq`] for a floating or planar base).
pub fn check<R: Robot<N>, const N: usize>(samples: &Samples<N>, tolerance: Tolerance) -> Report {
    check_nq::<R, N, N>(samples, tolerance)
}

/// [`check`] for a robot whose configuration has `NQ` entries and whose
/// velocity `N` (a floating or planar base: `Name::NQ`, `Name::NV`):
/// `kinodyn::check_nq::<Solo, 18, 19>(&Samples::random::<Solo>(1000, 1), …)`.
pub fn check_nq<R: Robot<N, NQ>, const N: usize, const NQ: usize>(
    samples: &Samples<N, NQ>,
    tolerance: Tolerance,
) -> Report {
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
///
/// Never panics on a mismatched robot: an unknown `end_effector`, a model
/// whose DoF is not `N` or samples of unequal lengths are reported in
/// [`Report::problems`] and nothing is compared.
pub fn check_with<const N: usize, const NQ: usize>(
    model: crate::Model,
    end_effector: &str,
    functions: &[Signature],
    evaluate: Evaluator<'_>,
    samples: &Samples<N, NQ>,
    tolerance: Tolerance,
) -> Report {
    let mut report = Report {
        quantities: Vec::new(),
        samples: samples.len(),
        tolerance,
        problems: Vec::new(),
        unchecked: Vec::new(),
    };
    let frame = match model.frame_index(end_effector) {
        Ok(frame) => Some(frame),
        Err(e) => {
            report
                .problems
                .push(format!("unknown end effector \"{end_effector}\": {e}"));
            None
        }
    };
    if (model.nv(), model.nq()) != (N, NQ) {
        report
            .problems
            .push(if N == NQ && model.nq() == model.nv() {
                format!(
                    "the model \"{}\" has {} DoF, the robot {N}",
                    model.name,
                    model.nv()
                )
            } else {
                format!(
                    "the model \"{}\" has nv = {}, nq = {}, the robot {N} and {NQ}",
                    model.name,
                    model.nv(),
                    model.nq()
                )
            });
    }
    let lengths = [
        samples.q.len(),
        samples.qd.len(),
        samples.qdd.len(),
        samples.tau.len(),
    ];
    if lengths.iter().any(|&l| l != lengths[0]) {
        report.problems.push(format!(
            "samples of unequal lengths: q {}, qd {}, qdd {}, tau {}",
            lengths[0], lengths[1], lengths[2], lengths[3]
        ));
    }
    if samples.is_empty() {
        report.problems.push("no samples".to_string());
    }
    let Some(frame) = frame.filter(|_| report.problems.is_empty()) else {
        return report;
    };
    let mut reference = Reference::new(&model);
    let mut base_set = None;
    let rows = &mut report.quantities;
    for signature in functions {
        let name = signature.name;
        let mut compared = false;
        for k in 0..samples.len() {
            let Some(args) = arguments(signature, samples, k) else {
                break;
            };
            let (Some(generated), Some(expected)) = (
                evaluate(name, &args),
                reference_outputs_with(&mut reference, &mut base_set, frame, name, &args),
            ) else {
                break;
            };
            compared = true;
            if generated.len() != expected.len() {
                let problem = format!(
                    "{name}: {} generated outputs, the reference has {}",
                    generated.len(),
                    expected.len()
                );
                if !report.problems.contains(&problem) {
                    report.problems.push(problem);
                }
            }
            for ((output, want), got) in expected.iter().zip(&generated) {
                let label = if expected.len() > 1 {
                    format!("{name}.{output}")
                } else {
                    name.to_string()
                };
                if got.len() != want.len() {
                    let problem = format!(
                        "{label}: {} generated values, the reference has {}",
                        got.len(),
                        want.len()
                    );
                    if !report.problems.contains(&problem) {
                        report.problems.push(problem);
                    }
                }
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
        if !compared {
            report.unchecked.push(name.to_string());
        }
    }
    if report.quantities.is_empty() {
        report.problems.push(format!(
            "nothing was compared: none of the functions [{}] has both generated code and a reference",
            functions
                .iter()
                .map(|f| f.name)
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    report
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A two-joint arm with a fixed tool frame.
    const ARM: &str = r#"<robot name="arm">
  <link name="base"/>
  <link name="upper"><inertial><origin xyz="0 0 0.2"/><mass value="1.5"/>
    <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.001"/></inertial></link>
  <link name="lower"><inertial><origin xyz="0.1 0 0.15"/><mass value="0.8"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.002"/></inertial></link>
  <link name="tool"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="3"/></joint>
  <joint name="elbow" type="continuous"><parent link="upper"/><child link="lower"/>
    <origin xyz="0 0 0.4" rpy="0.3 0 0"/><axis xyz="1 0 0"/></joint>
  <joint name="flange" type="fixed"><parent link="lower"/><child link="tool"/>
    <origin xyz="0 0 0.3"/></joint>
</robot>"#;

    const STANDARD: &[Signature] = &[
        Signature {
            name: "fk",
            args: &["q"],
        },
        Signature {
            name: "jacobian",
            args: &["q"],
        },
        Signature {
            name: "fk_jacobian",
            args: &["q"],
        },
        Signature {
            name: "jdot_qd",
            args: &["q", "qd"],
        },
        Signature {
            name: "mass_matrix",
            args: &["q"],
        },
        Signature {
            name: "coriolis",
            args: &["q", "qd"],
        },
        Signature {
            name: "gravity",
            args: &["q"],
        },
        Signature {
            name: "inverse_dynamics",
            args: &["q", "qd", "qdd"],
        },
        Signature {
            name: "nonlinear_effects",
            args: &["q", "qd"],
        },
        Signature {
            name: "forward_dynamics",
            args: &["q", "qd", "tau"],
        },
    ];

    const DERIVATIVES: &[Signature] = &[
        Signature {
            name: "inverse_dynamics_derivatives",
            args: &["q", "qd", "qdd"],
        },
        Signature {
            name: "gravity_derivatives",
            args: &["q"],
        },
        Signature {
            name: "forward_dynamics_derivatives",
            args: &["q", "qd", "tau"],
        },
        Signature {
            name: "inverse_mass_matrix",
            args: &["q"],
        },
    ];

    /// The outputs of the reference, standing in for generated code, with
    /// `bias` added to every value of `mass_matrix`.
    fn evaluate_arm(ee: &str, bias: f64, name: &str, args: &[&[f64]]) -> Option<Vec<Vec<f64>>> {
        let model = Model::from_urdf_str(ARM, "arm.urdf").ok()?;
        let frame = model.frame_index(ee).ok()?;
        let mut reference = Reference::new(&model);
        let outputs = reference_outputs(&mut reference, frame, name, args)?;
        Some(
            outputs
                .into_iter()
                .map(|(_, mut v)| {
                    if name == "mass_matrix" {
                        v.iter_mut().for_each(|x| *x += bias);
                    }
                    v
                })
                .collect(),
        )
    }

    use crate::Model;

    macro_rules! arm_robot {
        ($name:ident, ee = $ee:expr, functions = $functions:expr, evaluate = $evaluate:expr) => {
            struct $name;
            impl Robot<2> for $name {
                const JOINT_NAMES: [&'static str; 2] = ["shoulder", "elbow"];
                const LOWER_LIMITS: [f64; 2] = [-2.0, f64::NEG_INFINITY];
                const UPPER_LIMITS: [f64; 2] = [2.0, f64::INFINITY];
                const END_EFFECTOR: &'static str = $ee;
                const GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];
                const FUNCTIONS: &'static [Signature] = $functions;
                fn model() -> Model {
                    Model::from_urdf_str(ARM, "arm.urdf").expect("valid")
                }
                fn evaluate(name: &str, args: &[&[f64]]) -> Option<Vec<Vec<f64>>> {
                    let evaluate: fn(&str, &[&[f64]]) -> Option<Vec<Vec<f64>>> = $evaluate;
                    evaluate(name, args)
                }
            }
        };
    }

    arm_robot!(
        Good,
        ee = "tool",
        functions = STANDARD,
        evaluate = |n, a| evaluate_arm("tool", 0.0, n, a)
    );
    arm_robot!(
        Derivatives,
        ee = "tool",
        functions = DERIVATIVES,
        evaluate = |n, a| evaluate_arm("tool", 0.0, n, a)
    );
    arm_robot!(
        TransposedDerivatives,
        ee = "tool",
        functions = DERIVATIVES,
        evaluate = |n, a| {
            let mut outputs = evaluate_arm("tool", 0.0, n, a)?;
            for m in &mut outputs {
                m.swap(1, 2);
            }
            Some(outputs)
        }
    );
    arm_robot!(
        Off,
        ee = "tool",
        functions = STANDARD,
        evaluate = |n, a| evaluate_arm("tool", 1e-6, n, a)
    );
    arm_robot!(
        NoSuchLink,
        ee = "toool",
        functions = STANDARD,
        evaluate = |n, a| evaluate_arm("tool", 0.0, n, a)
    );
    arm_robot!(
        NoFunctions,
        ee = "tool",
        functions = &[],
        evaluate = |n, a| evaluate_arm("tool", 0.0, n, a)
    );
    arm_robot!(
        Unreferenced,
        ee = "tool",
        functions = &[
            Signature {
                name: "task",
                args: &["q"]
            },
            Signature {
                name: "task_jacobian",
                args: &["q"]
            }
        ],
        evaluate = |_, _| Some(vec![vec![0.0; 3]])
    );
    arm_robot!(
        Silent,
        ee = "tool",
        functions = STANDARD,
        evaluate = |_, _| None
    );
    arm_robot!(
        Short,
        ee = "tool",
        functions = &[Signature {
            name: "gravity",
            args: &["q"]
        }],
        evaluate = |_, _| Some(vec![vec![0.0]])
    );
    arm_robot!(
        WithTask,
        ee = "tool",
        functions = &[
            Signature {
                name: "fk",
                args: &["q"]
            },
            Signature {
                name: "task",
                args: &["q"]
            },
            Signature {
                name: "gravity",
                args: &["q"]
            }
        ],
        evaluate = |n, a| match n {
            "task" => Some(vec![vec![0.0; 3]]),
            _ => evaluate_arm("tool", 0.0, n, a),
        }
    );

    fn samples() -> Samples<2> {
        Samples::random::<Good>(20, 9)
    }

    #[test]
    fn an_ordinary_robot_passes() {
        let report = check::<Good, 2>(&samples(), Tolerance::default());
        assert!(report.passed(), "{report}");
        assert!(
            report.problems.is_empty() && report.unchecked.is_empty(),
            "{report:?}"
        );
        assert_eq!(report.samples, 20);
        assert_eq!(report.quantities.len(), 13, "{report}");
        assert_eq!(report.worst(), 0.0);
        let text = report.to_string();
        assert!(!text.contains("FAIL"), "{text}");
        assert_eq!(text.lines().count(), 14, "{text}");
    }

    #[test]
    fn derivative_functions_are_compared_row_major() {
        let report = check::<Derivatives, 2>(&samples(), Tolerance::default());
        assert!(report.passed(), "{report}");
        let names: Vec<&str> = report.quantities.iter().map(|q| q.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "inverse_dynamics_derivatives.dtau_dq",
                "inverse_dynamics_derivatives.dtau_dqd",
                "gravity_derivatives",
                "forward_dynamics_derivatives.dqdd_dq",
                "forward_dynamics_derivatives.dqdd_dqd",
                "forward_dynamics_derivatives.dqdd_dtau",
                "inverse_mass_matrix",
            ]
        );
        // Row-major: entry 1 is (0, 1) = ∂ output 0 / ∂ input 1.
        let model = Model::from_urdf_str(ARM, "arm.urdf").unwrap();
        let mut reference = Reference::new(&model);
        let (q, qd, qdd) = ([0.3, -0.7], [0.4, 1.1], [-0.2, 0.5]);
        let outputs = reference_outputs(
            &mut reference,
            0,
            "inverse_dynamics_derivatives",
            &[&q, &qd, &qdd],
        )
        .unwrap();
        let (dq, _) = reference.inverse_dynamics_derivatives(&q, &qd, &qdd);
        assert_eq!(
            outputs[0].1,
            [dq[(0, 0)], dq[(0, 1)], dq[(1, 0)], dq[(1, 1)]]
        );
        // A transposed generated matrix (column-major) fails: ∂τ/∂q and ∂q̈/∂q
        // are not symmetric.
        let report = check::<TransposedDerivatives, 2>(&samples(), Tolerance::default());
        assert!(!report.passed(), "{report}");
        let failed: Vec<&str> = report
            .quantities
            .iter()
            .filter(|q| q.worst > 1e-10)
            .map(|q| q.name.as_str())
            .collect();
        assert!(
            failed.contains(&"inverse_dynamics_derivatives.dtau_dq"),
            "{report}"
        );
        assert!(
            failed.contains(&"forward_dynamics_derivatives.dqdd_dq"),
            "{report}"
        );
    }

    #[test]
    fn an_error_beyond_the_tolerance_fails_and_says_where() {
        let report = check::<Off, 2>(&samples(), Tolerance::default());
        assert!(!report.passed(), "{report}");
        assert!(report.problems.is_empty(), "{report:?}");
        let row = report
            .quantities
            .iter()
            .find(|q| q.name == "mass_matrix")
            .unwrap();
        assert!((row.worst - 1e-6).abs() < 1e-9, "{row:?}");
        assert!(report.to_string().contains("FAIL"));
        assert!(check::<Off, 2>(&samples(), Tolerance(1e-5)).passed());
    }

    #[test]
    fn an_unknown_end_effector_fails() {
        let report = check::<NoSuchLink, 2>(&samples(), Tolerance::default());
        assert!(!report.passed(), "{report}");
        assert!(report.quantities.is_empty());
        assert_eq!(report.problems.len(), 1, "{report:?}");
        let text = report.to_string();
        assert!(
            text.contains("FAIL: unknown end effector \"toool\"") && text.contains("\"tool\""),
            "{text}"
        );
    }

    #[test]
    fn no_samples_fails() {
        let empty = Samples::random::<Good>(0, 1);
        assert!(empty.is_empty());
        let report = check::<Good, 2>(&empty, Tolerance::default());
        assert!(!report.passed(), "{report}");
        assert!(report.to_string().contains("FAIL: no samples"), "{report}");
    }

    #[test]
    fn samples_of_unequal_lengths_fail_without_panicking() {
        let mut s = samples();
        s.tau.pop();
        let report = check::<Good, 2>(&s, Tolerance::default());
        assert!(!report.passed(), "{report}");
        assert!(report.to_string().contains("unequal lengths"), "{report}");
    }

    #[test]
    fn no_generated_function_fails() {
        let report = check::<NoFunctions, 2>(&samples(), Tolerance::default());
        assert!(!report.passed(), "{report}");
        assert!(
            report.to_string().contains("FAIL: nothing was compared"),
            "{report}"
        );
    }

    #[test]
    fn functions_without_a_reference_alone_fail() {
        let report = check::<Unreferenced, 2>(&samples(), Tolerance::default());
        assert!(!report.passed(), "{report}");
        assert_eq!(report.unchecked, ["task", "task_jacobian"]);
        let text = report.to_string();
        assert!(text.contains("FAIL: nothing was compared"), "{text}");
        assert!(
            text.contains("not compared (no reference): task, task_jacobian"),
            "{text}"
        );
    }

    #[test]
    fn an_evaluator_that_provides_nothing_fails() {
        let report = check::<Silent, 2>(&samples(), Tolerance::default());
        assert!(!report.passed(), "{report}");
        assert_eq!(report.unchecked.len(), STANDARD.len());
        assert!(
            report.to_string().contains("FAIL: nothing was compared"),
            "{report}"
        );
    }

    #[test]
    fn an_output_of_the_wrong_length_fails() {
        let report = check::<Short, 2>(&samples(), Tolerance::default());
        assert!(!report.passed(), "{report}");
        assert_eq!(report.problems.len(), 1, "{report:?}");
        assert!(
            report
                .to_string()
                .contains("FAIL: gravity: 1 generated values, the reference has 2"),
            "{report}"
        );
    }

    #[test]
    fn a_function_without_a_reference_beside_checked_ones_passes() {
        let report = check::<WithTask, 2>(&samples(), Tolerance::default());
        assert!(report.passed(), "{report}");
        assert_eq!(report.unchecked, ["task"]);
        assert_eq!(report.quantities.len(), 3);
        assert!(
            report
                .to_string()
                .contains("not compared (no reference): task")
        );
    }

    #[test]
    fn a_model_of_another_dof_fails_without_panicking() {
        let samples = Samples::<3>::random_within(&[-1.0; 3], &[1.0; 3], 5, 1);
        let model = Model::from_urdf_str(ARM, "arm.urdf").unwrap();
        let report = check_with::<3, 3>(
            model,
            "tool",
            STANDARD,
            &|_, _| None,
            &samples,
            Tolerance::default(),
        );
        assert!(!report.passed(), "{report}");
        assert!(
            report.to_string().contains("has 2 DoF, the robot 3"),
            "{report}"
        );
    }

    #[test]
    fn a_report_without_quantities_never_passes() {
        let report = Report {
            quantities: Vec::new(),
            samples: 10,
            tolerance: Tolerance::default(),
            problems: Vec::new(),
            unchecked: Vec::new(),
        };
        assert!(!report.passed());
        assert!(report.to_string().contains("FAIL: nothing was compared"));
    }
}
