//! The generic numeric reference: rigid-body kinematics and dynamics of any
//! [`Model`], computed numerically with spatial (6D) algebra.
//!
//! This is the yardstick generated code is checked against, so it is written
//! to be read: textbook algorithms (Featherstone, *Rigid Body Dynamics
//! Algorithms*, 2008) in the Model/Data style of Pinocchio, each a forward
//! pass and/or a backward pass over the tree made of small named steps. It
//! shares no code or formulas with the generator.
//!
//! | quantity | method | algorithm | file |
//! |---|---|---|---|
//! | pose of a frame | [`Reference::frame_pose`] | forward kinematics | `kinematics.rs` |
//! | Jacobian J | [`Reference::jacobian`] | world-frame joint axes | `kinematics.rs` |
//! | drift J̇q̇ | [`Reference::jdot_qd`] | velocity/acceleration pass at q̈ = 0 | `kinematics.rs` |
//! | τ = H q̈ + C q̇ + g | [`Reference::inverse_dynamics`] | recursive Newton–Euler (RNEA) | `rnea.rs` |
//! | g, C q̇ + g | [`Reference::gravity`], [`Reference::nonlinear_effects`] | RNEA | `rnea.rs` |
//! | H | [`Reference::mass_matrix`] | composite rigid body (CRBA) | `crba.rs` |
//! | C | [`Reference::coriolis`] | Christoffel-consistent recursion | `coriolis.rs` |
//! | q̈ | [`Reference::forward_dynamics`] | articulated body (ABA, a moving base as its root); Cholesky of H with mimic joints | `aba.rs` |
//! | T, U | [`Reference::kinetic_energy`], [`Reference::potential_energy`] | body velocities and world centres of mass | `energy.rs` |
//! | centre of mass c | [`Reference::center_of_mass`] | world centres of mass | `centroidal.rs` |
//! | centroidal map A_g | [`Reference::centroidal_map`] | world-frame composites of the subtrees, moments about c | `centroidal.rs` |
//! | ∂τ/∂q, ∂τ/∂q̇ | [`Reference::inverse_dynamics_derivatives`] | forward-mode (tangent) RNEA, one pass per velocity entry; ∂/∂q in the tangent space of a moving base | `derivatives.rs` |
//! | ∂g/∂q | [`Reference::gravity_derivatives`] | tangent RNEA at q̇ = q̈ = 0 | `derivatives.rs` |
//! | H⁻¹ | [`Reference::inverse_mass_matrix`] | Cholesky of H (CRBA) | `derivatives.rs` |
//! | ∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ | [`Reference::forward_dynamics_derivatives`] | −H⁻¹ ∂τ/∂(q, q̇) at q̈ = FD(q, q̇, τ); H⁻¹ | `derivatives.rs` |
//! | regressor Y, τ = Y π | [`Reference::regressor`], [`Reference::dynamic_parameters`] | body regressors carried to the root (Pinocchio's layout; fixed bases) | `regressor.rs` |
//! | Slotine–Li Y, Y π = H q̈_r + C q̇_r + g | [`Reference::adaptive_regressor`] | the same with the velocity terms polarised (fixed bases) | `regressor.rs` |
//!
//! Every quantity but the regressors works on a fixed, floating or planar
//! base ([`Model::base`]); the regressors refuse a moving base (a panic with
//! a message saying so, like a slice of the wrong length:
//! [`Reference::base_kind`] tells beforehand). The derivatives by `q` of a
//! moving base are taken in its tangent space, as Pinocchio's: column `k`
//! is the derivative along `configuration::integrate(q, ε e_k)`, with the
//! velocity and acceleration held in base-frame coordinates.
//!
//! # Frames and conventions
//!
//! * The **world** frame is the model's root link. Body `i` (the child of
//!   moving joint `i`) has the joint's frame; body-frame quantities are in it.
//! * Spatial vectors are stored as [`Motion`] / [`Force`] with separate
//!   `linear` and `angular` parts; as 6-vectors the order is linear first.
//! * [`Data::v`], [`Data::a`], [`Data::f`] are expressed in each body's own
//!   frame; the Coriolis recursion works in the world frame (`Data::world_*`).
//! * Results follow docs/DESIGN.md and Pinocchio: the Jacobian and J̇q̇ give the
//!   linear velocity/acceleration of the frame *origin* and the angular
//!   velocity/acceleration, both in world axes (Pinocchio's
//!   `LOCAL_WORLD_ALIGNED`); J̇q̇ is the *classical* acceleration (p̈, ω̇) at
//!   q̈ = 0; gravity is `Model::gravity` in the world frame, applied as a
//!   fictitious upward acceleration of the world (a₀ = −g).
//!
//! # Floating and planar bases
//!
//! With a moving base ([`Model::base`], Pinocchio's `root_joint`
//! conventions) the **base body** — the root link and the links fixed to
//! it, with [`Model::base_inertia`] — is one more body at the root: the
//! parent of every body whose joint has no parent, and the body of every
//! frame with `body: None`. The world frame is then the world, not the
//! root link: `world ← base` = [`crate::model::Base::placement`] · (joint
//! motion) ([`BaseBody::world_from_base`]).
//!
//! * `q` has [`Reference::nq`] entries: `[x, y, z, qx, qy, qz, qw, joints…]`
//!   for a free flyer (a non-unit quaternion stands for the rotation of
//!   the normalised one: [`quaternion_rotation`]), `[x, y, θ, joints…]`
//!   for a planar base (not Pinocchio's `cos θ, sin θ`).
//! * `v`, `v̇`, `τ` have [`Reference::nv`] entries: `[vx, vy, vz, ωx, ωy, ωz,
//!   joints…]` (linear velocity of the base origin and angular velocity,
//!   both in base axes) or `[vx, vy, ω, joints…]`. The base part of τ is the
//!   wrench on the base in base axes about its origin, `[force; moment]`
//!   (planar `[f_x, f_y, n_z]`). H, C are nv x nv, J and A_g 6 x nv.
//! * The base joint's subspace `S_B` is constant in the base frame (the
//!   unit motions of its velocity entries), so it adds no velocity-product
//!   acceleration: at v̇ = 0 the base's spatial acceleration is zero and
//!   the classical acceleration of its origin is `R (ω × v)`.
//! * A fixed base's own inertia has no effect (it is not moved); it is left
//!   out of the energies, the centre of mass and A_g, as Pinocchio's universe.
//!
//! # Joints and mimic joints
//!
//! Joint `i` moves by the joint value θᵢ = mᵢ q\[dᵢ\] + oᵢ (multiplier mᵢ,
//! offset oᵢ, DoF dᵢ; `(1, 0)` and its own DoF for an ordinary joint). Its
//! motion subspace in the body frame is constant: `(0, a)` for a rotation
//! about the unit axis `a`, `(a, 0)` for a translation. Every algorithm uses
//! the *scaled* subspace `Sᵢ = mᵢ (·)` so that the joint velocity is
//! `Sᵢ q̇[dᵢ]`, and accumulates into DoF `dᵢ`: generalised forces add
//! `Sᵢᵀ f`, Jacobian columns add up, and H and C entries collect products of
//! both joints' subspaces. This is exactly the model where one coordinate
//! drives several joints; ABA cannot handle that coupling, so forward
//! dynamics of a model with mimic joints solves `H q̈ = τ − C q̇ − g` by
//! Cholesky instead.
//!
//! # Allocation
//!
//! [`Reference::new`] allocates a [`Data`] workspace once. The `compute_*`
//! methods leave their result in a `Data` field and return a reference to it
//! without allocating; the plain methods (`mass_matrix`, `jacobian`, ...)
//! return an owned copy for convenience.
//!
//! ```
//! use kinodyn::model::{Dof, Frame, Inertia, Joint, JointKind, Model, Pose, Source};
//! use kinodyn::Reference;
//!
//! // A point mass of 2 kg at 0.5 m on a hinge about x.
//! let joint = Joint {
//!     name: "hinge".into(), kind: JointKind::Continuous, parent: None,
//!     placement: Pose::IDENTITY, axis: [1.0, 0.0, 0.0], limits: None,
//!     dof: 0, multiplier: 1.0, offset: 0.0, mimic: None, child_link: "arm".into(),
//!     body: Inertia { mass: 2.0, com: [0.0, 0.0, -0.5], inertia: [[0.0; 3]; 3] },
//! };
//! let model = Model {
//!     name: "pendulum".into(), source: Source { path: "<string>".into(), hash: 0 },
//!     root_link: "base".into(), joints: vec![joint],
//!     dofs: vec![Dof { name: "hinge".into(), joint: 0 }],
//!     frames: vec![
//!         Frame { name: "base".into(), body: None, placement: Pose::IDENTITY },
//!         Frame { name: "arm".into(), body: Some(0), placement: Pose::IDENTITY },
//!     ],
//!     fixed_joints: vec![], base_inertia: Inertia::ZERO, base: kinodyn::model::Base::FIXED,
//!     gravity: [0.0, 0.0, -9.81],
//! };
//! let mut reference = Reference::new(&model);
//! let q = [0.3];
//! // H = m l², g = m g l sin q
//! assert!((reference.mass_matrix(&q)[(0, 0)] - 0.5).abs() < 1e-12);
//! assert!((reference.gravity(&q)[0] - 2.0 * 9.81 * 0.5 * 0.3f64.sin()).abs() < 1e-12);
//! ```

mod aba;
#[cfg(test)]
mod bundled;
mod centroidal;
mod coriolis;
mod crba;
mod derivatives;
mod energy;
mod kinematics;
mod regressor;
mod rnea;
pub mod spatial;

use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, Matrix6xX, Vector3, Vector6};

use crate::model::{BaseKind, JointKind, Model};
pub use regressor::{
    BODY_PARAMETER_NAMES, PARAMETERS_PER_BODY, inertia_parameters, parameter_bodies,
    parameter_names,
};
pub use spatial::{Force, Motion, SpatialInertia, Transform};

/// How a joint moves its body relative to its placement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointMotion {
    /// Rotation by the joint value about this unit axis (joint frame).
    Rotation(Vector3<f64>),
    /// Translation by the joint value along this unit axis (joint frame).
    Translation(Vector3<f64>),
}

/// One moving joint and its body, converted to spatial quantities once.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// Parent body, `None` for the base body (fixed or moving).
    pub parent: Option<usize>,
    /// The entry of the velocity `v` (and of `v̇`, `τ`) that drives the
    /// joint: the model DoF after the base's [`BaseKind::nv`] entries.
    pub dof: usize,
    /// The entry of the configuration `q` that drives the joint: the model
    /// DoF after the base's [`BaseKind::nq`] entries (`dof` for a fixed base).
    pub coordinate: usize,
    /// Joint value = `multiplier * q[coordinate] + offset`.
    pub multiplier: f64,
    /// See [`Body::multiplier`].
    pub offset: f64,
    /// Joint frame at zero joint value, in the parent body frame (`parent ← joint`).
    pub placement: Transform,
    /// Rotation or translation, and about/along which axis.
    pub motion: JointMotion,
    /// Motion subspace in the body frame, already scaled by the multiplier:
    /// the body's velocity relative to its parent is `subspace * qd[dof]`.
    pub subspace: Motion,
    /// Spatial inertia of the body in its own frame.
    pub inertia: SpatialInertia,
}

impl Body {
    /// The joint's transform `parent ← body` for generalised coordinates `q`.
    pub fn parent_from_body(&self, q: &[f64]) -> Transform {
        let value = self.multiplier * q[self.coordinate] + self.offset;
        let joint = match self.motion {
            JointMotion::Rotation(axis) => Transform::rotation_about(&axis, value),
            JointMotion::Translation(axis) => Transform::translation_by(axis * value),
        };
        self.placement.compose(&joint)
    }
}

/// The base body (the root link and the links fixed to it) and its joint to
/// the world, in spatial form.
///
/// Its velocity is `Σₖ subspace[k] v[k]` over the first [`BaseKind::nv`]
/// entries of `v`, expressed in the base frame; its joint adds no
/// velocity-product acceleration (`v_B × S v = v_B × v_B = 0`).
#[derive(Clone, Debug, PartialEq)]
pub struct BaseBody {
    /// Fixed, floating or planar.
    pub kind: BaseKind,
    /// `world ← base` at the identity configuration ([`crate::model::Base::placement`]).
    pub placement: Transform,
    /// The motion subspace, one column per base velocity entry, base frame:
    /// the six unit motions for a free flyer (`v = [linear; angular]`), the
    /// linear `x`, `y` and angular `z` ones for a planar base, none for a fixed one.
    pub subspace: Vec<Motion>,
    /// Spatial inertia of the base body in its frame ([`Model::base_inertia`];
    /// left out of the dynamics of a fixed base).
    pub inertia: SpatialInertia,
}

impl BaseBody {
    /// True for a floating or planar base.
    pub fn is_moving(&self) -> bool {
        self.kind.is_moving()
    }

    /// The base pose `world ← base` = placement · (joint motion) for the
    /// configuration `q` (its first [`BaseKind::nq`] entries):
    ///
    /// * floating: `q = [x, y, z, qx, qy, qz, qw, …]`, the joint motion is
    ///   the rotation of the **normalised** quaternion and the translation
    ///   `(x, y, z)`: `R = Q / |q|²` with `Q` the homogeneous quadratic form
    ///   (`Q₀₀ = w² + x² − y² − z²`, `Q₀₁ = 2(xy − wz)`, …), so that any
    ///   non-zero quaternion gives a rotation; the zero quaternion gives NaN;
    /// * planar: `q = [x, y, θ, …]`, rotation `θ` about `z` and translation `(x, y, 0)`;
    /// * fixed: the placement.
    pub fn world_from_base(&self, q: &[f64]) -> Transform {
        let joint = match self.kind {
            BaseKind::Fixed => return self.placement,
            BaseKind::Floating => Transform {
                rotation: quaternion_rotation(q[3], q[4], q[5], q[6]),
                translation: Vector3::new(q[0], q[1], q[2]),
            },
            BaseKind::Planar => {
                let (s, c) = q[2].sin_cos();
                Transform {
                    rotation: Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
                    translation: Vector3::new(q[0], q[1], 0.0),
                }
            }
        };
        self.placement.compose(&joint)
    }

    /// The base velocity `Σₖ subspace[k] v[k]` (base frame).
    pub fn velocity(&self, v: &[f64]) -> Motion {
        let mut sum = Motion::zero();
        for (k, s) in self.subspace.iter().enumerate() {
            sum += *s * v[k];
        }
        sum
    }
}

/// The rotation of the quaternion `(x, y, z, w)` (Hamilton, `w` the scalar
/// part), normalised: the homogeneous quadratic form divided by `|q|²`.
pub fn quaternion_rotation(x: f64, y: f64, z: f64, w: f64) -> Matrix3<f64> {
    let n = x * x + y * y + z * z + w * w;
    let s = 2.0 / n;
    Matrix3::new(
        (w * w + x * x - y * y - z * z) / n,
        s * (x * y - w * z),
        s * (x * z + w * y),
        s * (x * y + w * z),
        (w * w - x * x + y * y - z * z) / n,
        s * (y * z - w * x),
        s * (x * z - w * y),
        s * (y * z + w * x),
        (w * w - x * x - y * y + z * z) / n,
    )
}

/// A frame (link) attached to a body, in spatial form.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameAttachment {
    /// The body carrying the frame, `None` for the base body.
    pub body: Option<usize>,
    /// The frame in the body frame (`body ← frame`).
    pub placement: Transform,
}

/// The model in spatial form: what the algorithms read (Pinocchio's `Model`).
#[derive(Clone, Debug, PartialEq)]
pub struct SpatialModel {
    /// Bodies in model order (`bodies[i].parent < Some(i)`).
    pub bodies: Vec<Body>,
    /// Every frame of [`Model::frames`], same indices.
    pub frames: Vec<FrameAttachment>,
    /// The base body and how it moves.
    pub base: BaseBody,
    /// Number of DoFs of the joints ([`Model::dof`]).
    pub dof: usize,
    /// Entries of the configuration `q` ([`Model::nq`]): the base's, then the DoFs.
    pub nq: usize,
    /// Entries of the velocity `v`, of `v̇` and of `τ` ([`Model::nv`]).
    pub nv: usize,
    /// Gravity in the world frame.
    pub gravity: Vector3<f64>,
    /// True when some DoF drives more than one joint (a `<mimic>`).
    pub has_mimic: bool,
}

impl SpatialModel {
    /// Converts a model.
    pub fn new(model: &Model) -> SpatialModel {
        let (base_nq, base_nv) = (model.base.kind.nq(), model.base.kind.nv());
        let bodies = model
            .joints
            .iter()
            .map(|joint| {
                let axis = Vector3::from(joint.axis);
                let (motion, unit_subspace) = match joint.kind {
                    JointKind::Revolute | JointKind::Continuous => (
                        JointMotion::Rotation(axis),
                        Motion::new(Vector3::zeros(), axis),
                    ),
                    JointKind::Prismatic => (
                        JointMotion::Translation(axis),
                        Motion::new(axis, Vector3::zeros()),
                    ),
                };
                Body {
                    parent: joint.parent,
                    dof: base_nv + joint.dof,
                    coordinate: base_nq + joint.dof,
                    multiplier: joint.multiplier,
                    offset: joint.offset,
                    placement: Transform::from_pose(&joint.placement),
                    motion,
                    subspace: unit_subspace * joint.multiplier,
                    inertia: SpatialInertia::from_model(&joint.body),
                }
            })
            .collect();
        let frames = model
            .frames
            .iter()
            .map(|f| FrameAttachment {
                body: f.body,
                placement: Transform::from_pose(&f.placement),
            })
            .collect();
        let mut drivers = vec![0usize; model.dof()];
        for joint in &model.joints {
            if let Some(count) = drivers.get_mut(joint.dof) {
                *count += 1;
            }
        }
        let (x, y, z) = (Vector3::x(), Vector3::y(), Vector3::z());
        let zero = Vector3::zeros();
        let subspace = match model.base.kind {
            BaseKind::Fixed => vec![],
            BaseKind::Floating => [
                (x, zero),
                (y, zero),
                (z, zero),
                (zero, x),
                (zero, y),
                (zero, z),
            ]
            .map(|(l, a)| Motion::new(l, a))
            .to_vec(),
            BaseKind::Planar => vec![
                Motion::new(x, zero),
                Motion::new(y, zero),
                Motion::new(zero, z),
            ],
        };
        let base = BaseBody {
            kind: model.base.kind,
            placement: Transform::from_pose(&model.base.placement),
            subspace,
            inertia: SpatialInertia::from_model(&model.base_inertia),
        };
        SpatialModel {
            bodies,
            frames,
            base,
            dof: model.dof(),
            nq: model.nq(),
            nv: model.nv(),
            gravity: Vector3::from(model.gravity),
            has_mimic: drivers.iter().any(|&c| c > 1) || model.joints.iter().any(|j| j.is_mimic()),
        }
    }

    /// The moving bodies from `body` up to the root, `body` first.
    pub fn ancestors(&self, body: Option<usize>) -> impl Iterator<Item = usize> + '_ {
        std::iter::successors(body, move |&b| self.bodies[b].parent)
    }

    /// Checks `q` against [`SpatialModel::nq`] (see [`check_len`]).
    fn check_q(&self, q: &[f64]) {
        self.check_entries("q", q, self.nq, "nq");
    }

    /// Checks a velocity-sized argument against [`SpatialModel::nv`].
    fn check_v(&self, what: &str, values: &[f64]) {
        self.check_entries(what, values, self.nv, "nv");
    }

    fn check_entries(&self, what: &str, values: &[f64], expected: usize, size: &str) {
        if !self.base.is_moving() {
            return check_len(what, values, self.dof);
        }
        assert!(
            values.len() == expected,
            "kinodyn::Reference: {what} has {} entries, the model has {size} = {expected} \
             (a {} base and {} DoFs)",
            values.len(),
            self.base.kind.name(),
            self.dof
        );
    }

    /// Refuses an algorithm that is implemented for fixed bases only.
    fn check_fixed_base(&self, what: &str) {
        assert!(
            !self.base.is_moving(),
            "kinodyn::Reference: {what} is not implemented for a {} base (only for fixed bases)",
            self.base.kind.name()
        );
    }
}

/// The workspace: every intermediate and result, allocated once (Pinocchio's `Data`).
///
/// Each algorithm overwrites the fields it uses; a field holds what the most
/// recent algorithm that writes it computed. Per-body vectors are indexed by
/// body (= joint) number.
#[derive(Clone, Debug)]
pub struct Data {
    /// The base body's share of the workspace (unused for a fixed base,
    /// except `world_from_base`, the placement).
    pub base: BaseData,
    /// Joint transforms `parent ← body` (Pinocchio `liMi`).
    pub parent_from_body: Vec<Transform>,
    /// Body poses `world ← body` (Pinocchio `oMi`); every algorithm's forward
    /// pass writes them.
    pub world_from_body: Vec<Transform>,
    /// Body velocities in the body frame.
    pub v: Vec<Motion>,
    /// Body accelerations in the body frame (RNEA and ABA include the
    /// fictitious base acceleration −g; J̇q̇ does not).
    pub a: Vec<Motion>,
    /// RNEA: force exerted on body `i` through joint `i`, body frame.
    pub f: Vec<Force>,
    /// CRBA: composite inertia of the subtree of each body, body frame.
    pub composite: Vec<SpatialInertia>,
    /// ABA: articulated-body inertia, body frame.
    pub articulated: Vec<Matrix6<f64>>,
    /// ABA: articulated bias force, body frame.
    pub articulated_bias: Vec<Force>,
    /// ABA: `U = IA S`.
    pub aba_u: Vec<Vector6<f64>>,
    /// ABA: `D = Sᵀ U`.
    pub aba_d: Vec<f64>,
    /// ABA: `u = τ − Sᵀ pA`.
    pub aba_tau: Vec<f64>,
    /// ABA and J̇q̇: velocity-product acceleration `v × S q̇`, body frame.
    pub velocity_product: Vec<Motion>,
    /// Coriolis: body velocities in the world frame.
    pub world_v: Vec<Motion>,
    /// Coriolis: joint subspaces `S` in the world frame (Jacobian columns).
    pub world_subspace: Vec<Motion>,
    /// Coriolis: their time derivatives `v × S`, world frame.
    pub world_subspace_dot: Vec<Motion>,
    /// Coriolis: composite inertias, world frame.
    pub world_composite: Vec<SpatialInertia>,
    /// Coriolis: composite body Coriolis matrices `B`, world frame.
    pub world_coriolis: Vec<Matrix6<f64>>,
    /// Inverse dynamics result τ.
    pub tau: DVector<f64>,
    /// Gravity torques g.
    pub gravity: DVector<f64>,
    /// Nonlinear effects C q̇ + g.
    pub nonlinear_effects: DVector<f64>,
    /// Mass matrix H (full, symmetric).
    pub mass_matrix: DMatrix<f64>,
    /// Coriolis matrix C.
    pub coriolis: DMatrix<f64>,
    /// Forward dynamics result q̈.
    pub qdd: DVector<f64>,
    /// Frame Jacobian, 6 x n (linear rows first, world axes).
    pub jacobian: Matrix6xX<f64>,
    /// Frame drift J̇q̇ (classical acceleration at q̈ = 0, world axes).
    pub jdot_qd: Vector6<f64>,
    /// Centre of mass of the robot, world frame.
    pub com: Vector3<f64>,
    /// Centroidal momentum map A_g, 6 x nv (linear momentum, then angular
    /// momentum about the centre of mass, world axes).
    pub centroidal_map: Matrix6xX<f64>,
    /// Cholesky factor workspace (forward dynamics with mimic joints, H⁻¹).
    pub cholesky: DMatrix<f64>,
    /// Derivatives: tangent (derivative along one input) of each body's
    /// velocity, body frame.
    pub tangent_v: Vec<Motion>,
    /// Derivatives: tangent of each body's acceleration, body frame.
    pub tangent_a: Vec<Motion>,
    /// Derivatives: tangent of the force through each joint, body frame.
    pub tangent_f: Vec<Force>,
    /// ∂τ/∂q of inverse dynamics, nv x nv (row: output entry, column:
    /// input entry; a moving base's tangent space).
    pub dtau_dq: DMatrix<f64>,
    /// ∂τ/∂q̇ of inverse dynamics.
    pub dtau_dqd: DMatrix<f64>,
    /// ∂g/∂q of the gravity torques.
    pub dg_dq: DMatrix<f64>,
    /// H⁻¹, which is also ∂q̈/∂τ of forward dynamics.
    pub inverse_mass_matrix: DMatrix<f64>,
    /// ∂q̈/∂q of forward dynamics.
    pub dqdd_dq: DMatrix<f64>,
    /// ∂q̈/∂q̇ of forward dynamics.
    pub dqdd_dqd: DMatrix<f64>,
}

/// The base body's part of [`Data`]: its pose, motion, forces and composites.
#[derive(Clone, Debug)]
pub struct BaseData {
    /// `world ← base` (the placement for a fixed base).
    pub world_from_base: Transform,
    /// Base velocity, base frame.
    pub v: Motion,
    /// Base acceleration, base frame (RNEA and ABA include −g).
    pub a: Motion,
    /// RNEA: net force on the base body and everything it carries, base frame.
    pub f: Force,
    /// CRBA: composite inertia of the whole robot, base frame.
    pub composite: SpatialInertia,
    /// ABA: articulated-body inertia of the whole robot at the base, base frame.
    pub articulated: Matrix6<f64>,
    /// ABA: its bias force.
    pub articulated_bias: Force,
    /// ABA: `D = Sᵀ IA S` of the base joint (`nv_B x nv_B`).
    pub aba_d: DMatrix<f64>,
    /// ABA: Cholesky factor workspace of `D`.
    pub aba_factor: DMatrix<f64>,
    /// ABA: `u = τ_B − Sᵀ pA − (IA S)ᵀ a'`, overwritten with `v̇_B`.
    pub aba_u: DVector<f64>,
    /// Coriolis and centroidal map: base velocity, world frame.
    pub world_v: Motion,
    /// Coriolis and centroidal map: base subspace columns, world frame.
    pub world_subspace: Vec<Motion>,
    /// Coriolis: their time derivatives `v × S`, world frame.
    pub world_subspace_dot: Vec<Motion>,
    /// Coriolis and centroidal map: composite inertia of the whole robot, world frame.
    pub world_composite: SpatialInertia,
    /// Coriolis: composite body Coriolis matrix of the whole robot, world frame.
    pub world_coriolis: Matrix6<f64>,
    /// Derivatives: tangent (derivative along one input) of the base
    /// velocity, base frame.
    pub tangent_v: Motion,
    /// Derivatives: tangent of the base acceleration, base frame.
    pub tangent_a: Motion,
    /// Derivatives: tangent of the net force on the base body and
    /// everything it carries, base frame.
    pub tangent_f: Force,
}

impl BaseData {
    /// A workspace for `base`.
    pub fn new(base: &BaseBody) -> BaseData {
        let k = base.subspace.len();
        BaseData {
            world_from_base: base.placement,
            v: Motion::zero(),
            a: Motion::zero(),
            f: Force::zero(),
            composite: SpatialInertia::zero(),
            articulated: Matrix6::zeros(),
            articulated_bias: Force::zero(),
            aba_d: DMatrix::zeros(k, k),
            aba_factor: DMatrix::zeros(k, k),
            aba_u: DVector::zeros(k),
            world_v: Motion::zero(),
            world_subspace: vec![Motion::zero(); k],
            world_subspace_dot: vec![Motion::zero(); k],
            world_composite: SpatialInertia::zero(),
            world_coriolis: Matrix6::zeros(),
            tangent_v: Motion::zero(),
            tangent_a: Motion::zero(),
            tangent_f: Force::zero(),
        }
    }
}

impl Data {
    /// A workspace for `model`.
    pub fn new(model: &SpatialModel) -> Data {
        let nb = model.bodies.len();
        let n = model.nv;
        Data {
            base: BaseData::new(&model.base),
            parent_from_body: vec![Transform::identity(); nb],
            world_from_body: vec![Transform::identity(); nb],
            v: vec![Motion::zero(); nb],
            a: vec![Motion::zero(); nb],
            f: vec![Force::zero(); nb],
            composite: vec![SpatialInertia::zero(); nb],
            articulated: vec![Matrix6::zeros(); nb],
            articulated_bias: vec![Force::zero(); nb],
            aba_u: vec![Vector6::zeros(); nb],
            aba_d: vec![0.0; nb],
            aba_tau: vec![0.0; nb],
            velocity_product: vec![Motion::zero(); nb],
            world_v: vec![Motion::zero(); nb],
            world_subspace: vec![Motion::zero(); nb],
            world_subspace_dot: vec![Motion::zero(); nb],
            world_composite: vec![SpatialInertia::zero(); nb],
            world_coriolis: vec![Matrix6::zeros(); nb],
            tau: DVector::zeros(n),
            gravity: DVector::zeros(n),
            nonlinear_effects: DVector::zeros(n),
            mass_matrix: DMatrix::zeros(n, n),
            coriolis: DMatrix::zeros(n, n),
            qdd: DVector::zeros(n),
            jacobian: Matrix6xX::zeros(n),
            jdot_qd: Vector6::zeros(),
            com: Vector3::zeros(),
            centroidal_map: Matrix6xX::zeros(n),
            cholesky: DMatrix::zeros(n, n),
            tangent_v: vec![Motion::zero(); nb],
            tangent_a: vec![Motion::zero(); nb],
            tangent_f: vec![Force::zero(); nb],
            dtau_dq: DMatrix::zeros(n, n),
            dtau_dqd: DMatrix::zeros(n, n),
            dg_dq: DMatrix::zeros(n, n),
            inverse_mass_matrix: DMatrix::zeros(n, n),
            dqdd_dq: DMatrix::zeros(n, n),
            dqdd_dqd: DMatrix::zeros(n, n),
        }
    }
}

/// The generic numeric reference for one model: the model, its spatial form
/// and a workspace.
///
/// Methods take `&mut self` because they compute in the workspace. Vector
/// arguments are in model DoF order ([`Model::dof_names`]); frames are
/// indices into [`Model::frames`] (see [`Model::frame_index`]).
#[derive(Clone, Debug)]
pub struct Reference {
    model: Model,
    spatial: SpatialModel,
    data: Data,
}

impl Reference {
    /// Prepares the reference for `model` (converts it to spatial form and
    /// allocates the workspace).
    ///
    /// The model must satisfy [`Model`]'s documented invariants (as every
    /// model from [`Model::from_urdf_str`] does): `parent < i`, `dof` indices
    /// within [`Model::dof`], frame bodies within the joints. Its numbers may
    /// be anything: zero masses or inertias give non-finite results where a
    /// quantity is undefined (forward dynamics), never a panic.
    pub fn new(model: &Model) -> Reference {
        let spatial = SpatialModel::new(model);
        let data = Data::new(&spatial);
        Reference {
            model: model.clone(),
            spatial,
            data,
        }
    }

    /// The model, with the gravity currently in use.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The model in spatial form.
    pub fn spatial(&self) -> &SpatialModel {
        &self.spatial
    }

    /// The workspace, holding the results of the latest computations.
    pub fn data(&self) -> &Data {
        &self.data
    }

    /// Number of degrees of freedom of the joints ([`Model::dof`]; the
    /// base's are not counted: see [`Reference::nv`]).
    pub fn dof(&self) -> usize {
        self.spatial.dof
    }

    /// Entries of the configuration `q` ([`Model::nq`]): 7 + n for a
    /// floating base, 3 + n for a planar one, n for a fixed one.
    pub fn nq(&self) -> usize {
        self.spatial.nq
    }

    /// Entries of the velocity `v` and of `v̇`, `τ`, each side of H and the
    /// Jacobian's columns ([`Model::nv`]): 6 + n, 3 + n or n.
    pub fn nv(&self) -> usize {
        self.spatial.nv
    }

    /// How the base moves.
    pub fn base_kind(&self) -> BaseKind {
        self.spatial.base.kind
    }

    /// Changes the gravity vector (world frame) used by every later call.
    pub fn set_gravity(&mut self, g: [f64; 3]) {
        self.model.gravity = g;
        self.spatial.gravity = Vector3::from(g);
    }

    /// Inverse dynamics τ(q, q̇, q̈) by RNEA, with the model's gravity. With a
    /// moving base, `qd`, `qdd` are v and v̇ and τ starts with the base
    /// wrench (base frame, about its origin; see [`BaseBody`]).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or another slice's length not [`Reference::nv`].
    pub fn inverse_dynamics(&mut self, q: &[f64], qd: &[f64], qdd: &[f64]) -> DVector<f64> {
        self.compute_inverse_dynamics(q, qd, qdd).clone()
    }

    /// The joint-space mass matrix H(q) by CRBA (full, symmetric, nv x nv).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn mass_matrix(&mut self, q: &[f64]) -> DMatrix<f64> {
        self.compute_mass_matrix(q).clone()
    }

    /// The Christoffel-consistent Coriolis matrix C(q, q̇) (Ḣ − 2C skew-symmetric).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or `qd.len()` not [`Reference::nv`].
    pub fn coriolis(&mut self, q: &[f64], qd: &[f64]) -> DMatrix<f64> {
        self.compute_coriolis(q, qd).clone()
    }

    /// Gravity torques g(q) (for a floating base, its first six entries are
    /// the wrench that holds the robot up: minus its weight, in the base frame).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn gravity(&mut self, q: &[f64]) -> DVector<f64> {
        self.compute_gravity(q).clone()
    }

    /// Nonlinear effects C(q, q̇) q̇ + g(q), by RNEA at q̈ = 0.
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or `qd.len()` not [`Reference::nv`].
    pub fn nonlinear_effects(&mut self, q: &[f64], qd: &[f64]) -> DVector<f64> {
        self.compute_nonlinear_effects(q, qd).clone()
    }

    /// Forward dynamics q̈(q, q̇, τ) (v̇ for a moving base): ABA (with the
    /// floating or planar base as its root), or Cholesky of H for models with
    /// mimic joints.
    ///
    /// When H is singular (e.g. massless bodies at the end of a chain) the
    /// result is not finite.
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or another slice's length not [`Reference::nv`].
    pub fn forward_dynamics(&mut self, q: &[f64], qd: &[f64], tau: &[f64]) -> DVector<f64> {
        self.compute_forward_dynamics(q, qd, tau).clone()
    }

    /// Derivatives of inverse dynamics `(∂τ/∂q, ∂τ/∂q̇)` at (q, q̇, q̈), nv x nv,
    /// entry `(r, c)` = ∂τ\[r\]/∂x\[c\], by forward-mode (tangent) RNEA
    /// (Pinocchio `computeRNEADerivatives`). ∂τ/∂q̈ is H. With mimic joints
    /// the columns are the derivatives by each DoF (chain rule through the
    /// multipliers). With a floating or planar base, `qd`, `qdd` are v and
    /// v̇ and ∂/∂q is in the tangent space: column `k` is
    /// `d/dε τ(integrate(q, ε e_k), v, v̇)` at `ε = 0`
    /// ([`crate::configuration::integrate`]), v and v̇ held in base-frame
    /// coordinates, as Pinocchio's with a `JointModelFreeFlyer` or
    /// `JointModelPlanar` root joint.
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or another slice's length not
    /// [`Reference::nv`].
    pub fn inverse_dynamics_derivatives(
        &mut self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> (DMatrix<f64>, DMatrix<f64>) {
        let (dq, dqd) = self.compute_inverse_dynamics_derivatives(q, qd, qdd);
        (dq.clone(), dqd.clone())
    }

    /// ∂g/∂q of the gravity torques, nv x nv, by tangent RNEA at q̇ = q̈ = 0
    /// (Pinocchio `computeGeneralizedGravityDerivatives`; a moving base's
    /// tangent space, as [`Reference::inverse_dynamics_derivatives`]).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn gravity_derivatives(&mut self, q: &[f64]) -> DMatrix<f64> {
        self.compute_gravity_derivatives(q).clone()
    }

    /// The inverse mass matrix H(q)⁻¹ (symmetric, nv x nv), from the Cholesky
    /// factor of H. Not finite when H is singular.
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`].
    pub fn inverse_mass_matrix(&mut self, q: &[f64]) -> DMatrix<f64> {
        self.compute_inverse_mass_matrix(q).clone()
    }

    /// Derivatives of forward dynamics `(∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ)` at (q, q̇, τ),
    /// each nv x nv, entry `(r, c)` = ∂q̈\[r\]/∂x\[c\]: ∂q̈/∂τ = H⁻¹ and
    /// ∂q̈/∂x = −H⁻¹ ∂τ/∂x with ∂τ/∂x of inverse dynamics at q̈ = FD(q, q̇, τ)
    /// (Pinocchio `computeABADerivatives`; a moving base's tangent space, as
    /// [`Reference::inverse_dynamics_derivatives`]). Not finite when H is
    /// singular.
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or another slice's length not
    /// [`Reference::nv`].
    pub fn forward_dynamics_derivatives(
        &mut self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
    ) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let (dq, dqd, dtau) = self.compute_forward_dynamics_derivatives(q, qd, tau);
        (dq.clone(), dqd.clone(), dtau.clone())
    }

    /// Pose `world ← frame` of a frame as an isometry.
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or `frame` is not a frame index.
    pub fn frame_pose(&mut self, q: &[f64], frame: usize) -> nalgebra::Isometry3<f64> {
        let x = self.frame_transform(q, frame);
        let rotation = nalgebra::Rotation3::from_matrix_unchecked(x.rotation);
        nalgebra::Isometry3::from_parts(
            x.translation.into(),
            nalgebra::UnitQuaternion::from_rotation_matrix(&rotation),
        )
    }

    /// The frame Jacobian, 6 x nv: linear velocity of the frame origin, then
    /// angular velocity, both in world axes (Pinocchio `LOCAL_WORLD_ALIGNED`).
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`] or `frame` is not a frame index.
    pub fn jacobian(&mut self, q: &[f64], frame: usize) -> Matrix6xX<f64> {
        self.compute_jacobian(q, frame).clone()
    }

    /// The drift J̇ q̇: classical acceleration `[p̈; ω̇]` of the frame at q̈ = 0,
    /// world axes (Pinocchio `getFrameClassicalAcceleration`, `LOCAL_WORLD_ALIGNED`).
    /// With a moving base it is not zero on the base frame: `R (ω × v)` at its origin.
    ///
    /// # Panics
    /// If `q.len()` is not [`Reference::nq`], `qd.len()` not [`Reference::nv`]
    /// or `frame` is not a frame index.
    pub fn jdot_qd(&mut self, q: &[f64], qd: &[f64], frame: usize) -> Vector6<f64> {
        *self.compute_jdot_qd(q, qd, frame)
    }
}

/// Panics with a clear message unless `values` has one entry per DoF.
fn check_len(what: &str, values: &[f64], dof: usize) {
    assert!(
        values.len() == dof,
        "kinodyn::Reference: {what} has {} entries, the model has {dof} DoFs",
        values.len()
    );
}
