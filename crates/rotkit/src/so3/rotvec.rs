//! Rotation vectors (axis × angle) and modified Rodrigues parameters.

use super::UnitQuaternion;
use crate::lanes::{half_angle_sincos, Lane};
use crate::scalar::norm3;
use crate::{Error, Quaternion, Real, Result};
#[cfg(not(feature = "std"))]
#[allow(unused_imports)]
use num_traits::Float as _;

/// The quaternion `cos(θ/2) + sin(θ/2) v/θ` of the rotation vector `v` (θ = |v|) by the
/// series of [`half_angle_sincos`], and a mask of the lanes outside its domain θ ≤ π
/// (or not finite), where the result is meaningless and [`from_rotvec_f64`] takes over.
///
/// Branch-free, no square root, no division and no call.
/// - `|v|²` is taken with each square's rounding error recovered by FMA (the first
///   half of Ogita, Rump & Oishi's Dot2). The two sums' roundings are left: recovering
///   them too (TwoSum) took the error from 0.68 to 0.52 eps at random and from 0.87 to
///   0.65 near π, but cost 8 % of the batch kernel's time, which is compute-bound.
/// - The vector part is `fma(v, s_hi, v s_lo)`: each component is rounded once, and the
///   small product `v s_lo` adds an error of order 2⁻⁵⁸.
///
/// Measured per component (docs/accuracy.md): at most 0.58 eps (mpmath, 300 vectors)
/// and 0.91 eps (80-bit reference, 10⁵ vectors) for θ uniform in [0, π], 0.73 and 1.02
/// within 1e-3 of π, where the libm form `sin(θ/2)/θ · v` (scipy's) reaches 1.1 and 1.3,
/// 0.93 and 1.46. `tests/test_rotvec_kernel.py` holds it to 0.8 and 1.0 eps against
/// mpmath and to no worse than scipy on the same vectors.
#[inline(always)]
pub(crate) fn from_rotvec_series<L: Lane>(v: [L; 3]) -> (Quaternion<L>, L::Mask) {
    let s = rotvec_series(v);
    (s.q, s.outside)
}

/// [`from_rotvec_series`] with the numbers it computes on the way, for the formulas
/// that need them too (`se3::formulas::exp_series`).
pub(crate) struct RotvecSeries<L: Lane> {
    /// The unit quaternion.
    pub q: Quaternion<L>,
    /// `θ² = |v|²` (rounded once).
    pub theta2: L,
    /// `sin(θ/2)/θ`, the double-double the vector part is scaled by, rounded.
    pub k: L,
    /// The lanes outside the series' domain, θ > π or not finite.
    pub outside: L::Mask,
}

/// See [`from_rotvec_series`].
#[inline(always)]
pub(crate) fn rotvec_series<L: Lane>(v: [L; 3]) -> RotvecSeries<L> {
    let [x, y, z] = v;
    // |v|² = w + w_lo, less the two sums' roundings (see above).
    let (px, py, pz) = (x * x, y * y, z * z);
    let (ex, ey, ez) = (x.mul_add(x, -px), y.mul_add(y, -py), z.mul_add(z, -pz));
    let w = (px + py) + pz;
    let w_lo = (ex + ey) + ez;
    let (s_hi, s_lo, c) = half_angle_sincos(w, w_lo);
    // v (s_hi + s_lo), rounded once by the FMA.
    let q = Quaternion { w: c, x: x.mul_add(s_hi, x * s_lo), y: y.mul_add(s_hi, y * s_lo), z: z.mul_add(s_hi, z * s_lo) };
    RotvecSeries { q, theta2: w, k: s_hi + s_lo, outside: outside_rotvec_series(v) }
}

/// Whether `v` is outside the domain of [`from_rotvec_series`]: `|v|² > π²` (θ > π),
/// or not finite. The one place of that test: the series' mask, and the check of a
/// row without the series. `|v|²` is the series' own `w`: the same operations on the
/// same inputs, so the same bits.
#[inline(always)]
pub(crate) fn outside_rotvec_series<L: Lane>(v: [L; 3]) -> L::Mask {
    let [x, y, z] = v;
    let w = (x * x + y * y) + z * z;
    !w.le(w.splat(crate::lanes::PI2))
}

/// The rotation vector `θ n`, θ in [0, π], of a unit quaternion (as read, `|q| = 1`),
/// with `sin(θ/2)` and `cos(θ/2)` (`|v|` and `|w|`), branch-free over lanes.
///
/// θ = 2·atan2(|v|, |w|) by the core's `atan2` (`lanes::atan2`, within 0.7 ulp, where
/// glibc's is correctly rounded but cannot be vectorized), and the scale `θ/|v|` stays
/// accurate as |v| → 0, where the `acos` form loses half its digits. The canonical
/// sign (w ≥ 0) changes neither |v| nor |w|, so it is applied to the scale last, off
/// the chain sqrt → atan2 → division. At exactly π the axis sign follows the vector part.
#[inline(always)]
pub(crate) fn to_rotvec_lanes<L: Lane>(q: Quaternion<L>) -> ([L; 3], L, L) {
    let n = crate::scalar::norm4_lanes(q.x, q.y, q.z, q.w.splat(0.0));
    let w = q.w.abs();
    let two = w.splat(2.0);
    let half = crate::lanes::atan2_nonneg(n, w);
    let scale = L::select(n.eq(n.splat(0.0)), two / w, (half + half) / n);
    let scale = scale.neg_if(super::formulas::canonical_flip(q));
    ([scale * q.x, scale * q.y, scale * q.z], n, w)
}

/// The unit quaternion of a finite rotation vector, in f64: [`from_rotvec_series`]
/// within θ ≤ π, where nearly every rotation vector lies; beyond it libm's `sin` and
/// `cos`, which reduce the angle modulo 2π.
#[inline(always)]
pub(crate) fn from_rotvec_f64(v: [f64; 3]) -> Quaternion<f64> {
    if !outside_rotvec_series(v) {
        return from_rotvec_series(v).0;
    }
    let theta = norm3(v[0], v[1], v[2]);
    // Past ~1/MIN_POSITIVE, sin(θ/2)/θ is subnormal and the products lose their
    // digits (cargo fuzz found 4-ulp norms there); |v| may also overflow although v
    // is finite. Both take the axis-first form.
    if !theta.is_finite() || theta >= 0.25 / f64::MIN_POSITIVE {
        // The half angle and the axis from v scaled by its largest component (the angle
        // is then only known mod 2π to ~1e292 rad, but the result is still a rotation).
        let m = v[0].abs().max(v[1].abs()).max(v[2].abs());
        let u = [v[0] / m, v[1] / m, v[2] / m];
        let nu = norm3(u[0], u[1], u[2]);
        let (s, c) = (m * 0.5 * nu).sin_cos();
        // Normalized at the end: the separate sin/cos of a huge argument and the axis
        // division leave the norm up to ~4 ulps off (cargo-fuzz `rotvec`, regression
        // test `from_rotvec_of_an_overflowing_vector_is_unit`).
        return Quaternion::new(c, s * u[0] / nu, s * u[1] / nu, s * u[2] / nu).normalize();
    }
    let half = theta * 0.5;
    let s = 0.5 * crate::scalar::sinc(half);
    Quaternion::new(half.cos(), s * v[0], s * v[1], s * v[2])
}

/// # Rotation vectors and MRPs
impl<T: Real> UnitQuaternion<T> {
    /// From a rotation vector `θ n` (θ = its norm, in radians): `cos(θ/2) + sin(θ/2) n`.
    ///
    /// Up to θ = π by a series with no libm call (0.58 eps max against mpmath, where
    /// libm's `sin(θ/2)/θ · v` gives 1.1); beyond it by libm, reducing the angle modulo 2π.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite component.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let q = UnitQuaternion::from_rotvec([0.0, 0.0, std::f64::consts::PI]).unwrap().quaternion();
    /// assert!(q.w.abs() < 1e-16 && (q.z - 1.0).abs() < 1e-16);
    /// assert!(UnitQuaternion::from_rotvec([f64::NAN, 0.0, 0.0]).is_err());
    /// ```
    #[inline]
    pub fn from_rotvec(v: [T; 3]) -> Result<Self> {
        if !v.iter().all(|c| c.is_finite()) {
            return Err(Error::NonFinite { what: "rotation vector" });
        }
        Ok(Self::exp_rotvec(v))
    }

    /// [`from_rotvec`](Self::from_rotvec) of a vector known to be finite.
    #[inline(always)]
    pub(crate) fn exp_rotvec(v: [T; 3]) -> Self {
        Self::new_unchecked(Quaternion::narrowed(crate::lanes::fused(
            #[inline(always)]
            || from_rotvec_f64(v.map(T::widen)),
        )))
    }

    /// The rotation vector `θ n` with θ in [0, π].
    ///
    /// θ = 2·atan2(|v|, |w|), and the scale `θ/|v|` stays accurate as |v| → 0, where
    /// the `acos` form loses half its digits. At exactly π the axis sign follows the
    /// quaternion's vector part.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let v = UnitQuaternion::from_rotvec([0.1_f64, -0.2, 0.3]).unwrap().to_rotvec();
    /// assert!((v[0] - 0.1).abs() < 1e-16 && (v[1] + 0.2).abs() < 1e-16 && (v[2] - 0.3).abs() < 1e-16);
    /// ```
    #[inline(always)]
    pub fn to_rotvec(self) -> [T; 3] {
        self.to_rotvec_wide().map(T::narrow)
    }

    /// [`to_rotvec`](Self::to_rotvec) before its rounding to `T`.
    #[inline(always)]
    pub(crate) fn to_rotvec_wide(self) -> [f64; 3] {
        let q = super::formulas::read_stored::<T, f64>(self.quaternion().wide());
        crate::lanes::fused(
            #[inline(always)]
            || to_rotvec_lanes(q).0,
        )
    }

    /// From modified Rodrigues parameters `p = n tan(θ/4)`:
    /// `q = ((1 − |p|²) + 2p) / (1 + |p|²)`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite component.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let q = UnitQuaternion::from_mrp([0.0_f64, 0.0, 1.0]).unwrap().quaternion(); // tan(π/4): a half turn
    /// assert!(q.w.abs() < 1e-16 && (q.z - 1.0).abs() < 1e-16);
    /// ```
    #[inline(always)]
    pub fn from_mrp(p: [T; 3]) -> Result<Self> {
        if !p.iter().all(|c| c.is_finite()) {
            return Err(Error::NonFinite { what: "MRP" });
        }
        Ok(Self::from_mrp_finite(p))
    }

    /// [`from_mrp`](Self::from_mrp) of finite parameters.
    #[inline(always)]
    pub(crate) fn from_mrp_finite(p: [T; 3]) -> Self {
        let p = p.map(T::widen);
        let s = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
        let q = if !s.is_finite() {
            // |p|² overflows: the same formula divided through by |p|², with r = 1/|p|.
            let n = norm3(p[0], p[1], p[2]);
            let r = 1.0 / n;
            let d = 1.0 + r * r;
            let k = 2.0 * r / d;
            Quaternion::new(-(1.0 - r * r) / d, k * (p[0] / n), k * (p[1] / n), k * (p[2] / n))
        } else {
            let d = 1.0 + s;
            Quaternion::new((1.0 - s) / d, 2.0 * p[0] / d, 2.0 * p[1] / d, 2.0 * p[2] / d)
        };
        Self::new_unchecked(Quaternion::narrowed(q))
    }

    /// The modified Rodrigues parameters `v/(1 + w)` with `w ≥ 0`, so `|p| ≤ 1`
    /// (the shadow set is never returned, as in scipy).
    #[inline(always)]
    pub fn to_mrp(self) -> [T; 3] {
        let q = super::formulas::read_stored::<T, f64>(self.0.wide());
        let sign = if q.w < 0.0 { -1.0 } else { 1.0 };
        let d = 1.0 + sign * q.w;
        [sign * q.x / d, sign * q.y / d, sign * q.z / d].map(T::narrow)
    }
}
