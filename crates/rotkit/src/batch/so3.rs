//! Batch kernels for 3D rotations, stored as unit quaternions `[x, y, z, w]` (scalar
//! last, scipy's order) per row. Matrices are row-major `[T; 9]`.
//!
//! Each kernel is the core's formula for one rotation, the same function the scalar
//! API calls ([`UnitQuaternion`]'s methods): rows widened to f64
//! where read and rounded once where written ([`Real::widen`]). The hot ones are
//! kernels (`dispatch::Kernel`) that run on the SIMD backend ([`super::dispatch`]); the rest loop over
//! the scalar method. Either way a row's result has the same bits as the scalar method
//! applied to it, on every backend (`tests/backends.rs`).

use super::dispatch::{self, Arg, Kernel, Storage, GROUP};
use super::{chunks_at, find_first, lanes, map, none, try_map, zip_map};
use crate::euler::{self, EulerPlan, ForSeq};
use crate::lanes::Lane;
use crate::so3::formulas::{canonical, compose_stored, mat_vec, near_unit, read_stored, rotate_stored, to_matrix as matrix_of};
use crate::so3::{pow_series, slerp_series};
use crate::{Error, EulerSeq, Quaternion, Real, UnitQuaternion};
use core::marker::PhantomData;
use core::sync::atomic::{AtomicBool, Ordering};

type Q<T> = [T; 4];
type V<T> = [T; 3];
type M<T> = [T; 9];
type Fail = (usize, Error);

/// A stored row as a quaternion of lanes.
#[inline(always)]
fn xyzw<L: Copy>(a: [L; 4]) -> Quaternion<L> {
    Quaternion::from_xyzw(a)
}

/// A stored rotation as the scalar methods see it.
#[inline(always)]
fn unit<T: Real>(a: &Q<T>) -> UnitQuaternion<T> {
    UnitQuaternion::new_unchecked(Quaternion::from_xyzw(*a))
}

/// Whether a row has a NaN or inf.
#[inline(always)]
pub(super) fn not_finite<T: Real, const K: usize>(row: &[T; K]) -> bool {
    !row.iter().all(|c| c.is_finite())
}

/// The first row with a NaN or inf, as a kernel error: a read-only pass (split over
/// the pool for long inputs), cheap next to the kernel, so that nothing is written for
/// bad input.
pub(super) fn first_non_finite<T: Real, const K: usize>(rows: &[[T; K]], what: &'static str) -> Result<(), Fail> {
    match find_first(rows, not_finite) {
        Some(i) => Err((i, Error::NonFinite { what })),
        None => Ok(()),
    }
}

// ------------------------------------------------------------------ quaternions in and out

/// A row given to [`from_quat`]: as `[x, y, z, w]`, widened, and whether it is kept as
/// given (float32 and `||q|² − 1| ≤ eps`, with a 2⁻⁸ margin).
#[inline(always)]
fn as_given<T: Real>(a: &Q<T>, scalar_first: bool) -> (Q<T>, Quaternion<f64>, bool) {
    let raw = if scalar_first { [a[1], a[2], a[3], a[0]] } else { *a };
    let u = Quaternion::from_xyzw(raw).wide();
    let band = T::eps().widen() * (1.0 + 1.0 / 256.0);
    let kept = T::NARROW && (u.norm2_lanes() - 1.0).abs() <= band;
    (raw, u, kept)
}

/// Normalizes quaternions given in `[x, y, z, w]` (or `[w, x, y, z]` when
/// `scalar_first`) into rotations; errors at the first zero or non-finite one.
///
/// A float32 quaternion that is already unit to float32 rounding is stored as given,
/// bit for bit. That is `||q|² − 1| ≤ eps` (with a 2⁻⁸ margin): a unit quaternion
/// rounded to float32 moves each component by at most `|qᵢ| eps/2`, so its `|q|²` by at
/// most `eps`, and every one of them is kept. Normalizing and rounding it again would
/// move the rotation it stands for by up to half an ulp per component, and every reader
/// would inherit that (as_matrix measured 0.71 eps against scipy's 0.25). Stored, it is
/// made unit to O(eps²) by the Newton step of every float32 read, so a float32 result
/// is computed from the exact rotation given and rounded once, as scipy's (which keeps
/// float64). `as_quat` returns the normalized quaternion instead, which is what scipy
/// returns ([`from_quat_and_normalized`]). f64 stores the normalized value.
pub fn from_quat<T: Real>(q: &[Q<T>], scalar_first: bool, out: &mut [Q<T>]) -> Result<(), Fail> {
    // A flagged chunk holds a zero or non-finite row: its first one.
    let bad = |a: &Q<T>| as_given(a, scalar_first).1.check("quaternion").err();
    let first_bad = |s: usize, o: &mut [Q<T>]| q[s..s + o.len()].iter().position(|a| bad(a).is_some()).map(|k| s + k);
    let flagged = if scalar_first {
        lanes(&FromQuat::<T, true>(PhantomData), (q, none(), none()), out, first_bad)
    } else {
        lanes(&FromQuat::<T, false>(PhantomData), (q, none(), none()), out, first_bad)
    };
    match flagged {
        Some(i) => Err((i, bad(&q[i]).expect("a flagged row is zero or non-finite"))),
        None => Ok(()),
    }
}

/// [`UnitQuaternion::try_new`] of a row given as `[x, y, z, w]` (`[w, x, y, z]` if
/// `SF`), or the row itself where [`as_given`] keeps it; flags the zero and non-finite
/// rows. The scalar path (`try_new`) and this one share `normalize_lanes`, so a row
/// has the same bits on every backend.
struct FromQuat<T, const SF: bool>(PhantomData<T>);

impl<T: Real, const SF: bool> Kernel<4, 0, 0, 4> for FromQuat<T, SF> {
    const UNROLL: usize = 2;
    #[inline(always)]
    fn eval<L: Lane>(&self, given: [L; 4], _: [L; 0], _: [L; 0]) -> ([L; 4], L::Mask) {
        let u = if SF { Quaternion::from_wxyz(given) } else { xyzw(given) };
        let zero = u.w.splat(0.0);
        // A sum of |·| is 0 only for zeros.
        let finite = u.w.is_finite() & u.x.is_finite() & u.y.is_finite() & u.z.is_finite();
        let is_zero = (u.w.abs() + u.x.abs() + u.y.abs() + u.z.abs()).eq(zero);
        let n = crate::quaternion::normalize_lanes(u);
        let out = if T::NARROW {
            let band = u.w.splat(T::eps().widen() * (1.0 + 1.0 / 256.0));
            let kept = (u.norm2_lanes() - u.w.splat(1.0)).abs().le(band);
            Quaternion {
                w: L::select(kept, u.w, n.w),
                x: L::select(kept, u.x, n.x),
                y: L::select(kept, u.y, n.y),
                z: L::select(kept, u.z, n.z),
            }
        } else {
            n
        };
        (out.to_xyzw(), !finite | is_zero)
    }
}

/// The normalized quaternions of the rows [`from_quat`] kept as given: two Newton
/// steps in f64 (off by O(δ⁴), 1e-28, where a square root and a division round to
/// 1e-16), no square root or division, so it vectorizes. Other rows are copied from
/// what [`from_quat`] stored (inputs: the rows as given, scalar first if `SF`, and the
/// stored ones).
struct Normalized<T, const SF: bool>(PhantomData<T>);

impl<T: Real, const SF: bool> Kernel<4, 4, 0, 4> for Normalized<T, SF> {
    #[inline(always)]
    fn eval<L: Lane>(&self, given: [L; 4], stored: [L; 4], _: [L; 0]) -> ([L; 4], L::Mask) {
        let u = if SF { Quaternion::from_wxyz(given) } else { xyzw(given) };
        let band = u.w.splat(T::eps().widen() * (1.0 + 1.0 / 256.0));
        let kept = (u.norm2_lanes() - u.w.splat(1.0)).abs().le(band);
        let m = near_unit(near_unit(u)).to_xyzw();
        let pick = [
            L::select(kept, m[0], stored[0]),
            L::select(kept, m[1], stored[1]),
            L::select(kept, m[2], stored[2]),
            L::select(kept, m[3], stored[3]),
        ];
        (pick, u.w.none())
    }
}

/// [`from_quat`] into `out`, and the normalized quaternions (rounded once) into
/// `normalized` in a second parallel pass that compares the two: returns whether any
/// row differs (only float32 rows kept as given can). For the bindings, which keep the
/// normalized rows for `as_quat` only when they differ.
pub fn from_quat_and_normalized<T: Real>(q: &[Q<T>], scalar_first: bool, out: &mut [Q<T>], normalized: &mut [Q<T>]) -> Result<bool, Fail> {
    assert_eq!(normalized.len(), out.len(), "from_quat_and_normalized: output lengths differ");
    from_quat(q, scalar_first, out)?;
    if !T::NARROW {
        normalized.copy_from_slice(out);
        return Ok(false);
    }
    let differs = AtomicBool::new(false);
    let stored = &*out;
    chunks_at(normalized, |o, s| {
        let len = o.len();
        let (given, kept) = (Arg::Each(q).at(s, len), Arg::Each(stored).at(s, len));
        if scalar_first {
            dispatch::run(&Normalized::<T, true>(PhantomData), given, kept, Arg::All([]), o);
        } else {
            dispatch::run(&Normalized::<T, false>(PhantomData), given, kept, Arg::All([]), o);
        }
        if o.iter().zip(&stored[s..s + len]).any(|(n, s)| n != s) {
            differs.store(true, Ordering::Relaxed);
        }
    });
    Ok(differs.into_inner())
}

/// The stored quaternions, optionally canonical (`w ≥ 0`) and/or scalar first.
pub fn to_quat<T: Real>(q: &[Q<T>], canonical: bool, scalar_first: bool, out: &mut [Q<T>]) {
    map(q, out, |a| {
        // Sign flips and reordering only: no arithmetic, nothing to widen.
        let u = if canonical { unit(a).canonical() } else { unit(a) };
        if scalar_first {
            u.to_wxyz()
        } else {
            u.to_xyzw()
        }
    });
}

// ------------------------------------------------------------------ composition and inverse

/// `a b` of rotations stored with precision `T` (`formulas::compose_stored`).
struct Compose<T>(PhantomData<T>);

impl<T: Real> Kernel<4, 4, 0, 4> for Compose<T> {
    const UNROLL: usize = 2;
    #[inline(always)]
    fn eval<L: Lane>(&self, a: [L; 4], b: [L; 4], _: [L; 0]) -> ([L; 4], L::Mask) {
        (compose_stored::<T, L>(xyzw(a), xyzw(b)).to_xyzw(), a[0].none())
    }
}

/// Compositions `a[i] * b[i]` (first `b`, then `a`), broadcasting length 1: float64 by
/// the compensated product (0.62 eps max against mpmath, scipy 1.08), float32 by the
/// product in f64 with the Newton factor of the operands' norms, rounded once (half an
/// ulp, as scipy). What `UnitQuaternion * UnitQuaternion` computes.
pub fn compose<T: Storage>(a: &[Q<T>], b: &[Q<T>], out: &mut [Q<T>]) {
    lanes(&Compose::<T>(PhantomData), (a, b, none()), out, super::ignore);
}

/// Inverses (conjugates).
pub fn inverse<T: Real>(q: &[Q<T>], out: &mut [Q<T>]) {
    map(q, out, |a| [-a[0], -a[1], -a[2], a[3]]);
}

// ------------------------------------------------------------------ turning vectors

/// `q v q*` (or `q* v q`: the same rotation as `−q*`, so only `w` flips sign) of a
/// rotation stored with precision `T`, flagging results that are not finite.
struct Apply<T, const INV: bool>(PhantomData<T>);

impl<T: Real, const INV: bool> Kernel<4, 3, 0, 3> for Apply<T, INV> {
    #[inline(always)]
    fn eval<L: Lane>(&self, q: [L; 4], v: [L; 3], _: [L; 0]) -> ([L; 3], L::Mask) {
        let mut q = xyzw(q);
        if INV {
            q.w = -q.w;
        }
        let r = rotate_stored::<T, L>(q, v);
        (r, not_representable::<T, L>(r))
    }
}

/// `M v` for one matrix `M` (f64, the rotation's) and many vectors stored with
/// precision `T`, flagging results that are not finite in `T`.
struct ByMatrix<T>([[f64; 3]; 3], PhantomData<T>);

impl<T: Real> Kernel<3, 0, 0, 3> for ByMatrix<T> {
    #[inline(always)]
    fn eval<L: Lane>(&self, v: [L; 3], _: [L; 0], _: [L; 0]) -> ([L; 3], L::Mask) {
        let (k, x) = (self.0, v[0]);
        let m = [
            [x.splat(k[0][0]), x.splat(k[0][1]), x.splat(k[0][2])],
            [x.splat(k[1][0]), x.splat(k[1][1]), x.splat(k[1][2])],
            [x.splat(k[2][0]), x.splat(k[2][1]), x.splat(k[2][2])],
        ];
        let r = mat_vec(&m, v);
        (r, not_representable::<T, L>(r))
    }
}

/// Lanes where a vector computed in f64 is not finite once rounded to `T`: NaN, or a
/// component at or past [`Real::INF_FROM`] (a float32 vector near `f32::MAX`, turned,
/// can round past it although the f64 value is finite; cargo fuzz found it).
#[inline(always)]
pub(super) fn not_representable<T: Real, L: Lane>(r: [L; 3]) -> L::Mask {
    let lim = r[0].splat(T::INF_FROM);
    !(r[0].abs().lt(lim) & r[1].abs().lt(lim) & r[2].abs().lt(lim))
}

/// Vectors turned by the rotations (or by their inverses), broadcasting length 1:
/// [`UnitQuaternion::rotate`] per row. One rotation for many vectors builds its matrix
/// once (in f64) and turns each vector by it.
///
/// Errors at the first vector with a NaN or inf (turning it would give a NaN vector
/// that looks like a result), or whose turned vector overflows (|v| near the float
/// maximum). The check is of the results, chunk by chunk while they are in cache: a
/// separate pass over the input cost a third more memory traffic. On error `out` is
/// partly written; [`check_vectors`] checks first, for callers that must not write
/// anything (`out=`).
pub fn apply<T: Storage>(q: &[Q<T>], v: &[V<T>], inverse: bool, out: &mut [V<T>]) -> Result<(), Fail> {
    let bad = |s: usize, o: &mut [V<T>]| o.iter().position(not_finite).map(|j| s + j);
    let hit = if q.len() == 1 && v.len() != 1 {
        let u = unit(&q[0]);
        let m = (if inverse { u.inverse() } else { u }).quaternion().wide();
        let m = matrix_of(read_stored::<T, f64>(m));
        lanes(&ByMatrix::<T>(m, PhantomData), (v, none(), none()), out, bad)
    } else if inverse {
        lanes(&Apply::<T, true>(PhantomData), (q, v, none()), out, bad)
    } else {
        lanes(&Apply::<T, false>(PhantomData), (q, v, none()), out, bad)
    };
    match hit {
        None => Ok(()),
        Some(i) => {
            let vi = if v.len() == 1 { 0 } else { i };
            if not_finite(&v[vi]) {
                Err((vi, Error::NonFinite { what: "vector" }))
            } else {
                Err((vi, Error::Overflow { what: "the turned vector" }))
            }
        }
    }
}

/// Errors at the first vector with a NaN or inf, reading only.
pub fn check_vectors<T: Real>(v: &[V<T>]) -> Result<(), Fail> {
    first_non_finite(v, "vector")
}

// ------------------------------------------------------------------ matrices

/// The matrix of a rotation stored with precision `T`.
struct ToMatrix<T>(PhantomData<T>);

impl<T: Real> Kernel<4, 0, 0, 9> for ToMatrix<T> {
    #[inline(always)]
    fn eval<L: Lane>(&self, q: [L; 4], _: [L; 0], _: [L; 0]) -> ([L; 9], L::Mask) {
        let m = matrix_of(read_stored::<T, L>(xyzw(q)));
        ([m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]], q[0].none())
    }
}

/// Rotation matrices ([`UnitQuaternion::to_matrix`]).
pub fn to_matrix<T: Storage>(q: &[Q<T>], out: &mut [M<T>]) {
    lanes(&ToMatrix::<T>(PhantomData), (q, none(), none()), out, super::ignore);
}

/// From matrices: orthogonal ones read directly, others projected first; errors at
/// the first reflection, singular or non-finite matrix ([`UnitQuaternion::try_from_matrix`]).
pub fn from_matrix<T: Real>(m: &[M<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    try_map(m, out, |m| {
        let m = [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]];
        Ok(UnitQuaternion::try_from_matrix(&m)?.to_xyzw())
    })
}

// ------------------------------------------------------------------ rotation vectors and MRPs

/// The series of `so3::rotvec::from_rotvec_series`, flagging vectors beyond π.
struct FromRotvec;

impl Kernel<3, 0, 0, 4> for FromRotvec {
    const UNROLL: usize = 2;
    #[inline(always)]
    fn eval<L: Lane>(&self, v: [L; 3], _: [L; 0], _: [L; 0]) -> ([L; 4], L::Mask) {
        let (q, outside) = crate::so3::rotvec::from_rotvec_series(v);
        (q.to_xyzw(), outside)
    }
}

/// From rotation vectors (radians): [`UnitQuaternion::from_rotvec`] per row.
///
/// Angles up to π, nearly all of them in practice, take the vectorized series; the
/// rest are redone in their chunk by the scalar method, which reduces the angle with
/// libm's `sin`/`cos`. Errors at the first non-finite vector, before writing anything
/// that could be read as a result.
pub fn from_rotvec<T: Storage>(v: &[V<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    let bad = AtomicBool::new(false);
    lanes(&FromRotvec, (v, none(), none()), out, |s, o| {
        for (k, slot) in o.iter_mut().enumerate() {
            let x = &v[s + k];
            if not_finite(x) {
                bad.store(true, Ordering::Relaxed);
            } else if crate::so3::rotvec::outside_rotvec_series(x.map(T::widen)) {
                *slot = UnitQuaternion::exp_rotvec(*x).to_xyzw();
            }
        }
        None
    });
    if bad.into_inner() {
        first_non_finite(v, "rotation vector")?;
    }
    Ok(())
}

/// `so3::rotvec::to_rotvec_lanes` of a rotation stored with precision `T`.
struct ToRotvec<T>(PhantomData<T>);

impl<T: Real> Kernel<4, 0, 0, 3> for ToRotvec<T> {
    const UNROLL: usize = 2;
    #[inline(always)]
    fn eval<L: Lane>(&self, q: [L; 4], _: [L; 0], _: [L; 0]) -> ([L; 3], L::Mask) {
        (crate::so3::rotvec::to_rotvec_lanes(read_stored::<T, L>(xyzw(q))).0, q[0].none())
    }
}

/// To rotation vectors ([`UnitQuaternion::to_rotvec`]).
pub fn to_rotvec<T: Storage>(q: &[Q<T>], out: &mut [V<T>]) {
    lanes(&ToRotvec::<T>(PhantomData), (q, none(), none()), out, super::ignore);
}

/// From modified Rodrigues parameters. Errors at the first non-finite triple, before
/// writing anything.
pub fn from_mrp<T: Real>(p: &[V<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    first_non_finite(p, "MRP")?;
    map(p, out, |p| UnitQuaternion::from_mrp_finite(*p).to_xyzw());
    Ok(())
}

/// To modified Rodrigues parameters.
pub fn to_mrp<T: Real>(q: &[Q<T>], out: &mut [V<T>]) {
    map(q, out, |a| unit(a).to_mrp());
}

// ------------------------------------------------------------------ Euler and Davenport angles

/// From Euler angles; `angles` holds `seq.len()` angles per rotation, flat.
/// Errors at the first rotation with a non-finite angle, before writing anything.
pub fn from_euler<T: Real>(seq: &EulerSeq, angles: &[T], out: &mut [Q<T>]) -> Result<(), Fail> {
    if let Some(i) = find_first(angles, |a| !a.is_finite()) {
        return Err((i / seq.len(), Error::NonFinite { what: "angle" }));
    }
    match seq.len() {
        1 => map(angles.as_chunks::<1>().0, out, |a| seq.rotation_of(a).to_xyzw()),
        2 => map(angles.as_chunks::<2>().0, out, |a| seq.rotation_of(a).to_xyzw()),
        _ => map(angles.as_chunks::<3>().0, out, |a| seq.rotation_of(a).to_xyzw()),
    }
    Ok(())
}

/// The Euler angles of one sequence's constants, flagging rotations at gimbal lock.
struct Euler<const I: usize, const J: usize, const SYM: bool, const EXT: bool>(EulerPlan);

impl<const I: usize, const J: usize, const SYM: bool, const EXT: bool> Kernel<4, 0, 0, 3> for Euler<I, J, SYM, EXT> {
    #[inline(always)]
    fn eval<L: Lane>(&self, q: [L; 4], _: [L; 0], _: [L; 0]) -> ([L; 3], L::Mask) {
        euler::euler_angles::<L, I, J, SYM, EXT>(xyzw(q), &self.0)
    }
    const STAGED: bool = true;
    #[inline(always)]
    fn eval_group<L: Lane>(&self, q: &[[L; 4]; GROUP], _: &[[L; 0]; GROUP], _: &[[L; 0]; GROUP], out: &mut [[L; 3]; GROUP]) -> L::Mask {
        let mut qs = [xyzw(q[0]); GROUP];
        for j in 1..GROUP {
            qs[j] = xyzw(q[j]);
        }
        euler::euler_angles_staged::<L, I, J, SYM, EXT, GROUP>(&qs, &self.0, out)
    }
}

/// A batch conversion to Euler angles, run by [`EulerSeq::with_kernel`].
struct ToEuler<'a, T> {
    q: &'a [Q<T>],
    out: &'a mut [V<T>],
    plan: EulerPlan,
}

impl<T: Storage> ForSeq for ToEuler<'_, T> {
    type Out = bool;
    fn run<const I: usize, const J: usize, const SYM: bool, const EXT: bool>(self) -> bool {
        let locked = AtomicBool::new(false);
        lanes(&Euler::<I, J, SYM, EXT>(self.plan), (self.q, none(), none()), self.out, |_, _| {
            locked.store(true, Ordering::Relaxed);
            None
        });
        locked.into_inner()
    }
}

/// To Euler angles of a 3-axis sequence ([`EulerSeq::from_rotation`]: Bernardes &
/// Viollet's method, vectorized). Returns whether any rotation was at gimbal lock.
///
/// # Errors
/// [`Error::BadSequence`] for a sequence of fewer than 3 axes.
pub fn to_euler<T: Storage>(seq: &EulerSeq, q: &[Q<T>], out: &mut [V<T>]) -> Result<bool, Error> {
    if seq.len() != 3 {
        return Err(crate::error::SequenceError::NotThreeAxes(seq.len()).into());
    }
    let plan = EulerPlan::new(T::eps().widen(), !seq.is_proper());
    Ok(seq.with_kernel(ToEuler { q, out, plan }))
}

/// From Davenport angles about `axes` (unit, consecutive orthogonal), broadcasting length 1.
pub fn from_davenport<T: Real>(axes: &[[V<T>; 3]], intrinsic: bool, angles: &[V<T>], out: &mut [Q<T>]) {
    zip_map(axes, angles, out, |ax, an| euler::davenport_to_rotation(ax, intrinsic, an).to_xyzw());
}

/// To Davenport angles, broadcasting length 1. Returns whether any was at gimbal lock.
pub fn to_davenport<T: Real>(axes: &[[V<T>; 3]], intrinsic: bool, q: &[Q<T>], out: &mut [V<T>]) -> bool {
    let locked = AtomicBool::new(false);
    zip_map(axes, q, out, |ax, a| {
        let (ang, lock) = euler::rotation_to_davenport(unit(a), ax, intrinsic);
        if lock {
            locked.store(true, Ordering::Relaxed);
        }
        ang
    });
    locked.into_inner()
}

/// Normalized Davenport axes, `N` (1 to 3) per row completed to three, or the first row
/// that is not a valid set ([`euler::davenport_frame`]).
pub fn davenport_axes<T: Real, const N: usize>(axes: &[[V<T>; N]], out: &mut [[V<T>; 3]]) -> Result<(), Fail> {
    try_map(axes, out, euler::davenport_frame)
}

// ------------------------------------------------------------------ distance and interpolation

/// Rotation angles in [0, π].
pub fn magnitude<T: Real>(q: &[Q<T>], out: &mut [T]) {
    map(q, out, |a| unit(a).magnitude());
}

/// Geodesic angles between `a[i]` and `b[i]`, broadcasting length 1.
pub fn angle_to<T: Real>(a: &[Q<T>], b: &[Q<T>], out: &mut [T]) {
    zip_map(a, b, out, |a, b| unit(a).angle_to(unit(b)));
}

/// `q^t` of a rotation stored with precision `T`, in `[0, π]`'s arc.
struct Pow<T>(PhantomData<T>);

impl<T: Real> Kernel<4, 1, 0, 4> for Pow<T> {
    #[inline(always)]
    fn eval<L: Lane>(&self, q: [L; 4], t: [L; 1], _: [L; 0]) -> ([L; 4], L::Mask) {
        let q = read_stored::<T, L>(canonical(xyzw(q)));
        let (p, outside) = pow_series(q, t[0]);
        (p.to_xyzw(), outside)
    }
}

/// Powers `q[i]^t[i]`, broadcasting length 1 ([`UnitQuaternion::powf`]).
pub fn powf<T: Storage>(q: &[Q<T>], t: &[T], out: &mut [Q<T>]) {
    let n = out.len();
    let t = t.as_chunks::<1>().0;
    lanes(&Pow::<T>(PhantomData), (q, t, none()), out, |s, o| {
        for (k, slot) in o.iter_mut().enumerate() {
            let (a, t) = (&q[if q.len() == n { s + k } else { 0 }], t[if t.len() == n { s + k } else { 0 }][0]);
            *slot = unit(a).powf(t).to_xyzw();
        }
        None
    });
}

/// Slerp of rotations stored with precision `T`.
struct Slerp<T>(PhantomData<T>);

impl<T: Real> Kernel<4, 4, 1, 4> for Slerp<T> {
    const UNROLL: usize = 2;
    #[inline(always)]
    fn eval<L: Lane>(&self, a: [L; 4], b: [L; 4], t: [L; 1]) -> ([L; 4], L::Mask) {
        let (p, q) = (read_stored::<T, L>(xyzw(a)), read_stored::<T, L>(xyzw(b)));
        let (r, outside) = slerp_series(p, q, t[0]);
        (r.to_xyzw(), outside)
    }
}

/// Slerp from `a[i]` to `b[i]` at `t[i]`; each of the three may have length 1
/// ([`UnitQuaternion::slerp`]). The power by series, vectorized; where it leaves the
/// series' domain (`|t|` times the angle beyond π, which only `t` outside [−1, 1]
/// reaches) or `t` is not finite, the row is redone by the scalar method.
pub fn slerp<T: Storage>(a: &[Q<T>], b: &[Q<T>], t: &[T], out: &mut [Q<T>]) {
    let n = out.len();
    let t = t.as_chunks::<1>().0;
    let at = |s: &[Q<T>], i: usize| unit(&s[if s.len() == n { i } else { 0 }]);
    lanes(&Slerp::<T>(PhantomData), (a, b, t), out, |s, o| {
        for (k, slot) in o.iter_mut().enumerate() {
            let i = s + k;
            *slot = at(a, i).slerp(at(b, i), t[if t.len() == n { i } else { 0 }][0]).to_xyzw();
        }
        None
    });
}

/// Nlerp, broadcasting like [`slerp`].
pub fn nlerp<T: Real>(a: &[Q<T>], b: &[Q<T>], t: &[T], out: &mut [Q<T>]) {
    let n = out.len();
    let at = |s: &[Q<T>], i: usize| unit(&s[if s.len() == n { i } else { 0 }]);
    chunks_at(out, |o, s| {
        for (k, slot) in o.iter_mut().enumerate() {
            let i = s + k;
            *slot = at(a, i).nlerp(at(b, i), t[if t.len() == n { i } else { 0 }]).to_xyzw();
        }
    });
}
