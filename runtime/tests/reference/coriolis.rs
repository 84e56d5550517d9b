//! The Coriolis matrix: Christoffel symbols and skew symmetry.

use kinodyn::Reference;
use kinodyn::nalgebra::{DMatrix, DVector};

use crate::common::*;

/// ∂H/∂q_k by central differences.
fn dh(r: &mut Reference, q: &[f64], k: usize) -> DMatrix<f64> {
    let h = 1e-6;
    let n = q.len();
    (r.mass_matrix(&step(q, &unit(n, k), h)) - r.mass_matrix(&step(q, &unit(n, k), -h))) / (2.0 * h)
}

#[test]
fn coriolis_is_built_from_christoffel_symbols() {
    for (seed, model) in models(30) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let n = model.dof();
        let (q, qd, _) = state(&mut rng, n);
        let derivatives: Vec<DMatrix<f64>> = (0..n).map(|k| dh(&mut r, &q, k)).collect();
        // C_ij = Σ_k ½ (∂_k H_ij + ∂_j H_ik − ∂_i H_jk) q̇_k
        let christoffel = DMatrix::from_fn(n, n, |i, j| {
            (0..n)
                .map(|k| {
                    0.5 * (derivatives[k][(i, j)] + derivatives[j][(i, k)] - derivatives[i][(j, k)])
                        * qd[k]
                })
                .sum()
        });
        assert_close(
            &r.coriolis(&q, &qd),
            &christoffel,
            1e-7,
            &format!("seed {seed}: C"),
        );
    }
}

#[test]
fn hdot_minus_two_c_is_skew_symmetric() {
    for (seed, model) in models(31) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let (q, qd, _) = state(&mut rng, model.dof());
        let h = 1e-6;
        let hdot =
            (r.mass_matrix(&step(&q, &qd, h)) - r.mass_matrix(&step(&q, &qd, -h))) / (2.0 * h);
        // Ḣ − 2C skew-symmetric ⟺ Ḣ = C + Cᵀ (Ḣ is symmetric); compared
        // this way the error is relative to the size of Ḣ.
        let c = r.coriolis(&q, &qd);
        assert_close(
            &(&c + c.transpose()),
            &hdot,
            1e-7,
            &format!("seed {seed}: Ḣ − 2C skew"),
        );
    }
}

#[test]
fn coriolis_is_linear_in_qd_and_vanishes_at_rest() {
    for (seed, model) in models(32).take(10) {
        let mut r = Reference::new(&model);
        let mut rng = kinodyn::Rng::new(seed);
        let n = model.dof();
        let (q, a, b) = state(&mut rng, n);
        assert_eq!(r.coriolis(&q, &vec![0.0; n]).amax(), 0.0);
        let sum = r.coriolis(&q, &a) + r.coriolis(&q, &b) * 2.0;
        let combined = r.coriolis(&q, &step(&a, &b, 2.0));
        assert_close(&combined, &sum, 1e-12, "linearity");
        // Christoffel symmetry: C(q, a) b = C(q, b) a.
        let ab = r.coriolis(&q, &a) * DVector::from_column_slice(&b);
        let ba = r.coriolis(&q, &b) * DVector::from_column_slice(&a);
        assert_close(&col(&ab), &col(&ba), 1e-12, "C(a) b = C(b) a");
    }
}
