//! General quaternion algebra (the notes §7–9): the Hamilton product, conjugate,
//! norm, inverse, exp/log/pow and the 4×4 multiplication matrices.
//!
//! | file          | holds                                         |
//! |---------------|-----------------------------------------------|
//! | `mod.rs`      | the type, construction, storage orders        |
//! | `ops.rs`      | `* + - /` and scalar operators                |
//! | `algebra.rs`  | conj, norm, dot, inverse, normalize           |
//! | `exp.rs`      | exp, log, powf                                |
//! | `matrix.rs`   | left and right 4×4 multiplication matrices    |
//! | `fmt.rs`      | `Display` in algebraic form                   |

mod algebra;
mod exp;
mod fmt;
mod matrix;
mod ops;

#[cfg(feature = "std")] // (for the batch kernels)
pub(crate) use algebra::normalize_lanes;

use crate::lanes::Lane;
use crate::Real;

/// A quaternion `w + x i + y j + z k`, not necessarily of unit norm.
///
/// Stored as `w, x, y, z` (scalar first, as the notes write it).
/// Arrays cross in a named order: [`from_wxyz`](Self::from_wxyz),
/// [`from_xyzw`](Self::from_xyzw), [`to_wxyz`](Self::to_wxyz), [`to_xyzw`](Self::to_xyzw).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Quaternion<T> {
    /// The real (scalar) part.
    pub w: T,
    /// The coefficient of `i`.
    pub x: T,
    /// The coefficient of `j`.
    pub y: T,
    /// The coefficient of `k`.
    pub z: T,
}

/// # Construction and storage orders
impl<T: Copy> Quaternion<T> {
    /// `w + x i + y j + z k`.
    ///
    /// ```
    /// let q = rotkit::Quaternion::new(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!(q.to_string(), "1 + 2i + 3j + 4k");
    /// ```
    #[inline(always)]
    pub const fn new(w: T, x: T, y: T, z: T) -> Self {
        Self { w, x, y, z }
    }

    /// From `[w, x, y, z]` (scalar first).
    #[inline(always)]
    pub fn from_wxyz(a: [T; 4]) -> Self {
        Self::new(a[0], a[1], a[2], a[3])
    }

    /// From `[x, y, z, w]` (scalar last, as scipy, ROS and Eigen's storage).
    #[inline(always)]
    pub fn from_xyzw(a: [T; 4]) -> Self {
        Self::new(a[3], a[0], a[1], a[2])
    }

    /// The scalar-vector form `(w, v)` of the notes §7.2.
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// assert_eq!(Quaternion::from_scalar_vector(1.0, [2.0, 3.0, 4.0]), Quaternion::new(1.0, 2.0, 3.0, 4.0));
    /// ```
    #[inline(always)]
    pub fn from_scalar_vector(w: T, v: [T; 3]) -> Self {
        Self::new(w, v[0], v[1], v[2])
    }

    /// `[w, x, y, z]`.
    #[inline(always)]
    pub fn to_wxyz(self) -> [T; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// `[x, y, z, w]`.
    #[inline(always)]
    pub fn to_xyzw(self) -> [T; 4] {
        [self.x, self.y, self.z, self.w]
    }

    /// The real part `w`.
    #[inline(always)]
    pub fn scalar(self) -> T {
        self.w
    }

    /// The imaginary part `[x, y, z]`.
    #[inline(always)]
    pub fn vector(self) -> [T; 3] {
        [self.x, self.y, self.z]
    }
}

/// # Constants and conversions
impl<T: Real> Quaternion<T> {
    /// A pure quaternion `0 + v`, the form a vector takes in `q v q*`.
    #[inline(always)]
    pub fn pure(v: [T; 3]) -> Self {
        Self::from_scalar_vector(T::zero(), v)
    }

    /// `1`.
    pub fn one() -> Self {
        Self::new(T::one(), T::zero(), T::zero(), T::zero())
    }
    /// `0`.
    pub fn zero() -> Self {
        Self::new(T::zero(), T::zero(), T::zero(), T::zero())
    }
    /// The unit `i`.
    pub fn i() -> Self {
        Self::new(T::zero(), T::one(), T::zero(), T::zero())
    }
    /// The unit `j`.
    pub fn j() -> Self {
        Self::new(T::zero(), T::zero(), T::one(), T::zero())
    }
    /// The unit `k`.
    pub fn k() -> Self {
        Self::new(T::zero(), T::zero(), T::zero(), T::one())
    }

    /// True when every component is finite.
    #[inline(always)]
    pub fn is_finite(self) -> bool {
        self.w.is_finite() && self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// The components as f64 (exact): what the formulas compute with.
    #[inline(always)]
    pub(crate) fn wide(self) -> Quaternion<f64> {
        Quaternion::new(self.w.widen(), self.x.widen(), self.y.widen(), self.z.widen())
    }

    /// `q` rounded to `T`, component by component.
    #[inline(always)]
    pub(crate) fn narrowed(q: Quaternion<f64>) -> Self {
        Self::new(T::narrow(q.w), T::narrow(q.x), T::narrow(q.y), T::narrow(q.z))
    }
}

/// # Lane arithmetic (the formulas' building blocks)
impl<L: Lane> Quaternion<L> {
    /// `|q|² = ((x² + y²) + z²) + w²` (see [`Quaternion::norm2`] for the order).
    #[inline(always)]
    pub(crate) fn norm2_lanes(self) -> L {
        self.x * self.x + self.y * self.y + self.z * self.z + self.w * self.w
    }

    /// `q s` for a real `s`.
    #[inline(always)]
    pub(crate) fn scale(self, s: L) -> Self {
        Quaternion { w: self.w * s, x: self.x * s, y: self.y * s, z: self.z * s }
    }

    /// The conjugate `w − v`.
    #[inline(always)]
    pub(crate) fn conj_lanes(self) -> Self {
        Quaternion { w: self.w, x: -self.x, y: -self.y, z: -self.z }
    }

    /// `−q` where `m` holds.
    #[inline(always)]
    pub(crate) fn neg_if(self, m: L::Mask) -> Self {
        Quaternion { w: self.w.neg_if(m), x: self.x.neg_if(m), y: self.y.neg_if(m), z: self.z.neg_if(m) }
    }
}
