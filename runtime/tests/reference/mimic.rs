//! A model with mimic joints against the same model where every joint has
//! its own coordinate, driven by hand: θ = G q + o.

use kinodyn::nalgebra::{DMatrix, DVector};
use kinodyn::{Model, Reference};

use crate::common::*;

/// The model with every mimic joint made independent, and the map
/// `θ = G q + o` from the mimic model's coordinates to its.
fn unmimic(model: &Model) -> (Model, DMatrix<f64>, DVector<f64>) {
    let mut free = model.clone();
    free.dofs = model
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| kinodyn::model::Dof {
            name: j.name.clone(),
            joint: i,
        })
        .collect();
    let mut g = DMatrix::zeros(model.joints.len(), model.dof());
    let mut o = DVector::zeros(model.joints.len());
    for (i, joint) in free.joints.iter_mut().enumerate() {
        g[(i, joint.dof)] = joint.multiplier;
        o[i] = joint.offset;
        joint.dof = i;
        joint.multiplier = 1.0;
        joint.offset = 0.0;
        joint.mimic = None;
    }
    (free, g, o)
}

#[test]
fn mimic_model_equals_the_model_driven_by_hand() {
    let mut checked = 0;
    for (seed, model) in models(50).filter(|(_, m)| m.joints.iter().any(|j| j.mimic.is_some())) {
        checked += 1;
        let (free, g, o) = unmimic(&model);
        let mut r = Reference::new(&model);
        let mut f = Reference::new(&free);
        let mut rng = kinodyn::Rng::new(seed);
        let (q, qd, qdd) = state(&mut rng, model.dof());
        let lift = |v: &[f64], offset: bool| -> Vec<f64> {
            let x = &g * DVector::from_column_slice(v);
            (if offset { x + &o } else { x }).as_slice().to_vec()
        };
        let (fq, fqd, fqdd) = (lift(&q, true), lift(&qd, false), lift(&qdd, false));
        let what = |s: &str| format!("seed {seed}: {s}");
        for frame in 0..model.frames.len() {
            let (a, b) = (r.frame_transform(&q, frame), f.frame_transform(&fq, frame));
            assert!(
                (a.translation - b.translation).norm() < 1e-13,
                "{}",
                what("pose")
            );
            let ja = r.jacobian(&q, frame);
            let jb = f.jacobian(&fq, frame) * &g;
            let ja = DMatrix::from_column_slice(6, model.dof(), ja.as_slice());
            let jb = DMatrix::from_column_slice(6, model.dof(), jb.as_slice());
            assert_close(&ja, &jb, 1e-13, &what("J = J' G"));
            let da = r.jdot_qd(&q, &qd, frame);
            let db = f.jdot_qd(&fq, &fqd, frame);
            assert!((da - db).amax() < 1e-12, "{}", what("J̇q̇"));
        }
        let gt = g.transpose();
        assert_close(
            &r.mass_matrix(&q),
            &(&gt * f.mass_matrix(&fq) * &g),
            1e-13,
            &what("H = Gᵀ H' G"),
        );
        assert_close(
            &r.coriolis(&q, &qd),
            &(&gt * f.coriolis(&fq, &fqd) * &g),
            1e-12,
            &what("C = Gᵀ C' G"),
        );
        assert_close(
            &col(&r.gravity(&q)),
            &col(&(&gt * f.gravity(&fq))),
            1e-12,
            &what("g = Gᵀ g'"),
        );
        assert_close(
            &col(&r.inverse_dynamics(&q, &qd, &qdd)),
            &col(&(&gt * f.inverse_dynamics(&fq, &fqd, &fqdd))),
            1e-12,
            &what("τ = Gᵀ τ'"),
        );
    }
    assert!(checked >= 5, "only {checked} mimic models");
}
