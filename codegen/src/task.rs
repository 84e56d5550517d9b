//! The augmented task space of the paper: `x = [x_e; x_c] = f(q)` with the
//! end-effector task `x_e` (position, or position and orientation) and the
//! declared constraint functions `x_c`, its Jacobian `J = [J_e; J_c]` and
//! drift `J̇ q̇`, all on one graph.
//!
//! `J_c = ∂f_c/∂q` is built by symbolic differentiation, and `J̇_c q̇` as the
//! second directional derivative of `f_c` along `q̇` (`q̇ᵀ ∇²f_c q̇`).

use crate::canonical::Canonical;
use crate::constraint::{CExpr, Constraint};
use crate::expr::{Graph, Id, Var};
use crate::kinematics::{self, JointValues};
use crate::root::{self, Root};
use crate::vec3::{M3, V3};
use kinodyn_model::Model;

/// What the end-effector part of the task controls.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum TaskKind {
    /// The position of the end-effector origin (m = 3).
    Position,
    /// Position and orientation (m = 6).
    Pose,
}

impl TaskKind {
    /// Rows of the end-effector part.
    pub fn rows(self) -> usize {
        match self {
            TaskKind::Position => 3,
            TaskKind::Pose => 6,
        }
    }

    /// The name in options.
    pub fn name(self) -> &'static str {
        match self {
            TaskKind::Position => "position",
            TaskKind::Pose => "pose",
        }
    }
}

/// The augmented task, built on a graph.
#[derive(Clone, Debug)]
pub struct Augmented {
    /// End-effector position.
    pub position: V3,
    /// End-effector rotation (root ← ee).
    pub rotation: M3,
    /// Constraint values `x_c`.
    pub constraints: Vec<Id>,
    /// Rows of `J = [J_e; J_c]` (task rows then constraint rows), `n` entries each.
    pub jacobian: Vec<Vec<Id>>,
    /// `J̇ q̇`, one entry per row of `J`.
    pub jdot_qd: Vec<Id>,
}

/// What a constraint is evaluated on: the joint values, `q` (the base's
/// coordinates first on a moving base) and the base.
pub struct At<'a> {
    /// Joint values at `q` (and `q̇`).
    pub jv: &'a JointValues,
    /// Every entry of `q`.
    pub q: &'a [Id],
    /// The moving base, if any.
    pub root: Option<&'a Root>,
}

/// World poses of every body (needed by constraints on arbitrary links).
fn all_poses(g: &mut Graph, canon: &Canonical, jv: &JointValues) -> Vec<Option<(M3, V3)>> {
    let all = vec![true; canon.bodies.len()];
    kinematics::body_poses(g, canon, jv, &all)
}

/// Builds a constraint expression on the graph.
pub fn build_constraint(
    g: &mut Graph,
    model: &Model,
    canon: &Canonical,
    at: &At,
    ee: usize,
    expr: &CExpr,
) -> Id {
    let rec = |g: &mut Graph, e: &CExpr| build_constraint(g, model, canon, at, ee, e);
    let (jv, q) = (at.jv, at.q);
    // The joints' entries of q come after the base's.
    let first_joint = canon.base.nq();
    match expr {
        CExpr::Num(x) => g.constant(*x),
        CExpr::Joint(i) => q[*i],
        CExpr::Position(f, axis) => frame_world(g, model, canon, at, *f).1[*axis],
        CExpr::Rotation(f, r, c) => frame_world(g, model, canon, at, *f).0[*r][*c],
        CExpr::Distance(f, point) => {
            let p = frame_world(g, model, canon, at, *f).1;
            let target = g.v_const(*point);
            let d = g.v_sub(p, target);
            let dd = g.v_dot(d, d);
            g.sqrt(dd)
        }
        CExpr::JointLimits => {
            let limits = model.dof_limits();
            let terms: Vec<(Id, f64)> = limits
                .iter()
                .enumerate()
                .filter_map(|(i, l)| {
                    let l = (*l)?;
                    let range = l.upper - l.lower;
                    (range > 0.0 && range.is_finite()).then_some((
                        i,
                        0.5 * (l.upper + l.lower),
                        range,
                    ))
                })
                .map(|(i, mid, range)| {
                    let d = g.linear(-mid / range, &[(q[first_joint + i], 1.0 / range)]);
                    (g.mul(d, d), 1.0)
                })
                .collect();
            let n = model.dof().max(1) as f64;
            let sum = g.linear(0.0, &terms);
            g.scale(1.0 / (2.0 * n), sum)
        }
        CExpr::Manipulability => {
            let poses = all_poses(g, canon, jv);
            let placement = canon.frame(model, ee);
            let (_, p) = kinematics::frame_pose(g, &placement, &poses);
            let mut cols = kinematics::jacobian(g, canon, &poses, p, placement.body);
            if let Some(root) = at.root {
                // The base's columns too (the rows are turned into world axes:
                // J_p J_pᵀ is the same up to the rotation, its determinant too).
                let rows = root::jacobian(g, root, p, &cols);
                let nv = rows.len() / 6;
                cols = (0..nv)
                    .map(|c| std::array::from_fn(|r| rows[r * nv + c]))
                    .collect();
            }
            // A = J_p J_pᵀ (3 x 3, symmetric), det by cofactors.
            let mut a = [[g.constant(0.0); 3]; 3];
            for r in 0..3 {
                for c in r..3 {
                    let x: Vec<Id> = cols.iter().map(|col| col[r]).collect();
                    let y: Vec<Id> = cols.iter().map(|col| col[c]).collect();
                    let v = g.dot(&x, &y);
                    a[r][c] = v;
                    a[c][r] = v;
                }
            }
            let det = det3(g, &a);
            let zero = g.constant(0.0);
            let det = g.max(det, zero);
            g.sqrt(det)
        }
        CExpr::Neg(x) => {
            let v = rec(g, x);
            g.neg(v)
        }
        CExpr::Binary(op, a, b) => {
            let (a, b) = (rec(g, a), rec(g, b));
            match op {
                '+' => g.add(a, b),
                '-' => g.sub(a, b),
                '*' => g.mul(a, b),
                _ => g.div(a, b),
            }
        }
        CExpr::Powi(x, n) => {
            let v = rec(g, x);
            g.powi(v, *n)
        }
        CExpr::Sqrt(x) => {
            let v = rec(g, x);
            g.sqrt(v)
        }
        CExpr::Sin(x) => {
            let v = rec(g, x);
            g.sin(v)
        }
        CExpr::Cos(x) => {
            let v = rec(g, x);
            g.cos(v)
        }
    }
}

fn frame_world(g: &mut Graph, model: &Model, canon: &Canonical, at: &At, f: usize) -> (M3, V3) {
    let placement = canon.frame(model, f);
    let needed = kinematics::path_to_root(canon, placement.body);
    let poses = kinematics::body_poses(g, canon, at.jv, &needed);
    let local = kinematics::frame_pose(g, &placement, &poses);
    match at.root {
        None => local,
        Some(root) => root.to_world(g, local),
    }
}

/// The determinant of a symbolic 3 x 3 matrix.
pub fn det3(g: &mut Graph, a: &[[Id; 3]; 3]) -> Id {
    let minor = |g: &mut Graph, r1: usize, r2: usize, c1: usize, c2: usize| {
        let x = g.mul(a[r1][c1], a[r2][c2]);
        let y = g.mul(a[r1][c2], a[r2][c1]);
        g.sub(x, y)
    };
    let m0 = minor(g, 1, 2, 1, 2);
    let m1 = minor(g, 1, 2, 0, 2);
    let m2 = minor(g, 1, 2, 0, 1);
    let t0 = g.mul(a[0][0], m0);
    let t1 = g.mul(a[0][1], m1);
    let t2 = g.mul(a[0][2], m2);
    g.linear(0.0, &[(t0, 1.0), (t1, -1.0), (t2, 1.0)])
}

/// Builds `x`, `J` and `J̇q̇` of the augmented task.
pub fn augmented(
    g: &mut Graph,
    model: &Model,
    canon: &Canonical,
    ee: usize,
    kind: TaskKind,
    constraints: &[Constraint],
) -> Augmented {
    let n = model.dof();
    let (nq, nv) = (model.nq(), model.nv());
    let (bq, bv) = (model.base.kind.nq(), model.base.kind.nv());
    let q: Vec<Id> = (0..nq).map(|i| g.var(Var::Q(i as u16))).collect();
    let qd: Vec<Id> = (0..nv).map(|i| g.var(Var::Qd(i as u16))).collect();
    let zeros = vec![g.constant(0.0); nv];
    let root = Root::new(g, model, &q[..bq], &qd[..bv], &zeros[..bv]);
    let jv = JointValues::new(g, canon, &q[bq..], &qd[bv..], &zeros[..n]);
    let placement = canon.frame(model, ee);
    let needed = kinematics::path_to_root(canon, placement.body);
    let poses = kinematics::body_poses(g, canon, &jv, &needed);
    let local = kinematics::frame_pose(g, &placement, &poses);
    let cols = kinematics::jacobian(g, canon, &poses, local.1, placement.body);
    let rows = kind.rows();
    let ((rotation, position), mut jacobian, mut jdot_qd) = match &root {
        None => {
            let acc = kinematics::jdot_qd(g, canon, &jv, &poses, local.1, placement.body);
            let jacobian: Vec<Vec<Id>> = (0..rows)
                .map(|r| cols.iter().map(|c| c[r]).collect())
                .collect();
            (local, jacobian, acc[..rows].to_vec())
        }
        Some(root) => {
            let flat = root::jacobian(g, root, local.1, &cols);
            let jacobian: Vec<Vec<Id>> = (0..rows)
                .map(|r| flat[r * nv..(r + 1) * nv].to_vec())
                .collect();
            let acc = root::jdot_qd(g, canon, root, &jv, &poses, &placement);
            (root.to_world(g, local), jacobian, acc[..rows].to_vec())
        }
    };
    // q̇ = T(q) v: the identity on a fixed base.
    let t = match root {
        Some(_) => root::tangent_matrix(g, model.base.kind, &q, n),
        None => Vec::new(),
    };
    let rate: Vec<Id> = match root {
        Some(_) => t.iter().map(|row| g.dot(row, &qd)).collect(),
        None => qd.clone(),
    };
    let at = At {
        jv: &jv,
        q: &q,
        root: root.as_ref(),
    };
    let mut values = Vec::new();
    for c in constraints {
        let f = build_constraint(g, model, canon, &at, ee, &c.expr);
        values.push(f);
        let partial: Vec<Id> = (0..nq).map(|i| g.partial(f, Var::Q(i as u16))).collect();
        let row: Vec<Id> = if root.is_none() {
            partial
        } else {
            (0..nv)
                .map(|k| {
                    let column: Vec<Id> = t.iter().map(|r| r[k]).collect();
                    g.dot(&partial, &column)
                })
                .collect()
        };
        jacobian.push(row);
        // J̇_c v = d/dt (J_c v) at v̇ = 0 = second derivative of f_c along
        // the motion q̇ = T(q) v.
        let tangent = |v: Var| match v {
            Var::Q(i) => Some(rate[i as usize]),
            _ => None,
        };
        let rate = g.directional(f, &tangent);
        jdot_qd.push(g.directional(rate, &tangent));
    }
    Augmented {
        position,
        rotation,
        constraints: values,
        jacobian,
        jdot_qd,
    }
}
