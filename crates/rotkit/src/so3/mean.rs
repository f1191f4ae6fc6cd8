//! The chordal L2 mean of rotations and the reduction by symmetry groups.

#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)] // `!(x > y)` is deliberate: it is also true for NaN.

use super::UnitQuaternion;
use crate::error::WeightError;
use crate::linalg::sym_eig_lapack_ties;
use crate::{Error, Quaternion, Real, Result};

/// The weighted chordal L2 mean of rotations: the unit eigenvector of the largest
/// eigenvalue of `Σ wᵢ qᵢ qᵢᵀ` (Markley, Cheng, Crassidis & Oshman 2007, "Averaging
/// quaternions"; scipy's `Rotation.mean`). Each term is quadratic in `qᵢ`, so the
/// result does not depend on the sign of any member.
///
/// `weights` gives one non-negative weight per rotation (`None`: all equal).
///
/// # Errors
/// No rotations, a negative or non-finite weight, weights that sum to zero, or a
/// mean that is not unique (the top eigenvalue is repeated, e.g. two rotations π apart
/// with equal weights); [`chordal_mean_flagged`] returns one of the means then.
///
/// ```
/// use rotkit::UnitQuaternion;
/// use rotkit::so3::mean::chordal_mean;
/// let a = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], 0.2f64).unwrap();
/// let b = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], 0.6f64).unwrap();
/// let m = chordal_mean(&[a, b], None).unwrap();
/// assert!((m.angle_to(UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], 0.4).unwrap()) < 1e-12));
/// ```
pub fn chordal_mean<T: Real>(q: &[UnitQuaternion<T>], weights: Option<&[T]>) -> Result<UnitQuaternion<T>> {
    match chordal_mean_flagged(q, weights)? {
        (m, true) => Ok(m),
        (_, false) => Err(Error::NotUnique { what: "the mean" }),
    }
}

/// [`chordal_mean`], and whether it is unique. Where it is not (the top eigenvalue of
/// `Σ wᵢ qᵢ qᵢᵀ` is repeated to a few ulps), every unit quaternion in that eigenspace
/// minimizes the loss equally, and this returns the eigenvector the solver gives, with
/// `false`: what scipy does, silently.
///
/// The matrix is built in `x, y, z, w` order, scipy's, and ties are resolved as LAPACK
/// resolves them ([`sym_eig_lapack_ties`]). So where the matrix is diagonal to rounding
/// (e.g. the identity and a half turn about x or z, or turns by ±θ about one axis) the
/// mean is the one scipy returns. Elsewhere in a repeated eigenspace (the identity and a
/// half turn about y made by `from_rotvec` is one such case, where LAPACK's Householder
/// step swaps two axes; any half turn about a skew axis is another) the choice is
/// rounding noise in both libraries, which depends on the LAPACK build, and they need
/// not agree.
///
/// # Errors
/// As [`chordal_mean`], except the mean that is not unique.
///
/// ```
/// use rotkit::{Quaternion, UnitQuaternion};
/// use rotkit::so3::mean::chordal_mean_flagged;
/// let id = UnitQuaternion::<f64>::identity();
/// let half_x = UnitQuaternion::try_new(Quaternion::new(0.0, 1.0, 0.0, 0.0)).unwrap(); // exactly i
/// let (m, unique) = chordal_mean_flagged(&[id, half_x], None).unwrap();
/// assert!(!unique && m.angle_to(id) == 0.0); // scipy's choice too
/// ```
pub fn chordal_mean_flagged<T: Real>(q: &[UnitQuaternion<T>], weights: Option<&[T]>) -> Result<(UnitQuaternion<T>, bool)> {
    if q.is_empty() {
        return Err(Error::TooFew { what: "rotations to average", min: 1, got: 0 });
    }
    if let Some(w) = weights {
        if w.len() != q.len() {
            return Err(Error::LengthMismatch { what: "weights (one per rotation)", expected: q.len(), got: w.len() });
        }
    }
    let mut k = [[T::zero(); 4]; 4];
    let mut total = T::zero();
    for (i, u) in q.iter().enumerate() {
        let w = match weights {
            Some(w) => w[i],
            None => T::one(),
        };
        if !(w >= T::zero()) {
            return Err(WeightError::Negative { index: i, value: w.to_f64().unwrap_or(f64::NAN) }.into());
        }
        if !w.is_finite() {
            return Err(WeightError::NonFinite { index: i, value: w.to_f64().unwrap_or(f64::NAN) }.into());
        }
        total = total + w;
        let a = u.quaternion().to_xyzw();
        for r in 0..4 {
            for c in r..4 {
                k[r][c] = k[r][c] + w * a[r] * a[c];
            }
        }
    }
    if total == T::zero() {
        return Err(WeightError::AllZero.into());
    }
    for r in 0..4 {
        for c in 0..r {
            k[r][c] = k[c][r];
        }
    }
    let (vals, vecs) = sym_eig_lapack_ties(&k);
    // The eigenvalues sum to `total`; a top eigenvalue repeated to a few ulps means
    // every unit vector in a plane is an equally good mean.
    let unique = vals[3] - vals[2] > T::c(64.0) * T::eps() * total;
    let v = Quaternion::from_xyzw([vecs[0][3], vecs[1][3], vecs[2][3], vecs[3][3]]);
    Ok((UnitQuaternion::try_new(v)?, unique))
}

/// The scalar part of `l · p · r`, the cosine of half the angle of the reduced rotation.
#[inline(always)]
fn w_of<T: Real>(l: UnitQuaternion<T>, p: UnitQuaternion<T>, r: UnitQuaternion<T>) -> T {
    (l * p * r).quaternion().w
}

/// Reduces `p` by the symmetry groups `left` and `right`: the `l · p · r` of smallest
/// magnitude (largest `|w|`), with the indices of `l` and `r` (scipy's `Rotation.reduce`).
/// An empty `left` or `right` stands for the identity alone. Ties go to the first pair
/// in `left`-major order, as scipy's `argmax` does.
pub fn reduce<T: Real>(p: UnitQuaternion<T>, left: &[UnitQuaternion<T>], right: &[UnitQuaternion<T>]) -> (UnitQuaternion<T>, usize, usize) {
    let id = [UnitQuaternion::identity()];
    let ls = if left.is_empty() { &id[..] } else { left };
    let rs = if right.is_empty() { &id[..] } else { right };
    let (mut best, mut bi, mut bj) = (-T::one(), 0, 0);
    for (i, &l) in ls.iter().enumerate() {
        for (j, &r) in rs.iter().enumerate() {
            let w = w_of(l, p, r).abs();
            if w > best {
                (best, bi, bj) = (w, i, j);
            }
        }
    }
    (ls[bi] * (p * rs[bj]), bi, bj)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_ignores_quaternion_signs_in_both_widths() {
        fn run<T: Real>(tol: f64) {
            let a = UnitQuaternion::from_axis_angle([T::zero(), T::one(), T::zero()], T::c(0.4)).unwrap();
            let b = UnitQuaternion::from_axis_angle([T::one(), T::zero(), T::zero()], T::c(-0.2)).unwrap();
            let m1 = chordal_mean(&[a, b], Some(&[T::one(), T::c(2.0)])).unwrap();
            let nb = UnitQuaternion::new_unchecked(-b.quaternion());
            let m2 = chordal_mean(&[a, nb], Some(&[T::one(), T::c(2.0)])).unwrap();
            assert!(m1.angle_to(m2).to_f64().unwrap() < tol);
        }
        run::<f64>(1e-15);
        run::<f32>(1e-6);
    }

    #[test]
    fn mean_rejects_what_has_no_mean() {
        let id = UnitQuaternion::<f64>::identity();
        let half = UnitQuaternion::from_axis_angle([1.0, 0.0, 0.0], core::f64::consts::PI).unwrap();
        assert!(chordal_mean::<f64>(&[], None).is_err());
        assert!(chordal_mean(&[id], Some(&[-1.0])).is_err());
        assert!(chordal_mean(&[id], Some(&[0.0])).is_err());
        assert!(chordal_mean(&[id, half], None).is_err());
    }

    #[test]
    fn mean_that_is_not_unique_is_flagged_and_is_still_a_mean() {
        // Half turns about x and y: K = diag(½, ½, 0, 0) in x, y, z, w; every unit
        // quaternion in the x-y plane is a mean. LAPACK's sort (and scipy) pick y.
        // (exactly i and j: from an axis and π, w would be cos(π/2) ≈ 6e-17, not 0)
        let hx = UnitQuaternion::try_new(Quaternion::new(0.0, 1.0, 0.0, 0.0)).unwrap();
        let hy = UnitQuaternion::try_new(Quaternion::new(0.0, 0.0, 1.0, 0.0)).unwrap();
        let (m, unique) = chordal_mean_flagged(&[hx, hy], None).unwrap();
        assert!(!unique);
        assert_eq!(m.angle_to(hy), 0.0);
        // A clear mean is flagged unique and equals chordal_mean's.
        let a = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], 0.2f64).unwrap();
        let (m, unique) = chordal_mean_flagged(&[a, hx], Some(&[2.0, 1.0])).unwrap();
        assert!(unique);
        assert_eq!(m.quaternion().to_xyzw(), chordal_mean(&[a, hx], Some(&[2.0, 1.0])).unwrap().quaternion().to_xyzw());
    }
}
