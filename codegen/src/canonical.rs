//! The generator's view of a [`Model`]: body frames turned so that every
//! joint moves about or along its local z axis.
//!
//! URDF joint axes are arbitrary unit vectors. A constant rotation `A` with
//! `A·e_z = axis` turns body `i`'s frame into one where the joint is a plain
//! `Rz(q)` (or a translation along z); `A` is folded into the neighbouring
//! constant placements, so the joint itself costs four multiplications per
//! rotated vector. For axis-aligned joints `A` is a signed permutation and
//! costs nothing at all.
//!
//! Everything here is a number: this stage bakes the URDF's values into the
//! forms the symbolic algorithms consume.

use crate::algebra::F64;
use crate::vec3::cross;
use kinodyn_model::pose::{Mat3, Vec3, mat_mul, mat_vec, scale, transpose};
use kinodyn_model::{BaseKind, JointKind, Model};

/// One moving body, in its canonical frame.
#[derive(Clone, Debug)]
pub struct Body {
    /// Name of the joint that moves it.
    pub joint: String,
    /// Parent body; `None` for the fixed base.
    pub parent: Option<usize>,
    /// Revolute, continuous or prismatic.
    pub kind: JointKind,
    /// Rotation parent ← body at zero joint value (parent's canonical frame).
    pub rotation: Mat3,
    /// Origin of the body at zero joint value, in the parent's canonical frame.
    pub translation: Vec3,
    /// The DoF driving the joint.
    pub dof: usize,
    /// Joint value = `multiplier · q[dof] + offset`.
    pub multiplier: f64,
    /// See [`Body::multiplier`].
    pub offset: f64,
    /// Mass (kg) — after [`group_parameters`], the body's *grouped* mass.
    pub mass: f64,
    /// First moment of mass `m·c` (kg m) in the body frame (grouped).
    pub first_moment: Vec3,
    /// Rotational inertia about the body-frame origin (kg m², grouped).
    pub inertia: Mat3,
    /// The body's own mass, before grouping (for the potential energy,
    /// which grouping changes by a constant).
    pub own_mass: f64,
    /// The body's own first moment `m·c` before grouping.
    pub own_first_moment: Vec3,
    /// Child bodies, in model order.
    pub children: Vec<usize>,
}

/// A link frame fixed to a body, in that body's canonical frame.
#[derive(Clone, Debug)]
pub struct FramePlacement {
    /// The body; `None` for the fixed base.
    pub body: Option<usize>,
    /// Rotation body ← frame.
    pub rotation: Mat3,
    /// Frame origin in the body frame.
    pub translation: Vec3,
}

/// The base body's mass properties, in the root link's frame (which is
/// its canonical frame): the root link, the links fixed to it and, after
/// [`group_parameters`], what the joints below it cannot feel. Only a
/// moving base (see [`crate::root`]) makes them matter.
#[derive(Clone, Copy, Debug)]
pub struct RootBody {
    /// Mass (kg), grouped.
    pub mass: f64,
    /// First moment `m·c` (kg m), grouped.
    pub first_moment: Vec3,
    /// Rotational inertia about the root origin (kg m²), grouped.
    pub inertia: Mat3,
    /// The root link's own mass (and its fixed links'), before grouping.
    pub own_mass: f64,
    /// Its own first moment, before grouping.
    pub own_first_moment: Vec3,
}

/// The whole tree in canonical frames.
#[derive(Clone, Debug)]
pub struct Canonical {
    /// Bodies in model order (`parent < index`).
    pub bodies: Vec<Body>,
    /// Number of joint DoFs (the base's coordinates not counted).
    pub dof: usize,
    /// How the base moves.
    pub base: BaseKind,
    /// The base body.
    pub root: RootBody,
    /// Gravity in the root frame.
    pub gravity: Vec3,
    axis_frames: Vec<Mat3>,
}

impl Canonical {
    /// Bakes `model` into canonical body frames.
    pub fn new(model: &Model) -> Canonical {
        let axis_frames: Vec<Mat3> = model.joints.iter().map(|j| axis_frame(j.axis)).collect();
        let mut bodies: Vec<Body> = model
            .joints
            .iter()
            .enumerate()
            .map(|(i, j)| {
                let a = axis_frames[i];
                let parent_a = j.parent.map_or(IDENTITY, |p| axis_frames[p]);
                let parent_at = transpose(&parent_a);
                let at = transpose(&a);
                let m = j.body.mass;
                let c = mat_vec(&at, j.body.com);
                let ic = mat_mul(&mat_mul(&at, &j.body.inertia), &a);
                let (_, io) = shifted_to_origin(m, c, ic);
                Body {
                    joint: j.name.clone(),
                    parent: j.parent,
                    kind: j.kind,
                    rotation: snap(mat_mul(&mat_mul(&parent_at, &j.placement.rotation), &a)),
                    translation: mat_vec(&parent_at, j.placement.translation),
                    dof: j.dof,
                    multiplier: j.multiplier,
                    offset: j.offset,
                    mass: m,
                    first_moment: scale(m, c),
                    inertia: io,
                    own_mass: m,
                    own_first_moment: scale(m, c),
                    children: Vec::new(),
                }
            })
            .collect();
        for i in 0..bodies.len() {
            if let Some(p) = bodies[i].parent {
                bodies[p].children.push(i);
            }
        }
        let b = &model.base_inertia;
        let own = shifted_to_origin(b.mass, b.com, b.inertia);
        let mut root = RootBody {
            mass: b.mass,
            first_moment: own.0,
            inertia: own.1,
            own_mass: b.mass,
            own_first_moment: own.0,
        };
        let (m, h, inertia) = group_parameters(&mut bodies);
        root.mass += m;
        for k in 0..3 {
            root.first_moment[k] += h[k];
            for l in 0..3 {
                root.inertia[k][l] += inertia[k][l];
            }
        }
        Canonical {
            bodies,
            dof: model.dof(),
            base: model.base.kind,
            root,
            gravity: model.gravity,
            axis_frames,
        }
    }

    /// The constant rotation `A` (URDF body frame ← canonical frame) of
    /// body `i`: `A·e_z` is the joint axis.
    pub fn axis_frame_of(&self, i: usize) -> Mat3 {
        self.axis_frames[i]
    }

    /// Where the link frame `frame` of `model` sits, in canonical coordinates.
    pub fn frame(&self, model: &Model, frame: usize) -> FramePlacement {
        let f = &model.frames[frame];
        let at = transpose(&f.body.map_or(IDENTITY, |b| self.axis_frames[b]));
        FramePlacement {
            body: f.body,
            rotation: snap(mat_mul(&at, &f.placement.rotation)),
            translation: mat_vec(&at, f.placement.translation),
        }
    }
}

const IDENTITY: Mat3 = kinodyn_model::pose::IDENTITY3;

/// The first moment `m·c` and the rotational inertia about the origin of a
/// body of mass `m`, centre of mass `c` and inertia `ic` about `c`
/// (parallel-axis theorem, made exactly symmetric).
fn shifted_to_origin(m: f64, c: Vec3, ic: Mat3) -> (Vec3, Mat3) {
    let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    let mut io = ic;
    for (r, row) in io.iter_mut().enumerate() {
        for (k, x) in row.iter_mut().enumerate() {
            let delta = if r == k { cc } else { 0.0 };
            *x += m * (delta - c[r] * c[k]);
        }
    }
    for (r, k) in [(0, 1), (0, 2), (1, 2)] {
        let mean = 0.5 * (io[r][k] + io[k][r]);
        io[r][k] = mean;
        io[k][r] = mean;
    }
    (scale(m, c), io)
}

/// Moves, leaf to root, the part of each body's inertial parameters that
/// its joint cannot feel into the parent body (the *grouping* of inertial
/// parameters into base parameters, Khalil & Kleinfinger 1987, in general
/// frames). Joint torques, `H`, `C` and `g` are unchanged — only the
/// individual body forces are — and each body keeps fewer non-zero
/// parameters, so Newton–Euler and CRBA cost fewer operations.
///
/// * About a rotation about `z`, a point mass at the origin, a first moment
///   along `z` and an inertia `λ(𝟙 − e_z e_zᵀ)` move exactly as if fixed to
///   the parent (their kinetic energy does not depend on the joint rate):
///   they go to the parent, with `λ = I_yy` so that `I_yy` becomes zero.
/// * Along a translation, the whole rotational inertia about the origin moves
///   with the parent's orientation: it goes to the parent.
///
/// What reaches the base is returned, as `(m, h, I)` in the root frame:
/// a fixed base drops it (it has no effect), a moving one carries it.
pub fn group_parameters(bodies: &mut [Body]) -> (f64, Vec3, Mat3) {
    let mut at_root = (0.0, [0.0; 3], [[0.0; 3]; 3]);
    for i in (0..bodies.len()).rev() {
        let b = &mut bodies[i];
        let moved = match b.kind {
            JointKind::Revolute | JointKind::Continuous => {
                let lambda = b.inertia[1][1];
                let hz = b.first_moment[2];
                let moved = (
                    b.mass,
                    [0.0, 0.0, hz],
                    [[lambda, 0.0, 0.0], [0.0, lambda, 0.0], [0.0, 0.0, 0.0]],
                );
                b.mass = 0.0;
                b.first_moment[2] = 0.0;
                b.inertia[0][0] -= lambda;
                b.inertia[1][1] = 0.0;
                moved
            }
            JointKind::Prismatic => {
                let moved = (0.0, [0.0; 3], b.inertia);
                b.inertia = [[0.0; 3]; 3];
                moved
            }
        };
        let (rotation, translation, parent) = (b.rotation, b.translation, b.parent);
        let (m, h, inertia) =
            crate::mass::shift_mass_properties(&mut F64, moved, (&rotation, translation));
        let (mass, first_moment, rotational) = match parent {
            Some(p) => {
                let parent = &mut bodies[p];
                (
                    &mut parent.mass,
                    &mut parent.first_moment,
                    &mut parent.inertia,
                )
            }
            None => (&mut at_root.0, &mut at_root.1, &mut at_root.2),
        };
        *mass += m;
        for k in 0..3 {
            first_moment[k] += h[k];
            for l in 0..3 {
                rotational[k][l] += inertia[k][l];
            }
        }
    }
    at_root
}

/// A rotation `A` with `A·e_z = axis`: a signed permutation when the axis is
/// (within rounding) a coordinate axis, otherwise the frame completed from the
/// least-aligned coordinate axis.
pub fn axis_frame(axis: Vec3) -> Mat3 {
    let z = axis;
    let k = (0..3)
        .min_by(|&a, &b| z[a].abs().total_cmp(&z[b].abs()))
        .unwrap_or(0);
    let mut e = [0.0; 3];
    e[k] = 1.0;
    let x = normalize(cross(&mut F64, e, z));
    let y = cross(&mut F64, z, x);
    snap([[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]])
}

fn normalize(a: Vec3) -> Vec3 {
    scale(1.0 / kinodyn_model::pose::norm(a), a)
}

/// Rotation entries within a few ulps of 0 or ±1 set exactly.
fn snap(m: Mat3) -> Mat3 {
    m.map(|row| row.map(crate::simplify::snap_unit))
}
