//! The formulas of rigid motions, over [`Lane`]s: composition, inverse, the motion of
//! a point, and the coefficients of the exponential map's left Jacobian `V(ω)`.
//!
//! A motion is a rotation `q` (stored with precision `T`, read through the rotation
//! formulas `compose_stored`/`rotate_stored`, which carry the float32 Newton step) and
//! a translation `t`: `x ↦ q x q* + t`. Each formula is written once and called with
//! `f64` by [`RigidTransform`](super::RigidTransform)'s methods and with SIMD lanes by
//! the batch kernels (`batch::se3`), so both give the same bits.

use crate::lanes::Lane;
use crate::so3::formulas::{compose_stored, rotate_stored};
use crate::Quaternion;
use crate::Real;
#[cfg(not(feature = "std"))]
#[allow(unused_imports)]
use num_traits::Float as _;

type V<L> = [L; 3];

/// `(q₁, t₁)(q₂, t₂) = (q₁q₂, q₁ t₂ q₁* + t₁)`: first the second motion, then the first.
#[inline(always)]
pub fn compose<T: Real, L: Lane>(q1: Quaternion<L>, t1: V<L>, q2: Quaternion<L>, t2: V<L>) -> (Quaternion<L>, V<L>) {
    let r = rotate_stored::<T, L>(q1, t2);
    (compose_stored::<T, L>(q1, q2), [r[0] + t1[0], r[1] + t1[1], r[2] + t1[2]])
}

/// `(q, t)⁻¹ = (q*, −q* t q)`. The rotation `q* t q` is taken as that of `−q*`
/// (`w` negated alone), the same rotation, as `UnitQuaternion::inverse_rotate` does.
#[inline(always)]
pub fn inverse<T: Real, L: Lane>(q: Quaternion<L>, t: V<L>) -> (Quaternion<L>, V<L>) {
    let back = Quaternion { w: -q.w, ..q };
    let r = rotate_stored::<T, L>(back, t);
    (q.conj_lanes(), [-r[0], -r[1], -r[2]])
}

/// `q p q* + t`, the point `p` moved.
#[inline(always)]
pub fn apply<T: Real, L: Lane>(q: Quaternion<L>, t: V<L>, p: V<L>) -> V<L> {
    let r = rotate_stored::<T, L>(q, p);
    [r[0] + t[0], r[1] + t[1], r[2] + t[2]]
}

/// `q* (p − t) q`, the point `p` moved by the inverse motion.
#[inline(always)]
pub fn apply_inverse<T: Real, L: Lane>(q: Quaternion<L>, t: V<L>, p: V<L>) -> V<L> {
    let back = Quaternion { w: -q.w, ..q };
    rotate_stored::<T, L>(back, [p[0] - t[0], p[1] - t[1], p[2] - t[2]])
}

/// Below this `θ²` the coefficients of [`v_coefficients`] and [`v_inv_coefficient`] are
/// taken from their Taylor series: at `θ² = 1/4` the first omitted term is below 1e-17
/// of the sum, and the closed forms have lost at most `6/θ²`, 24 ulps of a coefficient
/// whose term is itself `θ²` smaller than the result.
const SERIES_BELOW: f64 = 0.25;

/// `B(θ) = (θ − sin θ)/θ³` given `θ²`, for `V(ω) = I + A [ω]× + B [ω]×²`, where
/// `A = (1 − cos θ)/θ² = 2 (sin(θ/2)/θ)²` is exact from the rotation's quaternion and
/// needs no function here. The series `Σ (−θ²)ᵏ/(2k + 3)!` near 0; the closed form,
/// through libm's `sin`, above.
#[inline]
pub fn v_b(theta2: f64) -> f64 {
    if theta2 < SERIES_BELOW {
        let x = theta2;
        // 1/3! − x/5! + x²/7! − x³/9! + x⁴/11! − x⁵/13! + x⁶/15!, by Horner.
        let c = [
            1.0 / 6.0,
            -1.0 / 120.0,
            1.0 / 5040.0,
            -1.0 / 362_880.0,
            1.0 / 39_916_800.0,
            -1.0 / 6_227_020_800.0,
            1.0 / 1_307_674_368_000.0,
        ];
        c.iter().rev().fold(0.0, |acc, &k| Lane::mul_add(acc, x, k))
    } else {
        let th = Lane::sqrt(theta2);
        (th - th.sin()) / (th * theta2)
    }
}

/// `C(θ) = (1 − (θ/2) cot(θ/2))/θ²` given `θ²`, for
/// `V(ω)⁻¹ = I − ½ [ω]× + C [ω]×²` (θ ≤ π, where `cot(θ/2) ≥ 0` is finite). The series
/// `1/12 + θ²/720 + θ⁴/30240 + θ⁶/1209600 + …` near 0; above, the closed form with the
/// half angle's sine and cosine.
#[inline]
pub fn v_inv_c(theta2: f64) -> f64 {
    if theta2 < SERIES_BELOW {
        let x = theta2;
        // The Bernoulli series of (1 − (θ/2)cot(θ/2))/θ²: Σ |B₂ₖ| θ^(2k−2) / (2k)!.
        let c = [
            1.0 / 12.0,
            1.0 / 720.0,
            1.0 / 30_240.0,
            1.0 / 1_209_600.0,
            1.0 / 47_900_160.0,
            691.0 / 1_307_674_368_000.0,
            1.0 / 74_724_249_600.0,
        ];
        c.iter().rev().fold(0.0, |acc, &k| Lane::mul_add(acc, x, k))
    } else {
        let th = Lane::sqrt(theta2);
        let (s, c) = (0.5 * th).sin_cos();
        (1.0 - 0.5 * th * c / s) / theta2
    }
}

/// `A [ω]× u + B [ω]×² u` for `[ω]× u = ω × u`: the part of `V(ω) u` beyond `u`.
#[inline(always)]
pub fn v_rest(w: V<f64>, u: V<f64>, a: f64, b: f64) -> V<f64> {
    let wu = crate::so3::formulas::cross(w, u);
    let wwu = crate::so3::formulas::cross(w, wu);
    [Lane::mul_add(a, wu[0], b * wwu[0]), Lane::mul_add(a, wu[1], b * wwu[1]), Lane::mul_add(a, wu[2], b * wwu[2])]
}
