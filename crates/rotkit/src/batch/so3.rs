//! Batch kernels for 3D rotations, stored as unit quaternions `[x, y, z, w]`
//! (scalar last, scipy's order) per element. Matrices are row-major `[T; 9]`.
//!
//! Each element is widened to `T::Wide` (f64) on load, computed there and rounded
//! once on store: see [`Real::Wide`]. For f64 that is the identity.

use super::{find_first, map, map_check, try_map, zip_chunks, zip_map, zip_map_check};
use crate::euler::{davenport_to_rotation, diff_prod, rotation_to_davenport_of, sum_prod};
use crate::so3::mat_vec;
use crate::{Error, EulerSeq, Quaternion, Real, UnitQuaternion};
use std::sync::atomic::{AtomicBool, Ordering};

type Q<T> = [T; 4];
type V<T> = [T; 3];
type M<T> = [T; 9];
type Fail = (usize, Error);
type W<T> = <T as Real>::Wide;

/// A stored rotation, widened.
///
/// A float32 rotation is unit only to float32 rounding (`|q|² = 1 ± 1e-7`), and the
/// formulas that assume `|q| = 1` (the matrix, `q v q*`) would carry that error into
/// the result. One Newton step `(3 − |q|²)/2` in f64 makes it unit to 1e-14, so what is
/// read is the rotation the data stand for (as scipy, which normalizes in f64). For
/// f64 data the branch is false at compile time.
#[inline(always)]
fn r<T: Real>(a: &Q<T>) -> UnitQuaternion<W<T>> {
    let q = Quaternion::from_xyzw(a.map(T::widen));
    if T::eps().widen() > W::<T>::eps() {
        UnitQuaternion::from_near_unit(q)
    } else {
        UnitQuaternion::new_unchecked(q)
    }
}
/// A stored rotation widened as it is, without the Newton step of [`r`]: for
/// [`compose`], whose product takes that step anyway (`|ab|² = |a|²|b|²`).
#[inline(always)]
fn rw<T: Real>(a: &Q<T>) -> UnitQuaternion<W<T>> {
    UnitQuaternion::new_unchecked(Quaternion::from_xyzw(a.map(T::widen)))
}
/// A wide rotation, rounded for storage.
#[inline(always)]
fn o<T: Real>(u: UnitQuaternion<W<T>>) -> Q<T> {
    u.quaternion().to_xyzw().map(T::narrow)
}
#[inline(always)]
fn m3<T: Real>(m: &M<T>) -> [[W<T>; 3]; 3] {
    let m = m.map(T::widen);
    [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]]
}
#[inline(always)]
fn wv<T: Real>(v: &V<T>) -> V<W<T>> {
    v.map(T::widen)
}
#[inline(always)]
fn nv<T: Real>(v: V<W<T>>) -> V<T> {
    v.map(T::narrow)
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
/// made unit to O(eps²) by the Newton step of every float32 read ([`r`]), so a float32
/// result is computed from the exact rotation given and rounded once, as scipy's (which
/// keeps float64). `as_quat` returns the normalized quaternion instead, which is what
/// scipy returns ([`from_quat_and_normalized`]). f64 stores the normalized value.
pub fn from_quat<T: Real>(q: &[Q<T>], scalar_first: bool, out: &mut [Q<T>]) -> Result<(), Fail> {
    try_map(q, out, |a| {
        let (raw, u, kept) = as_given(a, scalar_first);
        u.check("quaternion")?;
        if kept {
            return Ok(raw);
        }
        Ok(o::<T>(UnitQuaternion::try_new(u)?))
    })
}

/// [`from_quat`] into `out`, and the normalized quaternions (rounded once) into
/// `normalized` in a second parallel pass that compares the two: returns whether any
/// row differs (only float32 rows kept as given can). For the bindings, which keep the
/// normalized rows for `as_quat` only when they differ.
///
/// `normalized` may be uninitialized: every entry is written (a zeroed buffer of
/// 10⁶ rows cost 2 ns per row to clear, as much as the pass).
pub fn from_quat_and_normalized<T: Real>(
    q: &[Q<T>],
    scalar_first: bool,
    out: &mut [Q<T>],
    normalized: &mut [core::mem::MaybeUninit<Q<T>>],
) -> Result<bool, Fail> {
    from_quat(q, scalar_first, out)?;
    let differs = AtomicBool::new(false);
    zip_chunks(q, &*out, normalized, |n, q, s| {
        #[cfg(target_arch = "x86_64")]
        let any = if super::simd::available() {
            // SAFETY: the CPU has AVX2 and FMA (checked above).
            unsafe { super::simd::normalized_loop(q, s, n, scalar_first) }
        } else {
            normalized_serial(q, s, n, scalar_first)
        };
        #[cfg(not(target_arch = "x86_64"))]
        let any = normalized_serial(q, s, n, scalar_first);
        if any {
            differs.store(true, Ordering::Relaxed);
        }
    });
    Ok(differs.into_inner())
}

/// The second pass of [`from_quat_and_normalized`] over a chunk: whether any row differs.
/// `inline(always)` so that it takes the features of the function it is compiled into.
#[inline(always)]
pub(super) fn normalized_serial<T: Real>(q: &[Q<T>], s: &[Q<T>], n: &mut [core::mem::MaybeUninit<Q<T>>], scalar_first: bool) -> bool {
    let mut any = false;
    for ((n, q), s) in n.iter_mut().zip(q).zip(s) {
        // A row further from unit was stored normalized by the first pass. One kept as
        // given (|q|² = 1 + δ, |δ| ≤ eps) is normalized by two Newton steps in f64 (off
        // by O(δ⁴), 1e-28, where a square root and a division round to 1e-16): no square
        // root or division, so the loop vectorizes.
        let (_, u, kept) = as_given(q, scalar_first);
        let m = o::<T>(UnitQuaternion::from_near_unit(UnitQuaternion::from_near_unit(u).quaternion()));
        let v = if kept { m } else { *s };
        n.write(v);
        any |= (v[0] != s[0]) | (v[1] != s[1]) | (v[2] != s[2]) | (v[3] != s[3]);
    }
    any
}

/// A row given to [`from_quat`]: as `[x, y, z, w]`, widened, and whether it is kept as
/// given (float32 and `||q|² − 1| ≤ eps`, with a 2⁻⁸ margin).
#[inline(always)]
fn as_given<T: Real>(a: &Q<T>, scalar_first: bool) -> (Q<T>, Quaternion<W<T>>, bool) {
    let raw = if scalar_first { [a[1], a[2], a[3], a[0]] } else { *a };
    let u = Quaternion::from_xyzw(raw.map(T::widen));
    let band = T::eps().widen() * W::<T>::c(1.0 + 1.0 / 256.0);
    let kept = T::eps().widen() > W::<T>::eps() && num_traits::Float::abs(u.norm2() - W::<T>::c(1.0)) <= band;
    (raw, u, kept)
}

/// The stored quaternions, optionally canonical (`w ≥ 0`) and/or scalar first.
pub fn to_quat<T: Real>(q: &[Q<T>], canonical: bool, scalar_first: bool, out: &mut [Q<T>]) {
    map(q, out, |a| {
        // Sign flips and reordering only: no arithmetic, nothing to widen.
        let u = UnitQuaternion::new_unchecked(Quaternion::from_xyzw(*a));
        let q = if canonical { u.canonical() } else { u }.quaternion();
        if scalar_first {
            q.to_wxyz()
        } else {
            q.to_xyzw()
        }
    });
}

/// Compositions `a[i] * b[i]` (first `b`, then `a`), broadcasting length 1.
///
/// float64 takes the compensated product of `UnitQuaternion * UnitQuaternion`
/// (0.62 eps max against mpmath, scipy 1.08). Widened like the other kernels, the
/// float32 product is computed in f64, made unit by the product's Newton step and
/// rounded once (half an ulp, as scipy). On a CPU with AVX2 both run vectorized
/// ([`super::simd`]): float32 four elements per register for equal lengths, float64 two
/// per register, also broadcasting.
/// Written as a loop of the element formula, the f64 arithmetic on interleaved rows
/// does not vectorize: float32 measured slower than float64, and the compensated
/// float64 product 1.6× slower than the plain one.
pub fn compose<T: Real>(a: &[Q<T>], b: &[Q<T>], out: &mut [Q<T>]) {
    #[cfg(target_arch = "x86_64")]
    if super::simd::available() {
        let n = out.len();
        if let (Some(a), Some(b), Some(o)) = (rows_as::<f32, _, 4>(a), rows_as::<f32, _, 4>(b), rows_as_mut::<f32, _, 4>(out)) {
            if a.len() == n && b.len() == n {
                // SAFETY: the CPU has AVX2 and FMA (checked above).
                super::zip_chunks(a, b, o, |o, a, b| unsafe { super::simd::compose(a, b, o) });
                return;
            }
        }
        if let (Some(a), Some(b), Some(o)) = (rows_as::<f64, _, 4>(a), rows_as::<f64, _, 4>(b), rows_as_mut::<f64, _, 4>(out)) {
            // SAFETY (each arm): the CPU has AVX2 and FMA (checked above); the kernel
            // takes operands of the output's length or of length 1.
            match (a.len() == n, b.len() == n) {
                (true, true) => super::zip_chunks(a, b, o, |o, a, b| unsafe { super::simd::compose_f64(a, b, o) }),
                (false, true) => super::map_chunks(b, o, |o, b| unsafe { super::simd::compose_f64(&a[..1], b, o) }),
                (true, false) => super::map_chunks(a, o, |o, a| unsafe { super::simd::compose_f64(a, &b[..1], o) }),
                (false, false) => unsafe { super::simd::compose_f64(&a[..1], &b[..1], o) },
            }
            return;
        }
    }
    zip_map(a, b, out, compose_one);
}

/// `s` as rows of `U` when `T` is `U` (a float type named at run time, for the kernels
/// written for one of them).
#[inline(always)]
fn rows_as<U: Real, T: Real, const K: usize>(s: &[[T; K]]) -> Option<&[[U; K]]> {
    // SAFETY: T is U.
    (core::any::TypeId::of::<T>() == core::any::TypeId::of::<U>()).then(|| unsafe { &*(s as *const [[T; K]] as *const [[U; K]]) })
}
#[inline(always)]
fn rows_as_mut<U: Real, T: Real, const K: usize>(s: &mut [[T; K]]) -> Option<&mut [[U; K]]> {
    // SAFETY: T is U.
    (core::any::TypeId::of::<T>() == core::any::TypeId::of::<U>()).then(|| unsafe { &mut *(s as *mut [[T; K]] as *mut [[U; K]]) })
}

/// One composition, as [`compose`] computes it: float64 by the compensated product of
/// `UnitQuaternion * UnitQuaternion`; float32 by the plain Hamilton product in f64 and
/// its Newton step, whose rounding errors (about 1e-16) are far below the float32
/// rounding that follows.
#[inline(always)]
fn compose_one<T: Real>(a: &Q<T>, b: &Q<T>) -> Q<T> {
    if T::eps().widen() > W::<T>::eps() {
        o::<T>(UnitQuaternion::from_near_unit(rw(a).quaternion() * rw(b).quaternion()))
    } else {
        o::<T>(rw(a) * rw(b))
    }
}

/// One vector turned, as [`apply`] computes it for equal lengths.
#[inline(always)]
fn apply_one<T: Real>(q: &Q<T>, v: &V<T>, inverse: bool) -> V<T> {
    if inverse {
        nv::<T>(r(q).inverse_rotate(wv(v)))
    } else {
        nv::<T>(r(q).rotate(wv(v)))
    }
}

/// Inverses (conjugates).
pub fn inverse<T: Real>(q: &[Q<T>], out: &mut [Q<T>]) {
    map(q, out, |a| [-a[0], -a[1], -a[2], a[3]]);
}

/// Vectors turned by the rotations (or by their inverses), broadcasting length 1.
///
/// Errors at the first vector with a NaN or inf (turning it would give a NaN vector
/// that looks like a result), or whose turned vector overflows (|v| near the float
/// maximum). The check is of the results, chunk by chunk while they are in cache
/// ([`map_check`]): a separate pass over the input cost a third more memory traffic.
/// On error `out` is partly written; [`check_vectors`] checks first, for callers that
/// must not write anything (`out=`).
///
/// Widened as [`compose`] is, with the same AVX2 build for equal lengths. One rotation
/// for many vectors builds its matrix once and turns each vector by it in f64.
pub fn apply<T: Real>(q: &[Q<T>], v: &[V<T>], inverse: bool, out: &mut [V<T>]) -> Result<(), Fail> {
    let bad = not_finite::<T, 3>;
    let hit = if q.len() == 1 && v.len() != 1 {
        // One rotation for many vectors: build its matrix once.
        let r0 = if inverse { r(&q[0]).inverse() } else { r(&q[0]) };
        let m = r0.to_matrix();
        map_check(v, out, |v| nv::<T>(mat_vec(&m, wv(v))), bad)
    } else if let Some(hit) = apply_simd(q, v, inverse, out) {
        hit
    } else {
        // Two loops, not one testing `inverse` per element (that measured 1.8× slower).
        if inverse {
            zip_map_check(q, v, out, |a, v| apply_one(a, v, true), bad)
        } else {
            zip_map_check(q, v, out, |a, v| apply_one(a, v, false), bad)
        }
    };
    match hit {
        None => Ok(()),
        Some(i) => {
            let vi = if v.len() == 1 { 0 } else { i };
            if v[vi].iter().all(|c| c.is_finite()) {
                Err((vi, Error::Invalid(format!(
                    "the turned vector (by rotation {i}) is not finite: the vector is too large to turn in this precision (|v| near the float maximum), or the rotation is not finite"
                ))))
            } else {
                Err((vi, Error::NonFinite { what: "vector" }))
            }
        }
    }
}

/// [`apply`] for equal lengths of float32 on a CPU with AVX2 ([`super::simd`]), with
/// the same in-cache check of the results; `None` where it does not apply.
fn apply_simd<T: Real>(q: &[Q<T>], v: &[V<T>], inverse: bool, out: &mut [V<T>]) -> Option<Option<usize>> {
    #[cfg(target_arch = "x86_64")]
    if q.len() == out.len() && v.len() == out.len() && super::simd::available() {
        if let (Some(q), Some(v), Some(o)) = (rows_as::<f32, _, 4>(q), rows_as::<f32, _, 3>(v), rows_as_mut::<f32, _, 3>(out)) {
            // SAFETY: the CPU has AVX2 and FMA (checked above).
            return Some(super::zip_check(q, v, o, |o, q, v| unsafe { super::simd::apply(q, v, inverse, o) }, not_finite::<f32, 3>));
        }
    }
    let _ = (q, v, inverse, out);
    None
}

/// Whether a row has a NaN or inf.
#[inline(always)]
fn not_finite<T: Real, const K: usize>(row: &[T; K]) -> bool {
    !row.iter().all(|c| c.is_finite())
}

/// Errors at the first vector with a NaN or inf, reading only.
pub fn check_vectors<T: Real>(v: &[V<T>]) -> Result<(), Fail> {
    first_non_finite(v, "vector")
}

/// Rotation matrices.
pub fn to_matrix<T: Real>(q: &[Q<T>], out: &mut [M<T>]) {
    map(q, out, |a| {
        let m = r(a).to_matrix();
        [m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]].map(T::narrow)
    });
}

/// From matrices: orthogonal ones read directly, others projected first; errors at
/// the first reflection, singular or non-finite matrix.
pub fn from_matrix<T: Real>(m: &[M<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    try_map(m, out, |m| UnitQuaternion::try_from_matrix_of(&m3(m), T::eps().widen()).map(o::<T>))
}

/// From rotation vectors (radians).
/// Errors at the first non-finite vector, before writing anything.
pub fn from_rotvec<T: Real<Wide = f64>>(v: &[V<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    // The finiteness check rides on the kernel's domain test (a non-finite vector is
    // outside it), so the input is read once; only then is the first one looked for.
    let bad = AtomicBool::new(false);
    super::map_chunks(v, out, |o, i| {
        if rotvec_loop::<T>(o, i) {
            bad.store(true, Ordering::Relaxed);
        }
    });
    if bad.into_inner() {
        first_non_finite(v, "rotation vector")?;
    }
    Ok(())
}

/// [`rotvec_serial`] over a chunk, compiled for AVX2 + FMA where the CPU has them.
fn rotvec_loop<T: Real<Wide = f64>>(out: &mut [Q<T>], v: &[V<T>]) -> bool {
    #[cfg(target_arch = "x86_64")]
    if super::simd::available() {
        // SAFETY: the CPU has AVX2 and FMA (checked above).
        return unsafe { super::simd::rotvec_loop::<T>(out, v) };
    }
    rotvec_serial::<T>(out, v)
}

/// The loop of [`rotvec_loop`] (`inline(always)`: it takes the features of the function
/// it is compiled into). Angles up to π, nearly all of them in practice, take the
/// branch-free series of [`vmath::rotvec_quat`](super::vmath::rotvec_quat); the rest
/// are redone afterwards by the core's `UnitQuaternion::from_rotvec`, which reduces
/// the angle with libm's `sin`/`cos`. Returns whether a vector was not finite (its
/// row is then left unwritten or meaningless: the caller reports an error).
#[inline(always)]
pub(super) fn rotvec_serial<T: Real<Wide = f64>>(out: &mut [Q<T>], v: &[V<T>]) -> bool {
    let mut far = false;
    for (o, v) in out.iter_mut().zip(v) {
        let (q, ok) = super::vmath::rotvec_quat(v.map(T::widen));
        *o = q.map(T::narrow);
        far |= !ok;
    }
    let mut bad = false;
    if far {
        for (slot, v) in out.iter_mut().zip(v) {
            if !super::vmath::rotvec_quat(v.map(T::widen)).1 {
                if not_finite(v) {
                    bad = true;
                } else {
                    *slot = o::<T>(UnitQuaternion::from_rotvec(wv(v)));
                }
            }
        }
    }
    bad
}

/// To rotation vectors.
pub fn to_rotvec<T: Real>(q: &[Q<T>], out: &mut [V<T>]) {
    map(q, out, |a| nv::<T>(r(a).to_rotvec()));
}

/// From modified Rodrigues parameters.
/// Errors at the first non-finite triple, before writing anything.
pub fn from_mrp<T: Real>(p: &[V<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    first_non_finite(p, "MRP")?;
    map(p, out, |p| o::<T>(UnitQuaternion::from_mrp(wv(p))));
    Ok(())
}

/// To modified Rodrigues parameters.
pub fn to_mrp<T: Real>(q: &[Q<T>], out: &mut [V<T>]) {
    map(q, out, |a| nv::<T>(r(a).to_mrp()));
}

/// From Euler angles; `angles` holds `seq.len()` angles per rotation, flat.
/// Errors at the first rotation with a non-finite angle, before writing anything.
pub fn from_euler<T: Real>(seq: &EulerSeq, angles: &[T], out: &mut [Q<T>]) -> Result<(), Fail> {
    if let Some(i) = find_first(angles, |a| !a.is_finite()) {
        return Err((i / seq.len(), Error::NonFinite { what: "angle triple" }));
    }
    match seq.len() {
        1 => map(angles.as_chunks::<1>().0, out, |a| o::<T>(seq.to_rotation(&a.map(T::widen)))),
        2 => map(angles.as_chunks::<2>().0, out, |a| o::<T>(seq.to_rotation(&a.map(T::widen)))),
        _ => map(angles.as_chunks::<3>().0, out, |a| o::<T>(seq.to_rotation(&a.map(T::widen)))),
    }
    Ok(())
}

/// To Euler angles of a 3-axis sequence. Returns whether any rotation was at gimbal lock.
///
/// Bernardes & Viollet's method (as [`EulerSeq::from_rotation`]), arranged for a loop
/// that vectorizes: the half-angle sum and difference of the outer angles are taken as
/// one `atan2` each of the products `(a + ib)(c ∓ id)` (Kahan's FMA forms, so the
/// arguments are exact to an ulp), which puts them in (−π, π] with no wrap and one
/// rounding; the `atan2` is [`super::vmath::atan2`] (about 0.5 ulp, no libm call). The
/// middle angle of a Tait–Bryan sequence is `atan2 − π/2` rounded once
/// ([`super::vmath::atan2_upper`], whose argument `y` is never negative). The
/// formula is invariant under scaling the quaternion, so float32 data are widened and
/// used as they are. On x86-64 with AVX2 the loop is compiled for AVX2 + FMA.
pub fn to_euler<T: Real<Wide = f64>>(seq: &EulerSeq, q: &[Q<T>], out: &mut [V<T>]) -> Result<bool, Error> {
    if seq.len() != 3 {
        return seq.from_rotation(UnitQuaternion::<T>::identity()).map(|_| false);
    }
    let ax = seq.axes();
    let intrinsic = seq.is_intrinsic();
    // The extrinsic order; intrinsic is its reverse.
    let (i, j, k0) = if intrinsic { (ax[2], ax[1], ax[0]) } else { (ax[0], ax[1], ax[2]) };
    let data_eps = T::eps().widen();
    let (exact, tol) = crate::euler::lock_bands(data_eps);
    let half = if i == k0 { 0.0 } else { core::f64::consts::FRAC_PI_2 };
    let plan = EulerPlan { exact, lock_lo: tol - half, lock_hi: (core::f64::consts::PI - half) - tol };
    let locked = AtomicBool::new(false);
    macro_rules! run {
        ($i:literal, $j:literal, $sym:literal, $ext:literal) => {
            super::map_chunks(q, out, |o, a| {
                if euler_loop::<T, $i, $j, $sym, $ext>(a, o, &plan) {
                    locked.store(true, Ordering::Relaxed);
                }
            })
        };
    }
    // The order of the angles is a parameter of the kernel too: a run-time choice cost
    // 3 % of its time (the selects it left in the loop).
    macro_rules! by_order {
        ($i:literal, $j:literal, $sym:literal) => {
            if intrinsic {
                run!($i, $j, $sym, false)
            } else {
                run!($i, $j, $sym, true)
            }
        };
    }
    match (i, j, i == k0) {
        (0, 1, false) => by_order!(0, 1, false),
        (0, 2, false) => by_order!(0, 2, false),
        (1, 0, false) => by_order!(1, 0, false),
        (1, 2, false) => by_order!(1, 2, false),
        (2, 0, false) => by_order!(2, 0, false),
        (2, 1, false) => by_order!(2, 1, false),
        (0, 1, true) => by_order!(0, 1, true),
        (0, 2, true) => by_order!(0, 2, true),
        (1, 0, true) => by_order!(1, 0, true),
        (1, 2, true) => by_order!(1, 2, true),
        (2, 0, true) => by_order!(2, 0, true),
        _ => by_order!(2, 1, true),
    }
    Ok(locked.into_inner())
}

/// The per-call constants of [`to_euler`]'s element formula.
#[derive(Clone, Copy)]
pub(super) struct EulerPlan {
    /// Within this of the lock, the third angle is set to 0.
    exact: f64,
    /// The middle angle at or below `lock_lo`, or at or above `lock_hi`, is reported as
    /// locked: within `tol` of either end of its range ([0, π], or [−π/2, π/2] for
    /// Tait–Bryan sequences).
    lock_lo: f64,
    lock_hi: f64,
}

/// [`euler_one`] over a chunk, compiled for AVX2 + FMA where the CPU has them.
fn euler_loop<T: Real<Wide = f64>, const I: usize, const J: usize, const SYM: bool, const EXT: bool>(q: &[Q<T>], out: &mut [V<T>], p: &EulerPlan) -> bool {
    #[cfg(target_arch = "x86_64")]
    if super::simd::available() {
        // SAFETY: the CPU has AVX2 and FMA (checked above).
        return unsafe { super::simd::euler_loop::<T, I, J, SYM, EXT>(q, out, p) };
    }
    euler_serial::<T, I, J, SYM, EXT>(q, out, p)
}

/// The loop of [`euler_loop`]; `inline(always)` so that it takes the features of the
/// function it is compiled into.
///
/// Three passes over blocks of [`EULER_BLOCK`] rotations: the `atan2` arguments of
/// each rotation ([`euler_args`]), the `atan2`s of the whole block in one loop, and the
/// angles ([`euler_angles`]). Fused into one loop the formula needs more than the 16
/// AVX2 registers, and the spills cost a fifth of its time.
#[inline(always)]
pub(super) fn euler_serial<T: Real<Wide = f64>, const I: usize, const J: usize, const SYM: bool, const EXT: bool>(
    q: &[Q<T>],
    out: &mut [V<T>],
    p: &EulerPlan,
) -> bool {
    use core::mem::MaybeUninit;
    const B: usize = EULER_BLOCK;
    let mut locked = false;
    // Left uninitialized (zeroing them cost a single call 0.1 µs): in each block, the
    // first pass writes entries 0..n of `y`, `x` and `lock`, the second reads those and
    // writes the same of `t`, and the third reads only those.
    let mut y = [[MaybeUninit::<f64>::uninit(); B]; 3];
    let mut x = [[MaybeUninit::<f64>::uninit(); B]; 3];
    let mut t = [[MaybeUninit::<f64>::uninit(); B]; 3];
    let mut lock = [MaybeUninit::<(bool, bool)>::uninit(); B];
    for (o, q) in out.chunks_mut(B).zip(q.chunks(B)) {
        let n = o.len();
        for (e, a) in q.iter().enumerate() {
            let (ys, xs, l) = euler_args::<I, J, SYM>(a.map(T::widen), p);
            for k in 0..3 {
                y[k][e].write(ys[k]);
                x[k][e].write(xs[k]);
            }
            lock[e].write(l);
        }
        // SAFETY (both loops): entry e < n was written by the first pass.
        for e in 0..n {
            t[0][e].write(super::vmath::atan2_upper(unsafe { y[0][e].assume_init() }, unsafe { x[0][e].assume_init() }, !SYM));
        }
        for k in 1..3 {
            for e in 0..n {
                t[k][e].write(super::vmath::atan2(unsafe { y[k][e].assume_init() }, unsafe { x[k][e].assume_init() }));
            }
        }
        for (e, o) in o.iter_mut().enumerate() {
            // SAFETY: entry e < n was written by the first two passes.
            let (ang, l) = unsafe { euler_angles::<I, J, SYM, EXT>([t[0][e].assume_init(), t[1][e].assume_init(), t[2][e].assume_init()], lock[e].assume_init(), p) };
            *o = ang.map(T::narrow);
            locked |= l;
        }
    }
    locked
}

/// Rotations per block of [`euler_serial`] (its buffers: 4.6 KiB on the stack); as fast
/// as 128 at N = 10⁶.
const EULER_BLOCK: usize = 64;

/// The `(y, x)` of the three `atan2`s that give the Euler angles of the rotation
/// `q = [x, y, z, w]` (of any non-zero norm) for the extrinsic axes `I`, `J`,
/// `3 − I − J` (`SYM`: the first axis repeated), and whether it is exactly at the lock
/// near 0 and near π. The `atan2`s are the middle angle and the outer angles
/// `arg (a + ib)(c − id)` and `arg (a + ib)(c + id)`. Exactly at the lock only the sum
/// (near 0: `2 arg(a + ib)`) or the difference (near π: `2 arg(c + id)`) of the outer
/// angles is defined, and the second pair is replaced by it. Branch-free; the steps and
/// bands are those of `euler::angles_from_abcd`.
#[inline(always)]
fn euler_args<const I: usize, const J: usize, const SYM: bool>(q: [f64; 4], p: &EulerPlan) -> ([f64; 3], [f64; 3], (bool, bool)) {
    let k = 3 - I - J;
    let v = [q[0], q[1], q[2]];
    let w = q[3];
    // The sign of the permutation (I, J, k): +1 for cyclic.
    let sign = if (I + 1) % 3 == J { 1.0 } else { -1.0 };
    let (a, b, c, d) = if SYM {
        (w, v[I], v[J], v[k] * sign)
    } else {
        (w - v[J], v[I] + v[k] * sign, v[J] + w, v[k] * sign - v[I])
    };
    // mid = 2 atan2(√P, √Q) with P = c² + d², Q = a² + b², taken by the double angle
    // as atan2(2√(PQ), Q − P): one square root where there were two (they held the
    // divider for most of this pass), and Q − P fused so that it cancels exactly.
    let (pp, qq) = (c.mul_add(c, d * d), a.mul_add(a, b * b));
    let (ym, xm) = (2.0 * (pp * qq).sqrt(), a.mul_add(a, b.mul_add(b, -pp)));
    // mid ≤ exact, and π − mid ≤ exact, read off P and Q (tan(e/2) = e/2 to 1e-15
    // relative for e ≤ 1e-7) so that the outer angles need not wait for mid.
    let h2 = 0.25 * p.exact * p.exact;
    let (at0, at_pi) = (pp <= h2 * qq, qq <= h2 * pp);
    let (y1, x1) = if at0 {
        (b, a)
    } else if at_pi {
        (d, c)
    } else {
        (diff_prod(b, c, a, d), sum_prod(a, c, b, d))
    };
    ([ym, y1, sum_prod(a, d, b, c)], [xm, x1, diff_prod(a, c, b, d)], (at0, at_pi))
}

/// The Euler angles from the `atan2`s `t` and the lock tests of [`euler_args`], and
/// whether the rotation is at gimbal lock.
#[inline(always)]
fn euler_angles<const I: usize, const J: usize, const SYM: bool, const EXT: bool>(t: [f64; 3], (at0, at_pi): (bool, bool), p: &EulerPlan) -> ([f64; 3], bool) {
    use core::f64::consts::PI;
    let sign = if (I + 1) % 3 == J { 1.0 } else { -1.0 };
    let mid = t[0];
    let total = 2.0 * t[1];
    let total = if total > PI {
        total - 2.0 * PI
    } else if total < -PI {
        total + 2.0 * PI
    } else {
        total
    };
    let (first, last) = match (at0 || at_pi, EXT) {
        (false, _) => (t[1], t[2]),
        (true, true) => (if at0 { total } else { -total }, 0.0),
        (true, false) => (0.0, total),
    };
    let last = if SYM { last } else { last * sign };
    // `mid` is the middle angle, in [0, π] (SYM) or [−π/2, π/2]: locked within `tol`
    // of either end.
    let locked = mid <= p.lock_lo || mid >= p.lock_hi;
    (if EXT { [first, mid, last] } else { [last, mid, first] }, locked)
}

/// From Davenport angles about `axes` (unit, consecutive orthogonal), broadcasting length 1.
pub fn from_davenport<T: Real>(axes: &[[V<T>; 3]], intrinsic: bool, angles: &[V<T>], out: &mut [Q<T>]) {
    zip_map(axes, angles, out, |ax, an| o::<T>(davenport_to_rotation(&ax.map(|a| wv(&a)), intrinsic, &wv(an))));
}

/// To Davenport angles, broadcasting length 1. Returns whether any was at gimbal lock.
pub fn to_davenport<T: Real>(axes: &[[V<T>; 3]], intrinsic: bool, q: &[Q<T>], out: &mut [V<T>]) -> bool {
    let locked = AtomicBool::new(false);
    let data_eps = T::eps().widen();
    zip_map(axes, q, out, |ax, a| {
        let (ang, lock) = rotation_to_davenport_of(r(a), &ax.map(|a| wv(&a)), intrinsic, data_eps);
        if lock {
            locked.store(true, Ordering::Relaxed);
        }
        nv::<T>(ang)
    });
    locked.into_inner()
}

/// Rotation angles in [0, π].
pub fn magnitude<T: Real>(q: &[Q<T>], out: &mut [T]) {
    map(q, out, |a| T::narrow(r(a).magnitude()));
}

/// Geodesic angles between `a[i]` and `b[i]`, broadcasting length 1.
pub fn angle_to<T: Real>(a: &[Q<T>], b: &[Q<T>], out: &mut [T]) {
    zip_map(a, b, out, |a, b| T::narrow(r(a).angle_to(r(b))));
}

/// Powers `q[i]^t[i]`, broadcasting length 1.
pub fn powf<T: Real>(q: &[Q<T>], t: &[T], out: &mut [Q<T>]) {
    zip_map(q, t, out, |a, t| o::<T>(r(a).powf(t.widen())));
}

/// Slerp from `a[i]` to `b[i]` at `t[i]`; each of the three may have length 1.
///
/// The core's formula `a (a⁻¹ b)^t` (`UnitQuaternion::slerp`) written as a loop that
/// vectorizes: `(a⁻¹ b)^t = exp(t log(a⁻¹ b))` with the logarithm's angle from
/// [`vmath::atan2`](super::vmath::atan2) and the exponential by the series of
/// [`vmath::rotvec_quat`](super::vmath::rotvec_quat), both products compensated
/// (float64) as the core's, and no libm call. Where the power leaves the series'
/// domain (`|t|` times the angle beyond π, which only `t` outside [0, 1] reaches) or
/// `t` is not finite, the element is redone by the core's `slerp`.
pub fn slerp<T: Real<Wide = f64>>(a: &[Q<T>], b: &[Q<T>], t: &[T], out: &mut [Q<T>]) {
    let n = out.len();
    let fits = |k: usize| k == n || k == 1;
    assert!(fits(a.len()) && fits(b.len()) && fits(t.len()), "slerp: operand lengths {}, {} and {} do not broadcast to {n}", a.len(), b.len(), t.len());
    if n == 0 {
        return;
    }
    super::chunks_at(out, |chunk, start| {
        const B: usize = SLERP_BLOCK;
        // An operand of length 1 against n > 1 is read from a block of its copies.
        let (ab, bb) = ((a.len() != n).then(|| [a[0]; B]), (b.len() != n).then(|| [b[0]; B]));
        let tb = (t.len() != n).then(|| [t[0]; B]);
        for (c, out) in chunk.chunks_mut(B).enumerate() {
            let (i, m) = (start + c * B, out.len());
            let (a, b, t) = (block(a, &ab, i, m), block(b, &bb, i, m), block(t, &tb, i, m));
            if slerp_loop(a, b, t, out) {
                for (((slot, a), b), t) in out.iter_mut().zip(a).zip(b).zip(t) {
                    if !slerp_fast(a, b, *t).1 {
                        *slot = o::<T>(r(a).slerp(r(b), t.widen()));
                    }
                }
            }
        }
    });
}

/// Rotations per block of [`slerp`].
const SLERP_BLOCK: usize = 64;

/// Elements `i..i + m` of `s`, or of its copies `buf` when it is broadcast.
#[inline(always)]
fn block<'a, E>(s: &'a [E], buf: &'a Option<[E; SLERP_BLOCK]>, i: usize, m: usize) -> &'a [E] {
    match buf {
        Some(b) => &b[..m],
        None => &s[i..i + m],
    }
}

/// [`slerp_serial`] over a block, compiled for AVX2 + FMA where the CPU has them.
fn slerp_loop<T: Real<Wide = f64>>(a: &[Q<T>], b: &[Q<T>], t: &[T], out: &mut [Q<T>]) -> bool {
    #[cfg(target_arch = "x86_64")]
    if super::simd::available() {
        // SAFETY: the CPU has AVX2 and FMA (checked above).
        return unsafe { super::simd::slerp_loop::<T>(a, b, t, out) };
    }
    slerp_serial::<T>(a, b, t, out)
}

/// The loop of [`slerp_loop`] (`inline(always)`: it takes the features of the function
/// it is compiled into). Returns whether an element needs the core's `slerp`.
#[inline(always)]
pub(super) fn slerp_serial<T: Real<Wide = f64>>(a: &[Q<T>], b: &[Q<T>], t: &[T], out: &mut [Q<T>]) -> bool {
    let mut far = false;
    for (((o, a), b), t) in out.iter_mut().zip(a).zip(b).zip(t) {
        let (q, ok) = slerp_fast(a, b, *t);
        *o = q.map(T::narrow);
        far |= !ok;
    }
    far
}

/// One slerp by the series, branch-free, and whether it is valid (see [`slerp`]).
/// The steps are the core's `UnitQuaternion::slerp`: the shorter arc by the sign of
/// the dot product summed in f64, the relative rotation by the compensated product.
#[inline(always)]
fn slerp_fast<T: Real<Wide = f64>>(a: &Q<T>, b: &Q<T>, t: T) -> ([f64; 4], bool) {
    let (p, q) = (r(a).quaternion(), r(b).quaternion());
    let dot = p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z;
    let rel = crate::so3::compose_compensated(p.conj(), q);
    let s = if dot < 0.0 { -1.0 } else { 1.0 };
    let (x, y, z, w) = (s * rel.x, s * rel.y, s * rel.z, s * rel.w);
    // The power: half the angle is atan2(n, w), and (v/n, w) is raised to t by
    // [sin(t·half) v/n, cos(t·half)], the sine and cosine by the series of
    // `rotvec_quat` for the rotation vector (2t·half, 0, 0). (Its rotation vector
    // k v, k = 2t·half/n, measured 1.9 eps where this gives 1.4: the series then took
    // the angle from |k v|, rounded through k and each component.)
    let n = (x * x + y * y + z * z).sqrt();
    let half = super::vmath::atan2(n, w);
    let t = t.widen();
    let (sc, ok) = super::vmath::rotvec_quat([(2.0 * t) * half, 0.0, 0.0]);
    let k = if n == 0.0 { 0.0 } else { sc[0] / n };
    let e = Quaternion::new(sc[3], k * x, k * y, k * z);
    let out = crate::so3::compose_compensated(p, e);
    (out.to_xyzw(), ok && t.is_finite())
}

/// Nlerp, broadcasting like [`slerp`].
pub fn nlerp<T: Real>(a: &[Q<T>], b: &[Q<T>], t: &[T], out: &mut [Q<T>]) {
    let n = out.len();
    let at = |s: &[Q<T>], i: usize| if s.len() == n { s[i] } else { s[0] };
    if t.len() == n && n != 1 {
        super::chunks_at(out, |chunk, start| {
            for (k, slot) in chunk.iter_mut().enumerate() {
                let i = start + k;
                *slot = o::<T>(r(&at(a, i)).nlerp(r(&at(b, i)), t[i].widen()));
            }
        });
    } else {
        zip_map(a, b, out, |a, b| o::<T>(r(a).nlerp(r(b), t[0].widen())));
    }
}

/// The first row with a NaN or inf, as a kernel error: a separate read-only pass
/// (split over the pool for long inputs), cheap next to the kernel, so that nothing is
/// written for bad input.
fn first_non_finite<T: Real, const K: usize>(rows: &[[T; K]], what: &'static str) -> Result<(), Fail> {
    match find_first(rows, not_finite) {
        Some(i) => Err((i, Error::NonFinite { what })),
        None => Ok(()),
    }
}
