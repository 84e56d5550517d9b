//! The generated laws of `PandaMobile` (the Panda on a planar base, pose
//! task, constraints `heading = q[2]` and `joint_limits()`) against the
//! reference laws on the reference's task (Jacobian 8 x 10, base columns
//! first), on random configurations and targets.

use generated_example::mobile_reference_task;
use generated_example::panda_mobile::PandaMobile as P;
use kinodyn::configuration::{BaseKind, integrate};
use kinodyn::control::reference as law;
use kinodyn::control::{Gains, Target};
use kinodyn::{Reference, Rng, Robot};

const N: usize = 10;

#[test]
fn generated_laws_on_a_planar_base_equal_the_reference_laws() {
    let model = <P as Robot<N>>::model();
    let ee = model.frame_index(P::END_EFFECTOR).unwrap();
    let mut reference = Reference::new(&model);
    let mut rng = Rng::new(11);
    let mut worst = 0.0f64;
    for _ in 0..200 {
        let mut q = [0.0; N];
        for (i, x) in q.iter_mut().enumerate() {
            *x = if i < 3 {
                rng.uniform(-2.0, 2.0)
            } else {
                let (lo, hi) = (P::LOWER_LIMITS[i - 3], P::UPPER_LIMITS[i - 3]);
                rng.uniform(lo, hi)
            };
        }
        let p = [
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(0.2, 1.0),
        ];
        let (_, r, _) = P::task(&q);
        let mut target = Target::at(p, r, [rng.uniform(-1.0, 1.0), 0.0]);
        for v in target.velocity.iter_mut() {
            *v = rng.uniform(-0.5, 0.5);
        }
        let mut gains = Gains::uniform(rng.uniform(1.0, 50.0), 0.0);
        gains.kp_constraints = [rng.uniform(0.5, 5.0), rng.uniform(0.5, 5.0)];
        let s = mobile_reference_task(&mut reference, ee, &q);
        for (name, got, want) in [
            (
                "clik",
                P::clik(&q, &target, &gains).value,
                law::clik(&s, &target, &gains).0,
            ),
            (
                "task_priority",
                P::task_priority(&q, &target, &gains).value,
                law::task_priority(&s, &target, &gains).0,
            ),
        ] {
            for j in 0..N {
                let e = (got[j] - want[j]).abs() / want[j].abs().max(1.0);
                assert!(
                    e < 1e-8,
                    "{name}: entry {j}: {} vs {} ({e:e})",
                    got[j],
                    want[j]
                );
                worst = worst.max(e);
            }
        }
    }
    println!("worst {worst:e}");
}

/// The constraint rows `J_c v` against the rate of the constraint values
/// along the motion `q(t) = integrate(q, v t)`, central differences.
#[test]
fn constraint_rows_are_the_rates_of_the_constraints() {
    let mut rng = Rng::new(5);
    for _ in 0..50 {
        let mut q = [0.0; N];
        let mut v = [0.0; N];
        for i in 0..N {
            q[i] = rng.uniform(-1.5, 1.5);
            v[i] = rng.uniform(-1.0, 1.0);
        }
        let dt = 1e-6;
        let plus = P::task(&integrate::<N, N>(BaseKind::Planar, &q, &v, dt)).2;
        let minus = P::task(&integrate::<N, N>(BaseKind::Planar, &q, &v, -dt)).2;
        let j = P::task_jacobian(&q);
        for c in 0..2 {
            let rate = (plus[c] - minus[c]) / (2.0 * dt);
            let jv: f64 = (0..N).map(|k| j[6 + c][k] * v[k]).sum();
            assert!(
                (rate - jv).abs() < 1e-7 * rate.abs().max(1.0),
                "row {c}: {rate} vs {jv}"
            );
        }
    }
}
