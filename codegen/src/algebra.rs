//! The scalar algebra the algorithms are written against.
//!
//! A formula written once over [`Algebra`] runs on the expression graph
//! ([`Graph`], scalars are node [`Id`]s, every operation builds a canonical
//! node) and on plain numbers ([`F64`], scalars are `f64`), so the numbers
//! the canonical model bakes in (grouped inertial parameters, axis frames)
//! come from the same formulas as the generated code.
//!
//! The graph implementation delegates to the canonicalising constructors of
//! [`crate::simplify`] one for one: a formula builds exactly the nodes it
//! built when it called them directly. The sums [`Algebra::linear`],
//! [`Algebra::sum`] and [`Algebra::dot`] exist so that a formula can keep a
//! whole linear combination as one canonical sum on the graph (one node,
//! like terms merged) instead of a chain of additions.

use crate::expr::{Graph, Id};

/// Scalar operations of a formula.
pub trait Algebra {
    /// A scalar: a graph node, or a number.
    type S: Copy;

    /// The constant `x`.
    fn constant(&mut self, x: f64) -> Self::S;
    /// The constant `x`, snapped to `0` or `±1` when within a few ulps of
    /// them (rotation entries, unit axes).
    fn unit_constant(&mut self, x: f64) -> Self::S;
    /// `constant + Σ coefficient·term`.
    fn linear(&mut self, constant: f64, terms: &[(Self::S, f64)]) -> Self::S;
    /// `a + b`.
    fn add(&mut self, a: Self::S, b: Self::S) -> Self::S;
    /// `a − b`.
    fn sub(&mut self, a: Self::S, b: Self::S) -> Self::S;
    /// `−a`.
    fn neg(&mut self, a: Self::S) -> Self::S;
    /// `c · a` for a number `c`.
    fn scale(&mut self, c: f64, a: Self::S) -> Self::S;
    /// `Σ items`.
    fn sum(&mut self, items: &[Self::S]) -> Self::S;
    /// `Σ aᵢ·bᵢ`.
    fn dot(&mut self, a: &[Self::S], b: &[Self::S]) -> Self::S;
    /// `a · b`.
    fn mul(&mut self, a: Self::S, b: Self::S) -> Self::S;
    /// `Π items` (`1` when empty).
    fn product(&mut self, items: &[Self::S]) -> Self::S;
    /// `1 / a`.
    fn recip(&mut self, a: Self::S) -> Self::S;
    /// `√a`.
    #[allow(
        dead_code,
        reason = "part of the algebra; the algorithms over it (kinematics, RNEA, CRBA) take no roots yet"
    )]
    fn sqrt(&mut self, a: Self::S) -> Self::S;
    /// `(sin a, cos a)`.
    fn sin_cos(&mut self, a: Self::S) -> (Self::S, Self::S);
}

impl Algebra for Graph {
    type S = Id;

    fn constant(&mut self, x: f64) -> Id {
        Graph::constant(self, x)
    }
    fn unit_constant(&mut self, x: f64) -> Id {
        Graph::unit_constant(self, x)
    }
    fn linear(&mut self, constant: f64, terms: &[(Id, f64)]) -> Id {
        Graph::linear(self, constant, terms)
    }
    fn add(&mut self, a: Id, b: Id) -> Id {
        Graph::add(self, a, b)
    }
    fn sub(&mut self, a: Id, b: Id) -> Id {
        Graph::sub(self, a, b)
    }
    fn neg(&mut self, a: Id) -> Id {
        Graph::neg(self, a)
    }
    fn scale(&mut self, c: f64, a: Id) -> Id {
        Graph::scale(self, c, a)
    }
    fn sum(&mut self, items: &[Id]) -> Id {
        Graph::sum(self, items)
    }
    fn dot(&mut self, a: &[Id], b: &[Id]) -> Id {
        Graph::dot(self, a, b)
    }
    fn mul(&mut self, a: Id, b: Id) -> Id {
        Graph::mul(self, a, b)
    }
    fn product(&mut self, items: &[Id]) -> Id {
        Graph::product(self, items)
    }
    fn recip(&mut self, a: Id) -> Id {
        Graph::recip(self, a)
    }
    fn sqrt(&mut self, a: Id) -> Id {
        Graph::sqrt(self, a)
    }
    fn sin_cos(&mut self, a: Id) -> (Id, Id) {
        let s = Graph::sin(self, a);
        (s, Graph::cos(self, a))
    }
}

/// Plain `f64` arithmetic, evaluated as written: sums left to right from
/// their first term, no simplification.
#[derive(Clone, Copy, Debug, Default)]
pub struct F64;

impl Algebra for F64 {
    type S = f64;

    fn constant(&mut self, x: f64) -> f64 {
        x
    }
    fn unit_constant(&mut self, x: f64) -> f64 {
        crate::simplify::snap_unit(x)
    }
    fn linear(&mut self, constant: f64, terms: &[(f64, f64)]) -> f64 {
        let mut it = terms.iter().map(|&(x, c)| c * x);
        match it.next() {
            None => constant,
            Some(first) if constant == 0.0 => it.fold(first, |acc, x| acc + x),
            Some(first) => it.fold(constant + first, |acc, x| acc + x),
        }
    }
    fn add(&mut self, a: f64, b: f64) -> f64 {
        a + b
    }
    fn sub(&mut self, a: f64, b: f64) -> f64 {
        a - b
    }
    fn neg(&mut self, a: f64) -> f64 {
        -a
    }
    fn scale(&mut self, c: f64, a: f64) -> f64 {
        c * a
    }
    fn sum(&mut self, items: &[f64]) -> f64 {
        match items.split_first() {
            None => 0.0,
            Some((&first, rest)) => rest.iter().fold(first, |acc, &x| acc + x),
        }
    }
    fn dot(&mut self, a: &[f64], b: &[f64]) -> f64 {
        let products: Vec<f64> = a.iter().zip(b).map(|(&x, &y)| x * y).collect();
        self.sum(&products)
    }
    fn mul(&mut self, a: f64, b: f64) -> f64 {
        a * b
    }
    fn product(&mut self, items: &[f64]) -> f64 {
        items.iter().product()
    }
    fn recip(&mut self, a: f64) -> f64 {
        1.0 / a
    }
    fn sqrt(&mut self, a: f64) -> f64 {
        a.sqrt()
    }
    fn sin_cos(&mut self, a: f64) -> (f64, f64) {
        a.sin_cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The same generic formula on both algebras: the graph's folded
    /// constant is the number.
    fn formula<A: Algebra>(g: &mut A, x: A::S, y: A::S) -> A::S {
        let p = g.mul(x, y);
        let s = g.linear(1.5, &[(p, 2.0), (x, -1.0)]);
        let r = g.recip(s);
        let (sn, cs) = g.sin_cos(r);
        let q = g.sqrt(y);
        let d = g.dot(&[sn, cs], &[q, x]);
        let n = g.neg(d);
        g.sub(n, q)
    }

    #[test]
    fn graph_and_f64_agree_on_constants() {
        let mut g = Graph::new();
        let (x, y) = (Graph::constant(&mut g, 0.7), Graph::constant(&mut g, 2.25));
        let on_graph = formula(&mut g, x, y);
        let number = formula(&mut F64, 0.7, 2.25);
        let folded = g.as_const(on_graph).expect("constants fold");
        assert!((folded - number).abs() < 1e-12, "{folded} vs {number}");
    }

    #[test]
    fn f64_sums_left_to_right() {
        let mut f = F64;
        assert_eq!(f.linear(0.0, &[]), 0.0);
        assert_eq!(f.linear(2.0, &[]), 2.0);
        assert_eq!(f.linear(0.0, &[(3.0, 1.0), (1.0, -2.0)]), 1.0);
        assert_eq!(f.sum(&[0.1, 0.2, 0.3]), 0.1 + 0.2 + 0.3);
        assert_eq!(f.dot(&[1.0, 2.0], &[3.0, 4.0]), 11.0);
        assert_eq!(f.sin_cos(0.0), (0.0, 1.0));
    }
}
