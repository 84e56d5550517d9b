//! Base parameters of the reference regressor, found independently of the
//! generator: which columns of `Y` are independent, and what the dependent
//! ones add to them.
//!
//! The columns are taken in model order of the bodies (root to leaf), each
//! body's ten parameters in layout order, and kept when the part of the
//! column outside the span of those kept before is more than
//! [`TOLERANCE`] of its norm (a column below [`ZERO`] of the largest is
//! zero), on `Y` stacked over seeded random states
//! within `[−π, π]` (rank is generic: any states off a measure-zero set
//! give the same set). With `Y = [Y₁ Y₂]` and `Y₂ = Y₁ β` by least
//! squares, `τ = Y₁ π_b` with `π_b = π₁ + β π₂`. The generated
//! `BASE_COLUMNS` follow the same rule; the check harness compares the
//! two.

use nalgebra::{DMatrix, DVector};

use crate::{Reference, Rng};

/// Relative residual below which a column counts as dependent.
pub const TOLERANCE: f64 = 1e-8;

/// Norm, relative to the largest column's, below which a column counts as
/// zero (a parameter the joints do not feel, up to rounding).
pub const ZERO: f64 = 1e-10;

/// A base-parameter set of the regressor.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseSet {
    /// The independent columns of `Y`, ascending.
    pub columns: Vec<usize>,
    /// `K` with `π_b = K π` (base parameters × parameters).
    pub map: DMatrix<f64>,
}

impl BaseSet {
    /// The base set of `reference`'s regressor over `samples` seeded
    /// random states.
    pub fn of(reference: &mut Reference, samples: usize, seed: u64) -> BaseSet {
        let n = reference.dof();
        let mut rng = Rng::new(seed);
        let pi = std::f64::consts::PI;
        let blocks: Vec<DMatrix<f64>> = (0..samples)
            .map(|_| {
                let q = rng.vector(n, -pi, pi);
                let qd = rng.vector(n, -pi, pi);
                let qdd = rng.vector(n, -pi, pi);
                reference.regressor(&q, &qd, &qdd)
            })
            .collect();
        let p = blocks.first().map_or(0, |b| b.ncols());
        let mut w = DMatrix::zeros(samples * n, p);
        for (k, b) in blocks.iter().enumerate() {
            w.view_mut((k * n, 0), (n, p)).copy_from(b);
        }
        let bodies = reference.parameter_bodies();
        let mut order: Vec<usize> = (0..p).collect();
        order.sort_by_key(|&c| (bodies[c / 10], c % 10));
        BaseSet::from_stack(&w, &order)
    }

    /// The base set of the stacked regressor `w`, trying its columns in `order`.
    pub fn from_stack(w: &DMatrix<f64>, order: &[usize]) -> BaseSet {
        let mut basis: Vec<DVector<f64>> = Vec::new();
        let mut kept = Vec::new();
        // Columns this small next to the largest are zero up to rounding.
        let largest = w.column_iter().map(|c| c.norm()).fold(0.0, f64::max);
        for &c in order {
            let column = w.column(c).into_owned();
            let norm = column.norm();
            if norm <= ZERO * largest {
                continue;
            }
            let mut rest = column;
            for _ in 0..2 {
                for b in &basis {
                    let x = b.dot(&rest);
                    rest.axpy(-x, b, 1.0);
                }
            }
            let left = rest.norm();
            if norm > 0.0 && left > TOLERANCE * norm {
                basis.push(rest / left);
                kept.push(c);
            }
        }
        kept.sort_unstable();
        let p = w.ncols();
        let w1 = w.select_columns(kept.iter());
        // β for every column (kept ones reproduce themselves).
        let svd = w1.clone().svd(true, true);
        let beta = svd
            .solve(w, 1e-12)
            .unwrap_or_else(|_| DMatrix::zeros(kept.len(), p));
        let mut map = DMatrix::zeros(kept.len(), p);
        for (i, &c) in kept.iter().enumerate() {
            for k in 0..p {
                map[(i, k)] = if k == c {
                    1.0
                } else if kept.contains(&k) || beta[(i, k)].abs() < 1e-10 {
                    0.0
                } else {
                    beta[(i, k)]
                };
            }
        }
        BaseSet { columns: kept, map }
    }

    /// `π_b = K π`.
    pub fn base_parameters(&self, pi: &DVector<f64>) -> DVector<f64> {
        &self.map * pi
    }

    /// The base regressor: the kept columns of `y`.
    pub fn base_regressor(&self, y: &DMatrix<f64>) -> DMatrix<f64> {
        y.select_columns(self.columns.iter())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synthetic;

    #[test]
    fn the_base_regressor_reproduces_the_torques_on_random_trees() {
        for seed in 0..6 {
            let spec = synthetic::SyntheticSpec {
                joints: 5 + seed as usize,
                mimic: 0.2,
                ..synthetic::SyntheticSpec::default()
            };
            let model = synthetic::random_model(&mut Rng::new(seed), &spec);
            let mut r = Reference::new(&model);
            let set = BaseSet::of(&mut r, 24, 7);
            let pi = r.dynamic_parameters();
            let pb = set.base_parameters(&pi);
            assert!(set.columns.len() < pi.len());
            let mut rng = Rng::new(seed + 100);
            let n = r.dof();
            for _ in 0..5 {
                let q = rng.vector(n, -2.0, 2.0);
                let qd = rng.vector(n, -2.0, 2.0);
                let qdd = rng.vector(n, -2.0, 2.0);
                let tau = r.inverse_dynamics(&q, &qd, &qdd);
                let y = r.regressor(&q, &qd, &qdd);
                let yb = set.base_regressor(&y);
                let e = (&yb * &pb - &tau).amax() / tau.amax().max(1.0);
                assert!(e < 1e-9, "seed {seed}: {e:e}");
            }
        }
    }
}
