//! Spatial (6D) algebra: motion and force vectors, rigid transforms acting on
//! them, and rigid-body spatial inertia.
//!
//! Everything is Featherstone's Plücker algebra on nalgebra fixed-size types.
//! A spatial quantity is always *expressed in* some frame: its linear part is
//! taken at that frame's origin and both parts use that frame's axes.
//!
//! * [`Motion`] `(linear, angular)`: for a body velocity, `angular` is ω and
//!   `linear` is the velocity of the body point that is momentarily at the
//!   frame origin.
//! * [`Force`] `(linear, angular)`: `linear` is the force, `angular` the
//!   moment about the frame origin.
//! * [`Transform`] `a ← b`: `rotation` maps `b` axes to `a` axes and
//!   `translation` is `b`'s origin in `a`, as in Pinocchio's `aMb`.
//! * [`SpatialInertia`]: mass, first moment of mass and rotational inertia
//!   about the frame origin: the linear parameters, so that inertias of
//!   several bodies expressed in one frame simply add.
//!
//! When a 6-vector or 6x6 matrix is needed the order is **linear first, then
//! angular** (Pinocchio's order, and the row order of the Jacobian).

use std::ops::{Add, AddAssign, Mul, Neg, Sub};

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// The cross-product matrix `[v]×`, with `[v]× w = v × w`.
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// A spatial motion vector (velocity, acceleration, motion subspace column).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Motion {
    /// Linear part: the velocity of the point at the frame origin.
    pub linear: Vector3<f64>,
    /// Angular part.
    pub angular: Vector3<f64>,
}

/// A spatial force vector (wrench, momentum).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Force {
    /// Linear part: the force.
    pub linear: Vector3<f64>,
    /// Angular part: the moment about the frame origin.
    pub angular: Vector3<f64>,
}

impl Motion {
    /// The zero motion.
    pub fn zero() -> Motion {
        Motion::default()
    }

    /// A motion from its linear and angular parts.
    pub fn new(linear: Vector3<f64>, angular: Vector3<f64>) -> Motion {
        Motion { linear, angular }
    }

    /// The motion cross product `self × m` (derivative of a motion `m` attached
    /// to a frame moving with velocity `self`).
    pub fn cross(&self, m: &Motion) -> Motion {
        Motion {
            linear: self.angular.cross(&m.linear) + self.linear.cross(&m.angular),
            angular: self.angular.cross(&m.angular),
        }
    }

    /// The force cross product `self ×* f` (derivative of a force `f` attached to
    /// a frame moving with velocity `self`); `self ×* = −(self ×)ᵀ`.
    pub fn cross_force(&self, f: &Force) -> Force {
        Force {
            linear: self.angular.cross(&f.linear),
            angular: self.angular.cross(&f.angular) + self.linear.cross(&f.linear),
        }
    }

    /// The power `self · f` of a force on this motion.
    pub fn dot(&self, f: &Force) -> f64 {
        self.linear.dot(&f.linear) + self.angular.dot(&f.angular)
    }

    /// The 6x6 matrix of `m ↦ self × m`.
    pub fn cross_matrix(&self) -> Matrix6<f64> {
        let w = skew(&self.angular);
        let mut x = Matrix6::zeros();
        x.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
        x.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&skew(&self.linear));
        x.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
        x
    }

    /// The 6x6 matrix of `f ↦ self ×* f`.
    pub fn cross_force_matrix(&self) -> Matrix6<f64> {
        let w = skew(&self.angular);
        let mut x = Matrix6::zeros();
        x.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
        x.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&skew(&self.linear));
        x.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
        x
    }

    /// `[linear; angular]`.
    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(
            self.linear.x,
            self.linear.y,
            self.linear.z,
            self.angular.x,
            self.angular.y,
            self.angular.z,
        )
    }

    /// From `[linear; angular]`.
    pub fn from_vector(v: &Vector6<f64>) -> Motion {
        Motion {
            linear: v.fixed_rows::<3>(0).into_owned(),
            angular: v.fixed_rows::<3>(3).into_owned(),
        }
    }
}

impl Force {
    /// The zero force.
    pub fn zero() -> Force {
        Force::default()
    }

    /// A force from its linear and angular parts.
    pub fn new(linear: Vector3<f64>, angular: Vector3<f64>) -> Force {
        Force { linear, angular }
    }

    /// The 6x6 matrix of `m ↦ m ×* self` (note the order). It is
    /// skew-symmetric; Pinocchio calls it the force cross matrix.
    pub fn cross_bar_matrix(&self) -> Matrix6<f64> {
        let f = -skew(&self.linear);
        let mut x = Matrix6::zeros();
        x.fixed_view_mut::<3, 3>(0, 3).copy_from(&f);
        x.fixed_view_mut::<3, 3>(3, 0).copy_from(&f);
        x.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&-skew(&self.angular));
        x
    }

    /// `[linear; angular]`.
    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(
            self.linear.x,
            self.linear.y,
            self.linear.z,
            self.angular.x,
            self.angular.y,
            self.angular.z,
        )
    }

    /// From `[linear; angular]`.
    pub fn from_vector(v: &Vector6<f64>) -> Force {
        Force {
            linear: v.fixed_rows::<3>(0).into_owned(),
            angular: v.fixed_rows::<3>(3).into_owned(),
        }
    }
}

macro_rules! vector_ops {
    ($t:ident) => {
        impl Add for $t {
            type Output = $t;
            fn add(self, o: $t) -> $t {
                $t {
                    linear: self.linear + o.linear,
                    angular: self.angular + o.angular,
                }
            }
        }
        impl Sub for $t {
            type Output = $t;
            fn sub(self, o: $t) -> $t {
                $t {
                    linear: self.linear - o.linear,
                    angular: self.angular - o.angular,
                }
            }
        }
        impl AddAssign for $t {
            fn add_assign(&mut self, o: $t) {
                self.linear += o.linear;
                self.angular += o.angular;
            }
        }
        impl Neg for $t {
            type Output = $t;
            fn neg(self) -> $t {
                $t {
                    linear: -self.linear,
                    angular: -self.angular,
                }
            }
        }
        impl Mul<f64> for $t {
            type Output = $t;
            fn mul(self, s: f64) -> $t {
                $t {
                    linear: self.linear * s,
                    angular: self.angular * s,
                }
            }
        }
    };
}
vector_ops!(Motion);
vector_ops!(Force);

/// A rigid transform `a ← b`: `x_a = rotation * x_b + translation`.
///
/// Acting on spatial vectors it changes the frame they are expressed in
/// from `b` to `a` ([`Transform::act_motion`], [`Transform::act_force`]);
/// the `inv_act_*` methods go from `a` to `b`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// Rotation `a ← b` (columns: `b`'s axes in `a` coordinates).
    pub rotation: Matrix3<f64>,
    /// `b`'s origin in `a` coordinates.
    pub translation: Vector3<f64>,
}

impl Default for Transform {
    fn default() -> Self {
        Transform::identity()
    }
}

impl Transform {
    /// The identity.
    pub fn identity() -> Transform {
        Transform {
            rotation: Matrix3::identity(),
            translation: Vector3::zeros(),
        }
    }

    /// From a model [`Pose`](crate::model::Pose) (row-major rotation).
    pub fn from_pose(pose: &crate::model::Pose) -> Transform {
        let r = &pose.rotation;
        Transform {
            rotation: Matrix3::new(
                r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
            ),
            translation: Vector3::from(pose.translation),
        }
    }

    /// A rotation by `angle` about the unit `axis` (Rodrigues' formula).
    pub fn rotation_about(axis: &Vector3<f64>, angle: f64) -> Transform {
        let (s, c) = angle.sin_cos();
        let k = skew(axis);
        Transform {
            rotation: Matrix3::identity() + k * s + k * k * (1.0 - c),
            translation: Vector3::zeros(),
        }
    }

    /// A translation by `offset`.
    pub fn translation_by(offset: Vector3<f64>) -> Transform {
        Transform {
            rotation: Matrix3::identity(),
            translation: offset,
        }
    }

    /// `self * other`: `a ← b` composed with `b ← c` gives `a ← c`.
    pub fn compose(&self, other: &Transform) -> Transform {
        Transform {
            rotation: self.rotation * other.rotation,
            translation: self.rotation * other.translation + self.translation,
        }
    }

    /// The inverse `b ← a`.
    pub fn inverse(&self) -> Transform {
        let rt = self.rotation.transpose();
        Transform {
            rotation: rt,
            translation: -(rt * self.translation),
        }
    }

    /// Maps a point from `b` to `a` coordinates.
    pub fn transform_point(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.rotation * p + self.translation
    }

    /// A motion expressed in `b`, re-expressed in `a`.
    pub fn act_motion(&self, m: &Motion) -> Motion {
        let angular = self.rotation * m.angular;
        Motion {
            linear: self.rotation * m.linear + self.translation.cross(&angular),
            angular,
        }
    }

    /// A motion expressed in `a`, re-expressed in `b`.
    pub fn inv_act_motion(&self, m: &Motion) -> Motion {
        let rt = self.rotation.transpose();
        Motion {
            linear: rt * (m.linear - self.translation.cross(&m.angular)),
            angular: rt * m.angular,
        }
    }

    /// A force expressed in `b`, re-expressed in `a`.
    pub fn act_force(&self, f: &Force) -> Force {
        let linear = self.rotation * f.linear;
        Force {
            linear,
            angular: self.rotation * f.angular + self.translation.cross(&linear),
        }
    }

    /// A force expressed in `a`, re-expressed in `b`.
    pub fn inv_act_force(&self, f: &Force) -> Force {
        let rt = self.rotation.transpose();
        Force {
            linear: rt * f.linear,
            angular: rt * (f.angular - self.translation.cross(&f.linear)),
        }
    }

    /// The 6x6 matrix of [`Transform::act_force`]; its transpose is the matrix
    /// of [`Transform::inv_act_motion`].
    pub fn force_matrix(&self) -> Matrix6<f64> {
        let mut x = Matrix6::zeros();
        x.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rotation);
        x.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(skew(&self.translation) * self.rotation));
        x.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.rotation);
        x
    }

    /// A spatial inertia expressed in `b`, re-expressed in `a`.
    pub fn act_inertia(&self, inertia: &SpatialInertia) -> SpatialInertia {
        let r = &self.rotation;
        let h = r * inertia.first_moment;
        let p = skew(&self.translation);
        let hx = skew(&h);
        SpatialInertia {
            mass: inertia.mass,
            first_moment: h + self.translation * inertia.mass,
            rotational: r * inertia.rotational * r.transpose()
                - hx * p
                - p * hx
                - p * p * inertia.mass,
        }
    }
}

/// The spatial inertia of a rigid body (or of several, summed) in some frame.
///
/// Linear parameters: `mass` m, `first_moment` h = m c (c the centre of mass)
/// and `rotational` Ī, the rotational inertia about the frame *origin*. The
/// momentum of a motion `(v, ω)` is `(m v − h × ω, Ī ω + h × v)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SpatialInertia {
    /// Mass (kg).
    pub mass: f64,
    /// Mass times the centre of mass (kg m).
    pub first_moment: Vector3<f64>,
    /// Rotational inertia about the frame origin (kg m²).
    pub rotational: Matrix3<f64>,
}

impl SpatialInertia {
    /// The inertia of nothing.
    pub fn zero() -> SpatialInertia {
        SpatialInertia {
            mass: 0.0,
            first_moment: Vector3::zeros(),
            rotational: Matrix3::zeros(),
        }
    }

    /// From mass, centre of mass and inertia about the centre of mass (parallel-axis theorem).
    pub fn from_com(mass: f64, com: Vector3<f64>, inertia_at_com: Matrix3<f64>) -> SpatialInertia {
        let c = skew(&com);
        SpatialInertia {
            mass,
            first_moment: com * mass,
            rotational: inertia_at_com - c * c * mass,
        }
    }

    /// From a model [`Inertia`](crate::model::Inertia) (body frame).
    pub fn from_model(inertia: &crate::model::Inertia) -> SpatialInertia {
        let i = &inertia.inertia;
        SpatialInertia::from_com(
            inertia.mass,
            Vector3::from(inertia.com),
            Matrix3::new(
                i[0][0], i[0][1], i[0][2], i[1][0], i[1][1], i[1][2], i[2][0], i[2][1], i[2][2],
            ),
        )
    }

    /// The momentum `I m` of a motion (a force).
    pub fn apply(&self, m: &Motion) -> Force {
        Force {
            linear: m.linear * self.mass - self.first_moment.cross(&m.angular),
            angular: self.rotational * m.angular + self.first_moment.cross(&m.linear),
        }
    }

    /// The 6x6 matrix (linear first).
    pub fn matrix(&self) -> Matrix6<f64> {
        let h = skew(&self.first_moment);
        let mut x = Matrix6::zeros();
        x.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * self.mass));
        x.fixed_view_mut::<3, 3>(0, 3).copy_from(&-h);
        x.fixed_view_mut::<3, 3>(3, 0).copy_from(&h);
        x.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.rotational);
        x
    }
}

impl Add for SpatialInertia {
    type Output = SpatialInertia;
    fn add(self, o: SpatialInertia) -> SpatialInertia {
        SpatialInertia {
            mass: self.mass + o.mass,
            first_moment: self.first_moment + o.first_moment,
            rotational: self.rotational + o.rotational,
        }
    }
}

impl AddAssign for SpatialInertia {
    fn add_assign(&mut self, o: SpatialInertia) {
        *self = *self + o;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn motion(a: [f64; 6]) -> Motion {
        Motion::from_vector(&Vector6::from(a))
    }

    fn transform() -> Transform {
        Transform::rotation_about(&Vector3::new(0.6, 0.0, 0.8), 0.7)
            .compose(&Transform::translation_by(Vector3::new(0.3, -1.2, 0.5)))
    }

    #[test]
    fn matrices_agree_with_operations() {
        let v = motion([0.1, -0.4, 0.9, 1.3, 0.2, -0.7]);
        let m = motion([-0.5, 0.8, 0.3, 0.1, 0.6, 0.2]);
        let f = Force::from_vector(&Vector6::new(0.3, 0.1, -0.2, 0.9, -1.1, 0.4));
        let x = transform();
        let inertia = SpatialInertia::from_com(
            2.0,
            Vector3::new(0.1, 0.2, -0.3),
            Matrix3::new(0.3, 0.01, 0.02, 0.01, 0.2, 0.03, 0.02, 0.03, 0.25),
        );
        let close = |a: Vector6<f64>, b: Vector6<f64>| assert!((a - b).norm() < 1e-14, "{a} {b}");
        close(v.cross_matrix() * m.to_vector(), v.cross(&m).to_vector());
        close(
            v.cross_force_matrix() * f.to_vector(),
            v.cross_force(&f).to_vector(),
        );
        close(
            f.cross_bar_matrix() * m.to_vector(),
            m.cross_force(&f).to_vector(),
        );
        close(
            x.force_matrix() * f.to_vector(),
            x.act_force(&f).to_vector(),
        );
        close(
            x.force_matrix().transpose() * m.to_vector(),
            x.inv_act_motion(&m).to_vector(),
        );
        close(
            inertia.matrix() * m.to_vector(),
            inertia.apply(&m).to_vector(),
        );
        let moved = x.act_inertia(&inertia);
        close(
            moved.apply(&x.act_motion(&m)).to_vector(),
            x.act_force(&inertia.apply(&m)).to_vector(),
        );
        assert!((v.cross_force_matrix() + v.cross_matrix().transpose()).norm() < 1e-15);
        assert!((f.cross_bar_matrix() + f.cross_bar_matrix().transpose()).norm() < 1e-15);
        // power is frame-invariant
        assert!((x.act_motion(&m).dot(&x.act_force(&f)) - m.dot(&f)).abs() < 1e-14);
        close(
            x.inv_act_motion(&x.act_motion(&m)).to_vector(),
            m.to_vector(),
        );
        close(
            x.inverse().act_force(&f).to_vector(),
            x.inv_act_force(&f).to_vector(),
        );
    }
}
