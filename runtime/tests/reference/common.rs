//! Random handmade models, finite differences and comparisons shared by the tests.

use kinodyn::Rng;
use kinodyn::model::pose::rpy_to_matrix;
use kinodyn::model::{
    Dof, Frame, Inertia, Joint, JointKind, Mat3, Model, Pose, STANDARD_GRAVITY, Source,
};
use kinodyn::nalgebra::{DMatrix, DVector, Matrix3, Vector3};

/// How many random models each property test tries.
pub const MODELS: u64 = 40;

/// What kind of random model to build.
#[derive(Clone, Copy)]
pub struct Shape {
    /// Number of moving joints.
    pub joints: usize,
    /// Number of joints turned into mimics of another joint.
    pub mimics: usize,
}

pub fn random_rotation(rng: &mut Rng) -> Mat3 {
    let pi = std::f64::consts::PI;
    rpy_to_matrix([
        rng.uniform(-pi, pi),
        rng.uniform(-pi / 2.0, pi / 2.0),
        rng.uniform(-pi, pi),
    ])
}

pub fn random_pose(rng: &mut Rng) -> Pose {
    Pose {
        rotation: random_rotation(rng),
        translation: [0, 1, 2].map(|_| rng.uniform(-0.5, 0.5)),
    }
}

fn random_axis(rng: &mut Rng) -> [f64; 3] {
    if rng.chance(0.3) {
        let mut axis = [0.0; 3];
        axis[rng.below(3)] = if rng.chance(0.5) { 1.0 } else { -1.0 };
        axis
    } else {
        rng.unit_vector()
    }
}

/// A physically valid random inertia: principal moments of a box-like
/// body (they satisfy the triangle inequalities), randomly rotated.
pub fn random_inertia(rng: &mut Rng) -> Inertia {
    let mass = rng.uniform(0.2, 3.0);
    let [a, b, c] = [0, 1, 2].map(|_| rng.uniform(0.005, 0.1) * mass);
    let r = Matrix3::from_fn(|i, j| random_rotation(rng)[i][j]);
    let principal = Matrix3::from_diagonal(&Vector3::new(b + c, a + c, a + b));
    let i = r * principal * r.transpose();
    let point_mass = rng.chance(0.1);
    Inertia {
        mass,
        com: [0, 1, 2].map(|_| rng.uniform(-0.3, 0.3)),
        inertia: if point_mass {
            [[0.0; 3]; 3]
        } else {
            [0, 1, 2].map(|r| [0, 1, 2].map(|c| 0.5 * (i[(r, c)] + i[(c, r)])))
        },
    }
}

/// A random fixed-base tree: chains and branches from the base and from
/// bodies, every joint type, random axes, placements and inertias, and
/// `shape.mimics` joints following another joint with a random multiplier
/// and offset. Frames: the root, every body, and three extra frames fixed to
/// random bodies (or the base) at random placements.
pub fn random_model(rng: &mut Rng, shape: Shape) -> Model {
    let n = shape.joints;
    let mut joints: Vec<Joint> = (0..n)
        .map(|i| {
            let parent = if i == 0 || rng.chance(0.15) {
                None
            } else if rng.chance(0.5) {
                Some(i - 1)
            } else {
                Some(rng.below(i))
            };
            let kind = match rng.below(4) {
                0 => JointKind::Prismatic,
                1 => JointKind::Continuous,
                _ => JointKind::Revolute,
            };
            Joint {
                name: format!("joint{i}"),
                kind,
                parent,
                placement: random_pose(rng),
                axis: random_axis(rng),
                limits: None,
                dof: 0,
                multiplier: 1.0,
                offset: 0.0,
                mimic: None,
                child_link: format!("link{i}"),
                body: random_inertia(rng),
            }
        })
        .collect();
    // Mimic joints follow a joint that is not itself a mimic.
    let mut mimicked = 0;
    while mimicked < shape.mimics.min(n - 1) {
        let follower = rng.below(n);
        let leader = rng.below(n);
        if follower == leader || joints[follower].mimic.is_some() || joints[leader].mimic.is_some()
        {
            continue;
        }
        // A leader must not be a follower of anyone.
        if joints
            .iter()
            .any(|j| j.mimic.as_deref() == Some(joints[follower].name.as_str()))
        {
            continue;
        }
        joints[follower].mimic = Some(joints[leader].name.clone());
        joints[follower].multiplier = rng.uniform(-2.0, 2.0);
        joints[follower].offset = rng.uniform(-0.5, 0.5);
        mimicked += 1;
    }
    let mut dofs = Vec::new();
    for (i, joint) in joints.iter().enumerate() {
        if joint.mimic.is_none() {
            dofs.push(Dof {
                name: joint.name.clone(),
                joint: i,
            });
        }
    }
    let dof_of = |name: &str| dofs.iter().position(|d| d.name == name).unwrap();
    for joint in &mut joints {
        joint.dof = dof_of(joint.mimic.as_deref().unwrap_or(&joint.name));
    }
    let mut frames = vec![Frame {
        name: "base".into(),
        body: None,
        placement: Pose::IDENTITY,
    }];
    frames.extend(joints.iter().enumerate().map(|(i, j)| Frame {
        name: j.child_link.clone(),
        body: Some(i),
        placement: Pose::IDENTITY,
    }));
    for e in 0..3 {
        let body = rng.below(n + 1);
        frames.push(Frame {
            name: format!("extra{e}"),
            body: (body < n).then_some(body),
            placement: random_pose(rng),
        });
    }
    Model {
        name: "random".into(),
        source: Source {
            path: "<random>".into(),
            hash: 0,
        },
        root_link: "base".into(),
        joints,
        dofs,
        frames,
        fixed_joints: vec![],
        base_inertia: Inertia::ZERO,
        base: kinodyn::model::Base::FIXED,
        gravity: STANDARD_GRAVITY,
    }
}

/// Random models of 2–12 joints for the property tests, each with its seed
/// (for failure messages). Every fourth model has one or two mimic joints.
pub fn models(salt: u64) -> impl Iterator<Item = (u64, Model)> {
    (0..MODELS).map(move |k| {
        let seed = salt * 1000 + k;
        let mut rng = Rng::new(seed);
        let joints = 2 + rng.below(11);
        let mimics = if k % 4 == 3 { 1 + rng.below(2) } else { 0 };
        (seed, random_model(&mut rng, Shape { joints, mimics }))
    })
}

/// Random models without mimic joints.
pub fn plain_models(salt: u64) -> impl Iterator<Item = (u64, Model)> {
    models(salt).filter(|(_, m)| m.joints.iter().all(|j| j.mimic.is_none()))
}

/// A random state `(q, q̇, q̈)`.
pub fn state(rng: &mut Rng, n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let pi = std::f64::consts::PI;
    (
        rng.vector(n, -pi, pi),
        rng.vector(n, -2.0, 2.0),
        rng.vector(n, -2.0, 2.0),
    )
}

/// `q + t d`.
pub fn step(q: &[f64], d: &[f64], t: f64) -> Vec<f64> {
    q.iter().zip(d).map(|(a, b)| a + t * b).collect()
}

/// The unit vector `e_k` of length `n`.
pub fn unit(n: usize, k: usize) -> Vec<f64> {
    let mut e = vec![0.0; n];
    e[k] = 1.0;
    e
}

/// The rotation vector `log(R)`, accurate for small angles too (finite
/// differences take it of nearly-identity rotations, where `acos` of the
/// trace would lose half the digits).
pub fn log(r: &Matrix3<f64>) -> Vector3<f64> {
    let v = Vector3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    ) * 0.5;
    let (s, c) = (v.norm(), 0.5 * (r.trace() - 1.0));
    if s == 0.0 { v } else { v * (s.atan2(c) / s) }
}

/// Largest entry of `|a − b|`, scaled by `max(1, max |b|)`.
pub fn relative_error(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    assert_eq!(a.shape(), b.shape());
    (a - b).amax() / b.amax().max(1.0)
}

/// Asserts `a ≈ b` in the sense of [`relative_error`].
#[track_caller]
pub fn assert_close(a: &DMatrix<f64>, b: &DMatrix<f64>, tol: f64, what: &str) {
    let e = relative_error(a, b);
    assert!(
        e <= tol,
        "{what}: error {e:.3e} > {tol:.1e}\nleft  {a}\nright {b}"
    );
}

/// A column vector as an n x 1 matrix, for [`assert_close`].
pub fn col(v: &DVector<f64>) -> DMatrix<f64> {
    DMatrix::from_column_slice(v.len(), 1, v.as_slice())
}

/// A slice as an n x 1 matrix.
pub fn vec_col(v: &[f64]) -> DMatrix<f64> {
    DMatrix::from_column_slice(v.len(), 1, v)
}
