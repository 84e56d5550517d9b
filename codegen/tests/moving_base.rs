//! Floating and planar bases through the graph interpreter: the functions
//! against each other and against finite differences of the motion, on
//! the Panda, a tree and a prismatic robot, each on both bases (the
//! comparison with Pinocchio, through the reference, is in the runtime's
//! tests).
//!
//! Checked on every state: `τ = H v̇ + (C v + g)`, `C v + g − g = C v`,
//! `Ḣ − 2C` skew (Ḣ by central differences along the motion), the
//! Jacobian and `J̇ v` against differences of the pose and of `J v`, the
//! centroidal map against the motion of the centre of mass, `T = ½ vᵀ H v`,
//! `g = ∂U/∂q` along the motion, and the joint block of a base at rest
//! against the fixed-base robot.
use kinodyn_codegen::base;
use kinodyn_codegen::functions::{Functions, Kind};
use kinodyn_model::{BaseKind, Model};

fn robots() -> Vec<(Model, &'static str)> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/");
    let read = |file: &str| Model::from_urdf_file(format!("{dir}{file}")).expect(file);
    vec![
        (read("panda.urdf"), "panda_hand_tcp"),
        (read("extra/order_tree.urdf"), "world"),
        (read("extra/tiago_pro.urdf"), "arm_right_7_link"),
        (read("double_pendulum_continuous.urdf"), "link2"),
    ]
}

struct Robot {
    functions: Functions,
    kind: BaseKind,
    nq: usize,
    nv: usize,
}

impl Robot {
    fn new(model: &Model, ee: &str, kind: BaseKind) -> Robot {
        let model = model.with_base(kind).unwrap();
        Robot {
            functions: Functions::build(&model, ee, &Kind::defaults_for(BaseKind::Floating))
                .unwrap(),
            kind,
            nq: model.nq(),
            nv: model.nv(),
        }
    }

    fn call(&self, name: &str, args: &[&[f64]]) -> Vec<Vec<f64>> {
        let f = self.functions.get(name).unwrap();
        self.functions.eval(f, args)
    }

    fn one(&self, name: &str, args: &[&[f64]]) -> Vec<f64> {
        self.call(name, args).remove(0)
    }

    /// `q` moved by `v·dt` (first order on the base's group, exact enough
    /// for central differences of order dt²).
    fn step(&self, q: &[f64], v: &[f64], dt: f64) -> Vec<f64> {
        let mut out = q.to_vec();
        match self.kind {
            BaseKind::Floating => {
                let r = rotation(&q[3..7]);
                for i in 0..3 {
                    out[i] += dt * (0..3).map(|k| r[i][k] * v[k]).sum::<f64>();
                }
                // q ⊗ exp(ω dt / 2), the exponential in closed form.
                let w = [v[3], v[4], v[5]];
                let speed = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
                let (s, c) = (0.5 * speed * dt).sin_cos();
                let axis = if speed > 0.0 {
                    w.map(|x| x / speed)
                } else {
                    [0.0; 3]
                };
                let d = [axis[0] * s, axis[1] * s, axis[2] * s, c];
                let p = [q[3], q[4], q[5], q[6]];
                out[3..7].copy_from_slice(&quat_mul(p, d));
                for k in 6..self.nv {
                    out[k + 1] += dt * v[k];
                }
            }
            BaseKind::Planar => {
                let (s, c) = q[2].sin_cos();
                out[0] += dt * (c * v[0] - s * v[1]);
                out[1] += dt * (s * v[0] + c * v[1]);
                for k in 2..self.nv {
                    out[k] += dt * v[k];
                }
            }
            BaseKind::Fixed => unreachable!(),
        }
        out
    }

    fn state(&self, seed: u64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let u = |k: u64, lo: f64, hi: f64| base::uniform(seed * 7919 + k, lo, hi);
        let mut q: Vec<f64> = (0..self.nq).map(|i| u(i as u64, -1.2, 1.2)).collect();
        if self.kind == BaseKind::Floating {
            let n = q[3..7].iter().map(|x| x * x).sum::<f64>().sqrt();
            for x in &mut q[3..7] {
                *x /= n;
            }
        }
        let v = (0..self.nv).map(|i| u(100 + i as u64, -1.0, 1.0)).collect();
        let a = (0..self.nv).map(|i| u(200 + i as u64, -1.0, 1.0)).collect();
        (q, v, a)
    }
}

fn quat_mul([ax, ay, az, aw]: [f64; 4], [bx, by, bz, bw]: [f64; 4]) -> [f64; 4] {
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}

fn rotation(q: &[f64]) -> [[f64; 3]; 3] {
    let (x, y, z, w) = (q[0], q[1], q[2], q[3]);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - z * w),
            2.0 * (x * z + y * w),
        ],
        [
            2.0 * (x * y + z * w),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - x * w),
        ],
        [
            2.0 * (x * z - y * w),
            2.0 * (y * z + x * w),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

fn mat_vec(m: &[f64], v: &[f64]) -> Vec<f64> {
    m.chunks(v.len())
        .map(|row| row.iter().zip(v).map(|(a, b)| a * b).sum())
        .collect()
}

fn assert_close(what: &str, a: &[f64], b: &[f64], tol: f64) {
    assert_eq!(a.len(), b.len(), "{what}");
    let scale = b.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
    let worst = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
        / scale;
    assert!(worst < tol, "{what}: {worst:e}\n{a:?}\n{b:?}");
}

/// `(f(q + v dt) − f(q − v dt)) / 2dt`.
fn along(robot: &Robot, q: &[f64], v: &[f64], f: &dyn Fn(&[f64]) -> Vec<f64>) -> Vec<f64> {
    let dt = 1e-5;
    let plus = f(&robot.step(q, v, dt));
    let minus = f(&robot.step(q, v, -dt));
    plus.iter()
        .zip(&minus)
        .map(|(p, m)| (p - m) / (2.0 * dt))
        .collect()
}

/// `(f(v + d ε) − f(v − d ε)) / 2ε`: the rate along `d` in a vector space.
fn along_v(v: &[f64], d: &[f64], f: &dyn Fn(&[f64]) -> Vec<f64>) -> Vec<f64> {
    let eps = 1e-5;
    let shifted = |s: f64| -> Vec<f64> {
        let vs: Vec<f64> = v.iter().zip(d).map(|(x, y)| x + s * y).collect();
        f(&vs)
    };
    let (plus, minus) = (shifted(eps), shifted(-eps));
    plus.iter()
        .zip(&minus)
        .map(|(p, m)| (p - m) / (2.0 * eps))
        .collect()
}

#[test]
fn the_functions_agree_with_each_other_and_with_the_motion() {
    for (model, ee) in robots() {
        for kind in [BaseKind::Floating, BaseKind::Planar] {
            let r = Robot::new(&model, ee, kind);
            let nv = r.nv;
            for seed in 0..6 {
                let what = |s: &str| format!("{} {} {s} seed {seed}", model.name, kind.name());
                let (q, v, a) = r.state(seed);
                let zeros = vec![0.0; nv];
                let h = r.one("mass_matrix", &[&q]);
                let nle = r.one("nonlinear_effects", &[&q, &v]);
                let g = r.one("gravity", &[&q]);
                let tau = r.one("inverse_dynamics", &[&q, &v, &a]);
                let ha: Vec<f64> = mat_vec(&h, &a)
                    .iter()
                    .zip(&nle)
                    .map(|(x, y)| x + y)
                    .collect();
                assert_close(&what("τ = H v̇ + nle"), &tau, &ha, 1e-12);
                assert_close(
                    &what("nle(v = 0) = g"),
                    &r.one("nonlinear_effects", &[&q, &zeros]),
                    &g,
                    1e-12,
                );
                let c = r.one("coriolis", &[&q, &v]);
                let cv = mat_vec(&c, &v);
                let diff: Vec<f64> = nle.iter().zip(&g).map(|(x, y)| x - y).collect();
                assert_close(&what("C v = nle − g"), &cv, &diff, 1e-12);
                let fd = r.one("forward_dynamics", &[&q, &v, &tau]);
                assert_close(&what("forward dynamics inverts τ"), &fd, &a, 1e-8);
                // Ḣ − 2C skew.
                let hdot = along(&r, &q, &v, &|q| r.one("mass_matrix", &[q]));
                let mut worst = 0.0_f64;
                for i in 0..nv {
                    for j in 0..nv {
                        let n = |i: usize, j: usize| hdot[i * nv + j] - 2.0 * c[i * nv + j];
                        worst = worst.max((n(i, j) + n(j, i)).abs());
                    }
                }
                let scale = hdot.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
                assert!(worst / scale < 1e-7, "{}: {worst:e}", what("Ḣ − 2C skew"));
                // Kinetic energy.
                let t = r.one("kinetic_energy", &[&q, &v])[0];
                let vhv: f64 = v.iter().zip(mat_vec(&h, &v)).map(|(x, y)| x * y).sum();
                assert_close(&what("T = ½ vᵀHv"), &[t], &[0.5 * vhv], 1e-12);
                // g = ∂U/∂q: dU/dt = gᵀ v.
                let du = along(&r, &q, &v, &|q| r.one("potential_energy", &[q]));
                let gv: f64 = g.iter().zip(&v).map(|(x, y)| x * y).sum();
                assert_close(&what("dU/dt = gᵀv"), &du, &[gv], 1e-7);
                // The Jacobian against the pose's motion.
                let j = r.one("jacobian", &[&q]);
                let jv = mat_vec(&j, &v);
                let dp = along(&r, &q, &v, &|q| r.call("fk", &[q]).remove(0));
                assert_close(&what("J v (linear) = ṗ"), &jv[..3], &dp, 1e-7);
                let dr = along(&r, &q, &v, &|q| r.call("fk", &[q]).remove(1));
                let rot = r.call("fk", &[&q]).remove(1);
                // Ṙ Rᵀ = [ω]×.
                let w = [jv[3], jv[4], jv[5]];
                let skew = |i: usize, k: usize| {
                    (0..3).map(|l| dr[i * 3 + l] * rot[k * 3 + l]).sum::<f64>()
                };
                assert_close(
                    &what("J v (angular) = ω"),
                    &[skew(2, 1), skew(0, 2), skew(1, 0)],
                    &w,
                    1e-7,
                );
                // J̇ v = d(J v)/dt at constant v.
                let jdot = r.one("jdot_qd", &[&q, &v]);
                let djv = along(&r, &q, &v, &|q| mat_vec(&r.one("jacobian", &[q]), &v));
                assert_close(&what("J̇ v"), &jdot, &djv, 1e-6);
                // The centroidal map's linear momentum is m ċ.
                let ag = r.one("centroidal_map", &[&q]);
                let hg = mat_vec(&ag, &v);
                let dc = along(&r, &q, &v, &|q| r.one("center_of_mass", &[q]));
                // The base's first velocity is along x: H[0][0] is the mass.
                let mass = h[0];
                let mc: Vec<f64> = dc.iter().map(|x| x * mass).collect();
                assert_close(&what("A_g v (linear) = m ċ"), &hg[..3], &mc, 1e-7);
            }
        }
    }
}

#[test]
fn a_base_at_rest_leaves_the_joint_block_of_the_fixed_robot() {
    for (model, ee) in robots() {
        let fixed = Functions::build(&model, ee, &Kind::defaults_for(BaseKind::Floating)).unwrap();
        let fixed_eval = |name: &str, args: &[&[f64]]| {
            let f = fixed.get(name).unwrap();
            fixed.eval(f, args).remove(0)
        };
        for kind in [BaseKind::Floating, BaseKind::Planar] {
            let r = Robot::new(&model, ee, kind);
            let (nb_q, nb) = (kind.nq(), kind.nv());
            let n = model.dof();
            for seed in 0..4 {
                let (q, v, a) = r.state(seed);
                let (qj, vj, aj) = (&q[nb_q..], &v[nb..], &a[nb..]);
                let mut q0 = vec![0.0; nb_q];
                if kind == BaseKind::Floating {
                    q0[6] = 1.0;
                }
                q0.extend_from_slice(qj);
                let mut v0 = vec![0.0; nb];
                v0.extend_from_slice(vj);
                let mut a0 = vec![0.0; nb];
                a0.extend_from_slice(aj);
                let tau = r.one("inverse_dynamics", &[&q0, &v0, &a0]);
                let want = fixed_eval("inverse_dynamics", &[qj, vj, aj]);
                assert_close("joint rows of τ", &tau[nb..], &want, 1e-12);
                let h = r.one("mass_matrix", &[&q0]);
                let hf = fixed_eval("mass_matrix", &[qj]);
                let block: Vec<f64> = (nb..nb + n)
                    .flat_map(|i| h[i * (nb + n) + nb..(i + 1) * (nb + n)].to_vec())
                    .collect();
                assert_close("joint block of H", &block, &hf, 1e-12);
                let fk = r.call("fk", &[&q0]);
                let fkf = fixed.eval(fixed.get("fk").unwrap(), &[qj]);
                assert_close("fk at the identity base", &fk[0], &fkf[0], 1e-12);
                let g = r.one("gravity", &[&q0]);
                let total: f64 = h[0];
                if kind == BaseKind::Floating {
                    // The base holds the whole weight: f = −m Rᵀg = (0, 0, m g).
                    assert_close("base force of g", &g[..3], &[0.0, 0.0, 9.81 * total], 1e-12);
                }
            }
        }
    }
}

#[test]
fn the_derivatives_are_the_rates_along_the_tangent_space() {
    let derivatives = [
        Kind::GravityDerivatives,
        Kind::InverseDynamicsDerivatives,
        Kind::InverseMassMatrix,
        Kind::ForwardDynamicsDerivatives,
        Kind::InverseDynamics,
        Kind::ForwardDynamics,
        Kind::Gravity,
        Kind::MassMatrix,
    ];
    for (model, ee) in robots().into_iter().filter(|(m, _)| m.dof() <= 7) {
        for kind in [BaseKind::Floating, BaseKind::Planar] {
            let moving = model.with_base(kind).unwrap();
            let r = Robot {
                functions: Functions::build(&moving, ee, &derivatives).unwrap(),
                kind,
                nq: moving.nq(),
                nv: moving.nv(),
            };
            let nv = r.nv;
            for seed in 0..4 {
                let what = |s: &str| format!("{} {} {s} seed {seed}", model.name, kind.name());
                let (q, v, a) = r.state(seed);
                // A direction in the tangent space mixing every coordinate.
                let (_, d, _) = r.state(seed + 50);
                let tau = r.one("inverse_dynamics", &[&q, &v, &a]);
                let id = r.call("inverse_dynamics_derivatives", &[&q, &v, &a]);
                let rate = along(&r, &q, &d, &|q| r.one("inverse_dynamics", &[q, &v, &a]));
                assert_close(&what("∂τ/∂q d"), &mat_vec(&id[0], &d), &rate, 1e-7);
                let rate = along_v(&v, &d, &|v| r.one("inverse_dynamics", &[&q, v, &a]));
                assert_close(&what("∂τ/∂v d"), &mat_vec(&id[1], &d), &rate, 1e-7);
                let dg = r.one("gravity_derivatives", &[&q]);
                let rate = along(&r, &q, &d, &|q| r.one("gravity", &[q]));
                assert_close(&what("∂g/∂q d"), &mat_vec(&dg, &d), &rate, 1e-7);
                // H⁻¹ H = I.
                let h = r.one("mass_matrix", &[&q]);
                let hinv = r.one("inverse_mass_matrix", &[&q]);
                let mut product = vec![0.0; nv * nv];
                for i in 0..nv {
                    for j in 0..nv {
                        product[i * nv + j] =
                            (0..nv).map(|k| hinv[i * nv + k] * h[k * nv + j]).sum();
                    }
                }
                let eye: Vec<f64> = (0..nv * nv)
                    .map(|k| f64::from(u8::from(k % (nv + 1) == 0)))
                    .collect();
                assert_close(&what("H⁻¹ H = I"), &product, &eye, 1e-9);
                // Forward dynamics at the τ of (q, v, a).
                let fd = r.call("forward_dynamics_derivatives", &[&q, &v, &tau]);
                let rate = along(&r, &q, &d, &|q| r.one("forward_dynamics", &[q, &v, &tau]));
                assert_close(&what("∂q̈/∂q d"), &mat_vec(&fd[0], &d), &rate, 1e-6);
                let rate = along_v(&v, &d, &|v| r.one("forward_dynamics", &[&q, v, &tau]));
                assert_close(&what("∂q̈/∂v d"), &mat_vec(&fd[1], &d), &rate, 1e-6);
                assert_close(&what("∂q̈/∂τ = H⁻¹"), &fd[2], &hinv, 1e-9);
            }
        }
    }
}
