//! The generated control laws of `PandaControl` (pose task + one constraint
//! function, every law) against the same laws evaluated numerically on the
//! reference's quantities, plus the properties the laws promise.

use generated_example::panda_control::PandaControl as P;
use kinodyn::control::reference::{self as law, DynamicsState, TaskState};
use kinodyn::control::{Gains, JointGains, JointTarget, Target};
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

fn gains(rng: &mut Rng) -> Gains<1> {
    Gains {
        kp: std::array::from_fn(|_| rng.uniform(1.0, 20.0)),
        kd: std::array::from_fn(|_| rng.uniform(1.0, 10.0)),
        kp_constraints: [rng.uniform(1.0, 20.0)],
        kd_constraints: [rng.uniform(1.0, 10.0)],
        null_space: rng.uniform(0.0, 2.0),
        damping: 0.05,
        threshold: rng.uniform(0.0, 0.05),
        constraint_damping: 0.05,
        constraint_threshold: rng.uniform(0.0, 0.1),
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

        let want = law::clik_transpose(&s, &t, &g);
        assert_close(
            "clik_transpose",
            &P::clik_transpose(&q, &t, &g).value,
            want.as_slice(),
            1e-9,
        );

        let (want, c) = law::clik(&s, &t, &g);
        let got = P::clik(&q, &t, &g);
        assert_close("clik", &got.value, want.as_slice(), 1e-9);
        assert_close(
            "clik.manipulability",
            &[got.conditioning.manipulability],
            &[c.manipulability],
            1e-9,
        );
        assert_close(
            "clik.damping",
            &[got.conditioning.damping],
            &[c.damping],
            1e-9,
        );

        let (want, c) = law::task_priority(&s, &t, &g);
        let got = P::task_priority(&q, &t, &g);
        assert_close("task_priority", &got.value, want.as_slice(), 1e-8);
        assert_close(
            "task_priority.constraint_conditioning",
            &[got.conditioning.constraint_conditioning],
            &[c.constraint_conditioning],
            1e-8,
        );

        let (want, _) = law::clik2(&s, &qdv, &t, &g);
        assert_close(
            "clik2",
            &P::clik2(&q, &qd, &t, &g).value,
            want.as_slice(),
            1e-8,
        );

        let jt = JointTarget {
            q: random_q(&mut rng),
            qd: std::array::from_fn(|_| rng.uniform(-1.0, 1.0)),
            qdd: std::array::from_fn(|_| rng.uniform(-1.0, 1.0)),
        };
        let jg = JointGains {
            kp: [100.0; N],
            kd: [20.0; N],
        };
        let want = law::computed_torque(&q, &qd, &jt, &jg, |u| {
            fx.reference.inverse_dynamics(&q, &qd, u)
        });
        assert_close(
            "computed_torque",
            &P::computed_torque(&q, &qd, &jt, &jg),
            want.as_slice(),
            1e-9,
        );

        let (y, _) = law::decoupling_acceleration(&s, &qdv, &t, &g);
        let want = fx.reference.inverse_dynamics(&q, &qd, y.as_slice());
        assert_close(
            "decoupling",
            &P::decoupling(&q, &qd, &t, &g).value,
            want.as_slice(),
            1e-7,
        );

        let tau0: [f64; N] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let (want, _) =
            law::operational_space(&s, &d, &qdv, &t, &g, &DVector::from_column_slice(&tau0));
        assert_close(
            "operational_space",
            &P::operational_space(&q, &qd, &t, &g, &tau0).value,
            want.as_slice(),
            1e-7,
        );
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
fn clik_and_task_priority_converge_from_random_starts() {
    let mut rng = Rng::new(8);
    for trial in 0..20 {
        let goal = random_q(&mut rng);
        let (p, r, c) = P::task(&goal);
        let t = Target::at(p, r, c);
        let g = Gains::uniform(10.0, 0.0);
        for law in ["clik", "task_priority"] {
            // Start near the goal's configuration so the target is reachable without limits.
            let mut q: [f64; N] = std::array::from_fn(|i| goal[i] + rng.uniform(-0.3, 0.3));
            for _ in 0..3000 {
                let cmd = if law == "clik" {
                    P::clik(&q, &t, &g)
                } else {
                    P::task_priority(&q, &t, &g)
                };
                for i in 0..N {
                    q[i] += 0.002 * cmd.value[i];
                }
            }
            let (pq, rq, cq) = P::task(&q);
            let ep = (Vector3::from(pq) - Vector3::from(p)).norm();
            assert!(ep < 1e-6, "trial {trial} {law}: position error {ep}");
            assert!(
                orientation_error(&rq, &r) < 1e-6,
                "trial {trial} {law}: orientation"
            );
            assert!(
                (cq[0] - c[0]).abs() < 1e-6,
                "trial {trial} {law}: constraint {} vs {}",
                cq[0],
                c[0]
            );
        }
    }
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
        let g = Gains::uniform(5.0, 0.0).damped_constraints(0.05, 0.05);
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

#[test]
fn damped_laws_stay_bounded_at_and_near_singularities() {
    // Panda stretched straight up (q = 0): joints 1, 3, 5, 7 aligned — singular.
    let g = Gains::uniform(10.0, 5.0).damped(0.1, 0.05).null_space(1.0);
    let mut rng = Rng::new(10);
    for k in 0..50 {
        let eps = if k == 0 { 0.0 } else { 10f64.powi(-(k % 12)) };
        let q: [f64; N] = std::array::from_fn(|_| eps * rng.uniform(-1.0, 1.0));
        let qd: [f64; N] = std::array::from_fn(|_| rng.uniform(-0.5, 0.5));
        let mut t = random_target(&mut rng);
        t.position[0] += 0.5; // far away: large error
        for (name, v) in [
            ("clik", P::clik(&q, &t, &g)),
            ("task_priority", P::task_priority(&q, &t, &g)),
            ("clik2", P::clik2(&q, &qd, &t, &g)),
            ("decoupling", P::decoupling(&q, &qd, &t, &g)),
        ] {
            assert!(
                v.value.iter().all(|x| x.is_finite() && x.abs() < 1e5),
                "{name} at eps {eps}: {:?}",
                v.value
            );
            assert!(v.conditioning.manipulability.is_finite());
        }
        let at_zero = P::clik(&q, &t, &g);
        if k == 0 {
            assert!(
                at_zero.conditioning.damping > 0.0,
                "damping engages at the singularity"
            );
        }
    }
}
