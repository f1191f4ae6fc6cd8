//! Operators on [`Quaternion`].
//!
//! | expression | meaning                              |
//! |------------|--------------------------------------|
//! | `p * q`    | Hamilton product (`ij = k`)          |
//! | `p + q`    | componentwise sum                    |
//! | `p - q`    | componentwise difference             |
//! | `-q`       | negation                             |
//! | `q * s`    | scaling by a real `s`                |
//! | `q / s`    | division by a real `s`               |
//! | `p *= q`, `p += q`, `p -= q`, `q *= s`, `q /= s` | the same, in place |

use super::Quaternion;
use crate::Real;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

impl<T: Real> Mul for Quaternion<T> {
    type Output = Self;
    /// The Hamilton product of the notes §7.2:
    /// `(ae − bf − cg − dh, be + af − dg + ch, ce + df + ag − bh, de − cf + bg + ah)`,
    /// computed in f64 as pairs of fused products (`so3::formulas::hamilton`, the
    /// product every rotation formula uses) and rounded once to `T`.
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// let p = Quaternion::new(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!(p * Quaternion::new(0.0, 5.0, 6.0, 0.0), Quaternion::new(-28.0, -19.0, 26.0, -3.0));
    /// ```
    #[inline(always)]
    fn mul(self, q: Self) -> Self {
        crate::lanes::fused(
            #[inline(always)]
            || Self::narrowed(crate::so3::formulas::hamilton(self.wide(), q.wide())),
        )
    }
}

impl<T: Real> Add for Quaternion<T> {
    type Output = Self;
    #[inline(always)]
    fn add(self, q: Self) -> Self {
        Self::new(self.w + q.w, self.x + q.x, self.y + q.y, self.z + q.z)
    }
}

impl<T: Real> Sub for Quaternion<T> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, q: Self) -> Self {
        Self::new(self.w - q.w, self.x - q.x, self.y - q.y, self.z - q.z)
    }
}

impl<T: Real> Neg for Quaternion<T> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::new(-self.w, -self.x, -self.y, -self.z)
    }
}

impl<T: Real> Mul<T> for Quaternion<T> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, s: T) -> Self {
        Self::new(self.w * s, self.x * s, self.y * s, self.z * s)
    }
}

impl<T: Real> Div<T> for Quaternion<T> {
    type Output = Self;
    #[inline(always)]
    fn div(self, s: T) -> Self {
        Self::new(self.w / s, self.x / s, self.y / s, self.z / s)
    }
}

impl Mul<Quaternion<f64>> for f64 {
    type Output = Quaternion<f64>;
    #[inline(always)]
    fn mul(self, q: Quaternion<f64>) -> Quaternion<f64> {
        q * self
    }
}

impl Mul<Quaternion<f32>> for f32 {
    type Output = Quaternion<f32>;
    #[inline(always)]
    fn mul(self, q: Quaternion<f32>) -> Quaternion<f32> {
        q * self
    }
}

macro_rules! assign {
    ($tr:ident, $f:ident, $op:tt, $rhs:ty) => {
        impl<T: Real> $tr<$rhs> for Quaternion<T> {
            #[inline(always)]
            fn $f(&mut self, r: $rhs) {
                *self = *self $op r;
            }
        }
    };
}
assign!(MulAssign, mul_assign, *, Quaternion<T>);
assign!(AddAssign, add_assign, +, Quaternion<T>);
assign!(SubAssign, sub_assign, -, Quaternion<T>);
assign!(MulAssign, mul_assign, *, T);
assign!(DivAssign, div_assign, /, T);
