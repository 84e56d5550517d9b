//! The body table of looped generated code.
//!
//! Above a size threshold (or with `emission = looped`) the generator emits
//! a function as loops over the robot's bodies instead of straight-line
//! code: the per-body step is traced once by the generator, simplified and
//! written as the loop body, and each robot carries its bodies' constants
//! as a `const` array of [`Body`] (its `LOOPED_BODIES`). Nothing here
//! computes: this is the table's type, shared by every looped robot, and it
//! needs no `std`.

/// One moving body, in the generator's canonical frames (the joint moves
/// about or along its local z axis).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// The parent body's index, or the number of bodies for the root.
    pub parent: usize,
    /// The DoF that drives the joint.
    pub dof: usize,
    /// Joint value = `multiplier · q[dof] + offset` (mimic joints).
    pub multiplier: f64,
    /// See [`Body::multiplier`].
    pub offset: f64,
    /// A prismatic joint (else revolute or continuous).
    pub prismatic: bool,
    /// Rotation parent ← body at zero joint value.
    pub rotation: [[f64; 3]; 3],
    /// The body's origin at zero joint value, in the parent's frame.
    pub translation: [f64; 3],
    /// Mass (kg; grouped with the rigidly attached links).
    pub mass: f64,
    /// First moment of mass `m·c` (kg m), body frame.
    pub first_moment: [f64; 3],
    /// Rotational inertia about the body's origin (kg m²), body frame.
    pub inertia: [[f64; 3]; 3],
}
