//! The generic numeric reference against Pinocchio, on every fixture in
//! `tests/fixtures/pinocchio/`: pose, Jacobian, J̇q̇, H, C, g, τ and forward
//! dynamics, and the derivatives ∂τ/∂q, ∂τ/∂q̇, ∂g/∂q, ∂q̈/∂q, ∂q̈/∂q̇,
//! ∂q̈/∂τ = H⁻¹, the dynamics regressor Y and the inertial parameters π
//! (rows and column blocks mapped by joint name), sample by sample, to 1e-9
//! (absolute, relative above 1).

use kinodyn::Reference;
use kinodyn_tests::fixtures::{self, vector_to_fixture, vector_to_model};

const TOLERANCE: f64 = 1e-9;

/// Quantities compared, in report order.
const QUANTITIES: [&str; 9] = [
    "ee_pos", "ee_rot", "jacobian", "jdot_qd", "H", "C", "g", "tau", "aba_qdd",
];

/// `max |a − b| / max(1, |b|)`.
fn error(ours: &[f64], truth: &[f64]) -> f64 {
    assert_eq!(ours.len(), truth.len());
    ours.iter()
        .zip(truth)
        .map(|(a, b)| (a - b).abs() / b.abs().max(1.0))
        .fold(0.0, f64::max)
}

/// The worst error of each quantity, per fixture and over all fixtures,
/// and the samples out of tolerance.
struct Tally<const K: usize> {
    names: [&'static str; K],
    worst: [f64; K],
    fixture: [f64; K],
    failures: Vec<String>,
}

impl<const K: usize> Tally<K> {
    fn new(names: [&'static str; K]) -> Tally<K> {
        Tally {
            names,
            worst: [0.0; K],
            fixture: [0.0; K],
            failures: Vec::new(),
        }
    }

    /// Compares one sample's quantities, in `names` order.
    fn sample(&mut self, name: &str, s: usize, ours: &[Vec<f64>], truth: &[&[f64]]) {
        for (k, quantity) in self.names.iter().enumerate() {
            let e = error(&ours[k], truth[k]);
            self.fixture[k] = self.fixture[k].max(e);
            if e > TOLERANCE {
                self.failures.push(format!(
                    "{name} sample {s}: {quantity} error {e:.3e}\n  ours  {:?}\n  truth {:?}",
                    ours[k], truth[k]
                ));
            }
        }
    }

    /// Prints the fixture's worst errors and folds them into the overall ones.
    fn fixture_done(&mut self, name: &str, samples: usize, dof: usize) {
        eprintln!(
            "{name} ({samples} samples, {dof} DoF): {}",
            self.line(&self.fixture)
        );
        for (w, e) in self.worst.iter_mut().zip(self.fixture) {
            *w = w.max(e);
        }
        self.fixture = [0.0; K];
    }

    fn line(&self, values: &[f64; K]) -> String {
        let parts: Vec<String> = self
            .names
            .iter()
            .zip(values)
            .map(|(q, e)| format!("{q} {e:.1e}"))
            .collect();
        parts.join(", ")
    }

    /// Prints the worst errors over all fixtures under `label`; the failures.
    fn finish(self, label: &str) -> Vec<String> {
        eprintln!("{label}: {}", self.line(&self.worst));
        self.failures
    }
}

/// A model-order n x n matrix (column-major, nalgebra) as fixture-order row-major.
fn matrix_to_fixture(order: &[usize], m: &kinodyn::nalgebra::DMatrix<f64>) -> Vec<f64> {
    order
        .iter()
        .flat_map(|&r| order.iter().map(move |&c| m[(r, c)]))
        .collect()
}

/// Derivative quantities compared, in report order (the fixture fields).
const DERIVATIVES: [&str; 6] = [
    "dtau_dq",
    "dtau_dqd",
    "dg_dq",
    "dqdd_dq",
    "dqdd_dqd",
    "dqdd_dtau",
];

/// Fixtures that may lack the derivative fields, with the reason. Empty:
/// every fixture has them (Pinocchio 4.1's derivative algorithms refuse
/// mimic joints, so the three mimic fixtures hold them through the full
/// model projected by the mimic map; `tools/pinocchio/README.md`).
const WITHOUT_DERIVATIVES: &[(&str, &str)] = &[];

#[test]
fn reference_derivatives_match_pinocchio() {
    let all = fixtures::load_all();
    assert!(
        !all.is_empty(),
        "no fixtures in {}",
        fixtures::dir().display()
    );
    let mut tally = Tally::new(DERIVATIVES);
    let mut compared = 0;
    for (name, fixture) in &all {
        let stem = name.trim_end_matches(".json");
        if let Some((_, reason)) = WITHOUT_DERIVATIVES.iter().find(|(f, _)| *f == stem) {
            eprintln!("{name}: derivatives skipped: {reason}");
            continue;
        }
        let model = fixture.model().unwrap_or_else(|e| panic!("{name}: {e}"));
        let order = fixture
            .dof_order(&model)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut reference = Reference::new(&model);
        for (s, sample) in fixture.samples.iter().enumerate() {
            let truth: [&Option<Vec<f64>>; 6] = [
                &sample.dtau_dq,
                &sample.dtau_dqd,
                &sample.dg_dq,
                &sample.dqdd_dq,
                &sample.dqdd_dqd,
                &sample.dqdd_dtau,
            ];
            let truth = truth.map(|t| {
                t.as_deref().unwrap_or_else(|| {
                    panic!(
                        "{name} sample {s}: no derivative fields; regenerate with \
                         tools/pinocchio/check_against_ref.py --update, or list the fixture in \
                         WITHOUT_DERIVATIVES with a reason"
                    )
                })
            });
            let q = vector_to_model(&order, &sample.q);
            let qd = vector_to_model(&order, &sample.qd);
            let qdd = vector_to_model(&order, &sample.qdd);
            let tau = vector_to_model(&order, &sample.tau);
            let (dtau_dq, dtau_dqd) = reference.inverse_dynamics_derivatives(&q, &qd, &qdd);
            let dg_dq = reference.gravity_derivatives(&q);
            let (dqdd_dq, dqdd_dqd, dqdd_dtau) =
                reference.forward_dynamics_derivatives(&q, &qd, &tau);
            let ours = [dtau_dq, dtau_dqd, dg_dq, dqdd_dq, dqdd_dqd, dqdd_dtau]
                .map(|m| matrix_to_fixture(&order, &m));
            tally.sample(name, s, &ours, &truth);
        }
        compared += 1;
        tally.fixture_done(name, fixture.samples.len(), model.dof());
    }
    let failures = tally.finish(&format!("derivatives, worst over {compared} fixtures"));
    assert_eq!(
        compared + WITHOUT_DERIVATIVES.len(),
        all.len(),
        "a fixture listed in WITHOUT_DERIVATIVES is missing"
    );
    assert!(
        failures.is_empty(),
        "{} derivative disagreements with Pinocchio:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// Regressor quantities compared, in report order: π and Y against
/// Pinocchio's; Y π = τ with ours and with Pinocchio's; the adaptive
/// regressor (at q̇_r = the sample's q̈, q̈_r = its q̇) times π against
/// H q̈_r + C q̇_r + g from Pinocchio's H, C and g.
const REGRESSOR: [&str; 5] = [
    "dynamic_parameters",
    "regressor",
    "Y_pi_vs_tau",
    "pinocchio_Y_pi_vs_tau",
    "adaptive_Y_pi_vs_HCg",
];

/// Fixtures that may lack the regressor fields, with the reason. Empty:
/// every fixture has them (Pinocchio 4.1's `computeJointTorqueRegressor`
/// refuses mimic joints, so the four mimic fixtures hold the full model's
/// regressor projected by the mimic map; `tools/pinocchio/README.md`).
const WITHOUT_REGRESSOR: &[(&str, &str)] = &[];

/// `y · x` for a row-major `rows x x.len()` matrix.
fn row_major_times(y: &[f64], x: &[f64]) -> Vec<f64> {
    y.chunks(x.len())
        .map(|row| row.iter().zip(x).map(|(a, b)| a * b).sum())
        .collect()
}

#[test]
fn reference_regressor_matches_pinocchio() {
    let all = fixtures::load_all();
    assert!(
        !all.is_empty(),
        "no fixtures in {}",
        fixtures::dir().display()
    );
    let mut tally = Tally::new(REGRESSOR);
    let mut compared = 0;
    for (name, fixture) in &all {
        let stem = name.trim_end_matches(".json");
        if let Some((_, reason)) = WITHOUT_REGRESSOR.iter().find(|(f, _)| *f == stem) {
            eprintln!("{name}: regressor skipped: {reason}");
            continue;
        }
        let missing = || {
            format!(
                "{name}: no regressor fields; regenerate with tools/pinocchio/check_against_ref.py \
                 --update, or list the fixture in WITHOUT_REGRESSOR with a reason"
            )
        };
        let joints = fixture
            .regressor_joints
            .as_ref()
            .unwrap_or_else(|| panic!("{}", missing()));
        let pi_truth = fixture
            .dynamic_parameters
            .as_ref()
            .unwrap_or_else(|| panic!("{}", missing()));
        let model = fixture.model().unwrap_or_else(|e| panic!("{name}: {e}"));
        let order = fixture
            .dof_order(&model)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut reference = Reference::new(&model);
        // blocks[b] = our block holding the body of the fixture's block b.
        let ours = reference.parameter_bodies();
        let blocks: Vec<usize> = joints
            .iter()
            .map(|joint| {
                ours.iter()
                    .position(|&j| model.joints[j].name == *joint)
                    .unwrap_or_else(|| {
                        panic!("{name}: regressor joint {joint} is not a moving joint of the model")
                    })
            })
            .collect();
        let mut sorted = blocks.clone();
        sorted.sort_unstable();
        assert_eq!(
            sorted,
            (0..ours.len()).collect::<Vec<_>>(),
            "{name}: regressor blocks vs moving joints"
        );
        let width = 10 * blocks.len();
        assert_eq!(pi_truth.len(), width, "{name}: dynamic_parameters length");
        let pi = reference.dynamic_parameters();
        let pi_fixture: Vec<f64> = blocks
            .iter()
            .flat_map(|&k| pi.rows(10 * k, 10).iter().copied().collect::<Vec<_>>())
            .collect();
        let n = order.len();
        for (s, sample) in fixture.samples.iter().enumerate() {
            let y_truth = sample
                .regressor
                .as_deref()
                .unwrap_or_else(|| panic!("{} (sample {s})", missing()));
            assert_eq!(
                y_truth.len(),
                n * width,
                "{name} sample {s}: regressor size"
            );
            let q = vector_to_model(&order, &sample.q);
            let qd = vector_to_model(&order, &sample.qd);
            let qdd = vector_to_model(&order, &sample.qdd);
            let y = reference.regressor(&q, &qd, &qdd);
            let y_fixture: Vec<f64> = order
                .iter()
                .flat_map(|&row| {
                    blocks
                        .iter()
                        .flat_map(move |&k| (10 * k..10 * k + 10).map(move |c| (row, c)))
                })
                .map(|(r, c)| y[(r, c)])
                .collect();
            let y_pi = vector_to_fixture(&order, (&y * &pi).as_slice());
            // The adaptive regressor at q̇_r = q̈, q̈_r = q̇, against Pinocchio's H, C, g.
            let adaptive = reference.adaptive_regressor(&q, &qd, &qdd, &qd);
            let adaptive_pi = vector_to_fixture(&order, (&adaptive * &pi).as_slice());
            let hcg: Vec<f64> = row_major_times(&sample.h, &sample.qd)
                .iter()
                .zip(row_major_times(&sample.c, &sample.qdd))
                .zip(&sample.g)
                .map(|((h, c), g)| h + c + g)
                .collect();
            let ours = [
                pi_fixture.clone(),
                y_fixture,
                y_pi,
                row_major_times(y_truth, pi_truth),
                adaptive_pi,
            ];
            let truth: [&[f64]; 5] = [pi_truth, y_truth, &sample.tau, &sample.tau, &hcg];
            tally.sample(name, s, &ours, &truth);
        }
        compared += 1;
        tally.fixture_done(name, fixture.samples.len(), model.dof());
    }
    let failures = tally.finish(&format!("regressor, worst over {compared} fixtures"));
    assert_eq!(
        compared + WITHOUT_REGRESSOR.len(),
        all.len(),
        "a fixture listed in WITHOUT_REGRESSOR is missing"
    );
    assert!(
        failures.is_empty(),
        "{} regressor disagreements with Pinocchio:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn reference_matches_pinocchio() {
    let all = fixtures::load_all();
    assert!(
        !all.is_empty(),
        "no fixtures in {}",
        fixtures::dir().display()
    );
    let mut tally = Tally::new(QUANTITIES);
    for (name, fixture) in &all {
        let model = fixture.model().unwrap_or_else(|e| panic!("{name}: {e}"));
        let order = fixture
            .dof_order(&model)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(order.len(), model.dof(), "{name}: DoF count");
        let ee = model
            .frame_index(&fixture.ee_frame)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut reference = Reference::new(&model);
        for (s, sample) in fixture.samples.iter().enumerate() {
            let q = vector_to_model(&order, &sample.q);
            let qd = vector_to_model(&order, &sample.qd);
            let qdd = vector_to_model(&order, &sample.qdd);
            let pose = reference.frame_transform(&q, ee);
            let rotation: Vec<f64> = (0..3)
                .flat_map(|r| (0..3).map(move |c| (r, c)))
                .map(|(r, c)| pose.rotation[(r, c)])
                .collect();
            let jacobian = reference.jacobian(&q, ee);
            let jacobian: Vec<f64> = (0..6)
                .flat_map(|r| order.iter().map(move |&c| (r, c)))
                .map(|(r, c)| jacobian[(r, c)])
                .collect();
            let tau_model = vector_to_model(&order, &sample.tau);
            let ours: [Vec<f64>; 9] = [
                pose.translation.as_slice().to_vec(),
                rotation,
                jacobian,
                reference.jdot_qd(&q, &qd, ee).as_slice().to_vec(),
                matrix_to_fixture(&order, &reference.mass_matrix(&q)),
                matrix_to_fixture(&order, &reference.coriolis(&q, &qd)),
                vector_to_fixture(&order, reference.gravity(&q).as_slice()),
                vector_to_fixture(&order, reference.inverse_dynamics(&q, &qd, &qdd).as_slice()),
                vector_to_fixture(
                    &order,
                    reference.forward_dynamics(&q, &qd, &tau_model).as_slice(),
                ),
            ];
            let truth: [&[f64]; 9] = [
                &sample.ee_pos,
                &sample.ee_rot,
                &sample.jacobian,
                &sample.jdot_qd,
                &sample.h,
                &sample.c,
                &sample.g,
                &sample.tau,
                &sample.aba_qdd,
            ];
            tally.sample(name, s, &ours, &truth);
        }
        tally.fixture_done(name, fixture.samples.len(), model.dof());
    }
    let failures = tally.finish("worst over all fixtures");
    assert!(
        failures.is_empty(),
        "{} disagreements with Pinocchio:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// The fixtures with locked joints, on the model of the full URDF with those
/// joints at their locked values and at rest: the fixture's DoFs must see
/// the same pose, Jacobian columns, J̇q̇, H and C blocks, g and τ. This runs
/// the parser's `<mimic>` handling (Panda's fingers) against Pinocchio.
#[test]
fn unlocked_models_match_pinocchio_on_the_locked_dofs() {
    let mut compared = 0;
    for (name, fixture) in fixtures::load_all() {
        if fixture.locked_joints.is_empty() {
            continue;
        }
        let model = fixture
            .unlocked_model()
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let n = model.dof();
        let order = fixture
            .dof_order(&model)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut locked = vec![0.0; n];
        for (joint_name, &value) in &fixture.locked_joints {
            let joint = model.joints.iter().find(|j| &j.name == joint_name);
            let joint = joint.unwrap_or_else(|| panic!("{name}: no joint {joint_name}"));
            if joint.is_mimic() {
                let leader = locked[joint.dof];
                assert!(
                    (joint.multiplier * leader + joint.offset - value).abs() < 1e-15,
                    "{name}: locked mimic joint {joint_name} is inconsistent with its leader"
                );
            } else {
                locked[joint.dof] = value;
            }
        }
        let ee = model.frame_index(&fixture.ee_frame).unwrap();
        let mut reference = Reference::new(&model);
        let m = order.len();
        for (s, sample) in fixture.samples.iter().enumerate() {
            let embed = |v: &[f64], base: &[f64]| {
                let mut out = base.to_vec();
                for (k, &i) in order.iter().enumerate() {
                    out[i] = v[k];
                }
                out
            };
            let zero = vec![0.0; n];
            let (q, qd, qdd) = (
                embed(&sample.q, &locked),
                embed(&sample.qd, &zero),
                embed(&sample.qdd, &zero),
            );
            let pose = reference.frame_transform(&q, ee);
            let jacobian = reference.jacobian(&q, ee);
            let h = reference.mass_matrix(&q);
            let c = reference.coriolis(&q, &qd);
            let checks: [(&str, Vec<f64>, &[f64]); 8] = [
                (
                    "ee_pos",
                    pose.translation.as_slice().to_vec(),
                    &sample.ee_pos,
                ),
                (
                    "ee_rot",
                    (0..9).map(|k| pose.rotation[(k / 3, k % 3)]).collect(),
                    &sample.ee_rot,
                ),
                (
                    "jacobian",
                    (0..6 * m)
                        .map(|k| jacobian[(k / m, order[k % m])])
                        .collect(),
                    &sample.jacobian,
                ),
                (
                    "jdot_qd",
                    reference.jdot_qd(&q, &qd, ee).as_slice().to_vec(),
                    &sample.jdot_qd,
                ),
                ("H", matrix_to_fixture(&order, &h), &sample.h),
                ("C", matrix_to_fixture(&order, &c), &sample.c),
                (
                    "g",
                    vector_to_fixture(&order, reference.gravity(&q).as_slice()),
                    &sample.g,
                ),
                (
                    "tau",
                    vector_to_fixture(&order, reference.inverse_dynamics(&q, &qd, &qdd).as_slice()),
                    &sample.tau,
                ),
            ];
            for (quantity, ours, truth) in checks {
                let e = error(&ours, truth);
                assert!(
                    e <= TOLERANCE,
                    "{name} (unlocked) sample {s}: {quantity} error {e:.3e}"
                );
            }
        }
        eprintln!("{name}: unlocked model ({n} DoF) agrees on the {m} fixture DoFs");
        compared += 1;
    }
    eprintln!("{compared} fixtures with locked joints compared unlocked");
}
