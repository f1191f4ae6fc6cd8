//! Batch kernels for general quaternions, `[w, x, y, z]` per element.
//!
//! Each element is widened to `T::Wide` (f64) on load and rounded once on store
//! (see [`Real::Wide`]).

use super::{map, try_map, zip_map};
use crate::{Error, Quaternion, Real};

type Q<T> = [T; 4];
type Fail = (usize, Error);
type W<T> = <T as Real>::Wide;

#[inline(always)]
fn q<T: Real>(a: &Q<T>) -> Quaternion<W<T>> {
    Quaternion::from_wxyz(a.map(T::widen))
}
#[inline(always)]
fn o<T: Real>(q: Quaternion<W<T>>) -> Q<T> {
    q.to_wxyz().map(T::narrow)
}
/// As [`o`], for a result that must be finite: a finite wide value past the range of
/// `T` (the inverse of a float32 quaternion of norm 1e-20, say) is an error, not an inf.
#[inline(always)]
fn o_finite<T: Real>(q: Quaternion<W<T>>, what: &str) -> Result<Q<T>, Error> {
    let r = o::<T>(q);
    if r.iter().all(|c| c.is_finite()) {
        Ok(r)
    } else {
        Err(Error::Invalid(format!("{what} overflows this precision: its norm {:e} is out of range", q.norm())))
    }
}

/// Hamilton products `out[i] = a[i] * b[i]`, either operand broadcast from length 1.
pub fn mul_wxyz<T: Real>(a: &[Q<T>], b: &[Q<T>], out: &mut [Q<T>]) {
    zip_map(a, b, out, |a, b| o::<T>(q(a) * q(b)));
}

/// Conjugates.
pub fn conj_wxyz<T: Real>(a: &[Q<T>], out: &mut [Q<T>]) {
    map(a, out, |a| [a[0], -a[1], -a[2], -a[3]]);
}

/// Norms `|q|`, overflow-safe.
pub fn norm_wxyz<T: Real>(a: &[Q<T>], out: &mut [T]) {
    map(a, out, |a| T::narrow(q(a).norm()));
}

/// Inverses `q*/|q|²`; errors at the first zero or non-finite quaternion.
pub fn inverse_wxyz<T: Real>(a: &[Q<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    try_map(a, out, |a| q(a).try_inverse().and_then(|q| o_finite::<T>(q, "the inverse")))
}

/// `q/|q|`; errors at the first zero or non-finite quaternion.
pub fn normalize_wxyz<T: Real>(a: &[Q<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    try_map(a, out, |a| q(a).try_normalize().map(o::<T>))
}

/// Exponentials.
pub fn exp_wxyz<T: Real>(a: &[Q<T>], out: &mut [Q<T>]) {
    map(a, out, |a| o::<T>(q(a).exp()));
}

/// Principal logarithms.
pub fn log_wxyz<T: Real>(a: &[Q<T>], out: &mut [Q<T>]) {
    map(a, out, |a| o::<T>(q(a).log()));
}

/// Powers `a[i]^t[i]`, either operand broadcast from length 1.
pub fn powf_wxyz<T: Real>(a: &[Q<T>], t: &[T], out: &mut [Q<T>]) {
    zip_map(a, t, out, |a, t| o::<T>(q(a).powf(t.widen())));
}

/// Left-multiplication matrices `L(q)`, row-major, 16 per element.
pub fn left_matrix_wxyz<T: Real>(a: &[Q<T>], out: &mut [[T; 16]]) {
    map(a, out, |a| flat4(Quaternion::from_wxyz(*a).left_matrix()));
}

/// Right-multiplication matrices `R(q)`, row-major, 16 per element.
pub fn right_matrix_wxyz<T: Real>(a: &[Q<T>], out: &mut [[T; 16]]) {
    map(a, out, |a| flat4(Quaternion::from_wxyz(*a).right_matrix()));
}

#[inline(always)]
fn flat4<T: Real>(m: [[T; 4]; 4]) -> [T; 16] {
    core::array::from_fn(|i| m[i / 4][i % 4])
}
