//! 3D rotations as unit quaternions (the notes §10–12).
//!
//! | file         | holds                                          |
//! |--------------|------------------------------------------------|
//! | `mod.rs`     | the type, construction, compose, apply         |
//! | `matrix.rs`  | rotation matrices both ways (Shepperd/Markley) |
//! | `rotvec.rs`  | rotation vectors and modified Rodrigues params |
//! | `interp.rs`  | powers, slerp, nlerp, distance                 |
//!
//! Rotations are active: [`UnitQuaternion::rotate`] computes `q v q*`, which
//! turns the vector `v` by the rotation. `a_q_c = a_q_b * b_q_c` composes
//! "first `b_q_c`, then `a_q_b`".

mod interp;
mod matrix;
mod rotvec;
pub mod align; pub mod mean; pub mod spline; // issue 4: averaging, alignment, keyframe interpolation

pub use matrix::{det3, polar3};

use crate::{Quaternion, Real, Result};
use core::ops::Mul;

/// A rotation of 3D space stored as a unit quaternion.
///
/// Invariant: the 2-norm of the quaternion is 1 within a few ulps. Every
/// constructor but [`new_unchecked`](Self::new_unchecked) establishes it.
/// `q` and `−q` are the same rotation; nothing here assumes a sign unless it says so.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct UnitQuaternion<T>(Quaternion<T>);

/// # Construction
impl<T: Real> UnitQuaternion<T> {
    /// The identity rotation `1 + 0i + 0j + 0k`.
    pub fn identity() -> Self {
        Self(Quaternion::one())
    }

    /// Trusts that `|q| = 1`. Everything downstream silently gives wrong results otherwise.
    #[inline(always)]
    pub fn new_unchecked(q: Quaternion<T>) -> Self {
        Self(q)
    }

    /// `q/|q|`, or an error for a zero or non-finite `q`.
    ///
    /// ```
    /// use rotkit::{Quaternion, UnitQuaternion};
    /// let r = UnitQuaternion::try_new(Quaternion::new(0.0, 3.0, 4.0, 0.0)).unwrap();
    /// assert_eq!(r.quaternion().to_wxyz(), [0.0, 0.6, 0.8, 0.0]);
    /// assert!(UnitQuaternion::try_new(Quaternion::<f64>::zero()).is_err());
    /// ```
    #[inline]
    pub fn try_new(q: Quaternion<T>) -> Result<Self> {
        Ok(Self(q.try_normalize()?))
    }

    /// Rotation by `angle` radians about the unit `axis` (right hand rule):
    /// `e^{(θ/2) n} = cos(θ/2) + sin(θ/2) n` (the notes §10, with ERRATA.md's half angle).
    ///
    /// # Preconditions
    /// `axis` has unit length.
    #[inline(always)]
    pub fn from_axis_angle(axis: [T; 3], angle: T) -> Self {
        let (s, c) = (angle * T::c(0.5)).sin_cos();
        Self(Quaternion::new(c, s * axis[0], s * axis[1], s * axis[2]))
    }

    /// The underlying unit quaternion.
    #[inline(always)]
    pub fn quaternion(self) -> Quaternion<T> {
        self.0
    }

    /// The same rotation with `w ≥ 0`. When `w = 0` the first non-zero of
    /// `x, y, z` is made positive, as scipy's `as_quat(canonical=True)` does.
    #[inline(always)]
    pub fn canonical(self) -> Self {
        let q = self.0;
        let flip = if q.w != T::zero() {
            q.w < T::zero()
        } else if q.x != T::zero() {
            q.x < T::zero()
        } else if q.y != T::zero() {
            q.y < T::zero()
        } else {
            q.z < T::zero()
        };
        if flip {
            Self(-q)
        } else {
            self
        }
    }
}

/// # Operations
impl<T: Real> UnitQuaternion<T> {
    /// The inverse rotation: the conjugate, since `|q| = 1`.
    #[inline(always)]
    pub fn inverse(self) -> Self {
        Self(self.0.conj())
    }

    /// `q v q*`, the vector `v` turned by this rotation.
    ///
    /// Computed as `v + w t + u × t` with `t = 2 u × v` (`u` the vector part),
    /// which is 15 multiplications instead of the two Hamilton products.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let q = UnitQuaternion::from_axis_angle([0.0, 1.0, 0.0], 40f64.to_radians());
    /// let v = q.rotate([-2.0, 7.0, 2.0]);
    /// assert!((v[0] + 0.24651367).abs() < 1e-8 && (v[2] - 2.81766411).abs() < 1e-8);
    /// ```
    #[inline(always)]
    pub fn rotate(self, v: [T; 3]) -> [T; 3] {
        let q = self.0;
        let u = [q.x, q.y, q.z];
        let two = T::c(2.0);
        let t = cross(u, v);
        let t = [two * t[0], two * t[1], two * t[2]];
        let ut = cross(u, t);
        [v[0] + q.w * t[0] + ut[0], v[1] + q.w * t[1] + ut[1], v[2] + q.w * t[2] + ut[2]]
    }

    /// `q* v q`, the vector turned by the inverse rotation.
    #[inline(always)]
    pub fn inverse_rotate(self, v: [T; 3]) -> [T; 3] {
        self.inverse().rotate(v)
    }
}

impl<T: Real> Mul for UnitQuaternion<T> {
    type Output = Self;
    /// Composition: `(a * b).rotate(v) == a.rotate(b.rotate(v))`.
    ///
    /// The product is renormalized: each Hamilton product moves the norm by a few ulps,
    /// and in chains such as `r = r * s * r` that error compounds geometrically
    /// (regression: scipy's `test_multiplication_stability`).
    #[inline(always)]
    fn mul(self, rhs: Self) -> Self {
        let q = self.0 * rhs.0;
        // Keep the unit norm from drifting in long chains (`r = r * s * r`, scipy's
        // multiplication-stability test). The product of unit quaternions has
        // |q|² = 1 + δ with δ of a few ulps, and one Newton step for 1/√(|q|²),
        // (3 − |q|²)/2, brings it to 1 − O(δ²): exact to rounding, with no square
        // root, division or branch, so the batch loop still vectorizes.
        Self(q * ((T::c(3.0) - q.norm2()) * T::c(0.5)))
    }
}

/// `a × b`.
#[inline(always)]
pub fn cross<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// `a · b`.
#[inline(always)]
pub fn dot3<T: Real>(a: [T; 3], b: [T; 3]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
