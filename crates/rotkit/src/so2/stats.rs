//! Averaging and least-squares alignment of 2D rotations, in closed form.

#![allow(clippy::neg_cmp_op_on_partial_ord)] // `!(x > y)` is deliberate: it is also true for NaN.

use super::UnitComplex;
use crate::error::WeightError;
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
        return Err(Error::TooFew { what: "rotations to average", min: 1, got: 0 });
    }
    if let Some(w) = weights {
        if w.len() != z.len() {
            return Err(Error::LengthMismatch { what: "weights (one per rotation)", expected: z.len(), got: w.len() });
        }
    }
    let (mut s, mut total) = (Complex::new(T::zero(), T::zero()), T::zero());
    for (i, u) in z.iter().enumerate() {
        let w = weights.map_or(T::one(), |w| w[i]);
        if !(w >= T::zero()) {
            return Err(WeightError::Negative { index: i, value: w.to_f64().unwrap_or(f64::NAN) }.into());
        }
        if !w.is_finite() {
            return Err(WeightError::NonFinite { index: i, value: w.to_f64().unwrap_or(f64::NAN) }.into());
        }
        s = s + u.complex() * w;
        total = total + w;
    }
    if total == T::zero() {
        return Err(WeightError::AllZero.into());
    }
    if s.re.hypot(s.im) <= T::c(16.0) * T::eps() * total {
        return Err(Error::NotUnique { what: "the mean" });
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
        return Err(Error::LengthMismatch { what: "vectors in b (one per vector in a)", expected: n, got: b.len() });
    }
    if n == 0 {
        return Err(Error::TooFew { what: "vector pairs", min: 1, got: 0 });
    }
    for (name, v) in [("vector in a", a), ("vector in b", b)] {
        if v.iter().any(|x| !(x[0].is_finite() && x[1].is_finite())) {
            return Err(Error::NonFinite { what: name });
        }
    }
    if let Some(w) = weights {
        if w.len() != n {
            return Err(Error::LengthMismatch { what: "weights (one per vector pair)", expected: n, got: w.len() });
        }
        if let Some(i) = w.iter().position(|x| !(*x >= T::zero())) {
            return Err(WeightError::Negative { index: i, value: w[i].to_f64().unwrap_or(f64::NAN) }.into());
        }
        if w.iter().filter(|x| x.is_infinite()).count() > 1 {
            return Err(WeightError::TwoInfinite.into());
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
        return Err(Error::NotUnique { what: "the alignment" });
    }
    let z = UnitComplex::try_from_complex(s.conj())?;
    let mut ssd = T::zero();
    for i in (0..n).filter(|&i| !wt(i).is_infinite()) {
        let e = z.rotate(c(b[i]));
        ssd = ssd + wt(i) * (c(a[i]) - e).norm_sqr();
    }
    Ok((z, ssd.sqrt()))
}
