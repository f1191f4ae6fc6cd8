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
//! `asin`/`acos`, so it stays accurate at the lock.

use crate::scalar::norm3;
use crate::so3::{cross, dot3};
use crate::{Error, Quaternion, Real, Result, UnitQuaternion};

/// A parsed Euler sequence of 1 to 3 axes (0 = x, 1 = y, 2 = z).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EulerSeq {
    axes: [usize; 3],
    len: usize,
    intrinsic: bool,
}

/// How far (radians) the middle angle may be from 0 or π, in the sequence's
/// reduced form, before rotkit reports gimbal lock; scipy's threshold.
pub const GIMBAL_LOCK_TOL: f64 = 1e-7;

impl EulerSeq {
    /// Parses `"ZYX"`, `"xyz"`, `"XYX"`, ... Letters must be all upper or all lower case
    /// and no two neighbours may repeat. 1 to 3 letters (scipy's `from_euler` accepts
    /// fewer than 3); conversions *to* angles need 3.
    ///
    /// ```
    /// use rotkit::EulerSeq;
    /// assert!(EulerSeq::parse("ZYX").unwrap().is_intrinsic());
    /// assert!(EulerSeq::parse("xyZ").is_err());
    /// assert!(EulerSeq::parse("XXY").is_err());
    /// ```
    pub fn parse(seq: &str) -> Result<Self> {
        let bad = |why: &str| {
            Error::BadSequence(format!(
                "seq must be 1 to 3 letters from 'xyz' (extrinsic) or 'XYZ' (intrinsic), not mixed, \
                 with no letter repeated next to itself; got {seq:?} ({why})"
            ))
        };
        let chars: Vec<char> = seq.chars().collect();
        if chars.is_empty() || chars.len() > 3 {
            return Err(bad("wrong length"));
        }
        let upper = chars.iter().all(|c| matches!(c, 'X' | 'Y' | 'Z'));
        let lower = chars.iter().all(|c| matches!(c, 'x' | 'y' | 'z'));
        if !(upper || lower) {
            return Err(bad("unknown or mixed-case letters"));
        }
        let mut axes = [0usize; 3];
        for (i, c) in chars.iter().enumerate() {
            axes[i] = match c.to_ascii_lowercase() {
                'x' => 0,
                'y' => 1,
                _ => 2,
            };
            if i > 0 && axes[i] == axes[i - 1] {
                return Err(bad("consecutive axes repeat"));
            }
        }
        Ok(Self { axes, len: chars.len(), intrinsic: upper })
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

    /// The rotation of these angles (radians, in the order written).
    ///
    /// ```
    /// use rotkit::EulerSeq;
    /// let d = |x: f64| x.to_radians();
    /// let q = EulerSeq::parse("ZYX").unwrap().to_rotation(&[d(68.0), d(122.0), d(248.0)]).quaternion();
    /// assert!((q.w - 0.18071281).abs() < 1e-8 && (q.z + 0.75272738).abs() < 1e-8);
    /// ```
    #[inline(always)]
    pub fn to_rotation<T: Real>(&self, angles: &[T]) -> UnitQuaternion<T> {
        let mut q = Quaternion::one();
        for n in 0..self.len {
            let e = elementary(self.axes[n], angles[n]);
            // Intrinsic: each turn is about the moving axes, so it multiplies on the right.
            q = if self.intrinsic { q * e } else { e * q };
        }
        UnitQuaternion::new_unchecked(q)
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
    /// A sequence of fewer than 3 axes.
    pub fn from_rotation<T: Real>(&self, r: UnitQuaternion<T>) -> Result<([T; 3], bool)> {
        self.from_rotation_of(r, T::eps())
    }

    /// [`from_rotation`](Self::from_rotation) for a rotation read from data of precision
    /// `data_eps` but computed in `T` (the batch kernels compute float32 data in f64):
    /// the lock is reported within `max(1e-7, 8·data_eps)`, so float32 data exactly at
    /// the lock to their own rounding are reported as locked.
    pub fn from_rotation_of<T: Real>(&self, r: UnitQuaternion<T>, data_eps: T) -> Result<([T; 3], bool)> {
        if self.len != 3 {
            return Err(Error::BadSequence(format!(
                "seq must have 3 axes to convert a rotation to angles; got {} axes",
                self.len
            )));
        }
        let q = r.quaternion();
        let v = [q.x, q.y, q.z];
        // Work in the extrinsic order; intrinsic is its reverse.
        let (i, j, k0) = if self.intrinsic {
            (self.axes[2], self.axes[1], self.axes[0])
        } else {
            (self.axes[0], self.axes[1], self.axes[2])
        };
        let symmetric = i == k0;
        let k = if symmetric { 3 - i - j } else { k0 };
        // sign of the permutation (i, j, k): +1 for cyclic.
        let sign = if (i + 1) % 3 == j { T::one() } else { -T::one() };
        let (a, b, c, d) = if symmetric {
            (q.w, v[i], v[j], v[k] * sign)
        } else {
            (q.w - v[j], v[i] + v[k] * sign, v[j] + q.w, v[k] * sign - v[i])
        };
        let lamb = if symmetric { T::zero() } else { T::FRAC_PI_2() };
        Ok(angles_from_abcd(a, b, c, d, lamb, !self.intrinsic, if symmetric { T::one() } else { sign }, data_eps))
    }
}

/// The two gimbal-lock bands for data of precision `data_eps` computed in `T`:
/// `(exact, tol)`. Within `exact` of the lock the third angle is set to 0 (see
/// [`angles_from_abcd`] for why); within `tol` the rotation is reported as locked.
/// `tol` is never below `exact`: in f32, 8 eps (9.5e-7) exceeds 1e-7, and a rotation
/// whose third angle is zeroed must also be reported as locked.
#[inline(always)]
pub(crate) fn lock_bands<T: Real>(data_eps: T) -> (T, T) {
    let exact = (T::c(2.0) * T::eps()).max(T::c(GIMBAL_LOCK_TOL).min(data_eps));
    let tol = T::c(GIMBAL_LOCK_TOL).max(T::c(8.0) * data_eps.max(T::eps()));
    (exact, tol)
}

/// `a b − c d` with one rounding plus an ulp (Kahan's algorithm with an FMA).
#[inline(always)]
pub(crate) fn diff_prod<T: Real>(a: T, b: T, c: T, d: T) -> T {
    let w = c * d;
    let e = (-c).mul_add(d, w);
    a.mul_add(b, -w) + e
}

/// `a b + c d`, as [`diff_prod`].
#[inline(always)]
pub(crate) fn sum_prod<T: Real>(a: T, b: T, c: T, d: T) -> T {
    let w = c * d;
    let e = c.mul_add(d, -w);
    a.mul_add(b, w) + e
}

/// The elementary rotation by `angle` about axis `axis` (0 = x, 1 = y, 2 = z).
#[inline(always)]
fn elementary<T: Real>(axis: usize, angle: T) -> Quaternion<T> {
    let (s, c) = (angle * T::c(0.5)).sin_cos();
    let mut v = [T::zero(); 3];
    v[axis] = s;
    Quaternion::from_scalar_vector(c, v)
}

/// Bernardes & Viollet's general step. `(a, b, c, d)` are the permuted quaternion
/// components, `lamb` the angle between the first and last axes (π/2 for Tait–Bryan),
/// `extrinsic` the order the angles are returned in, `sign` the handedness of the
/// axis permutation, applied to the last extrinsic angle, `data_eps` the precision of
/// the data the rotation was read from (for the lock report).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn angles_from_abcd<T: Real>(a: T, b: T, c: T, d: T, lamb: T, extrinsic: bool, sign: T, data_eps: T) -> ([T; 3], bool) {
    let pi = T::PI();
    let two = T::c(2.0);
    // |a|, |b|, |c|, |d| ≤ 2 for a unit quaternion, so the plain square roots cannot
    // overflow, and they vectorize where `hypot` is a libm call.
    let mid = two * (c * c + d * d).sqrt().atan2((a * a + b * b).sqrt());
    let (exact, tol) = lock_bands(data_eps);
    let near0 = mid.abs() <= tol;
    let near_pi = (mid - pi).abs() <= tol;
    let locked = near0 || near_pi;
    // Exactly locked to rounding (`exact`): only the sum (near 0) or difference (near π)
    // of the outer angles is defined, so the third one (in the order written) becomes 0.
    // Zeroing it costs about the distance to the lock in the quaternion; keeping two
    // outer angles that nearly cancel costs their rounding to the data's precision, up
    // to an ulp of π between them. Computing in the data's own precision the band is one
    // ulp of π (2 eps): a wider one (8 eps was used) breaks the 4-eps round trip. For
    // float32 data computed in f64 the crossover is at about one float32 eps; the band is
    // 1e-7 (0.84 float32 eps, scipy's lock tolerance). With the f64 band, outer angles
    // near ±π that cancel to 3e-10 cost 1.0 float32 eps once rounded, against scipy's
    // 0.98–0.997 over 25 000 small-angle rotations per proper sequence; with 1e-7 the
    // two agree in every sequence.
    let (mut first, mut last);
    if mid.abs() <= exact || (mid - pi).abs() <= exact {
        // 2 arg(a + ib) near 0, 2 arg(c + id) near π, in [−2π, 2π].
        let total = if mid.abs() <= exact { two * b.atan2(a) } else { two * d.atan2(c) };
        if extrinsic {
            // written order = extrinsic order; the third written angle is `last`.
            first = if mid.abs() <= exact { total } else { -total };
            last = T::zero();
        } else {
            // written order reversed: the third written angle is the extrinsic `first`.
            first = T::zero();
            last = total;
        }
    } else {
        // The half-angle difference and sum, arg(a + ib) ∓ arg(c + id), each as one
        // `atan2` of the product (a + ib)(c ∓ id): in (−π, π] with a single rounding,
        // where the difference of two `atan2`s and its wrap rounded three times (2.5 eps
        // of error on random rotations; this gives 1.2). The products are Kahan's FMA
        // forms, exact to about an ulp.
        first = diff_prod(b, c, a, d).atan2(sum_prod(a, c, b, d));
        last = sum_prod(a, d, b, c).atan2(diff_prod(a, c, b, d));
    }
    last = last * sign;
    let mid = mid - lamb;
    // Into [−π, π]: only the doubled angles of the lock can leave it, by one turn at
    // most; an angle already in range is left untouched. (`(x + π) mod 2π − π`
    // rounded x to an ulp of π: 3.4 eps where this gives 2.5, over 2·10⁵ rotations.)
    let wrap = |x: T| {
        if x > pi {
            x - two * pi
        } else if x < -pi {
            x + two * pi
        } else {
            x
        }
    };
    first = wrap(first);
    last = wrap(last);
    let out = if extrinsic { [first, mid, last] } else { [last, mid, first] };
    (out, locked)
}

/// Davenport angles: the rotation by `angles` about `axes[0]`, `axes[1]`, `axes[2]`
/// (unit vectors, in the order written), intrinsic or extrinsic.
pub fn davenport_to_rotation<T: Real>(axes: &[[T; 3]; 3], intrinsic: bool, angles: &[T; 3]) -> UnitQuaternion<T> {
    let mut q = Quaternion::one();
    for n in 0..3 {
        let e = UnitQuaternion::from_axis_angle(axes[n], angles[n]).quaternion();
        q = if intrinsic { q * e } else { e * q };
    }
    UnitQuaternion::new_unchecked(q)
}

/// Checks Davenport axes: finite, non-zero, and each orthogonal to the next. Returns them normalized.
pub fn davenport_axes<T: Real>(axes: &[[T; 3]; 3]) -> Result<[[T; 3]; 3]> {
    let mut out = *axes;
    for a in out.iter_mut() {
        let n = norm3(a[0], a[1], a[2]);
        if !n.is_finite() || n == T::zero() {
            return Err(Error::Invalid("axes must be finite, non-zero vectors".into()));
        }
        for v in a.iter_mut() {
            *v = *v / n;
        }
    }
    // scipy's 1e-7, but at least a few ulps: f32 axes orthogonal to rounding have dots ~1e-7.
    let tol = T::c(1e-7).max(T::c(16.0) * T::eps());
    if dot3(out[0], out[1]).abs() >= tol || dot3(out[1], out[2]).abs() >= tol {
        return Err(Error::Invalid("Consecutive axes must be orthogonal.".into()));
    }
    Ok(out)
}

/// The Davenport angles of a rotation about unit `axes` (consecutive ones orthogonal):
/// Bernardes & Viollet's general method, with `λ` the angle from the first to the last axis.
pub fn rotation_to_davenport<T: Real>(r: UnitQuaternion<T>, axes: &[[T; 3]; 3], intrinsic: bool) -> ([T; 3], bool) {
    rotation_to_davenport_of(r, axes, intrinsic, T::eps())
}

/// [`rotation_to_davenport`] for data of precision `data_eps` computed in `T`
/// (see [`EulerSeq::from_rotation_of`]).
pub fn rotation_to_davenport_of<T: Real>(r: UnitQuaternion<T>, axes: &[[T; 3]; 3], intrinsic: bool, data_eps: T) -> ([T; 3], bool) {
    let (n1, mut n2, n3) = if intrinsic { (axes[2], axes[1], axes[0]) } else { (axes[0], axes[1], axes[2]) };
    let mut nc = cross(n1, n2);
    let mut lamb = dot3(n3, nc).atan2(dot3(n3, n1));
    // Use the set of angles that matches the Euler convention: λ ≥ 0.
    let flipped = lamb < T::zero();
    if flipped {
        n2 = [-n2[0], -n2[1], -n2[2]];
        nc = [-nc[0], -nc[1], -nc[2]];
        lamb = -lamb;
    }
    let ql = UnitQuaternion::from_axis_angle(n2, lamb);
    let qt = (ql * r).quaternion();
    let v = [qt.x, qt.y, qt.z];
    let (a, b, c, d) = (qt.w, dot3(v, n1), dot3(v, n2), dot3(v, nc));
    let (mut ang, locked) = angles_from_abcd(a, b, c, d, lamb, !intrinsic, T::one(), data_eps);
    if flipped {
        ang[1] = -ang[1];
    }
    (ang, locked)
}
