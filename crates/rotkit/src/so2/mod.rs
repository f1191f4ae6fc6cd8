//! 2D rotations as unit complex numbers (the notes §2–6).
//!
//! A rotation by θ is `e^{iθ} = cos θ + i sin θ`; turning a point `a + bi` is the
//! complex product `e^{iθ}(a + bi)`, the same numbers as the matrix
//! `[[cos θ, −sin θ], [sin θ, cos θ]] · [a, b]`.
//!
//! | expression | meaning                                      |
//! |------------|----------------------------------------------|
//! | `a * b`    | composition (the angles add)                 |
//! | `a *= b`   | `a = a * b`                                  |
//! | `r * p`    | the point `p: [T; 2]` turned counter-clockwise |
//!
//! Every method computes in f64 and rounds once to `T`, as the batch kernels do. The
//! complex product is written once, over lanes, in `formulas.rs`, which the rigid
//! motions of the plane (`se2`) share.

pub(crate) mod formulas;
pub mod stats;
use crate::{Error, Real, Result};
use core::ops::{Mul, MulAssign};
use num_complex::Complex;
#[cfg(not(feature = "std"))]
#[allow(unused_imports)]
use num_traits::Float as _;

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
/// # Invariant
/// `|z| = 1` within a few ulps. Constructors normalize or return an error;
/// [`new_unchecked`](Self::new_unchecked) trusts the caller.
///
/// # Example
/// ```
/// use rotkit::UnitComplex;
/// // The notes §3: (2 − 2i) turned 30° (errata: 2.7320508 − 0.7320508i).
/// let r = UnitComplex::from_angle(30f64.to_radians());
/// let [x, y] = r * [2.0, -2.0];
/// assert!((x - 2.7320508075688772).abs() < 1e-15 && (y + 0.7320508075688772).abs() < 1e-15);
/// assert!(((r * r).angle() - 60f64.to_radians()).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct UnitComplex<T>(Complex<T>);

#[inline(always)]
fn wide<T: Real>(z: Complex<T>) -> Complex<f64> {
    Complex::new(z.re.widen(), z.im.widen())
}

/// `z` widened, as the `[re, im]` pair of the lane formulas (`formulas.rs`).
#[inline(always)]
fn pair<T: Real>(z: Complex<T>) -> [f64; 2] {
    [z.re.widen(), z.im.widen()]
}

#[inline(always)]
fn narrow<T: Real>(z: Complex<f64>) -> Complex<T> {
    Complex::new(T::narrow(z.re), T::narrow(z.im))
}

/// # Construction
impl<T: Real> UnitComplex<T> {
    /// The identity, `1 + 0i`.
    pub fn identity() -> Self {
        Self(Complex::new(T::one(), T::zero()))
    }

    /// `e^{iθ}`, θ in radians, counter-clockwise. A non-finite θ gives a non-finite
    /// number; [`try_from_angle`](Self::try_from_angle) checks.
    #[inline(always)]
    pub fn from_angle(theta: T) -> Self {
        let (s, c) = theta.widen().sin_cos();
        Self(narrow(Complex::new(c, s)))
    }

    /// [`from_angle`](Self::from_angle), or [`Error::NonFinite`] for a NaN or infinite θ.
    pub fn try_from_angle(theta: T) -> Result<Self> {
        if !theta.is_finite() {
            return Err(Error::NonFinite { what: "angle" });
        }
        Ok(Self::from_angle(theta))
    }

    /// `z/|z|`, or an error for zero or non-finite `z`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::ZeroNorm`].
    #[inline]
    pub fn try_from_complex(z: Complex<T>) -> Result<Self> {
        if !(z.re.is_finite() && z.im.is_finite()) {
            return Err(Error::NonFinite { what: "complex number" });
        }
        if z.re == T::zero() && z.im == T::zero() {
            return Err(Error::ZeroNorm { what: "complex number" });
        }
        // Scale by the larger part first: |z| of a subnormal z rounds to a few bits.
        let z = wide(z);
        let m = z.re.abs().max(z.im.abs());
        let (re, im) = (z.re / m, z.im / m);
        let n = re.hypot(im);
        Ok(Self(narrow(Complex::new(re / n, im / n))))
    }

    /// Trusts that `|z| = 1`.
    ///
    /// # Preconditions
    /// `z` is finite with unit modulus to a few ulps.
    #[inline(always)]
    pub fn new_unchecked(z: Complex<T>) -> Self {
        Self(z)
    }

    /// From a 2×2 rotation matrix (row-major).
    ///
    /// A matrix within `tol` of orthogonal (`‖MᵀM − I‖_F ≤ tol`) is projected to the
    /// nearest rotation, whose angle is `atan2(m10 − m01, m00 + m11)`.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::NotARotation`] (`det ≤ 0`), or
    /// [`Error::NotOrthogonal`] for a matrix further than `tol` from orthogonal.
    pub fn try_from_matrix(m: [[T; 2]; 2], tol: T) -> Result<Self> {
        if !m.iter().flatten().all(|v| v.is_finite()) {
            return Err(Error::NonFinite { what: "matrix" });
        }
        let [[a, b], [c, d]] = m.map(|r| r.map(T::widen));
        let det = a * d - b * c;
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // `!(x > y)` is also true for NaN
        if !(det > 0.0) {
            return Err(Error::NotARotation { det });
        }
        // MᵀM − I
        let e00 = a * a + c * c - 1.0;
        let e01 = a * b + c * d;
        let e11 = b * b + d * d - 1.0;
        let residual = (e00 * e00 + 2.0 * e01 * e01 + e11 * e11).sqrt();
        if residual > tol.widen() {
            return Err(Error::NotOrthogonal { residual, tol: tol.widen() });
        }
        // The polar factor of a 2×2 matrix with det > 0 is the rotation by this angle.
        UnitComplex::<f64>::try_from_complex(Complex::new(a + d, c - b)).map(|z| Self(narrow(z.0)))
    }
}

/// # Conversion
impl<T: Real> UnitComplex<T> {
    /// The angle in [−π, π], `atan2(im, re)`: a half turn is π, or −π when stored as
    /// `−1 − 0i` (a negative zero imaginary part, as C's `atan2` treats it).
    #[inline(always)]
    pub fn angle(self) -> T {
        let z = wide(self.0);
        T::narrow(z.im.atan2(z.re))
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
        let [re, im] = formulas::mul(pair(self.0), pair(p));
        narrow(Complex::new(re, im))
    }

    /// Turns the point `[x, y]` (also `r * p`).
    #[inline(always)]
    pub fn rotate_xy(self, p: [T; 2]) -> [T; 2] {
        let r = self.rotate(Complex::new(p[0], p[1]));
        [r.re, r.im]
    }

    /// `self` after `other`: the angles add (also `self * other`), renormalized to first
    /// order (`so2::formulas::compose`), so chains of products stay unit.
    #[inline(always)]
    pub fn compose(self, other: Self) -> Self {
        let [re, im] = crate::lanes::fused(
            #[inline(always)]
            || formulas::compose(pair(self.0), pair(other.0)),
        );
        Self(narrow(Complex::new(re, im)))
    }

    /// The inverse rotation, the conjugate.
    #[inline(always)]
    pub fn inverse(self) -> Self {
        Self(self.0.conj())
    }

    /// Rotation by `t·θ`, with θ in (−π, π].
    #[inline(always)]
    pub fn powf(self, t: T) -> Self {
        let z = wide(self.0);
        let (s, c) = (z.im.atan2(z.re) * t.widen()).sin_cos();
        Self(narrow(Complex::new(c, s)))
    }

    /// The unsigned angle between the rotations, in [0, π].
    #[inline(always)]
    pub fn angle_to(self, other: Self) -> T {
        let d = wide(self.0).conj() * wide(other.0);
        T::narrow(d.im.atan2(d.re).abs())
    }

    /// Interpolates along the shorter arc: `t = 0` gives `self`, `t = 1` gives `other`.
    /// At exactly opposite rotations the turn is counter-clockwise.
    ///
    /// ```
    /// use rotkit::UnitComplex;
    /// let (a, b) = (UnitComplex::from_angle(0.2_f64), UnitComplex::from_angle(-0.4));
    /// assert!((a.slerp(b, 0.5).angle() + 0.1).abs() < 1e-16);
    /// ```
    #[inline(always)]
    pub fn slerp(self, other: Self, t: T) -> Self {
        let (a, b) = (wide(self.0), wide(other.0));
        let d = a.conj() * b;
        let (s, c) = (d.im.atan2(d.re) * t.widen()).sin_cos();
        Self(narrow(a * Complex::new(c, s)))
    }
}

impl<T: Real> Default for UnitComplex<T> {
    /// The identity.
    fn default() -> Self {
        Self::identity()
    }
}

impl<T: Real> Mul for UnitComplex<T> {
    type Output = Self;
    /// [`compose`](UnitComplex::compose).
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        self.compose(o)
    }
}

impl<T: Real> MulAssign for UnitComplex<T> {
    #[inline(always)]
    fn mul_assign(&mut self, o: Self) {
        *self = self.compose(o);
    }
}

impl<T: Real> Mul<[T; 2]> for UnitComplex<T> {
    type Output = [T; 2];
    /// [`rotate_xy`](UnitComplex::rotate_xy).
    #[inline(always)]
    fn mul(self, p: [T; 2]) -> [T; 2] {
        self.rotate_xy(p)
    }
}

impl<T: Real> core::fmt::Display for UnitComplex<T> {
    /// `re + im i` (`0.5 - 0.8660254037844386i`); a precision applies to both parts.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let (re, im) = (self.0.re, self.0.im);
        let (sign, im) = if im < T::zero() { ('-', -im) } else { ('+', im) };
        match f.precision() {
            Some(p) => write!(f, "{re:.p$} {sign} {im:.p$}i"),
            None => write!(f, "{re} {sign} {im}i"),
        }
    }
}
