//! Rotation vectors (axis × angle) and modified Rodrigues parameters.

use super::UnitQuaternion;
use crate::scalar::{norm3, sinc};
use crate::{Quaternion, Real};

/// # Rotation vectors and MRPs
impl<T: Real> UnitQuaternion<T> {
    /// From a rotation vector `θ n` (θ = its norm, in radians):
    /// `cos(θ/2) + sin(θ/2) n`, with `sin(θ/2)/θ` from a Taylor series near 0.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let q = UnitQuaternion::from_rotvec([0.0, 0.0, std::f64::consts::PI]).quaternion();
    /// assert!(q.w.abs() < 1e-16 && (q.z - 1.0).abs() < 1e-16);
    /// ```
    #[inline(always)]
    pub fn from_rotvec(v: [T; 3]) -> Self {
        let theta = norm3(v[0], v[1], v[2]);
        // Past ~1/MIN_POSITIVE, sin(θ/2)/θ is subnormal and the products lose their
        // digits (cargo fuzz found 4-ulp norms there); |v| may also overflow although v
        // is finite. Both take the axis-first form.
        if !theta.is_finite() || theta >= T::c(0.25) / T::min_positive_value() {
            // Take the half angle and the axis from v
            // scaled by its largest component (the angle is then only known mod 2π to
            // ~1e292 rad, but the result is still a rotation, not NaN).
            let m = v[0].abs().max(v[1].abs()).max(v[2].abs());
            let u = [v[0] / m, v[1] / m, v[2] / m];
            let nu = norm3(u[0], u[1], u[2]);
            let (s, c) = (m * T::c(0.5) * nu).sin_cos();
            // Normalized at the end: the separate sin/cos of a huge argument and the axis
            // division leave the norm up to ~4 ulps off (cargo-fuzz `rotvec`, regression
            // test `from_rotvec_of_an_overflowing_vector_is_unit`).
            return Self::new_unchecked(Quaternion::new(c, s * u[0] / nu, s * u[1] / nu, s * u[2] / nu).normalize());
        }
        let half = theta * T::c(0.5);
        let s = T::c(0.5) * sinc(half);
        Self::new_unchecked(Quaternion::new(half.cos(), s * v[0], s * v[1], s * v[2]))
    }

    /// The rotation vector `θ n` with θ in [0, π].
    ///
    /// θ = 2·atan2(|v|, |w|), and the scale `θ/|v|` stays accurate as |v| → 0, where
    /// the `acos` form loses half its digits. At exactly π the axis sign follows the
    /// quaternion's vector part.
    #[inline(always)]
    pub fn to_rotvec(self) -> [T; 3] {
        let q = self.canonical().quaternion();
        let n = norm3(q.x, q.y, q.z);
        let scale = if n == T::zero() { T::c(2.0) / q.w } else { T::c(2.0) * n.atan2(q.w) / n };
        [scale * q.x, scale * q.y, scale * q.z]
    }

    /// From modified Rodrigues parameters `p = n tan(θ/4)`:
    /// `q = ((1 − |p|²) + 2p) / (1 + |p|²)`.
    #[inline(always)]
    pub fn from_mrp(p: [T; 3]) -> Self {
        let s = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
        let two = T::c(2.0);
        if !s.is_finite() {
            // |p|² overflows: the same formula divided through by |p|², with r = 1/|p|.
            let n = norm3(p[0], p[1], p[2]);
            let r = T::one() / n;
            let d = T::one() + r * r;
            let k = two * r / d;
            return Self::new_unchecked(Quaternion::new(-(T::one() - r * r) / d, k * (p[0] / n), k * (p[1] / n), k * (p[2] / n)));
        }
        let d = T::one() + s;
        Self::new_unchecked(Quaternion::new((T::one() - s) / d, two * p[0] / d, two * p[1] / d, two * p[2] / d))
    }

    /// The modified Rodrigues parameters `v/(1 + w)` with `w ≥ 0`, so `|p| ≤ 1`
    /// (the shadow set is never returned, as in scipy).
    #[inline(always)]
    pub fn to_mrp(self) -> [T; 3] {
        let q = self.0;
        let sign = if q.w < T::zero() { -T::one() } else { T::one() };
        let d = T::one() + sign * q.w;
        [sign * q.x / d, sign * q.y / d, sign * q.z / d]
    }
}
