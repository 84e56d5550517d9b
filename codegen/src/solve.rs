//! Small dense linear algebra unrolled on the graph: fixed-size factorisations
//! with no branches (a non-positive pivot yields an infinity or NaN at run
//! time, never a panic).

use crate::expr::{Graph, Id};

/// An unrolled `A = L D Lᵀ` factorisation of a symmetric matrix (no square
/// roots; `L` unit lower triangular).
#[derive(Clone, Debug)]
pub struct Ldlt {
    l: Vec<Vec<Id>>,
    /// The pivots `D`.
    pub d: Vec<Id>,
    d_inv: Vec<Id>,
}

impl Ldlt {
    /// Factorises the symmetric matrix `a` (only the lower triangle is read).
    pub fn new(g: &mut Graph, a: &[Vec<Id>]) -> Ldlt {
        let n = a.len();
        let zero = g.constant(0.0);
        let mut l = vec![vec![zero; n]; n];
        let mut d = vec![zero; n];
        let mut d_inv = vec![zero; n];
        for j in 0..n {
            let mut terms = vec![(a[j][j], 1.0)];
            for k in 0..j {
                let lk = g.mul(l[j][k], l[j][k]);
                let t = g.mul(lk, d[k]);
                terms.push((t, -1.0));
            }
            d[j] = g.linear(0.0, &terms);
            d_inv[j] = g.recip(d[j]);
            for i in j + 1..n {
                let mut terms = vec![(a[i][j], 1.0)];
                for k in 0..j {
                    let t = g.mul(l[i][k], l[j][k]);
                    let t = g.mul(t, d[k]);
                    terms.push((t, -1.0));
                }
                let s = g.linear(0.0, &terms);
                l[i][j] = g.mul(s, d_inv[j]);
            }
        }
        Ldlt { l, d, d_inv }
    }

    /// Solves `A x = b`.
    pub fn solve(&self, g: &mut Graph, b: &[Id]) -> Vec<Id> {
        let n = b.len();
        let zero = g.constant(0.0);
        let mut y = vec![zero; n];
        for i in 0..n {
            let mut terms = vec![(b[i], 1.0)];
            for k in 0..i {
                let t = g.mul(self.l[i][k], y[k]);
                terms.push((t, -1.0));
            }
            y[i] = g.linear(0.0, &terms);
        }
        let z: Vec<Id> = (0..n).map(|i| g.mul(y[i], self.d_inv[i])).collect();
        let mut x = vec![zero; n];
        for i in (0..n).rev() {
            let mut terms = vec![(z[i], 1.0)];
            for k in i + 1..n {
                let t = g.mul(self.l[k][i], x[k]);
                terms.push((t, -1.0));
            }
            x[i] = g.linear(0.0, &terms);
        }
        x
    }

    /// `det A = Π dᵢ`.
    pub fn determinant(&self, g: &mut Graph) -> Id {
        g.product(&self.d)
    }

    /// `min dᵢ / max dᵢ`: 1 for a well-conditioned matrix, towards 0 as it
    /// loses rank (a cheap conditioning indicator).
    pub fn pivot_ratio(&self, g: &mut Graph) -> Id {
        let (mut lo, mut hi) = (self.d[0], self.d[0]);
        for &x in &self.d[1..] {
            lo = g.min(lo, x);
            hi = g.max(hi, x);
        }
        g.div(lo, hi)
    }
}

/// Solves `A x = b` for a symmetric positive definite `A` by its unrolled `L D Lᵀ` factorisation.
pub fn ldlt_solve(g: &mut Graph, a: &[Vec<Id>], b: &[Id]) -> Vec<Id> {
    Ldlt::new(g, a).solve(g, b)
}

/// `A Bᵀ` for row-major `A` (r x k) and `B` (s x k).
pub fn mul_transposed(g: &mut Graph, a: &[Vec<Id>], b: &[Vec<Id>]) -> Vec<Vec<Id>> {
    a.iter()
        .map(|ra| b.iter().map(|rb| g.dot(ra, rb)).collect())
        .collect()
}

/// `A x`.
pub fn mat_vec(g: &mut Graph, a: &[Vec<Id>], x: &[Id]) -> Vec<Id> {
    a.iter().map(|row| g.dot(row, x)).collect()
}

/// `Aᵀ x`.
pub fn mat_t_vec(g: &mut Graph, a: &[Vec<Id>], x: &[Id]) -> Vec<Id> {
    let cols = a.first().map_or(0, Vec::len);
    (0..cols)
        .map(|j| {
            let col: Vec<Id> = a.iter().map(|row| row[j]).collect();
            g.dot(&col, x)
        })
        .collect()
}
