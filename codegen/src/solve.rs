//! Small dense linear algebra unrolled over an [`Algebra`] (on the graph:
//! fixed-size factorisations with no branches; a non-positive pivot yields
//! an infinity or NaN at run time, never a panic).

use crate::algebra::Algebra;

/// An unrolled `A = L D Lᵀ` factorisation of a symmetric matrix (no square
/// roots; `L` unit lower triangular).
///
/// [`Ldlt::bottom_up`] factorises from the last row up instead
/// (`A = Lᵀ D L`, Featherstone's LTDL): on a joint-space inertia matrix whose
/// coordinates are in parent-first order, entry `(i, j)` is structurally
/// zero unless one coordinate is an ancestor of the other, and eliminating
/// from the leaves up creates no fill-in, so a branched tree (a floating
/// base's legs) costs `O(n d²)` for depth `d` instead of `O(n³)`; the
/// structural zeros drop out of the graph by themselves (a product with the
/// constant `0` is `0`).
#[derive(Clone, Debug)]
pub struct Ldlt<S> {
    l: Vec<Vec<S>>,
    /// The pivots `D` (in reversed order for [`Ldlt::bottom_up`]).
    pub d: Vec<S>,
    d_inv: Vec<S>,
    /// Whether the factorisation is of the reversed matrix `P A P`.
    reversed: bool,
}

/// `x` in reversed order.
fn reversed<S: Copy>(x: &[S]) -> Vec<S> {
    x.iter().rev().copied().collect()
}

impl<S: Copy> Ldlt<S> {
    /// Factorises the symmetric matrix `a` from the last row up (see the
    /// type's doc): the factorisation of `P a P`, `P` the reversal, which
    /// [`Ldlt::solve`] and [`Ldlt::inverse`] undo.
    pub fn bottom_up<A: Algebra<S = S>>(g: &mut A, a: &[Vec<S>]) -> Ldlt<S> {
        let flipped: Vec<Vec<S>> = a.iter().rev().map(|row| reversed(row)).collect();
        Ldlt {
            reversed: true,
            ..Ldlt::new(g, &flipped)
        }
    }

    /// Factorises the symmetric matrix `a` (only the lower triangle is read).
    pub fn new<A: Algebra<S = S>>(g: &mut A, a: &[Vec<S>]) -> Ldlt<S> {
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
        Ldlt {
            l,
            d,
            d_inv,
            reversed: false,
        }
    }

    /// Solves `A x = b`.
    pub fn solve<A: Algebra<S = S>>(&self, g: &mut A, b: &[S]) -> Vec<S> {
        if self.reversed {
            return reversed(&self.solve_factored(g, &reversed(b)));
        }
        self.solve_factored(g, b)
    }

    /// Solves with the factors as they are (of `P A P` when reversed).
    fn solve_factored<A: Algebra<S = S>>(&self, g: &mut A, b: &[S]) -> Vec<S> {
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
        let z: Vec<S> = (0..n).map(|i| g.mul(y[i], self.d_inv[i])).collect();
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

    /// `A⁻¹ = L⁻ᵀ D⁻¹ L⁻¹`, symmetric by construction (each entry of the
    /// upper triangle built once and mirrored).
    pub fn inverse<A: Algebra<S = S>>(&self, g: &mut A) -> Vec<Vec<S>> {
        let n = self.d.len();
        let zero = g.constant(0.0);
        let m = self.unit_lower_inverse(g);
        let mut inv = vec![vec![zero; n]; n];
        for i in 0..n {
            for j in i..n {
                // Σ_{k ≥ j} M[k][i] D⁻¹ₖ M[k][j]
                let terms: Vec<S> = (j..n)
                    .map(|k| {
                        let a = g.mul(m[k][i], self.d_inv[k]);
                        g.mul(a, m[k][j])
                    })
                    .collect();
                let x = g.sum(&terms);
                inv[i][j] = x;
                inv[j][i] = x;
            }
        }
        if self.reversed {
            return inv.iter().rev().map(|row| reversed(row)).collect();
        }
        inv
    }

    /// `tr A⁻¹ = Σₖ D⁻¹ₖ Σᵢ M[k][i]²` with `M = L⁻¹`, without forming `A⁻¹`.
    /// The factorisation of a leading block of `A` shares every node of `M`
    /// with the factorisation of `A` (the leading block of `L⁻¹` is the
    /// inverse of the leading block of `L`).
    pub fn trace_of_inverse<A: Algebra<S = S>>(&self, g: &mut A) -> S {
        let m = self.unit_lower_inverse(g);
        let terms: Vec<S> = m
            .iter()
            .enumerate()
            .map(|(k, row)| {
                let squares: Vec<S> = row[..=k].iter().map(|&x| g.mul(x, x)).collect();
                let norm2 = g.sum(&squares);
                g.mul(norm2, self.d_inv[k])
            })
            .collect();
        g.sum(&terms)
    }

    /// `M = L⁻¹`, unit lower triangular: `M[i][j] = −Σ_{j ≤ k < i} L[i][k] M[k][j]`.
    fn unit_lower_inverse<A: Algebra<S = S>>(&self, g: &mut A) -> Vec<Vec<S>> {
        let n = self.d.len();
        let zero = g.constant(0.0);
        let one = g.constant(1.0);
        let mut m = vec![vec![zero; n]; n];
        for i in 0..n {
            m[i][i] = one;
            for j in 0..i {
                let terms: Vec<(S, f64)> = (j..i)
                    .map(|k| (g.mul(self.l[i][k], m[k][j]), -1.0))
                    .collect();
                m[i][j] = g.linear(0.0, &terms);
            }
        }
        m
    }

    /// `det A = Π dᵢ`.
    pub fn determinant<A: Algebra<S = S>>(&self, g: &mut A) -> S {
        g.product(&self.d)
    }
}

/// `A Bᵀ` for row-major `A` (r x k) and `B` (s x k).
pub fn mul_transposed<A: Algebra>(g: &mut A, a: &[Vec<A::S>], b: &[Vec<A::S>]) -> Vec<Vec<A::S>> {
    a.iter()
        .map(|ra| b.iter().map(|rb| g.dot(ra, rb)).collect())
        .collect()
}

/// `A x`.
pub fn mat_vec<A: Algebra>(g: &mut A, a: &[Vec<A::S>], x: &[A::S]) -> Vec<A::S> {
    a.iter().map(|row| g.dot(row, x)).collect()
}

/// `Aᵀ x`.
pub fn mat_t_vec<A: Algebra>(g: &mut A, a: &[Vec<A::S>], x: &[A::S]) -> Vec<A::S> {
    let cols = a.first().map_or(0, Vec::len);
    (0..cols)
        .map(|j| {
            let col: Vec<A::S> = a.iter().map(|row| row[j]).collect();
            g.dot(&col, x)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::F64;

    /// An SPD matrix `M Mᵀ + I`.
    fn spd(n: usize) -> Vec<Vec<f64>> {
        let m: Vec<Vec<f64>> = (0..n)
            .map(|i| (0..n).map(|j| ((i * 7 + j * 3) % 5) as f64 - 1.5).collect())
            .collect();
        let mut a = mul_transposed(&mut F64, &m, &m);
        for (i, row) in a.iter_mut().enumerate() {
            row[i] += 1.0;
        }
        a
    }

    /// The unrolled solve, run on numbers, solves the system.
    #[test]
    fn ldlt_solves_on_numbers() {
        for n in 1..8 {
            let a = spd(n);
            let b: Vec<f64> = (0..n).map(|i| i as f64 - 0.5).collect();
            let x = Ldlt::new(&mut F64, &a).solve(&mut F64, &b);
            let ax = mat_vec(&mut F64, &a, &x);
            for (l, r) in ax.iter().zip(&b) {
                assert!((l - r).abs() < 1e-10, "n = {n}: {ax:?} vs {b:?}");
            }
        }
    }

    /// `A⁻¹ A = I` for the unrolled inverse, run on numbers.
    #[test]
    fn inverse_on_numbers() {
        for n in 1..8 {
            let a = spd(n);
            let inv = Ldlt::new(&mut F64, &a).inverse(&mut F64);
            let p = mul_transposed(&mut F64, &inv, &a); // A symmetric: A⁻¹ Aᵀ = A⁻¹ A
            for (i, row) in p.iter().enumerate() {
                for (j, x) in row.iter().enumerate() {
                    let want = if i == j { 1.0 } else { 0.0 };
                    assert!((x - want).abs() < 1e-9, "n = {n}: [{i}][{j}] = {x}");
                }
            }
        }
    }

    /// `tr A⁻¹` from the factors equals the trace of the explicit inverse.
    #[test]
    fn trace_of_inverse_on_numbers() {
        for n in 1..8 {
            let f = Ldlt::new(&mut F64, &spd(n));
            let inv = f.inverse(&mut F64);
            let want: f64 = (0..n).map(|i| inv[i][i]).sum();
            let got = f.trace_of_inverse(&mut F64);
            assert!(
                (got - want).abs() < 1e-12 * want,
                "n = {n}: {got} vs {want}"
            );
        }
    }

    /// `det A = Π dᵢ`.
    #[test]
    fn determinant() {
        let a = vec![vec![4.0, 2.0], vec![2.0, 3.0]];
        let f = Ldlt::new(&mut F64, &a);
        assert!((f.determinant(&mut F64) - 8.0).abs() < 1e-12);
    }
}
