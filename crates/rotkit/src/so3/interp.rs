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
        let q = self.canonical().quaternion();
        let n = norm3(q.x, q.y, q.z);
        let half = n.atan2(q.w); // θ/2 in [0, π/2]
        let half_t = half * t;
        // sin(tθ/2)/sin(θ/2) = t·sinc(tθ/2)/sinc(θ/2): finite and exact as θ → 0.
        let s = if n == T::zero() { t } else { t * sinc(half_t) / sinc(half) };
        // sinc(half) = sin(half)/half and n = sin(half), so s·v is sin(tθ/2)·axis.
        Self::new_unchecked(Quaternion::new(half_t.cos(), s * q.x, s * q.y, s * q.z))
    }

    /// Spherical linear interpolation along the shorter arc: `t = 0` gives `self`,
    /// `t = 1` gives `other` (up to sign), and the angle grows linearly in `t`.
    ///
    /// Written as `self · (self⁻¹ other)^t`, whose power uses `sinc` ratios, so there is
    /// no division by `sin θ` and no nlerp fallback is needed near parallel inputs.
    /// When the two rotations are π apart (`dot = 0`) both arcs are equally short;
    /// the arc through `self⁻¹ other` as given, with `w = +0`, is taken.
    #[inline(always)]
    pub fn slerp(self, other: Self, t: T) -> Self {
        self * (self.inverse() * other).powf(t)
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
