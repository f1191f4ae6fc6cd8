//! `atan2` to within 0.7 ulp, branch-free, over [`Lane`]s: the angle function of every
//! rotation formula (Euler angles, rotation vectors, magnitudes, powers and slerp).
//!
//! glibc's `atan2` is correctly rounded but costs 29 ns a call on the reference machine,
//! and a call cannot be vectorized. This one has no branch, table or call, so four lanes
//! run at once, and its error stays near glibc's. It is the core's `atan2` for unit
//! quaternions and their products, one value at a time as well as in the batch kernels.
//!
//! The method is the classical one (Cody & Waite's argument reduction, as in fdlibm;
//! Muller, *Elementary Functions*, ch. 11), with the reduction's rounding errors carried
//! in a second double:
//!
//! 1. `r = min(|y|, |x|) / max(|y|, |x|)` in [0, 1], never formed: `r < tan(π/8)`
//!    picks `t = r`, otherwise `t = (r − 1)/(r + 1)`, written over the inputs as
//!    `(n − d)/(d + n)`. Both roundings of that are recovered exactly (Fast2Sum), and
//!    the quotient's by an FMA remainder: `t + t_lo` to about 2⁻¹⁰⁴, |t| ≤ tan(π/8).
//! 2. `atan t = t + t³ P(t²)`, `P` of degree 11 fitted with `mpmath.chebyfit`
//!    (`benchmarks/fit_atan.py` prints it); its error is below 0.03 ulp of the result.
//! 3. `atan2 = K ± (atan c + atan t)` with `K` ∈ {0, π/2, π} and `c` ∈ {0, 1}, `atan c`
//!    and `K` held as two doubles each, split so that their high parts add exactly,
//!    and one Fast2Sum (`|K ± atan c|` is 0 or at least π/4 > |t|): only the last
//!    addition rounds.
//!
//! What remains is the rounding of the tail `t³ P(t²)`, up to 6 % of the result, about
//! 0.15 ulp at worst. `tests/test_vmath.py` measures the whole against mpmath: at most
//! 0.67 ulp, 99.6 % of results correctly rounded.
//!
//! Domain: `max(|x|, |y|)` zero or in [2⁻¹⁰²², 1e300], where `1/d` cannot overflow
//! (below it the result is NaN). Quaternion components and products of two meet it
//! wherever the callers use the result. Signed zeros follow C's `atan2`:
//! `atan2(±0, −0) = ±π`, `atan2(±0, +0) = ±0`.

use super::Lane;

/// `P(u)`, `(atan √u − √u) / u^{3/2}` on [0, tan²(π/8)], ascending powers of `u`.
const P: [f64; 12] = [
    -0.3333333333333333,
    0.19999999999999804,
    -0.14285714285659828,
    0.11111111105155447,
    -0.09090908753500877,
    0.07692296375032143,
    -0.06666424885738255,
    0.05878928997834775,
    -0.05230454270650244,
    0.04551593220626549,
    -0.034570561981427744,
    0.016285756855221028,
];

/// tan(π/8) rounded down: the breakpoint of the reduction.
const TAN_PI_8: f64 = 0.41421356237309503;

/// π/4, π/2 and π as a multiple of 2⁻⁴⁰ and the remainder (from mpmath,
/// `benchmarks/fit_atan.py`): any `K ± atan c` of the high parts is then exact (a
/// multiple of 2⁻⁴⁰ below 4 fits in 42 bits), so only one TwoSum is needed.
const FRAC_PI_4: (f64, f64) = (0.7853981633970761, 3.7217737402433116e-13);
const FRAC_PI_2: (f64, f64) = (1.5707963267950618, -1.6513995372426591e-13);
const PI: (f64, f64) = (3.1415926535901235, -3.3027990744853183e-13);

/// `K − π/2` for `K` = 0, π/2, π.
const LESS_HALF_PI: [(f64, f64); 3] = [(-FRAC_PI_2.0, -FRAC_PI_2.1), (0.0, 0.0), (PI.0 - FRAC_PI_2.0, PI.1 - FRAC_PI_2.1)];
const PLAIN: [(f64, f64); 3] = [(0.0, 0.0), FRAC_PI_2, PI];

/// `atan2(y, x)` in [−π, π], within 0.7 ulp, for `max(|x|, |y|)` zero or in
/// [2⁻¹⁰²², 1e300]. See the module notes.
///
/// ```
/// let a = rotkit::lanes::atan2(1.0, -1.0);
/// assert!((a - 0.75 * std::f64::consts::PI).abs() <= 4.5e-16);
/// ```
#[inline(always)]
pub fn atan2<L: Lane>(y: L, x: L) -> L {
    atan2_less::<L, true>(y, x, PLAIN).copysign(y)
}

/// `atan2(y, x)` for `y ≥ 0` (or `+0`): [`atan2`] without its sign handling.
#[inline(always)]
pub(crate) fn atan2_nonneg<L: Lane>(y: L, x: L) -> L {
    atan2_less::<L, false>(y, x, PLAIN)
}

/// `atan2(y, x) − π/2` for `y ≥ 0`, rounded once from the double-double sum, where a
/// subtraction after [`atan2`] would round twice: the middle Euler angle of a
/// Tait–Bryan sequence. Same domain as [`atan2`]; for `y < 0` the result is meaningless.
///
/// ```
/// let a = rotkit::lanes::atan2_minus_half_pi(1.0, 1.0);
/// assert!((a + std::f64::consts::FRAC_PI_4).abs() <= 1.2e-16);
/// ```
#[inline(always)]
pub fn atan2_minus_half_pi<L: Lane>(y: L, x: L) -> L {
    atan2_less::<L, false>(y, x, LESS_HALF_PI)
}

/// `|atan2(y, x)| − K₀` given the constants `K − K₀` for `K` = 0, π/2, π, each a
/// double-double whose high part is a multiple of 2⁻⁴⁰ (then `K ± π/4` of the high
/// parts is exact, and `|K − K₀ ± π/4|` is 0 or at least π/4 > |t|, which Fast2Sum
/// needs). `SIGNED`: `y` of either sign, the caller copies its sign (else `y ≥ 0`).
#[inline(always)]
fn atan2_less<L: Lane, const SIGNED: bool>(y: L, x: L, k: [(f64, f64); 3]) -> L {
    // No closures and no iterator adapters here or in any lane formula: a closure is a
    // function of its own, compiled without the SIMD target features, and the intrinsics
    // inside it would stay calls (see `batch::dispatch`).
    let zero = x.splat(0.0);
    let (ax, ay) = (x.abs(), if SIGNED { y.abs() } else { y });
    let swap = ay.gt(ax);
    let n = L::select(swap, ax, ay);
    let d = L::select(swap, ay, ax);
    // c = 0: t = n/d; c = 1 (r = n/d > tan(π/8)): t = (n − d)/(d + n). Either way
    // |t| ≤ tan(π/8), and both roundings are recovered exactly (Fast2Sum: d ≥ n).
    // (Strict, so that n = d = 0 takes c = 0.)
    let high = n.gt(x.splat(TAN_PI_8) * d);
    let (bd, bn) = (L::select(high, d, zero), L::select(high, n, zero));
    let num = n - bd;
    let num_lo = n - (num + bd);
    let den = d + bn;
    let den_lo = bn - (den - d);
    let den = den.max(x.splat(f64::MIN_POSITIVE)); // n = d = 0: t = 0 (d is normal otherwise)
    let inv = x.splat(1.0) / den;
    let t = num * inv;
    let t_lo = ((-t).mul_add(den, num) + num_lo - t * den_lo) * inv;
    // atan t = t + t³ P(t²); atan(t + t_lo) adds t_lo (1 − t²).
    let u = t * t;
    // Pairs of terms in u, then Horner's rule in u²: six FMAs deep where Horner's is
    // eleven, with one extra product where Estrin's scheme needs three (the loop is
    // bound by its count of operations more than by their latency).
    let u2 = u * u;
    let mut p = pair(u, 10);
    p = p.mul_add(u2, pair(u, 8));
    p = p.mul_add(u2, pair(u, 6));
    p = p.mul_add(u2, pair(u, 4));
    p = p.mul_add(u2, pair(u, 2));
    p = p.mul_add(u2, pair(u, 0));
    let tail = (t * u).mul_add(p, (-t_lo).mul_add(u, t_lo));
    let c_hi = L::select(high, x.splat(FRAC_PI_4.0), zero);
    let c_lo = L::select(high, x.splat(FRAC_PI_4.1), zero);
    // |atan2| = K + s (atan c + atan t): K, s by octant.
    let neg_x = x.is_sign_negative();
    let k_hi = L::select(swap, x.splat(k[1].0), L::select(neg_x, x.splat(k[2].0), x.splat(k[0].0)));
    let k_lo = L::select(swap, x.splat(k[1].1), L::select(neg_x, x.splat(k[2].1), x.splat(k[0].1)));
    // s = −1 where exactly one of swap, neg_x holds: a sign flip.
    let flip = swap ^ neg_x;
    let h1 = k_hi + c_hi.neg_if(flip); // exact, by the split of the constants
                                       // |h1| is 0 or at least π/4 > |t|: Fast2Sum is exact (and three operations fewer
                                       // than TwoSum).
    let st = t.neg_if(flip);
    let h = h1 + st;
    let e = st - (h - h1);
    let lo = e + (k_lo + (c_lo + tail).neg_if(flip));
    h + lo
}

/// `P[k] + P[k + 1] u`, a pair of terms of the tail polynomial.
#[inline(always)]
fn pair<L: Lane>(u: L, k: usize) -> L {
    u.splat(P[k + 1]).mul_add(u, u.splat(P[k]))
}
