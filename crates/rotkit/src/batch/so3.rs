//! Batch kernels for 3D rotations, stored as unit quaternions `[x, y, z, w]`
//! (scalar last, scipy's order) per element. Matrices are row-major `[T; 9]`.

use super::{map, try_map, zip_map};
use crate::euler::{davenport_to_rotation, rotation_to_davenport};
use crate::so3::mat_vec;
use crate::{Error, EulerSeq, Quaternion, Real, UnitQuaternion};
use std::sync::atomic::{AtomicBool, Ordering};

type Q<T> = [T; 4];
type V<T> = [T; 3];
type M<T> = [T; 9];
type Fail = (usize, Error);

#[inline(always)]
fn r<T: Real>(a: &Q<T>) -> UnitQuaternion<T> {
    UnitQuaternion::new_unchecked(Quaternion::from_xyzw(*a))
}
#[inline(always)]
fn o<T: Real>(u: UnitQuaternion<T>) -> Q<T> {
    u.quaternion().to_xyzw()
}
#[inline(always)]
fn m3<T: Real>(m: &M<T>) -> [[T; 3]; 3] {
    [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]]
}

/// Normalizes quaternions given in `[x, y, z, w]` (or `[w, x, y, z]` when
/// `scalar_first`) into rotations; errors at the first zero or non-finite one.
pub fn from_quat<T: Real>(q: &[Q<T>], scalar_first: bool, out: &mut [Q<T>]) -> Result<(), Fail> {
    try_map(q, out, |a| {
        let q = if scalar_first { Quaternion::from_wxyz(*a) } else { Quaternion::from_xyzw(*a) };
        q.check("quaternion")?;
        Ok(o(UnitQuaternion::try_new(q)?))
    })
}

/// The stored quaternions, optionally canonical (`w ≥ 0`) and/or scalar first.
pub fn to_quat<T: Real>(q: &[Q<T>], canonical: bool, scalar_first: bool, out: &mut [Q<T>]) {
    map(q, out, |a| {
        let u = if canonical { r(a).canonical() } else { r(a) };
        let q = u.quaternion();
        if scalar_first {
            q.to_wxyz()
        } else {
            q.to_xyzw()
        }
    });
}

/// Compositions `a[i] * b[i]` (first `b`, then `a`), broadcasting length 1.
pub fn compose<T: Real>(a: &[Q<T>], b: &[Q<T>], out: &mut [Q<T>]) {
    zip_map(a, b, out, |a, b| o(r(a) * r(b)));
}

/// Inverses (conjugates).
pub fn inverse<T: Real>(q: &[Q<T>], out: &mut [Q<T>]) {
    map(q, out, |a| [-a[0], -a[1], -a[2], a[3]]);
}

/// Vectors turned by the rotations (or by their inverses), broadcasting length 1.
/// Errors, before writing anything, at the first vector with a NaN or inf: turning it
/// would give a NaN vector that looks like a result.
pub fn apply<T: Real>(q: &[Q<T>], v: &[V<T>], inverse: bool, out: &mut [V<T>]) -> Result<(), Fail> {
    first_non_finite(v, "vector")?;
    if q.len() == 1 && v.len() != 1 {
        // One rotation for many vectors: build its matrix once.
        let r0 = if inverse { r(&q[0]).inverse() } else { r(&q[0]) };
        let m = r0.to_matrix();
        map(v, out, |v| mat_vec(&m, *v));
        return Ok(());
    }
    if inverse {
        zip_map(q, v, out, |a, v| r(a).inverse_rotate(*v));
    } else {
        zip_map(q, v, out, |a, v| r(a).rotate(*v));
    }
    Ok(())
}

/// Rotation matrices.
pub fn to_matrix<T: Real>(q: &[Q<T>], out: &mut [M<T>]) {
    map(q, out, |a| {
        let m = r(a).to_matrix();
        [m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]]
    });
}

/// From matrices: orthogonal ones read directly, others projected first; errors at
/// the first reflection, singular or non-finite matrix.
pub fn from_matrix<T: Real>(m: &[M<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    try_map(m, out, |m| UnitQuaternion::try_from_matrix(&m3(m)).map(o))
}

/// From rotation vectors (radians).
/// Errors at the first non-finite vector, before writing anything.
pub fn from_rotvec<T: Real>(v: &[V<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    first_non_finite(v, "rotation vector")?;
    map(v, out, |v| o(UnitQuaternion::from_rotvec(*v)));
    Ok(())
}

/// To rotation vectors.
pub fn to_rotvec<T: Real>(q: &[Q<T>], out: &mut [V<T>]) {
    map(q, out, |a| r(a).to_rotvec());
}

/// From modified Rodrigues parameters.
/// Errors at the first non-finite triple, before writing anything.
pub fn from_mrp<T: Real>(p: &[V<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    first_non_finite(p, "MRP")?;
    map(p, out, |p| o(UnitQuaternion::from_mrp(*p)));
    Ok(())
}

/// To modified Rodrigues parameters.
pub fn to_mrp<T: Real>(q: &[Q<T>], out: &mut [V<T>]) {
    map(q, out, |a| r(a).to_mrp());
}

/// From Euler angles; `angles` holds `seq.len()` angles per rotation, flat.
/// Errors at the first rotation with a non-finite angle, before writing anything.
pub fn from_euler<T: Real>(seq: &EulerSeq, angles: &[T], out: &mut [Q<T>]) -> Result<(), Fail> {
    if let Some(i) = angles.iter().position(|a| !a.is_finite()) {
        return Err((i / seq.len(), Error::NonFinite { what: "angle triple" }));
    }
    match seq.len() {
        1 => map(angles.as_chunks::<1>().0, out, |a| o(seq.to_rotation(a))),
        2 => map(angles.as_chunks::<2>().0, out, |a| o(seq.to_rotation(a))),
        _ => map(angles.as_chunks::<3>().0, out, |a| o(seq.to_rotation(a))),
    }
    Ok(())
}

/// To Euler angles of a 3-axis sequence. Returns whether any rotation was at gimbal lock.
pub fn to_euler<T: Real>(seq: &EulerSeq, q: &[Q<T>], out: &mut [V<T>]) -> Result<bool, Error> {
    if seq.len() != 3 {
        return seq.from_rotation(UnitQuaternion::<T>::identity()).map(|_| false);
    }
    let locked = AtomicBool::new(false);
    map(q, out, |a| {
        // len() == 3 was checked, so from_rotation cannot fail.
        let (ang, lock) = seq.from_rotation(r(a)).unwrap_or(([T::nan(); 3], false));
        if lock {
            locked.store(true, Ordering::Relaxed);
        }
        ang
    });
    Ok(locked.into_inner())
}

/// From Davenport angles about `axes` (unit, consecutive orthogonal), broadcasting length 1.
pub fn from_davenport<T: Real>(axes: &[[V<T>; 3]], intrinsic: bool, angles: &[V<T>], out: &mut [Q<T>]) {
    zip_map(axes, angles, out, |ax, an| o(davenport_to_rotation(ax, intrinsic, an)));
}

/// To Davenport angles, broadcasting length 1. Returns whether any was at gimbal lock.
pub fn to_davenport<T: Real>(axes: &[[V<T>; 3]], intrinsic: bool, q: &[Q<T>], out: &mut [V<T>]) -> bool {
    let locked = AtomicBool::new(false);
    zip_map(axes, q, out, |ax, a| {
        let (ang, lock) = rotation_to_davenport(r(a), ax, intrinsic);
        if lock {
            locked.store(true, Ordering::Relaxed);
        }
        ang
    });
    locked.into_inner()
}

/// Rotation angles in [0, π].
pub fn magnitude<T: Real>(q: &[Q<T>], out: &mut [T]) {
    map(q, out, |a| r(a).magnitude());
}

/// Geodesic angles between `a[i]` and `b[i]`, broadcasting length 1.
pub fn angle_to<T: Real>(a: &[Q<T>], b: &[Q<T>], out: &mut [T]) {
    zip_map(a, b, out, |a, b| r(a).angle_to(r(b)));
}

/// Powers `q[i]^t[i]`, broadcasting length 1.
pub fn powf<T: Real>(q: &[Q<T>], t: &[T], out: &mut [Q<T>]) {
    zip_map(q, t, out, |a, t| o(r(a).powf(*t)));
}

/// Slerp from `a[i]` to `b[i]` at `t[i]`; each of the three may have length 1.
pub fn slerp<T: Real>(a: &[Q<T>], b: &[Q<T>], t: &[T], out: &mut [Q<T>]) {
    let n = out.len();
    let pick = |s: &[Q<T>], i: usize| if s.len() == 1 { s[0] } else { s[i] };
    if t.len() == n && n != 1 {
        let idx: Vec<usize> = (0..n).collect();
        map(&idx, out, |&i| o(r(&pick(a, i)).slerp(r(&pick(b, i)), t[i])));
    } else {
        zip_map(a, b, out, |a, b| o(r(a).slerp(r(b), t[0])));
    }
}

/// Nlerp, broadcasting like [`slerp`].
pub fn nlerp<T: Real>(a: &[Q<T>], b: &[Q<T>], t: &[T], out: &mut [Q<T>]) {
    let n = out.len();
    let pick = |s: &[Q<T>], i: usize| if s.len() == 1 { s[0] } else { s[i] };
    if t.len() == n && n != 1 {
        let idx: Vec<usize> = (0..n).collect();
        map(&idx, out, |&i| o(r(&pick(a, i)).nlerp(r(&pick(b, i)), t[i])));
    } else {
        zip_map(a, b, out, |a, b| o(r(a).nlerp(r(b), t[0])));
    }
}

/// The first row with a NaN or inf, as a kernel error: a separate read-only pass,
/// cheap next to the kernel, so that nothing is written for bad input.
fn first_non_finite<T: Real, const K: usize>(rows: &[[T; K]], what: &'static str) -> Result<(), Fail> {
    match rows.iter().position(|r| !r.iter().all(|c| c.is_finite())) {
        Some(i) => Err((i, Error::NonFinite { what })),
        None => Ok(()),
    }
}
