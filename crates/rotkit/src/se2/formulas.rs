//! The formulas of rigid motions of the plane, over [`Lane`]s: composition, inverse and
//! the motion of a point; and the coefficients of the exponential map `V(θ)`.
//!
//! A motion is a unit complex number `z` and a translation `t`, `p ↦ z p + t` with the
//! point `p` as a complex number. Everything is the complex product of `so2::formulas`
//! (the one [`UnitComplex`](crate::UnitComplex) composes and turns with), so the
//! rotation part of a composition has the bits of `UnitComplex * UnitComplex`. Each
//! formula is called with `f64` by [`RigidTransform2D`](super::RigidTransform2D)'s
//! methods and with SIMD lanes by the batch kernels (`batch::se2`): both give the same
//! bits.
//!
//! A float32 rotation is read as stored, with no Newton step towards `|z| = 1` (as
//! `UnitComplex` reads it): its norm error, about 6e-8, stays that size, where the
//! quaternion product's would compound (`so3::formulas`).

use crate::lanes::Lane;
use crate::so2::formulas::{conj, mul, C};
#[cfg(not(feature = "std"))]
#[allow(unused_imports)]
use num_traits::Float as _;

/// `(z₁, t₁)(z₂, t₂) = (z₁z₂, z₁t₂ + t₁)`: first the second motion, then the first.
#[inline(always)]
pub fn compose<L: Lane>(z1: C<L>, t1: C<L>, z2: C<L>, t2: C<L>) -> (C<L>, C<L>) {
    let r = mul(z1, t2);
    (crate::so2::formulas::compose(z1, z2), [r[0] + t1[0], r[1] + t1[1]])
}

/// `(z, t)⁻¹ = (z̄, −z̄ t)`.
#[inline(always)]
pub fn inverse<L: Lane>(z: C<L>, t: C<L>) -> (C<L>, C<L>) {
    let back = conj(z);
    let r = mul(back, t);
    (back, [-r[0], -r[1]])
}

/// `z p + t`, the point `p` moved.
#[inline(always)]
pub fn apply<L: Lane>(z: C<L>, t: C<L>, p: C<L>) -> C<L> {
    let r = mul(z, p);
    [r[0] + t[0], r[1] + t[1]]
}

/// `z̄ (p − t)`, the point `p` moved by the inverse motion.
#[inline(always)]
pub fn apply_inverse<L: Lane>(z: C<L>, t: C<L>, p: C<L>) -> C<L> {
    mul(conj(z), [p[0] - t[0], p[1] - t[1]])
}

/// Below this `θ²` (`|θ| < 1.2e-4`) the coefficients of [`v_coefficients`] and
/// [`v_inverse`] are two terms of their Taylor series.
///
/// Two terms suffice there: the first omitted ones, `θ⁴/120` of `sin θ/θ`, `θ⁴/360`
/// (relative) of `(1 − cos θ)/θ` and `θ⁴/720` of `(θ/2)cot(θ/2)`, are at most `2⁻⁵⁹`
/// of the sum, under 0.02 ulp. Above it the closed forms do not cancel (`sin θ/θ`,
/// `2 sin²(θ/2)/θ` and `(θ/2)cos(θ/2)/sin(θ/2)` are products and quotients of libm's
/// values, a few ulps at worst), so the series is there for what the closed forms get
/// wrong near 0: the 0/0 at θ = 0, and `sin²(θ/2)` underflowing below `|θ| ≈ 1e-154`.
pub const SERIES_BELOW: f64 = 1.0 / ((1u64 << 26) as f64);

/// `[sin θ/θ, (1 − cos θ)/θ]` given `θ` and `sin θ`: the complex number `(e^{iθ} − 1)/(iθ)`,
/// whose product with `v` is `V(θ) v`, the translation of `exp(θ, v)` (its matrix
/// `[[sin θ/θ, −(1 − cos θ)/θ], [(1 − cos θ)/θ, sin θ/θ]]`). `(1 − cos θ)` is taken
/// as `2 sin²(θ/2)`, which does not cancel for small θ.
#[inline]
pub fn v_coefficients(theta: f64, sin_theta: f64) -> [f64; 2] {
    let theta2 = theta * theta;
    if theta2 < SERIES_BELOW {
        [1.0 - theta2 / 6.0, theta * (0.5 - theta2 / 24.0)]
    } else {
        let h = (0.5 * theta).sin();
        [sin_theta / theta, 2.0 * h * h / theta]
    }
}

/// The complex number of `V(θ)⁻¹`, for `|θ| ≤ π`: `[(θ/2)cot(θ/2), −θ/2]`.
///
/// `V(θ)` is multiplication by `w = A + Bi` (`[A, B]` of [`v_coefficients`]), so
/// `V⁻¹` is multiplication by `w̄/|w|²`; with `|w|² = 4 sin²(θ/2)/θ²` that is
/// `(θ/2)cot(θ/2) − (θ/2) i`. At θ = π the real part is `(π/2)cot(π/2) = 0`: `V` is
/// invertible on the whole of `(−π, π]`. Near 0, `1 − θ²/12` ([`SERIES_BELOW`]).
#[inline]
pub fn v_inverse(theta: f64) -> [f64; 2] {
    let h = 0.5 * theta;
    let theta2 = theta * theta;
    let re = if theta2 < SERIES_BELOW {
        1.0 - theta2 / 12.0
    } else {
        let (s, c) = h.sin_cos();
        h * c / s
    };
    [re, -h]
}
