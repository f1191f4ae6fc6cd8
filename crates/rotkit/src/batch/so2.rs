//! Batch kernels for 2D rotations, `[cos θ, sin θ]` (re, im) per row: the methods of
//! [`UnitComplex`] applied row by row (computed in f64, rounded once).

use super::{map, try_map, zip_map};
use crate::{Error, Real, UnitComplex};
use num_complex::Complex;

type C<T> = [T; 2];
type Fail = (usize, Error);

#[inline(always)]
fn uc<T: Real>(a: &C<T>) -> UnitComplex<T> {
    UnitComplex::new_unchecked(Complex::new(a[0], a[1]))
}
#[inline(always)]
fn out<T: Real>(r: UnitComplex<T>) -> C<T> {
    let z = r.complex();
    [z.re, z.im]
}

/// Unit complex numbers of the angles.
pub fn from_angle<T: Real>(theta: &[T], o: &mut [C<T>]) {
    map(theta, o, |t| out(UnitComplex::from_angle(*t)));
}

/// Normalized complex numbers; errors at the first zero or non-finite one.
pub fn from_complex<T: Real>(z: &[C<T>], o: &mut [C<T>]) -> Result<(), Fail> {
    try_map(z, o, |z| UnitComplex::try_from_complex(Complex::new(z[0], z[1])).map(out))
}

/// From 2×2 matrices (row-major), projecting those within `tol` of orthogonal.
pub fn from_matrix<T: Real>(m: &[[T; 4]], tol: T, o: &mut [C<T>]) -> Result<(), Fail> {
    try_map(m, o, |m| UnitComplex::try_from_matrix([[m[0], m[1]], [m[2], m[3]]], tol).map(out))
}

/// Angles in (−π, π].
pub fn angle<T: Real>(r: &[C<T>], o: &mut [T]) {
    map(r, o, |r| uc(r).angle());
}

/// Compositions `a[i] b[i]`, broadcasting length 1.
pub fn compose<T: Real>(a: &[C<T>], b: &[C<T>], o: &mut [C<T>]) {
    zip_map(a, b, o, |a, b| out(uc(a).compose(uc(b))));
}

/// Inverses (conjugates).
pub fn inverse<T: Real>(a: &[C<T>], o: &mut [C<T>]) {
    map(a, o, |a| out(uc(a).inverse()));
}

/// Points `[x, y]` turned, broadcasting length 1.
pub fn apply<T: Real>(r: &[C<T>], p: &[C<T>], o: &mut [C<T>]) {
    zip_map(r, p, o, |r, p| uc(r).rotate_xy(*p));
}

/// Powers, broadcasting length 1.
pub fn powf<T: Real>(r: &[C<T>], t: &[T], o: &mut [C<T>]) {
    zip_map(r, t, o, |r, t| out(uc(r).powf(*t)));
}

/// Unsigned angles between `a[i]` and `b[i]`, in [0, π], broadcasting length 1.
pub fn angle_to<T: Real>(a: &[C<T>], b: &[C<T>], o: &mut [T]) {
    zip_map(a, b, o, |a, b| uc(a).angle_to(uc(b)));
}

/// Slerp from `a[i]` to `b[i]` at `t[i]` along the shorter arc; each may have length 1.
pub fn slerp<T: Real>(a: &[C<T>], b: &[C<T>], t: &[T], o: &mut [C<T>]) {
    let n = o.len();
    let fits = |k: usize| k == n || k == 1;
    assert!(fits(a.len()) && fits(b.len()) && fits(t.len()), "slerp: operand lengths do not broadcast to {n}");
    let at = |s: &[C<T>], i: usize| uc(&s[if s.len() == n { i } else { 0 }]);
    super::chunks_at(o, |o, s| {
        for (k, slot) in o.iter_mut().enumerate() {
            let i = s + k;
            *slot = out(at(a, i).slerp(at(b, i), t[if t.len() == n { i } else { 0 }]));
        }
    });
}

/// The 2×2 matrices `[[a, −b], [b, a]]` of `a + bi`, row-major.
pub fn matrix<T: Real>(z: &[C<T>], o: &mut [[T; 4]]) {
    map(z, o, |z| {
        let m = crate::so2::complex_matrix(Complex::new(z[0], z[1]));
        [m[0][0], m[0][1], m[1][0], m[1][1]]
    });
}
