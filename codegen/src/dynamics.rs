//! Symbolic dynamics on the graph, in body (canonical) frames: Newton–Euler
//! inverse dynamics, the composite-rigid-body mass matrix, and the
//! Christoffel-consistent Coriolis matrix from a symmetric bilinear
//! Newton–Euler pass.
//!
//! Every body quantity is expressed in the body's own frame, where the joint
//! axis is `e_z`; a body's mass properties are its mass `m`, first moment
//! `h = m·c` and inertia `I` about the body origin.
//!
//! **Coriolis matrix.** The velocity-quadratic part of Newton–Euler is a
//! quadratic form `N(q̇) = C(q, q̇)·q̇`; its polarisation `Γ(u, w)` is the
//! symmetric bilinear form of the Christoffel symbols of the first kind,
//! `Γᵢ(u, w) = Σⱼₖ Γᵢⱼₖ uⱼ wₖ`. Column `k` of the Christoffel-consistent `C`
//! (the one with `Ḣ − 2C` skew-symmetric) is therefore `Γ(q̇, e_k)`: a
//! Newton–Euler pass in which every product of two velocity-linear
//! quantities `x ⊗ y` is replaced by `½(xᵘ ⊗ yʷ + xʷ ⊗ yᵘ)`.

use crate::algebra::Algebra;
use crate::canonical::{Body, Canonical};
use crate::expr::{Graph, Id};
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

/// The Christoffel-consistent Coriolis matrix, as columns:
/// `C[:, k] = Γ(q̇, e_k)` (see the module documentation). The pass computes
/// `2Γ` — symmetrised products `xᵘyʷ + xʷyᵘ` without the halves — and halves
/// each entry once at the end.
pub fn coriolis_columns(g: &mut Graph, canon: &Canonical, jv: &JointValues) -> Vec<Vec<Id>> {
    coriolis_passes(g, canon, jv, None)
        .into_iter()
        .map(|(joints, _)| joints)
        .collect()
}

/// The Christoffel-consistent Coriolis columns on a moving base turning at
/// `nu = (v, ω)` (base frame): for each velocity coordinate `k` — first
/// the base's, `base_columns[k] = (linear, angular)` its unit twist, then
/// the DoFs — the joint rows and the base wrench `(f, n)` of the
/// polarisation `Γ(v, e_k)` (halved, as [`coriolis_columns`]). The base's
/// part of the velocity products is the term `ω × v` of its origin's
/// acceleration, symmetrised like the rest.
pub fn coriolis_columns_on(
    g: &mut Graph,
    canon: &Canonical,
    jv: &JointValues,
    nu: Twist,
    base_columns: &[UnitTwist],
) -> Vec<(Vec<Id>, Force)> {
    coriolis_passes(g, canon, jv, Some((nu, base_columns)))
}

/// The two-field passes of [`coriolis_columns`], one per velocity
/// coordinate: on a fixed base (`base` `None`, the base wrench left zero)
/// or on one turning at `nu` with these unit twists (see
/// [`coriolis_columns_on`]).
fn coriolis_passes(
    g: &mut Graph,
    canon: &Canonical,
    jv: &JointValues,
    base: Option<(Twist, &[UnitTwist])>,
) -> Vec<(Vec<Id>, Force)> {
    let local = transforms(g, canon, jv);
    let wu = match base {
        None => angular_velocities(g, canon, &local, &jv.vel),
        Some((nu, _)) => angular_velocities_from(g, canon, &local, &jv.vel, nu.1),
    };
    let mass: Vec<MassProperties> = canon
        .bodies
        .iter()
        .map(|b| MassProperties::new(g, b))
        .collect();
    let zero = g.constant(0.0);
    let zero_v = [zero; 3];
    let base_columns = base.map_or(&[][..], |(_, columns)| columns);
    (0..base_columns.len() + canon.dof)
        .map(|k| {
            let (base_w, rate): ((V3, V3), Vec<Id>) = match base_columns.get(k) {
                Some(&(lin, ang)) => (
                    (g.v_const(lin), g.v_const(ang)),
                    vec![zero; canon.bodies.len()],
                ),
                None => {
                    // Joint rates of w = e_k: the multipliers of the joints driven by DoF k.
                    let dof = k - base_columns.len();
                    let rate = canon
                        .bodies
                        .iter()
                        .map(|b| g.constant(if b.dof == dof { b.multiplier } else { 0.0 }))
                        .collect();
                    ((zero_v, zero_v), rate)
                }
            };
            // The base's velocity product `ωᵘ × vʷ + ωʷ × vᵘ` (2Γ, as the rest).
            let root = base.map(|(nu, _)| {
                let x = g.cross(nu.1, base_w.0);
                let y = g.cross(base_w.1, nu.0);
                RootMotion {
                    wu: nu.1,
                    ww: base_w.1,
                    al: zero_v,
                    a: g.v_add(x, y),
                }
            });
            let pass = Pass {
                fields: Fields::Two {
                    u_rate: &jv.vel,
                    u_omega: &wu,
                    w_rate: &rate,
                },
                gravity: false,
                joint_acc: None,
                mass: Some(&mass),
                root: root.as_ref(),
            };
            let forces = forward_forces(g, canon, &local, &pass);
            let (doubled, children) =
                project_forces_to_root(g, canon, &local, forces, root.is_some());
            let wrench = match &root {
                None => children,
                Some(root) => {
                    let own = root_force(g, canon, root);
                    let (f, n) = add_forces(g, children, own);
                    (g.v_scale(0.5, f), g.v_scale(0.5, n))
                }
            };
            (
                doubled.into_iter().map(|x| g.scale(0.5, x)).collect(),
                wrench,
            )
        })
        .collect()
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
        let rw = g.mt_v(&r, w_p);
        w.push(match body.kind {
            JointKind::Prismatic => rw,
            _ => {
                let spin = along_z(g, rate[i]);
                g.v_add(rw, spin)
            }
        });
    }
    w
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
        .map(|k| {
            let (m, h, inertia) = unit_parameter(k);
            MassProperties {
                mass: g.constant(m),
                first_moment: g.v_const(h),
                inertia: inertia.map(|row| row.map(|x| g.constant(x))),
                inertia_values: inertia,
            }
        })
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
