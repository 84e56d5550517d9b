//! The base of a floating or planar robot on the graph: its pose in the
//! world from the base coordinates of `q`, its motion from those of `v` and
//! `v̇`, and how its rows and columns join the joints' in every function.
//!
//! Conventions (Pinocchio's root joints; docs/conventions.md):
//!
//! * floating: `q = [x, y, z, qx, qy, qz, qw, …]`, `v = [v; ω, …]`, the
//!   linear velocity of the base origin and the angular velocity, both in
//!   the base frame; the rotation is that of the *normalised* quaternion
//!   (each entry a quadratic form over `|q|²`, one division), so a
//!   quaternion that drifted off the unit sphere still gives a rotation;
//! * planar: `q = [x, y, θ, …]`, `v = [vx, vy, ω, …]` in the base frame;
//! * world ← base = `placement · (R, p)`, the placement being the URDF base
//!   joint's `<origin>`;
//! * the base rows of `τ`, `H`, `C` and `g` are the base wrench
//!   `Sᵀ (f, n)` (base frame, about its origin), `S` the base's constant
//!   motion subspace ([`subspace`]).
//!
//! The joints' recursions of [`crate::kinematics`] and [`crate::dynamics`]
//! run in the base frame as they do on a fixed base, started from the
//! base's motion; what is world-frame (poses, the Jacobian, `J̇q̇`, gravity,
//! the centroidal map) is turned by the base's rotation here.
//!
//! The Coriolis matrix on a moving base is Pinocchio's
//! (`computeCoriolisMatrix`: `C = Σᵢ Jᵢᵀ (Bᵢ Jᵢ + Iᵢ J̇ᵢ)` with
//! `Bᵢ = ½(vᵢ×* Iᵢ − Iᵢ vᵢ× + (Iᵢvᵢ)×̄)`, so that `Ḣ − 2C` is skew), the
//! base the root body of that algorithm ([`dynamics::coriolis`]): its
//! columns the unit twists `S` of [`subspace`], whose rates are
//! `Ṡ = ν × S` (`ν` the base twist; the axes are fixed in the base). The
//! base velocity is not the derivative of coordinates, and that `C`
//! differs from the polarisation `Γ` of the velocity terms by
//! `½ Σᵢ Jᵢᵀ Iᵢ (ν × ν_w)`, the response to a rigid acceleration
//! `½ ν × S e_k` of the base in base column `k` (once added to the
//! polarisation's columns as `H[:, base] · Sᵀ(½ ν × S e_k)`): here the
//! `Ṡ = ν × S` of the base columns carries it. Only the base's own
//! subspace contributes: for a one-DoF joint `s × s = 0`.

use crate::canonical::{Canonical, FramePlacement};
use crate::dynamics::{self, Force, RootMotion};
use crate::expr::{Graph, Id};
use crate::kinematics::{self, JointValues};
use crate::vec3::{self, M3, V3};
use kinodyn_model::{BaseKind, Model};

/// A unit twist of the base's motion subspace: `(linear, angular)`.
pub type Column = dynamics::UnitTwist;

const E: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
const O: [f64; 3] = [0.0; 3];

/// The base's motion subspace `S`, one unit twist per velocity coordinate.
pub fn subspace(kind: BaseKind) -> &'static [Column] {
    const FLOATING: [Column; 6] = [
        (E[0], O),
        (E[1], O),
        (E[2], O),
        (O, E[0]),
        (O, E[1]),
        (O, E[2]),
    ];
    const PLANAR: [Column; 3] = [(E[0], O), (E[1], O), (O, E[2])];
    match kind {
        BaseKind::Fixed => &[],
        BaseKind::Floating => &FLOATING,
        BaseKind::Planar => &PLANAR,
    }
}

/// `S x`: the twist `(linear, angular)` of base coordinates `x`.
pub fn embed(g: &mut Graph, kind: BaseKind, x: &[Id]) -> (V3, V3) {
    let zero = g.constant(0.0);
    let (mut lin, mut ang) = ([zero; 3], [zero; 3]);
    for (&(l, a), &xk) in subspace(kind).iter().zip(x) {
        for k in 0..3 {
            lin[k] = g.linear(0.0, &[(lin[k], 1.0), (xk, l[k])]);
            ang[k] = g.linear(0.0, &[(ang[k], 1.0), (xk, a[k])]);
        }
    }
    (lin, ang)
}

/// `Sᵀ (f, n)`: the base coordinates of a wrench.
pub fn project(g: &mut Graph, kind: BaseKind, (f, n): Force) -> Vec<Id> {
    subspace(kind)
        .iter()
        .map(|(l, a)| {
            let terms: Vec<(Id, f64)> = (0..3)
                .flat_map(|k| [(f[k], l[k]), (n[k], a[k])])
                .filter(|&(_, c)| c != 0.0)
                .collect();
            g.linear(0.0, &terms)
        })
        .collect()
}

/// The base's symbolic inputs and pose, built once per robot.
#[derive(Clone, Debug)]
pub struct Root {
    /// Floating or planar.
    pub kind: BaseKind,
    /// Rotation world ← base.
    pub rotation: M3,
    /// The base origin in the world.
    pub position: V3,
    /// The base part of `v`.
    pub velocity: Vec<Id>,
    /// The base part of `v̇`.
    pub acceleration: Vec<Id>,
}

impl Root {
    /// The base of `model` (`None` for a fixed one) from the base parts of
    /// `q`, `v` and `v̇`.
    pub fn new(g: &mut Graph, model: &Model, q: &[Id], v: &[Id], vd: &[Id]) -> Option<Root> {
        let kind = model.base.kind;
        let (r, p) = match kind {
            BaseKind::Fixed => return None,
            BaseKind::Floating => {
                let [x, y, z, qx, qy, qz, qw] = [0, 1, 2, 3, 4, 5, 6].map(|i| q[i]);
                (quaternion_rotation(g, [qx, qy, qz, qw]), [x, y, z])
            }
            BaseKind::Planar => {
                let zero = g.constant(0.0);
                (vec3::rot_z(g, q[2]), [q[0], q[1], zero])
            }
        };
        let placement = &model.base.placement;
        let rp = vec3::m_const_unit(g, placement.rotation);
        let tp = vec3::v_const(g, placement.translation);
        let rotation = g.m_m(&rp, &r);
        let shifted = g.m_v(&rp, p);
        Some(Root {
            kind,
            rotation,
            position: g.v_add(tp, shifted),
            velocity: v.to_vec(),
            acceleration: vd.to_vec(),
        })
    }

    /// A pose in the base frame, in the world.
    pub fn to_world(&self, g: &mut Graph, (r, p): (M3, V3)) -> (M3, V3) {
        let rotation = g.m_m(&self.rotation, &r);
        let turned = g.m_v(&self.rotation, p);
        (rotation, g.v_add(self.position, turned))
    }

    /// The base twist `ν = (v, ω)` (base frame).
    pub fn twist(&self, g: &mut Graph) -> (V3, V3) {
        embed(g, self.kind, &self.velocity)
    }

    /// The base motion for Newton–Euler: at velocity `ν` (or at rest),
    /// acceleration `ν̇` (or zero) and gravity (or none), in the base frame.
    pub fn motion(&self, g: &mut Graph, canon: &Canonical, terms: Terms) -> RootMotion {
        let Terms {
            velocity,
            accelerate,
            gravity,
        } = terms;
        let (v, w) = if velocity {
            self.twist(g)
        } else {
            let z = g.v_zero();
            (z, z)
        };
        let (vd, wd) = if accelerate {
            embed(g, self.kind, &self.acceleration)
        } else {
            let z = g.v_zero();
            (z, z)
        };
        let wv = g.cross(w, v);
        let mut a = g.v_add(vd, wv);
        if gravity {
            let world = g.v_const(canon.gravity);
            let local = g.mt_v(&self.rotation, world);
            a = g.v_sub(a, local);
        }
        RootMotion {
            wu: w,
            ww: w,
            al: wd,
            a,
        }
    }
}

/// Which terms of the base's motion a Newton–Euler pass includes.
#[derive(Clone, Copy, Debug)]
pub struct Terms {
    /// The base velocity `ν` (else at rest).
    pub velocity: bool,
    /// The base acceleration `ν̇` (else zero).
    pub accelerate: bool,
    /// Gravity.
    pub gravity: bool,
}

/// The rotation of the unit quaternion `q / |q|` (`[x, y, z, w]`):
/// `1 − s(y² + z²)`, `s(xy − zw)`, … with `s = 2 / |q|²`.
fn quaternion_rotation(g: &mut Graph, [x, y, z, w]: [Id; 4]) -> M3 {
    let norm = g.dot(&[x, y, z, w], &[x, y, z, w]);
    let inv = g.recip(norm);
    let s = g.scale(2.0, inv);
    let p = |g: &mut Graph, a: Id, b: Id| g.mul(a, b);
    let (xx, yy, zz) = (p(g, x, x), p(g, y, y), p(g, z, z));
    let (xy, xz, yz) = (p(g, x, y), p(g, x, z), p(g, y, z));
    let (xw, yw, zw) = (p(g, x, w), p(g, y, w), p(g, z, w));
    let diag = |g: &mut Graph, a: Id, b: Id| {
        let sum = g.add(a, b);
        let t = g.mul(s, sum);
        g.linear(1.0, &[(t, -1.0)])
    };
    let off = |g: &mut Graph, a: Id, b: Id, sign: f64| {
        let sum = g.linear(0.0, &[(a, 1.0), (b, sign)]);
        g.mul(s, sum)
    };
    [
        [diag(g, yy, zz), off(g, xy, zw, -1.0), off(g, xz, yw, 1.0)],
        [off(g, xy, zw, 1.0), diag(g, xx, zz), off(g, yz, xw, -1.0)],
        [off(g, xz, yw, -1.0), off(g, yz, xw, 1.0), diag(g, xx, yy)],
    ]
}

/// The Jacobian (6 × nv, row-major by row) of a point at `origin` (base
/// frame) on a moving base, from the joint columns `columns` (base frame):
/// the base's columns first, everything turned into world axes.
pub fn jacobian(g: &mut Graph, root: &Root, origin: V3, columns: &[[Id; 6]]) -> Vec<Id> {
    let mut all: Vec<[Id; 6]> = subspace(root.kind)
        .iter()
        .map(|&(l, a)| {
            let l = g.v_const(l);
            let a = g.v_const(a);
            let lever = g.cross(a, origin);
            let lin = g.v_add(l, lever);
            [lin[0], lin[1], lin[2], a[0], a[1], a[2]]
        })
        .collect();
    all.extend_from_slice(columns);
    let turned: Vec<[Id; 6]> = all
        .iter()
        .map(|c| {
            let lin = g.m_v(&root.rotation, [c[0], c[1], c[2]]);
            let ang = g.m_v(&root.rotation, [c[3], c[4], c[5]]);
            [lin[0], lin[1], lin[2], ang[0], ang[1], ang[2]]
        })
        .collect();
    (0..6)
        .flat_map(|row| turned.iter().map(move |c| c[row]))
        .collect()
}

/// `J̇v` of the frame at `placement` on a moving base: the classical
/// acceleration at `v̇ = 0`, world axes. The base then has a zero spatial
/// acceleration: its origin accelerates at `ω × v` (base frame), and the
/// joints' recursion starts from there.
pub fn jdot_qd(
    g: &mut Graph,
    canon: &Canonical,
    root: &Root,
    jv: &JointValues,
    poses: &[Option<(M3, V3)>],
    placement: &FramePlacement,
) -> Vec<Id> {
    let (_, origin) = kinematics::frame_pose(g, placement, poses);
    let (v, w) = root.twist(g);
    let zero = g.v_zero();
    let a = g.cross(w, v);
    let acc = kinematics::jdot_qd_from(g, canon, jv, poses, origin, placement.body, (w, zero, a));
    let lin = g.m_v(&root.rotation, [acc[0], acc[1], acc[2]]);
    let ang = g.m_v(&root.rotation, [acc[3], acc[4], acc[5]]);
    [lin, ang].concat()
}

/// `τ` (nv) of Newton–Euler on a moving base at the joint values `jv`
/// and the base's `terms` (`jv` at rest for gravity alone, as the terms).
pub fn inverse_dynamics(
    g: &mut Graph,
    canon: &Canonical,
    root: &Root,
    jv: &JointValues,
    terms: Terms,
) -> Vec<Id> {
    let motion = root.motion(g, canon, terms);
    let (joints, wrench) = dynamics::inverse_dynamics_on(g, canon, jv, &motion);
    let mut tau = project(g, root.kind, wrench);
    tau.extend(joints);
    tau
}

/// The spatial momentum `(f, n)` of mass properties `(m, h, I)` (about the
/// origin) moving at the twist `(l, a)`: `(m l − h × a, h × l + I a)`.
fn momentum(g: &mut Graph, (m, h, inertia): (Id, V3, M3), (l, a): (V3, V3)) -> Force {
    let ml = g.v_mul(m, l);
    let ha = g.cross(h, a);
    let hl = g.cross(h, l);
    let ia = g.m_v(&inertia, a);
    (g.v_sub(ml, ha), g.v_add(hl, ia))
}

/// The mass matrix (nv × nv) on a moving base, from the CRBA.
pub fn mass_matrix(
    g: &mut Graph,
    canon: &Canonical,
    kind: BaseKind,
    jv: &JointValues,
) -> Vec<Vec<Id>> {
    let crba = dynamics::crba(g, canon, jv, true);
    let nb = subspace(kind).len();
    let n = canon.dof;
    let zero = g.constant(0.0);
    let mut h = vec![vec![zero; nb + n]; nb + n];
    for (k, &(l, a)) in subspace(kind).iter().enumerate() {
        let twist = (g.v_const(l), g.v_const(a));
        let f = momentum(g, crba.total, twist);
        for (row, x) in project(g, kind, f).into_iter().enumerate() {
            h[row][k] = x;
        }
    }
    for (dof, &f) in crba.root_columns.iter().enumerate() {
        for (row, x) in project(g, kind, f).into_iter().enumerate() {
            h[row][nb + dof] = x;
            h[nb + dof][row] = x;
        }
    }
    for (i, row) in crba.joints.into_iter().enumerate() {
        h[nb + i][nb..].copy_from_slice(&row);
    }
    h
}

/// The Coriolis matrix (nv × nv, row-major) on a moving base: Pinocchio's,
/// with the base as the root body (see the module documentation).
pub fn coriolis(g: &mut Graph, canon: &Canonical, root: &Root, jv: &JointValues) -> Vec<Id> {
    let nu = root.twist(g);
    dynamics::coriolis(g, canon, jv, Some((nu, subspace(root.kind)))).concat()
}

/// The mass and first moment (base frame) of what moves: everything on a
/// moving base; on a fixed one, all but the base link and the links fixed
/// to it (as Pinocchio's universe, which `centerOfMass` does not count).
fn moving_mass(
    g: &mut Graph,
    canon: &Canonical,
    root: Option<&Root>,
    crba: &dynamics::Crba,
) -> (Id, V3) {
    let (m, h, _) = crba.total;
    if root.is_some() {
        return (m, h);
    }
    let own = g.v_const(canon.root.own_first_moment);
    (g.linear(-canon.root.own_mass, &[(m, 1.0)]), g.v_sub(h, own))
}

/// The centre of mass of what moves (base frame) and the CRBA it comes from.
fn centre(
    g: &mut Graph,
    canon: &Canonical,
    root: Option<&Root>,
    jv: &JointValues,
) -> (V3, dynamics::Crba) {
    let crba = dynamics::crba(g, canon, jv, true);
    let (m, h) = moving_mass(g, canon, root, &crba);
    let inv = g.recip(m);
    (g.v_mul(inv, h), crba)
}

/// The centre of mass in the world (every link on a moving base; on a fixed
/// one the links that move, as Pinocchio's `centerOfMass`).
pub fn center_of_mass(
    g: &mut Graph,
    canon: &Canonical,
    root: Option<&Root>,
    jv: &JointValues,
) -> Vec<Id> {
    let (c, _) = centre(g, canon, root, jv);
    match root {
        None => c.to_vec(),
        Some(root) => {
            let turned = g.m_v(&root.rotation, c);
            g.v_add(root.position, turned).to_vec()
        }
    }
}

/// The centroidal momentum matrix `A_g` (6 × nv, row-major): rows the
/// linear momentum, then the angular momentum about the centre of mass,
/// world axes (Orin; Pinocchio's `computeCentroidalMap`).
pub fn centroidal_map(
    g: &mut Graph,
    canon: &Canonical,
    root: Option<&Root>,
    jv: &JointValues,
) -> Vec<Id> {
    let (c, crba) = centre(g, canon, root, jv);
    let kind = root.map_or(BaseKind::Fixed, |r| r.kind);
    let mut columns: Vec<Force> = subspace(kind)
        .iter()
        .map(|&(l, a)| {
            let twist = (g.v_const(l), g.v_const(a));
            momentum(g, crba.total, twist)
        })
        .collect();
    columns.extend(crba.root_columns.iter().copied());
    let turned: Vec<[Id; 6]> = columns
        .into_iter()
        .map(|(f, n)| {
            let cf = g.cross(c, f);
            let about = g.v_sub(n, cf);
            let (lin, ang) = match root {
                None => (f, about),
                Some(root) => (g.m_v(&root.rotation, f), g.m_v(&root.rotation, about)),
            };
            [lin[0], lin[1], lin[2], ang[0], ang[1], ang[2]]
        })
        .collect();
    (0..6)
        .flat_map(|row| turned.iter().map(move |c| c[row]))
        .collect()
}

/// Kinetic energy on a moving base.
pub fn kinetic_energy(g: &mut Graph, canon: &Canonical, root: &Root, jv: &JointValues) -> Id {
    let (v, w) = root.twist(g);
    dynamics::kinetic_energy_from(g, canon, jv, Some((w, v)))
}

/// Potential energy `U = −gᵀ Σ (mᵢ pᵢ + Rᵢ hᵢ)` on a moving base, world
/// poses, every body's own mass (the base's included): zero for masses at
/// the world origin.
pub fn potential_energy(g: &mut Graph, canon: &Canonical, root: &Root, jv: &JointValues) -> Id {
    let all = vec![true; canon.bodies.len()];
    let poses = kinematics::body_poses(g, canon, jv, &all);
    let gravity = g.v_const(canon.gravity);
    let own = canon
        .bodies
        .iter()
        .zip(poses)
        .filter_map(|(b, pose)| pose.map(|pose| (b.own_mass, b.own_first_moment, pose)));
    let base = std::iter::once((
        canon.root.own_mass,
        canon.root.own_first_moment,
        (vec3::m_const_unit(g, E), g.v_zero()),
    ));
    let bodies: Vec<_> = base.chain(own).collect();
    let mut terms = Vec::new();
    for (mass, first_moment, local) in bodies {
        if mass == 0.0 && first_moment == [0.0; 3] {
            continue;
        }
        let (r, p) = root.to_world(g, local);
        let h = g.v_const(first_moment);
        let rh = g.m_v(&r, h);
        let mp = g.v_scale(mass, p);
        let moment = g.v_add(mp, rh);
        terms.push((g.v_dot(gravity, moment), -1.0));
    }
    g.linear(0.0, &terms)
}

/// `q̇ = T(q) v`: the rate of each entry of `q` (`nq`) at the velocity
/// `v` (`nv`), as rows of coefficients on the graph. Floating:
/// `ṗ = R v`, `(q̇_xyz, q̇_w) = ½ (w ω + q_xyz × ω, −q_xyz · ω)`; planar:
/// `ẋ, ẏ = R(θ) (vx, vy)`, `θ̇ = ω`; the joints' rows are the identity.
pub fn tangent_matrix(g: &mut Graph, kind: BaseKind, q: &[Id], dof: usize) -> Vec<Vec<Id>> {
    let (bq, bv) = (kind.nq(), kind.nv());
    let zero = g.constant(0.0);
    let one = g.constant(1.0);
    let mut t = vec![vec![zero; bv + dof]; bq + dof];
    for j in 0..dof {
        t[bq + j][bv + j] = one;
    }
    match kind {
        BaseKind::Fixed => {}
        BaseKind::Floating => {
            let r = quaternion_rotation(g, [q[3], q[4], q[5], q[6]]);
            for i in 0..3 {
                for k in 0..3 {
                    t[i][k] = r[i][k];
                }
            }
            let [x, y, z, w] = [q[3], q[4], q[5], q[6]];
            let half = |g: &mut Graph, a: Id| g.scale(0.5, a);
            // ½ (w ω + v × ω): column k is ½ (w e_k + v × e_k).
            let v = [x, y, z];
            for k in 0..3 {
                let mut e = [zero; 3];
                e[k] = one;
                let cross = g.cross(v, e);
                for i in 0..3 {
                    let we = g.mul(w, e[i]);
                    let sum = g.add(we, cross[i]);
                    t[3 + i][3 + k] = half(g, sum);
                }
                let dot = g.scale(-0.5, v[k]);
                t[6][3 + k] = dot;
            }
        }
        BaseKind::Planar => {
            let r = vec3::rot_z(g, q[2]);
            for i in 0..2 {
                for k in 0..2 {
                    t[i][k] = r[i][k];
                }
            }
            t[2][2] = one;
        }
    }
    t
}
