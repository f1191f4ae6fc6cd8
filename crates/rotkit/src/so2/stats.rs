//! Averaging and least-squares alignment of 2D rotations, in closed form.

#![allow(clippy::neg_cmp_op_on_partial_ord)] // `!(x > y)` is deliberate: it is also true for NaN.

use super::UnitComplex;
use crate::{Error, Real, Result};
use num_complex::Complex;

/// The weighted circular mean of rotations: `z̄/|z̄|` with `z̄ = Σ wᵢ zᵢ`. It is the
/// chordal L2 mean (the rotation `M` minimizing `Σ wᵢ ‖Rᵢ − M‖²_F`), because
/// `‖Rᵢ − M‖²_F = 4 − 4 Re(z̄ᵢ m)`.
///
/// # Errors
/// No rotations, a negative or non-finite weight, all-zero weights, or `z̄ ≈ 0`
/// (e.g. two opposite rotations with equal weights), where every rotation is a mean.
///
/// ```
/// use rotkit::UnitComplex;
/// use rotkit::so2::stats::circular_mean;
/// let m = circular_mean(&[UnitComplex::from_angle(0.1f64), UnitComplex::from_angle(0.5)], None).unwrap();
/// assert!((m.angle() - 0.3).abs() < 1e-15);
/// ```
pub fn circular_mean<T: Real>(z: &[UnitComplex<T>], weights: Option<&[T]>) -> Result<UnitComplex<T>> {
    if z.is_empty() {
        return Err(Error::Invalid("Mean of an empty rotation set is undefined.".into()));
    }
    if let Some(w) = weights {
        if w.len() != z.len() {
            return Err(Error::Invalid(format!(
                "Expected `weights` to have number of values equal to number of rotations, got {} values and {} rotations.",
                w.len(),
                z.len()
            )));
        }
    }
    let (mut s, mut total) = (Complex::new(T::zero(), T::zero()), T::zero());
    for (i, u) in z.iter().enumerate() {
        let w = weights.map_or(T::one(), |w| w[i]);
        if !(w >= T::zero()) || !w.is_finite() {
            return Err(Error::Invalid(format!("`weights` must be non-negative and finite; weights[{i}] is {w}")));
        }
        s = s + u.complex() * w;
        total = total + w;
    }
    if total == T::zero() {
        return Err(Error::Invalid("`weights` must not all be zero: the mean of nothing is undefined".into()));
    }
    if s.re.hypot(s.im) <= T::c(16.0) * T::eps() * total {
        return Err(Error::Invalid(
            "the mean rotation is not unique: the weighted sum of the unit complex numbers is zero".into(),
        ));
    }
    UnitComplex::try_from_complex(s)
}

/// The rotation `R` minimizing `Σ wᵢ |aᵢ − R bᵢ|²` over 2D vectors (Wahba's problem in
/// the plane), and the root of that sum at the optimum.
///
/// With points as complex numbers, `Σ wᵢ aᵢ·(z bᵢ) = Re(z S)` for `S = Σ wᵢ āᵢ bᵢ`, so the
/// optimum is `z = S̄/|S|` and the minimum is `Σ wᵢ(|aᵢ|² + |bᵢ|²) − 2|S|`. One infinite
/// weight makes its pair primary: it is aligned exactly (`z = aₚ b̄ₚ / |aₚ b̄ₚ|`) and left
/// out of the rssd.
///
/// # Errors
/// Different lengths, no pairs, non-finite vectors, a negative/NaN or second infinite
/// weight, or a rotation the data do not determine (`S = 0`: zero vectors, or pairs
/// whose turns cancel).
pub fn align_vectors_2d<T: Real>(a: &[[T; 2]], b: &[[T; 2]], weights: Option<&[T]>) -> Result<(UnitComplex<T>, T)> {
    let n = a.len();
    if b.len() != n {
        return Err(Error::Invalid(format!("Expected inputs `a` and `b` to have the same number of vectors, got {n} and {}", b.len())));
    }
    if n == 0 {
        return Err(Error::Invalid("Expected at least one vector pair in `a` and `b`, got 0".into()));
    }
    for (name, v) in [("a", a), ("b", b)] {
        if let Some(i) = v.iter().position(|x| !(x[0].is_finite() && x[1].is_finite())) {
            return Err(Error::Invalid(format!("`{name}`[{i}] has a non-finite component; expected finite vectors")));
        }
    }
    if let Some(w) = weights {
        if w.len() != n {
            return Err(Error::Invalid(format!(
                "Expected `weights` to have number of values equal to number of input vectors, got {} values and {n} vectors.",
                w.len()
            )));
        }
        if let Some(i) = w.iter().position(|x| !(*x >= T::zero())) {
            return Err(Error::Invalid(format!("`weights` may not contain negative values (or NaN); weights[{i}] is {}", w[i])));
        }
        if w.iter().filter(|x| x.is_infinite()).count() > 1 {
            return Err(Error::Invalid("Only one infinite weight is allowed".into()));
        }
    }
    let wt = |i: usize| weights.map_or(T::one(), |w| w[i]);
    let c = |v: [T; 2]| Complex::new(v[0], v[1]);
    let primary = (0..n).find(|&i| wt(i).is_infinite());
    let (s, scale) = match primary {
        Some(p) => {
            let s = c(a[p]).conj() * c(b[p]);
            (s, c(a[p]).norm() * c(b[p]).norm())
        }
        None => (0..n).fold((Complex::new(T::zero(), T::zero()), T::zero()), |(s, m), i| {
            (s + c(a[i]).conj() * c(b[i]) * wt(i), m + wt(i) * c(a[i]).norm() * c(b[i]).norm())
        }),
    };
    if !(s.norm() > T::c(16.0) * T::eps() * scale) {
        return Err(Error::Invalid(
            "the optimal rotation is not uniquely defined for the given vectors: they are zero, zero-weighted, \
             or their turns cancel"
                .into(),
        ));
    }
    let z = UnitComplex::try_from_complex(s.conj())?;
    let mut ssd = T::zero();
    for i in (0..n).filter(|&i| !wt(i).is_infinite()) {
        let e = z.rotate(c(b[i]));
        ssd = ssd + wt(i) * (c(a[i]) - e).norm_sqr();
    }
    Ok((z, ssd.sqrt()))
}
