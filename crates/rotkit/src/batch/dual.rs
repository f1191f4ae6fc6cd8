//! Batch kernels for dual quaternions, rows `[rw, rx, ry, rz, dw, dx, dy, dz]` (the real
//! part, then the dual part, each `w, x, y, z` as [`Quaternion`]'s),
//! looping over [`DualQuaternion`]'s methods: a row has the same bits as the method.

use super::{map, try_map, try_zip_map, zip_map};
use crate::{DualQuaternion, Error, Quaternion, Real};

type D<T> = [T; 8];
type Fail = (usize, Error);

#[inline(always)]
fn dq<T: Real>(a: &D<T>) -> DualQuaternion<T> {
    DualQuaternion::new(Quaternion::new(a[0], a[1], a[2], a[3]), Quaternion::new(a[4], a[5], a[6], a[7]))
}

#[inline(always)]
fn row<T: Real>(q: DualQuaternion<T>) -> D<T> {
    let (r, d) = (q.real.to_wxyz(), q.dual.to_wxyz());
    [r[0], r[1], r[2], r[3], d[0], d[1], d[2], d[3]]
}

/// Products `a[i] b[i]`, broadcasting length 1.
pub fn mul<T: Real>(a: &[D<T>], b: &[D<T>], out: &mut [D<T>]) {
    zip_map(a, b, out, |x, y| row(dq(x) * dq(y)));
}

/// Quaternion conjugates `r* + ε d*`.
pub fn conj<T: Real>(a: &[D<T>], out: &mut [D<T>]) {
    map(a, out, |x| row(dq(x).conj()));
}

/// Dual conjugates `r − ε d`.
pub fn dual_conj<T: Real>(a: &[D<T>], out: &mut [D<T>]) {
    map(a, out, |x| row(dq(x).dual_conj()));
}

/// Norms, dual numbers `[|r|, (r·d)/|r|]`.
pub fn norm<T: Real>(a: &[D<T>], out: &mut [[T; 2]]) {
    map(a, out, |x| {
        let (n, m) = dq(x).norm();
        [n, m]
    });
}

/// Inverses. Errors at the first zero real part or non-finite row.
pub fn inverse<T: Real>(a: &[D<T>], out: &mut [D<T>]) -> Result<(), Fail> {
    try_map(a, out, |x| dq(x).try_inverse().map(row))
}

/// Unit dual quaternions `q/|q|`. Errors at the first zero real part or non-finite row.
pub fn normalize<T: Real>(a: &[D<T>], out: &mut [D<T>]) -> Result<(), Fail> {
    try_map(a, out, |x| dq(x).try_normalize().map(row))
}

/// Exponentials.
pub fn exp<T: Real>(a: &[D<T>], out: &mut [D<T>]) {
    map(a, out, |x| row(dq(x).exp()));
}

/// Principal logarithms. Errors at the first row whose real part is zero or a
/// negative real number, or that is not finite.
pub fn log<T: Real>(a: &[D<T>], out: &mut [D<T>]) -> Result<(), Fail> {
    try_map(a, out, |x| dq(x).log().map(row))
}

/// Powers `a[i]^t[i]`, broadcasting length 1.
pub fn powf<T: Real>(a: &[D<T>], t: &[T], out: &mut [D<T>]) -> Result<(), Fail> {
    try_zip_map(a, t, out, |x, s| dq(x).powf(*s).map(row))
}
