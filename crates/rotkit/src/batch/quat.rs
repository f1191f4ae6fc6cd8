//! Batch kernels for general quaternions, `[w, x, y, z]` per row: the methods of
//! [`Quaternion`] applied row by row (computed in f64, rounded once), the Hamilton
//! product vectorized.

use super::dispatch::{Kernel, Storage};
use super::{lanes, map, none, try_map, zip_map};
use crate::lanes::Lane;
use crate::so3::formulas::hamilton;
use crate::{Error, Quaternion, Real};

type Q<T> = [T; 4];
type Fail = (usize, Error);

#[inline(always)]
fn q<T: Real>(a: &Q<T>) -> Quaternion<T> {
    Quaternion::from_wxyz(*a)
}

/// As [`Quaternion::to_wxyz`], for a result that must be finite: a finite f64 value past
/// the range of `T` (the inverse of a float32 quaternion of norm 1e-20, say) is an
/// error, not an inf.
#[inline(always)]
fn finite<T: Real>(r: Quaternion<T>) -> Result<Q<T>, Error> {
    if r.is_finite() {
        Ok(r.to_wxyz())
    } else {
        Err(Error::Overflow { what: "the result" })
    }
}

/// The Hamilton product, lane-wise (`so3::formulas::hamilton`, as `Quaternion * Quaternion`).
struct Mul;

impl Kernel<4, 4, 0, 4> for Mul {
    #[inline(always)]
    fn eval<L: Lane>(&self, a: [L; 4], b: [L; 4], _: [L; 0]) -> ([L; 4], L::Mask) {
        (hamilton(Quaternion::from_wxyz(a), Quaternion::from_wxyz(b)).to_wxyz(), a[0].none())
    }
}

/// Hamilton products `out[i] = a[i] * b[i]`, either operand broadcast from length 1.
pub fn mul_wxyz<T: Storage>(a: &[Q<T>], b: &[Q<T>], out: &mut [Q<T>]) {
    lanes(&Mul, (a, b, none()), out, super::ignore);
}

/// Conjugates.
pub fn conj_wxyz<T: Real>(a: &[Q<T>], out: &mut [Q<T>]) {
    map(a, out, |a| q(a).conj().to_wxyz());
}

/// Norms `|q|`, overflow-safe.
pub fn norm_wxyz<T: Real>(a: &[Q<T>], out: &mut [T]) {
    map(a, out, |a| q(a).norm());
}

/// Squared norms `|q|²` ([`Quaternion::norm2`]).
pub fn norm2_wxyz<T: Real>(a: &[Q<T>], out: &mut [T]) {
    map(a, out, |a| q(a).norm2());
}

/// Dot products of the 4-vectors, either operand broadcast from length 1
/// ([`Quaternion::dot`]).
pub fn dot_wxyz<T: Real>(a: &[Q<T>], b: &[Q<T>], out: &mut [T]) {
    zip_map(a, b, out, |a, b| q(a).dot(q(b)));
}

/// Inverses `q*/|q|²`; errors at the first zero or non-finite quaternion, or one whose
/// inverse overflows `T`.
pub fn inverse_wxyz<T: Real>(a: &[Q<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    try_map(a, out, |a| q(a).try_inverse().and_then(finite))
}

/// `q/|q|`; errors at the first zero or non-finite quaternion.
pub fn normalize_wxyz<T: Real>(a: &[Q<T>], out: &mut [Q<T>]) -> Result<(), Fail> {
    try_map(a, out, |a| q(a).try_normalize().map(Quaternion::to_wxyz))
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

/// Left-multiplication matrices `L(q)`, row-major, 16 per row.
pub fn left_matrix_wxyz<T: Real>(a: &[Q<T>], out: &mut [[T; 16]]) {
    map(a, out, |a| flat4(q(a).left_matrix()));
}

/// Right-multiplication matrices `R(q)`, row-major, 16 per row.
pub fn right_matrix_wxyz<T: Real>(a: &[Q<T>], out: &mut [[T; 16]]) {
    map(a, out, |a| flat4(q(a).right_matrix()));
}

#[inline(always)]
fn flat4<T: Real>(m: [[T; 4]; 4]) -> [T; 16] {
    core::array::from_fn(|i| m[i / 4][i % 4])
}
