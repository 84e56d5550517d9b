//! 3-vectors and 3x3 matrices of graph nodes, and the operations the
//! kinematics and dynamics need on them.

use crate::expr::{Graph, Id};

/// A symbolic 3-vector.
pub type V3 = [Id; 3];
/// A symbolic row-major 3x3 matrix.
pub type M3 = [[Id; 3]; 3];

impl Graph {
    /// A constant vector.
    pub fn v_const(&mut self, v: [f64; 3]) -> V3 {
        v.map(|x| self.constant(x))
    }

    /// A constant matrix whose entries are snapped to `0`/`±1` when within ulps
    /// of them (for rotations).
    pub fn m_const_unit(&mut self, m: [[f64; 3]; 3]) -> M3 {
        m.map(|row| row.map(|x| self.unit_constant(x)))
    }

    /// The zero vector.
    pub fn v_zero(&mut self) -> V3 {
        let z = self.constant(0.0);
        [z; 3]
    }

    /// `a + b`.
    pub fn v_add(&mut self, a: V3, b: V3) -> V3 {
        [0, 1, 2].map(|i| self.add(a[i], b[i]))
    }

    /// `a − b`.
    pub fn v_sub(&mut self, a: V3, b: V3) -> V3 {
        [0, 1, 2].map(|i| self.sub(a[i], b[i]))
    }

    /// `s · a` for a symbolic scalar `s`.
    pub fn v_mul(&mut self, s: Id, a: V3) -> V3 {
        a.map(|x| self.mul(s, x))
    }

    /// `c · a` for a number `c`.
    pub fn v_scale(&mut self, c: f64, a: V3) -> V3 {
        a.map(|x| self.scale(c, x))
    }

    /// `a · b`.
    pub fn v_dot(&mut self, a: V3, b: V3) -> Id {
        self.dot(&a, &b)
    }

    /// `a × b`.
    pub fn cross(&mut self, a: V3, b: V3) -> V3 {
        let x0 = self.mul(a[1], b[2]);
        let x1 = self.mul(a[2], b[1]);
        let y0 = self.mul(a[2], b[0]);
        let y1 = self.mul(a[0], b[2]);
        let z0 = self.mul(a[0], b[1]);
        let z1 = self.mul(a[1], b[0]);
        [self.sub(x0, x1), self.sub(y0, y1), self.sub(z0, z1)]
    }

    /// `m · v`.
    pub fn m_v(&mut self, m: &M3, v: V3) -> V3 {
        [0, 1, 2].map(|i| self.dot(&m[i], &v))
    }

    /// `mᵀ · v`.
    pub fn mt_v(&mut self, m: &M3, v: V3) -> V3 {
        [0, 1, 2].map(|i| {
            let col = [m[0][i], m[1][i], m[2][i]];
            self.dot(&col, &v)
        })
    }

    /// `a · b`.
    pub fn m_m(&mut self, a: &M3, b: &M3) -> M3 {
        [0, 1, 2].map(|i| {
            [0, 1, 2].map(|j| {
                let col = [b[0][j], b[1][j], b[2][j]];
                self.dot(&a[i], &col)
            })
        })
    }

    /// `a · bᵀ`.
    pub fn m_mt(&mut self, a: &M3, b: &M3) -> M3 {
        [0, 1, 2].map(|i| [0, 1, 2].map(|j| self.dot(&a[i], &b[j])))
    }

    /// Column `j` of `m`.
    pub fn column(m: &M3, j: usize) -> V3 {
        [m[0][j], m[1][j], m[2][j]]
    }
}
