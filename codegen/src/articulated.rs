//! The per-body steps of the articulated-body algorithm (Featherstone's
//! ABA), over any [`Algebra`]: forward dynamics in `O(n)` for a tree whose
//! every joint has a DoF of its own.
//!
//! Spatial vectors are `[angular; linear]` in the body's frame, about its
//! origin: a motion `[ω; v]` (v the velocity of the point at the origin), a
//! force `[n; f]` (n the moment about the origin). A spatial inertia is
//! symmetric, kept as its three 3 × 3 blocks `[[a, b], [bᵀ, c]]`; a rigid
//! body's is `[[Ī, [h]×], [[h]×ᵀ, m 1]]` for its rotational inertia `Ī`
//! about the origin and first moment `h = m c`. The joint moves about or
//! along the body's z axis (the canonical frames), so its motion subspace
//! `S` is the unit vector `e₂` (revolute) or `e₅` (prismatic) and every
//! product with `S` is a read of one entry.
//!
//! The three passes, for each body `i` with parent `p` and transform
//! `X` (child ← parent):
//! 1. root to leaves: `vᵢ = X vₚ + S q̇ᵢ`, `cᵢ = vᵢ × S q̇ᵢ`,
//!    `IAᵢ = Iᵢ`, `pAᵢ = vᵢ ×* Iᵢ vᵢ` ([`forward`]);
//! 2. leaves to root: `U = IA S`, `D = Sᵀ U`, `u = τᵢ − Sᵀ pA`, and the
//!    body articulated at its joint, `IA − U Uᵀ/D` with bias
//!    `pA + (IA − U Uᵀ/D) c + U u/D`, moved into the parent's frame and
//!    added to the parent's ([`project`], [`inertia_to_parent`]);
//! 3. root to leaves: `aᵢ = X aₚ + cᵢ`, `q̈ᵢ = (u − Uᵀ aᵢ)/D`,
//!    `aᵢ += S q̈ᵢ`, from the base's `[0; −g]` ([`accelerate`]).
//!
//! `D` is the pivot of `H` factorised from the last row up, so a singular
//! `H` divides by zero here as it does there. The looped emission traces
//! these steps once per joint kind ([`crate::looped`]).

use crate::algebra::Algebra;
use crate::dynamics;
use crate::vec3::{self, M3, Transform, V3};
use kinodyn_model::JointKind;

/// A spatial vector `[angular; linear]`.
pub type S6<S> = [S; 6];

/// A symmetric spatial inertia `[[a, b], [bᵀ, c]]` (`a`, `c` symmetric).
#[derive(Clone, Copy, Debug)]
pub struct Inertia<S> {
    /// Angular–angular block.
    pub a: M3<S>,
    /// Angular–linear block.
    pub b: M3<S>,
    /// Linear–linear block.
    pub c: M3<S>,
}

/// The motion subspace's entry: 2 (`ω_z`) for a revolute joint, 5 (`v_z`)
/// for a prismatic one.
pub fn axis(kind: JointKind) -> usize {
    if kind == JointKind::Prismatic { 5 } else { 2 }
}

fn split<S: Copy>(x: S6<S>) -> (V3<S>, V3<S>) {
    ([x[0], x[1], x[2]], [x[3], x[4], x[5]])
}

fn join<S: Copy>(a: V3<S>, b: V3<S>) -> S6<S> {
    [a[0], a[1], a[2], b[0], b[1], b[2]]
}

/// `[t]×`.
fn skew<A: Algebra>(g: &mut A, t: V3<A::S>) -> M3<A::S> {
    let z = g.constant(0.0);
    let n = t.map(|x| g.neg(x));
    [[z, n[2], t[1]], [t[2], z, n[0]], [n[1], t[0], z]]
}

/// The matrix with `m`'s upper triangle mirrored below.
fn symmetric<S: Copy>(m: M3<S>) -> M3<S> {
    [
        [m[0][0], m[0][1], m[0][2]],
        [m[0][1], m[1][1], m[1][2]],
        [m[0][2], m[1][2], m[2][2]],
    ]
}

fn m_sub<A: Algebra>(g: &mut A, x: &M3<A::S>, y: &M3<A::S>) -> M3<A::S> {
    [0, 1, 2].map(|r| vec3::v_sub(g, x[r], y[r]))
}

fn m_add<A: Algebra>(g: &mut A, x: &M3<A::S>, y: &M3<A::S>) -> M3<A::S> {
    [0, 1, 2].map(|r| vec3::v_add(g, x[r], y[r]))
}

fn transpose<S: Copy>(m: &M3<S>) -> M3<S> {
    [0, 1, 2].map(|r| vec3::column(m, r))
}

/// `x yᵀ · s` for a scalar `s`.
fn outer<A: Algebra>(g: &mut A, x: V3<A::S>, y: V3<A::S>, s: A::S) -> M3<A::S> {
    [0, 1, 2].map(|r| {
        let xs = g.mul(x[r], s);
        vec3::v_mul(g, xs, y)
    })
}

impl<S: Copy> Inertia<S> {
    /// The inertia of a rigid body: mass `m`, first moment `h`, rotational
    /// inertia `inertia` about the origin.
    pub fn rigid<A: Algebra<S = S>>(g: &mut A, m: S, h: V3<S>, inertia: M3<S>) -> Inertia<S> {
        let z = g.constant(0.0);
        Inertia {
            a: inertia,
            b: skew(g, h),
            c: [[m, z, z], [z, m, z], [z, z, m]],
        }
    }

    /// `I·x` for a motion `x`: the force `[a ω + b v; bᵀ ω + c v]`.
    pub fn apply<A: Algebra<S = S>>(&self, g: &mut A, x: S6<S>) -> S6<S> {
        let (w, v) = split(x);
        let aw = vec3::m_v(g, &self.a, w);
        let bv = vec3::m_v(g, &self.b, v);
        let btw = vec3::mt_v(g, &self.b, w);
        let cv = vec3::m_v(g, &self.c, v);
        join(vec3::v_add(g, aw, bv), vec3::v_add(g, btw, cv))
    }

    /// Column `k` of the 6 × 6 matrix.
    pub fn column(&self, k: usize) -> S6<S> {
        if k < 3 {
            join(vec3::column(&self.a, k), self.b[k])
        } else {
            join(vec3::column(&self.b, k - 3), vec3::column(&self.c, k - 3))
        }
    }

    /// The 21 entries of the upper triangle, row by row.
    pub fn upper(&self) -> [S; 21] {
        let mut out = [self.a[0][0]; 21];
        let mut k = 0;
        for r in 0..6 {
            for c in r..6 {
                out[k] = self.entry(r, c);
                k += 1;
            }
        }
        out
    }

    /// From the upper triangle, as [`Inertia::upper`] lists it.
    pub fn from_upper(x: &[S; 21]) -> Inertia<S> {
        let at = |r: usize, c: usize| x[upper_index(r.min(c), r.max(c))];
        Inertia {
            a: [0, 1, 2].map(|r| [0, 1, 2].map(|c| at(r, c))),
            b: [0, 1, 2].map(|r| [0, 1, 2].map(|c| at(r, c + 3))),
            c: [0, 1, 2].map(|r| [0, 1, 2].map(|c| at(r + 3, c + 3))),
        }
    }

    fn entry(&self, r: usize, c: usize) -> S {
        match (r < 3, c < 3) {
            (true, true) => self.a[r][c],
            (true, false) => self.b[r][c - 3],
            (false, true) => self.b[c][r - 3],
            (false, false) => self.c[r - 3][c - 3],
        }
    }
}

/// Index of entry `(r, c)`, `r ≤ c`, in [`Inertia::upper`].
pub fn upper_index(r: usize, c: usize) -> usize {
    // Rows 0..r hold 6 + 5 + … + (7 − r) = 6r − r(r − 1)/2 entries.
    6 * r - r * r.saturating_sub(1) / 2 + (c - r)
}

/// `v ×* f`: the spatial cross product of a motion with a force,
/// `[ω × n + v × f; ω × f]`.
pub fn cross_force<A: Algebra>(g: &mut A, v: S6<A::S>, f: S6<A::S>) -> S6<A::S> {
    let (w, lin) = split(v);
    let (n, force) = split(f);
    let wn = vec3::cross(g, w, n);
    let vf = vec3::cross(g, lin, force);
    let wf = vec3::cross(g, w, force);
    join(vec3::v_add(g, wn, vf), wf)
}

/// A motion in the parent's frame at its origin, in the child's at its
/// own: `[Rᵀ ω; Rᵀ (v + ω × t)]` for the child's transform `(R, t)`
/// (parent ← child).
pub fn motion_to_child<A: Algebra>(g: &mut A, (r, t): &Transform<A::S>, x: S6<A::S>) -> S6<A::S> {
    let (w, v) = split(x);
    let wt = vec3::cross(g, w, *t);
    let at = vec3::v_add(g, v, wt);
    let w = vec3::mt_v(g, r, w);
    let v = vec3::mt_v(g, r, at);
    join(w, v)
}

/// `x + S·s`: `s` added to the joint's entry.
pub fn along_joint<A: Algebra>(g: &mut A, mut x: S6<A::S>, kind: JointKind, s: A::S) -> S6<A::S> {
    let k = axis(kind);
    x[k] = g.add(x[k], s);
    x
}

/// A body's state after pass 1.
#[derive(Clone, Copy, Debug)]
pub struct Moving<S> {
    /// Its spatial velocity `v`.
    pub v: S6<S>,
    /// The velocity-product acceleration `c = v × S q̇`.
    pub c: S6<S>,
    /// The bias force `v ×* I v` (the articulated one before its children
    /// are added).
    pub bias: S6<S>,
}

/// Pass 1 for one body: from the parent's velocity, the body's transform,
/// the joint's rate and the body's rigid inertia, its [`Moving`] state.
pub fn forward<A: Algebra>(
    g: &mut A,
    parent_v: S6<A::S>,
    transform: &Transform<A::S>,
    kind: JointKind,
    rate: A::S,
    inertia: &Inertia<A::S>,
) -> Moving<A::S> {
    let moved = motion_to_child(g, transform, parent_v);
    let v = along_joint(g, moved, kind, rate);
    let (w, lin) = split(v);
    let z = g.constant(0.0);
    let sq = [z, z, rate];
    let c = if kind == JointKind::Prismatic {
        join([z; 3], vec3::cross(g, w, sq))
    } else {
        let a = vec3::cross(g, w, sq);
        join(a, vec3::cross(g, lin, sq))
    };
    let momentum = inertia.apply(g, v);
    let bias = cross_force(g, v, momentum);
    Moving { v, c, bias }
}

/// The quantities pass 3 reads of a body articulated at its joint.
#[derive(Clone, Copy, Debug)]
pub struct Projection<S> {
    /// `U = IA S`.
    pub u: S6<S>,
    /// `1/D`, `D = Sᵀ IA S`.
    pub d_inv: S,
    /// `u = τ − Sᵀ pA`.
    pub torque: S,
}

/// What pass 2 makes of a body: its [`Projection`], and the inertia and
/// bias it contributes to its parent, still in its own frame.
#[derive(Clone, Copy, Debug)]
pub struct Articulated<S> {
    /// What pass 3 reads.
    pub projection: Projection<S>,
    /// `IA − U Uᵀ/D`.
    pub inertia: Inertia<S>,
    /// `pA + (IA − U Uᵀ/D) c + U u/D`.
    pub bias: S6<S>,
}

/// Pass 2 for one body: from its articulated inertia `ia` and bias `pa`
/// (its children added), the joint's torque and the body's `c`, the body
/// [`Articulated`] at its joint.
pub fn project<A: Algebra>(
    g: &mut A,
    ia: &Inertia<A::S>,
    pa: S6<A::S>,
    c: S6<A::S>,
    kind: JointKind,
    tau: A::S,
) -> Articulated<A::S> {
    let k = axis(kind);
    let u = ia.column(k);
    let d_inv = g.recip(u[k]);
    let torque = g.sub(tau, pa[k]);
    let (ua, ul) = split(u);
    let aa = outer(g, ua, ua, d_inv);
    let al = outer(g, ua, ul, d_inv);
    let ll = outer(g, ul, ul, d_inv);
    let reduced = Inertia {
        a: symmetric(m_sub(g, &ia.a, &aa)),
        b: m_sub(g, &ia.b, &al),
        c: symmetric(m_sub(g, &ia.c, &ll)),
    };
    let rc = reduced.apply(g, c);
    let scale = g.mul(torque, d_inv);
    let bias: S6<A::S> = std::array::from_fn(|r| {
        let ux = g.mul(u[r], scale);
        let x = g.add(pa[r], rc[r]);
        g.add(x, ux)
    });
    Articulated {
        projection: Projection { u, d_inv, torque },
        inertia: reduced,
        bias,
    }
}

/// An inertia in the child's frame about its origin, in the parent's about
/// its own, `Xᵀ I X`: the blocks rotated by `R`, then shifted by `t`.
pub fn inertia_to_parent<A: Algebra>(
    g: &mut A,
    (r, t): &Transform<A::S>,
    x: &Inertia<A::S>,
) -> Inertia<A::S> {
    let rt = transpose(r);
    let rotate = |g: &mut A, m: &M3<A::S>| {
        let rm = vec3::m_m(g, r, m);
        vec3::m_m(g, &rm, &rt)
    };
    let a = rotate(g, &x.a);
    let b = rotate(g, &x.b);
    let c = symmetric(rotate(g, &x.c));
    let tx = skew(g, *t);
    // b'' = b' + [t] c';  a'' = a' + [t] b'ᵀ − b'' [t].
    let tc = vec3::m_m(g, &tx, &c);
    let b2 = m_add(g, &b, &tc);
    let tb = vec3::m_m(g, &tx, &transpose(&b));
    let bt = vec3::m_m(g, &b2, &tx);
    let a1 = m_add(g, &a, &tb);
    let a2 = symmetric(m_sub(g, &a1, &bt));
    Inertia { a: a2, b: b2, c }
}

/// A force in the child's frame about its origin, in the parent's about
/// its own.
pub fn force_to_parent<A: Algebra>(
    g: &mut A,
    transform: &Transform<A::S>,
    x: S6<A::S>,
) -> S6<A::S> {
    let (n, f) = split(x);
    let (fp, np) = dynamics::force_to_parent(g, *transform, (f, n));
    join(np, fp)
}

/// Pass 3 for one body: from the parent's acceleration, the body's joint
/// acceleration and its own acceleration.
pub fn accelerate<A: Algebra>(
    g: &mut A,
    parent_a: S6<A::S>,
    transform: &Transform<A::S>,
    kind: JointKind,
    c: S6<A::S>,
    projection: &Projection<A::S>,
) -> (A::S, S6<A::S>) {
    let moved = motion_to_child(g, transform, parent_a);
    let a: S6<A::S> = std::array::from_fn(|r| g.add(moved[r], c[r]));
    let ua = g.dot(&projection.u, &a);
    let num = g.sub(projection.torque, ua);
    let qdd = g.mul(num, projection.d_inv);
    (qdd, along_joint(g, a, kind, qdd))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::F64;
    use crate::base::uniform;

    /// A random rotation (three elementary rotations) and origin.
    fn transform(seed: u64) -> Transform<f64> {
        let a = [0, 1, 2].map(|k| uniform(seed * 7 + k, -3.0, 3.0));
        let rx = |t: f64| {
            [
                [1.0, 0.0, 0.0],
                [0.0, t.cos(), -t.sin()],
                [0.0, t.sin(), t.cos()],
            ]
        };
        let ry = |t: f64| {
            [
                [t.cos(), 0.0, t.sin()],
                [0.0, 1.0, 0.0],
                [-t.sin(), 0.0, t.cos()],
            ]
        };
        let rz = |t: f64| {
            [
                [t.cos(), -t.sin(), 0.0],
                [t.sin(), t.cos(), 0.0],
                [0.0, 0.0, 1.0],
            ]
        };
        let g = &mut F64;
        let r = vec3::m_m(g, &rx(a[0]), &ry(a[1]));
        let r = vec3::m_m(g, &r, &rz(a[2]));
        (r, [3, 4, 5].map(|k| uniform(seed * 7 + k, -0.5, 0.5)))
    }

    /// A rigid body's mass, first moment and inertia about its origin (an
    /// inertia about the centre of mass, shifted).
    fn body(seed: u64) -> (f64, V3<f64>, M3<f64>) {
        let m = uniform(seed, 0.5, 3.0);
        let c = [1, 2, 3].map(|k| uniform(seed + k, -0.2, 0.2));
        let d = [4, 5, 6].map(|k| uniform(seed + k, 0.01, 0.1));
        let h = c.map(|x| m * x);
        let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        let i = [0, 1, 2].map(|r| {
            [0, 1, 2].map(|k| {
                let diag = if r == k { d[r] + m * cc } else { 0.0 };
                diag - m * c[r] * c[k]
            })
        });
        (m, h, i)
    }

    fn close(x: &[f64], y: &[f64], tol: f64) {
        for (a, b) in x.iter().zip(y) {
            assert!((a - b).abs() <= tol * (1.0 + b.abs()), "{x:?} vs {y:?}");
        }
    }

    #[test]
    fn the_upper_triangle_round_trips() {
        let x: [f64; 21] = std::array::from_fn(|k| k as f64);
        let i = Inertia::from_upper(&x);
        assert_eq!(i.upper(), x);
        assert_eq!(upper_index(0, 5), 5);
        assert_eq!(upper_index(1, 1), 6);
        assert_eq!(upper_index(5, 5), 20);
        assert_eq!(i.entry(4, 1), i.entry(1, 4));
    }

    #[test]
    fn moving_a_rigid_inertia_is_shifting_its_mass_properties() {
        let g = &mut F64;
        for seed in 0..20 {
            let (m, h, i) = body(seed * 11);
            let (r, t) = transform(seed);
            let rigid = Inertia::rigid(g, m, h, i);
            let moved = inertia_to_parent(g, &(r, t), &rigid);
            let (m2, h2, i2) = crate::mass::shift_mass_properties(g, (m, h, i), (&r, t));
            let expected = Inertia::rigid(g, m2, h2, i2);
            close(&moved.upper(), &expected.upper(), 1e-13);
            // Xᵀ I X in full: the motion moved, the force moved back.
            let v: S6<f64> = std::array::from_fn(|k| uniform(seed * 3 + k as u64, -1.0, 1.0));
            let child = motion_to_child(g, &(r, t), v);
            let f = rigid.apply(g, child);
            close(&force_to_parent(g, &(r, t), f), &moved.apply(g, v), 1e-13);
        }
    }

    /// Inverse dynamics of a random chain by spatial Newton–Euler with the
    /// same primitives, then forward dynamics by the three passes: the
    /// accelerations come back.
    #[test]
    fn the_three_passes_invert_newton_euler() {
        let g = &mut F64;
        for trial in 0..10u64 {
            let n = 2 + (trial % 5) as usize;
            // Body k's parent: k − 1, or a branch back to the root.
            let parent: Vec<Option<usize>> = (0..n)
                .map(|k| match k {
                    0 => None,
                    _ if k % 3 == 2 => Some(0),
                    _ => Some(k - 1),
                })
                .collect();
            let kind: Vec<JointKind> = (0..n)
                .map(|k| {
                    if (k + trial as usize) % 4 == 3 {
                        JointKind::Prismatic
                    } else {
                        JointKind::Revolute
                    }
                })
                .collect();
            let seed = |k: usize, j: u64| trial * 1000 + k as u64 * 20 + j;
            let q: Vec<f64> = (0..n).map(|k| uniform(seed(k, 0), -3.0, 3.0)).collect();
            let qd: Vec<f64> = (0..n).map(|k| uniform(seed(k, 1), -2.0, 2.0)).collect();
            let qdd: Vec<f64> = (0..n).map(|k| uniform(seed(k, 2), -2.0, 2.0)).collect();
            let xf: Vec<Transform<f64>> = (0..n)
                .map(|k| {
                    let (placement, origin) = transform(seed(k, 3));
                    if kind[k] == JointKind::Prismatic {
                        let shift = vec3::v_mul(g, q[k], vec3::column(&placement, 2));
                        (placement, vec3::v_add(g, origin, shift))
                    } else {
                        let rz = vec3::rot_z(g, q[k]);
                        (vec3::m_m(g, &placement, &rz), origin)
                    }
                })
                .collect();
            let inertia: Vec<Inertia<f64>> = (0..n)
                .map(|k| {
                    let (m, h, i) = body(seed(k, 4));
                    Inertia::rigid(g, m, h, i)
                })
                .collect();
            let gravity = [0.0, 0.0, 0.0, 0.3, -1.0, -9.81];
            let base_a = gravity.map(|x| -x);
            // Newton–Euler.
            let mut v = vec![[0.0; 6]; n];
            let mut a = vec![[0.0; 6]; n];
            let mut f = vec![[0.0; 6]; n];
            for k in 0..n {
                let (pv, pa) = parent[k].map_or(([0.0; 6], base_a), |p| (v[p], a[p]));
                let Moving { v: vk, c: ck, .. } =
                    forward(g, pv, &xf[k], kind[k], qd[k], &inertia[k]);
                let moved = motion_to_child(g, &xf[k], pa);
                let ak: S6<f64> = std::array::from_fn(|r| moved[r] + ck[r]);
                v[k] = vk;
                a[k] = along_joint(g, ak, kind[k], qdd[k]);
                let ia = inertia[k].apply(g, a[k]);
                let iv = inertia[k].apply(g, vk);
                let bias = cross_force(g, vk, iv);
                f[k] = std::array::from_fn(|r| ia[r] + bias[r]);
            }
            let mut tau = vec![0.0; n];
            for k in (0..n).rev() {
                tau[k] = f[k][axis(kind[k])];
                if let Some(p) = parent[k] {
                    let fp = force_to_parent(g, &xf[k], f[k]);
                    f[p] = std::array::from_fn(|r| f[p][r] + fp[r]);
                }
            }
            // The three passes.
            let mut c = vec![[0.0; 6]; n];
            let mut ia = inertia.clone();
            let mut pa = vec![[0.0; 6]; n];
            for k in 0..n {
                let pv = parent[k].map_or([0.0; 6], |p| v[p]);
                let m = forward(g, pv, &xf[k], kind[k], qd[k], &inertia[k]);
                v[k] = m.v;
                c[k] = m.c;
                pa[k] = m.bias;
            }
            let mut projection = Vec::new();
            for k in (0..n).rev() {
                let x = project(g, &ia[k], pa[k], c[k], kind[k], tau[k]);
                projection.push(x.projection);
                if let Some(p) = parent[k] {
                    let moved = inertia_to_parent(g, &xf[k], &x.inertia);
                    let up = ia[p].upper();
                    let add = moved.upper();
                    ia[p] = Inertia::from_upper(&std::array::from_fn(|r| up[r] + add[r]));
                    let fp = force_to_parent(g, &xf[k], x.bias);
                    pa[p] = std::array::from_fn(|r| pa[p][r] + fp[r]);
                }
            }
            projection.reverse();
            let mut out = vec![0.0; n];
            for k in 0..n {
                let pa = parent[k].map_or(base_a, |p| a[p]);
                let (x, ak) = accelerate(g, pa, &xf[k], kind[k], c[k], &projection[k]);
                out[k] = x;
                a[k] = ak;
            }
            close(&out, &qdd, 1e-10);
        }
    }
}
