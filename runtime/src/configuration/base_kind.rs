// The base kinds without `std` (no model crate): the same enum and methods
// as `kinodyn_model::BaseKind`, which `configuration` re-exports with `std`
// (a unit test there compares the two).

/// How the root body of a model moves (the `no_std` stand-in for the model
/// crate's `BaseKind`, same variants, methods and meaning).
///
/// The configuration `q` and the velocity `v` start with the base's
/// coordinates (Pinocchio's `root_joint` conventions), then the joints' DoFs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum BaseKind {
    /// Bolted to the world: no base coordinates (the default).
    #[default]
    Fixed,
    /// A free flyer: `q = [x, y, z, qx, qy, qz, qw, joints…]`,
    /// `v = [vx, vy, vz, ωx, ωy, ωz, joints…]` in the base frame.
    Floating,
    /// Moving in the world's `x`–`y` plane: `q = [x, y, θ, joints…]`,
    /// `v = [vx, vy, ω, joints…]` in the base frame.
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
