//! The dynamics regressor: `τ = Y(q, q̇, q̈) π`, linear in the inertial
//! parameters `π`, and the Slotine–Li regressor of the adaptive law.
//!
//! **Layout.** Ten parameters per body in Pinocchio's order
//! ([`BODY_PARAMETERS`]: `m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz,
//! I_yz, I_zz`, the inertia about the body origin), in the body's URDF frame
//! (the child link of its joint, with every link fixed to it lumped in).
//! Block `k < N` is the body of the joint that owns DoF `k`
//! (`JOINT_NAMES` order); after them, one block per mimic joint's body in
//! model order. So `Y` is `N × 10·B` for `B` moving joints, `N × 10N`
//! without mimic joints.
//!
//! **Algorithm.** Each body's *body regressor* — the spatial force of each
//! unit parameter, from the body's Newton–Euler motion
//! (`dynamics::body_regressors`) — is projected on every ancestor joint
//! through that joint's axis seen from the body: the force probe
//! `(ℓ, d)` with `τⱼ = ℓ·f + d·n`, which starts at the joint as `(0, e_z)`
//! (revolute) or `(e_z, 0)` (prismatic), times the mimic multiplier, and
//! moves to a child with transform `(R, t)` as `(Rᵀ(ℓ + d × t), Rᵀd)`. That
//! is a 6-vector per (joint, descendant) pair where Pinocchio moves the
//! whole 6 × 10 body regressor.
//!
//! The generator's canonical body frames differ from the URDF frames by the
//! constant axis rotation `A` (`Canonical::axis_frame_of`); the columns
//! are turned back once, `Y_urdf = Y_canonical · T` with `π_canonical = T
//! π_urdf` (free for axis-aligned joints, where `A` is a signed permutation).

use kinodyn_model::{JointKind, Model};

use crate::algebra::{Algebra, F64};
use crate::base::{self, BaseParameters};
use crate::canonical::Canonical;
use crate::dynamics::{self, INERTIA_PACKING, PARAMETERS_PER_BODY, RegressorPass};
use crate::expr::Var;
use crate::expr::{Graph, Id};
use crate::kinematics::JointValues;
use crate::vec3::V3;

pub use crate::dynamics::BODY_PARAMETERS;

/// What the regressor functions of a robot report besides `Y`: the URDF's
/// parameters, their names and the base-parameter set.
#[derive(Clone, Debug, PartialEq)]
pub struct Identification {
    /// `π` of the URDF, in the regressor's layout.
    pub parameters: Vec<f64>,
    /// The name of each parameter ([`parameter_names`]).
    pub names: Vec<String>,
    /// The base parameters ([`crate::base`]).
    pub base: BaseParameters,
}

impl Identification {
    /// The parameters, names and base set of `model` (what the generated
    /// `DYNAMIC_PARAMETERS`, `PARAMETER_NAMES` and `BASE_*` constants hold).
    pub fn of(model: &Model) -> Identification {
        Identification::analyse(model, &Canonical::new(model))
    }

    /// The URDF's base parameters `π_b`.
    pub fn base_values(&self) -> Vec<f64> {
        self.base.of(&self.parameters)
    }

    /// Finds the base set of `model` from its regressor built on a scratch
    /// graph and evaluated at [`base::SAMPLES`] pseudo-random states.
    pub(crate) fn analyse(model: &Model, canon: &Canonical) -> Identification {
        let n = canon.dof;
        let mut g = Graph::new();
        let vars = |g: &mut Graph, v: fn(u16) -> Var| -> Vec<Id> {
            (0..n).map(|i| g.var(v(i as u16))).collect()
        };
        let (q, qd, qdd) = (
            vars(&mut g, Var::Q),
            vars(&mut g, Var::Qd),
            vars(&mut g, Var::Qdd),
        );
        let jv = JointValues::new(&mut g, canon, &q, &qd, &qdd);
        let y = regressor(&mut g, canon, model, &RegressorPass::Plain(&jv));
        let p = parameter_count(model);
        let mut columns = vec![Vec::with_capacity(base::SAMPLES * n); p];
        let pi = std::f64::consts::PI;
        for s in 0..base::SAMPLES {
            let seed = |v: Var| -> u64 {
                let (kind, i) = match v {
                    Var::Q(i) => (0, i),
                    Var::Qd(i) => (1, i),
                    Var::Qdd(i) => (2, i),
                    Var::Input(i) => (3, i),
                };
                ((s as u64) << 32) | (kind << 16) | u64::from(i)
            };
            let values = g.eval(&y, &|v| base::uniform(seed(v), -pi, pi));
            for (k, x) in values.into_iter().enumerate() {
                columns[k % p].push(x);
            }
        }
        // Bodies root to leaf (model order), each body's parameters in order.
        let order_of_blocks = blocks(model);
        let mut order: Vec<usize> = (0..p).collect();
        order.sort_by_key(|&c| {
            (
                order_of_blocks[c / PARAMETERS_PER_BODY],
                c % PARAMETERS_PER_BODY,
            )
        });
        Identification {
            parameters: dynamic_parameters(model),
            names: parameter_names(model),
            base: base::find(&columns, &order),
        }
    }
}

/// The model joint (body) of each parameter block, in block order (see the
/// module documentation).
pub fn blocks(model: &Model) -> Vec<usize> {
    let mut blocks: Vec<usize> = model.dofs.iter().map(|d| d.joint).collect();
    blocks.extend(
        model
            .joints
            .iter()
            .enumerate()
            .filter(|(_, j)| j.is_mimic())
            .map(|(i, _)| i),
    );
    blocks
}

/// Number of inertial parameters, `10·B`.
pub fn parameter_count(model: &Model) -> usize {
    PARAMETERS_PER_BODY * model.joints.len()
}

/// The URDF's inertial parameters `π` in the regressor's layout.
pub fn dynamic_parameters(model: &Model) -> Vec<f64> {
    blocks(model)
        .into_iter()
        .flat_map(|b| {
            let body = &model.joints[b].body;
            let (m, c) = (body.mass, body.com);
            let cc: f64 = c.iter().map(|x| x * x).sum();
            // Inertia about the body origin: I_c + m(|c|²𝟙 − c cᵀ).
            let about_origin = |a: usize, b: usize| {
                let delta = if a == b { cc } else { 0.0 };
                body.inertia[a][b] + m * (delta - c[a] * c[b])
            };
            let mut p = vec![m, m * c[0], m * c[1], m * c[2]];
            p.extend(INERTIA_PACKING.iter().map(|&(a, b)| about_origin(a, b)));
            p
        })
        .collect()
}

/// A name for every parameter, `"m(panda_link3)"`, `"I_xy(panda_link3)"`:
/// the parameter and the body's URDF child link.
pub fn parameter_names(model: &Model) -> Vec<String> {
    blocks(model)
        .into_iter()
        .flat_map(|b| {
            let link = &model.joints[b].child_link;
            BODY_PARAMETERS.map(|p| format!("{p}({link})"))
        })
        .collect()
}

/// The regressor `Y` (rows the DoFs, columns the parameters), row-major.
pub(crate) fn regressor(
    g: &mut Graph,
    canon: &Canonical,
    model: &Model,
    pass: &RegressorPass,
) -> Vec<Id> {
    let n = canon.dof;
    let bodies = canon.bodies.len();
    let (local, forces) = dynamics::body_regressors(g, canon, pass);
    // terms[row][body][canonical parameter]
    let mut terms: Vec<Vec<BodyTerms>> = (0..n)
        .map(|_| (0..bodies).map(|_| Default::default()).collect())
        .collect();
    let zero = g.constant(0.0);
    for (j, joint) in canon.bodies.iter().enumerate() {
        let axis = g.constant(joint.multiplier);
        let start: (V3, V3) = match joint.kind {
            JointKind::Prismatic => ([zero, zero, axis], [zero; 3]),
            _ => ([zero; 3], [zero, zero, axis]),
        };
        // Depth-first over the subtree of `j`, carrying the probe.
        let mut stack = vec![(j, start)];
        while let Some((i, (l, d))) = stack.pop() {
            for (k, (f, nm)) in forces[i].iter().enumerate() {
                let y = g.dot(
                    &[l[0], l[1], l[2], d[0], d[1], d[2]],
                    &[f[0], f[1], f[2], nm[0], nm[1], nm[2]],
                );
                terms[joint.dof][i][k].push((y, 1.0));
            }
            for &c in canon.bodies[i].children.iter().rev() {
                let (r, t) = local[c];
                let dt = g.cross(d, t);
                let moved = g.v_add(l, dt);
                stack.push((c, (g.mt_v(&r, moved), g.mt_v(&r, d))));
            }
        }
    }
    let order = blocks(model);
    let mut y = Vec::with_capacity(n * order.len() * PARAMETERS_PER_BODY);
    for row in &terms {
        for &b in &order {
            let canonical: Vec<Id> = row[b].iter().map(|t| g.linear(0.0, t)).collect();
            let t = to_canonical(&canon.axis_frame_of(b));
            for k in 0..PARAMETERS_PER_BODY {
                let column: Vec<(Id, f64)> = (0..PARAMETERS_PER_BODY)
                    .filter(|&c| t[c][k] != 0.0)
                    .map(|c| (canonical[c], t[c][k]))
                    .collect();
                y.push(g.linear(0.0, &column));
            }
        }
    }
    y
}

/// The Slotine–Li regressor `Y(q, q̇, q̇_r, q̈_r)` (all columns, row-major)
/// from the per-DoF graph values: the Coriolis pass at `u = q̇/2`, `w = q̇_r`
/// with `q̈_r` and gravity ([`RegressorPass::Adaptive`]).
pub(crate) fn adaptive(
    g: &mut Graph,
    canon: &Canonical,
    model: &Model,
    (q, qd): (&[Id], &[Id]),
    (qd_r, qdd_r): (&[Id], &[Id]),
) -> Vec<Id> {
    let reference = JointValues::new(g, canon, q, qd_r, qdd_r);
    // Per-body rates of q̇ (with the mimic multipliers).
    let actual = JointValues::new(g, canon, q, qd, qdd_r);
    let pass = RegressorPass::Adaptive {
        jv: &reference,
        rate: &actual.vel,
    };
    regressor(g, canon, model, &pass)
}

/// The columns `columns` of the row-major `n`-row matrix `y`, row-major.
pub(crate) fn pick_columns(y: &[Id], n: usize, columns: &[usize]) -> Vec<Id> {
    let p = y.len() / n.max(1);
    (0..n)
        .flat_map(|r| columns.iter().map(move |&c| y[r * p + c]))
        .collect()
}

/// The terms of one (row, body) block of `Y`, per canonical parameter.
type BodyTerms = [Vec<(Id, f64)>; PARAMETERS_PER_BODY];

/// `T` with `π_canonical = T π_urdf` for a body whose canonical frame is
/// `A` (URDF ← canonical): `h_c = Aᵀ h`, `I_c = Aᵀ I A`; `T[c][k]` is
/// canonical parameter `c` of URDF unit parameter `k`. Entries within a
/// few ulps of 0 or ±1 are snapped (`simplify::snap_unit`).
fn to_canonical(a: &[[f64; 3]; 3]) -> [[f64; PARAMETERS_PER_BODY]; PARAMETERS_PER_BODY] {
    let mut t = [[0.0; PARAMETERS_PER_BODY]; PARAMETERS_PER_BODY];
    for k in 0..PARAMETERS_PER_BODY {
        for (c, x) in unit_in_canonical(&mut F64, a, k).into_iter().enumerate() {
            t[c][k] = crate::simplify::snap_unit(x);
        }
    }
    t
}

/// The canonical parameters of the URDF unit parameter `k` of a body whose
/// canonical frame is `a` (URDF ← canonical): column `k` of
/// [`to_canonical`]'s `T`, over any algebra (the looped regressor reads
/// `a` from a table).
pub(crate) fn unit_in_canonical<A: Algebra>(
    g: &mut A,
    a: &[[A::S; 3]; 3],
    k: usize,
) -> [A::S; PARAMETERS_PER_BODY] {
    let (m, h, i) = dynamics::unit_parameter(k);
    let hc: [A::S; 3] = std::array::from_fn(|r| {
        let terms: Vec<(A::S, f64)> = (0..3).map(|s| (a[s][r], h[s])).collect();
        g.linear(0.0, &terms)
    });
    let ic = |g: &mut A, r: usize, c: usize| -> A::S {
        let mut terms = Vec::new();
        for s in 0..3 {
            for u in 0..3 {
                if i[s][u] != 0.0 {
                    let p = g.mul(a[s][r], a[u][c]);
                    terms.push((p, i[s][u]));
                }
            }
        }
        g.linear(0.0, &terms)
    };
    let mass = g.constant(m);
    let mut column = [mass; PARAMETERS_PER_BODY];
    column[1..4].copy_from_slice(&hc);
    for (slot, &(r, c)) in column[4..].iter_mut().zip(INERTIA_PACKING.iter()) {
        *slot = ic(g, r, c);
    }
    column
}
