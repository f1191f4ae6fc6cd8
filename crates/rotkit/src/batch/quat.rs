//! Batch kernels for general quaternions, `[w, x, y, z]` per element.

use super::{map, try_map, zip_map};
use crate::{Error, Quaternion, Real};

type Q<T> = [T; 4];
type Fail = (usize, Error);

#[inline(always)]
fn q<T: Real>(a: &Q<T>) -> Quaternion<T> {
    Quaternion::from_wxyz(*a)
}

/// Hamilton products `out[i] = a[i] * b[i]`, either operand broadcast from length 1.
pub fn mul_wxyz<T: Real>(a: &[Q<T>], b: &[Q<T>], out: &mut [Q<T>]) {
    zip_map(a, b, out, |a, b| (q(a) * q(b)).to_wxyz());
}

/// Conjugates.
pub fn conj_wxyz<T: Real>(a: &[Q<T>], out: &mut [Q<T>]) {
    map(a, out, |a| q(a).conj().to_wxyz());
}

/// Norms `|q|`, overflow-safe.
pub fn norm_wxyz<T: Real>(a: &[Q<T>], out: &mut [T]) {
    map(a, out, |a| q(a).norm());
}

/// Inverses `q*/|q|²`; errors at the first zero or non-finite quaternion.
pub fn inverse_wxyz<T: Real>(a: &[Q<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    try_map(a, out, |a| q(a).try_inverse().map(|q| q.to_wxyz()))
}

/// `q/|q|`; errors at the first zero or non-finite quaternion.
pub fn normalize_wxyz<T: Real>(a: &[Q<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    try_map(a, out, |a| q(a).try_normalize().map(|q| q.to_wxyz()))
}

/// Exponentials.
pub fn exp_wxyz<T: Real>(a: &[Q<T>], out: &mut [Q<T>]) {
    map(a, out, |a| q(a).exp().to_wxyz());
}

/// Principal logarithms.
pub fn log_wxyz<T: Real>(a: &[Q<T>], out: &mut [Q<T>]) {
    map(a, out, |a| q(a).log().to_wxyz());
}

/// Powers `a[i]^t[i]`, either operand broadcast from length 1.
pub fn powf_wxyz<T: Real>(a: &[Q<T>], t: &[T], out: &mut [Q<T>]) {
    zip_map(a, t, out, |a, t| q(a).powf(*t).to_wxyz());
}

/// Left-multiplication matrices `L(q)`, row-major, 16 per element.
pub fn left_matrix_wxyz<T: Real>(a: &[Q<T>], out: &mut [[T; 16]]) {
    map(a, out, |a| flat4(q(a).left_matrix()));
}

/// Right-multiplication matrices `R(q)`, row-major, 16 per element.
pub fn right_matrix_wxyz<T: Real>(a: &[Q<T>], out: &mut [[T; 16]]) {
    map(a, out, |a| flat4(q(a).right_matrix()));
}

#[inline(always)]
fn flat4<T: Real>(m: [[T; 4]; 4]) -> [T; 16] {
    core::array::from_fn(|i| m[i / 4][i % 4])
}
