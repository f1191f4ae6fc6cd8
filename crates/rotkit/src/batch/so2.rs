//! Batch kernels for 2D rotations, `[cos θ, sin θ]` (re, im) per element.
//!
//! Each element is widened to `T::Wide` (f64) on load and rounded once on store
//! (see [`Real::Wide`]).

use super::{map, try_map, zip_map};
use crate::{Error, Real, UnitComplex};
use num_complex::Complex;

type C<T> = [T; 2];
type Fail = (usize, Error);
type W<T> = <T as Real>::Wide;

#[inline(always)]
fn uc<T: Real>(a: &C<T>) -> UnitComplex<W<T>> {
    UnitComplex::new_unchecked(Complex::new(a[0].widen(), a[1].widen()))
}
#[inline(always)]
fn out<T: Real>(r: UnitComplex<W<T>>) -> C<T> {
    let z = r.complex();
    [T::narrow(z.re), T::narrow(z.im)]
}

/// Unit complex numbers of the angles.
pub fn from_angle<T: Real>(theta: &[T], o: &mut [C<T>]) {
    map(theta, o, |t| out::<T>(UnitComplex::from_angle(t.widen())));
}

/// Normalized complex numbers; errors at the first zero or non-finite one.
pub fn from_complex<T: Real>(z: &[C<T>], o: &mut [C<T>]) -> Result<(), Fail> {
    try_map(z, o, |z| UnitComplex::try_from_complex(Complex::new(z[0].widen(), z[1].widen())).map(out::<T>))
}

/// From 2×2 matrices (row-major), projecting those within `tol` of orthogonal.
pub fn from_matrix<T: Real>(m: &[[T; 4]], tol: T, o: &mut [C<T>]) -> Result<(), Fail> {
    let m4 = |m: &[T; 4]| m.map(T::widen);
    try_map(m, o, |m| {
        let m = m4(m);
        UnitComplex::try_from_matrix([[m[0], m[1]], [m[2], m[3]]], tol.widen()).map(out::<T>)
    })
}

/// Angles in (−π, π].
pub fn angle<T: Real>(r: &[C<T>], o: &mut [T]) {
    map(r, o, |r| T::narrow(uc(r).angle()));
}

/// Compositions `a[i] b[i]`, broadcasting length 1.
pub fn compose<T: Real>(a: &[C<T>], b: &[C<T>], o: &mut [C<T>]) {
    zip_map(a, b, o, |a, b| out::<T>(uc(a).compose(uc(b))));
}

/// Points `[x, y]` turned, broadcasting length 1.
pub fn apply<T: Real>(r: &[C<T>], p: &[C<T>], o: &mut [C<T>]) {
    zip_map(r, p, o, |r, p| uc(r).rotate_xy([p[0].widen(), p[1].widen()]).map(T::narrow));
}

/// Powers, broadcasting length 1.
pub fn powf<T: Real>(r: &[C<T>], t: &[T], o: &mut [C<T>]) {
    zip_map(r, t, o, |r, t| out::<T>(uc(r).powf(t.widen())));
}

/// The 2×2 matrices `[[a, −b], [b, a]]` of `a + bi`, row-major.
pub fn matrix<T: Real>(z: &[C<T>], o: &mut [[T; 4]]) {
    map(z, o, |z| {
        let m = crate::so2::complex_matrix(Complex::new(z[0], z[1]));
        [m[0][0], m[0][1], m[1][0], m[1][1]]
    });
}
