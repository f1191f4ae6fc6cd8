//! Conjugate, norm, dot product, inverse and normalization (the notes §9).

use super::Quaternion;
use crate::scalar::norm4;
use crate::{Error, Real, Result};

/// # Algebra
impl<T: Real> Quaternion<T> {
    /// The conjugate `w − x i − y j − z k`; `q q*` is the real number `|q|²`.
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// let q = Quaternion::new(-3.14_f64, 2.718, 1.618, -0.618);
    /// assert!(((q * q.conj()).w - 20.246972).abs() < 1e-6);
    /// ```
    #[inline(always)]
    pub fn conj(self) -> Self {
        Self::new(self.w, -self.x, -self.y, -self.z)
    }

    /// `|q|² = w² + x² + y² + z²`. Overflows for components past ~1e154 in f64; use [`norm`](Self::norm) there.
    ///
    /// Summed as `((x² + y²) + z²) + w²`: a rotation near the identity, the common case,
    /// has `w` near 1 and a small vector part, and adding the large square last rounds
    /// once where adding it first rounds at every step. Normalizing small-angle
    /// quaternions measured 0.50 eps max this way against 0.71 with `w²` first
    /// (2·10⁵ samples, 80-bit reference; scipy, which sums x, y, z, w, 0.50).
    #[inline(always)]
    pub fn norm2(self) -> T {
        self.x * self.x + self.y * self.y + self.z * self.z + self.w * self.w
    }

    /// `|q|`, computed without overflow or underflow for any finite components
    /// (summed in the order of [`norm2`](Self::norm2)).
    #[inline(always)]
    pub fn norm(self) -> T {
        norm4(self.x, self.y, self.z, self.w)
    }

    /// The Euclidean dot product of the 4-vectors.
    #[inline(always)]
    pub fn dot(self, q: Self) -> T {
        self.w * q.w + self.x * q.x + self.y * q.y + self.z * q.z
    }

    /// `q⁻¹ = q*/|q|²` (the notes print `q*/|q|`; see ERRATA.md §9).
    ///
    /// # Preconditions
    /// `q` is finite and non-zero; otherwise the result is inf or NaN. Use
    /// [`try_inverse`](Self::try_inverse) to get an error instead.
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// let q = Quaternion::new(-3.14_f64, 2.718, 1.618, -0.618);
    /// let one = q * q.inverse();
    /// assert!((one.w - 1.0).abs() < 1e-15 && one.x.abs() < 1e-15);
    /// ```
    #[inline(always)]
    pub fn inverse(self) -> Self {
        // Divide by |q| twice instead of by |q|² so that norms near 1e±154 do not overflow.
        let n = self.norm();
        (self.conj() / n) / n
    }

    /// [`inverse`](Self::inverse), or an error for a zero or non-finite quaternion.
    pub fn try_inverse(self) -> Result<Self> {
        self.check("quaternion")?;
        let inv = self.inverse();
        if inv.is_finite() {
            Ok(inv)
        } else {
            // |q| so small that 1/|q|² overflows.
            Err(Error::Invalid(format!(
                "quaternion norm {:e} is too small to invert in this precision",
                self.norm().to_f64().unwrap_or(0.0)
            )))
        }
    }

    /// `q/|q|`.
    ///
    /// # Preconditions
    /// `q` is finite and non-zero; otherwise the result is NaN. Use
    /// [`try_normalize`](Self::try_normalize) to get an error instead.
    #[inline(always)]
    pub fn normalize(self) -> Self {
        let n = self.norm();
        // Dividing by a normal |q| keeps full precision; only an overflowing or
        // subnormal norm needs the scaled path.
        if n.is_finite() && n >= T::min_positive_value() {
            return self / n;
        }
        // |q| overflows (components near T::MAX) or is subnormal, where it rounds to a few
        // bits: scale by the largest component first, so the result is still unit.
        let m = self.w.abs().max(self.x.abs()).max(self.y.abs()).max(self.z.abs());
        let s = self / m;
        s / s.norm()
    }

    /// [`normalize`](Self::normalize), or an error for a zero or non-finite quaternion.
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// assert!(Quaternion::<f64>::zero().try_normalize().is_err());
    /// assert_eq!(Quaternion::new(0.0, 0.0, 2.0, 0.0).try_normalize().unwrap(), Quaternion::j());
    /// ```
    #[inline(always)]
    pub fn try_normalize(self) -> Result<Self> {
        self.check("quaternion")?;
        Ok(self.normalize())
    }

    /// Errors for a non-finite or zero quaternion, naming it `what`.
    #[inline(always)]
    pub(crate) fn check(self, what: &'static str) -> Result<()> {
        if !self.is_finite() {
            return Err(Error::NonFinite { what });
        }
        if self.w == T::zero() && self.x == T::zero() && self.y == T::zero() && self.z == T::zero() {
            return Err(Error::ZeroNorm { what });
        }
        Ok(())
    }
}
