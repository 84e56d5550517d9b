//! `scalar = generic`: every function generic over `T: kinodyn::Real`.
//! Instantiated with `f64` it is bit for bit the `f64` code; with the lane
//! type, lane `k` is the scalar call on configuration `k`; with a dual
//! number (defined here, as a user would) it differentiates itself, and
//! those derivatives equal the generated derivative functions (on a floating
//! base too, along its tangent space). And the laws
//! with `batch = 4`: lane `k` of `<law>_batch` is the scalar law's bits.

use core::ops::{Add, Div, Mul, Neg, Sub};

use kinodyn::Real;
use kinodyn::Rng;
use kinodyn::batch::Lanes;

#[allow(dead_code)]
mod generic {
    include!(concat!(env!("OUT_DIR"), "/ur5_generic.rs"));
}
use generic::Ur5Generic as G;

#[allow(dead_code)]
mod law_batch {
    include!(concat!(env!("OUT_DIR"), "/ur5_law_batch.rs"));
}

/// The same robot in plain `f64`.
#[kinodyn::derive_robot(
    "../robots/ur5.urdf",
    ee = "tool0",
    functions = [kinematics, dynamics, energy, derivatives],
    control = [clik, computed_torque, slotine_li]
)]
pub struct Ur5;

const N: usize = 6;

fn random(rng: &mut Rng, scale: f64) -> [f64; N] {
    std::array::from_fn(|_| rng.uniform(-scale, scale))
}

fn same_bits<const A: usize>(what: &str, a: &[f64; A], b: &[f64; A]) {
    for i in 0..A {
        assert_eq!(
            a[i].to_bits(),
            b[i].to_bits(),
            "{what}[{i}]: {} vs {}",
            a[i],
            b[i]
        );
    }
}

fn same_matrix(what: &str, a: &[[f64; N]; N], b: &[[f64; N]; N]) {
    for r in 0..N {
        same_bits(&format!("{what}[{r}]"), &a[r], &b[r]);
    }
}

#[test]
fn generic_in_f64_is_the_f64_code_bit_for_bit() {
    let mut rng = Rng::new(1);
    for _ in 0..200 {
        let (q, qd, qdd) = (
            random(&mut rng, 3.0),
            random(&mut rng, 2.0),
            random(&mut rng, 5.0),
        );
        let (p, r) = G::fk(&q);
        let (p0, r0) = Ur5::fk(&q);
        same_bits("fk position", &p, &p0);
        for i in 0..3 {
            same_bits("fk rotation", &r[i], &r0[i]);
        }
        same_matrix("jacobian", &G::jacobian(&q), &Ur5::jacobian(&q));
        same_bits("jdot_qd", &G::jdot_qd(&q, &qd), &Ur5::jdot_qd(&q, &qd));
        same_matrix("mass_matrix", &G::mass_matrix(&q), &Ur5::mass_matrix(&q));
        same_matrix("coriolis", &G::coriolis(&q, &qd), &Ur5::coriolis(&q, &qd));
        same_bits("gravity", &G::gravity(&q), &Ur5::gravity(&q));
        same_bits(
            "inverse_dynamics",
            &G::inverse_dynamics(&q, &qd, &qdd),
            &Ur5::inverse_dynamics(&q, &qd, &qdd),
        );
        same_bits(
            "forward_dynamics",
            &G::forward_dynamics(&q, &qd, &qdd),
            &Ur5::forward_dynamics(&q, &qd, &qdd),
        );
        let (dq, dqd) = G::inverse_dynamics_derivatives(&q, &qd, &qdd);
        let (dq0, dqd0) = Ur5::inverse_dynamics_derivatives(&q, &qd, &qdd);
        same_matrix("dtau_dq", &dq, &dq0);
        same_matrix("dtau_dqd", &dqd, &dqd0);
        // The laws, on the control structs in `T = f64`.
        let (p, r, _) = Ur5::task(&random(&mut rng, 3.0));
        let target = kinodyn::control::Target::at(p, r, []);
        let gains = kinodyn::control::Gains::uniform(10.0, 2.0);
        let (a, b) = (G::clik(&q, &target, &gains), Ur5::clik(&q, &target, &gains));
        same_bits("clik", &a.value, &b.value);
        assert_eq!(a.conditioning, b.conditioning);
        let reference = kinodyn::control::JointTarget { q: qd, qd, qdd };
        let joint = kinodyn::control::JointGains {
            kp: [100.0; N],
            kd: [20.0; N],
        };
        same_bits(
            "computed_torque",
            &G::computed_torque(&q, &qd, &reference, &joint),
            &Ur5::computed_torque(&q, &qd, &reference, &joint),
        );
        let estimate = kinodyn::control::Adaptation {
            parameters: Ur5::BASE_PARAMETERS,
            gain: [0.5; Ur5::BASE_PARAMETER_COUNT],
        };
        let (tau, rate) = G::slotine_li(&q, &qd, &reference, &joint, &estimate);
        let (tau0, rate0) = Ur5::slotine_li(&q, &qd, &reference, &joint, &estimate);
        same_bits("slotine_li.tau", &tau, &tau0);
        same_bits("slotine_li.parameter_rate", &rate, &rate0);
    }
}

#[test]
fn generic_in_lanes_is_the_scalar_code_per_lane() {
    let mut rng = Rng::new(2);
    for _ in 0..50 {
        let qs: [[f64; N]; 4] = std::array::from_fn(|_| random(&mut rng, 3.0));
        let lanes: [Lanes<f64, 4>; N] =
            std::array::from_fn(|j| Lanes(std::array::from_fn(|k| qs[k][j])));
        let h = G::mass_matrix(&lanes);
        let g = G::gravity(&lanes);
        for (k, q) in qs.iter().enumerate() {
            let h0 = Ur5::mass_matrix(q);
            let g0 = Ur5::gravity(q);
            for r in 0..N {
                assert_eq!(
                    g[r].0[k].to_bits(),
                    g0[r].to_bits(),
                    "gravity[{r}] lane {k}"
                );
                for c in 0..N {
                    assert_eq!(
                        h[r][c].0[k].to_bits(),
                        h0[r][c].to_bits(),
                        "H[{r}][{c}] lane {k}"
                    );
                }
            }
        }
    }
}

/// A forward-mode dual number with `K` tangents, as a user would write one:
/// `v + Σ d_i ε_i`, `ε_i ε_j = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Dual<const K: usize> {
    v: f64,
    d: [f64; K],
}

impl<const K: usize> Dual<K> {
    fn constant(v: f64) -> Dual<K> {
        Dual { v, d: [0.0; K] }
    }
    fn variable(v: f64, i: usize) -> Dual<K> {
        let mut d = [0.0; K];
        d[i] = 1.0;
        Dual { v, d }
    }
    /// `f(v)` with derivative `df` at `v`.
    fn chain(self, v: f64, df: f64) -> Dual<K> {
        Dual {
            v,
            d: self.d.map(|x| df * x),
        }
    }
}

impl<const K: usize> Add for Dual<K> {
    type Output = Dual<K>;
    fn add(self, o: Dual<K>) -> Dual<K> {
        Dual {
            v: self.v + o.v,
            d: std::array::from_fn(|i| self.d[i] + o.d[i]),
        }
    }
}

impl<const K: usize> Sub for Dual<K> {
    type Output = Dual<K>;
    fn sub(self, o: Dual<K>) -> Dual<K> {
        self + -o
    }
}

impl<const K: usize> Neg for Dual<K> {
    type Output = Dual<K>;
    fn neg(self) -> Dual<K> {
        Dual {
            v: -self.v,
            d: self.d.map(|x| -x),
        }
    }
}

// The product and quotient rules use `+` and `−` inside `×` and `÷`.
#[allow(clippy::suspicious_arithmetic_impl)]
impl<const K: usize> Mul for Dual<K> {
    type Output = Dual<K>;
    fn mul(self, o: Dual<K>) -> Dual<K> {
        Dual {
            v: self.v * o.v,
            d: std::array::from_fn(|i| self.d[i] * o.v + self.v * o.d[i]),
        }
    }
}

#[allow(clippy::suspicious_arithmetic_impl)]
impl<const K: usize> Div for Dual<K> {
    type Output = Dual<K>;
    fn div(self, o: Dual<K>) -> Dual<K> {
        let v = self.v / o.v;
        Dual {
            v,
            d: std::array::from_fn(|i| (self.d[i] - v * o.d[i]) / o.v),
        }
    }
}

impl<const K: usize> Real for Dual<K> {
    const ZERO: Dual<K> = Dual {
        v: 0.0,
        d: [0.0; K],
    };
    fn from_f64(x: f64) -> Dual<K> {
        Dual::constant(x)
    }
    fn sin_cos(self) -> (Dual<K>, Dual<K>) {
        let (s, c) = self.v.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }
    fn sqrt(self) -> Dual<K> {
        let r = self.v.sqrt();
        self.chain(r, 0.5 / r)
    }
    fn max(self, o: Dual<K>) -> Dual<K> {
        if o.v > self.v { o } else { self }
    }
    fn min(self, o: Dual<K>) -> Dual<K> {
        if o.v < self.v { o } else { self }
    }
}

/// d/dq and d/dq̇ of the generic `inverse_dynamics` in dual numbers equal the
/// generated `inverse_dynamics_derivatives` (a formulation of its own:
/// forward-mode differentiation of the graph, then simplification).
#[test]
fn dual_numbers_through_the_generic_code_give_the_derivatives() {
    let mut rng = Rng::new(3);
    let mut worst = 0.0_f64;
    for _ in 0..100 {
        let (q, qd, qdd) = (
            random(&mut rng, 3.0),
            random(&mut rng, 2.0),
            random(&mut rng, 5.0),
        );
        let (dq, dqd) = Ur5::inverse_dynamics_derivatives(&q, &qd, &qdd);
        let c = |x: &[f64; N]| x.map(Dual::<N>::constant);
        let qv: [Dual<N>; N] = std::array::from_fn(|i| Dual::variable(q[i], i));
        let qdv: [Dual<N>; N] = std::array::from_fn(|i| Dual::variable(qd[i], i));
        let by_q = G::inverse_dynamics(&qv, &c(&qd), &c(&qdd));
        let by_qd = G::inverse_dynamics(&c(&q), &qdv, &c(&qdd));
        let tau = Ur5::inverse_dynamics(&q, &qd, &qdd);
        for r in 0..N {
            assert!((by_q[r].v - tau[r]).abs() <= 1e-12 * tau[r].abs().max(1.0));
            for j in 0..N {
                for (got, want) in [(by_q[r].d[j], dq[r][j]), (by_qd[r].d[j], dqd[r][j])] {
                    let e = (got - want).abs() / want.abs().max(1.0);
                    worst = worst.max(e);
                    assert!(e < 1e-10, "[{r}][{j}]: dual {got}, generated {want}");
                }
            }
        }
    }
    println!("worst relative difference {worst:e}");
}

/// `<law>_batch` on the control structs in lanes (`Target<1, [f64; 4]>`,
/// `Command<6, [f64; 4]>`): every lane is the scalar law, bit for bit.
#[test]
fn batch_laws_are_the_scalar_laws_per_lane() {
    use kinodyn::control::{Command, Gains, JointGains, JointTarget, Target};
    use law_batch::Ur5LawBatch as B;
    let mut rng = Rng::new(4);
    let lanes = |x: [[f64; N]; 4]| -> [[f64; 4]; N] {
        std::array::from_fn(|j| std::array::from_fn(|k| x[k][j]))
    };
    for _ in 0..50 {
        let qs: [[f64; N]; 4] = std::array::from_fn(|_| random(&mut rng, 3.0));
        let qds: [[f64; N]; 4] = std::array::from_fn(|_| random(&mut rng, 1.0));
        let targets: [Target<1>; 4] = std::array::from_fn(|_| {
            let (p, r, c) = B::task(&random(&mut rng, 3.0));
            let mut t = Target::at(p, r, c);
            t.velocity = std::array::from_fn(|_| rng.uniform(-0.2, 0.2));
            t
        });
        let gains: [Gains<1>; 4] = std::array::from_fn(|k| Gains::uniform(5.0 + k as f64, 1.0));
        let split = |f: &dyn Fn(usize) -> f64| -> [f64; 4] { std::array::from_fn(f) };
        let t = Target::<1, [f64; 4]> {
            position: std::array::from_fn(|i| split(&|k| targets[k].position[i])),
            rotation: std::array::from_fn(|i| {
                std::array::from_fn(|j| split(&|k| targets[k].rotation[i][j]))
            }),
            constraints: [split(&|k| targets[k].constraints[0])],
            velocity: std::array::from_fn(|i| split(&|k| targets[k].velocity[i])),
            constraint_velocity: [split(&|k| targets[k].constraint_velocity[0])],
            acceleration: std::array::from_fn(|i| split(&|k| targets[k].acceleration[i])),
            constraint_acceleration: [split(&|k| targets[k].constraint_acceleration[0])],
        };
        let g = Gains::<1, [f64; 4]> {
            kp: std::array::from_fn(|i| split(&|k| gains[k].kp[i])),
            kd: std::array::from_fn(|i| split(&|k| gains[k].kd[i])),
            kp_constraints: [split(&|k| gains[k].kp_constraints[0])],
            kd_constraints: [split(&|k| gains[k].kd_constraints[0])],
            null_space: split(&|k| gains[k].null_space),
            damping: split(&|k| gains[k].damping),
            threshold: split(&|k| gains[k].threshold),
            constraint_damping: split(&|k| gains[k].constraint_damping),
            constraint_threshold: split(&|k| gains[k].constraint_threshold),
        };
        let q = lanes(qs);
        let check = |name: &str, batch: Command<N, [f64; 4]>, k: usize, one: Command<N>| {
            for i in 0..N {
                assert_eq!(
                    batch.value[i][k].to_bits(),
                    one.value[i].to_bits(),
                    "{name}[{i}] lane {k}"
                );
            }
            let c = batch.conditioning;
            let got = [
                c.manipulability[k],
                c.singular_value[k],
                c.damping[k],
                c.constraint_conditioning[k],
            ];
            let o = one.conditioning;
            let want = [
                o.manipulability,
                o.singular_value,
                o.damping,
                o.constraint_conditioning,
            ];
            assert_eq!(
                got.map(f64::to_bits),
                want.map(f64::to_bits),
                "{name} report lane {k}"
            );
        };
        let clik = B::clik_batch(&q, &t, &g);
        let priority = B::task_priority_batch(&q, &t, &g);
        let reference = JointTarget::<N, [f64; 4]> {
            q: lanes(qds),
            qd: lanes(qds),
            qdd: q,
        };
        let joint = JointGains::<N, [f64; 4]> {
            kp: [[100.0; 4]; N],
            kd: [[20.0; 4]; N],
        };
        let tau = B::computed_torque_batch(&q, &lanes(qds), &reference, &joint);
        let estimate1 = kinodyn::control::Adaptation {
            parameters: B::BASE_PARAMETERS,
            gain: [0.5; B::BASE_PARAMETER_COUNT],
        };
        let estimate = kinodyn::control::Adaptation::<{ B::BASE_PARAMETER_COUNT }, [f64; 4]> {
            parameters: B::BASE_PARAMETERS.map(|x| [x; 4]),
            gain: [[0.5; 4]; B::BASE_PARAMETER_COUNT],
        };
        let (adaptive, rates) = B::slotine_li_batch(&q, &lanes(qds), &reference, &joint, &estimate);
        for k in 0..4 {
            check("clik", clik, k, B::clik(&qs[k], &targets[k], &gains[k]));
            check(
                "task_priority",
                priority,
                k,
                B::task_priority(&qs[k], &targets[k], &gains[k]),
            );
            let one = JointTarget {
                q: qds[k],
                qd: qds[k],
                qdd: qs[k],
            };
            let joint1 = JointGains {
                kp: [100.0; N],
                kd: [20.0; N],
            };
            let (want_tau, want_rate) = B::slotine_li(&qs[k], &qds[k], &one, &joint1, &estimate1);
            for i in 0..N {
                assert_eq!(
                    adaptive[i][k].to_bits(),
                    want_tau[i].to_bits(),
                    "slotine_li[{i}] lane {k}"
                );
            }
            for (i, want) in want_rate.iter().enumerate() {
                assert_eq!(
                    rates[i][k].to_bits(),
                    want.to_bits(),
                    "slotine_li rate[{i}] lane {k}"
                );
            }
            let want = B::computed_torque(&qs[k], &qds[k], &one, &joint1);
            for i in 0..N {
                assert_eq!(
                    tau[i][k].to_bits(),
                    want[i].to_bits(),
                    "computed_torque[{i}] lane {k}"
                );
            }
        }
    }
}

#[allow(dead_code)]
mod floating_generic {
    include!(concat!(env!("OUT_DIR"), "/ur5_floating_generic.rs"));
}
use floating_generic::Ur5FloatingGeneric as FG;

/// The same floating robot in plain `f64` (the functions of
/// `FLOATING_GENERIC` in tests/build.rs).
#[kinodyn::derive_robot(
    "../robots/ur5.urdf",
    ee = "tool0",
    base = floating,
    functions = [
        fk_jacobian,
        mass_matrix,
        coriolis,
        inverse_dynamics,
        forward_dynamics,
        center_of_mass,
        centroidal_map,
        inverse_dynamics_derivatives
    ],
    control = [clik]
)]
pub struct Ur5Floating;

/// Floating base: `q` of 13 entries (a quaternion off the unit sphere
/// too), `v` of 12.
const NQ_F: usize = 13;
const NV_F: usize = 12;

fn floating_state(rng: &mut Rng) -> ([f64; NQ_F], [f64; NV_F], [f64; NV_F]) {
    let q = std::array::from_fn(|_| rng.uniform(-1.5, 1.5));
    let v = std::array::from_fn(|_| rng.uniform(-2.0, 2.0));
    let a = std::array::from_fn(|_| rng.uniform(-5.0, 5.0));
    (q, v, a)
}

/// On a floating base (`NQ` ≠ `NV`) too, the generic code in `f64` is the
/// `f64` code bit for bit, the laws included.
#[test]
fn generic_on_a_floating_base_is_the_f64_code_bit_for_bit() {
    let mut rng = Rng::new(5);
    for _ in 0..200 {
        let (q, v, a) = floating_state(&mut rng);
        let (p, r, j) = FG::fk_jacobian(&q);
        let (p0, r0, j0) = Ur5Floating::fk_jacobian(&q);
        same_bits("fk position", &p, &p0);
        for i in 0..3 {
            same_bits("fk rotation", &r[i], &r0[i]);
        }
        for i in 0..6 {
            same_bits("jacobian", &j[i], &j0[i]);
        }
        let rows = |what: &str, x: &[[f64; NV_F]; NV_F], y: &[[f64; NV_F]; NV_F]| {
            for i in 0..NV_F {
                same_bits(&format!("{what}[{i}]"), &x[i], &y[i]);
            }
        };
        rows("H", &FG::mass_matrix(&q), &Ur5Floating::mass_matrix(&q));
        rows("C", &FG::coriolis(&q, &v), &Ur5Floating::coriolis(&q, &v));
        let tau = Ur5Floating::inverse_dynamics(&q, &v, &a);
        same_bits("τ", &FG::inverse_dynamics(&q, &v, &a), &tau);
        same_bits(
            "forward dynamics",
            &FG::forward_dynamics(&q, &v, &tau),
            &Ur5Floating::forward_dynamics(&q, &v, &tau),
        );
        same_bits(
            "com",
            &FG::center_of_mass(&q),
            &Ur5Floating::center_of_mass(&q),
        );
        let (ag, ag0) = (FG::centroidal_map(&q), Ur5Floating::centroidal_map(&q));
        for i in 0..6 {
            same_bits("A_g", &ag[i], &ag0[i]);
        }
        let (dq, dv) = FG::inverse_dynamics_derivatives(&q, &v, &a);
        let (dq0, dv0) = Ur5Floating::inverse_dynamics_derivatives(&q, &v, &a);
        rows("dtau_dq", &dq, &dq0);
        rows("dtau_dv", &dv, &dv0);
        let mut target_q = q;
        target_q[7] += 0.1;
        let (p, r, _) = Ur5Floating::task(&target_q);
        let target = kinodyn::control::Target::at(p, r, []);
        let gains = kinodyn::control::Gains::uniform(10.0, 2.0);
        let (x, y) = (
            FG::clik(&q, &target, &gains),
            Ur5Floating::clik(&q, &target, &gains),
        );
        same_bits("clik", &x.value, &y.value);
    }
}

/// Dual numbers through the generic floating-base `inverse_dynamics`, `q`
/// moved along the tangent space (`q ⊕ ε e_k` to first order: the base
/// position by `R e_k`, the quaternion by `½ q ⊗ (e_k, 0)`), give the
/// generated tangent-space `∂τ/∂q` (Pinocchio's convention).
#[test]
fn dual_numbers_on_the_tangent_space_give_the_floating_derivatives() {
    let mut rng = Rng::new(6);
    let mut worst = 0.0_f64;
    for _ in 0..100 {
        let (mut q, v, a) = floating_state(&mut rng);
        let norm = q[3..7].iter().map(|x| x * x).sum::<f64>().sqrt();
        for x in &mut q[3..7] {
            *x /= norm;
        }
        let [x, y, z, w] = [q[3], q[4], q[5], q[6]];
        let unit = kinodyn::nalgebra::Quaternion::new(w, x, y, z);
        let rotation = kinodyn::nalgebra::UnitQuaternion::new_unchecked(unit).to_rotation_matrix();
        // Column k of T(q): the rate of q along tangent direction k.
        let column = |k: usize| -> [f64; NQ_F] {
            let mut t = [0.0; NQ_F];
            match k {
                0..3 => (0..3).for_each(|i| t[i] = rotation[(i, k)]),
                3..6 => {
                    let mut e = [0.0; 3];
                    e[k - 3] = 1.0;
                    // ½ (w e + q_v × e, −q_v · e)
                    let cross = [
                        y * e[2] - z * e[1],
                        z * e[0] - x * e[2],
                        x * e[1] - y * e[0],
                    ];
                    for i in 0..3 {
                        t[3 + i] = 0.5 * (w * e[i] + cross[i]);
                    }
                    t[6] = -0.5 * (x * e[0] + y * e[1] + z * e[2]);
                }
                _ => t[k + 1] = 1.0,
            }
            t
        };
        let qv: [Dual<NV_F>; NQ_F] = std::array::from_fn(|j| Dual {
            v: q[j],
            d: std::array::from_fn(|k| column(k)[j]),
        });
        let by_q = FG::inverse_dynamics(
            &qv,
            &v.map(Dual::<NV_F>::constant),
            &a.map(Dual::<NV_F>::constant),
        );
        let (dq, _) = Ur5Floating::inverse_dynamics_derivatives(&q, &v, &a);
        for r in 0..NV_F {
            for k in 0..NV_F {
                let (got, want) = (by_q[r].d[k], dq[r][k]);
                let e = (got - want).abs() / want.abs().max(1.0);
                worst = worst.max(e);
                assert!(e < 1e-10, "[{r}][{k}]: dual {got}, generated {want}");
            }
        }
    }
    println!("worst relative difference {worst:e}");
}
