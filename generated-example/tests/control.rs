//! The generated control laws of `PandaControl` (pose task + one constraint
//! function, every law) against the same laws evaluated numerically on the
//! reference's quantities, plus the properties the laws promise with the
//! default gains: exact away from singularities, convergent in closed loop,
//! bounded at and near singularities, and the same report from every law.

use generated_example::panda_control::PandaControl as P;
use kinodyn::control::reference::{self as law, DynamicsState, TaskState};
use kinodyn::control::{Adaptation, Command, Conditioning, Gains, JointGains, JointTarget, Target};
use kinodyn::nalgebra::{DVector, Matrix3, Vector3};
use kinodyn::{Reference, Rng, Robot};

const N: usize = 7;
type Tgt = Target<1>;

struct Fixture {
    reference: Reference,
    ee: usize,
}

impl Fixture {
    fn new() -> Fixture {
        let model = <P as Robot<N>>::model();
        let ee = model.frame_index(P::END_EFFECTOR).unwrap();
        Fixture {
            reference: Reference::new(&model),
            ee,
        }
    }

    fn task(&mut self, q: &[f64; N], qd: &[f64; N]) -> TaskState {
        generated_example::reference_task(&mut self.reference, self.ee, q, qd)
    }

    fn dynamics(&mut self, q: &[f64; N], qd: &[f64; N]) -> DynamicsState {
        DynamicsState {
            mass_matrix: self.reference.compute_mass_matrix(q).clone(),
            nonlinear_effects: self.reference.compute_nonlinear_effects(q, qd).clone(),
        }
    }
}

fn random_q(rng: &mut Rng) -> [f64; N] {
    std::array::from_fn(|i| {
        let (lo, hi) = (P::LOWER_LIMITS[i], P::UPPER_LIMITS[i]);
        rng.uniform(0.8 * lo + 0.2 * hi, 0.2 * lo + 0.8 * hi)
    })
}

fn random_target(rng: &mut Rng) -> Tgt {
    let q = random_q(rng);
    let (p, r, c) = P::task(&q);
    let mut t = Target::at(p, r, c);
    t.velocity = std::array::from_fn(|_| rng.uniform(-0.2, 0.2));
    t.constraint_velocity = [rng.uniform(-0.1, 0.1)];
    t.acceleration = std::array::from_fn(|_| rng.uniform(-0.5, 0.5));
    t.constraint_acceleration = [rng.uniform(-0.1, 0.1)];
    t
}

/// A random joint-space reference and the joint gains of computed torque.
fn random_joint_reference(rng: &mut Rng) -> (JointTarget<N>, JointGains<N>) {
    let reference = JointTarget {
        q: random_q(rng),
        qd: std::array::from_fn(|_| rng.uniform(-1.0, 1.0)),
        qdd: std::array::from_fn(|_| rng.uniform(-1.0, 1.0)),
    };
    let gains = JointGains {
        kp: [100.0; N],
        kd: [20.0; N],
    };
    (reference, gains)
}

fn gains(rng: &mut Rng) -> Gains<1> {
    Gains {
        kp: std::array::from_fn(|_| rng.uniform(1.0, 20.0)),
        kd: std::array::from_fn(|_| rng.uniform(1.0, 10.0)),
        kp_constraints: [rng.uniform(1.0, 20.0)],
        kd_constraints: [rng.uniform(1.0, 10.0)],
        null_space: rng.uniform(0.0, 2.0),
        damping: rng.uniform(0.0, 0.1),
        threshold: rng.uniform(0.0, 0.2),
        constraint_damping: rng.uniform(0.0, 0.1),
        constraint_threshold: rng.uniform(0.0, 0.3),
    }
}

/// Every field of a generated report against the reference's.
fn assert_report(what: &str, got: &Conditioning, want: &Conditioning, tol: f64) {
    let fields = [
        ("manipulability", got.manipulability, want.manipulability),
        ("singular_value", got.singular_value, want.singular_value),
        ("damping", got.damping, want.damping),
        (
            "constraint_conditioning",
            got.constraint_conditioning,
            want.constraint_conditioning,
        ),
    ];
    for (name, g, w) in fields {
        let e = (g - w).abs() / w.abs().max(1.0);
        assert!(
            e <= tol || g == w,
            "{what}.{name}: generated {g}, reference {w} (error {e:e})"
        );
    }
}

fn assert_close(what: &str, got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{what}: lengths");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        let e = (g - w).abs() / w.abs().max(1.0);
        assert!(
            e <= tol,
            "{what}[{i}]: generated {g}, reference {w} (error {e:e})"
        );
    }
}

#[test]
fn generated_laws_equal_reference_laws() {
    let mut fx = Fixture::new();
    let mut rng = Rng::new(5);
    for _ in 0..200 {
        let q = random_q(&mut rng);
        let qd: [f64; N] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let t = random_target(&mut rng);
        let g = gains(&mut rng);
        let s = fx.task(&q, &qd);
        let d = fx.dynamics(&q, &qd);
        let qdv = DVector::from_column_slice(&qd);

        let (want, c) = law::clik_transpose(&s, &t, &g);
        let got = P::clik_transpose(&q, &t, &g);
        assert_close("clik_transpose", &got.value, want.as_slice(), 1e-9);
        assert_report("clik_transpose", &got.conditioning, &c, 1e-9);

        let (want, c) = law::clik(&s, &t, &g);
        let got = P::clik(&q, &t, &g);
        assert_close("clik", &got.value, want.as_slice(), 1e-9);
        assert_report("clik", &got.conditioning, &c, 1e-9);

        let (want, c) = law::task_priority(&s, &t, &g);
        let got = P::task_priority(&q, &t, &g);
        assert_close("task_priority", &got.value, want.as_slice(), 1e-8);
        assert_report("task_priority", &got.conditioning, &c, 1e-8);

        let (want, c) = law::clik2(&s, &qdv, &t, &g);
        let got = P::clik2(&q, &qd, &t, &g);
        assert_close("clik2", &got.value, want.as_slice(), 1e-8);
        assert_report("clik2", &got.conditioning, &c, 1e-8);

        let (jt, jg) = random_joint_reference(&mut rng);
        let want = law::computed_torque(&q, &qd, &jt, &jg, |u| {
            fx.reference.inverse_dynamics(&q, &qd, u)
        });
        assert_close(
            "computed_torque",
            &P::computed_torque(&q, &qd, &jt, &jg),
            want.as_slice(),
            1e-9,
        );

        let estimate = Adaptation {
            parameters: std::array::from_fn(|k| P::BASE_PARAMETERS[k] * rng.uniform(0.5, 1.5)),
            gain: std::array::from_fn(|_| rng.uniform(0.0, 2.0)),
        };
        let (want_tau, want_rate) = law::slotine_li(&q, &qd, &jt, &jg, &estimate, |qd_r, qdd_r| {
            fx.reference
                .adaptive_regressor(&q, &qd, qd_r, qdd_r)
                .select_columns(P::BASE_COLUMNS.iter())
        });
        let (tau, rate) = P::slotine_li(&q, &qd, &jt, &jg, &estimate);
        assert_close("slotine_li.tau", &tau, want_tau.as_slice(), 1e-9);
        assert_close(
            "slotine_li.parameter_rate",
            &rate,
            want_rate.as_slice(),
            1e-9,
        );

        let (y, c) = law::decoupling_acceleration(&s, &qdv, &t, &g);
        let want = fx.reference.inverse_dynamics(&q, &qd, y.as_slice());
        let got = P::decoupling(&q, &qd, &t, &g);
        assert_close("decoupling", &got.value, want.as_slice(), 1e-7);
        assert_report("decoupling", &got.conditioning, &c, 1e-8);

        let tau0: [f64; N] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let (want, c) =
            law::operational_space(&s, &d, &qdv, &t, &g, &DVector::from_column_slice(&tau0));
        let got = P::operational_space(&q, &qd, &t, &g, &tau0);
        assert_close("operational_space", &got.value, want.as_slice(), 1e-7);
        assert_report("operational_space", &got.conditioning, &c, 1e-8);
    }
}

#[test]
fn constraint_rows_match_finite_differences() {
    let mut rng = Rng::new(6);
    let h = 1e-6;
    for _ in 0..50 {
        let q = random_q(&mut rng);
        let qd: [f64; N] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let j = P::task_jacobian(&q);
        for i in 0..N {
            let (mut a, mut b) = (q, q);
            a[i] += h;
            b[i] -= h;
            let fd = (P::task(&a).2[0] - P::task(&b).2[0]) / (2.0 * h);
            assert!((j[6][i] - fd).abs() < 1e-7, "J_c[{i}] {} vs {fd}", j[6][i]);
        }
        // J̇_c q̇ = d/dt (J_c q̇) along q(t) = q + t q̇.
        let rate =
            |x: &[f64; N]| -> f64 { (0..N).map(|i| P::task_jacobian(x)[6][i] * qd[i]).sum() };
        let a: [f64; N] = std::array::from_fn(|i| q[i] + h * qd[i]);
        let b: [f64; N] = std::array::from_fn(|i| q[i] - h * qd[i]);
        let fd = (rate(&a) - rate(&b)) / (2.0 * h);
        assert!((P::task_jdot_qd(&q, &qd)[6] - fd).abs() < 1e-6);
    }
}

fn orientation_error(r: &[[f64; 3]; 3], rd: &[[f64; 3]; 3]) -> f64 {
    let r = Matrix3::from_fn(|i, j| r[i][j]);
    let rd = Matrix3::from_fn(|i, j| rd[i][j]);
    let e = r.transpose() * rd;
    ((e.trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos()
}

#[test]
fn priority_keeps_the_task_exact_while_the_constraint_gives_way() {
    let mut fx = Fixture::new();
    let mut rng = Rng::new(9);
    for _ in 0..100 {
        let q = random_q(&mut rng);
        let s = fx.task(&q, &[0.0; N]);
        let mut t = random_target(&mut rng);
        // An elbow position far from anything reachable: the constraint is active and conflicts.
        t.constraints = [3.0];
        // The task undamped (exact at every configuration), the conflicting
        // constraint damped.
        let g = Gains::uniform(5.0, 0.0)
            .damped(0.0, 0.0)
            .damped_constraints(0.05, 0.05);
        let qd = P::task_priority(&q, &t, &g).value;
        let e = law::task_error(&s, &t);
        let je = s.jacobian.rows(0, 6);
        let got = je * DVector::from_column_slice(&qd);
        for r in 0..6 {
            let want = t.velocity[r] + g.kp[r] * e[r];
            assert!(
                (got[r] - want).abs() < 1e-9 * want.abs().max(1.0),
                "row {r}: J_e q̇ = {} vs {want}",
                got[r]
            );
        }
        // The constraint row did move the joints (it is active).
        let jc = s.jacobian.row(6);
        assert!((jc * DVector::from_column_slice(&qd))[0].abs() > 0.0);
    }
}

/// Every task-space law's command at one state.
fn commands(
    q: &[f64; N],
    qd: &[f64; N],
    t: &Tgt,
    g: &Gains<1>,
    tau0: &[f64; N],
) -> [(&'static str, Command<N>); 6] {
    [
        ("clik_transpose", P::clik_transpose(q, t, g)),
        ("clik", P::clik(q, t, g)),
        ("task_priority", P::task_priority(q, t, g)),
        ("clik2", P::clik2(q, qd, t, g)),
        ("decoupling", P::decoupling(q, qd, t, g)),
        ("operational_space", P::operational_space(q, qd, t, g, tau0)),
    ]
}

/// `a ≈ b` relative to `max(|b|, 1)`.
fn near(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1.0)
}

#[test]
fn every_law_reports_the_same_task_measures() {
    let mut rng = Rng::new(11);
    for _ in 0..100 {
        let q = random_q(&mut rng);
        let qd: [f64; N] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let t = random_target(&mut rng);
        let g = Gains::uniform(10.0, 5.0).null_space(1.0);
        let all = commands(&q, &qd, &t, &g, &[0.0; N]);
        let first = all[0].1.conditioning;
        for (name, cmd) in &all {
            let c = cmd.conditioning;
            assert!(
                near(c.manipulability, first.manipulability, 1e-12)
                    && near(c.singular_value, first.singular_value, 1e-12),
                "{name}: {c:?} vs clik_transpose {first:?}"
            );
        }
        // The one-level laws report the augmented σ̂, the prioritised ones the
        // projected constraint row; operational space has no constraint.
        let by = |n: &str| all.iter().find(|(m, _)| *m == n).unwrap().1.conditioning;
        assert!(near(
            by("clik").constraint_conditioning,
            by("clik2").constraint_conditioning,
            1e-12
        ));
        assert!(near(
            by("task_priority").constraint_conditioning,
            by("decoupling").constraint_conditioning,
            1e-12
        ));
        assert_eq!(
            by("operational_space").constraint_conditioning,
            f64::INFINITY
        );
        assert_eq!(by("clik_transpose").damping, 0.0);
    }
}

/// Joint accelerations the generated forward dynamics give under `τ`.
fn acceleration(q: &[f64; N], qd: &[f64; N], tau: &[f64; N]) -> DVector<f64> {
    DVector::from_column_slice(&P::forward_dynamics(q, qd, tau))
}

#[test]
fn the_default_damping_is_off_away_from_singularities_and_the_laws_exact() {
    let mut fx = Fixture::new();
    let mut rng = Rng::new(12);
    let (mut undamped, trials) = (0, 300);
    for _ in 0..trials {
        let q = random_q(&mut rng);
        let qd: [f64; N] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let t = random_target(&mut rng);
        let g = Gains::uniform(10.0, 5.0).null_space(1.0);
        let tau0: [f64; N] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let all = commands(&q, &qd, &t, &g, &tau0);
        let c = all[1].1.conditioning; // clik: the augmented Jacobian
        let p = all[2].1.conditioning; // task priority: the projected constraint row
        let clear = c.singular_value >= g.threshold
            && c.constraint_conditioning >= g.threshold
            && p.constraint_conditioning >= g.constraint_threshold;
        if !clear {
            continue;
        }
        undamped += 1;
        let s = fx.task(&q, &qd);
        let e = law::task_error(&s, &t);
        let jac = &s.jacobian;
        let qdv = DVector::from_column_slice(&qd);
        let rows = |a: &[f64; 6], b: f64| DVector::from_iterator(7, a.iter().copied().chain([b]));
        let kp = rows(&g.kp, g.kp_constraints[0]);
        let kd = rows(&g.kd, g.kd_constraints[0]);
        let vel = rows(&t.velocity, t.constraint_velocity[0]);
        let acc = rows(&t.acceleration, t.constraint_acceleration[0]);
        let first = &vel + e.component_mul(&kp);
        let second = &acc + (&vel - jac * &qdv).component_mul(&kd) + e.component_mul(&kp);
        for (name, cmd) in &all {
            assert_eq!(cmd.conditioning.damping, 0.0, "{name} damped at {q:?}");
            let v = DVector::from_column_slice(&cmd.value);
            // What each law makes exact: the task rows' velocity or acceleration.
            let (got, want, rows) = match *name {
                "clik_transpose" => continue,
                "clik" | "task_priority" => (jac * v, first.clone(), 7),
                "clik2" => (jac * v + &s.jdot_qd, second.clone(), 7),
                "decoupling" => (
                    jac * acceleration(&q, &qd, &cmd.value) + &s.jdot_qd,
                    second.clone(),
                    7,
                ),
                _ => (
                    jac * acceleration(&q, &qd, &cmd.value) + &s.jdot_qd,
                    second.clone(),
                    6,
                ),
            };
            for r in 0..rows {
                assert!(
                    near(got[r], want[r], 1e-7),
                    "{name} row {r}: {} vs {}",
                    got[r],
                    want[r]
                );
            }
        }
    }
    // The default thresholds leave most of the workspace undamped (88 % for
    // the 7 x 7 augmented task, 95 % for the 6 x 7 pose task alone, fewer
    // with the more damped constraint level of the prioritised laws).
    assert!(
        undamped * 10 >= trials * 6,
        "{undamped} of {trials} undamped"
    );
}

/// Task-space error norms `(position, orientation, constraint)` at `q`.
fn task_errors(q: &[f64; N], t: &Tgt) -> (f64, f64, f64) {
    let (p, r, c) = P::task(q);
    let ep = (Vector3::from(p) - Vector3::from(t.position)).norm();
    (
        ep,
        orientation_error(&r, &t.rotation),
        (c[0] - t.constraints[0]).abs(),
    )
}

#[test]
fn every_law_converges_with_the_default_gains() {
    let model = <P as Robot<N>>::model();
    let mut rng = Rng::new(8);
    for trial in 0..6 {
        let goal = random_q(&mut rng);
        let (p, r, c) = P::task(&goal);
        let t = Target::at(p, r, c);
        // Start near the goal's configuration so the target is reachable within the limits.
        let start: [f64; N] = std::array::from_fn(|i| goal[i] + rng.uniform(-0.3, 0.3));
        let dt = 0.001;
        for law in [
            "clik_transpose",
            "clik",
            "task_priority",
            "clik2",
            "decoupling",
            "operational_space",
            "computed_torque",
        ] {
            let mut sim = kinodyn::sim::Simulator::<N>::new(&model, start, dt);
            let first = Gains::uniform(10.0, 0.0);
            let second = Gains::uniform(100.0, 20.0).null_space(2.0);
            // The transpose law converges as K σ_min(J)²: give it longer.
            let steps = if law == "clik_transpose" {
                200_000
            } else {
                5000
            };
            for _ in 0..steps {
                let (q, qd) = (sim.q, sim.qd);
                match law {
                    "clik_transpose" => {
                        let g = Gains::uniform(300.0, 0.0);
                        sim.step_velocity(&P::clik_transpose(&q, &t, &g).value)
                    }
                    "clik" => sim.step_velocity(&P::clik(&q, &t, &first).value),
                    "task_priority" => sim.step_velocity(&P::task_priority(&q, &t, &first).value),
                    "clik2" => {
                        let a = P::clik2(&q, &qd, &t, &second).value;
                        let v: [f64; N] = std::array::from_fn(|i| qd[i] + dt * a[i]);
                        sim.step_velocity(&v);
                    }
                    "decoupling" => sim.step_torque(&P::decoupling(&q, &qd, &t, &second).value),
                    "operational_space" => {
                        let tau = P::operational_space(&q, &qd, &t, &second, &[0.0; N]).value;
                        sim.step_torque(&tau)
                    }
                    _ => {
                        let reference = JointTarget {
                            q: goal,
                            qd: [0.0; N],
                            qdd: [0.0; N],
                        };
                        let gains = JointGains {
                            kp: [100.0; N],
                            kd: [20.0; N],
                        };
                        sim.step_torque(&P::computed_torque(&q, &qd, &reference, &gains))
                    }
                }
            }
            let (ep, eo, ec) = task_errors(&sim.q, &t);
            // Operational space controls the end effector only.
            let ec = if law == "operational_space" { 0.0 } else { ec };
            assert!(
                ep < 1e-6 && eo < 1e-6 && ec < 1e-6,
                "trial {trial} {law}: errors {ep:e} m, {eo:e} rad, {ec:e}"
            );
        }
    }
}

#[test]
fn every_law_stays_bounded_at_and_near_singularities_with_the_default_gains() {
    // Panda stretched straight up (q = 0): joints 1, 3, 5, 7 aligned — singular.
    let mut fx = Fixture::new();
    let g = Gains::uniform(10.0, 5.0).null_space(1.0);
    let mut rng = Rng::new(10);
    for k in 0..60 {
        let eps = if k == 0 { 0.0 } else { 10f64.powi(-(k % 12)) };
        let q: [f64; N] = std::array::from_fn(|_| eps * rng.uniform(-1.0, 1.0));
        let qd: [f64; N] = std::array::from_fn(|_| rng.uniform(-0.5, 0.5));
        let mut t = random_target(&mut rng);
        t.position[0] += 0.5; // far away: large error
        for (name, cmd) in commands(&q, &qd, &t, &g, &[0.0; N]) {
            assert!(
                cmd.value.iter().all(|x| x.is_finite() && x.abs() < 1e5),
                "{name} at eps {eps}, q {q:?}: {:?} {:?}",
                cmd.value,
                cmd.conditioning
            );
            let c = cmd.conditioning;
            assert!(c.manipulability.is_finite() && c.singular_value.is_finite());
        }
        // The CLIK bound: ‖q̇‖ ≤ ‖S (ẋ_d + K e)‖ / σ₀, S the row scaling.
        let s = fx.task(&q, &[0.0; N]);
        let e = law::task_error(&s, &t);
        let scaled: f64 = (0..7)
            .map(|r| {
                let (v, k) = if r < 6 {
                    (t.velocity[r], g.kp[r])
                } else {
                    (t.constraint_velocity[0], g.kp_constraints[0])
                };
                ((v + k * e[r]) / P::TASK_SCALES[r]).powi(2)
            })
            .sum::<f64>()
            .sqrt();
        let qd = DVector::from_column_slice(&P::clik(&q, &t, &g).value);
        assert!(
            qd.norm() <= scaled / g.threshold * (1.0 + 1e-6),
            "eps {eps}: |q̇| = {} above the bound {}",
            qd.norm(),
            scaled / g.threshold
        );
    }
    // Why damping is on by default: undamped, the same command at q = 0 explodes.
    let t = Target::at(
        [0.6, 0.0, 0.5],
        [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]],
        [0.0],
    );
    let exact = P::clik(&[0.0; N], &t, &g.undamped()).value;
    assert!(
        exact.iter().any(|x| !x.is_finite() || x.abs() > 1e6),
        "undamped CLIK at the singularity: {exact:?}"
    );
    let damped = P::clik(&[0.0; N], &t, &g);
    assert!(
        damped.conditioning.damping > 0.0,
        "damping engages at the singularity"
    );
}

/// The damping rule does not depend on the robot: on every bundled 6- and
/// 7-joint arm (reach 0.9 to 2.2 m), `σ̂` brackets the scaled smallest singular value
/// (`σ̂ ≤ σ_min ≤ √6 σ̂`) and the default threshold leaves at least 90 % of
/// random configurations within the limits undamped.
#[test]
fn the_damping_rule_is_the_same_on_every_arm() {
    let arms = [
        ("panda.urdf", "panda_hand_tcp"),
        ("ur5.urdf", "tool0"),
        ("extra/kuka_iiwa.urdf", "lbr_iiwa_link_7"),
        ("extra/ur10.urdf", "tool0"),
        ("extra/xarm7.urdf", "link7"),
        ("extra/z1.urdf", "link06"),
        ("extra/kinova_j2s6s200.urdf", "j2s6s200_end_effector"),
    ];
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/");
    let mut rng = Rng::new(13);
    for (file, ee) in arms {
        let model = kinodyn::Model::from_urdf_file(format!("{root}{file}")).unwrap();
        let frame = model.frame_index(ee).unwrap();
        let mut reference = Reference::new(&model);
        let n = model.dof();
        let trials = 400;
        let mut clear = 0;
        for _ in 0..trials {
            let q: Vec<f64> = model
                .joints
                .iter()
                .filter(|j| !j.is_mimic())
                .map(|j| match j.limits {
                    Some(l) => rng.uniform(l.lower, l.upper),
                    None => rng.uniform(-3.0, 3.0),
                })
                .collect();
            assert_eq!(q.len(), n);
            let j = reference.compute_jacobian(&q, frame).clone();
            let s = TaskState {
                position: Vector3::zeros(),
                rotation: Matrix3::identity(),
                constraints: Vec::new(),
                jacobian: kinodyn::nalgebra::DMatrix::from_fn(6, n, |r, c| j[(r, c)]),
                jdot_qd: DVector::zeros(6),
                task_rows: 6,
                scales: law::end_effector_scales(&model, frame, 6),
            };
            let t = Target::<0>::at(
                [0.0; 3],
                [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
                [],
            );
            let (_, c) = law::clik(&s, &t, &Gains::uniform(1.0, 0.0));
            let mut scaled = s.jacobian.clone();
            for (mut row, scale) in scaled.row_iter_mut().zip(&s.scales) {
                row /= *scale;
            }
            let sigma = scaled.singular_values().min();
            let est = c.singular_value;
            assert!(
                est <= sigma * (1.0 + 1e-6) + 1e-6 && sigma <= 6f64.sqrt() * est * (1.0 + 1e-6),
                "{file}: σ̂ {est} vs σ_min {sigma}"
            );
            if c.damping == 0.0 {
                clear += 1;
            }
        }
        assert!(
            clear * 10 >= trials * 9,
            "{file}: {clear} of {trials} undamped"
        );
    }
}

/// `TASK_SCALES`: the reach for the position rows, 1 for the rotation rows,
/// and the RMS gradient norm of the constraint over the documented fixed
/// configurations (`lo + (hi − lo) · frac((k + ½) √pᵢ)`, k < 32).
#[test]
fn task_scales_are_the_documented_constants() {
    let model = <P as Robot<N>>::model();
    let frame = model.frame_index(P::END_EFFECTOR).unwrap();
    let ee = law::end_effector_scales(&model, frame, 6);
    for r in 0..6 {
        assert!(
            near(P::TASK_SCALES[r], ee[r], 1e-14),
            "row {r}: {:?} vs {ee:?}",
            P::TASK_SCALES
        );
    }
    assert!(ee[0] > 1.0 && ee[0] < 2.0, "the Panda reaches {} m", ee[0]);
    let primes = [2.0_f64, 3.0, 5.0, 7.0, 11.0, 13.0, 17.0];
    let mut sum = 0.0;
    for k in 0..32 {
        let q: [f64; N] = std::array::from_fn(|i| {
            let x = (k as f64 + 0.5) * primes[i].sqrt();
            P::LOWER_LIMITS[i] + (P::UPPER_LIMITS[i] - P::LOWER_LIMITS[i]) * x.fract()
        });
        sum += P::task_jacobian(&q)[6].iter().map(|x| x * x).sum::<f64>();
    }
    let rms = (sum / 32.0).sqrt();
    assert!(
        near(P::TASK_SCALES[6], rms, 1e-12),
        "{} vs {rms}",
        P::TASK_SCALES[6]
    );
}

/// The `f32` laws (`scalar = f32`, the control types in `f32`) against the
/// `f64` laws on random states within the limits: joint velocities of CLIK
/// and task priority relative to `max(1, |q̇|)`, torques relative to
/// `max(1, |τ|)`, at configurations where the `f64` law is undamped.
#[test]
fn f32_laws_track_the_f64_laws() {
    use generated_example::panda_control_f32::PandaControlF32 as S;
    let arr = |x: &[f64; N]| -> [f32; N] { x.map(|v| v as f32) };
    let mut rng = Rng::new(14);
    let (mut worst_v, mut worst_t, mut worst_a) = (0.0_f64, 0.0_f64, 0.0_f64);
    for _ in 0..300 {
        let q = random_q(&mut rng);
        let qd: [f64; N] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let t = random_target(&mut rng);
        let g = Gains::uniform(10.0, 5.0);
        let t32 = Target::<1, f32> {
            position: t.position.map(|x| x as f32),
            rotation: t.rotation.map(|r| r.map(|x| x as f32)),
            constraints: [t.constraints[0] as f32],
            velocity: t.velocity.map(|x| x as f32),
            constraint_velocity: [t.constraint_velocity[0] as f32],
            acceleration: t.acceleration.map(|x| x as f32),
            constraint_acceleration: [t.constraint_acceleration[0] as f32],
        };
        let g32 = Gains::<1, f32>::uniform(10.0, 5.0);
        let (q32, qd32) = (arr(&q), arr(&qd));
        for (want, got) in [
            (P::clik(&q, &t, &g), S::clik(&q32, &t32, &g32)),
            (
                P::task_priority(&q, &t, &g),
                S::task_priority(&q32, &t32, &g32),
            ),
        ] {
            if want.conditioning.damping > 0.0 {
                continue;
            }
            let scale = want.value.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
            for i in 0..N {
                worst_v = worst_v.max((f64::from(got.value[i]) - want.value[i]).abs() / scale);
            }
        }
        let (jt, jg) = random_joint_reference(&mut rng);
        let jt32 = JointTarget {
            q: arr(&jt.q),
            qd: arr(&jt.qd),
            qdd: arr(&jt.qdd),
        };
        let jg32 = JointGains {
            kp: [100.0_f32; N],
            kd: [20.0_f32; N],
        };
        let want = P::computed_torque(&q, &qd, &jt, &jg);
        let got = S::computed_torque(&q32, &qd32, &jt32, &jg32);
        let scale = want.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
        for i in 0..N {
            worst_t = worst_t.max((f64::from(got[i]) - want[i]).abs() / scale);
        }
        let estimate = Adaptation {
            parameters: P::BASE_PARAMETERS,
            gain: [0.5; P::BASE_PARAMETER_COUNT],
        };
        let estimate32 = Adaptation {
            parameters: S::BASE_PARAMETERS.map(|x| x as f32),
            gain: [0.5_f32; S::BASE_PARAMETER_COUNT],
        };
        let (want, want_rate) = P::slotine_li(&q, &qd, &jt, &jg, &estimate);
        let (got, got_rate) = S::slotine_li(&q32, &qd32, &jt32, &jg32, &estimate32);
        let scale = want.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
        for i in 0..N {
            worst_a = worst_a.max((f64::from(got[i]) - want[i]).abs() / scale);
        }
        let scale = want_rate.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
        for (g, w) in got_rate.iter().zip(&want_rate) {
            worst_a = worst_a.max((f64::from(*g) - w).abs() / scale);
        }
    }
    eprintln!(
        "f32 against f64: computed torque {worst_t:.1e}, slotine_li {worst_a:.1e}, CLIK / task priority {worst_v:.1e}"
    );
    assert!(worst_t < 1e-5, "computed torque: {worst_t:e}");
    assert!(worst_a < 1e-5, "slotine_li: {worst_a:e}");
    assert!(worst_v < 1e-3, "CLIK / task priority: {worst_v:e}");
}

/// Slotine–Li on a plant whose masses are 30 % above the URDF's: with the
/// URDF's base parameters and no adaptation the tracking error stays, with
/// adaptation it falls to a fifth or less of it.
#[test]
fn slotine_li_adapts_to_a_heavier_plant() {
    use kinodyn::sim::{Simulator, scaled_masses};
    let model = <P as Robot<N>>::model();
    let heavy = scaled_masses(&model, 1.3);
    let dt = 1e-3;
    let home: [f64; N] = std::array::from_fn(|i| 0.5 * (P::LOWER_LIMITS[i] + P::UPPER_LIMITS[i]));
    let reference_at = |t: f64| -> JointTarget<N> {
        let w = 1.5;
        JointTarget {
            q: std::array::from_fn(|i| home[i] + 0.3 * (w * t + i as f64).sin()),
            qd: std::array::from_fn(|i| 0.3 * w * (w * t + i as f64).cos()),
            qdd: std::array::from_fn(|i| -0.3 * w * w * (w * t + i as f64).sin()),
        }
    };
    let gains = JointGains {
        kp: [5.0; N],
        kd: [10.0; N],
    };
    let run = |gain: f64| -> (f64, f64) {
        let r0 = reference_at(0.0);
        let mut plant = Simulator::<N>::new(&heavy, r0.q, dt);
        plant.qd = r0.qd;
        let mut estimate = Adaptation {
            parameters: P::BASE_PARAMETERS,
            gain: [gain; 43],
        };
        let (mut early, mut late) = (0.0f64, 0.0f64);
        let steps = 12_000;
        for k in 0..steps {
            let t = k as f64 * dt;
            let r = reference_at(t);
            let e = (0..N)
                .map(|i| (r.q[i] - plant.q[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            if k < 2000 {
                early = early.max(e);
            } else if k >= steps - 2000 {
                late = late.max(e);
            }
            let (tau, rate) = P::slotine_li(&plant.q, &plant.qd, &r, &gains, &estimate);
            for (p, r) in estimate.parameters.iter_mut().zip(rate) {
                *p += dt * r;
            }
            plant.step_torque(&tau);
        }
        (early, late)
    };
    let (fixed_early, fixed_late) = run(0.0);
    let (adaptive_early, adaptive_late) = run(2.0);
    eprintln!(
        "fixed model: max error {fixed_early:.2e} (first 2 s) → {fixed_late:.2e} (last 2 s); adaptive: {adaptive_early:.2e} → {adaptive_late:.2e}"
    );
    assert!(
        fixed_late > 1e-3,
        "the wrong model leaves an error: {fixed_late:e}"
    );
    assert!(
        adaptive_late < 0.2 * fixed_late,
        "{adaptive_late:e} vs {fixed_late:e}"
    );
    assert!(adaptive_late < adaptive_early);
}
