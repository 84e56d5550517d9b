//! Forward dynamics.

use kinodyn::Reference;
use kinodyn::nalgebra::DVector;

use crate::common::*;

#[test]
fn forward_dynamics_inverts_inverse_dynamics() {
    // Also on models with mimic joints (the Cholesky path).
    for (seed, model) in models(40) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let (q, qd, qdd) = state(&mut rng, model.dof());
        let tau = r.inverse_dynamics(&q, &qd, &qdd);
        let back = r.forward_dynamics(&q, &qd, tau.as_slice());
        let cond = {
            let e = r.mass_matrix(&q).symmetric_eigenvalues();
            e.max() / e.min()
        };
        assert_close(
            &col(&back),
            &vec_col(&qdd),
            1e-13 * cond.max(1e3),
            &format!("seed {seed}: q̈"),
        );
    }
}

#[test]
fn aba_agrees_with_a_dense_solve() {
    for (seed, model) in plain_models(41) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let n = model.dof();
        let (q, qd, tau) = state(&mut rng, n);
        let aba = r.forward_dynamics(&q, &qd, &tau);
        let rhs = DVector::from_column_slice(&tau) - r.nonlinear_effects(&q, &qd);
        let dense = r.mass_matrix(&q).lu().solve(&rhs).unwrap();
        let cond = {
            let e = r.mass_matrix(&q).symmetric_eigenvalues();
            e.max() / e.min()
        };
        assert_close(
            &col(&aba),
            &col(&dense),
            1e-13 * cond.max(1e3),
            &format!("seed {seed}: ABA vs LU"),
        );
    }
}
