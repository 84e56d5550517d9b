//! The generated laws of `PandaMobile` (the Panda on a planar base, pose
//! task, constraints `heading = q[2]`, `intrusion` (the pillar's band) and
//! `joint_limits()`) against the reference laws on the reference's task
//! (Jacobian 9 x 10, base columns first), on random configurations and
//! targets; the constraint rows against central differences; the pillar's
//! row and scenario (f)'s outcome.

use generated_example::panda_mobile::PandaMobile as P;
use generated_example::{mobile_reference_task, pillar};
use kinodyn::configuration::{BaseKind, integrate};
use kinodyn::control::reference as law;
use kinodyn::control::{Gains, Target};
use kinodyn::{Reference, Rng, Robot};

const N: usize = 10;

/// Puts the base's origin at a random point within `(0.1, 1) · INFLUENCE`
/// of the pillar's axis (inside the band or the pillar), where the pillar's
/// row is not zero.
fn near_the_pillar(rng: &mut Rng, q: &mut [f64; N]) {
    let r = pillar::INFLUENCE * rng.uniform(0.1, 1.0);
    let a = rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
    q[0] = pillar::AXIS[0] + r * a.cos();
    q[1] = pillar::AXIS[1] + r * a.sin();
}

#[test]
fn generated_laws_on_a_planar_base_equal_the_reference_laws() {
    let model = <P as Robot<N>>::model();
    let ee = model.frame_index(P::END_EFFECTOR).unwrap();
    let mut reference = Reference::new(&model);
    let mut rng = Rng::new(11);
    let mut worst = 0.0f64;
    for sample in 0..200 {
        let mut q = [0.0; N];
        for (i, x) in q.iter_mut().enumerate() {
            *x = if i < 3 {
                rng.uniform(-2.0, 2.0)
            } else {
                let (lo, hi) = (P::LOWER_LIMITS[i - 3], P::UPPER_LIMITS[i - 3]);
                rng.uniform(lo, hi)
            };
        }
        if sample % 2 == 0 {
            near_the_pillar(&mut rng, &mut q);
        }
        let p = [
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(0.2, 1.0),
        ];
        let (_, r, _) = P::task(&q);
        let mut target = Target::at(p, r, [rng.uniform(-1.0, 1.0), 0.0, 0.0]);
        for v in target.velocity.iter_mut() {
            *v = rng.uniform(-0.5, 0.5);
        }
        let mut gains = Gains::uniform(rng.uniform(1.0, 50.0), 0.0);
        gains.kp_constraints = std::array::from_fn(|_| rng.uniform(0.5, 5.0));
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
    for sample in 0..100 {
        let mut q = [0.0; N];
        let mut v = [0.0; N];
        for i in 0..N {
            q[i] = rng.uniform(-1.5, 1.5);
            v[i] = rng.uniform(-1.0, 1.0);
        }
        if sample % 2 == 0 {
            near_the_pillar(&mut rng, &mut q);
        }
        let dt = 1e-6;
        let plus = P::task(&integrate::<N, N>(BaseKind::Planar, &q, &v, dt)).2;
        let minus = P::task(&integrate::<N, N>(BaseKind::Planar, &q, &v, -dt)).2;
        let j = P::task_jacobian(&q);
        for c in 0..3 {
            let rate = (plus[c] - minus[c]) / (2.0 * dt);
            let jv: f64 = (0..N).map(|k| j[6 + c][k] * v[k]).sum();
            assert!(
                (rate - jv).abs() < 1e-7 * rate.abs().max(1.0),
                "row {c}: {rate} vs {jv}"
            );
        }
    }
}

/// The pillar's row: `max(0, (INFLUENCE − d)/MARGIN)²` of the distance `d`
/// of the base's origin from the pillar's axis (its `max` smoothed by
/// `ε² = SMOOTHING`), 0 to rounding with a row 0 to rounding outside the
/// band, and not zero inside; its `TASK_SCALES`
/// entry the generator's fallback 1 (the scale configurations have the base
/// at the origin, outside the band), not a scale of rounding errors.
#[test]
fn the_pillar_row_is_the_band_intrusion_and_zero_outside() {
    assert_eq!(
        P::TASK_SCALES[7],
        1.0,
        "the pillar's row scale: the damping of its level depends on it"
    );
    let mut rng = Rng::new(23);
    let (mut inside, mut outside) = (0, 0);
    let (mut tail, mut tail_row) = (0.0f64, 0.0f64);
    for sample in 0..400 {
        let mut q: [f64; N] = std::array::from_fn(|_| rng.uniform(-1.5, 1.5));
        if sample % 2 == 0 {
            near_the_pillar(&mut rng, &mut q);
        }
        let d = (q[0] - pillar::AXIS[0]).hypot(q[1] - pillar::AXIS[1]);
        let c = P::task(&q).2[1];
        let row = P::task_jacobian(&q)[7];
        let u = pillar::INFLUENCE - d;
        if u <= -1e-3 {
            // A millimetre and more outside the band, where `ε²/(2|u|)` is
            // below 1e-15.
            outside += 1;
            tail = tail.max(c.abs());
            tail_row = tail_row.max(row.iter().fold(0.0, |m, x| m.max(x.abs())));
        } else if u > 0.0 {
            inside += 1;
            let smooth = (u + (u * u + pillar::SMOOTHING).sqrt()) / 2.0;
            let want = (smooth / pillar::MARGIN).powi(2);
            assert!((c - want).abs() < 1e-12 * want, "d = {d}: {c} vs {want}");
            assert!(row[..2].iter().any(|&x| x != 0.0));
            // Only the base's translation moves the base's origin.
            assert!(row[2..].iter().all(|&x| x == 0.0), "{row:?}");
        }
    }
    println!("outside: |c| <= {tail:e}, |row| <= {tail_row:e}");
    // Rounding, and ε's share (`ε²/(4u²)` in the slope): below 1e-20.
    assert!(tail < 1e-24 && tail_row < 1e-20, "{tail:e}, {tail_row:e}");
    assert!(
        inside > 150 && outside > 150,
        "{inside} inside, {outside} outside"
    );
}

/// Scenario (f)'s outcome on the generated law (`src/mobile.rs`, the same
/// targets and gains): the base enters the pillar's band (the row acts) but
/// its disc keeps at least 0.9 of the margin from the pillar (without the
/// row it overlaps the pillar by 0.20 m: the demo's baseline), the hand
/// stays on its path within 2e-5 m, the joints within their limits, the
/// heading reaches its target.
#[test]
fn scenario_f_keeps_the_base_clear_of_the_pillar_with_the_hand_exact() {
    let (dt, duration, heading) = (1e-3, 8.0, 0.3);
    let mut q = [0.0; N];
    q[3..].copy_from_slice(&[0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]);
    let (p0, r0, _) = P::task(&q);
    let mut gains = Gains::uniform(50.0, 0.0);
    gains.kp_constraints = [5.0, 2.0, 1.0];
    let (mut closest, mut deepest, mut worst) = (f64::INFINITY, 0.0f64, 0.0f64);
    let steps = (duration / dt) as usize;
    for k in 0..=steps {
        let t = k as f64 * dt;
        let w = std::f64::consts::PI / duration;
        let s = 0.5 * (1.0 - (w * t).cos());
        let ds = 0.5 * w * (w * t).sin();
        let pd = [p0[0] + 1.2 * s, p0[1] + 0.4 * s, p0[2]];
        let (p, _, c) = P::task(&q);
        worst = worst.max((0..3).map(|i| (p[i] - pd[i]).powi(2)).sum::<f64>().sqrt());
        deepest = deepest.max(c[1]);
        closest = closest.min((q[0] - pillar::AXIS[0]).hypot(q[1] - pillar::AXIS[1]));
        assert!(
            (0..7).all(|i| q[3 + i] >= P::LOWER_LIMITS[i] && q[3 + i] <= P::UPPER_LIMITS[i]),
            "t = {t}: {q:?}"
        );
        if k == steps {
            assert!((c[0] - heading).abs() < 1e-9, "heading {}", c[0]);
            break;
        }
        let mut target = Target::at(pd, r0, [heading, 0.0, 0.0]);
        target.velocity[..2].copy_from_slice(&[1.2 * ds, 0.4 * ds]);
        let cmd = P::task_priority(&q, &target, &gains);
        q = integrate::<N, N>(BaseKind::Planar, &q, &cmd.value, dt);
    }
    let clearance = closest - pillar::RADIUS - pillar::FOOTPRINT;
    println!(
        "min clearance {clearance:e} m, deepest intrusion {deepest:e}, hand error {worst:e} m"
    );
    assert!(deepest > 0.0, "the base never reached the band");
    assert!(clearance > 0.9 * pillar::MARGIN, "clearance {clearance} m");
    assert!(worst < 2e-5, "hand error {worst} m");
}
