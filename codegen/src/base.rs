//! The base parameters: a minimal set of combinations of the inertial
//! parameters that determines the dynamics, found numerically.
//!
//! Some columns of the regressor `Y` are zero (a parameter the joints
//! cannot feel: the first body's mass) or combinations of others (a
//! body's mass acts like a point mass fixed to its parent, `I_xx` and
//! `I_yy` of a revolute joint's body only as `I_xx − I_yy`, …). With
//! `Y = [Y₁ Y₂]`, `Y₁` a maximal set of independent columns and `Y₂ = Y₁ β`,
//! `τ = Y₁ (π₁ + β π₂)`: the base regressor is `Y₁` and the base parameters
//! are `π_b = π₁ + β π₂`.
//!
//! The columns are tried one at a time, bodies root to leaf in model
//! order and each body's parameters in layout order, against the span of
//! those kept so far (Gram–Schmidt, twice, on `Y` stacked over
//! [`SAMPLES`] fixed pseudo-random states): a column is kept when what the
//! span misses is more than [`TOLERANCE`] of its norm (a column below
//! [`ZERO`] of the largest is zero). The parent's
//! parameters are therefore kept and the child's grouped into them, the
//! order of Khalil & Kleinfinger's grouping rules; `β` is the least-squares
//! solution on the same samples, with entries below 1e-10 set to zero.
//! Rank is a generic property, so any states off a measure-zero set give
//! the same set.

/// Pseudo-random states the columns are compared on (each gives `N` rows).
pub const SAMPLES: usize = 32;

/// Relative residual below which a column counts as dependent.
pub const TOLERANCE: f64 = 1e-8;

/// Norm, relative to the largest column's, below which a column counts as
/// zero (a parameter the joints do not feel, up to rounding).
pub const ZERO: f64 = 1e-10;

/// A base-parameter set of a regressor with `P` columns.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseParameters {
    /// The regressor columns kept (the base regressor's columns), ascending.
    pub columns: Vec<usize>,
    /// For each kept column, `π_b = Σ coefficient · π[column]` over the full
    /// parameters: its own parameter with coefficient 1 and the dependent
    /// ones grouped into it.
    pub combinations: Vec<Vec<(usize, f64)>>,
}

impl BaseParameters {
    /// The base parameters `π_b` of the full parameters `pi`.
    pub fn of(&self, pi: &[f64]) -> Vec<f64> {
        self.combinations
            .iter()
            .map(|terms| terms.iter().map(|&(k, c)| c * pi[k]).sum())
            .collect()
    }
}

/// Finds the base set of the regressor whose column `c` (stacked over the
/// samples) is `columns[c]`, trying the columns in `order`.
pub fn find(columns: &[Vec<f64>], order: &[usize]) -> BaseParameters {
    // Orthonormal basis of the kept columns, and R with kept[i] = Σ_j r[i][j] q_j.
    let mut basis: Vec<Vec<f64>> = Vec::new();
    let mut kept: Vec<usize> = Vec::new();
    let mut r: Vec<Vec<f64>> = Vec::new();
    let mut dependent: Vec<(usize, Vec<f64>)> = Vec::new();
    // Columns this small next to the largest are zero up to rounding.
    let largest = columns.iter().map(|c| dot(c, c).sqrt()).fold(0.0, f64::max);
    for &c in order {
        let column = &columns[c];
        let norm = dot(column, column).sqrt();
        if norm <= ZERO * largest {
            continue;
        }
        let mut v = column.clone();
        let mut coefficients = vec![0.0; basis.len()];
        for _ in 0..2 {
            for (j, q) in basis.iter().enumerate() {
                let x = dot(q, &v);
                coefficients[j] += x;
                for (vi, qi) in v.iter_mut().zip(q) {
                    *vi -= x * qi;
                }
            }
        }
        let rest = dot(&v, &v).sqrt();
        if norm > 0.0 && rest > TOLERANCE * norm {
            for x in &mut v {
                *x /= rest;
            }
            basis.push(v);
            coefficients.push(rest);
            r.push(coefficients);
            kept.push(c);
        } else if norm > 0.0 {
            dependent.push((c, coefficients));
        }
    }
    // β of each dependent column by back substitution: Σ_i β_i r[i][j] = coefficient_j.
    let mut combinations: Vec<Vec<(usize, f64)>> = kept.iter().map(|&c| vec![(c, 1.0)]).collect();
    for (c, mut coefficients) in dependent {
        // Columns kept after this one was tried do not take part in it.
        let k = kept.len();
        coefficients.resize(k, 0.0);
        let mut beta = vec![0.0; k];
        for j in (0..k).rev() {
            let known: f64 = (j + 1..k).map(|i| beta[i] * r[i][j]).sum();
            beta[j] = (coefficients[j] - known) / r[j][j];
        }
        for (i, b) in beta.into_iter().enumerate() {
            if b.abs() >= 1e-10 {
                combinations[i].push((c, tidy(b)));
            }
        }
    }
    let mut pairs: Vec<(usize, Vec<(usize, f64)>)> = kept.into_iter().zip(combinations).collect();
    pairs.sort_by_key(|(c, _)| *c);
    for (_, terms) in &mut pairs {
        terms.sort_by_key(|&(k, _)| k);
    }
    let (columns, combinations) = pairs.into_iter().unzip();
    BaseParameters {
        columns,
        combinations,
    }
}

/// `x`, or the number of at most ten significant digits within 8 ulps of
/// it (`0.31599999999999995` → `0.316`): the coefficients are products of
/// link lengths found by least squares, and the short form reads better.
fn tidy(x: f64) -> f64 {
    let short: f64 = format!("{x:.9e}").parse().unwrap_or(x);
    let ulp = f64::EPSILON * x.abs();
    if (short - x).abs() <= 8.0 * ulp {
        short
    } else {
        x
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// A deterministic pseudo-random number in `[lo, hi)` (splitmix64 of `seed`).
pub fn uniform(seed: u64, lo: f64, hi: f64) -> f64 {
    let mut z = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    lo + (hi - lo) * ((z >> 11) as f64 / (1u64 << 53) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dependent_columns_are_grouped_into_the_kept_ones() {
        // c2 = 2 c0 − c1, c3 = 0, c4 independent.
        let c0 = vec![1.0, 0.0, 2.0, 1.0];
        let c1 = vec![0.0, 1.0, 1.0, 3.0];
        let c2: Vec<f64> = c0.iter().zip(&c1).map(|(a, b)| 2.0 * a - b).collect();
        let c3 = vec![0.0; 4];
        let c4 = vec![1.0, 1.0, 0.0, 0.0];
        let set = find(&[c0, c1, c2, c3, c4], &[0, 1, 2, 3, 4]);
        assert_eq!(set.columns, vec![0, 1, 4]);
        let close = |terms: &[(usize, f64)], want: &[(usize, f64)]| {
            terms.len() == want.len()
                && terms
                    .iter()
                    .zip(want)
                    .all(|(a, b)| a.0 == b.0 && (a.1 - b.1).abs() < 1e-12)
        };
        assert!(close(&set.combinations[0], &[(0, 1.0), (2, 2.0)]));
        assert!(close(&set.combinations[1], &[(1, 1.0), (2, -1.0)]));
        assert!(close(&set.combinations[2], &[(4, 1.0)]));
        assert_eq!(set.of(&[1.0, 2.0, 3.0, 4.0, 5.0]), vec![7.0, -1.0, 5.0]);
    }

    #[test]
    fn coefficients_a_few_ulps_from_a_short_decimal_are_tidied() {
        assert_eq!(tidy(0.31599999999999995), 0.316);
        assert_eq!(tidy(0.9999999999999998), 1.0);
        assert_eq!(
            tidy(std::f64::consts::FRAC_1_SQRT_2),
            std::f64::consts::FRAC_1_SQRT_2
        );
    }

    #[test]
    fn the_order_decides_which_column_is_kept() {
        let c0 = vec![1.0, 2.0];
        let c1 = vec![2.0, 4.0];
        assert_eq!(find(&[c0.clone(), c1.clone()], &[1, 0]).columns, vec![1]);
        assert_eq!(find(&[c0, c1], &[0, 1]).columns, vec![0]);
    }
}
