//! Powers, interpolation and distance on the rotation group.

use super::formulas::{compose_compensated, read_stored};
use super::UnitQuaternion;
use crate::lanes::{atan2, half_angle_sincos, Lane, PI2};
use crate::scalar::{norm3, sinc};
use crate::{Quaternion, Real};
#[cfg(not(feature = "std"))]
#[allow(unused_imports)]
use num_traits::Float as _;

/// `q^t` along the arc that `q` gives (`w ≥ 0` is the shorter one), by series: half the
/// angle is `h = atan2(|v|, w)`, and `(v/|v|, w)` raised to `t` is
/// `[sin(t h) v/|v|, cos(t h)]`, the sine and cosine by [`half_angle_sincos`] of the
/// angle `2 t h`. The mask flags lanes where `|2 t h| > π` (only `t` outside [−1, 1]
/// reaches it) or `t` is not finite: there [`pow_arc_f64`] takes libm's path.
///
/// (Handing the series the rotation vector `k v` with `k = 2t·h/|v|` measured 1.9 eps in
/// slerp, where this gives 1.4: the series then took the angle from |k v|, rounded
/// through k and each component.)
#[inline(always)]
pub(crate) fn pow_series<L: Lane>(q: Quaternion<L>, t: L) -> (Quaternion<L>, L::Mask) {
    let n = (q.x * q.x + q.y * q.y + q.z * q.z).sqrt();
    let half = atan2(n, q.w);
    let a = (t + t) * half;
    let a2 = a * a;
    let (s_hi, s_lo, c) = half_angle_sincos(a2, a.mul_add(a, -a2));
    let sin = a.mul_add(s_hi, a * s_lo); // sin(t h)
    let zero = n.splat(0.0);
    let k = L::select(n.eq(zero), zero, sin / n);
    let outside = !a2.le(a.splat(PI2)) | !t.is_finite();
    (Quaternion { w: c, x: k * q.x, y: k * q.y, z: k * q.z }, outside)
}

/// `q^t` in f64 for any finite `t`: [`pow_series`] where it applies, else libm's
/// `atan2`, `sin` and `cos` (`sin(tθ/2)/sin(θ/2) = t·sinc(tθ/2)/sinc(θ/2)`: finite and
/// exact as θ → 0).
#[inline(always)]
pub(crate) fn pow_arc_f64(q: Quaternion<f64>, t: f64) -> Quaternion<f64> {
    let (p, outside) = pow_series(q, t);
    if !outside {
        return p;
    }
    let n = norm3(q.x, q.y, q.z);
    let half = n.atan2(q.w); // θ/2
    let half_t = half * t;
    let s = if n == 0.0 { t } else { t * sinc(half_t) / sinc(half) };
    Quaternion::new(half_t.cos(), s * q.x, s * q.y, s * q.z)
}

/// Slerp from `p` to `q` at `t` (rotations as read, see `formulas::read_stored`):
/// `p (p⁻¹ q)^t` along the shorter arc, both products compensated, the power by
/// [`pow_series`]; its mask, where [`slerp_f64`] takes libm's power.
///
/// The shorter arc is the one where `w` of `p⁻¹ q`, i.e. `p · q`, is positive. That dot
/// product is summed in f64: for float32 rotations nearly π apart it is smaller than
/// its own float32 rounding error, and a float32 sign would send the path the long way
/// round (found by `benchmarks/accuracy.py`). When it is exactly 0 both arcs are
/// equally short; the one through `p⁻¹ q` as computed is taken.
#[inline(always)]
pub(crate) fn slerp_series<L: Lane>(p: Quaternion<L>, q: Quaternion<L>, t: L) -> (Quaternion<L>, L::Mask) {
    let dot = p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z;
    let rel = compose_compensated(p.conj_lanes(), q).neg_if(dot.lt(dot.splat(0.0)));
    let (e, outside) = pow_series(rel, t);
    (compose_compensated(p, e), outside)
}

/// [`slerp_series`] in f64 for any finite `t`, libm's power where the series' mask is set.
#[inline(always)]
pub(crate) fn slerp_f64(p: Quaternion<f64>, q: Quaternion<f64>, t: f64) -> Quaternion<f64> {
    let (r, outside) = slerp_series(p, q, t);
    if !outside {
        return r;
    }
    let dot = p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z;
    let rel = compose_compensated(p.conj_lanes(), q).neg_if(dot < 0.0);
    compose_compensated(p, pow_arc_f64(rel, t))
}

/// Nlerp in f64: `(p (1 − t) + ±q t) / |·|` along the shorter arc; `p` itself where the
/// sum vanishes (antipodal quaternions, the same rotation).
#[inline(always)]
pub(crate) fn nlerp_f64(p: Quaternion<f64>, q: Quaternion<f64>, t: f64) -> Quaternion<f64> {
    let q = if p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z < 0.0 { -q } else { q };
    let r = p * (1.0 - t) + q * t;
    let n = r.norm();
    if n == 0.0 {
        return p;
    }
    r / n
}

/// # Interpolation and distance
///
/// Computed in f64 and rounded once to `T`.
impl<T: Real> UnitQuaternion<T> {
    /// The rotation angle in [0, π]: `2·atan2(|v|, |w|)`, accurate at tiny angles
    /// and near π, where `2·acos(|w|)` is not.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let q = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], 3.0).unwrap();
    /// assert!((q.magnitude() - 3.0_f64).abs() < 1e-15);
    /// ```
    #[inline(always)]
    pub fn magnitude(self) -> T {
        let q = read_stored::<T, f64>(self.0.wide());
        T::narrow(2.0 * norm3(q.x, q.y, q.z).atan2(q.w.abs()))
    }

    /// The geodesic angle between two rotations, in [0, π]: the magnitude of `self⁻¹ other`.
    #[inline(always)]
    pub fn angle_to(self, other: Self) -> T {
        let (p, q) = (read_stored::<T, f64>(self.0.wide()), read_stored::<T, f64>(other.0.wide()));
        let r = crate::lanes::fused(
            #[inline(always)]
            || compose_compensated(p.conj_lanes(), q),
        );
        T::narrow(2.0 * norm3(r.x, r.y, r.z).atan2(r.w.abs()))
    }

    /// `q^t`: the rotation about the same axis by `t` times the angle, with the angle
    /// taken in [0, π] (so `q` and `−q` give the same result, as scipy's `**`). A
    /// non-finite `t` gives a non-finite quaternion.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let q = UnitQuaternion::from_axis_angle([1.0, 0.0, 0.0], 0.5).unwrap();
    /// assert!(q.powf(3.0).angle_to(q * q * q) < 1e-15);
    /// ```
    #[inline(always)]
    pub fn powf(self, t: T) -> Self {
        let q = read_stored::<T, f64>(self.canonical().0.wide());
        Self::new_unchecked(Quaternion::narrowed(crate::lanes::fused(
            #[inline(always)]
            || pow_arc_f64(q, t.widen()),
        )))
    }

    /// Spherical linear interpolation along the shorter arc: `t = 0` gives `self`,
    /// `t = 1` gives `other` (up to sign), and the angle grows linearly in `t`.
    ///
    /// Written as `self · (self⁻¹ other)^t`, whose power needs no division by `sin θ`,
    /// so no nlerp fallback near parallel inputs; see `slerp_series` for the arc.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let (a, b) = (UnitQuaternion::identity(), UnitQuaternion::from_axis_angle([0.0, 1.0, 0.0], 1.0).unwrap());
    /// assert!((a.slerp(b, 0.25).magnitude() - 0.25_f64).abs() < 1e-15);
    /// ```
    #[inline(always)]
    pub fn slerp(self, other: Self, t: T) -> Self {
        let (p, q) = (read_stored::<T, f64>(self.0.wide()), read_stored::<T, f64>(other.0.wide()));
        Self::new_unchecked(Quaternion::narrowed(crate::lanes::fused(
            #[inline(always)]
            || slerp_f64(p, q, t.widen()),
        )))
    }

    /// Normalized linear interpolation along the shorter arc. Cheaper than slerp,
    /// with the same end points, but the angle does not grow linearly in `t`.
    /// Antipodal quaternions (`p = −q`, the same rotation) give that rotation.
    #[inline(always)]
    pub fn nlerp(self, other: Self, t: T) -> Self {
        let (p, q) = (read_stored::<T, f64>(self.0.wide()), read_stored::<T, f64>(other.0.wide()));
        Self::new_unchecked(Quaternion::narrowed(nlerp_f64(p, q, t.widen())))
    }
}
