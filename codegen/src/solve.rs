//! Small dense linear algebra unrolled on the graph: fixed-size factorisations
//! with no branches (a non-positive pivot yields NaN, never a panic).

use crate::expr::{Graph, Id};

/// Solves `A x = b` for a symmetric positive definite `A` by an unrolled
/// `L D Lᵀ` factorisation (no square roots).
pub fn cholesky_solve(g: &mut Graph, a: &[Vec<Id>], b: &[Id]) -> Vec<Id> {
    let n = b.len();
    // L (unit lower) and D with A = L D Lᵀ.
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
        d_inv[j] = g.powi(d[j], -1);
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
    // Forward: L y = b; diagonal: z = D⁻¹ y; backward: Lᵀ x = z.
    let mut y = vec![zero; n];
    for i in 0..n {
        let mut terms = vec![(b[i], 1.0)];
        for k in 0..i {
            let t = g.mul(l[i][k], y[k]);
            terms.push((t, -1.0));
        }
        y[i] = g.linear(0.0, &terms);
    }
    let z: Vec<Id> = (0..n).map(|i| g.mul(y[i], d_inv[i])).collect();
    let mut x = vec![zero; n];
    for i in (0..n).rev() {
        let mut terms = vec![(z[i], 1.0)];
        for k in i + 1..n {
            let t = g.mul(l[k][i], x[k]);
            terms.push((t, -1.0));
        }
        x[i] = g.linear(0.0, &terms);
    }
    x
}
