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

use super::Quaternion;
use crate::Real;
use core::ops::{Add, Div, Mul, Neg, Sub};

impl<T: Real> Mul for Quaternion<T> {
    type Output = Self;
    /// The Hamilton product of the notes §7.2:
    /// `(ae − bf − cg − dh, be + af − dg + ch, ce + df + ag − bh, de − cf + bg + ah)`.
    #[inline(always)]
    fn mul(self, q: Self) -> Self {
        let (a, b, c, d) = (self.w, self.x, self.y, self.z);
        let (e, f, g, h) = (q.w, q.x, q.y, q.z);
        Self::new(
            a * e - b * f - c * g - d * h,
            b * e + a * f - d * g + c * h,
            c * e + d * f + a * g - b * h,
            d * e - c * f + b * g + a * h,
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
