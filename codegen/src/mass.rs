//! Mass properties `(m, h, I)` (mass, first moment, rotational inertia about
//! a frame's origin) moved between frames, generic over the [`Algebra`]: on
//! numbers for the canonical model's grouped parameters, on the graph for the
//! composite bodies of the mass matrix.

use crate::algebra::Algebra;
use crate::vec3::{self, M3, V3};

/// Mass properties `(m, h, I)` about a frame's origin, re-expressed about the
/// origin of a frame in which the first has rotation `R` and origin `t` (a
/// body's into its parent's frame): `h' = R·h + m·t`,
/// `I' = R·I·Rᵀ + m(|t|²𝟙 − t tᵀ) + 2(t·Rh)𝟙 − t(Rh)ᵀ − (Rh)tᵀ`.
///
/// Generic over the algebra: on the graph it forms the composite bodies of
/// the mass matrix (`dynamics`); in `f64` it moves the grouped
/// inertial parameters of the canonical model (`canonical`) into the
/// parent body.
pub fn shift_mass_properties<A: Algebra>(
    g: &mut A,
    (m, h, i): (A::S, V3<A::S>, M3<A::S>),
    (r, t): (&M3<A::S>, V3<A::S>),
) -> (A::S, V3<A::S>, M3<A::S>) {
    let rh = vec3::m_v(g, r, h);
    let mt = vec3::v_mul(g, m, t);
    let h_new = vec3::v_add(g, rh, mt);
    let ri = vec3::m_m(g, r, &i);
    let tt = vec3::v_dot(g, t, t);
    let trh = vec3::v_dot(g, t, rh);
    let inertia = symmetric_matrix(|a, b| {
        let rot_ab = g.dot(&ri[a], &r[b]);
        let diag = if a == b {
            let mtt = g.mul(m, tt);
            g.linear(0.0, &[(mtt, 1.0), (trh, 2.0)])
        } else {
            g.constant(0.0)
        };
        let ta_tb = g.mul(t[a], t[b]);
        let m_ta_tb = g.mul(m, ta_tb);
        let x = g.mul(t[a], rh[b]);
        let y = g.mul(rh[a], t[b]);
        g.linear(
            0.0,
            &[
                (rot_ab, 1.0),
                (diag, 1.0),
                (m_ta_tb, -1.0),
                (x, -1.0),
                (y, -1.0),
            ],
        )
    });
    (m, h_new, inertia)
}

/// A symmetric matrix built from its upper triangle (`entry(r, c)` for `r ≤ c`).
pub fn symmetric_matrix<S: Copy>(mut entry: impl FnMut(usize, usize) -> S) -> M3<S> {
    let mut m = [[None; 3]; 3];
    for r in 0..3 {
        for c in r..3 {
            let x = entry(r, c);
            m[r][c] = Some(x);
            m[c][r] = Some(x);
        }
    }
    m.map(|row| row.map(|x| x.expect("filled")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::F64;
    use crate::vec3;

    type Props = (f64, [f64; 3], [[f64; 3]; 3]);

    fn rotation_about_z(a: f64) -> [[f64; 3]; 3] {
        let (s, c) = a.sin_cos();
        [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    }

    fn rotation_about_x(a: f64) -> [[f64; 3]; 3] {
        let (s, c) = a.sin_cos();
        [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
    }

    fn close(a: Props, b: Props) {
        assert!((a.0 - b.0).abs() < 1e-14);
        for k in 0..3 {
            assert!((a.1[k] - b.1[k]).abs() < 1e-14, "h[{k}]");
            for l in 0..3 {
                assert!((a.2[k][l] - b.2[k][l]).abs() < 1e-14, "I[{k}][{l}]");
            }
        }
    }

    /// About the centre of mass (`h = 0`) and without rotation the shift is
    /// the parallel-axis theorem `I + m(|t|²𝟙 − t tᵀ)`, `h = m t`.
    #[test]
    fn shift_is_the_parallel_axis_theorem() {
        let eye = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let (m, t) = (1.7, [0.3, -0.125, 0.07]);
        let inertia = [[0.4, 0.01, -0.02], [0.01, 0.3, 0.03], [-0.02, 0.03, 0.2]];
        let tt: f64 = t.iter().map(|x| x * x).sum();
        let want = std::array::from_fn(|a| {
            std::array::from_fn(|b| inertia[a][b] + m * (tt * eye[a][b] - t[a] * t[b]))
        });
        let got = shift_mass_properties(&mut F64, (m, [0.0; 3], inertia), (&eye, t));
        close(got, (m, t.map(|x| m * x), want));
    }

    /// Two shifts are the shift by the composed placement
    /// `(R₂R₁, R₂t₁ + t₂)`.
    #[test]
    fn shifts_compose() {
        let body = (
            1.7,
            [0.05, -0.02, 0.11],
            [[0.4, 0.01, -0.02], [0.01, 0.3, 0.03], [-0.02, 0.03, 0.2]],
        );
        let (r1, t1) = (rotation_about_z(0.7), [0.3, -0.125, 0.07]);
        let (r2, t2) = (rotation_about_x(-1.1), [-0.2, 0.4, 0.5]);
        let once = shift_mass_properties(&mut F64, body, (&r1, t1));
        let twice = shift_mass_properties(&mut F64, once, (&r2, t2));
        let r = vec3::m_m(&mut F64, &r2, &r1);
        let r2t1 = vec3::m_v(&mut F64, &r2, t1);
        let t = vec3::v_add(&mut F64, r2t1, t2);
        close(twice, shift_mass_properties(&mut F64, body, (&r, t)));
    }
}
