//! Shared pieces of the peer benchmark: the generated robots, the fixed
//! input set, the `k` crate wrapped at the boundary, the JSON files the C++
//! harnesses read and are checked against, and the agreement checks.
//!
//! Every engine (kinodyn generated, kinodyn reference, `k`, Pinocchio, CasADi)
//! is timed on the same [`SAMPLES`] configurations, cycled.

use std::path::Path;

use kinodyn::{Robot, Samples};

/// The Franka Panda (fingers locked), end effector `panda_hand_tcp`, every
/// function generated (`build.rs`: `Kind::ALL`, derivatives included).
pub mod panda {
    include!(concat!(env!("OUT_DIR"), "/panda.rs"));
}

/// The Universal Robots UR5, end effector `tool0`, every function generated.
pub mod ur5 {
    include!(concat!(env!("OUT_DIR"), "/ur5.rs"));
}

/// Solo12 on a free flyer given as an option (`--base floating`), end
/// effector `FR_FOOT`: NQ = 19, NV = 18; the default functions of a moving
/// base. No `kinodyn::Robot` impl (it takes one size for q and v): the
/// inherent functions take `q: &[f64; NQ]` and `v`, `v̇`, `τ` of `NV`.
pub mod solo12 {
    include!(concat!(env!("OUT_DIR"), "/solo12.rs"));
}

/// ANYmal B + Kinova JACO2 on a free flyer given as an option, end effector
/// `j2s6s200_end_effector`: NQ = 25, NV = 24.
pub mod anymal_kinova {
    include!(concat!(env!("OUT_DIR"), "/anymal_kinova.rs"));
}

/// Number of configurations cycled by every timing loop.
pub const SAMPLES: usize = 64;
/// Seed of the input set (`kinodyn::Samples::random`: q uniform within the
/// joint limits, q̇, q̈ uniform in [−2, 2], τ uniform in [−10, 10]).
pub const SEED: u64 = 20_240_607;

/// The robots of the table: name, URDF path relative to the repository root, end effector.
pub const ROBOTS: [(&str, &str, &str); 2] = [
    ("panda", "robots/panda.urdf", "panda_hand_tcp"),
    ("ur5", "robots/ur5.urdf", "tool0"),
];

/// The repository root (this crate lives in `tools/peer-bench/rust`).
pub fn repo_root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../.."))
}

/// The input set of robot `R`.
pub fn inputs<R: Robot<N>, const N: usize>() -> Samples<N> {
    Samples::random::<R>(SAMPLES, SEED)
}

/// A `k` serial chain from the root to the end-effector link, with the joint
/// order mapped onto kinodyn's.
pub struct KArm<const N: usize> {
    /// The chain root → end effector (fixed joints included, as `k` keeps them).
    pub chain: k::SerialChain<f64>,
    /// `k_order[i]` = kinodyn index of k's i-th movable joint.
    pub k_order: [usize; N],
    /// True when the two orders agree (then q is passed through unchanged).
    pub same_order: bool,
}

impl<const N: usize> KArm<N> {
    /// Loads `urdf` with `k` (through urdf-rs 0.9) and builds the chain to `ee`.
    pub fn new(urdf: &Path, ee: &str, joint_names: &[&str; N]) -> KArm<N> {
        let tree = k::Chain::<f64>::from_urdf_file(urdf)
            .unwrap_or_else(|e| panic!("k cannot load {}: {e}", urdf.display()));
        let end = tree
            .find_link(ee)
            .unwrap_or_else(|| panic!("k: no link {ee}"))
            .clone();
        let chain = k::SerialChain::from_end(&end);
        let names: Vec<String> = chain.iter_joints().map(|j| j.name.clone()).collect();
        assert_eq!(
            names.len(),
            N,
            "k's chain to {ee} has {} movable joints: {names:?}",
            names.len()
        );
        let k_order = std::array::from_fn(|i| {
            joint_names
                .iter()
                .position(|n| *n == names[i])
                .unwrap_or_else(|| panic!("k joint {} is not a kinodyn joint", names[i]))
        });
        let same_order = (0..N).all(|i| k_order[i] == i);
        KArm {
            chain,
            k_order,
            same_order,
        }
    }

    /// Sets the joint positions (kinodyn order; no limit check, as kinodyn does none).
    #[inline]
    pub fn set(&self, q: &[f64; N]) {
        if self.same_order {
            self.chain.set_joint_positions_unchecked(q);
        } else {
            let buf: [f64; N] = std::array::from_fn(|i| q[self.k_order[i]]);
            self.chain.set_joint_positions_unchecked(&buf);
        }
    }

    /// FK as timed: set positions, update transforms, end-link world transform.
    #[inline]
    pub fn fk(&self, q: &[f64; N]) -> k::Isometry3<f64> {
        self.set(q);
        self.chain.update_transforms();
        self.chain
            .iter()
            .last()
            .and_then(|node| node.world_transform())
            .expect("k updated every transform")
    }

    /// Jacobian as timed: set positions, `k::jacobian` (which updates the transforms itself).
    #[inline]
    pub fn jacobian(&self, q: &[f64; N]) -> k::nalgebra::DMatrix<f64> {
        self.set(q);
        k::jacobian(&self.chain)
    }

    /// [`KArm::fk`] as plain arrays (position, row-major rotation rows).
    pub fn fk_arrays(&self, q: &[f64; N]) -> ([f64; 3], [[f64; 3]; 3]) {
        let x = self.fk(q);
        let r = x.rotation.to_rotation_matrix();
        let m = r.matrix();
        let p = x.translation.vector;
        (
            [p[0], p[1], p[2]],
            std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)])),
        )
    }

    /// [`KArm::jacobian`] as 6 rows in kinodyn's column order.
    pub fn jacobian_arrays(&self, q: &[f64; N]) -> [[f64; N]; 6] {
        let j = self.jacobian(q);
        let mut out = [[0.0; N]; 6];
        for (c, &kin) in self.k_order.iter().enumerate() {
            for r in 0..6 {
                out[r][kin] = j[(r, c)];
            }
        }
        out
    }
}

/// Worst `|a − b| / max(1, |b|)` over two equally long slices.
pub fn worst(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / y.abs().max(1.0))
        .fold(0.0, f64::max)
}

/// One generated function evaluated through [`Robot::evaluate`] (exact arrays).
pub fn eval<R: Robot<N>, const N: usize>(name: &str, args: &[&[f64; N]]) -> Vec<Vec<f64>> {
    let args: Vec<&[f64]> = args.iter().map(|a| &a[..]).collect();
    R::evaluate(name, &args).unwrap_or_else(|| panic!("no generated function {name}"))
}

/// Checks `k` against kinodyn's generated FK and Jacobian on the input set;
/// returns a human-readable report and the worst error.
pub fn check_k<R: Robot<N>, const N: usize>(arm: &KArm<N>, samples: &Samples<N>) -> (String, f64) {
    let (mut pos, mut rot, mut jac) = (0.0f64, 0.0f64, 0.0f64);
    for q in &samples.q {
        let out = eval::<R, N>("fk_jacobian", &[q]);
        let (kp, kr) = arm.fk_arrays(q);
        pos = pos.max(worst(&kp, &out[0]));
        rot = rot.max(worst(&kr.concat(), &out[1]));
        jac = jac.max(worst(&arm.jacobian_arrays(q).concat(), &out[2]));
    }
    let order = if arm.same_order {
        "same joint order".to_string()
    } else {
        format!(
            "joint order differs (k -> kinodyn {:?}), mapped",
            arm.k_order
        )
    };
    let s = format!(
        "k vs kinodyn generated ({} samples, {order}): fk position {pos:.1e}, fk rotation {rot:.1e}, \
         jacobian {jac:.1e} (worst |a-b|/max(1,|b|))",
        samples.len()
    );
    (s, pos.max(rot).max(jac))
}

/// Reads `robots/...` relative to the repository root.
pub fn urdf_path(relative: &str) -> std::path::PathBuf {
    repo_root().join(relative)
}

fn json_array(v: &[f64]) -> serde_json::Value {
    serde_json::Value::Array(v.iter().map(|x| serde_json::json!(x)).collect())
}

/// The input file of a robot: `kinodyn eval --input` format
/// (`{"joint_names", "gravity", "samples": [{"q","qd","qdd","tau"}]}`).
pub fn input_json<R: Robot<N>, const N: usize>(samples: &Samples<N>) -> serde_json::Value {
    let list: Vec<serde_json::Value> = (0..samples.len())
        .map(|i| {
            serde_json::json!({
                "q": json_array(&samples.q[i]),
                "qd": json_array(&samples.qd[i]),
                "qdd": json_array(&samples.qdd[i]),
                "tau": json_array(&samples.tau[i]),
            })
        })
        .collect();
    serde_json::json!({
        "joint_names": R::JOINT_NAMES.to_vec(),
        "gravity": R::GRAVITY.to_vec(),
        "samples": list,
    })
}

/// The same inputs as plain text for the C++/C harnesses:
/// `n_samples n_joints`, the joint names, then per sample q, q̇, q̈, τ
/// (one line each, `%.17g`, so every number round-trips).
pub fn input_text<R: Robot<N>, const N: usize>(samples: &Samples<N>, ee: &str) -> String {
    let mut s = format!("{} {N} {ee}\n{}\n", samples.len(), R::JOINT_NAMES.join(" "));
    for i in 0..samples.len() {
        for v in [
            &samples.q[i],
            &samples.qd[i],
            &samples.qdd[i],
            &samples.tau[i],
        ] {
            let line: Vec<String> = v.iter().map(|x| format!("{x:e}")).collect();
            s.push_str(&line.join(" "));
            s.push('\n');
        }
    }
    s
}

/// kinodyn's generated results on the input set, in `kinodyn eval` output
/// format plus `"nle"` (nonlinear effects), `"Minv"` (H⁻¹) and `"Y"` (the
/// regressor, n × 10·n row-major: ten columns per body, blocks in joint order).
pub fn generated_json<R: Robot<N>, const N: usize>(samples: &Samples<N>) -> serde_json::Value {
    let list: Vec<serde_json::Value> = (0..samples.len())
        .map(|i| {
            let (q, qd, qdd, tau) = (
                &samples.q[i],
                &samples.qd[i],
                &samples.qdd[i],
                &samples.tau[i],
            );
            let fk = eval::<R, N>("fk", &[q]);
            let one = |name: &str, args: &[&[f64; N]]| json_array(&eval::<R, N>(name, args)[0]);
            let all = |name: &str, args: &[&[f64; N]]| -> Vec<serde_json::Value> {
                eval::<R, N>(name, args)
                    .iter()
                    .map(|v| json_array(v))
                    .collect()
            };
            // Matrices row-major, entry [row * n + col] = ∂out_row/∂in_col.
            let id = all("inverse_dynamics_derivatives", &[q, qd, qdd]);
            let fd = all("forward_dynamics_derivatives", &[q, qd, tau]);
            serde_json::json!({
                "ee_pos": json_array(&fk[0]),
                "ee_rot": json_array(&fk[1]),
                "jacobian": one("jacobian", &[q]),
                "jdot_qd": one("jdot_qd", &[q, qd]),
                "H": one("mass_matrix", &[q]),
                "C": one("coriolis", &[q, qd]),
                "g": one("gravity", &[q]),
                "tau": one("inverse_dynamics", &[q, qd, qdd]),
                "nle": one("nonlinear_effects", &[q, qd]),
                "fd_qdd": one("forward_dynamics", &[q, qd, tau]),
                "dg_dq": one("gravity_derivatives", &[q]),
                "dtau_dq": id[0].clone(),
                "dtau_dqd": id[1].clone(),
                "Minv": one("inverse_mass_matrix", &[q]),
                "dqdd_dq": fd[0].clone(),
                "dqdd_dqd": fd[1].clone(),
                "dqdd_dtau": fd[2].clone(),
                "Y": one("regressor", &[q, qd, qdd]),
            })
        })
        .collect();
    serde_json::json!({ "joint_names": R::JOINT_NAMES.to_vec(), "samples": list })
}

// ------------------------------------------------------------------ floating bases

/// The floating-base robots of the table: name, URDF path relative to the
/// repository root, end effector (the URDFs have no base joint: the free
/// flyer is given as an option, as Pinocchio's `root_joint`).
pub const BASE_ROBOTS: [(&str, &str, &str); 2] = [
    ("solo12", "robots/extra/base/solo12.urdf", "FR_FOOT"),
    (
        "anymal_kinova",
        "robots/extra/base/anymal_kinova.urdf",
        "j2s6s200_end_effector",
    ),
];

/// The input set of a floating-base robot: q of `NQ` (Pinocchio's free-flyer
/// layout `[x, y, z, qx, qy, qz, qw, joints…]`), v, v̇, τ of `NV`.
pub struct BaseSamples<const NQ: usize, const NV: usize> {
    /// Configurations: position U(−1, 1), a random unit quaternion (four
    /// normal numbers, normalised), joints U(lower, upper).
    pub q: Vec<[f64; NQ]>,
    /// Velocities, U(−2, 2).
    pub v: Vec<[f64; NV]>,
    /// Accelerations, U(−2, 2).
    pub a: Vec<[f64; NV]>,
    /// Torques (the input of forward dynamics), U(−10, 10).
    pub tau: Vec<[f64; NV]>,
}

impl<const NQ: usize, const NV: usize> BaseSamples<NQ, NV> {
    /// [`SAMPLES`] samples from [`SEED`] within the joint limits `lower`, `upper`
    /// (`NQ − 7` entries each).
    pub fn random(lower: &[f64], upper: &[f64]) -> BaseSamples<NQ, NV> {
        assert_eq!(NQ, NV + 1, "a floating base: nq = nv + 1");
        assert_eq!(lower.len(), NQ - 7);
        assert_eq!(upper.len(), NQ - 7);
        let mut rng = kinodyn::Rng::new(SEED);
        // A standard normal number (Box–Muller).
        let normal = |rng: &mut kinodyn::Rng| {
            let u = 1.0 - rng.unit();
            let w = rng.unit();
            (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * w).cos()
        };
        let mut s = BaseSamples {
            q: Vec::new(),
            v: Vec::new(),
            a: Vec::new(),
            tau: Vec::new(),
        };
        for _ in 0..SAMPLES {
            let mut q = [0.0; NQ];
            for x in &mut q[..3] {
                *x = rng.uniform(-1.0, 1.0);
            }
            let quat: [f64; 4] = std::array::from_fn(|_| normal(&mut rng));
            let norm = quat.iter().map(|x| x * x).sum::<f64>().sqrt();
            for k in 0..4 {
                q[3 + k] = quat[k] / norm;
            }
            for i in 0..NQ - 7 {
                let (lo, hi) = (lower[i], upper[i]);
                q[7 + i] = if lo.is_finite() && hi.is_finite() && hi > lo {
                    rng.uniform(lo, hi)
                } else {
                    rng.uniform(-std::f64::consts::PI, std::f64::consts::PI)
                };
            }
            s.q.push(q);
            s.v.push(std::array::from_fn(|_| rng.uniform(-2.0, 2.0)));
            s.a.push(std::array::from_fn(|_| rng.uniform(-2.0, 2.0)));
            s.tau
                .push(std::array::from_fn(|_| rng.uniform(-10.0, 10.0)));
        }
        s
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.q.len()
    }

    /// True when there is no sample.
    pub fn is_empty(&self) -> bool {
        self.q.is_empty()
    }
}

/// Row-major flattening of the generated functions' arrays.
pub trait Flat {
    /// Every entry, row by row.
    fn flat(&self) -> Vec<f64>;
}

impl<const N: usize> Flat for [f64; N] {
    fn flat(&self) -> Vec<f64> {
        self.to_vec()
    }
}

impl<const N: usize, const M: usize> Flat for [[f64; N]; M] {
    fn flat(&self) -> Vec<f64> {
        self.concat()
    }
}

/// The kinodyn model of a floating-base robot (the generated file's URDF
/// text, document joint order as the generated code's, a free flyer), for
/// `kinodyn::Reference`.
pub fn base_model(urdf_text: &str, path: &str) -> kinodyn::Model {
    let fixed =
        kinodyn::Model::from_urdf_str(urdf_text, path).unwrap_or_else(|e| panic!("{path}: {e}"));
    fixed
        .with_base(kinodyn::model::BaseKind::Floating)
        .unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// One robot's results, in the layout of [`generated_json`] (the quantities a
/// floating base has here: τ, H, forward dynamics, A_g, nle, C, g), as
/// `(name, per sample values)`.
pub type BaseResults = Vec<(&'static str, Vec<Vec<f64>>)>;

/// The results of a floating-base robot as JSON (`joint_names` = the NV
/// velocity names; `Ag` the centroidal map, 6 × NV row-major).
pub fn base_results_json(names: &[&str], results: &BaseResults) -> serde_json::Value {
    let count = results.first().map_or(0, |r| r.1.len());
    let list: Vec<serde_json::Value> = (0..count)
        .map(|i| {
            let mut m = serde_json::Map::new();
            for (name, values) in results {
                m.insert(name.to_string(), json_array(&values[i]));
            }
            serde_json::Value::Object(m)
        })
        .collect();
    serde_json::json!({ "joint_names": names, "samples": list })
}

/// The inputs of a floating-base robot as JSON (`configuration_names`,
/// `velocity_names`, samples of `q`, `v`, `vdot`, `tau`).
pub fn base_input_json<const NQ: usize, const NV: usize>(
    q_names: &[&str],
    v_names: &[&str],
    s: &BaseSamples<NQ, NV>,
) -> serde_json::Value {
    let list: Vec<serde_json::Value> = (0..s.len())
        .map(|i| {
            serde_json::json!({
                "q": json_array(&s.q[i]),
                "v": json_array(&s.v[i]),
                "vdot": json_array(&s.a[i]),
                "tau": json_array(&s.tau[i]),
            })
        })
        .collect();
    serde_json::json!({
        "configuration_names": q_names,
        "velocity_names": v_names,
        "samples": list,
    })
}

/// The inputs of a floating-base robot for `pinocchio/bench_base.cpp`:
/// `n_samples nq nv ee`, the NV velocity names, then per sample q, v, v̇, τ
/// (one line each, every number round-trips).
pub fn base_input_text<const NQ: usize, const NV: usize>(
    v_names: &[&str],
    s: &BaseSamples<NQ, NV>,
    ee: &str,
) -> String {
    let mut out = format!("{} {NQ} {NV} {ee}\n{}\n", s.len(), v_names.join(" "));
    let mut line = |v: &[f64]| {
        let items: Vec<String> = v.iter().map(|x| format!("{x:e}")).collect();
        out.push_str(&items.join(" "));
        out.push('\n');
    };
    for i in 0..s.len() {
        line(&s.q[i]);
        line(&s.v[i]);
        line(&s.a[i]);
        line(&s.tau[i]);
    }
    out
}

/// The generated results of a floating-base robot (`$robot`'s inherent
/// functions) on a [`BaseSamples`], in the layout of [`base_reference_results`].
#[macro_export]
macro_rules! base_generated_results {
    ($robot:ty, $samples:expr) => {{
        use $crate::Flat;
        let s = $samples;
        let each = |f: &dyn Fn(usize) -> Vec<f64>| (0..s.len()).map(f).collect::<Vec<_>>();
        let results: $crate::BaseResults = vec![
            (
                "tau",
                each(&|i| <$robot>::inverse_dynamics(&s.q[i], &s.v[i], &s.a[i]).flat()),
            ),
            ("H", each(&|i| <$robot>::mass_matrix(&s.q[i]).flat())),
            (
                "fd_qdd",
                each(&|i| <$robot>::forward_dynamics(&s.q[i], &s.v[i], &s.tau[i]).flat()),
            ),
            ("Ag", each(&|i| <$robot>::centroidal_map(&s.q[i]).flat())),
            (
                "nle",
                each(&|i| <$robot>::nonlinear_effects(&s.q[i], &s.v[i]).flat()),
            ),
            ("C", each(&|i| <$robot>::coriolis(&s.q[i], &s.v[i]).flat())),
            ("g", each(&|i| <$robot>::gravity(&s.q[i]).flat())),
        ];
        results
    }};
}

fn row_major(m: &kinodyn::nalgebra::DMatrix<f64>) -> Vec<f64> {
    (0..m.nrows())
        .flat_map(|a| (0..m.ncols()).map(move |b| m[(a, b)]))
        .collect()
}

/// `kinodyn::Reference`'s results (slices of nq and nv) on a [`BaseSamples`]:
/// τ, H, forward dynamics, A_g (6 × nv row-major), nle, C, g.
pub fn base_reference_results<const NQ: usize, const NV: usize>(
    r: &mut kinodyn::Reference,
    s: &BaseSamples<NQ, NV>,
) -> BaseResults {
    let mut out: BaseResults = ["tau", "H", "fd_qdd", "Ag", "nle", "C", "g"]
        .iter()
        .map(|n| (*n, Vec::new()))
        .collect();
    for i in 0..s.len() {
        let (q, v, a, tau) = (&s.q[i][..], &s.v[i][..], &s.a[i][..], &s.tau[i][..]);
        out[0]
            .1
            .push(r.compute_inverse_dynamics(q, v, a).as_slice().to_vec());
        out[1].1.push(row_major(r.compute_mass_matrix(q)));
        out[2]
            .1
            .push(r.compute_forward_dynamics(q, v, tau).as_slice().to_vec());
        let ag = r.compute_centroidal_map(q);
        out[3].1.push(
            (0..6)
                .flat_map(|a| (0..ag.ncols()).map(move |b| ag[(a, b)]))
                .collect(),
        );
        out[4]
            .1
            .push(r.compute_nonlinear_effects(q, v).as_slice().to_vec());
        out[5].1.push(row_major(r.compute_coriolis(q, v)));
        out[6].1.push(r.compute_gravity(q).as_slice().to_vec());
    }
    out
}

/// Worst `|a − b| / max(1, |b|)` per quantity of two [`BaseResults`].
pub fn base_worst(a: &BaseResults, b: &BaseResults) -> Vec<(&'static str, f64)> {
    a.iter()
        .zip(b)
        .map(|((name, x), (other, y))| {
            assert_eq!(name, other);
            let w = x
                .iter()
                .zip(y)
                .map(|(u, w)| worst(u, w))
                .fold(0.0, f64::max);
            (*name, w)
        })
        .collect()
}
