//! 2D rotations as unit complex numbers (the notes §2–6).
//!
//! A rotation by θ is `e^{iθ} = cos θ + i sin θ`; turning a point `a + bi` is the
//! complex product `e^{iθ}(a + bi)`, the same numbers as the matrix
//! `[[cos θ, −sin θ], [sin θ, cos θ]] · [a, b]`.

pub mod stats;
use crate::{Error, Real, Result};
use num_complex::Complex;

/// The 2×2 real matrix of multiplication by `z = a + bi`: `[[a, −b], [b, a]]` (the notes §5).
///
/// ```
/// use num_complex::Complex;
/// assert_eq!(rotkit::so2::complex_matrix(Complex::new(0.0, 1.0)), [[0.0, -1.0], [1.0, 0.0]]);
/// ```
#[inline(always)]
pub fn complex_matrix<T: Real>(z: Complex<T>) -> [[T; 2]; 2] {
    [[z.re, -z.im], [z.im, z.re]]
}

/// A rotation of the plane, stored as a unit complex number `cos θ + i sin θ`.
///
/// Invariant: `|z| = 1` within a few ulps. Constructors normalize;
/// [`new_unchecked`](Self::new_unchecked) trusts the caller.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct UnitComplex<T>(Complex<T>);

/// # Construction
impl<T: Real> UnitComplex<T> {
    /// The identity, `1 + 0i`.
    pub fn identity() -> Self {
        Self(Complex::new(T::one(), T::zero()))
    }

    /// `e^{iθ}`, θ in radians, counter-clockwise.
    ///
    /// ```
    /// use rotkit::UnitComplex;
    /// use num_complex::Complex;
    /// let p = UnitComplex::from_angle(30f64.to_radians()).rotate(Complex::new(2.0, -2.0));
    /// assert!((p.re - 2.7320508075688772).abs() < 1e-15 && (p.im + 0.7320508075688772).abs() < 1e-15);
    /// ```
    #[inline(always)]
    pub fn from_angle(theta: T) -> Self {
        let (s, c) = theta.sin_cos();
        Self(Complex::new(c, s))
    }

    /// `z/|z|`, or an error for zero or non-finite `z`.
    #[inline]
    pub fn try_from_complex(z: Complex<T>) -> Result<Self> {
        if !(z.re.is_finite() && z.im.is_finite()) {
            return Err(Error::NonFinite { what: "complex number" });
        }
        if z.re == T::zero() && z.im == T::zero() {
            return Err(Error::ZeroNorm { what: "complex number" });
        }
        // Scale by the larger part first: |z| of a subnormal z rounds to a few bits.
        let m = z.re.abs().max(z.im.abs());
        let (re, im) = (z.re / m, z.im / m);
        let n = re.hypot(im);
        Ok(Self(Complex::new(re / n, im / n)))
    }

    /// Trusts that `|z| = 1`.
    #[inline(always)]
    pub fn new_unchecked(z: Complex<T>) -> Self {
        Self(z)
    }

    /// From a 2×2 rotation matrix (row-major).
    ///
    /// A matrix within `tol` of orthogonal (`‖MᵀM − I‖_F ≤ tol`) is projected to the
    /// nearest rotation, whose angle is `atan2(m10 − m01, m00 + m11)`. A reflection or
    /// singular matrix, or one further from orthogonal, is an error.
    pub fn try_from_matrix(m: [[T; 2]; 2], tol: T) -> Result<Self> {
        let [[a, b], [c, d]] = m;
        if !(a.is_finite() && b.is_finite() && c.is_finite() && d.is_finite()) {
            return Err(Error::NonFinite { what: "matrix" });
        }
        let det = a * d - b * c;
        if !(det > T::zero()) {
            return Err(Error::NotProperRotation { det: det.to_f64().unwrap_or(f64::NAN) });
        }
        // MᵀM − I
        let e00 = a * a + c * c - T::one();
        let e01 = a * b + c * d;
        let e11 = b * b + d * d - T::one();
        let residual = (e00 * e00 + T::c(2.0) * e01 * e01 + e11 * e11).sqrt();
        if residual > tol {
            return Err(Error::NotOrthogonal {
                residual: residual.to_f64().unwrap_or(f64::NAN),
                tol: tol.to_f64().unwrap_or(f64::NAN),
            });
        }
        // The polar factor of a 2×2 matrix with det > 0 is the rotation by this angle.
        Self::try_from_complex(Complex::new(a + d, c - b))
    }
}

/// # Conversion
impl<T: Real> UnitComplex<T> {
    /// The angle in (−π, π].
    #[inline(always)]
    pub fn angle(self) -> T {
        self.0.im.atan2(self.0.re)
    }

    /// `cos θ + i sin θ`.
    #[inline(always)]
    pub fn complex(self) -> Complex<T> {
        self.0
    }

    /// `[[cos θ, −sin θ], [sin θ, cos θ]]`.
    #[inline(always)]
    pub fn matrix(self) -> [[T; 2]; 2] {
        complex_matrix(self.0)
    }
}

/// # Operations
impl<T: Real> UnitComplex<T> {
    /// Turns the point `p` (as a complex number) counter-clockwise by this rotation.
    #[inline(always)]
    pub fn rotate(self, p: Complex<T>) -> Complex<T> {
        self.0 * p
    }

    /// Turns the point `[x, y]`.
    #[inline(always)]
    pub fn rotate_xy(self, p: [T; 2]) -> [T; 2] {
        let r = self.rotate(Complex::new(p[0], p[1]));
        [r.re, r.im]
    }

    /// `self` after `other`: the angles add.
    #[inline(always)]
    pub fn compose(self, other: Self) -> Self {
        Self(self.0 * other.0)
    }

    /// The inverse rotation, the conjugate.
    #[inline(always)]
    pub fn inverse(self) -> Self {
        Self(self.0.conj())
    }

    /// Rotation by `t·θ`, with θ in (−π, π].
    #[inline(always)]
    pub fn powf(self, t: T) -> Self {
        Self::from_angle(self.angle() * t)
    }

    /// The unsigned angle between the rotations, in [0, π].
    #[inline(always)]
    pub fn angle_to(self, other: Self) -> T {
        self.inverse().compose(other).angle().abs()
    }

    /// Interpolates along the shorter arc: `t = 0` gives `self`, `t = 1` gives `other`.
    /// At exactly opposite rotations the turn is counter-clockwise.
    #[inline(always)]
    pub fn slerp(self, other: Self, t: T) -> Self {
        let delta = self.inverse().compose(other).angle();
        self.compose(Self::from_angle(delta * t))
    }
}
