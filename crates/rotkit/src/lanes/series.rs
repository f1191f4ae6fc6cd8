//! `sin(θ/2)/θ` and `cos(θ/2)` for θ ≤ π by polynomials in θ², over [`Lane`]s: the
//! exponential map of rotations (rotation vector → quaternion, powers, slerp).
//!
//! No square root, no division and no call, so four lanes run at once: libm's `sin` and
//! `cos` cost about 20 ns each here and do not vectorize. Both functions are series in
//! `u = (θ/2)²`: `sin(h)/h = 1 − u/6 + u² P(u)` and `cos h = 1 − u/2 + u² Q(u)`, with
//! `P` and `Q` Chebyshev fits of the tails (degree 6 and 7) printed by
//! `benchmarks/fit_rotvec.py`, which also gives their errors: at most 6e-18 and
//! 1.5e-17 once rounded to doubles (0.03 and 0.07 eps).

use super::Lane;

/// The tails of `sin(h)/h` and `cos h` in `u = h²`, ascending powers.
const SINC_TAIL: [f64; 7] = [
    0.008333333333333333,
    -0.00019841269841267667,
    2.7557319222575655e-06,
    -2.505210804230333e-08,
    1.6059004059935032e-10,
    -7.644794695678477e-13,
    2.7413436997649855e-15,
];
const COS_TAIL: [f64; 8] = [
    0.041666666666666664,
    -0.001388888888888888,
    2.480158730157985e-05,
    -2.7557319221569563e-07,
    2.0876756602875463e-09,
    -1.1470712272749466e-11,
    4.7778779252458453e-14,
    -1.5218638369243573e-16,
];
/// 1/6 as a double-double (mpmath).
const SIXTH: (f64, f64) = (0.16666666666666666, 9.25185853854297e-18);
/// π² rounded: the largest θ² of the series' domain (θ = π).
pub(crate) const PI2: f64 = 9.869604401089358;

/// `c[k] · head · stepᵏ`: the series rewritten in `w = 4u = θ²` (exact, for powers of two).
const fn scaled<const N: usize>(c: [f64; N], head: f64, step: f64) -> [f64; N] {
    let mut out = c;
    let mut f = head;
    let mut k = 0;
    while k < N {
        out[k] = c[k] * f;
        f *= step;
        k += 1;
    }
    out
}
/// In `w = θ² = 4u`: `sin(h)/(2h) = 1/2 − w/48 + w² P(w/4)/32`, `cos h = 1 − w/8 + w² Q(w/4)/16`.
const HALF_SINC_W: [f64; 7] = scaled(SINC_TAIL, 1.0 / 32.0, 0.25);
const COS_W: [f64; 8] = scaled(COS_TAIL, 1.0 / 16.0, 0.25);
const FORTYEIGHTH: (f64, f64) = (SIXTH.0 / 8.0, SIXTH.1 / 8.0);

#[inline(always)]
fn horner<L: Lane, const N: usize>(c: &[f64; N], u: L) -> L {
    let mut p = u.splat(c[N - 1]);
    let mut k = N - 1;
    while k > 0 {
        k -= 1;
        p = p.mul_add(u, u.splat(c[k]));
    }
    p
}

/// For `θ² = w + w_lo` (`w_lo` the rounding error of `w`, or 0): `(s_hi, s_lo, c)` with
/// `s_hi + s_lo = sin(θ/2)/θ` as a double-double and `c = cos(θ/2)`, for `θ² ≤ π²`
/// (beyond it the values are meaningless; the callers test `θ² ≤ π²`).
///
/// The terms that matter, `1/2 − θ²/48` and `1 − θ²/8`, are formed as double-doubles
/// (Fast2Sum: `1 − w/8` is exact when it is not Fast2Sum's case, by Sterbenz); the
/// series tails beyond them (at most 0.05 and 0.24) take plain Horner rounding.
///
/// ```
/// let th = 0.5_f64;
/// let (s, s_lo, c) = rotkit::lanes::half_angle_sincos(th * th, th.mul_add(th, -th * th));
/// assert!(((s + s_lo) - (th / 2.0).sin() / th).abs() <= 1.2e-16);
/// assert!((c - (th / 2.0).cos()).abs() <= 1.2e-16);
/// ```
#[inline(always)]
pub fn half_angle_sincos<L: Lane>(w: L, w_lo: L) -> (L, L, L) {
    let (f48, f48_lo, half, one, eighth) = (w.splat(FORTYEIGHTH.0), w.splat(FORTYEIGHTH.1), w.splat(0.5), w.splat(1.0), w.splat(0.125));
    let w2 = w * w;
    // sin(h)/(2h) = s_hi + s_lo, with its head 1/2 − w/48 a double-double.
    let a = w * f48;
    let a_lo = w.mul_add(f48, -a) + w.mul_add(f48_lo, w_lo * f48);
    let s_hi = half - a; // a ≤ π²/48 < 1/2: Fast2Sum
    let s_lo = w2.mul_add(horner(&HALF_SINC_W, w), ((half - s_hi) - a) - a_lo);
    // cos h = 1 − w/8 + w² Q(w/4)/16.
    let b = eighth * w;
    let c_hi = one - b;
    let c = c_hi + w2.mul_add(horner(&COS_W, w), ((one - c_hi) - b) - eighth * w_lo);
    (s_hi, s_lo, c)
}
