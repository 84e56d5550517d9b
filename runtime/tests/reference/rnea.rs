//! Inverse dynamics, gravity and nonlinear effects.

use kinodyn::Reference;
use kinodyn::model::{Inertia, JointKind, Pose};
use kinodyn::nalgebra::{DMatrix, DVector, Vector3};

use crate::common::*;

#[test]
fn gravity_is_the_gradient_of_the_potential_energy() {
    for (seed, model) in models(10) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let n = model.dof();
        let (q, _, _) = state(&mut rng, n);
        let g = Vector3::from(model.gravity);
        // V(q) = −Σ m g·c, c the world position of each body's centre of mass.
        let potential = |r: &mut Reference, q: &[f64]| -> f64 {
            let poses = r.compute_forward_kinematics(q).to_vec();
            model
                .joints
                .iter()
                .zip(poses)
                .map(|(j, x)| -j.body.mass * g.dot(&x.transform_point(&Vector3::from(j.body.com))))
                .sum()
        };
        let h = 1e-6;
        let fd = DVector::from_fn(n, |k, _| {
            (potential(&mut r, &step(&q, &unit(n, k), h))
                - potential(&mut r, &step(&q, &unit(n, k), -h)))
                / (2.0 * h)
        });
        assert_close(
            &col(&r.gravity(&q)),
            &col(&fd),
            1e-7,
            &format!("seed {seed}: g"),
        );
    }
}

#[test]
fn nonlinear_effects_are_rnea_at_zero_acceleration_and_c_qd_plus_g() {
    for (seed, model) in models(11) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let n = model.dof();
        let (q, qd, _) = state(&mut rng, n);
        let nle = r.nonlinear_effects(&q, &qd);
        let rnea = r.inverse_dynamics(&q, &qd, &vec![0.0; n]);
        let c_qd_g = r.coriolis(&q, &qd) * DVector::from_column_slice(&qd) + r.gravity(&q);
        assert_close(
            &col(&nle),
            &col(&rnea),
            1e-12,
            &format!("seed {seed}: nle vs rnea"),
        );
        assert_close(
            &col(&nle),
            &col(&c_qd_g),
            1e-10,
            &format!("seed {seed}: nle vs C qd + g"),
        );
        assert_close(
            &col(&r.gravity(&q)),
            &col(&r.inverse_dynamics(&q, &vec![0.0; n], &vec![0.0; n])),
            1e-12,
            "g",
        );
    }
}

#[test]
fn set_gravity_scales_and_removes_gravity_torques() {
    for (seed, model) in models(12).take(10) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let (q, _, _) = state(&mut rng, model.dof());
        let g = r.gravity(&q);
        r.set_gravity([0.0, 0.0, -2.0 * 9.81]);
        assert_eq!(r.model().gravity, [0.0, 0.0, -2.0 * 9.81]);
        assert_close(
            &col(&r.gravity(&q)),
            &col(&(g * 2.0)),
            1e-12,
            "doubled gravity",
        );
        r.set_gravity([0.0; 3]);
        assert_eq!(r.gravity(&q).amax(), 0.0);
    }
}

/// A one-joint model from a random one, reshaped.
fn one_joint(kind: JointKind, axis: [f64; 3], body: Inertia) -> kinodyn::Model {
    let mut rng = kinodyn::Rng::new(99);
    let mut model = random_model(
        &mut rng,
        Shape {
            joints: 2,
            mimics: 0,
        },
    );
    model.joints.truncate(1);
    model.dofs.truncate(1);
    model.frames.truncate(2);
    let joint = &mut model.joints[0];
    joint.kind = kind;
    joint.axis = axis;
    joint.placement = Pose::IDENTITY;
    joint.body = body;
    model
}

#[test]
fn pendulum_and_slider_by_hand() {
    // Pendulum about x, mass m at distance l below the axis, inertia Ixx at the com:
    // τ = (Ixx + m l²) q̈ + m g l sin q.
    let (m, l, ixx) = (1.7, 0.6, 0.05);
    let pendulum = one_joint(
        JointKind::Continuous,
        [1.0, 0.0, 0.0],
        Inertia {
            mass: m,
            com: [0.0, 0.0, -l],
            inertia: [[ixx, 0.0, 0.0], [0.0, 0.3, 0.0], [0.0, 0.0, 0.3]],
        },
    );
    let mut r = Reference::new(&pendulum);
    let (q, qd, qdd) = (0.8, -1.3, 2.1);
    let tau = r.inverse_dynamics(&[q], &[qd], &[qdd])[0];
    let expected = (ixx + m * l * l) * qdd + m * 9.81 * l * q.sin();
    assert!((tau - expected).abs() < 1e-12, "{tau} vs {expected}");
    assert!((r.forward_dynamics(&[q], &[qd], &[tau])[0] - qdd).abs() < 1e-12);
    assert_eq!(r.coriolis(&[q], &[qd])[(0, 0)], 0.0);

    // Vertical slider with mass m: τ = m (q̈ + 9.81), no matter the com.
    let slider = one_joint(
        JointKind::Prismatic,
        [0.0, 0.0, 1.0],
        Inertia {
            mass: m,
            com: [0.3, -0.2, 0.1],
            inertia: [[0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]],
        },
    );
    let mut r = Reference::new(&slider);
    let tau = r.inverse_dynamics(&[q], &[qd], &[qdd])[0];
    assert!((tau - m * (qdd + 9.81)).abs() < 1e-12);
    assert!((r.mass_matrix(&[q])[(0, 0)] - m).abs() < 1e-15);
    assert_eq!(
        r.jacobian(&[q], 1).column(0).as_slice(),
        &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
    );
}

#[test]
#[should_panic(expected = "q has 1 entries, the model has 2 DoFs")]
fn wrong_length_panics_with_a_message() {
    let mut rng = kinodyn::Rng::new(5);
    let model = random_model(
        &mut rng,
        Shape {
            joints: 2,
            mimics: 0,
        },
    );
    Reference::new(&model).inverse_dynamics(&[0.0], &[0.0, 0.0], &[0.0, 0.0]);
}

#[test]
fn massless_and_degenerate_models_do_not_panic() {
    let mut rng = kinodyn::Rng::new(6);
    let mut model = random_model(
        &mut rng,
        Shape {
            joints: 3,
            mimics: 0,
        },
    );
    for joint in &mut model.joints {
        joint.body = Inertia::ZERO;
    }
    let mut r = Reference::new(&model);
    let z = [0.1, 0.2, 0.3];
    assert_eq!(r.mass_matrix(&z), DMatrix::zeros(3, 3));
    assert_eq!(r.inverse_dynamics(&z, &z, &z).amax(), 0.0);
    let qdd = r.forward_dynamics(&z, &z, &z);
    assert!(
        qdd.iter().any(|x| !x.is_finite()),
        "singular H must not give a finite q̈"
    );
}
