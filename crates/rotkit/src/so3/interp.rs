//! Powers, interpolation and distance on the rotation group.

use super::UnitQuaternion;
use crate::scalar::{norm3, sinc};
use crate::{Quaternion, Real};

/// # Interpolation and distance
impl<T: Real> UnitQuaternion<T> {
    /// The rotation angle in [0, π]: `2·atan2(|v|, |w|)`, accurate at tiny angles
    /// and near π, where `2·acos(|w|)` is not.
    #[inline(always)]
    pub fn magnitude(self) -> T {
        let q = self.0;
        T::c(2.0) * norm3(q.x, q.y, q.z).atan2(q.w.abs())
    }

    /// The geodesic angle between two rotations, in [0, π]: the magnitude of `self⁻¹ other`.
    #[inline(always)]
    pub fn angle_to(self, other: Self) -> T {
        (self.inverse() * other).magnitude()
    }

    /// `q^t`: the rotation about the same axis by `t` times the angle, with the angle
    /// taken in [0, π] (so `q` and `−q` give the same result, as scipy's `**`).
    #[inline(always)]
    pub fn powf(self, t: T) -> Self {
        self.canonical().pow_arc(t)
    }

    /// `q^t` along the arc `q` gives, without choosing the sign: `w < 0` means the
    /// long way round.
    #[inline(always)]
    fn pow_arc(self, t: T) -> Self {
        let q = self.0;
        let n = norm3(q.x, q.y, q.z);
        let half = n.atan2(q.w); // θ/2
        let half_t = half * t;
        // sin(tθ/2)/sin(θ/2) = t·sinc(tθ/2)/sinc(θ/2): finite and exact as θ → 0.
        // sinc(half) = sin(half)/half and n = sin(half), so s·v is sin(tθ/2)·axis.
        let s = if n == T::zero() { t } else { t * sinc(half_t) / sinc(half) };
        Self::new_unchecked(Quaternion::new(half_t.cos(), s * q.x, s * q.y, s * q.z))
    }

    /// Spherical linear interpolation along the shorter arc: `t = 0` gives `self`,
    /// `t = 1` gives `other` (up to sign), and the angle grows linearly in `t`.
    ///
    /// Written as `self · (self⁻¹ other)^t`, whose power uses `sinc` ratios, so there is
    /// no division by `sin θ` and no nlerp fallback is needed near parallel inputs.
    /// The shorter arc is the one where `w` of `self⁻¹ other`, i.e. `self · other`,
    /// is positive. That dot product is summed in f64: for f32 rotations nearly π
    /// apart it is smaller than its own f32 rounding error, and an f32 sign would
    /// send the path the long way round (found by `benchmarks/accuracy.py`).
    /// When the dot is exactly 0 both arcs are equally short; the one through
    /// `self⁻¹ other` as computed is taken.
    #[inline(always)]
    pub fn slerp(self, other: Self, t: T) -> Self {
        let (p, q) = (self.0, other.0);
        let f = |x: T| x.to_f64().unwrap_or(0.0);
        let dot = f(p.w) * f(q.w) + f(p.x) * f(q.x) + f(p.y) * f(q.y) + f(p.z) * f(q.z);
        let rel = (self.inverse() * other).quaternion();
        let rel = if dot < 0.0 { -rel } else { rel };
        self * Self::new_unchecked(rel).pow_arc(t)
    }

    /// Normalized linear interpolation along the shorter arc. Cheaper than slerp,
    /// with the same end points, but the angle does not grow linearly in `t`.
    /// Antipodal quaternions (`p = −q`, the same rotation) give that rotation.
    #[inline(always)]
    pub fn nlerp(self, other: Self, t: T) -> Self {
        let (p, mut q) = (self.0, other.0);
        if p.dot(q) < T::zero() {
            q = -q;
        }
        let r = p * (T::one() - t) + q * t;
        let n = r.norm();
        if n == T::zero() {
            return self;
        }
        Self::new_unchecked(r / n)
    }
}
