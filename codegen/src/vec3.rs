//! 3-vectors and 3x3 matrices over any [`Algebra`], and the operations the
//! kinematics and dynamics need on them.
//!
//! Each operation is written once, generically: on the graph it builds the
//! nodes of the generated code, on [`crate::algebra::F64`] it computes the
//! numbers the canonical model bakes in. [`Graph`] keeps thin methods of the
//! same names for the graph-only call sites.

use crate::algebra::Algebra;
use crate::expr::{Graph, Id};

/// A 3-vector (of graph nodes unless told otherwise).
pub type V3<S = Id> = [S; 3];
/// A row-major 3x3 matrix (of graph nodes unless told otherwise).
pub type M3<S = Id> = [[S; 3]; 3];
/// A rigid transform `(R, t)`: rotation and origin.
pub type Transform<S = Id> = (M3<S>, V3<S>);

/// A constant vector.
pub fn v_const<A: Algebra>(g: &mut A, v: [f64; 3]) -> V3<A::S> {
    v.map(|x| g.constant(x))
}

/// A constant matrix whose entries are snapped to `0`/`±1` when within ulps
/// of them (for rotations).
pub fn m_const_unit<A: Algebra>(g: &mut A, m: [[f64; 3]; 3]) -> M3<A::S> {
    m.map(|row| row.map(|x| g.unit_constant(x)))
}

/// The zero vector.
pub fn v_zero<A: Algebra>(g: &mut A) -> V3<A::S> {
    let z = g.constant(0.0);
    [z; 3]
}

/// `a + b`.
pub fn v_add<A: Algebra>(g: &mut A, a: V3<A::S>, b: V3<A::S>) -> V3<A::S> {
    [0, 1, 2].map(|i| g.add(a[i], b[i]))
}

/// `a − b`.
pub fn v_sub<A: Algebra>(g: &mut A, a: V3<A::S>, b: V3<A::S>) -> V3<A::S> {
    [0, 1, 2].map(|i| g.sub(a[i], b[i]))
}

/// `s · a` for a scalar `s` of the algebra.
pub fn v_mul<A: Algebra>(g: &mut A, s: A::S, a: V3<A::S>) -> V3<A::S> {
    a.map(|x| g.mul(s, x))
}

/// `c · a` for a number `c`.
pub fn v_scale<A: Algebra>(g: &mut A, c: f64, a: V3<A::S>) -> V3<A::S> {
    a.map(|x| g.scale(c, x))
}

/// `a · b`.
pub fn v_dot<A: Algebra>(g: &mut A, a: V3<A::S>, b: V3<A::S>) -> A::S {
    g.dot(&a, &b)
}

/// `a × b`.
pub fn cross<A: Algebra>(g: &mut A, a: V3<A::S>, b: V3<A::S>) -> V3<A::S> {
    let x0 = g.mul(a[1], b[2]);
    let x1 = g.mul(a[2], b[1]);
    let y0 = g.mul(a[2], b[0]);
    let y1 = g.mul(a[0], b[2]);
    let z0 = g.mul(a[0], b[1]);
    let z1 = g.mul(a[1], b[0]);
    [g.sub(x0, x1), g.sub(y0, y1), g.sub(z0, z1)]
}

/// `m · v`.
pub fn m_v<A: Algebra>(g: &mut A, m: &M3<A::S>, v: V3<A::S>) -> V3<A::S> {
    [0, 1, 2].map(|i| g.dot(&m[i], &v))
}

/// `mᵀ · v`.
pub fn mt_v<A: Algebra>(g: &mut A, m: &M3<A::S>, v: V3<A::S>) -> V3<A::S> {
    [0, 1, 2].map(|i| {
        let col = column(m, i);
        g.dot(&col, &v)
    })
}

/// `a · b`.
pub fn m_m<A: Algebra>(g: &mut A, a: &M3<A::S>, b: &M3<A::S>) -> M3<A::S> {
    [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| {
            let col = column(b, j);
            g.dot(&a[i], &col)
        })
    })
}

/// `a · bᵀ`.
pub fn m_mt<A: Algebra>(g: &mut A, a: &M3<A::S>, b: &M3<A::S>) -> M3<A::S> {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| g.dot(&a[i], &b[j])))
}

/// Column `j` of `m`.
pub fn column<S: Copy>(m: &M3<S>, j: usize) -> V3<S> {
    [m[0][j], m[1][j], m[2][j]]
}

/// `Rz(θ)`: the rotation by `θ` about z.
pub fn rot_z<A: Algebra>(g: &mut A, theta: A::S) -> M3<A::S> {
    let (s, c) = g.sin_cos(theta);
    let zero = g.constant(0.0);
    let one = g.constant(1.0);
    let ms = g.neg(s);
    [[c, ms, zero], [s, c, zero], [zero, zero, one]]
}

/// Thin graph methods over the generic operations, for the graph-only call
/// sites.
impl Graph {
    /// A constant vector.
    pub fn v_const(&mut self, v: [f64; 3]) -> V3 {
        v_const(self, v)
    }

    /// A constant matrix whose entries are snapped to `0`/`±1` when within ulps
    /// of them (for rotations).
    pub fn m_const_unit(&mut self, m: [[f64; 3]; 3]) -> M3 {
        m_const_unit(self, m)
    }

    /// The zero vector.
    pub fn v_zero(&mut self) -> V3 {
        v_zero(self)
    }

    /// `a + b`.
    pub fn v_add(&mut self, a: V3, b: V3) -> V3 {
        v_add(self, a, b)
    }

    /// `a − b`.
    pub fn v_sub(&mut self, a: V3, b: V3) -> V3 {
        v_sub(self, a, b)
    }

    /// `s · a` for a symbolic scalar `s`.
    pub fn v_mul(&mut self, s: Id, a: V3) -> V3 {
        v_mul(self, s, a)
    }

    /// `c · a` for a number `c`.
    pub fn v_scale(&mut self, c: f64, a: V3) -> V3 {
        v_scale(self, c, a)
    }

    /// `a · b`.
    pub fn v_dot(&mut self, a: V3, b: V3) -> Id {
        v_dot(self, a, b)
    }

    /// `a × b`.
    pub fn cross(&mut self, a: V3, b: V3) -> V3 {
        cross(self, a, b)
    }

    /// `m · v`.
    pub fn m_v(&mut self, m: &M3, v: V3) -> V3 {
        m_v(self, m, v)
    }

    /// `mᵀ · v`.
    pub fn mt_v(&mut self, m: &M3, v: V3) -> V3 {
        mt_v(self, m, v)
    }

    /// `a · b`.
    pub fn m_m(&mut self, a: &M3, b: &M3) -> M3 {
        m_m(self, a, b)
    }

    /// `a · bᵀ`.
    pub fn m_mt(&mut self, a: &M3, b: &M3) -> M3 {
        m_mt(self, a, b)
    }

    /// Column `j` of `m`.
    pub fn column(m: &M3, j: usize) -> V3 {
        column(m, j)
    }
}
