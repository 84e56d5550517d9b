//! The mass matrix.

use kinodyn::Reference;
use kinodyn::nalgebra::DVector;

use crate::common::*;

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    for (seed, model) in models(20) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let (q, _, _) = state(&mut rng, model.dof());
        let h = r.mass_matrix(&q);
        assert!(
            (&h - h.transpose()).amax() <= 1e-14 * h.amax(),
            "seed {seed}: asymmetric"
        );
        let eigen = h.clone().symmetric_eigenvalues();
        assert!(eigen.min() > 0.0, "seed {seed}: eigenvalues {eigen}");
    }
}

#[test]
fn mass_matrix_columns_are_rnea_of_unit_accelerations() {
    for (seed, model) in models(21) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let n = model.dof();
        let (q, _, _) = state(&mut rng, n);
        let h = r.mass_matrix(&q);
        r.set_gravity([0.0; 3]);
        for k in 0..n {
            let column = r.inverse_dynamics(&q, &vec![0.0; n], &unit(n, k));
            assert_close(
                &col(&h.column(k).into_owned()),
                &col(&column),
                1e-12,
                &format!("seed {seed}: H col {k}"),
            );
        }
    }
}

#[test]
fn rnea_equals_h_qdd_plus_c_qd_plus_g() {
    for (seed, model) in models(22) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        for _ in 0..3 {
            let (q, qd, qdd) = state(&mut rng, model.dof());
            let tau = r.inverse_dynamics(&q, &qd, &qdd);
            let (qd_v, qdd_v) = (
                DVector::from_column_slice(&qd),
                DVector::from_column_slice(&qdd),
            );
            let sum = r.mass_matrix(&q) * qdd_v + r.coriolis(&q, &qd) * qd_v + r.gravity(&q);
            assert_close(
                &col(&tau),
                &col(&sum),
                1e-10,
                &format!("seed {seed}: τ = H q̈ + C q̇ + g"),
            );
        }
    }
}

#[test]
fn kinetic_energy_is_half_qd_h_qd() {
    // T = ½ Σ (m |ċ|² + ωᵀ I_c ω) with the com velocity from finite differences
    // of the body poses: independent of the spatial algebra.
    for (seed, model) in models(23) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let n = model.dof();
        let (q, qd, _) = state(&mut rng, n);
        let h = 1e-6;
        let after = r.compute_forward_kinematics(&step(&q, &qd, h)).to_vec();
        let before = r.compute_forward_kinematics(&step(&q, &qd, -h)).to_vec();
        let mut energy = 0.0;
        for (i, joint) in model.joints.iter().enumerate() {
            let com = kinodyn::nalgebra::Vector3::from(joint.body.com);
            let velocity =
                (after[i].transform_point(&com) - before[i].transform_point(&com)) / (2.0 * h);
            let omega = log(&(after[i].rotation * before[i].rotation.transpose())) / (2.0 * h);
            let inertia = kinodyn::nalgebra::Matrix3::from_fn(|a, b| joint.body.inertia[a][b]);
            let rotation = (after[i].rotation + before[i].rotation) * 0.5;
            let world_inertia = rotation * inertia * rotation.transpose();
            energy += 0.5
                * (joint.body.mass * velocity.norm_squared() + omega.dot(&(world_inertia * omega)));
        }
        let qd_v = DVector::from_column_slice(&qd);
        let expected = 0.5 * qd_v.dot(&(r.mass_matrix(&q) * &qd_v));
        assert!(
            (energy - expected).abs() < 1e-7 * expected.max(1.0),
            "seed {seed}: {energy} vs {expected}"
        );
    }
}
