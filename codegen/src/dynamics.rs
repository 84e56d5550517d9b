//! Symbolic dynamics on the graph, in body (canonical) frames: Newton–Euler
//! inverse dynamics, the composite-rigid-body mass matrix, and the
//! Christoffel-consistent Coriolis matrix.
//!
//! Every body quantity is expressed in the body's own frame, where the joint
//! axis is `e_z`; a body's mass properties are its mass `m`, first moment
//! `h = m·c` and inertia `I` about the body origin.
//!
//! **Coriolis matrix.** Two constructions, which agree to rounding;
//! [`coriolis`] serves the cheaper.
//!
//! * Pinocchio's `C = Σₖ Jₖᵀ(Bₖ Jₖ + Iₖ J̇ₖ)` by composites, O(n·depth)
//!   ([`coriolis_matrix`]: three forces carried up per ancestor pair and a
//!   fixed amount of work per body); on moving bases always, on fixed bases
//!   where it is cheaper (long chains, trees).
//! * The polarisation ([`coriolis_columns`]): the velocity-quadratic part of
//!   Newton–Euler is a quadratic form `N(q̇) = C(q, q̇)·q̇`; its polarisation
//!   `Γ(u, w)` is the symmetric bilinear form of the Christoffel symbols of
//!   the first kind, `Γᵢ(u, w) = Σⱼₖ Γᵢⱼₖ uⱼ wₖ`. Column `k` of the
//!   Christoffel-consistent `C` (the one with `Ḣ − 2C` skew-symmetric) is
//!   therefore `Γ(q̇, e_k)`: a Newton–Euler pass in which every product of
//!   two velocity-linear quantities `x ⊗ y` is replaced by
//!   `½(xᵘ ⊗ yʷ + xʷ ⊗ yᵘ)`, one pass per DoF. The same two-field pass with
//!   `u = q̇/2`, `w = q̇_r` is the Slotine–Li regressor's.

use crate::algebra::Algebra;
use crate::canonical::{Body, Canonical};
use crate::cost;
use crate::expr::{Graph, Id, Node};
use crate::kinematics::{JointValues, local_transform};
use crate::mass;
use crate::vec3::{self, M3, Transform, V3};
use kinodyn_model::JointKind;

/// A spatial force `(f, n)`: force and moment about a body's origin.
pub type Force<S = Id> = (V3<S>, V3<S>);

/// A twist `(v, ω)`: linear velocity of a body's origin and angular velocity.
pub type Twist<S = Id> = (V3<S>, V3<S>);

/// A unit twist of a base's motion subspace, as numbers: `(linear, angular)`.
pub type UnitTwist = ([f64; 3], [f64; 3]);

/// A body's constant mass properties as graph constants.
#[derive(Clone, Copy)]
pub(crate) struct MassProperties {
    mass: Id,
    first_moment: V3,
    inertia: M3,
    inertia_values: [[f64; 3]; 3],
}

impl MassProperties {
    fn of_root(g: &mut Graph, canon: &Canonical) -> MassProperties {
        let r = &canon.root;
        MassProperties {
            mass: g.constant(r.mass),
            first_moment: g.v_const(r.first_moment),
            inertia: r.inertia.map(|row| row.map(|x| g.constant(x))),
            inertia_values: r.inertia,
        }
    }

    /// Mass properties given as graph nodes (the looped emission's
    /// variables; `inertia_values`, read by the two-field pass only, zero).
    pub(crate) fn from_nodes(mass: Id, first_moment: V3, inertia: M3) -> MassProperties {
        MassProperties {
            mass,
            first_moment,
            inertia,
            inertia_values: [[0.0; 3]; 3],
        }
    }

    /// The unit parameter `k` ([`unit_parameter`]) as constants: the mass
    /// properties whose body force is column `k` of the body regressor.
    pub(crate) fn unit(g: &mut Graph, k: usize) -> MassProperties {
        let (m, h, inertia) = unit_parameter(k);
        MassProperties {
            mass: g.constant(m),
            first_moment: g.v_const(h),
            inertia: inertia.map(|row| row.map(|x| g.constant(x))),
            inertia_values: inertia,
        }
    }

    /// `(m, h, I)`.
    fn props(&self) -> MassProps {
        (self.mass, self.first_moment, self.inertia)
    }

    fn new(g: &mut Graph, body: &Body) -> MassProperties {
        MassProperties {
            mass: g.constant(body.mass),
            first_moment: g.v_const(body.first_moment),
            inertia: body.inertia.map(|row| row.map(|x| g.constant(x))),
            inertia_values: body.inertia,
        }
    }
}

/// `e_z · x` as a vector `[0, 0, x]`.
fn along_z<A: Algebra>(g: &mut A, x: A::S) -> V3<A::S> {
    let z = g.constant(0.0);
    [z, z, x]
}

/// `v × (x·e_z) = [v₁x, −v₀x, 0]`.
fn cross_z<A: Algebra>(g: &mut A, v: V3<A::S>, x: A::S) -> V3<A::S> {
    let z = along_z(g, x);
    vec3::cross(g, v, z)
}

/// The local transforms of every body (parent ← body) at the joint values.
fn transforms(g: &mut Graph, canon: &Canonical, jv: &JointValues) -> Vec<(M3, V3)> {
    canon
        .bodies
        .iter()
        .zip(&jv.pos)
        .map(|(b, &theta)| local_transform(g, b, theta))
        .collect()
}

/// Backward pass: per-body spatial forces `(f, n)` (body frame, about the body
/// origin) accumulated towards the root, projected on each joint axis and
/// summed per DoF.
fn project_forces<A: Algebra>(
    g: &mut A,
    canon: &Canonical,
    local: &[Transform<A::S>],
    forces: Vec<Force<A::S>>,
) -> Vec<A::S> {
    project_forces_to_root(g, canon, local, forces, false).0
}

/// [`project_forces`], and with `to_root` the sum of the root bodies'
/// forces moved to the base (root frame, about its origin; zero without).
fn project_forces_to_root<A: Algebra>(
    g: &mut A,
    canon: &Canonical,
    local: &[Transform<A::S>],
    mut forces: Vec<Force<A::S>>,
    to_root: bool,
) -> (Vec<A::S>, Force<A::S>) {
    let zero = g.constant(0.0);
    let mut root = ([zero; 3], [zero; 3]);
    let mut tau = vec![zero; canon.dof];
    for i in (0..canon.bodies.len()).rev() {
        let body = &canon.bodies[i];
        let (f, n) = forces[i];
        let along = match body.kind {
            JointKind::Prismatic => f[2],
            _ => n[2],
        };
        tau[body.dof] = g.linear(0.0, &[(tau[body.dof], 1.0), (along, body.multiplier)]);
        if let Some(p) = body.parent {
            let (fp, np) = force_to_parent(g, local[i], (f, n));
            let (pf, pn) = forces[p];
            forces[p] = (vec3::v_add(g, pf, fp), vec3::v_add(g, pn, np));
        } else if to_root {
            let (fp, np) = force_to_parent(g, local[i], (f, n));
            root = (vec3::v_add(g, root.0, fp), vec3::v_add(g, root.1, np));
        }
    }
    (tau, root)
}

/// A spatial force `(f, n)` about a body's origin, expressed in the parent
/// frame about the parent's origin, with `(R, t)` the body's transform:
/// `(R·f, R·n + t × R·f)`.
pub(crate) fn force_to_parent<A: Algebra>(
    g: &mut A,
    (r, t): Transform<A::S>,
    (f, n): Force<A::S>,
) -> Force<A::S> {
    let fp = vec3::m_v(g, &r, f);
    let np = vec3::m_v(g, &r, n);
    let moment = vec3::cross(g, t, fp);
    (fp, vec3::v_add(g, np, moment))
}

/// Inverse dynamics `τ = H(q)q̈ + C(q, q̇)q̇ + g(q)` by Newton–Euler; with
/// `with_gravity` false the gravity term is left out.
pub fn inverse_dynamics(
    g: &mut Graph,
    canon: &Canonical,
    jv: &JointValues,
    with_gravity: bool,
) -> Vec<Id> {
    let local = transforms(g, canon, jv);
    let pass = Pass {
        fields: Fields::One(&jv.vel),
        gravity: with_gravity,
        joint_acc: Some(&jv.acc),
        mass: None,
        root: None,
    };
    let forces = forward_forces(g, canon, &local, &pass);
    project_forces(g, canon, &local, forces)
}

/// The motion of a moving base in a Newton–Euler pass, in its own frame:
/// the angular velocities of the two fields (equal with one), its angular
/// acceleration and its origin's classical acceleration, gravity included
/// (`a − Rᵀg`).
#[derive(Clone, Copy, Debug)]
pub struct RootMotion {
    /// `ωᵘ`.
    pub wu: V3,
    /// `ωʷ`.
    pub ww: V3,
    /// `α`.
    pub al: V3,
    /// `a`.
    pub a: V3,
}

/// Inverse dynamics on a moving base: the joint torques and the wrench
/// `(f, n)` the base needs (base frame, about its origin), with the base in
/// the motion `root` and the joints at `jv`.
pub fn inverse_dynamics_on(
    g: &mut Graph,
    canon: &Canonical,
    jv: &JointValues,
    root: &RootMotion,
) -> (Vec<Id>, Force) {
    let local = transforms(g, canon, jv);
    let pass = Pass {
        fields: Fields::One(&jv.vel),
        gravity: false,
        joint_acc: Some(&jv.acc),
        mass: None,
        root: Some(root),
    };
    let forces = forward_forces(g, canon, &local, &pass);
    let (tau, children) = project_forces_to_root(g, canon, &local, forces, true);
    let own = root_force(g, canon, root);
    (tau, add_forces(g, children, own))
}

/// `a + b`.
fn add_forces(g: &mut Graph, a: Force, b: Force) -> Force {
    (g.v_add(a.0, b.0), g.v_add(a.1, b.1))
}

/// The base body's own Newton–Euler force in the motion `root`.
fn root_force(g: &mut Graph, canon: &Canonical, root: &RootMotion) -> Force {
    let mp = MassProperties::of_root(g, canon);
    let (u, p) = spin_matrix(g, root.al, root.wu, root.ww);
    body_force(g, &mp, root.wu, root.ww, root.al, root.a, (&u, &p))
}

/// The velocity fields of a Newton–Euler forward pass.
enum Fields<'a> {
    /// One field with these joint rates (per body): plain Newton–Euler, every
    /// velocity product `x ⊗ x`.
    One(&'a [Id]),
    /// Two fields (the Coriolis pass): `u` with these joint rates and body
    /// angular velocities, `w` with these joint rates; every velocity product
    /// is symmetrised to `xᵘ ⊗ yʷ + xʷ ⊗ yᵘ` (twice the polarisation, see
    /// [`coriolis_columns`]).
    Two {
        u_rate: &'a [Id],
        u_omega: &'a [V3],
        w_rate: &'a [Id],
    },
}

/// What a forward pass includes besides its velocity fields.
struct Pass<'a> {
    fields: Fields<'a>,
    /// The base accelerates at `−g` (otherwise it is at rest).
    gravity: bool,
    /// Joint accelerations per body (`None`: zero).
    joint_acc: Option<&'a [Id]>,
    /// Mass properties already on the graph (`None`: each body's are built
    /// when the pass reaches it).
    mass: Option<&'a [MassProperties]>,
    /// The motion of a moving base (`None`: the base is at rest, or
    /// accelerates at `−g` with `gravity`).
    root: Option<&'a RootMotion>,
}

/// The Coriolis term of a joint's rate in the body frame:
/// `ω × (q̇·e_z)` with one field, `ωᵘ × (q̇ʷ·e_z) + ωʷ × (q̇ᵘ·e_z)` with two.
fn joint_coriolis(g: &mut Graph, two: bool, (ru, rw): (V3, V3), (rate_u, rate_w): (Id, Id)) -> V3 {
    if two {
        let x = cross_z(g, ru, rate_w);
        let y = cross_z(g, rw, rate_u);
        g.v_add(x, y)
    } else {
        cross_z(g, rw, rate_u)
    }
}

/// The forward pass of Newton–Euler, root to leaves, in body frames: each
/// body's angular velocity `ωʷ`, angular acceleration `α`, origin
/// acceleration `a` and acceleration field `U` (see [`spin_matrix`]), and
/// from them its force (see [`body_force`]). Plain inverse dynamics is the
/// one-field pass; the Coriolis pass is the same with two fields.
fn forward_forces(
    g: &mut Graph,
    canon: &Canonical,
    local: &[(M3, V3)],
    pass: &Pass,
) -> Vec<(V3, V3)> {
    forward_pass(g, canon, local, pass, &mut |g, i, m| {
        let mp = match pass.mass {
            Some(mass) => mass[i],
            None => MassProperties::new(g, &canon.bodies[i]),
        };
        body_force(g, &mp, m.wu, m.ww, m.al, m.a, (&m.u, &m.p))
    })
}

/// The motion of one body in a forward pass, in its own frame: the angular
/// velocities of the two fields `ωᵘ`, `ωʷ` (equal with one field), the
/// angular acceleration `α`, the origin's acceleration `a`, and the
/// acceleration field `U` with the symmetric velocity products `p` it was
/// formed from (see [`spin_matrix`]).
#[derive(Clone, Copy)]
pub struct Motion {
    /// `ωᵘ`.
    pub wu: V3,
    /// `ωʷ`.
    pub ww: V3,
    /// `α`.
    pub al: V3,
    /// `a`.
    pub a: V3,
    /// `U`.
    pub u: M3,
    /// `p`.
    pub p: M3,
}

/// The forward pass of Newton–Euler, root to leaves, calling `body` on each
/// body's [`Motion`] as the pass reaches it and collecting what it returns:
/// the body forces for [`forward_forces`], the body regressors for
/// `crate::regressor`.
fn forward_pass<R>(
    g: &mut Graph,
    canon: &Canonical,
    local: &[(M3, V3)],
    pass: &Pass,
    body_out: &mut dyn FnMut(&mut Graph, usize, &Motion) -> R,
) -> Vec<R> {
    let n = canon.bodies.len();
    // (ωʷ, α, a, U) per body, body frame; the base accelerates at −g.
    let mut motion: Vec<(V3, V3, V3, M3)> = Vec::with_capacity(n);
    let zero = g.v_zero();
    let zero_m = [zero; 3];
    let base_acc = if pass.gravity {
        g.v_const(canon.gravity.map(|x| -x))
    } else {
        zero
    };
    let two = matches!(pass.fields, Fields::Two { .. });
    let (root_state, root_wu) = match pass.root {
        None => ((zero, zero, base_acc, zero_m), zero),
        Some(root) => {
            let (u, _) = spin_matrix(g, root.al, root.wu, root.ww);
            ((root.ww, root.al, root.a, u), root.wu)
        }
    };
    let mut forces = Vec::with_capacity(n);
    for (i, body) in canon.bodies.iter().enumerate() {
        let (r, t) = local[i];
        let (ww_p, al_p, a_p, u_p) = body.parent.map_or(root_state, |p| motion[p]);
        let (wu_p, rates) = match pass.fields {
            Fields::One(rate) => (ww_p, (rate[i], rate[i])),
            Fields::Two {
                u_rate,
                u_omega,
                w_rate,
            } => (
                body.parent.map_or(root_wu, |p| u_omega[p]),
                (u_rate[i], w_rate[i]),
            ),
        };
        let parent = Parent {
            wu: wu_p,
            ww: ww_p,
            al: al_p,
            a: a_p,
            u: u_p,
        };
        let acc = pass.joint_acc.map(|acc| acc[i]);
        let (ww, al, a) = joint_step(g, two, &parent, (r, t), body.kind, rates, acc);
        let wu = match pass.fields {
            Fields::One(_) => ww,
            Fields::Two { u_omega, .. } => u_omega[i],
        };
        let (u, p) = spin_matrix(g, al, wu, ww);
        motion.push((ww, al, a, u));
        let m = Motion {
            wu,
            ww,
            al,
            a,
            u,
            p,
        };
        forces.push(body_out(g, i, &m));
    }
    forces
}

/// What a body's forward Newton–Euler step reads of its parent, in the
/// parent's frame: the two fields' angular velocities, the angular
/// acceleration, the origin's acceleration and the acceleration field `U`.
#[derive(Clone, Copy, Debug)]
pub struct Parent {
    /// `ωᵘ`.
    pub wu: V3,
    /// `ωʷ`.
    pub ww: V3,
    /// `α`.
    pub al: V3,
    /// `a`.
    pub a: V3,
    /// `U`.
    pub u: M3,
}

/// One body's forward Newton–Euler step: from the parent's motion, the
/// body's transform `(R, t)` (parent ← body) and its joint's rates
/// `(q̇ᵘ, q̇ʷ)` and acceleration (`None`: zero), the body's `ωʷ`, `α` and
/// origin acceleration `a`, in its own frame. [`forward_pass`] takes it for
/// every body; the looped emission traces it once ([`crate::looped`]).
pub fn joint_step(
    g: &mut Graph,
    two: bool,
    parent: &Parent,
    (r, t): (M3, V3),
    kind: JointKind,
    rates: (Id, Id),
    acc: Option<Id>,
) -> (V3, V3, V3) {
    let ut = g.m_v(&parent.u, t);
    let at_origin = g.v_add(parent.a, ut);
    let ru = g.mt_v(&r, parent.wu);
    let rw = if two { g.mt_v(&r, parent.ww) } else { ru };
    let ral = g.mt_v(&r, parent.al);
    let mut a = g.mt_v(&r, at_origin);
    match kind {
        JointKind::Prismatic => {
            let cor = joint_coriolis(g, two, (ru, rw), rates);
            let cor = g.v_scale(2.0, cor);
            a = g.v_add(a, cor);
            if let Some(acc) = acc {
                let lin = along_z(g, acc);
                a = g.v_add(a, lin);
            }
            (rw, ral, a)
        }
        _ => {
            let spin = along_z(g, rates.1);
            let w = g.v_add(rw, spin);
            let cor = joint_coriolis(g, two, (ru, rw), rates);
            let al = match acc {
                Some(acc) => {
                    let acc = along_z(g, acc);
                    g.v_add(ral, acc)
                }
                None => ral,
            };
            (w, g.v_add(al, cor), a)
        }
    }
}

/// `U = [α]× + ½([ωᵘ]×[ωʷ]× + [ωʷ]×[ωᵘ]×)`, so that
/// `U·v = α × v + ½(ωᵘ × (ωʷ × v) + ωʷ × (ωᵘ × v))`: the acceleration field
/// of the body, formed once from six products and shared by the body's force
/// and its children's origin accelerations. Its symmetric part is
/// `½(ωᵘωʷᵀ + ωʷωᵘᵀ) − (ωᵘ·ωʷ)𝟙`.
pub(crate) fn spin_matrix(g: &mut Graph, al: V3, wu: V3, ww: V3) -> (M3, M3) {
    let mut p = [[g.constant(0.0); 3]; 3];
    for a in 0..3 {
        for b in a..3 {
            // With two fields, the Coriolis pass computes 2Γ (see
            // `coriolis_columns`): the products are not halved.
            let x = if wu == ww {
                g.mul(wu[a], wu[b])
            } else {
                let x = g.mul(wu[a], ww[b]);
                let y = g.mul(ww[a], wu[b]);
                g.add(x, y)
            };
            p[a][b] = x;
            p[b][a] = x;
        }
    }
    let diag = |g: &mut Graph, a: usize| {
        let (b, c) = ((a + 1) % 3, (a + 2) % 3);
        g.linear(0.0, &[(p[b][b], -1.0), (p[c][c], -1.0)])
    };
    let u = [
        [diag(g, 0), g.sub(p[0][1], al[2]), g.add(p[0][2], al[1])],
        [g.add(p[0][1], al[2]), diag(g, 1), g.sub(p[1][2], al[0])],
        [g.sub(p[0][2], al[1]), g.add(p[1][2], al[0]), diag(g, 2)],
    ];
    (u, p)
}

/// `½(ωᵘ × I ωʷ + ωʷ × I ωᵘ)` from the symmetric products `p_bd` of
/// [`spin_matrix`]: component `a` is `Σ_{b,d} (Σ_c ε_abc I_cd) p_bd`, a
/// combination of six products with constant coefficients.
fn gyroscopic_from_products(g: &mut Graph, inertia: &[[f64; 3]; 3], p: &M3) -> V3 {
    let eps = |a: usize, b: usize, c: usize| -> f64 {
        match (a, b, c) {
            (0, 1, 2) | (1, 2, 0) | (2, 0, 1) => 1.0,
            (0, 2, 1) | (2, 1, 0) | (1, 0, 2) => -1.0,
            _ => 0.0,
        }
    };
    [0, 1, 2].map(|a| {
        let mut terms = Vec::new();
        for b in 0..3 {
            for d in b..3 {
                let k =
                    |b: usize, d: usize| (0..3).map(|c| eps(a, b, c) * inertia[c][d]).sum::<f64>();
                let coefficient = if b == d { k(b, d) } else { k(b, d) + k(d, b) };
                terms.push((p[b][d], coefficient));
            }
        }
        g.linear(0.0, &terms)
    })
}

/// Newton–Euler force of one body, about its origin, with the
/// velocity-product terms symmetrised between `wu` and `ww` (equal for plain
/// inverse dynamics): `f = m·a + U·h` (see [`spin_matrix`]),
/// `n = I·α + ½(ωᵘ×(I·ωʷ) + ωʷ×(I·ωᵘ)) + h×a`.
pub(crate) fn body_force(
    g: &mut Graph,
    mp: &MassProperties,
    wu: V3,
    ww: V3,
    al: V3,
    a: V3,
    (u, p): (&M3, &M3),
) -> (V3, V3) {
    let h = mp.first_moment;
    let ma = g.v_mul(mp.mass, a);
    let uh = g.m_v(u, h);
    let f = g.v_add(ma, uh);
    let ial = g.m_v(&mp.inertia, al);
    // With one velocity field, I·ω and a cross product are cheaper than the
    // six-product form; with two (the Coriolis pass), the products are.
    let gyro = if wu == ww {
        let iw = g.m_v(&mp.inertia, wu);
        g.cross(wu, iw)
    } else {
        gyroscopic_from_products(g, &mp.inertia_values, p)
    };
    let ha = g.cross(h, a);
    let n0 = g.v_add(ial, gyro);
    let n = g.v_add(n0, ha);
    (f, n)
}

/// The Christoffel-consistent Coriolis matrix on a fixed base by the
/// polarisation, as columns: `C[:, k] = Γ(q̇, e_k)` (see the module
/// documentation), one two-field Newton–Euler pass per DoF. The pass
/// computes `2Γ` — symmetrised products `xᵘyʷ + xʷyᵘ` without the halves —
/// and halves each entry once at the end. Cheaper than
/// [`coriolis_matrix`] on short chains whose passes the simplifier thins
/// out (UR5: parallel axes), dearer on long chains, trees and moving bases.
fn coriolis_columns(g: &mut Graph, canon: &Canonical, jv: &JointValues) -> Vec<Vec<Id>> {
    let local = transforms(g, canon, jv);
    let wu = angular_velocities(g, canon, &local, &jv.vel);
    let mass: Vec<MassProperties> = canon
        .bodies
        .iter()
        .map(|b| MassProperties::new(g, b))
        .collect();
    (0..canon.dof)
        .map(|dof| {
            // Joint rates of w = e_dof: the multipliers of the joints driven by it.
            let rate: Vec<Id> = canon
                .bodies
                .iter()
                .map(|b| g.constant(if b.dof == dof { b.multiplier } else { 0.0 }))
                .collect();
            let pass = Pass {
                fields: Fields::Two {
                    u_rate: &jv.vel,
                    u_omega: &wu,
                    w_rate: &rate,
                },
                gravity: false,
                joint_acc: None,
                mass: Some(&mass),
                root: None,
            };
            let forces = forward_forces(g, canon, &local, &pass);
            project_forces(g, canon, &local, forces)
                .into_iter()
                .map(|x| g.scale(0.5, x))
                .collect()
        })
        .collect()
}

/// The operations of evaluating every node reachable from `roots` by the
/// rules of [`crate::cost`], before lowering (whose rewrites save a few
/// percent more, about alike on candidates of one function).
fn graph_cost(g: &Graph, roots: &[Id]) -> usize {
    let reachable = g.reachable(roots);
    g.nodes()
        .iter()
        .zip(reachable)
        .filter(|&(_, r)| r)
        .map(|(node, _)| match node {
            Node::Const(_) | Node::Var(_) | Node::Cos(_) => 0,
            Node::Sum { constant, terms } => {
                let coefficients: Vec<f64> = terms.iter().map(|&(_, c)| c.get()).collect();
                cost::sum(&coefficients, constant.get()).total()
            }
            Node::Prod(factors) => match factors[..] {
                [(_, -1)] => cost::RECIPROCAL.total(),
                _ => {
                    let n: i32 = factors.iter().map(|&(_, e)| e).sum();
                    cost::product(n as usize).total()
                }
            },
            Node::Sin(_) => cost::sin_cos(1).total(),
            Node::Sqrt(_) => cost::SQRT.total(),
            Node::Max(..) | Node::Min(..) => cost::MAX_MIN.total(),
        })
        .sum()
}

/// How [`coriolis_matrix`] books the row entries `C[d][a] = Sₐ·R_{d,a}`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Rows {
    /// Carry `R_{d,a}` up, adding `q̇ₐ Sₐ ×* P_d` at each step.
    Carried,
    /// Carry `Q_d = R_{d,d} + ν_d ×* P_d` up and add `Ṡₐ·P_d` at each
    /// ancestor (`Sₐ·R_{d,a} = Sₐ·Q_d + Ṡₐ·P_d`): nothing at a fixed base's
    /// first bodies, whose `Ṡ` is zero.
    Recovered,
}

/// The Christoffel-consistent Coriolis matrix, `nv × nv` by rows, as
/// [`coriolis_matrix`] computes it: on a fixed base the cheaper
/// ([`graph_cost`]) of its two bookkeepings when it saves a tenth of the
/// polarisation's column passes ([`coriolis_columns`], which agree to
/// rounding), else the passes; on a moving base [`Rows::Carried`] (the
/// recovered rows would pay `Ṡ·P` for every base column).
pub fn coriolis(
    g: &mut Graph,
    canon: &Canonical,
    jv: &JointValues,
    base: Option<(Twist, &[UnitTwist])>,
) -> Vec<Vec<Id>> {
    if base.is_some() {
        return coriolis_matrix(g, canon, jv, base, Rows::Carried);
    }
    let columns = coriolis_columns(g, canon, jv);
    let n = columns.len();
    let by_columns: Vec<Vec<Id>> = (0..n)
        .map(|i| columns.iter().map(|c| c[i]).collect())
        .collect();
    let candidates = [
        coriolis_matrix(g, canon, jv, None, Rows::Recovered),
        coriolis_matrix(g, canon, jv, None, Rows::Carried),
        by_columns,
    ];
    let costs: Vec<usize> = candidates
        .iter()
        .map(|c| graph_cost(g, &c.concat()))
        .collect();
    // The counts are before lowering's rewrites, which can swap close
    // candidates: the passes stay unless a bookkeeping is clearly cheaper.
    let by_columns_cost = costs[2] * 9 / 10;
    let best = (0..2)
        .filter(|&k| costs[k] < by_columns_cost)
        .min_by_key(|&k| costs[k])
        .unwrap_or(2);
    candidates[best].clone()
}

/// Mass properties `(m, h, I)` about a frame's origin (see [`mass`]).
pub(crate) type MassProps<S = Id> = (S, V3<S>, M3<S>);

/// The motion cross product of twists `(linear, angular)`:
/// `(v₁, ω₁) × (v₂, ω₂) = (ω₁ × v₂ + v₁ × ω₂, ω₁ × ω₂)`.
pub(crate) fn motion_cross<A: Algebra>(
    g: &mut A,
    (v1, w1): Twist<A::S>,
    (v2, w2): Twist<A::S>,
) -> Twist<A::S> {
    let a = vec3::cross(g, w1, v2);
    let b = vec3::cross(g, v1, w2);
    (vec3::v_add(g, a, b), vec3::cross(g, w1, w2))
}

/// The force cross product, the dual of [`motion_cross`]:
/// `(v, ω) ×* (f, n) = (ω × f, ω × n + v × f)`, so that
/// `F·(ν × m) = −(ν ×* F)·m` for every force `F` and twist `m`.
fn force_cross<A: Algebra>(g: &mut A, (v, w): Twist<A::S>, (f, n): Force<A::S>) -> Force<A::S> {
    let wf = vec3::cross(g, w, f);
    let wn = vec3::cross(g, w, n);
    let vf = vec3::cross(g, v, f);
    (wf, vec3::v_add(g, wn, vf))
}

/// The spatial inertia `(m, h, I)` applied to the twist `(l, a)`: the
/// momentum `(m l − h × a, h × l + I a)`.
pub(crate) fn momentum<A: Algebra>(
    g: &mut A,
    (m, h, inertia): MassProps<A::S>,
    (l, a): Twist<A::S>,
) -> Force<A::S> {
    let ml = vec3::v_mul(g, m, l);
    let ha = vec3::cross(g, h, a);
    let hl = vec3::cross(g, h, l);
    let ia = vec3::m_v(g, &inertia, a);
    (vec3::v_sub(g, ml, ha), vec3::v_add(g, hl, ia))
}

/// `a + b`, componentwise.
fn add_props<A: Algebra>(g: &mut A, a: MassProps<A::S>, b: MassProps<A::S>) -> MassProps<A::S> {
    let m = g.add(a.0, b.0);
    let h = vec3::v_add(g, a.1, b.1);
    let inertia = mass::symmetric_matrix(|r, c| g.add(a.2[r][c], b.2[r][c]));
    (m, h, inertia)
}

/// The unit twist `S` of a body's joint in its frame: `(0, e_z)` for a
/// revolute joint, `(e_z, 0)` for a prismatic one.
pub(crate) fn joint_axis<A: Algebra>(g: &mut A, kind: JointKind) -> Twist<A::S> {
    let zero = vec3::v_zero(g);
    let one = g.constant(1.0);
    let ez = along_z(g, one);
    match kind {
        JointKind::Prismatic => (ez, zero),
        _ => (zero, ez),
    }
}

/// `S·F` for a body's joint axis `S` ([`joint_axis`]): `n_z` for a
/// revolute joint, `f_z` for a prismatic one.
pub(crate) fn along_axis<S: Copy>(kind: JointKind, (f, n): Force<S>) -> S {
    match kind {
        JointKind::Prismatic => f[2],
        _ => n[2],
    }
}

/// `m·F = l·f + a·n` for a twist `m = (l, a)`.
fn pairing<A: Algebra>(g: &mut A, (l, a): Twist<A::S>, (f, n): Force<A::S>) -> A::S {
    g.dot(
        &[l[0], l[1], l[2], a[0], a[1], a[2]],
        &[f[0], f[1], f[2], n[0], n[1], n[2]],
    )
}

/// `S·F` for a unit twist `S` given as numbers.
fn along_unit(g: &mut Graph, (l, a): UnitTwist, (f, n): Force) -> Id {
    let terms: Vec<(Id, f64)> = (0..3)
        .flat_map(|k| [(f[k], l[k]), (n[k], a[k])])
        .filter(|&(_, c)| c != 0.0)
        .collect();
    g.linear(0.0, &terms)
}

/// A twist `(v, ω)` of a body in its parent's frame at the parent's origin,
/// for the body's transform `(R, t)` (parent ← body): `(R v + t × R ω, R ω)`.
pub(crate) fn twist_to_parent<A: Algebra>(
    g: &mut A,
    (r, t): Transform<A::S>,
    (v, w): Twist<A::S>,
) -> Twist<A::S> {
    let rw = vec3::m_v(g, &r, w);
    let rv = vec3::m_v(g, &r, v);
    let lever = vec3::cross(g, t, rw);
    (vec3::v_add(g, rv, lever), rw)
}

/// A twist of the parent `(v, ω)` in the frame of a body with transform
/// `(R, t)` (parent ← body): `(Rᵀ(v + ω × t), Rᵀω)`.
fn twist_to_child<A: Algebra>(
    g: &mut A,
    (r, t): Transform<A::S>,
    (v, w): Twist<A::S>,
) -> Twist<A::S> {
    let lever = vec3::cross(g, w, t);
    let at_origin = vec3::v_add(g, v, lever);
    (vec3::mt_v(g, &r, at_origin), vec3::mt_v(g, &r, w))
}

/// The rate of mass properties `(m, h, I)` fixed in a body, in the body's
/// frame, when its joint moves at `rate` and the parent is held still:
/// turning at `ω = rate·e_z`, `(0, ω × h, [ω]×I − I[ω]×)`; sliding at
/// `u = rate·e_z`, `(0, m u, 2(u·h)𝟙 − u hᵀ − h uᵀ)`. Moved into the parent
/// frame by [`mass::shift_mass_properties`] (which is linear in `(m, h, I)`)
/// it is `∂/∂θ` of the moved properties times `rate`.
fn joint_rate<A: Algebra>(
    g: &mut A,
    kind: JointKind,
    (m, h, inertia): MassProps<A::S>,
    rate: A::S,
) -> MassProps<A::S> {
    let zero = g.constant(0.0);
    let x = along_z(g, rate);
    match kind {
        JointKind::Prismatic => {
            let ux = g.mul(m, rate);
            let uh = g.mul(rate, h[2]);
            let j = mass::symmetric_matrix(|r, c| {
                let diag = if r == c { 2.0 } else { 0.0 };
                let a = g.mul(x[r], h[c]);
                let b = g.mul(h[r], x[c]);
                g.linear(0.0, &[(uh, diag), (a, -1.0), (b, -1.0)])
            });
            (zero, along_z(g, ux), j)
        }
        _ => {
            let wh = vec3::cross(g, x, h);
            // W = [ω]×I (column c: ω × I e_c); [ω]×I − I[ω]× = W + Wᵀ.
            let w: [V3<A::S>; 3] =
                std::array::from_fn(|c| vec3::cross(g, x, vec3::column(&inertia, c)));
            let k = mass::symmetric_matrix(|r, c| g.add(w[c][r], w[r][c]));
            (zero, wh, k)
        }
    }
}

/// The Christoffel-consistent Coriolis matrix (Pinocchio's
/// `computeCoriolisMatrix`), `nv × nv` by rows: on a fixed base (`base`
/// `None`) the DoFs'; on a base turning at `ν` (base frame) with these unit
/// twists, the base's velocity coordinates first.
///
/// With `Jₖ` the body Jacobian of body `k` (its columns the joint axes
/// `Sⱼ` of its ancestors, in a common frame) and
/// `Bₖ = ½(νₖ×* Iₖ − Iₖ νₖ× + (Iₖνₖ)×̄)` (`(F ×̄) m = m ×* F`),
/// `C = Σₖ Jₖᵀ(Bₖ Jₖ + Iₖ J̇ₖ)`, and `J̇ₖ`'s column `j` is `Ṡⱼ = νⱼ × Sⱼ`
/// (the axis is fixed in body `j`). Entry `(a, d)` only sums the bodies
/// below both, so it is zero unless one of `a`, `d` is an ancestor of the
/// other; for `a` an ancestor of (or) `d`,
///
/// * `C[a][d] = Sₐ·F_d`, `F_d = I_d^c Ṡ_d + B_d^c S_d`,
/// * `C[d][a] = Sₐ·R_{d,a}`, `R_{d,a} = (B_d^c)ᵀ S_d − νₐ ×* P_d`,
///   `P_d = I_d^c S_d`,
///
/// with `I^c`, `B^c` the sums over the subtree of `d` (Echeandia and
/// Wensing's O(nd) algorithm, by which Pinocchio's runs). The composite
/// `B^c` is never formed: with `h_d^c = Σₖ Iₖνₖ` the subtree's momentum and
/// `İ_d^c` the rate of its composite inertia in the frame of `d` (summed
/// from [`joint_rate`] up the tree),
/// `B^c S = ½(ν_d ×* P_d − I^c Ṡ_d + İ^c S + S ×* h^c)` and
/// `(B^c)ᵀ S = ½(ν_d ×* P_d − I^c Ṡ_d + İ^c S − S ×* h^c)`, so, with
/// `E_d = I^c Ṡ_d + ν_d ×* P_d + S_d ×* h^c` and `B_d = İ^c S_d`,
///
/// `2F_d = E_d + B_d`, `2R_{d,d} = B_d − E_d`, `C[d][d] = ½ S_d·B_d`.
///
/// Going up from `a` to its parent, the three forces `F_d`, `P_d`,
/// `R_{d,a}` move as forces and `R` gains `q̇ₐ Sₐ ×* P_d`
/// (`νₐ − ν_parent = q̇ₐ Sₐ`); in each body's own frame `Sₐ = e_z` picks a
/// component. That is three force transforms per ancestor pair and a
/// fixed amount of work per body. On a moving base the base is the root
/// body, `S` its unit twists, `Ṡ = ν × S`: the base block is `Sₖ'·F_k` of
/// the whole robot's composites. Mimic joints: the body-level matrix
/// projected through the constant multipliers, `Gᵀ C G`.
fn coriolis_matrix(
    g: &mut Graph,
    canon: &Canonical,
    jv: &JointValues,
    base: Option<(Twist, &[UnitTwist])>,
    rows: Rows,
) -> Vec<Vec<Id>> {
    let local = transforms(g, canon, jv);
    let bodies = &canon.bodies;
    let n = bodies.len();
    let zero = g.constant(0.0);
    let zero_v = [zero; 3];
    let zero_props: MassProps = (zero, zero_v, [zero_v; 3]);
    let (nu, columns) = base.unwrap_or(((zero_v, zero_v), &[]));
    let moving = base.is_some();
    let nb = columns.len();
    let nv = nb + canon.dof;
    // Body twists, root to leaves.
    let mut twist: Vec<Twist> = Vec::with_capacity(n);
    for (i, body) in bodies.iter().enumerate() {
        let parent = body.parent.map_or(nu, |p| twist[p]);
        twist.push(body_twist(g, local[i], parent, body.kind, jv.vel[i]));
    }
    // Composites, leaves to root: inertia I^c, its rate İ^c (own frame) and
    // the momentum h^c; on a moving base also the whole robot's.
    let mut inertia: Vec<MassProps> = bodies
        .iter()
        .map(|b| MassProperties::new(g, b).props())
        .collect();
    let mut momenta: Vec<Force> = (0..n).map(|i| momentum(g, inertia[i], twist[i])).collect();
    let mut rates: Vec<MassProps> = vec![zero_props; n];
    let root_props = MassProperties::of_root(g, canon).props();
    let mut total = (root_props, momentum(g, root_props, nu), zero_props);
    for i in (0..n).rev() {
        let body = &bodies[i];
        if body.parent.is_none() && !moving {
            continue;
        }
        let (moved, moved_rate, moved_momentum) = composite_to_parent(
            g,
            body.kind,
            (inertia[i], rates[i], momenta[i]),
            local[i],
            jv.vel[i],
        );
        let (ic, hc, rc) = match body.parent {
            Some(p) => (&mut inertia[p], &mut momenta[p], &mut rates[p]),
            None => (&mut total.0, &mut total.1, &mut total.2),
        };
        *ic = add_props(g, *ic, moved);
        *hc = add_forces(g, *hc, moved_momentum);
        *rc = add_props(g, *rc, moved_rate);
    }
    // The doubled terms of every entry, summed once at the end.
    let mut terms: Vec<Vec<Vec<(Id, f64)>>> = vec![vec![Vec::new(); nv]; nv];
    // Each body's axis rate `Ṡ = ν × S`, own frame.
    let axis_rates: Vec<Twist> = (0..n)
        .map(|i| {
            let s = joint_axis(g, bodies[i].kind);
            motion_cross(g, twist[i], s)
        })
        .collect();
    let r_form = rows == Rows::Carried;
    for d in 0..n {
        let body = &bodies[d];
        let s = joint_axis(g, body.kind);
        let [mut f2, mut p, q2, r2, b] =
            pair_forces(g, (inertia[d], rates[d], momenta[d]), twist[d], s);
        let mut x2 = if r_form { r2 } else { q2 };
        let row = nb + body.dof;
        let md = body.multiplier;
        terms[row][row].push((along_axis(body.kind, b), 0.5 * md * md));
        let mut a = d;
        loop {
            let here = &bodies[a];
            if here.parent.is_none() && !moving {
                break;
            }
            let rate = r_form.then_some(jv.vel[a]);
            [f2, x2, p] = climb(g, here.kind, local[a], rate, [f2, x2, p]);
            match here.parent {
                Some(up) => {
                    let other = &bodies[up];
                    let (col, c) = (nb + other.dof, md * other.multiplier);
                    terms[col][row].push((along_axis(other.kind, f2), 0.5 * c));
                    terms[row][col].push((along_axis(other.kind, x2), 0.5 * c));
                    if !r_form {
                        terms[row][col].push((pairing(g, axis_rates[up], p), c));
                    }
                    a = up;
                }
                None => {
                    for (k, &unit) in columns.iter().enumerate() {
                        let x = along_unit(g, unit, f2);
                        terms[k][row].push((x, 0.5 * md));
                        let y = along_unit(g, unit, x2);
                        terms[row][k].push((y, 0.5 * md));
                        if !r_form {
                            let u = (g.v_const(unit.0), g.v_const(unit.1));
                            let rate = motion_cross(g, nu, u);
                            terms[row][k].push((pairing(g, rate, p), md));
                        }
                    }
                    break;
                }
            }
        }
    }
    let (ic, hc, rc) = total;
    for (k, &(l, ang)) in columns.iter().enumerate() {
        let s = (g.v_const(l), g.v_const(ang));
        let [f2, ..] = pair_forces(g, (ic, rc, hc), nu, s);
        for (k2, &unit) in columns.iter().enumerate() {
            let x = along_unit(g, unit, f2);
            terms[k2][k].push((x, 0.5));
        }
    }
    terms
        .into_iter()
        .map(|row| row.into_iter().map(|t| g.linear(0.0, &t)).collect())
        .collect()
}

/// A body's twist from its parent's, its transform and its joint's rate:
/// the parent's moved into its frame ([`twist_to_child`]) plus `rate·S`.
pub(crate) fn body_twist(
    g: &mut Graph,
    local: (M3, V3),
    parent: Twist,
    kind: JointKind,
    rate: Id,
) -> Twist {
    let (mut v, mut w) = twist_to_child(g, local, parent);
    let rate = along_z(g, rate);
    match kind {
        JointKind::Prismatic => v = g.v_add(v, rate),
        _ => w = g.v_add(w, rate),
    }
    (v, w)
}

/// A body's composites for [`coriolis_matrix`] — inertia `I^c`, its rate
/// `İ^c` (without the body's own joint) and momentum `h^c`, own frame — as
/// they add into its parent's: moved by the body's transform, the rate
/// with the joint's turning ([`joint_rate`]) added first.
pub(crate) fn composite_to_parent(
    g: &mut Graph,
    kind: JointKind,
    (inertia, rate, momentum): (MassProps, MassProps, Force),
    (r, t): (M3, V3),
    joint_rate_value: Id,
) -> (MassProps, MassProps, Force) {
    let moved = mass::shift_mass_properties(g, inertia, (&r, t));
    let turning = joint_rate(g, kind, inertia, joint_rate_value);
    let seen = add_props(g, rate, turning);
    let moved_rate = mass::shift_mass_properties(g, seen, (&r, t));
    let moved_momentum = force_to_parent(g, (r, t), momentum);
    (moved, moved_rate, moved_momentum)
}

/// One step up the tree of [`coriolis_matrix`]'s forces `[2F, X, P]` from
/// body `a` (joint `kind`, transform `local`) to its parent: with the
/// carried rows (`rate` the joint's, `Some`), `X` first gains
/// `2 q̇ₐ Sₐ ×* P`; then the three move as forces.
pub(crate) fn climb(
    g: &mut Graph,
    kind: JointKind,
    local: (M3, V3),
    rate: Option<Id>,
    [f2, mut x2, p]: [Force; 3],
) -> [Force; 3] {
    if let Some(rate) = rate {
        let axis = joint_axis(g, kind);
        let sp = force_cross(g, axis, p);
        let twice = g.scale(2.0, rate);
        let gained = (g.v_mul(twice, sp.0), g.v_mul(twice, sp.1));
        x2 = add_forces(g, x2, gained);
    }
    [
        force_to_parent(g, local, f2),
        force_to_parent(g, local, x2),
        force_to_parent(g, local, p),
    ]
}

/// The forces `[2F, P, 2Q, B]` of [`coriolis_matrix`] for an axis `s` of a
/// body moving at `twist`, from its subtree's composites `(I^c, İ^c, h^c)`
/// in its frame: `P = I^c s`, `B = İ^c s`, `ṡ = ν × s` and
/// `2F = B + I^c ṡ + ν ×* P + s ×* h^c`, `2Q = B − I^c ṡ + ν ×* P − s ×* h^c`.
pub(crate) fn pair_forces(
    g: &mut Graph,
    (ic, rate, hc): (MassProps, MassProps, Force),
    twist: Twist,
    s: Twist,
) -> [Force; 5] {
    let sd = motion_cross(g, twist, s);
    let p = momentum(g, ic, s);
    let e0 = momentum(g, ic, sd);
    let e1 = force_cross(g, twist, p);
    let e2 = force_cross(g, s, hc);
    let b = momentum(g, rate, s);
    // u ± w with u = B + ν ×* P, w = I^c ṡ + s ×* h^c.
    let u = add_forces(g, b, e1);
    let w = add_forces(g, e0, e2);
    let f2 = add_forces(g, u, w);
    let q2 = (g.v_sub(u.0, w.0), g.v_sub(u.1, w.1));
    let r2 = (g.v_sub(b.0, e1.0), g.v_sub(b.1, e1.1));
    let r2 = (g.v_sub(r2.0, w.0), g.v_sub(r2.1, w.1));
    [f2, p, q2, r2, b]
}

/// The angular velocity of every body (body frame) at the joint rates `rate`.
fn angular_velocities(
    g: &mut Graph,
    canon: &Canonical,
    local: &[(M3, V3)],
    rate: &[Id],
) -> Vec<V3> {
    let zero = g.v_zero();
    angular_velocities_from(g, canon, local, rate, zero)
}

/// [`angular_velocities`] with the base turning at `root` (its frame).
fn angular_velocities_from(
    g: &mut Graph,
    canon: &Canonical,
    local: &[(M3, V3)],
    rate: &[Id],
    root: V3,
) -> Vec<V3> {
    let zero = root;
    let mut w: Vec<V3> = Vec::with_capacity(canon.bodies.len());
    for (i, body) in canon.bodies.iter().enumerate() {
        let (r, _) = local[i];
        let w_p = body.parent.map_or(zero, |p| w[p]);
        w.push(angular_step(g, &r, w_p, body.kind, rate[i]));
    }
    w
}

/// One body's angular velocity (its frame) from its parent's `w_p`, its
/// rotation `r` (parent ← body) and its joint's rate: `Rᵀ w_p`, plus the
/// rate about `z` for a revolute joint ([`angular_velocities`] per body;
/// the looped Slotine–Li regressor traces it).
pub(crate) fn angular_step(g: &mut Graph, r: &M3, w_p: V3, kind: JointKind, rate: Id) -> V3 {
    let rw = g.mt_v(r, w_p);
    match kind {
        JointKind::Prismatic => rw,
        _ => {
            let spin = along_z(g, rate);
            g.v_add(rw, spin)
        }
    }
}

/// The number of inertial parameters of a body: `m`, `m c` (3) and the
/// rotational inertia about the origin (6), in [`BODY_PARAMETERS`] order.
pub const PARAMETERS_PER_BODY: usize = 10;

/// The inertial parameters of a body in Pinocchio's order (inertia about
/// the body origin, packed lower-triangular).
pub const BODY_PARAMETERS: [&str; PARAMETERS_PER_BODY] = [
    "m", "mc_x", "mc_y", "mc_z", "I_xx", "I_xy", "I_yy", "I_xz", "I_yz", "I_zz",
];

/// The index pairs of the packed inertia parameters `I_xx, I_xy, I_yy,
/// I_xz, I_yz, I_zz` (parameters 4..10).
pub const INERTIA_PACKING: [(usize, usize); 6] = [(0, 0), (0, 1), (1, 1), (0, 2), (1, 2), (2, 2)];

/// The mass properties `(m, h, I)` of the unit parameter `k` (see
/// [`BODY_PARAMETERS`]): all zero but that one (both entries of an
/// off-diagonal inertia).
pub fn unit_parameter(k: usize) -> (f64, [f64; 3], [[f64; 3]; 3]) {
    let mut m = 0.0;
    let mut h = [0.0; 3];
    let mut inertia = [[0.0; 3]; 3];
    match k {
        0 => m = 1.0,
        1..=3 => h[k - 1] = 1.0,
        _ => {
            let (a, b) = INERTIA_PACKING[k - 4];
            inertia[a][b] = 1.0;
            inertia[b][a] = 1.0;
        }
    }
    (m, h, inertia)
}

/// What a regressor pass runs on: the joint values, and for the Slotine–Li
/// regressor the rates of the second velocity field.
pub enum RegressorPass<'a> {
    /// `Y(q, q̇, q̈)`: Newton–Euler at `jv` with gravity, `τ = Y π`.
    Plain(&'a JointValues),
    /// `Y(q, q̇, q̇_r, q̈_r)` with `Y π = H q̈_r + C(q, q̇) q̇_r + g` (`C` the
    /// Christoffel-consistent Coriolis matrix): `jv` holds `q`, `q̇_r`, `q̈_r`
    /// and `rate` the per-body joint rates of `q̇`.
    Adaptive {
        /// `q`, `q̇_r`, `q̈_r` per body.
        jv: &'a JointValues,
        /// `q̇` per body.
        rate: &'a [Id],
    },
}

/// The body regressors of a Newton–Euler pass: per body, the spatial force
/// `(f, n)` (body frame, about the origin) of each unit inertial parameter
/// ([`unit_parameter`], canonical body frame), with the local transforms
/// the forces are moved to the root by.
///
/// The Slotine–Li pass is the Coriolis pass of [`coriolis_columns`] with
/// `u = q̇/2`, `w = q̇_r`: its symmetrised products `xᵘyʷ + xʷyᵘ` are then
/// exactly the polarisation `Γ(q̇, q̇_r) = C(q, q̇) q̇_r`.
pub fn body_regressors(
    g: &mut Graph,
    canon: &Canonical,
    pass: &RegressorPass,
) -> (Vec<(M3, V3)>, Vec<[Force; PARAMETERS_PER_BODY]>) {
    let jv = match pass {
        RegressorPass::Plain(jv) | RegressorPass::Adaptive { jv, .. } => *jv,
    };
    let local = transforms(g, canon, jv);
    let half: Vec<Id>;
    let omega: Vec<V3>;
    let fields = match pass {
        RegressorPass::Plain(jv) => Fields::One(&jv.vel),
        RegressorPass::Adaptive { jv, rate } => {
            half = rate.iter().map(|&x| g.scale(0.5, x)).collect();
            omega = angular_velocities(g, canon, &local, &half);
            Fields::Two {
                u_rate: &half,
                u_omega: &omega,
                w_rate: &jv.vel,
            }
        }
    };
    let pass = Pass {
        fields,
        gravity: true,
        joint_acc: Some(&jv.acc),
        mass: None,
        root: None,
    };
    let units: Vec<MassProperties> = (0..PARAMETERS_PER_BODY)
        .map(|k| MassProperties::unit(g, k))
        .collect();
    let columns = forward_pass(g, canon, &local, &pass, &mut |g, _, m| {
        std::array::from_fn(|k| body_force(g, &units[k], m.wu, m.ww, m.al, m.a, (&m.u, &m.p)))
    });
    (local, columns)
}

/// The joint-space mass matrix by the composite-rigid-body algorithm
/// (full symmetric, row-major by DoF).
pub fn mass_matrix(g: &mut Graph, canon: &Canonical, jv: &JointValues) -> Vec<Vec<Id>> {
    crba(g, canon, jv, false).joints
}

/// What the composite-rigid-body algorithm gives: the joint block of `H`
/// and, for a moving base, the base's side of it.
pub struct Crba {
    /// `H` between the joint DoFs.
    pub joints: Vec<Vec<Id>>,
    /// Per DoF, the spatial momentum `(f, n)` at the base (root frame, about
    /// its origin) of the whole tree at a unit rate of that DoF: the base
    /// rows of `H`'s column, before the base's subspace selects them.
    pub root_columns: Vec<Force>,
    /// The composite mass properties `(m, h, I)` of everything, the base
    /// body included, in the root frame.
    pub total: (Id, V3, M3),
}

/// The composite-rigid-body algorithm; with `to_root`, also the base's side
/// ([`Crba::root_columns`], [`Crba::total`]; zero without).
pub fn crba(g: &mut Graph, canon: &Canonical, jv: &JointValues, to_root: bool) -> Crba {
    let local = transforms(g, canon, jv);
    let n = canon.bodies.len();
    // Composite (m, h, I) of each subtree in its root body's frame.
    let mut composite: Vec<(Id, V3, M3)> = canon
        .bodies
        .iter()
        .map(|b| {
            let mp = MassProperties::new(g, b);
            (mp.mass, mp.first_moment, mp.inertia)
        })
        .collect();
    for i in (0..n).rev() {
        if let Some(p) = canon.bodies[i].parent {
            let (r, t) = local[i];
            let moved = mass::shift_mass_properties(g, composite[i], (&r, t));
            let (pm, ph, pi) = composite[p];
            let m = g.add(pm, moved.0);
            let h = g.v_add(ph, moved.1);
            let inertia = mass::symmetric_matrix(|r, c| g.add(pi[r][c], moved.2[r][c]));
            composite[p] = (m, h, inertia);
        }
    }
    let zero = g.constant(0.0);
    let one = g.constant(1.0);
    let zero_v = [zero; 3];
    let mut total = (zero, zero_v, [zero_v; 3]);
    if to_root {
        let r = MassProperties::of_root(g, canon);
        total = (r.mass, r.first_moment, r.inertia);
        for i in 0..n {
            if canon.bodies[i].parent.is_none() {
                let (r, t) = local[i];
                let moved = mass::shift_mass_properties(g, composite[i], (&r, t));
                let m = g.add(total.0, moved.0);
                let h = g.v_add(total.1, moved.1);
                let inertia = mass::symmetric_matrix(|r, c| g.add(total.2[r][c], moved.2[r][c]));
                total = (m, h, inertia);
            }
        }
    }
    let mut root_columns = vec![(zero_v, zero_v); canon.dof];
    let mut h = vec![vec![zero; canon.dof]; canon.dof];
    for i in 0..n {
        let body = &canon.bodies[i];
        let (m, hc, ic) = composite[i];
        // Spatial momentum of the composite body for a unit joint rate.
        let (mut f, mut nm) = match body.kind {
            JointKind::Prismatic => {
                let f = along_z(g, m);
                let ez = along_z(g, one);
                (f, g.cross(hc, ez))
            }
            _ => {
                let ez = along_z(g, one);
                (g.cross(ez, hc), Graph::column(&ic, 2))
            }
        };
        let mut j = Some(i);
        while let Some(k) = j {
            let other = &canon.bodies[k];
            let along = match other.kind {
                JointKind::Prismatic => f[2],
                _ => nm[2],
            };
            let weighted = g.scale(body.multiplier * other.multiplier, along);
            let (a, b) = (body.dof, other.dof);
            h[a][b] = g.add(h[a][b], weighted);
            if k != i {
                h[b][a] = g.add(h[b][a], weighted);
            }
            if let Some(p) = other.parent {
                (f, nm) = force_to_parent(g, local[k], (f, nm));
                j = Some(p);
            } else {
                if to_root {
                    let (fr, nr) = force_to_parent(g, local[k], (f, nm));
                    let (fr, nr) = (
                        g.v_scale(body.multiplier, fr),
                        g.v_scale(body.multiplier, nr),
                    );
                    let (cf, cn) = root_columns[body.dof];
                    root_columns[body.dof] = (g.v_add(cf, fr), g.v_add(cn, nr));
                }
                j = None;
            }
        }
    }
    Crba {
        joints: h,
        root_columns,
        total,
    }
}

/// Kinetic energy `T = Σᵢ ½ mᵢ vᵢ·vᵢ + vᵢ·(ωᵢ × hᵢ) + ½ ωᵢᵀ Iᵢ ωᵢ` from
/// the body velocities `(ωᵢ, vᵢ)` of a forward recursion in body frames (a
/// linear number of operations, where `½ q̇ᵀ H q̇` takes `n²`). The grouped
/// parameters leave `T` unchanged: what grouping moves has the same kinetic
/// energy on the parent, and what reaches the base does not move.
pub fn kinetic_energy(g: &mut Graph, canon: &Canonical, jv: &JointValues) -> Id {
    kinetic_energy_from(g, canon, jv, None)
}

/// [`kinetic_energy`] on a base moving at `root = (ω, v)` (its frame; `v`
/// the velocity of its origin), the base body's own energy included.
pub fn kinetic_energy_from(
    g: &mut Graph,
    canon: &Canonical,
    jv: &JointValues,
    root: Option<(V3, V3)>,
) -> Id {
    let local = transforms(g, canon, jv);
    let zero = g.v_zero();
    let mut velocity: Vec<(V3, V3)> = Vec::with_capacity(canon.bodies.len());
    let mut terms = Vec::new();
    let start = root.unwrap_or((zero, zero));
    if let Some((w, v)) = root {
        let mp = MassProperties::of_root(g, canon);
        body_energy(g, &mp, (w, v), &mut terms);
    }
    for (i, body) in canon.bodies.iter().enumerate() {
        let (r, t) = local[i];
        let (w_p, v_p) = body.parent.map_or(start, |p| velocity[p]);
        let lever = g.cross(w_p, t);
        let at_origin = g.v_add(v_p, lever);
        let mut w = g.mt_v(&r, w_p);
        let mut v = g.mt_v(&r, at_origin);
        let rate = along_z(g, jv.vel[i]);
        match body.kind {
            JointKind::Prismatic => v = g.v_add(v, rate),
            _ => w = g.v_add(w, rate),
        }
        velocity.push((w, v));
        let mp = MassProperties::new(g, body);
        body_energy(g, &mp, (w, v), &mut terms);
    }
    g.linear(0.0, &terms)
}

/// The terms of `½ m v·v + v·(ω × h) + ½ ωᵀ I ω`, pushed onto `terms`.
fn body_energy(g: &mut Graph, mp: &MassProperties, (w, v): (V3, V3), terms: &mut Vec<(Id, f64)>) {
    let vv = g.v_dot(v, v);
    terms.push((g.mul(mp.mass, vv), 0.5));
    let wh = g.cross(w, mp.first_moment);
    terms.push((g.v_dot(v, wh), 1.0));
    let iw = g.m_v(&mp.inertia, w);
    terms.push((g.v_dot(w, iw), 0.5));
}

/// Potential energy `U = −Σ gᵀ (mᵢ pᵢ + Rᵢ hᵢ)` of every body's own mass
/// (not the grouped parameters, which leave `∂U/∂q` but not `U` unchanged),
/// with `(Rᵢ, pᵢ)` the body's world pose; zero for masses at the root origin.
pub fn potential_energy(g: &mut Graph, canon: &Canonical, jv: &JointValues) -> Id {
    let all = vec![true; canon.bodies.len()];
    let poses = crate::kinematics::body_poses(g, canon, jv, &all);
    let gravity = g.v_const(canon.gravity);
    let mut terms = Vec::new();
    for (body, pose) in canon.bodies.iter().zip(&poses) {
        let Some((r, p)) = pose else { continue };
        if body.own_mass == 0.0 && body.own_first_moment == [0.0; 3] {
            continue;
        }
        let h = g.v_const(body.own_first_moment);
        let rh = g.m_v(r, h);
        let mp = g.v_scale(body.own_mass, *p);
        let moment = g.v_add(mp, rh);
        terms.push((g.v_dot(gravity, moment), -1.0));
    }
    g.linear(0.0, &terms)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::F64;
    use crate::expr::Var;
    use kinodyn_model::Model;

    fn twist(x: [f64; 6]) -> Twist<f64> {
        ([x[0], x[1], x[2]], [x[3], x[4], x[5]])
    }

    /// `F·(ν × m) = −(ν ×* F)·m`: the force cross product is the dual of
    /// the motion one, which the row entries `Sₐ·Q + Ṡₐ·P` rely on.
    #[test]
    fn force_cross_is_dual_to_motion_cross() {
        let nu = twist([0.3, -1.2, 0.7, 0.25, 0.5, -0.9]);
        let m = twist([-0.4, 0.8, 0.15, 1.1, -0.3, 0.6]);
        let f = twist([0.9, 0.2, -0.5, -0.7, 0.35, 1.3]);
        let lhs = pairing(&mut F64, motion_cross(&mut F64, nu, m), f);
        let rhs = -pairing(&mut F64, m, force_cross(&mut F64, nu, f));
        assert!((lhs - rhs).abs() < 1e-15, "{lhs} vs {rhs}");
    }

    /// [`joint_rate`] moved into the parent frame is the derivative of the
    /// moved mass properties along the joint (central differences).
    #[test]
    fn joint_rate_is_the_derivative_of_the_moved_properties() {
        let props: MassProps<f64> = (
            1.7,
            [0.05, -0.02, 0.11],
            [[0.4, 0.01, -0.02], [0.01, 0.3, 0.03], [-0.02, 0.03, 0.2]],
        );
        let (s, c) = 0.4f64.sin_cos();
        let r0 = [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]];
        let t0 = [0.3, -0.125, 0.07];
        let theta = 0.7;
        let placed = |kind: JointKind, x: f64| -> Transform<f64> {
            match kind {
                JointKind::Prismatic => {
                    let axis = vec3::column(&r0, 2);
                    let shift = vec3::v_scale(&mut F64, x, axis);
                    (r0, vec3::v_add(&mut F64, t0, shift))
                }
                _ => {
                    let rz = vec3::rot_z(&mut F64, x);
                    (vec3::m_m(&mut F64, &r0, &rz), t0)
                }
            }
        };
        for kind in [JointKind::Revolute, JointKind::Prismatic] {
            let h = 1e-6;
            let at = |x: f64| {
                let (r, t) = placed(kind, x);
                mass::shift_mass_properties(&mut F64, props, (&r, t))
            };
            let (plus, minus) = (at(theta + h), at(theta - h));
            let rate = joint_rate(&mut F64, kind, props, 1.0);
            let (r, t) = placed(kind, theta);
            let moved = mass::shift_mass_properties(&mut F64, rate, (&r, t));
            assert!(moved.0 == 0.0);
            for a in 0..3 {
                let fd = (plus.1[a] - minus.1[a]) / (2.0 * h);
                assert!((moved.1[a] - fd).abs() < 1e-9, "{kind:?} h[{a}]");
                for b in 0..3 {
                    let fd = (plus.2[a][b] - minus.2[a][b]) / (2.0 * h);
                    assert!((moved.2[a][b] - fd).abs() < 1e-9, "{kind:?} I[{a}][{b}]");
                }
            }
        }
    }

    /// A robot's state as graph inputs: `q`, `q̇` and a base twist.
    struct Inputs {
        g: Graph,
        canon: Canonical,
        jv: JointValues,
        nu: Twist,
    }

    fn inputs(file: &str) -> Inputs {
        let path = format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"));
        let model = Model::from_urdf_file(path).expect("robot");
        let canon = Canonical::new(&model);
        let mut g = Graph::new();
        let n = canon.dof as u16;
        let q: Vec<Id> = (0..n).map(|i| g.var(Var::Q(i))).collect();
        let qd: Vec<Id> = (0..n).map(|i| g.var(Var::Qd(i))).collect();
        let base: Vec<Id> = (0..6).map(|i| g.var(Var::Input(i))).collect();
        let zero = vec![g.constant(0.0); canon.dof];
        let jv = JointValues::new(&mut g, &canon, &q, &qd, &zero);
        let nu = ([base[0], base[1], base[2]], [base[3], base[4], base[5]]);
        Inputs { g, canon, jv, nu }
    }

    fn values(g: &Graph, matrix: &[Vec<Id>], sample: u32) -> Vec<f64> {
        let input = |v: Var| {
            let (k, salt) = match v {
                Var::Q(k) => (k, 1.3),
                Var::Qd(k) => (k, 2.9),
                Var::Qdd(k) => (k, 4.1),
                Var::Input(k) => (k, 5.7),
            };
            (salt * f64::from(k + 1) + 0.77 * f64::from(sample)).sin() * 1.5
        };
        g.eval(&matrix.concat(), &input)
    }

    fn agree(a: &[f64], b: &[f64], what: &str) {
        let scale = a.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        for (k, (x, y)) in a.iter().zip(b).enumerate() {
            assert!(
                (x - y).abs() <= 1e-12 * scale,
                "{what}: entry {k}: {x} vs {y}"
            );
        }
    }

    /// Both bookkeepings of [`coriolis_matrix`] and the polarisation's
    /// column passes give the same matrix: a chain (Panda), parallel axes
    /// (UR5), and a tree with a prismatic joint and a mimic joint.
    #[test]
    fn bookkeepings_and_passes_agree_on_fixed_bases() {
        for file in ["panda.urdf", "ur5.urdf", "extra/order_tree.urdf"] {
            let Inputs {
                mut g, canon, jv, ..
            } = inputs(file);
            let recovered = coriolis_matrix(&mut g, &canon, &jv, None, Rows::Recovered);
            let carried = coriolis_matrix(&mut g, &canon, &jv, None, Rows::Carried);
            let columns = coriolis_columns(&mut g, &canon, &jv);
            let n = columns.len();
            let passes: Vec<Vec<Id>> = (0..n)
                .map(|i| columns.iter().map(|c| c[i]).collect())
                .collect();
            for sample in 0..3 {
                let want = values(&g, &passes, sample);
                agree(&want, &values(&g, &recovered, sample), file);
                agree(&want, &values(&g, &carried, sample), file);
            }
        }
    }

    /// On a moving base the two bookkeepings agree too (the carried one is
    /// served; the moving-base tests compare it with Pinocchio).
    #[test]
    fn bookkeepings_agree_on_a_floating_base() {
        let Inputs {
            mut g,
            canon,
            jv,
            nu,
        } = inputs("extra/order_tree.urdf");
        // A free flyer's unit twists (root::subspace's).
        let e = |k: usize| std::array::from_fn(|i| if i == k { 1.0 } else { 0.0 });
        let columns: Vec<UnitTwist> = (0..6)
            .map(|k| {
                if k < 3 {
                    (e(k), [0.0; 3])
                } else {
                    ([0.0; 3], e(k - 3))
                }
            })
            .collect();
        let base = Some((nu, &columns[..]));
        let recovered = coriolis_matrix(&mut g, &canon, &jv, base, Rows::Recovered);
        let carried = coriolis_matrix(&mut g, &canon, &jv, base, Rows::Carried);
        for sample in 0..3 {
            let want = values(&g, &carried, sample);
            agree(&want, &values(&g, &recovered, sample), "floating tree");
        }
    }
}
