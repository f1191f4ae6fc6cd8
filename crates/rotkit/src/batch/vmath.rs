//! Branch-free f64 `atan2` to within 0.7 ulp, for loops the compiler vectorizes.
//!
//! glibc's `atan2` is correctly rounded and costs 29 ns a call on this machine; three of
//! them per rotation held `as_euler` at 2.3× scipy's speed. This one has no branch,
//! table or call, so a loop of it compiles to AVX2 code four lanes wide (6.5 ns an
//! element here), and its error stays near glibc's.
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
//! 0.67 ulp, 99.6 % of results correctly rounded. (Four centres 0, 1/4, 1/2, 1 cut the
//! tail to 1 % and the error to 0.505 ulp, at 10 % more time: the Euler angles, the
//! user of this, are within 1.3 eps either way, against scipy's 2.5.)
//!
//! Domain: `max(|x|, |y|)` zero or in [2⁻¹⁰²², 1e300], where `1/d` cannot overflow
//! (below it the result is NaN). The Euler kernels meet it: their arguments are
//! quaternion components and products of two, at least 1e-17 away from the lock, and
//! a pair they may pass below it at the lock is discarded. Signed zeros follow C's
//! `atan2`:
//! `atan2(±0, −0) = ±π`, `atan2(±0, +0) = ±0`.
//!
//! Every `mul_add` here must be a fused multiply-add: callers compile it with the
//! `fma` target feature (in `batch::simd`). Without that feature it is still exact, via
//! libm's `fma`, but slow.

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
const SIGN: u64 = 1 << 63;

/// `atan2(y, x)` in [−π, π], within 0.7 ulp, for `max(|x|, |y|)` zero or in
/// [2⁻¹⁰²², 1e300]. See the module notes.
#[inline(always)]
pub fn atan2(y: f64, x: f64) -> f64 {
    atan2_less::<true>(y, x, [(0.0, 0.0), FRAC_PI_2, PI])
}

/// `atan2(y, x) − π/2` for `y ≥ 0` (with `offset`; else `atan2(y, x)`), rounded
/// once from the double-double sum, where a subtraction after [`atan2`] rounded twice.
/// The middle Euler angle of a Tait–Bryan sequence is this. Same domain as [`atan2`];
/// for `y < 0` the result is meaningless.
#[inline(always)]
pub(crate) fn atan2_upper(y: f64, x: f64, offset: bool) -> f64 {
    if offset {
        let m = |k: (f64, f64)| (k.0 - FRAC_PI_2.0, k.1 - FRAC_PI_2.1);
        atan2_less::<false>(y, x, [m((0.0, 0.0)), m(FRAC_PI_2), m(PI)])
    } else {
        atan2_less::<false>(y, x, [(0.0, 0.0), FRAC_PI_2, PI])
    }
}

/// `atan2(y, x) − K₀` given the constants `K − K₀` for `K` = 0, π/2, π, each a
/// double-double whose high part is a multiple of 2⁻⁴⁰ (then `K ± π/4` of the high
/// parts is exact, and `|K − K₀ ± π/4|` is 0 or at least π/4 > |t|, which Fast2Sum
/// needs). `SIGNED`: `y` of either sign (else `y ≥ 0`, and the sign is not copied).
#[inline(always)]
fn atan2_less<const SIGNED: bool>(y: f64, x: f64, k: [(f64, f64); 3]) -> f64 {
    let (ax, ay) = (x.abs(), if SIGNED { y.abs() } else { y });
    let swap = ay > ax;
    let n = if swap { ax } else { ay };
    let d = if swap { ay } else { ax };
    // c = 0: t = n/d; c = 1 (r = n/d > tan(π/8)): t = (n − d)/(d + n). Either way
    // |t| ≤ tan(π/8), and both roundings are recovered exactly (Fast2Sum: d ≥ n).
    // (Strict, so that n = d = 0 takes c = 0.)
    let high = n > TAN_PI_8 * d;
    let (bd, bn) = if high { (d, n) } else { (0.0, 0.0) };
    let num = n - bd;
    let num_lo = n - (num + bd);
    let den = d + bn;
    let den_lo = bn - (den - d);
    let den = den.max(f64::MIN_POSITIVE); // n = d = 0: t = 0 (d is normal otherwise)
    let inv = 1.0 / den;
    let t = num * inv;
    let t_lo = ((-t).mul_add(den, num) + num_lo - t * den_lo) * inv;
    // atan t = t + t³ P(t²); atan(t + t_lo) adds t_lo (1 − t²).
    let u = t * t;
    // Pairs of terms in u, then Horner's rule in u²: six FMAs deep where Horner's is
    // eleven, with one extra product where Estrin's scheme needs three (the loop is
    // bound by its count of operations more than by their latency: 6.5 -> 6.2 ns).
    let u2 = u * u;
    let e = |k: usize| P[k + 1].mul_add(u, P[k]);
    let p = [8, 6, 4, 2, 0].into_iter().fold(e(10), |p, k| p.mul_add(u2, e(k)));
    let tail = (t * u).mul_add(p, (-t_lo).mul_add(u, t_lo));
    let (c_hi, c_lo) = if high { FRAC_PI_4 } else { (0.0, 0.0) };
    // |atan2| = K + s (atan c + atan t): K, s by octant.
    let neg_x = x.is_sign_negative();
    let (k_hi, k_lo) = if swap {
        k[1]
    } else if neg_x {
        k[2]
    } else {
        k[0]
    };
    // s = −1 as a sign flip (an xor, where a product by −1 would lengthen the chain).
    let flip = if swap != neg_x { SIGN } else { 0 };
    let neg = |v: f64| f64::from_bits(v.to_bits() ^ flip);
    let h1 = k_hi + neg(c_hi); // exact, by the split of the constants
    // |h1| is 0 or at least π/4 > |t|: Fast2Sum is exact (and three operations fewer
    // than TwoSum).
    let h = h1 + neg(t);
    let e = neg(t) - (h - h1);
    let lo = e + (k_lo + neg(c_lo + tail));
    let r = h + lo;
    if SIGNED {
        f64::from_bits(r.to_bits() | (y.to_bits() & SIGN))
    } else {
        r
    }
}

/// `out[i] = atan2(y[i], x[i])` by [`atan2`], with the AVX2 + FMA build where the CPU
/// has it: for measuring its error (`tests/test_vmath.py`) and its speed.
///
/// # Errors
/// The first `i` outside [`atan2`]'s domain, before anything is written.
pub fn atan2_slice(y: &[f64], x: &[f64], out: &mut [f64]) -> core::result::Result<(), (usize, crate::Error)> {
    assert!(y.len() == out.len() && x.len() == out.len(), "atan2_slice: lengths differ");
    in_domain(y, x)?;
    #[cfg(target_arch = "x86_64")]
    if super::simd::available() {
        // SAFETY: the CPU has AVX2 and FMA (checked above).
        unsafe { super::simd::atan2_loop(y, x, out) };
        return Ok(());
    }
    atan2_serial(y, x, out);
    Ok(())
}

/// `out[i] = atan2_upper(y[i], x[i], offset)`, as [`atan2_slice`] (the middle Euler
/// angle's `atan2`, exposed for its accuracy test).
///
/// # Errors
/// The first `i` outside [`atan2`]'s domain or with `y[i] < 0` (or NaN), before anything
/// is written. `y = −0` is taken as `+0`.
pub fn atan2_upper_slice(y: &[f64], x: &[f64], offset: bool, out: &mut [f64]) -> core::result::Result<(), (usize, crate::Error)> {
    assert!(y.len() == out.len() && x.len() == out.len(), "atan2_upper_slice: lengths differ");
    if let Some(i) = y.iter().position(|y| y.is_nan() || *y < 0.0) {
        return Err((i, crate::Error::Invalid("y must be >= 0".into())));
    }
    in_domain(y, x)?;
    #[cfg(target_arch = "x86_64")]
    if super::simd::available() {
        // SAFETY: the CPU has AVX2 and FMA (checked above).
        unsafe { super::simd::atan2_upper_loop(y, x, offset, out) };
        return Ok(());
    }
    atan2_upper_serial(y, x, offset, out);
    Ok(())
}

/// The first `i` outside [`atan2`]'s domain.
fn in_domain(y: &[f64], x: &[f64]) -> core::result::Result<(), (usize, crate::Error)> {
    let outside = |(y, x): (&f64, &f64)| {
        let m = y.abs().max(x.abs());
        !(m == 0.0 || (f64::MIN_POSITIVE..=1e300).contains(&m))
    };
    match y.iter().zip(x).position(outside) {
        Some(i) => Err((i, crate::Error::Invalid("y, x must have max(|y|, |x|) zero or in [2^-1022, 1e300]".into()))),
        None => Ok(()),
    }
}

/// The loop of [`atan2_slice`], inlined into the build it runs in.
#[inline(always)]
pub(super) fn atan2_serial(y: &[f64], x: &[f64], out: &mut [f64]) {
    for ((o, y), x) in out.iter_mut().zip(y).zip(x) {
        *o = atan2(*y, *x);
    }
}

/// The loop of [`atan2_upper_slice`], inlined into the build it runs in.
#[inline(always)]
pub(super) fn atan2_upper_serial(y: &[f64], x: &[f64], offset: bool, out: &mut [f64]) {
    for ((o, y), x) in out.iter_mut().zip(y).zip(x) {
        *o = atan2_upper(*y, *x, offset);
    }
}

/// With `u = h² ≤ π²/4`: `sin(h)/h = 1 − u/6 + u² P(u)` and `cos h = 1 − u/2 + u² Q(u)`.
/// P and Q are Chebyshev fits of the tails (degree 6 and 7), ascending powers of u,
/// printed by `benchmarks/fit_rotvec.py`, which also gives their errors: at most 6e-18
/// and 1.5e-17 once rounded to doubles (0.03 and 0.07 eps).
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
/// π² rounded: the largest `|v|²` [`rotvec_quat`] takes (θ = π).
const PI2: f64 = 9.869604401089358;

/// `c[k] · head · stepᵏ`: the series rewritten in `w = 4u` (exact, for powers of two).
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
/// In `w = |v|² = 4u`: `sin(h)/(2h) = 1/2 − w/48 + w² P(w/4)/32`, `cos h = 1 − w/8 + w² Q(w/4)/16`.
const HALF_SINC_W: [f64; 7] = scaled(SINC_TAIL, 1.0 / 32.0, 0.25);
const COS_W: [f64; 8] = scaled(COS_TAIL, 1.0 / 16.0, 0.25);
const FORTYEIGHTH: (f64, f64) = (SIXTH.0 / 8.0, SIXTH.1 / 8.0);

#[inline(always)]
fn horner<const N: usize>(c: &[f64; N], u: f64) -> f64 {
    let mut p = c[N - 1];
    for k in (0..N - 1).rev() {
        p = p.mul_add(u, c[k]);
    }
    p
}

/// The quaternion `[x, y, z, w] = [sin(θ/2) v/θ, cos(θ/2)]` of the rotation vector
/// `v` (θ = |v|), and whether `θ ≤ π`, the domain where it is computed here; outside
/// it (and for non-finite `v`) the result is meaningless and the caller takes the
/// core's `UnitQuaternion::from_rotvec`.
///
/// Branch-free, no square root, no division and no call: both `sin(h)/h` and `cos h`
/// (h = θ/2) are series in `u = h² = |v|²/4`, so a loop of this vectorizes.
/// - `|v|²` is taken with each square's rounding error recovered by FMA (the first
///   half of Ogita, Rump & Oishi's Dot2). The two sums' roundings are left: recovering
///   them too (TwoSum) took the error from 0.68 to 0.52 eps at random and from 0.87 to
///   0.65 near π, but cost 8 % of the time, and the kernel is compute-bound.
/// - The terms that matter, `1 − u/6` and `1 − u/2`, are formed as double-doubles
///   (Fast2Sum: `1 − u/2` is exact when it is not Fast2Sum's case, by Sterbenz). The
///   series tails beyond them (at most 0.05 and 0.24) take plain Horner rounding.
/// - The vector part is `fma(v, s_hi/2, v s_lo/2)`: each component is rounded once,
///   and the small product `v s_lo` adds an error of order 2⁻⁵⁸.
///
/// Measured per component (docs/accuracy.md): at most 0.58 eps (mpmath, 300 vectors)
/// and 0.91 eps (80-bit reference, 10⁵ vectors) for θ uniform in [0, π], 0.73 and 1.02
/// within 1e-3 of π, where the libm form `sin(θ/2)/θ · v` (scipy's) reaches 1.1 and 1.3,
/// 0.93 and 1.46. `tests/test_rotvec_kernel.py` holds it to 0.8 and 1.0 eps against
/// mpmath and to no worse than scipy on the same vectors.
#[inline(always)]
pub fn rotvec_quat(v: [f64; 3]) -> ([f64; 4], bool) {
    let [x, y, z] = v;
    // |v|² = w + w_lo, less the two sums' roundings (see above).
    let (px, py, pz) = (x * x, y * y, z * z);
    let (ex, ey, ez) = (x.mul_add(x, -px), y.mul_add(y, -py), z.mul_add(z, -pz));
    let w = (px + py) + pz;
    let w_lo = (ex + ey) + ez;
    let w2 = w * w;
    // sin(h)/(2h) = s_hi + s_lo, with its head 1/2 − w/48 a double-double.
    let a = w * FORTYEIGHTH.0;
    let a_lo = w.mul_add(FORTYEIGHTH.0, -a) + w.mul_add(FORTYEIGHTH.1, w_lo * FORTYEIGHTH.0);
    let s_hi = 0.5 - a; // a ≤ π²/48 < 1/2: Fast2Sum
    let s_lo = w2.mul_add(horner(&HALF_SINC_W, w), ((0.5 - s_hi) - a) - a_lo);
    // cos h = 1 − w/8 + w² Q(w/4)/16.
    let b = 0.125 * w;
    let c_hi = 1.0 - b;
    let c = c_hi + w2.mul_add(horner(&COS_W, w), ((1.0 - c_hi) - b) - 0.125 * w_lo);
    // v (s_hi + s_lo), rounded once by the FMA.
    let vec = |x: f64| x.mul_add(s_hi, x * s_lo);
    ([vec(x), vec(y), vec(z), c], w <= PI2)
}
