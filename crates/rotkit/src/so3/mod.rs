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

    /// A quaternion already unit to a few ulps (`|q|² = 1 + δ`), made unit to `O(δ²)` by
    /// one Newton step for `1/√(|q|²)`: `q (3 − |q|²)/2`, with no square root or division,
    /// so loops over it still vectorize. For the drift of products, and for float32
    /// data read in f64.
    #[inline(always)]
    pub fn from_near_unit(q: Quaternion<T>) -> Self {
        Self(q * ((T::c(3.0) - q.norm2()) * T::c(0.5)))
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
    /// Two forms, each where it is the more accurate (measured over 2·10⁵ vectors against
    /// an 80-bit reference, benchmarks/accuracy_large.py):
    /// - below a quarter turn (`w² ≥ ½`), `v + w t + u × t` with `t = 2 u × v`: the
    ///   correction to `v` is small and `v` itself is not rounded (small angles: 0.92 eps,
    ///   where the matrix gives 1.79);
    /// - above it, `M v` with `M` from [`to_matrix`](Self::to_matrix), whose diagonal is
    ///   written as differences of squares: the cross form adds terms of size |v| and 2|v|
    ///   that cancel near π (5.4 and 6.1 eps on random and near-π rotations, where the
    ///   matrix gives 3.0 and 3.3).
    ///
    /// Both are computed and one is selected, so the batch loop has no data-dependent branch
    /// (the cross form only if it is finite: its `t` overflows for |v| past half the range).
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
        let by_matrix = mat_vec(&self.to_matrix(), v);
        let u = [q.x, q.y, q.z];
        let c = cross(u, v);
        let t = [c[0] + c[0], c[1] + c[1], c[2] + c[2]];
        let ut = cross(u, t);
        let by_cross = [v[0] + (q.w * t[0] + ut[0]), v[1] + (q.w * t[1] + ut[1]), v[2] + (q.w * t[2] + ut[2])];
        // `t` reaches 2|v|: for |v| past half the float range it overflows where M v does not.
        let small = q.w * q.w >= T::c(0.5) && (by_cross[0].is_finite() && by_cross[1].is_finite() && by_cross[2].is_finite());
        [
            if small { by_cross[0] } else { by_matrix[0] },
            if small { by_cross[1] } else { by_matrix[1] },
            if small { by_cross[2] } else { by_matrix[2] },
        ]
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
        // The product of unit quaternions has |q|² = 1 + δ with δ of a few ulps; one
        // Newton step (`from_near_unit`) brings it to 1 − O(δ²). Applied always:
        // it also removes the common-mode part of the product's rounding, which measured
        // 1.18 eps max against 2.2 eps when the step was taken only past 8 ulps of drift
        // (4·10⁵ random pairs against an 80-bit reference; scipy, which divides by the
        // norm, 1.21).
        Self::from_near_unit(self.0 * rhs.0)
    }
}

/// `M v` for a row-major 3×3 `M`.
///
/// Each row is summed as `(m₀v₀ + m₂v₂) + m₁v₁`, the order numpy's `einsum` uses (and so
/// scipy's `apply`): no order is more accurate in general, and with this one rotkit and
/// scipy give the same bits for the same matrix, so their accuracy reports differ only
/// where the formulas do.
#[inline(always)]
pub fn mat_vec<T: Real>(m: &[[T; 3]; 3], v: [T; 3]) -> [T; 3] {
    [
        m[0][0] * v[0] + m[0][2] * v[2] + m[0][1] * v[1],
        m[1][0] * v[0] + m[1][2] * v[2] + m[1][1] * v[1],
        m[2][0] * v[0] + m[2][2] * v[2] + m[2][1] * v[1],
    ]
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
