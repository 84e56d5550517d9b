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
    let mult = |g: &mut Graph, x: f64| g.constant(x);
    for (j, joint) in canon.bodies.iter().enumerate() {
        let axis = mult(g, joint.multiplier);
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

/// The terms of one (row, body) block of `Y`, per canonical parameter.
type BodyTerms = [Vec<(Id, f64)>; PARAMETERS_PER_BODY];

/// `T` with `π_canonical = T π_urdf` for a body whose canonical frame is
/// `A` (URDF ← canonical): `h_c = Aᵀ h`, `I_c = Aᵀ I A`; `T[c][k]` is
/// canonical parameter `c` of URDF unit parameter `k`. Entries within
/// 1e-15 of 0 or ±1 are snapped.
fn to_canonical(a: &[[f64; 3]; 3]) -> [[f64; PARAMETERS_PER_BODY]; PARAMETERS_PER_BODY] {
    let mut t = [[0.0; PARAMETERS_PER_BODY]; PARAMETERS_PER_BODY];
    for k in 0..PARAMETERS_PER_BODY {
        let (m, h, i) = dynamics::unit_parameter(k);
        let hc: [f64; 3] = std::array::from_fn(|r| (0..3).map(|s| a[s][r] * h[s]).sum());
        let ic = |r: usize, c: usize| -> f64 {
            (0..3)
                .flat_map(|s| (0..3).map(move |u| (s, u)))
                .map(|(s, u)| a[s][r] * i[s][u] * a[u][c])
                .sum()
        };
        let mut column = vec![m, hc[0], hc[1], hc[2]];
        column.extend(INERTIA_PACKING.iter().map(|&(r, c)| ic(r, c)));
        for (c, x) in column.into_iter().enumerate() {
            t[c][k] = snap(x);
        }
    }
    t
}

fn snap(x: f64) -> f64 {
    for target in [0.0, 1.0, -1.0, 2.0, -2.0] {
        if (x - target).abs() < 1e-15 {
            return target;
        }
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::functions::{Functions, Kind};

    /// Bundled robots with revolute, continuous, prismatic and mimic joints,
    /// arbitrary axes, trees, and a joint-order permutation.
    fn robots() -> Vec<(Model, &'static str)> {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/");
        let read = |file: &str| Model::from_urdf_file(format!("{dir}{file}")).expect(file);
        let panda = read("panda.urdf");
        let reversed: Vec<String> = panda
            .dof_names()
            .iter()
            .rev()
            .map(|s| s.to_string())
            .collect();
        let reversed: Vec<&str> = reversed.iter().map(String::as_str).collect();
        vec![
            (panda.clone(), "panda_hand_tcp"),
            (
                panda.with_joint_order(&reversed).expect("permutation"),
                "panda_hand_tcp",
            ),
            (read("ur5.urdf"), "tool0"),
            (read("double_pendulum_continuous.urdf"), "link2"),
            (read("extra/panda_mimic.urdf"), "panda_hand"),
            (read("extra/kinova_j2s6s200.urdf"), "j2s6s200_end_effector"),
            (read("extra/tiago_pro.urdf"), "arm_right_7_link"),
            (read("extra/order_tree.urdf"), "world"),
        ]
    }

    fn state(n: usize, seed: u64) -> [Vec<f64>; 4] {
        std::array::from_fn(|k| {
            (0..n)
                .map(|i| base::uniform(seed * 97 + (k * 1000 + i) as u64, -1.5, 1.5))
                .collect()
        })
    }

    fn close(a: &[f64], b: &[f64], tol: f64) -> f64 {
        assert_eq!(a.len(), b.len());
        let worst = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs() / y.abs().max(1.0))
            .fold(0.0, f64::max);
        assert!(worst < tol, "{worst:e}: {a:?} vs {b:?}");
        worst
    }

    fn times(y: &[f64], pi: &[f64]) -> Vec<f64> {
        y.chunks(pi.len())
            .map(|row| row.iter().zip(pi).map(|(a, b)| a * b).sum())
            .collect()
    }

    #[test]
    fn the_regressor_times_the_parameters_is_the_inverse_dynamics() {
        for (model, ee) in robots() {
            let kinds = [Kind::InverseDynamics, Kind::Regressor, Kind::BaseRegressor];
            let f = Functions::build(&model, ee, &kinds).expect("builds");
            let id = f.identification.as_ref().expect("identification");
            let n = model.dof();
            assert_eq!(id.parameters.len(), 10 * model.joints.len());
            let base = id.base_values();
            for s in 0..5 {
                let [q, qd, qdd, _] = state(n, s);
                let args: [&[f64]; 3] = [&q, &qd, &qdd];
                let tau = &f.eval(f.get("inverse_dynamics").expect("tau"), &args)[0];
                let y = &f.eval(f.get("regressor").expect("Y"), &args)[0];
                let yb = &f.eval(f.get("base_regressor").expect("Yb"), &args)[0];
                close(&times(y, &id.parameters), tau, 1e-10);
                close(&times(yb, &base), tau, 1e-10);
                // The base regressor is the regressor's kept columns.
                let p = id.parameters.len();
                let picked: Vec<f64> = (0..n)
                    .flat_map(|r| id.base.columns.iter().map(move |&c| y[r * p + c]))
                    .collect();
                assert_eq!(&picked, yb);
            }
        }
    }

    #[test]
    fn the_adaptive_regressor_is_h_qdd_r_plus_c_qd_r_plus_g() {
        for (model, ee) in robots() {
            let kinds = [
                Kind::MassMatrix,
                Kind::Coriolis,
                Kind::Gravity,
                Kind::BaseRegressor,
                Kind::AdaptiveRegressor,
            ];
            let f = Functions::build(&model, ee, &kinds).expect("builds");
            let base = f
                .identification
                .as_ref()
                .expect("identification")
                .base_values();
            let n = model.dof();
            for s in 0..4 {
                let [q, qd, qd_r, qdd_r] = state(n, 10 + s);
                let h = &f.eval(f.get("mass_matrix").expect("H"), &[&q])[0];
                let c = &f.eval(f.get("coriolis").expect("C"), &[&q, &qd])[0];
                let g = &f.eval(f.get("gravity").expect("g"), &[&q])[0];
                let want: Vec<f64> = (0..n)
                    .map(|r| {
                        g[r] + (0..n)
                            .map(|k| h[r * n + k] * qdd_r[k] + c[r * n + k] * qd_r[k])
                            .sum::<f64>()
                    })
                    .collect();
                let args: [&[f64]; 4] = [&q, &qd, &qd_r, &qdd_r];
                let y = &f.eval(f.get("adaptive_regressor").expect("Y"), &args)[0];
                close(&times(y, &base), &want, 1e-10);
                // At q̇_r = q̇ it is the base regressor at q̈ = q̈_r.
                let same: [&[f64]; 4] = [&q, &qd, &qd, &qdd_r];
                let y = &f.eval(f.get("adaptive_regressor").expect("Y"), &same)[0];
                let plain: [&[f64]; 3] = [&q, &qd, &qdd_r];
                let yb = &f.eval(f.get("base_regressor").expect("Yb"), &plain)[0];
                close(y, yb, 1e-12);
            }
        }
    }

    #[test]
    fn each_column_is_the_torque_of_its_parameter_alone() {
        // Column k of Y is τ of a model whose only parameter is π_k, against
        // a finite difference of the URDF's π: Y π is linear, so perturbing
        // one body's mass by δ changes τ by δ·Y[:, m] exactly.
        let (model, ee) = robots().swap_remove(2);
        let f = Functions::build(&model, ee, &[Kind::InverseDynamics, Kind::Regressor])
            .expect("builds");
        let n = model.dof();
        let [q, qd, qdd, _] = state(n, 3);
        let args: [&[f64]; 3] = [&q, &qd, &qdd];
        let y = f.eval(f.get("regressor").expect("Y"), &args).remove(0);
        let tau = f
            .eval(f.get("inverse_dynamics").expect("tau"), &args)
            .remove(0);
        for b in 0..model.joints.len() {
            let mut heavier = model.clone();
            let body = &mut heavier.joints[blocks(&model)[b]].body;
            body.mass += 0.5;
            // With the centre of mass kept, m, m c and I about the origin all change.
            let g = Functions::build(&heavier, ee, &[Kind::InverseDynamics]).expect("builds");
            let tau2 = g
                .eval(g.get("inverse_dynamics").expect("tau"), &args)
                .remove(0);
            let p = dynamic_parameters(&model);
            let p2 = dynamic_parameters(&heavier);
            let p_len = p.len();
            let predicted: Vec<f64> = (0..n)
                .map(|r| {
                    tau[r]
                        + (0..p_len)
                            .map(|c| y[r * p_len + c] * (p2[c] - p[c]))
                            .sum::<f64>()
                })
                .collect();
            close(&predicted, &tau2, 1e-10);
        }
    }

    #[test]
    fn the_base_sets_have_the_published_sizes() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/");
        let count = |file: &str, ee: &str| {
            let model = Model::from_urdf_file(format!("{dir}{file}")).expect(file);
            let f = Functions::build(&model, ee, &[Kind::BaseRegressor]).expect("builds");
            f.identification.expect("identification").base.columns.len()
        };
        // The Panda: 43, as identified by Gaz, Cognetti, Oliva, Robuffo
        // Giordano and De Luca (RA-L 2019, without friction).
        assert_eq!(count("panda.urdf", "panda_hand_tcp"), 43);
        // A planar 2R arm under gravity in its plane: ZZ₁ + m₂l², m c_x₁ + m₂l,
        // m c_y₁, ZZ₂, m c_x₂, m c_y₂ (Khalil & Dombre, ch. 12).
        assert_eq!(count("double_pendulum_continuous.urdf", "link2"), 6);
    }
}
