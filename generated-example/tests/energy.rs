//! Energy as a test oracle for the generated dynamics of the Panda (build
//! script route), along a simulated trajectory:
//!
//! * power balance: `d/dt T = q̇ᵀ(τ − g)` when `q̈` is the forward dynamics
//!   of `τ` (so `H`, `C`, `g`, the forward dynamics and `T` agree with each
//!   other), and `d/dt U = q̇ᵀ g` (`g = ∂U/∂q`);
//! * `q̇ᵀ(Ḣ − 2C)q̇ = 0` (the Coriolis matrix is Christoffel-consistent);
//! * with `τ = 0` the total energy `T + U` is conserved by the integration.
//!
//! Time derivatives are central differences along the motion (step `ε`), so
//! the tolerances are those of the differences, far below the terms' size.

use generated_example::panda::Panda;
use kinodyn::Rng;

const N: usize = 7;
type V = [f64; N];

fn dot(a: &V, b: &V) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn axpy(a: f64, x: &V, y: &V) -> V {
    std::array::from_fn(|i| y[i] + a * x[i])
}

fn mat_vec(m: &[[f64; N]; N], v: &V) -> V {
    std::array::from_fn(|i| dot(&m[i], v))
}

/// A torque that keeps the arm moving without running away: PD towards a
/// fixed posture plus gravity compensation.
fn torque(q: &V, qd: &V) -> V {
    let g = Panda::gravity(q);
    std::array::from_fn(|i| g[i] - 20.0 * (q[i] - 0.3) - 2.0 * qd[i])
}

/// One RK4 step of `(q, q̇)` under `τ(q, q̇)`.
fn step(q: &V, qd: &V, dt: f64, tau: impl Fn(&V, &V) -> V) -> (V, V) {
    let f = |q: &V, qd: &V| (*qd, Panda::forward_dynamics(q, qd, &tau(q, qd)));
    let (k1q, k1v) = f(q, qd);
    let (k2q, k2v) = f(&axpy(dt / 2.0, &k1q, q), &axpy(dt / 2.0, &k1v, qd));
    let (k3q, k3v) = f(&axpy(dt / 2.0, &k2q, q), &axpy(dt / 2.0, &k2v, qd));
    let (k4q, k4v) = f(&axpy(dt, &k3q, q), &axpy(dt, &k3v, qd));
    let comb = |x: &V, a: &V, b: &V, c: &V, d: &V| -> V {
        std::array::from_fn(|i| x[i] + dt / 6.0 * (a[i] + 2.0 * b[i] + 2.0 * c[i] + d[i]))
    };
    (
        comb(q, &k1q, &k2q, &k3q, &k4q),
        comb(qd, &k1v, &k2v, &k3v, &k4v),
    )
}

fn start(seed: u64) -> (V, V) {
    let mut rng = Rng::new(seed);
    let q = std::array::from_fn(|_| rng.uniform(-1.5, 1.5));
    let qd = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
    (q, qd)
}

#[test]
fn power_balance_along_a_trajectory() {
    let eps = 1e-6;
    for seed in 1..=3 {
        let (mut q, mut qd) = start(seed);
        for _ in 0..200 {
            let tau = torque(&q, &qd);
            let qdd = Panda::forward_dynamics(&q, &qd, &tau);
            let g = Panda::gravity(&q);
            // d/dt T along the motion.
            let ahead = Panda::kinetic_energy(&axpy(eps, &qd, &q), &axpy(eps, &qdd, &qd));
            let behind = Panda::kinetic_energy(&axpy(-eps, &qd, &q), &axpy(-eps, &qdd, &qd));
            let dt_kinetic = (ahead - behind) / (2.0 * eps);
            let power: f64 = (0..N).map(|i| qd[i] * (tau[i] - g[i])).sum();
            let scale = 1.0 + power.abs() + dot(&qd, &qd) * 10.0;
            assert!(
                (dt_kinetic - power).abs() < 1e-5 * scale,
                "seed {seed}: dT/dt {dt_kinetic} vs q̇ᵀ(τ − g) {power}"
            );
            // d/dt U = q̇ᵀ g.
            let du = (Panda::potential_energy(&axpy(eps, &qd, &q))
                - Panda::potential_energy(&axpy(-eps, &qd, &q)))
                / (2.0 * eps);
            assert!(
                (du - dot(&qd, &g)).abs() < 1e-5 * (1.0 + dot(&qd, &g).abs()),
                "seed {seed}: dU/dt {du} vs q̇ᵀg {}",
                dot(&qd, &g)
            );
            // q̇ᵀ(Ḣ − 2C)q̇ = 0, Ḣ along the motion.
            let h_ahead = Panda::mass_matrix(&axpy(eps, &qd, &q));
            let h_behind = Panda::mass_matrix(&axpy(-eps, &qd, &q));
            let h_dot: [[f64; N]; N] = std::array::from_fn(|r| {
                std::array::from_fn(|c| (h_ahead[r][c] - h_behind[r][c]) / (2.0 * eps))
            });
            let c = Panda::coriolis(&q, &qd);
            let skew = dot(&qd, &mat_vec(&h_dot, &qd)) - 2.0 * dot(&qd, &mat_vec(&c, &qd));
            assert!(
                skew.abs() < 1e-6 * (1.0 + dot(&qd, &qd)),
                "seed {seed}: q̇ᵀ(Ḣ − 2C)q̇ = {skew}"
            );
            (q, qd) = step(&q, &qd, 2e-3, torque);
        }
    }
}

#[test]
fn energy_is_conserved_without_torque() {
    let (mut q, mut qd) = start(7);
    let energy = |q: &V, qd: &V| Panda::kinetic_energy(q, qd) + Panda::potential_energy(q);
    let initial = energy(&q, &qd);
    let mut worst: f64 = 0.0;
    for _ in 0..1000 {
        (q, qd) = step(&q, &qd, 1e-3, |_, _| [0.0; N]);
        worst = worst.max((energy(&q, &qd) - initial).abs());
    }
    // One second of free motion under gravity: RK4 at 1 ms keeps the total
    // energy to a millionth of its size.
    assert!(
        worst < 1e-6 * (1.0 + initial.abs()),
        "energy drift {worst} J (E₀ = {initial} J)"
    );
    assert!(Panda::kinetic_energy(&q, &qd) > 0.0);
}

/// The kinetic energy is `½ q̇ᵀ H q̇`, computed in another way.
#[test]
fn kinetic_energy_is_the_mass_matrix_form() {
    for seed in 10..20 {
        let (q, qd) = start(seed);
        let quadratic = 0.5 * dot(&qd, &mat_vec(&Panda::mass_matrix(&q), &qd));
        let t = Panda::kinetic_energy(&q, &qd);
        assert!(
            (t - quadratic).abs() < 1e-12 * (1.0 + t),
            "{t} vs {quadratic}"
        );
    }
}
