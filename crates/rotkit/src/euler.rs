//! Euler angles: the 12 axis sequences, each intrinsic or extrinsic (24 conventions),
//! and Davenport angles about any three axes with orthogonal neighbours.
//!
//! A sequence is three letters from `xyz`. Upper case is intrinsic (`"ZYX"` is
//! z-y'-x'', the notes' `R_{z'y'x'}`: turn about z, then about the new y, then the
//! newer x). Lower case is extrinsic (`"xyz"`: about the fixed x, then fixed y, then
//! fixed z). An intrinsic sequence equals the reversed extrinsic one with the
//! angles reversed: `ZYX(a, b, c) == xyz(c, b, a)`.
//!
//! Angles come back by the method of Bernardes & Viollet, "Quaternion to Euler
//! angles conversion: a direct, general and computationally efficient method",
//! PLoS ONE 17(11), 2022: the middle angle from `atan2` of two hypotenuses, never
//! `asin`/`acos`, so it stays accurate at the lock. rotkit arranges it so that one
//! formula (`euler_angles` and `angles_from_abcd`) serves a single rotation and the
//! vectorized batch kernel, with `crate::lanes::atan2` (0.7 ulp, no libm call):
//! - the half-angle sum and difference of the outer angles are one `atan2` each, of
//!   the products `(a + ib)(c ∓ id)` in Kahan's FMA forms, which puts them in (−π, π]
//!   with one rounding, where the difference of two `atan2`s and its wrap rounded three
//!   times (2.5 eps of error on random rotations; this gives 1.2);
//! - the middle angle is `2 atan2(√P, √Q)` taken by the double angle as
//!   `atan2(2√(PQ), Q − P)` (one square root where there were two), and for Tait–Bryan
//!   sequences `atan2 − π/2` is rounded once (`atan2_minus_half_pi`): 1.18 eps max on
//!   random rotations, where subtracting after the `atan2` gave 1.88 (scipy 2.26).

use crate::error::SequenceError;
use crate::lanes::{atan2, atan2_minus_half_pi, Lane};
use crate::so3::formulas::{cross, dot3};
use crate::{Error, Quaternion, Real, Result, UnitQuaternion};
use core::fmt;
use core::str::FromStr;
#[cfg(not(feature = "std"))]
#[allow(unused_imports)]
use num_traits::Float as _;

/// A parsed Euler sequence of 1 to 3 axes (0 = x, 1 = y, 2 = z), intrinsic or extrinsic.
///
/// # Example
/// ```
/// use rotkit::{EulerSeq, UnitQuaternion};
/// let seq: EulerSeq = "ZYX".parse()?; // the notes' z'y'x''
/// let q = UnitQuaternion::from_euler(seq, [68f64.to_radians(), 122f64.to_radians(), 248f64.to_radians()])?;
/// let [w, x, y, z] = q.to_wxyz();
/// assert!((w - 0.18071281).abs() < 1e-8 && (x - 0.60670195).abs() < 1e-8); // errata §10
/// assert!((y + 0.18071281).abs() < 1e-8 && (z + 0.75272738).abs() < 1e-8);
/// assert_eq!(seq.to_string(), "ZYX");
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerSeq {
    axes: [usize; 3],
    len: usize,
    intrinsic: bool,
}

/// How far (radians) the middle angle may be from 0 or π, in the sequence's
/// reduced form, before rotkit reports gimbal lock; scipy's threshold.
pub const GIMBAL_LOCK_TOL: f64 = 1e-7;

impl FromStr for EulerSeq {
    type Err = Error;
    /// [`EulerSeq::parse`].
    fn from_str(s: &str) -> Result<Self> {
        Self::parse(s)
    }
}

impl fmt::Display for EulerSeq {
    /// The letters, upper case for intrinsic sequences: `"ZYX"`, `"xyz"`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for &a in self.axes() {
            let c = [b'x', b'y', b'z'][a];
            let c = if self.intrinsic { c.to_ascii_uppercase() } else { c };
            fmt::Write::write_char(f, c as char)?;
        }
        Ok(())
    }
}

impl EulerSeq {
    /// Parses `"ZYX"`, `"xyz"`, `"XYX"`, ... Letters must be all upper or all lower case
    /// and no two neighbours may repeat. 1 to 3 letters (scipy's `from_euler` accepts
    /// fewer than 3); conversions *to* angles need 3.
    ///
    /// # Errors
    /// [`Error::BadSequence`] with the reason.
    ///
    /// ```
    /// use rotkit::EulerSeq;
    /// assert!(EulerSeq::parse("ZYX").unwrap().is_intrinsic());
    /// assert!(EulerSeq::parse("xyZ").is_err());
    /// assert!(EulerSeq::parse("XXY").is_err());
    /// ```
    pub fn parse(seq: &str) -> Result<Self> {
        let n = seq.chars().count();
        if n == 0 || n > 3 {
            return Err(SequenceError::Length(n).into());
        }
        let upper = seq.chars().all(|c| matches!(c, 'X' | 'Y' | 'Z'));
        let lower = seq.chars().all(|c| matches!(c, 'x' | 'y' | 'z'));
        if !(upper || lower) {
            return Err(SequenceError::Letters.into());
        }
        let mut axes = [0usize; 3];
        for (i, c) in seq.bytes().enumerate() {
            axes[i] = match c.to_ascii_lowercase() {
                b'x' => 0,
                b'y' => 1,
                _ => 2,
            };
            if i > 0 && axes[i] == axes[i - 1] {
                return Err(SequenceError::Repeated.into());
            }
        }
        Ok(Self { axes, len: n, intrinsic: upper })
    }

    /// True for upper-case (body-fixed, moving-axis) sequences.
    pub fn is_intrinsic(&self) -> bool {
        self.intrinsic
    }

    /// The number of axes, 1 to 3.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Never true: a sequence has at least one axis.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The axes in the order written (0 = x, 1 = y, 2 = z).
    pub fn axes(&self) -> &[usize] {
        &self.axes[..self.len]
    }

    /// Proper Euler (first axis = last, `"ZXZ"`) rather than Tait–Bryan (`"ZYX"`).
    pub fn is_proper(&self) -> bool {
        self.len == 3 && self.axes[0] == self.axes[2]
    }

    /// The rotation of these angles (radians, one per axis, in the order written).
    ///
    /// # Errors
    /// [`Error::BadSequence`] ([`SequenceError::AngleCount`]) when `angles` does not have
    /// one angle per axis; [`Error::NonFinite`] for a NaN or infinite angle.
    ///
    /// ```
    /// use rotkit::EulerSeq;
    /// let d = |x: f64| x.to_radians();
    /// let q = EulerSeq::parse("ZYX")?.to_rotation(&[d(68.0), d(122.0), d(248.0)])?.quaternion();
    /// assert!((q.w - 0.18071281).abs() < 1e-8 && (q.z + 0.75272738).abs() < 1e-8);
    /// assert!(EulerSeq::parse("ZYX")?.to_rotation(&[0.1, 0.2]).is_err());
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn to_rotation<T: Real>(&self, angles: &[T]) -> Result<UnitQuaternion<T>> {
        if angles.len() != self.len {
            return Err(SequenceError::AngleCount { axes: self.len, angles: angles.len() }.into());
        }
        if !angles.iter().all(|a| a.is_finite()) {
            return Err(Error::NonFinite { what: "angle" });
        }
        Ok(self.rotation_of(angles))
    }

    /// [`to_rotation`](Self::to_rotation) of `self.len()` finite angles.
    #[inline(always)]
    pub(crate) fn rotation_of<T: Real>(&self, angles: &[T]) -> UnitQuaternion<T> {
        let mut q = Quaternion::<f64>::one();
        for (n, &angle) in angles.iter().enumerate().take(self.len) {
            // Intrinsic: each turn is about the moving axes, so it multiplies on the right.
            q = times_elementary(q, self.axes[n], angle.widen(), self.intrinsic);
        }
        UnitQuaternion::new_unchecked(Quaternion::narrowed(q))
    }

    /// The angles of a rotation, in the order written, and whether the rotation is at
    /// gimbal lock (middle angle within [`GIMBAL_LOCK_TOL`] of its singular value).
    ///
    /// Ranges: Tait–Bryan `[−π, π] × [−π/2, π/2] × [−π, π]`, proper Euler
    /// `[−π, π] × [0, π] × [−π, π]`. At the lock only the sum (or difference) of the
    /// outer angles is defined; when the lock is exact to rounding, the third angle
    /// is set to 0. Near it, the general formula still gives angles that reproduce
    /// the rotation to full precision, so they are kept.
    ///
    /// # Errors
    /// [`Error::BadSequence`] for a sequence of fewer than 3 axes.
    pub fn from_rotation<T: Real>(&self, r: UnitQuaternion<T>) -> Result<([T; 3], bool)> {
        if self.len != 3 {
            return Err(SequenceError::NotThreeAxes(self.len).into());
        }
        let plan = EulerPlan::new(T::eps().widen(), !self.is_proper());
        let (a, locked) = self.with_kernel(One { q: r.quaternion().wide(), plan });
        Ok((a.map(T::narrow), locked))
    }

    /// The extrinsic axes `(i, j)` and the kind (`sym`: proper Euler) of a 3-axis
    /// sequence, and whether the angles come back in extrinsic order.
    fn shape(&self) -> (usize, usize, bool, bool) {
        let ax = self.axes;
        // Work in the extrinsic order; intrinsic is its reverse.
        let (i, j, k) = if self.intrinsic { (ax[2], ax[1], ax[0]) } else { (ax[0], ax[1], ax[2]) };
        (i, j, i == k, !self.intrinsic)
    }

    /// `f.run::<I, J, SYM, EXT>()` for this 3-axis sequence: the one place a sequence
    /// becomes the constants of [`euler_angles`] (12 axis pairs × 2 angle orders).
    pub(crate) fn with_kernel<F: ForSeq>(&self, f: F) -> F::Out {
        macro_rules! by_order {
            ($i:literal, $j:literal, $sym:literal, $ext:expr) => {
                if $ext {
                    f.run::<$i, $j, $sym, true>()
                } else {
                    f.run::<$i, $j, $sym, false>()
                }
            };
        }
        let (i, j, sym, ext) = self.shape();
        match (i, j, sym) {
            (0, 1, false) => by_order!(0, 1, false, ext),
            (0, 2, false) => by_order!(0, 2, false, ext),
            (1, 0, false) => by_order!(1, 0, false, ext),
            (1, 2, false) => by_order!(1, 2, false, ext),
            (2, 0, false) => by_order!(2, 0, false, ext),
            (2, 1, false) => by_order!(2, 1, false, ext),
            (0, 1, true) => by_order!(0, 1, true, ext),
            (0, 2, true) => by_order!(0, 2, true, ext),
            (1, 0, true) => by_order!(1, 0, true, ext),
            (1, 2, true) => by_order!(1, 2, true, ext),
            (2, 0, true) => by_order!(2, 0, true, ext),
            _ => by_order!(2, 1, true, ext),
        }
    }
}

/// Something to run for a sequence, with its constants as const parameters
/// ([`EulerSeq::with_kernel`]): `I`, `J` the first two extrinsic axes, `SYM` proper
/// Euler, `EXT` the angles returned in extrinsic order.
pub(crate) trait ForSeq {
    type Out;
    fn run<const I: usize, const J: usize, const SYM: bool, const EXT: bool>(self) -> Self::Out;
}

/// One rotation's angles, for [`EulerSeq::from_rotation`].
struct One {
    q: Quaternion<f64>,
    plan: EulerPlan,
}

impl ForSeq for One {
    type Out = ([f64; 3], bool);
    fn run<const I: usize, const J: usize, const SYM: bool, const EXT: bool>(self) -> ([f64; 3], bool) {
        crate::lanes::fused(
            #[inline(always)]
            || euler_angles::<f64, I, J, SYM, EXT>(self.q, &self.plan),
        )
    }
}

/// # Euler angles
impl<T: Real> UnitQuaternion<T> {
    /// The rotation of Euler angles in radians, in the order `seq` writes them.
    ///
    /// # Errors
    /// [`Error::BadSequence`] if `seq` has fewer than 3 axes ([`EulerSeq::to_rotation`]
    /// takes those), [`Error::NonFinite`] for a NaN or infinite angle.
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let q = UnitQuaternion::from_euler("xyz".parse()?, [0.0, 0.0, std::f64::consts::FRAC_PI_2])?;
    /// let v = q * [1.0, 0.0, 0.0]; // x turned a quarter about z is y
    /// assert!(v[0].abs() < 1e-15 && (v[1] - 1.0).abs() < 1e-15);
    /// # Ok::<(), rotkit::Error>(())
    /// ```
    pub fn from_euler(seq: EulerSeq, angles: [T; 3]) -> Result<Self> {
        seq.to_rotation(&angles)
    }

    /// The Euler angles of `seq`, in the order it writes them (see
    /// [`EulerSeq::from_rotation`] for the ranges and the gimbal lock, which
    /// [`to_euler_with_lock`](Self::to_euler_with_lock) also reports).
    ///
    /// # Errors
    /// [`Error::BadSequence`] if `seq` has fewer than 3 axes.
    pub fn to_euler(self, seq: EulerSeq) -> Result<[T; 3]> {
        Ok(seq.from_rotation(self)?.0)
    }

    /// [`to_euler`](Self::to_euler), and whether the rotation is at gimbal lock.
    ///
    /// # Errors
    /// [`Error::BadSequence`] if `seq` has fewer than 3 axes.
    pub fn to_euler_with_lock(self, seq: EulerSeq) -> Result<([T; 3], bool)> {
        seq.from_rotation(self)
    }
}

/// The two gimbal-lock bands for data of precision `data_eps` computed in f64:
/// `(exact, tol)`. Within `exact` of the lock the third angle is set to 0 (see
/// [`angles_from_abcd`] for why); within `tol` the rotation is reported as locked.
/// `tol` is never below `exact`: in f32, 8 eps (9.5e-7) exceeds 1e-7, and a rotation
/// whose third angle is zeroed must also be reported as locked.
#[inline(always)]
fn lock_bands(data_eps: f64) -> (f64, f64) {
    let exact = (2.0 * f64::EPSILON).max(GIMBAL_LOCK_TOL.min(data_eps));
    let tol = GIMBAL_LOCK_TOL.max(8.0 * data_eps.max(f64::EPSILON));
    (exact, tol)
}

/// The per-call constants of the angle formula.
#[derive(Clone, Copy, Debug)]
pub(crate) struct EulerPlan {
    /// Within this of the lock, the third angle is set to 0.
    exact: f64,
    /// The middle `atan2` at or below `lock_lo`, or at or above `lock_hi`, is reported as
    /// locked: within `tol` of either end of its range ([0, π], or [−π/2, π/2] for the
    /// Tait–Bryan form that subtracts π/2 inside the `atan2`).
    lock_lo: f64,
    lock_hi: f64,
}

impl EulerPlan {
    /// The plan for data of precision `data_eps`; `half_pi_less`: the middle `atan2` is
    /// taken less π/2 (Tait–Bryan sequences).
    pub(crate) fn new(data_eps: f64, half_pi_less: bool) -> Self {
        let (exact, tol) = lock_bands(data_eps);
        let half = if half_pi_less { core::f64::consts::FRAC_PI_2 } else { 0.0 };
        EulerPlan { exact, lock_lo: tol - half, lock_hi: (core::f64::consts::PI - half) - tol }
    }
}

/// `a b − c d` with one rounding plus an ulp (Kahan's algorithm with an FMA).
#[inline(always)]
fn diff_prod<L: Lane>(a: L, b: L, c: L, d: L) -> L {
    let w = c * d;
    let e = (-c).mul_add(d, w);
    a.mul_add(b, -w) + e
}

/// `a b + c d`, as [`diff_prod`].
#[inline(always)]
fn sum_prod<L: Lane>(a: L, b: L, c: L, d: L) -> L {
    let w = c * d;
    let e = c.mul_add(d, -w);
    a.mul_add(b, w) + e
}

/// `q e` (`right`) or `e q`, `e = cos(angle/2) + sin(angle/2) e_k` the elementary
/// rotation about axis `k` (0 = x, 1 = y, 2 = z): the Hamilton product with the zero
/// terms of `e` left out. With `(i, j)` the axes after `k` in cyclic order and
/// `σ = ±1` for right or left, `v × e_k = (v_j, −v_i)` in `(i, j)` gives
/// `w' = c w − s v_k`, `v'_k = c v_k + s w`, `v'_i = c v_i + σ s v_j`,
/// `v'_j = c v_j − σ s v_i`: two products per component where the general product has
/// four, and plain ones (a fused multiply-add is a libm call on the default x86-64
/// target, and from_euler has no lane kernel).
#[inline(always)]
fn times_elementary(q: Quaternion<f64>, k: usize, angle: f64, right: bool) -> Quaternion<f64> {
    let (s, c) = (angle * 0.5).sin_cos();
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let v = [q.x, q.y, q.z];
    let sigma_s = if right { s } else { -s };
    let mut out = [0.0; 3];
    out[k] = c * v[k] + s * q.w;
    out[i] = c * v[i] + sigma_s * v[j];
    out[j] = c * v[j] - sigma_s * v[i];
    Quaternion::from_scalar_vector(c * q.w - s * v[k], out)
}

/// Bernardes & Viollet's permuted components `(a, b, c, d)` of the rotation `q` for the
/// extrinsic axes `I`, `J`, `3 − I − J` (`SYM`: the first axis repeated), and whether the
/// last extrinsic angle changes sign (an anticyclic Tait–Bryan permutation).
#[inline(always)]
fn permuted<L: Lane, const I: usize, const J: usize, const SYM: bool>(q: Quaternion<L>) -> ([L; 4], bool) {
    let k = 3 - I - J;
    let v = [q.x, q.y, q.z];
    let w = q.w;
    // The sign of the permutation (I, J, k): +1 for cyclic.
    let cyclic = (I + 1) % 3 == J;
    let vk = if cyclic { v[k] } else { -v[k] };
    let abcd = if SYM { [w, v[I], v[J], vk] } else { [w - v[J], v[I] + vk, v[J] + w, vk - v[I]] };
    (abcd, !SYM && !cyclic)
}

/// The Euler angles of the rotation `q` (any non-zero norm: the formula is invariant
/// under scaling, so float32 data are used as read) for the extrinsic axes `I`, `J`,
/// `3 − I − J` (`SYM`: the first axis repeated), in extrinsic order if `EXT`, and a
/// mask of the lanes at gimbal lock: [`permuted`], then [`angles_from_abcd`].
#[inline(always)]
pub(crate) fn euler_angles<L: Lane, const I: usize, const J: usize, const SYM: bool, const EXT: bool>(
    q: Quaternion<L>,
    p: &EulerPlan,
) -> ([L; 3], L::Mask) {
    let ([a, b, c, d], negate_last) = permuted::<L, I, J, SYM>(q);
    let mid = if SYM { Middle::Plain } else { Middle::LessHalfPi };
    angles_from_abcd::<L, EXT>(a, b, c, d, negate_last, mid, p)
}

/// [`euler_angles`] of `G` vectors of rotations at once, in three passes: the `atan2`
/// arguments of all, then each of the three `atan2`s of all, then the angles. The
/// operations and so the bits of each lane are those of [`euler_angles`]; the order is
/// for the processor. Written as one pass, each vector's chain (a square root, then a
/// division and a polynomial of a dozen dependent steps per `atan2`) is longer than the
/// out-of-order window can see past, and the kernel waits on it; in passes, consecutive
/// `atan2`s are independent and overlap (as_euler ZYX, one thread, in cache: 21 →
/// 13 ns per rotation; the hand-written kernel this replaced took 12).
#[cfg(feature = "std")]
#[inline(always)]
pub(crate) fn euler_angles_staged<L: Lane, const I: usize, const J: usize, const SYM: bool, const EXT: bool, const G: usize>(
    q: &[Quaternion<L>; G],
    p: &EulerPlan,
    out: &mut [[L; 3]; G],
) -> L::Mask {
    let mid = if SYM { Middle::Plain } else { Middle::LessHalfPi };
    let ([a, b, c, d], negate_last) = permuted::<L, I, J, SYM>(q[0]);
    let mut args = [atan2_args(a, b, c, d, p); G];
    for j in 1..G {
        let ([a, b, c, d], _) = permuted::<L, I, J, SYM>(q[j]);
        args[j] = atan2_args(a, b, c, d, p);
    }
    let zero = a.splat(0.0);
    let mut t = [[zero; 3]; G];
    for j in 0..G {
        t[j][0] = middle_atan2(&args[j], mid);
    }
    for j in 0..G {
        t[j][1] = atan2(args[j].y1, args[j].x1);
    }
    for j in 0..G {
        t[j][2] = atan2(args[j].y2, args[j].x2);
    }
    let mut flag = zero.none();
    for j in 0..G {
        let (angles, locked) = finish::<L, EXT>(&args[j], t[j], negate_last, mid, p);
        out[j] = angles;
        flag = flag | locked;
    }
    flag
}

/// How [`angles_from_abcd`] forms the middle angle from its `atan2` in [0, π].
#[derive(Clone, Copy)]
enum Middle {
    /// As it is (proper Euler sequences: λ = 0).
    Plain,
    /// Less π/2, rounded once (Tait–Bryan sequences: λ = π/2).
    LessHalfPi,
    /// Less λ (Davenport axes whose first and last make the angle λ).
    Less(f64),
}

/// The arguments of the three `atan2`s of [`angles_from_abcd`] and its exact-lock masks.
#[derive(Clone, Copy)]
struct Atan2Args<L: Lane> {
    ym: L,
    xm: L,
    y1: L,
    x1: L,
    y2: L,
    x2: L,
    at0: L::Mask,
    at_pi: L::Mask,
}

/// Step 1 of [`angles_from_abcd`]: the `atan2` arguments.
#[inline(always)]
fn atan2_args<L: Lane>(a: L, b: L, c: L, d: L, p: &EulerPlan) -> Atan2Args<L> {
    // mid = 2 atan2(√P, √Q) with P = c² + d², Q = a² + b², by the double angle as
    // atan2(2√(PQ), Q − P): one square root where there were two (they held the divider
    // for most of the kernel), and Q − P fused so that it cancels exactly.
    let (pp, qq) = (c.mul_add(c, d * d), a.mul_add(a, b * b));
    let (ym, xm) = (a.splat(2.0) * (pp * qq).sqrt(), a.mul_add(a, b.mul_add(b, -pp)));
    // mid ≤ exact, and π − mid ≤ exact, read off P and Q (tan(e/2) = e/2 to 1e-15
    // relative for e ≤ 1e-7) so that the outer angles need not wait for mid.
    let h2 = a.splat(0.25 * p.exact * p.exact);
    let (at0, at_pi) = (pp.le(h2 * qq), qq.le(h2 * pp));
    // The outer angles arg (a + ib)(c − id) and arg (a + ib)(c + id), or at the lock the
    // one angle it defines.
    let y1 = L::select(at0, b, L::select(at_pi, d, diff_prod(b, c, a, d)));
    let x1 = L::select(at0, a, L::select(at_pi, c, sum_prod(a, c, b, d)));
    Atan2Args { ym, xm, y1, x1, y2: sum_prod(a, d, b, c), x2: diff_prod(a, c, b, d), at0, at_pi }
}

/// Step 2 of [`angles_from_abcd`] for the middle angle: its `atan2` in [0, π] (less
/// π/2, rounded once, for Tait–Bryan sequences).
#[inline(always)]
fn middle_atan2<L: Lane>(g: &Atan2Args<L>, mid: Middle) -> L {
    match mid {
        Middle::LessHalfPi => atan2_minus_half_pi(g.ym, g.xm),
        _ => crate::lanes::atan2_nonneg(g.ym, g.xm),
    }
}

/// Step 3 of [`angles_from_abcd`]: the angles from the `atan2`s `t`.
#[inline(always)]
fn finish<L: Lane, const EXT: bool>(g: &Atan2Args<L>, t: [L; 3], negate_last: bool, mid: Middle, p: &EulerPlan) -> ([L; 3], L::Mask) {
    let [t0, t1, t2] = t;
    let (at0, at_lock) = (g.at0, g.at0 | g.at_pi);
    // `t0` is the middle angle (less π/2 for Tait–Bryan), locked within `tol` of either
    // end of its range.
    let locked = t0.le(t0.splat(p.lock_lo)) | t0.splat(p.lock_hi).le(t0);
    let middle = match mid {
        Middle::Less(lambda) => t0 - t0.splat(lambda),
        _ => t0,
    };
    // At the lock: 2 arg(a + ib) near 0, 2 arg(c + id) near π, into [−π, π]. Only these
    // doubled angles can leave the range, by one turn at most.
    let total = t1 + t1;
    let (pi, two_pi) = (t0.splat(core::f64::consts::PI), t0.splat(2.0 * core::f64::consts::PI));
    let total = L::select(pi.lt(total), total - two_pi, L::select(total.lt(-pi), total + two_pi, total));
    let zero = t0.splat(0.0);
    let (first, last) = if EXT {
        // The third angle written is the extrinsic `last`.
        (L::select(at_lock, total.neg_if(!at0), t1), L::select(at_lock, zero, t2))
    } else {
        // Written in reverse: the third angle written is the extrinsic `first`.
        (L::select(at_lock, zero, t1), L::select(at_lock, total, t2))
    };
    let last = if negate_last { -last } else { last };
    (if EXT { [first, middle, last] } else { [last, middle, first] }, locked)
}

/// Bernardes & Viollet's general step, branch-free, with the lock handled by selects:
/// [`atan2_args`], the three `atan2`s, then [`finish`].
///
/// `(a, b, c, d)` are the permuted components; `negate_last` flips the sign of the last
/// extrinsic angle (an anticyclic Tait–Bryan permutation); `mid` how the middle angle is
/// formed. The `atan2`s are the middle angle and the outer angles `arg (a + ib)(c − id)`
/// and `arg (a + ib)(c + id)`. Exactly at the lock only the sum (near 0: `2 arg(a + ib)`)
/// or the difference (near π: `2 arg(c + id)`) of the outer angles is defined, and the
/// first pair is replaced by it, the third angle (in the order written) becoming 0.
///
/// Zeroing it costs about the distance to the lock in the quaternion; keeping two outer
/// angles that nearly cancel costs their rounding, up to an ulp of π between them.
/// Computing in the data's own precision the crossover band is one ulp of π (2 eps); for
/// float32 data computed in f64 it is about one float32 eps, and the band is 1e-7 (0.84
/// float32 eps, scipy's lock tolerance), with which rotkit and scipy agree in every
/// sequence over 25 000 small-angle rotations each.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn angles_from_abcd<L: Lane, const EXT: bool>(a: L, b: L, c: L, d: L, negate_last: bool, mid: Middle, p: &EulerPlan) -> ([L; 3], L::Mask) {
    let g = atan2_args(a, b, c, d, p);
    let t = [middle_atan2(&g, mid), atan2(g.y1, g.x1), atan2(g.y2, g.x2)];
    finish::<L, EXT>(&g, t, negate_last, mid, p)
}

/// Davenport angles: the rotation by `angles` about `axes[0]`, `axes[1]`, `axes[2]`
/// (unit vectors, in the order written), intrinsic or extrinsic.
pub fn davenport_to_rotation<T: Real>(axes: &[[T; 3]; 3], intrinsic: bool, angles: &[T; 3]) -> UnitQuaternion<T> {
    let mut q = Quaternion::<f64>::one();
    for n in 0..3 {
        let e = crate::so3::axis_angle(axes[n].map(T::widen), angles[n].widen());
        q = if intrinsic { q * e } else { e * q };
    }
    UnitQuaternion::new_unchecked(Quaternion::narrowed(q))
}

/// Checks Davenport axes: finite, non-zero, and each orthogonal to the next. Returns them
/// normalized (in f64, rounded once; the norm without overflow or underflow).
///
/// # Errors
/// [`Error::NonFinite`], [`Error::ZeroNorm`] (an axis), or [`Error::AxesNotOrthogonal`]:
/// `|aᵢ · aᵢ₊₁| ≥ 1e-7` for the normalized axes (scipy's tolerance, but at least 16 eps
/// of `T`: float32 axes orthogonal to rounding have dots near 1e-7).
pub fn davenport_axes<T: Real>(axes: &[[T; 3]; 3]) -> Result<[[T; 3]; 3]> {
    davenport_frame(axes)
}

/// [`davenport_axes`] of 1 to 3 axes (scipy's `from_davenport` takes fewer than three),
/// completed to three: each missing axis is a unit vector orthogonal to the one before
/// (its cross product with the coordinate axis where that one is smallest), about which
/// the missing angle, 0, turns nothing.
///
/// # Errors
/// As [`davenport_axes`]; [`Error::TooFew`] for no axes (more than 3 are ignored by the
/// type: `N` is at most what the caller passes).
pub fn davenport_frame<T: Real, const N: usize>(axes: &[[T; 3]; N]) -> Result<[[T; 3]; 3]> {
    if N == 0 || N > 3 {
        return Err(Error::TooFew { what: "Davenport axes (1 to 3)", min: 1, got: N });
    }
    let mut out = [[0.0f64; 3]; 3];
    for (o, a) in out.iter_mut().zip(axes) {
        if !a.iter().all(|c| c.is_finite()) {
            return Err(Error::NonFinite { what: "axis" });
        }
        let a = a.map(T::widen);
        let n = crate::scalar::norm3(a[0], a[1], a[2]);
        if n == 0.0 {
            return Err(Error::ZeroNorm { what: "axis" });
        }
        *o = a.map(|c| c / n);
    }
    let tol = 1e-7f64.max(16.0 * T::eps().widen());
    for i in 0..N - 1 {
        if dot3(out[i], out[i + 1]).abs() >= tol {
            return Err(Error::AxesNotOrthogonal { first: i, second: i + 1 });
        }
    }
    for i in N..3 {
        let v = out[i - 1];
        let k = if v[0].abs() <= v[1].abs() && v[0].abs() <= v[2].abs() {
            0
        } else if v[1].abs() <= v[2].abs() {
            1
        } else {
            2
        };
        let mut e = [0.0; 3];
        e[k] = 1.0;
        let c = cross(v, e);
        let n = crate::scalar::norm3(c[0], c[1], c[2]);
        out[i] = c.map(|x| x / n);
    }
    Ok(out.map(|a| a.map(T::narrow)))
}

/// The Davenport angles of a rotation about unit `axes` (consecutive ones orthogonal):
/// Bernardes & Viollet's general method, with `λ` the angle from the first to the last
/// axis, through the same step (`angles_from_abcd`) as the Euler sequences.
pub fn rotation_to_davenport<T: Real>(r: UnitQuaternion<T>, axes: &[[T; 3]; 3], intrinsic: bool) -> ([T; 3], bool) {
    let axes = axes.map(|a| a.map(T::widen));
    let (n1, mut n2, n3) = if intrinsic { (axes[2], axes[1], axes[0]) } else { (axes[0], axes[1], axes[2]) };
    let mut nc = cross(n1, n2);
    let mut lamb = dot3(n3, nc).atan2(dot3(n3, n1));
    // Use the set of angles that matches the Euler convention: λ ≥ 0.
    let flipped = lamb < 0.0;
    if flipped {
        n2 = n2.map(|c| -c);
        nc = nc.map(|c| -c);
        lamb = -lamb;
    }
    let ql = crate::so3::axis_angle(n2, lamb);
    let qt = crate::so3::formulas::compose_compensated(ql, crate::so3::formulas::read_stored::<T, f64>(r.quaternion().wide()));
    let v = [qt.x, qt.y, qt.z];
    let (a, b, c, d) = (qt.w, dot3(v, n1), dot3(v, n2), dot3(v, nc));
    let plan = EulerPlan::new(T::eps().widen(), false);
    let (mut ang, locked) = if intrinsic {
        angles_from_abcd::<f64, false>(a, b, c, d, false, Middle::Less(lamb), &plan)
    } else {
        angles_from_abcd::<f64, true>(a, b, c, d, false, Middle::Less(lamb), &plan)
    };
    if flipped {
        ang[1] = -ang[1];
    }
    (ang.map(T::narrow), locked)
}
