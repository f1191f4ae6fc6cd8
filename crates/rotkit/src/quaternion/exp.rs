//! The exponential map and its inverse (the notes §4 and §10).

use super::Quaternion;
use crate::scalar::{norm3, sinc};
use crate::Real;

/// # Exponential map
///
/// Computed in f64 and rounded once to `T` (see [`Real`]).
impl<T: Real> Quaternion<T> {
    /// `exp(w + v) = e^w (cos|v| + sin|v| v/|v|)`.
    ///
    /// Near `v = 0` the factor `sin|v|/|v|` comes from its Taylor series, so tiny
    /// vectors keep full relative precision instead of dividing 0 by 0.
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// let t = 0.3_f64;
    /// let e = Quaternion::new(0.0, 0.0, 0.0, t).exp();
    /// assert!((e.w - t.cos()).abs() < 1e-16 && (e.z - t.sin()).abs() < 1e-16);
    /// ```
    #[inline]
    pub fn exp(self) -> Self {
        Self::narrowed(self.wide().exp_in())
    }

    #[inline]
    fn exp_in(self) -> Self {
        let n = norm3(self.x, self.y, self.z);
        let ew = self.w.exp();
        let s = ew * sinc(n);
        Self::new(ew * n.cos(), s * self.x, s * self.y, s * self.z)
    }

    /// `log q = ln|q| + atan2(|v|, w) v/|v|`, the principal logarithm.
    ///
    /// The angle comes from `atan2`, accurate for every `w`, where `acos(w/|q|)`
    /// loses half the digits near 0 and π. For a negative real `q` (no vector
    /// part) the axis is undefined; rotkit picks `i`, so `log(−1) = π i`.
    /// `log 0` is `-inf`.
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// let q = Quaternion::new(0.5, -1.0, 2.0, 0.25);
    /// let r = q.log().exp();
    /// assert!((r - q).norm() < 1e-15);
    /// ```
    #[inline]
    pub fn log(self) -> Self {
        Self::narrowed(self.wide().log_in())
    }

    #[inline]
    fn log_in(self) -> Self {
        let n = norm3(self.x, self.y, self.z);
        let qn = self.norm();
        let lw = if qn.is_finite() {
            qn.ln()
        } else {
            // |q| past the float maximum (finite components up to MAX each): the norm of
            // q/2 (exact) is finite, and ln|q| = ln|q/2| + ln 2.
            (self * T::c(0.5)).norm().ln() + T::LN_2()
        };
        if n == T::zero() {
            if self.w < T::zero() {
                return Self::new(lw, T::PI(), T::zero(), T::zero());
            }
            return Self::new(lw, T::zero(), T::zero(), T::zero());
        }
        // atan2(n, w)/n stays accurate as n -> 0 (it tends to 1/w): no cancellation.
        let a = n.atan2(self.w);
        let s = a / n;
        if !s.is_finite() {
            // A subnormal vector part near a half turn (w < 0): a/n overflows (π/2e-311),
            // and inf·0 would give NaN. The unit direction first, then the angle; scaled
            // up by 1/MIN_POSITIVE (a power of two: exact, and every component is below
            // π/MAX here) so that the direction keeps its digits (|v| itself has too few
            // of them down there: √2·5e-324 rounds to 5e-324).
            let up = T::one() / T::min_positive_value();
            let (x, y, z) = (self.x * up, self.y * up, self.z * up);
            let m = norm3(x, y, z);
            return Self::new(lw, a * (x / m), a * (y / m), a * (z / m));
        }
        Self::new(lw, s * self.x, s * self.y, s * self.z)
    }

    /// `q^t = exp(t log q)`, for any real `t`. `0^t` is 0 for `t > 0`.
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// let q = Quaternion::new(1.0, 2.0, 3.0, 4.0);
    /// assert!((q.powf(2.0) - q * q).norm() < 1e-12);
    /// ```
    #[inline]
    pub fn powf(self, t: T) -> Self {
        let (q, t) = (self.wide(), t.widen());
        if q == Quaternion::zero() && t > 0.0 {
            return Self::zero();
        }
        Self::narrowed((q.log_in() * t).exp_in())
    }
}
