//! The validated kinematic tree: what every later stage reads.
//!
//! A [`Model`] is a fixed-base tree of *moving* joints (revolute, continuous,
//! prismatic). Fixed joints are already merged: the child link's inertia is
//! lumped into the nearest moving ancestor body and its frame is kept in
//! [`Model::frames`], so any link can be an end effector.
//!
//! Conventions (see docs/DESIGN.md): SI units; body `i` is the child link of
//! moving joint `i` and its frame is that joint's frame; joints are numbered
//! depth-first from the root, children in document order, so
//! `joints[i].parent < i`. The DoFs are the non-mimic joints in that order
//! unless [`Model::with_joint_order`] put them in another
//! ([`crate::order`]).

use crate::error::{Error, ErrorKind};
use crate::pose::{Mat3, Pose, Vec3, add, mat_add, parallel_axis, rotate_tensor, scale, sub};

/// The kind of a moving joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// Rotation about `axis`, with position limits.
    Revolute,
    /// Rotation about `axis` without position limits (one angle, not a cos/sin pair).
    Continuous,
    /// Translation along `axis`.
    Prismatic,
}

impl JointKind {
    /// The URDF spelling of this kind.
    pub fn as_str(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
        }
    }

    /// True for revolute and continuous joints.
    pub fn is_rotational(self) -> bool {
        !matches!(self, JointKind::Prismatic)
    }
}

/// Joint limits as written in `<limit>` (SI units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Lower position limit (rad or m).
    pub lower: f64,
    /// Upper position limit (rad or m).
    pub upper: f64,
    /// Maximum effort (N m or N); `0` when not given.
    pub effort: f64,
    /// Maximum velocity (rad/s or m/s); `0` when not given.
    pub velocity: f64,
}

/// How the root body of a model moves.
///
/// The configuration `q` and the velocity `v` start with the base's
/// coordinates (Pinocchio's `root_joint` conventions), then the joints'
/// DoFs: so `q` has [`Model::nq`] entries and `v`, `v̇`, `τ` have
/// [`Model::nv`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum BaseKind {
    /// Bolted to the world: no base coordinates (the default).
    #[default]
    Fixed,
    /// A free flyer: `q = [x, y, z, qx, qy, qz, qw, joints…]` (position of
    /// the base origin in the world, then the unit quaternion world ← base),
    /// `v = [vx, vy, vz, ωx, ωy, ωz, joints…]`, the linear velocity of the
    /// base origin and the angular velocity, both in the base frame.
    Floating,
    /// Moving in the world's `x`–`y` plane: `q = [x, y, θ, joints…]` (`θ`
    /// about the world `z` axis), `v = [vx, vy, ω, joints…]` in the base
    /// frame. Pinocchio's `JointModelPlanar` stores `θ` as `(cos θ, sin θ)`.
    Planar,
}

impl BaseKind {
    /// Every kind.
    pub const ALL: [BaseKind; 3] = [BaseKind::Fixed, BaseKind::Floating, BaseKind::Planar];

    /// The option value (`fixed`, `floating`, `planar`).
    pub fn name(self) -> &'static str {
        match self {
            BaseKind::Fixed => "fixed",
            BaseKind::Floating => "floating",
            BaseKind::Planar => "planar",
        }
    }

    /// The kind called `name`.
    pub fn from_name(name: &str) -> Option<BaseKind> {
        BaseKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// Configuration coordinates of the base: 0, 7 or 3.
    pub fn nq(self) -> usize {
        self.configuration_names().len()
    }

    /// Velocity coordinates of the base: 0, 6 or 3.
    pub fn nv(self) -> usize {
        self.velocity_names().len()
    }

    /// Names of the base's configuration coordinates, in `q` order.
    pub fn configuration_names(self) -> &'static [&'static str] {
        match self {
            BaseKind::Fixed => &[],
            BaseKind::Floating => &["x", "y", "z", "qx", "qy", "qz", "qw"],
            BaseKind::Planar => &["x", "y", "theta"],
        }
    }

    /// Names of the base's velocity coordinates, in `v` order.
    pub fn velocity_names(self) -> &'static [&'static str] {
        match self {
            BaseKind::Fixed => &[],
            BaseKind::Floating => &["vx", "vy", "vz", "wx", "wy", "wz"],
            BaseKind::Planar => &["vx", "vy", "wz"],
        }
    }

    /// True unless fixed.
    pub fn is_moving(self) -> bool {
        self != BaseKind::Fixed
    }
}

/// The root body's joint to the world.
#[derive(Clone, Debug, PartialEq)]
pub struct Base {
    /// Fixed, floating or planar.
    pub kind: BaseKind,
    /// The URDF joint (`floating` or `planar`, parent the world link) it
    /// came from; `None` for a fixed base and for one given as an option.
    pub joint: Option<String>,
    /// The world link of that joint, dropped from the model.
    pub world_link: Option<String>,
    /// Pose of the base frame in the world at the identity configuration
    /// (the joint's `<origin>`; the identity for a base given as an option).
    pub placement: Pose,
}

impl Base {
    /// A fixed base.
    pub const FIXED: Base = Base {
        kind: BaseKind::Fixed,
        joint: None,
        world_link: None,
        placement: Pose::IDENTITY,
    };
}

/// Mass properties of a rigid body, expressed in the body's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// Mass in kg (`>= 0`).
    pub mass: f64,
    /// Centre of mass in the body frame (m). Zero when the mass is zero.
    pub com: Vec3,
    /// Rotational inertia about the centre of mass, in body-frame axes (kg m²),
    /// symmetric positive semi-definite.
    pub inertia: Mat3,
}

impl Inertia {
    /// A body without mass.
    pub const ZERO: Inertia = Inertia {
        mass: 0.0,
        com: [0.0; 3],
        inertia: [[0.0; 3]; 3],
    };

    /// The same body expressed in another frame, `pose` being the current
    /// frame's pose in the new one: `com' = pose · com`, `I' = R I Rᵀ`.
    pub fn transformed(&self, pose: &Pose) -> Inertia {
        Inertia {
            mass: self.mass,
            com: if self.mass == 0.0 {
                [0.0; 3]
            } else {
                pose.transform_point(self.com)
            },
            inertia: rotate_tensor(&pose.rotation, &self.inertia),
        }
    }

    /// Two bodies (expressed in the same frame) rigidly joined into one: the
    /// masses add, the centre of mass is the mass-weighted mean, and each
    /// rotational inertia is shifted to the common centre of mass
    /// (parallel-axis theorem) before they add.
    pub fn combine(&self, other: &Inertia) -> Inertia {
        let mass = self.mass + other.mass;
        let com = if mass > 0.0 {
            scale(
                1.0 / mass,
                add(scale(self.mass, self.com), scale(other.mass, other.com)),
            )
        } else {
            [0.0; 3]
        };
        let own = mat_add(&self.inertia, &parallel_axis(self.mass, sub(self.com, com)));
        let theirs = mat_add(
            &other.inertia,
            &parallel_axis(other.mass, sub(other.com, com)),
        );
        Inertia {
            mass,
            com,
            inertia: mat_add(&own, &theirs),
        }
    }
}

/// A moving joint and the body it carries.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The joint's name in the URDF.
    pub name: String,
    /// Revolute, continuous or prismatic.
    pub kind: JointKind,
    /// Index of the parent body (= parent moving joint), `None` for the fixed base.
    pub parent: Option<usize>,
    /// Pose of the joint frame at zero joint value in the parent body frame
    /// (any fixed joints between the two are folded in).
    pub placement: Pose,
    /// Unit joint axis in the joint frame.
    pub axis: Vec3,
    /// Position limits; `None` when the URDF has no `<limit>`, and always for
    /// continuous joints (whose `<limit>`, often `lower="0" upper="0"`, only
    /// carries effort and velocity).
    pub limits: Option<Limits>,
    /// The degree of freedom that drives this joint.
    pub dof: usize,
    /// Joint value = `multiplier * q[dof] + offset`; `(1, 0)` unless the joint is a `<mimic>`.
    pub multiplier: f64,
    /// See [`Joint::multiplier`].
    pub offset: f64,
    /// The joint named in `<mimic joint="...">`, when this joint follows another.
    pub mimic: Option<String>,
    /// The URDF child link of the joint.
    pub child_link: String,
    /// Lumped mass properties of the child link and every link fixed to it.
    pub body: Inertia,
}

impl Joint {
    /// True when the joint follows another through `<mimic>` and has no DoF of its own.
    pub fn is_mimic(&self) -> bool {
        self.mimic.is_some()
    }
}

/// A degree of freedom: the generalised coordinate `q[i]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Dof {
    /// Name of the joint that owns this coordinate.
    pub name: String,
    /// Index of that joint in [`Model::joints`].
    pub joint: usize,
}

/// A named frame (one per URDF link), rigidly attached to a body.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// The link name.
    pub name: String,
    /// The body the frame is fixed to; `None` for the fixed base.
    pub body: Option<usize>,
    /// Pose of the frame in that body's frame.
    pub placement: Pose,
}

/// Where a model came from: shown in error messages and generated headers.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Source {
    /// The path as the user gave it, or `<string>` for text parsed directly.
    pub path: String,
    /// FNV-1a 64-bit hash of the URDF bytes.
    pub hash: u64,
}

/// A validated kinematic tree on a fixed, floating or planar base.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// The `<robot name="...">` attribute.
    pub name: String,
    /// Where the URDF came from.
    pub source: Source,
    /// Name of the root link (the world / base frame).
    pub root_link: String,
    /// Moving joints, depth-first from the root; `joints[i].parent < Some(i)`.
    pub joints: Vec<Joint>,
    /// Generalised coordinates in order (mimic joints have none): the
    /// non-mimic joints in joint order, or as [`Model::with_joint_order`]
    /// put them.
    pub dofs: Vec<Dof>,
    /// Every link as a frame, in depth-first order (the root link first).
    pub frames: Vec<Frame>,
    /// Names of the fixed joints that were merged, depth-first.
    pub fixed_joints: Vec<String>,
    /// Mass properties lumped on the base body (the root link and the links
    /// fixed to it): no effect on the dynamics of a fixed base.
    pub base_inertia: Inertia,
    /// How the base moves; [`Base::FIXED`] unless the URDF's root joint is
    /// `floating` or `planar` or [`Model::with_base`] made it so.
    pub base: Base,
    /// Gravity in the root frame (m/s²); `(0, 0, -9.81)` unless changed.
    pub gravity: Vec3,
}

/// The default gravity vector, in the root frame.
pub const STANDARD_GRAVITY: Vec3 = [0.0, 0.0, -9.81];

impl Model {
    /// Number of degrees of freedom (generalised coordinates).
    pub fn dof(&self) -> usize {
        self.dofs.len()
    }

    /// Entries of the configuration `q`: the base's ([`BaseKind::nq`]) and
    /// the DoFs.
    pub fn nq(&self) -> usize {
        self.base.kind.nq() + self.dof()
    }

    /// Entries of the velocity `v` (and of `v̇`, `τ`, each side of `H`): the
    /// base's ([`BaseKind::nv`]) and the DoFs.
    pub fn nv(&self) -> usize {
        self.base.kind.nv() + self.dof()
    }

    /// The same robot on a `kind` base, the root link becoming the base body
    /// (Pinocchio's `buildModel(urdf, root_joint)`). `BaseKind::Fixed` on a
    /// fixed model is the model itself; a model whose URDF already has a
    /// floating or planar root joint is refused (the error names it).
    pub fn with_base(&self, kind: BaseKind) -> Result<Model, Error> {
        if let Some(joint) = &self.base.joint {
            return Err(self.error(ErrorKind::BaseAlreadyMoving {
                joint: joint.clone(),
                kind: self.base.kind.name().to_string(),
                option: kind.name().to_string(),
            }));
        }
        let mut model = self.clone();
        model.base = Base {
            kind,
            ..Base::FIXED
        };
        Ok(model)
    }

    /// Names of the entries of `q`: the base's coordinates, prefixed with
    /// the base joint's name (`root_joint` for a base given as an option;
    /// `root_joint.qw`), then the DoF names.
    pub fn configuration_names(&self) -> Vec<String> {
        self.base_prefixed(self.base.kind.configuration_names())
    }

    /// Names of the entries of `v`, as [`Model::configuration_names`].
    pub fn velocity_names(&self) -> Vec<String> {
        self.base_prefixed(self.base.kind.velocity_names())
    }

    fn base_prefixed(&self, names: &[&str]) -> Vec<String> {
        let joint = self.base.joint.as_deref().unwrap_or("root_joint");
        names
            .iter()
            .map(|n| format!("{joint}.{n}"))
            .chain(self.dofs.iter().map(|d| d.name.clone()))
            .collect()
    }

    /// The DoF names in model order: the order of every vector and matrix index.
    pub fn dof_names(&self) -> Vec<&str> {
        self.dofs.iter().map(|d| d.name.as_str()).collect()
    }

    /// Index in [`Model::frames`] of the link called `name`.
    ///
    /// The error lists the closest link names.
    pub fn frame_index(&self, name: &str) -> Result<usize, Error> {
        self.frames
            .iter()
            .position(|f| f.name == name)
            .ok_or_else(|| {
                self.error(ErrorKind::UnknownFrame {
                    name: name.to_string(),
                    suggestions: closest(name, self.frames.iter().map(|f| f.name.as_str())),
                })
            })
    }

    /// The frame of the link called `name`.
    pub fn frame(&self, name: &str) -> Result<&Frame, Error> {
        Ok(&self.frames[self.frame_index(name)?])
    }

    /// Index of the DoF called `name` (the name of its joint).
    pub fn dof_index(&self, name: &str) -> Result<usize, Error> {
        self.dofs
            .iter()
            .position(|d| d.name == name)
            .ok_or_else(|| {
                self.error(ErrorKind::UnknownJoint {
                    name: name.to_string(),
                    suggestions: closest(name, self.dofs.iter().map(|d| d.name.as_str())),
                })
            })
    }

    /// Position limits of each DoF (`None` for continuous joints).
    pub fn dof_limits(&self) -> Vec<Option<Limits>> {
        self.dofs
            .iter()
            .map(|d| self.joints[d.joint].limits)
            .collect()
    }

    /// The moving bodies from `body` up to the root, `body` first.
    pub fn ancestors(&self, body: Option<usize>) -> impl Iterator<Item = usize> + '_ {
        std::iter::successors(body, move |&b| self.joints[b].parent)
    }

    /// An error about this model as a whole (names its file).
    pub fn error(&self, kind: ErrorKind) -> Error {
        Error::file(self.source.path.clone(), kind)
    }
}

/// Cells of the edit-distance tables one lookup may fill: suggestions cost
/// at most about this many steps, whatever the lengths of the names.
const SUGGESTION_BUDGET: usize = 20_000_000;

/// Up to three names closest to `wanted` (by edit distance, substrings
/// first), in bounded time: a name too far in length to qualify is not
/// compared, and the comparisons stop after 2·10⁷ edit-distance cells.
pub fn closest<'a>(wanted: &str, names: impl Iterator<Item = &'a str>) -> Vec<String> {
    let wanted_lower = wanted.to_lowercase();
    let wanted_len = wanted_lower.chars().count();
    let mut budget = SUGGESTION_BUDGET;
    let mut scored: Vec<(usize, &str)> = Vec::new();
    for n in names {
        let lower = n.to_lowercase();
        let len = lower.chars().count();
        let substring = lower.contains(&wanted_lower) || wanted_lower.contains(&lower);
        // The edit distance is at least the difference of the lengths.
        let allowed = if substring {
            999
        } else {
            (wanted.len().max(n.len()) / 2).max(2)
        };
        let cells = wanted_len.saturating_mul(len);
        if wanted_len.abs_diff(len) > allowed || cells > budget {
            continue;
        }
        budget -= cells;
        let d = edit_distance(&wanted_lower, &lower);
        if d <= allowed {
            scored.push((if substring { d } else { 1000 + d }, n));
        }
    }
    scored.sort();
    scored
        .into_iter()
        .take(3)
        .map(|(_, n)| n.to_string())
        .collect()
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let here = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(here + 1);
            prev = here;
        }
    }
    row[b.len()]
}
