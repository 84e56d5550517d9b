//! Hand-written functions in the style of kinodyn's generated inherent
//! functions (straight-line arithmetic on arrays, `::kinodyn::math` for
//! trigonometry and square roots, the `::kinodyn::control` types), compiled
//! in a `#![no_std]` crate against `kinodyn = { default-features = false }`.
//!
//! `cargo build -p kinodyn-no-std-check` (this crate alone: see the README)
//! is the check that everything generated code calls exists without `std`.
//! The tests (which link `std` for the harness) check the formulas.
#![no_std]

#[cfg(test)]
extern crate std;

/// The firmware's panic handler (generated code never panics; this is what
/// a `staticlib` without std must provide).
#[cfg(feature = "panic-handler")]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}

/// An entry point a firmware would call at its control rate: the UR5's
/// computed torque in `f32`, kept in the `staticlib` (`#[no_mangle]`, C ABI)
/// so its size can be read off the archive.
///
/// # Safety
///
/// Every pointer must be valid for the array it points to.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn kinodyn_ur5_computed_torque_f32(
    q: *const [f32; 6],
    qd: *const [f32; 6],
    reference: *const kinodyn::control::JointTarget<6, f32>,
    gains: *const kinodyn::control::JointGains<6, f32>,
    tau: *mut [f32; 6],
) {
    // SAFETY: the caller passes valid pointers.
    unsafe {
        *tau = generated::Ur5Single::computed_torque(&*q, &*qd, &*reference, &*gains);
    }
}

use kinodyn::control::{Command, Conditioning, Gains, JointGains, JointTarget, Target};

/// Link lengths and point masses at the link ends.
const L1: f64 = 0.7;
const L2: f64 = 0.45;
const M1: f64 = 1.3;
const M2: f64 = 0.8;
/// Gravity along `-y`.
const G: f64 = 9.81;

/// A planar two-joint pendulum (revolute joints about `z`, links along `x`,
/// point masses at the link ends, gravity along `-y`).
#[derive(Clone, Copy, Debug, Default)]
pub struct Pendulum;

#[allow(clippy::let_and_return)]
impl Pendulum {
    /// Degrees of freedom.
    pub const DOF: usize = 2;
    /// Joint names.
    pub const JOINT_NAMES: [&'static str; 2] = ["shoulder", "elbow"];
    /// Gravity in the root frame.
    pub const GRAVITY: [f64; 3] = [0.0, -G, 0.0];

    /// Pose of the end effector: position and rotation (root ← ee).
    #[must_use]
    #[allow(clippy::type_complexity)]
    pub fn fk(q: &[f64; 2]) -> ([f64; 3], [[f64; 3]; 3]) {
        let [q0, q1] = *q;
        let t0 = q0 + q1;
        let (s_q0, c_q0, s_t0, c_t0) = ::kinodyn::math::sin_cos_2(q0, t0);
        let t1 = L1 * c_q0 + L2 * c_t0;
        let t2 = L1 * s_q0 + L2 * s_t0;
        (
            [t1, t2, 0.0],
            [[c_t0, -s_t0, 0.0], [s_t0, c_t0, 0.0], [0.0, 0.0, 1.0]],
        )
    }

    /// The joint-space mass matrix `H(q)`.
    #[must_use]
    pub fn mass_matrix(q: &[f64; 2]) -> [[f64; 2]; 2] {
        let [_q0, q1] = *q;
        let (_s_q1, c_q1) = ::kinodyn::math::sin_cos(q1);
        let t0 = M2 * L1 * L2 * c_q1;
        let t1 = M2 * L2 * L2;
        let t2 = (M1 + M2) * L1 * L1 + t1 + 2.0 * t0;
        let t3 = t1 + t0;
        [[t2, t3], [t3, t1]]
    }

    /// Gravity torques `g(q)`.
    #[must_use]
    pub fn gravity(q: &[f64; 2]) -> [f64; 2] {
        let [q0, q1] = *q;
        let t0 = q0 + q1;
        let (_s_q0, c_q0, _s_t0, c_t0) = ::kinodyn::math::sin_cos_2(q0, t0);
        let t1 = M2 * G * L2 * c_t0;
        [(M1 + M2) * G * L1 * c_q0 + t1, t1]
    }

    /// Coriolis and centrifugal torques `C(q, q̇) q̇`.
    #[must_use]
    pub fn coriolis_qd(q: &[f64; 2], qd: &[f64; 2]) -> [f64; 2] {
        let [_q0, q1] = *q;
        let [qd0, qd1] = *qd;
        let (s_q1, _c_q1) = ::kinodyn::math::sin_cos(q1);
        let t0 = M2 * L1 * L2 * s_q1;
        [-t0 * (2.0 * qd0 * qd1 + qd1 * qd1), t0 * qd0 * qd0]
    }

    /// Damped least-squares CLIK on the position in the plane:
    /// `q̇ = Jᵀ (J Jᵀ + λ² S⁻²)⁻¹ (ẋ_d + K e)`; the damping rises as the
    /// smallest singular value of `S J` (rows divided by the reach) falls
    /// below the threshold.
    #[must_use]
    pub fn clik(q: &[f64; 2], target: &Target<0>, gains: &Gains<0>) -> Command<2> {
        let [q0, q1] = *q;
        let t0 = q0 + q1;
        let (s_q0, c_q0, s_t0, c_t0) = ::kinodyn::math::sin_cos_2(q0, t0);
        let x = L1 * c_q0 + L2 * c_t0;
        let y = L1 * s_q0 + L2 * s_t0;
        // J = [[j00, j01], [j10, j11]].
        let j00 = -y;
        let j01 = -L2 * s_t0;
        let j10 = x;
        let j11 = L2 * c_t0;
        let a = j00 * j00 + j01 * j01;
        let b = j00 * j10 + j01 * j11;
        let c = j10 * j10 + j11 * j11;
        let det = a * c - b * b;
        let manipulability = ::kinodyn::math::sqrt(f64::max(0.0, det));
        // Rows divided by the reach L1 + L2: σ̂² = 1 / tr((S J Jᵀ S + δ I)⁻¹).
        let (r0, r1) = ((L1 + L2) * (L1 + L2), (L1 + L2) * (L1 + L2));
        let s00 = a / r0 + 1e-12;
        let s11 = c / r1 + 1e-12;
        let s01 = b / r0;
        let sigma2 = (s00 * s11 - s01 * s01) / (s00 + s11);
        let ramp = f64::max(0.0, 1.0 - sigma2 / (gains.threshold * gains.threshold));
        let damping = gains.damping * gains.damping * ramp;
        // L D Lᵀ of J Jᵀ + λ² S⁻².
        let d0 = a + damping * r0;
        let l10 = b / d0;
        let d1 = c + damping * r1 - l10 * b;
        let e0 = target.velocity[0] + gains.kp[0] * (target.position[0] - x);
        let e1 = target.velocity[1] + gains.kp[1] * (target.position[1] - y);
        let z0 = e0;
        let z1 = e1 - l10 * z0;
        let w1 = z1 / d1;
        let w0 = z0 / d0 - l10 * w1;
        Command {
            value: [j00 * w0 + j10 * w1, j01 * w0 + j11 * w1],
            conditioning: Conditioning {
                manipulability,
                singular_value: ::kinodyn::math::sqrt(sigma2),
                damping,
                constraint_conditioning: f64::INFINITY,
            },
        }
    }

    /// Computed torque: `τ = H (q̈_d + K_v ė + K_p e) + C q̇ + g`.
    #[must_use]
    pub fn computed_torque(
        q: &[f64; 2],
        qd: &[f64; 2],
        target: &JointTarget<2>,
        gains: &JointGains<2>,
    ) -> [f64; 2] {
        let h = Self::mass_matrix(q);
        let c = Self::coriolis_qd(q, qd);
        let g = Self::gravity(q);
        let a0 = target.qdd[0]
            + gains.kd[0] * (target.qd[0] - qd[0])
            + gains.kp[0] * (target.q[0] - q[0]);
        let a1 = target.qdd[1]
            + gains.kd[1] * (target.qd[1] - qd[1])
            + gains.kp[1] * (target.q[1] - q[1]);
        [
            h[0][0] * a0 + h[0][1] * a1 + c[0] + g[0],
            h[1][0] * a0 + h[1][1] * a1 + c[1] + g[1],
        ]
    }

    /// [`Pendulum::fk`]'s position in `f32`, as the `scalar = f32` backend
    /// emits it, and its distance from the base.
    #[must_use]
    pub fn fk_f32(q: &[f32; 2]) -> ([f32; 3], f32) {
        let [q0, q1] = *q;
        let t0 = q0 + q1;
        let [s_q0, c_q0, s_t0, c_t0, _, _, _, _] = ::kinodyn::math::sin_cos_f32_4(q0, t0, 0.0, 0.0);
        let t1 = L1 as f32 * c_q0 + L2 as f32 * c_t0;
        let t2 = L1 as f32 * s_q0 + L2 as f32 * s_t0;
        let reach = ::kinodyn::math::sqrt_f32(f32::max(0.0, t1 * t1 + t2 * t2));
        ([t1, t2, 0.0], f32::min(reach, (L1 + L2) as f32))
    }
}

/// A planar four-joint chain with unit links: angles four at a time, as
/// generated code takes them.
#[derive(Clone, Copy, Debug, Default)]
pub struct Planar4;

impl Planar4 {
    /// End-effector position in the plane and the distance from the base.
    #[must_use]
    pub fn fk(q: &[f64; 4]) -> ([f64; 2], f64) {
        let [q0, q1, q2, q3] = *q;
        let t0 = q0 + q1;
        let t1 = t0 + q2;
        let t2 = t1 + q3;
        let [s_q0, c_q0, s_t0, c_t0, s_t1, c_t1, s_t2, c_t2] =
            ::kinodyn::math::sin_cos_4(q0, t0, t1, t2);
        let x = c_q0 + c_t0 + c_t1 + c_t2;
        let y = s_q0 + s_t0 + s_t1 + s_t2;
        ([x, y], ::kinodyn::math::sqrt(x * x + y * y))
    }
}

/// A motionless target and gains built by the `control` constructors.
#[must_use]
pub fn example_law(q: &[f64; 2]) -> Command<2> {
    let target = Target::<0>::at([0.5, 0.6, 0.0], [[1.0, 0.0, 0.0]; 3], []);
    let gains = Gains::<0>::uniform(2.0, 0.0)
        .damped(0.1, 0.05)
        .damped_constraints(0.0, 0.0)
        .null_space(0.0);
    Pendulum::clik(q, &target, &gains)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn fk_matches_closed_form() {
        let q = [0.3, -1.1];
        let (p, r) = Pendulum::fk(&q);
        let t = q[0] + q[1];
        assert!(close(p[0], L1 * q[0].cos() + L2 * t.cos(), 1e-15));
        assert!(close(p[1], L1 * q[0].sin() + L2 * t.sin(), 1e-15));
        assert!(close(r[1][0], t.sin(), 1e-16) && close(r[0][0], t.cos(), 1e-16));
        let (pf, reach) = Pendulum::fk_f32(&[0.3, -1.1]);
        assert!(close(f64::from(pf[0]), p[0], 1e-6) && close(f64::from(pf[1]), p[1], 1e-6));
        assert!(close(f64::from(reach), p[0].hypot(p[1]), 1e-6));
        let (x, d) = Planar4::fk(&[0.1, 0.2, 0.3, 0.4]);
        let mut want = [0.0; 2];
        let mut a = 0.0;
        for qi in [0.1, 0.2, 0.3, 0.4] {
            a += qi;
            want[0] += f64::cos(a);
            want[1] += f64::sin(a);
        }
        assert!(close(x[0], want[0], 1e-15) && close(x[1], want[1], 1e-15));
        assert!(close(d, want[0].hypot(want[1]), 1e-15));
    }

    /// `½ q̇ᵀ H q̇` is the kinetic energy of the point masses, and `g` the
    /// gradient of the potential energy.
    #[test]
    fn dynamics_match_energies() {
        let q = [0.4, 0.9];
        let qd = [1.5, -0.7];
        let h = Pendulum::mass_matrix(&q);
        let t = q[0] + q[1];
        let v1 = [-L1 * q[0].sin() * qd[0], L1 * q[0].cos() * qd[0]];
        let w = qd[0] + qd[1];
        let v2 = [v1[0] - L2 * t.sin() * w, v1[1] + L2 * t.cos() * w];
        let kinetic =
            0.5 * M1 * (v1[0] * v1[0] + v1[1] * v1[1]) + 0.5 * M2 * (v2[0] * v2[0] + v2[1] * v2[1]);
        let quad = 0.5
            * (h[0][0] * qd[0] * qd[0] + 2.0 * h[0][1] * qd[0] * qd[1] + h[1][1] * qd[1] * qd[1]);
        assert!(close(quad, kinetic, 1e-13));
        let potential = |q: [f64; 2]| {
            G * (M1 * L1 * q[0].sin() + M2 * (L1 * q[0].sin() + L2 * (q[0] + q[1]).sin()))
        };
        let g = Pendulum::gravity(&q);
        for i in 0..2 {
            let (mut a, mut b) = (q, q);
            a[i] += 1e-6;
            b[i] -= 1e-6;
            assert!(close(g[i], (potential(a) - potential(b)) / 2e-6, 1e-7));
        }
        // At rest with no error: gravity compensation only.
        let target = JointTarget {
            q,
            qd: [0.0; 2],
            qdd: [0.0; 2],
        };
        let gains = JointGains {
            kp: [10.0; 2],
            kd: [3.0; 2],
        };
        let tau = Pendulum::computed_torque(&q, &[0.0; 2], &target, &gains);
        assert!(close(tau[0], g[0], 1e-14) && close(tau[1], g[1], 1e-14));
    }

    /// Undamped, `J q̇ = K e`; the conditioning reports the determinant.
    #[test]
    fn clik_solves_the_task() {
        let q = [0.2, 1.0];
        let target = Target::<0>::at([0.5, 0.6, 0.0], [[0.0; 3]; 3], []);
        let gains = Gains::<0>::uniform(2.0, 0.0);
        let cmd = Pendulum::clik(&q, &target, &gains);
        let (p, _) = Pendulum::fk(&q);
        let t = q[0] + q[1];
        let j = [
            [-L1 * q[0].sin() - L2 * t.sin(), -L2 * t.sin()],
            [L1 * q[0].cos() + L2 * t.cos(), L2 * t.cos()],
        ];
        for i in 0..2 {
            let jqd = j[i][0] * cmd.value[0] + j[i][1] * cmd.value[1];
            assert!(close(jqd, 2.0 * (target.position[i] - p[i]), 1e-12));
        }
        assert_eq!(cmd.conditioning.damping, 0.0);
        assert!(close(
            cmd.conditioning.manipulability,
            L1 * L2 * q[1].sin().abs(),
            1e-14
        ));
        // Near the stretched-out singularity the damping takes over.
        let damped = example_law(&[0.2, 1e-3]);
        assert!(damped.conditioning.damping > 0.0 && damped.value.iter().all(|v| v.is_finite()));
    }
}

/// Generated code (`build.rs`, `Builder::no_std`), compiled without `std`.
pub mod generated {
    include!(concat!(env!("OUT_DIR"), "/ur5.rs"));
    include!(concat!(env!("OUT_DIR"), "/ur5_f32.rs"));
    include!(concat!(env!("OUT_DIR"), "/pendulum_batch.rs"));

    #[cfg(test)]
    mod tests {
        use super::{PendulumBatch, Ur5, Ur5Single};

        /// The generated functions run (their values are checked against
        /// the reference where `std` is available: `kinodyn-tests`).
        #[test]
        fn generated_functions_run_without_std() {
            let q = [0.1, -0.4, 0.7, 0.2, -0.3, 0.5];
            let h = Ur5::mass_matrix(&q);
            assert!(h[0][0] > 0.0 && (h[0][1] - h[1][0]).abs() < 1e-12);
            let hs = Ur5Single::mass_matrix(&q.map(|x| x as f32));
            assert!((f64::from(hs[2][2]) - h[2][2]).abs() < 1e-5);
            let lanes = [[0.1, 0.2, 0.3, 0.4], [0.5, 0.6, 0.7, 0.8]];
            let b = PendulumBatch::mass_matrix_batch(&lanes);
            let one = PendulumBatch::mass_matrix(&[0.3, 0.7]);
            assert_eq!(b[0][1][2], one[0][1]);
        }

        /// The `f32` computed-torque law (its own `JointTarget<6, f32>`)
        /// gives the `f64` law's torques to single precision.
        #[test]
        fn computed_torque_in_f32() {
            use kinodyn::control::{JointGains, JointTarget};
            let q = [0.1, -0.4, 0.7, 0.2, -0.3, 0.5];
            let qd = [0.3, 0.1, -0.2, 0.4, 0.0, -0.1];
            let reference = JointTarget {
                q: [0.2, -0.3, 0.6, 0.1, -0.2, 0.4],
                qd: [0.0; 6],
                qdd: [0.5, -0.5, 0.2, 0.0, 0.1, 0.3],
            };
            let gains = JointGains {
                kp: [100.0; 6],
                kd: [20.0; 6],
            };
            let tau = Ur5::computed_torque(&q, &qd, &reference, &gains);
            let single = |x: [f64; 6]| x.map(|v| v as f32);
            let reference_f32 = JointTarget {
                q: single(reference.q),
                qd: single(reference.qd),
                qdd: single(reference.qdd),
            };
            let gains_f32 = JointGains {
                kp: [100.0_f32; 6],
                kd: [20.0_f32; 6],
            };
            let tau32 =
                Ur5Single::computed_torque(&single(q), &single(qd), &reference_f32, &gains_f32);
            for i in 0..6 {
                let e = (f64::from(tau32[i]) - tau[i]).abs() / tau[i].abs().max(1.0);
                assert!(e < 1e-5, "joint {i}: {} vs {}", tau32[i], tau[i]);
            }
        }
    }
}
