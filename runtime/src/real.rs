//! [`Real`]: the number types a robot generated with `scalar = generic`
//! computes in, and the number types of the control structs.
//!
//! Implemented for `f64`, `f32` and the SIMD lane types
//! [`Lanes<f64, L>`](crate::batch::Lanes) and `Lanes<f32, L>`. Bring your own
//! — a dual number for derivatives, an interval for bounds — by implementing
//! it: the generated code uses only `+ − × ÷`, unary `−`, [`Real::from_f64`]
//! for its constants, and the methods below.
//!
//! ```
//! use kinodyn::Real;
//! // A "generated" generic function: constants through from_f64.
//! fn lever<T: Real>(q: &[T; 1]) -> T {
//!     let (s, _c) = q[0].sin_cos();
//!     T::from_f64(0.5) * s
//! }
//! assert_eq!(lever(&[0.0_f64]), 0.0);
//! assert!((lever(&[1.0_f32]) - 0.5 * 1.0_f32.sin()).abs() < 1e-7);
//! ```

use core::ops::{Add, Div, Mul, Neg, Sub};

use crate::batch::Lanes;

/// A real number type for generated code (`scalar = generic`) and the
/// control structs.
pub trait Real:
    Copy
    + PartialEq
    + core::fmt::Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// `0`.
    const ZERO: Self;
    /// The constant `x` in this type (rounded once for `f32`).
    fn from_f64(x: f64) -> Self;
    /// `(sin x, cos x)`.
    fn sin_cos(self) -> (Self, Self);
    /// `√x`.
    fn sqrt(self) -> Self;
    /// The larger of the two (the other one if one is NaN, as `f64::max`).
    fn max(self, other: Self) -> Self;
    /// The smaller of the two (the other one if one is NaN, as `f64::min`).
    fn min(self, other: Self) -> Self;
    /// `1 / x`.
    fn recip(self) -> Self {
        Self::from_f64(1.0) / self
    }
    /// `self · a + b`: generated code writes its multiply–adds through it.
    /// The default is `self * a + b`; `f64`, `f32` and the lane types fuse it
    /// into one FMA instruction where the build enables FMA
    /// ([`crate::math::mul_add`]), so that generic code instantiated with
    /// them gives the bits of the `f64`, `f32` and batch code.
    fn mul_add(self, a: Self, b: Self) -> Self {
        self * a + b
    }
}

impl Real for f64 {
    const ZERO: f64 = 0.0;
    #[inline(always)]
    fn from_f64(x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn sin_cos(self) -> (f64, f64) {
        crate::math::sin_cos(self)
    }
    #[inline(always)]
    fn sqrt(self) -> f64 {
        crate::math::sqrt(self)
    }
    #[inline(always)]
    fn max(self, other: f64) -> f64 {
        f64::max(self, other)
    }
    #[inline(always)]
    fn min(self, other: f64) -> f64 {
        f64::min(self, other)
    }
    #[inline(always)]
    fn mul_add(self, a: f64, b: f64) -> f64 {
        crate::math::mul_add(self, a, b)
    }
}

impl Real for f32 {
    const ZERO: f32 = 0.0;
    #[inline(always)]
    fn from_f64(x: f64) -> f32 {
        x as f32
    }
    #[inline(always)]
    fn sin_cos(self) -> (f32, f32) {
        crate::math::sin_cos_f32(self)
    }
    #[inline(always)]
    fn sqrt(self) -> f32 {
        crate::math::sqrt_f32(self)
    }
    #[inline(always)]
    fn max(self, other: f32) -> f32 {
        f32::max(self, other)
    }
    #[inline(always)]
    fn min(self, other: f32) -> f32 {
        f32::min(self, other)
    }
    #[inline(always)]
    fn mul_add(self, a: f32, b: f32) -> f32 {
        crate::math::mul_add_f32(self, a, b)
    }
}

/// The lane types: every lane computes what the scalar type computes.
macro_rules! lanes {
    ($t:ty) => {
        impl<const L: usize> Real for Lanes<$t, L> {
            const ZERO: Lanes<$t, L> = Lanes([0.0; L]);
            #[inline(always)]
            fn from_f64(x: f64) -> Lanes<$t, L> {
                Lanes([<$t as Real>::from_f64(x); L])
            }
            #[inline(always)]
            fn sin_cos(self) -> (Lanes<$t, L>, Lanes<$t, L>) {
                Lanes::<$t, L>::sin_cos(self)
            }
            #[inline(always)]
            fn sqrt(self) -> Lanes<$t, L> {
                Lanes::<$t, L>::sqrt(self)
            }
            #[inline(always)]
            fn max(self, other: Lanes<$t, L>) -> Lanes<$t, L> {
                Lanes::<$t, L>::max(self, other)
            }
            #[inline(always)]
            fn min(self, other: Lanes<$t, L>) -> Lanes<$t, L> {
                Lanes::<$t, L>::min(self, other)
            }
            #[inline(always)]
            fn mul_add(self, a: Lanes<$t, L>, b: Lanes<$t, L>) -> Lanes<$t, L> {
                Lanes::<$t, L>::mul_add(self, a, b)
            }
        }
    };
}

lanes!(f64);
lanes!(f32);
