//! Wahba's problem: the rotation that best maps one set of vectors onto another.

#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)] // `!(x > y)` is deliberate: it is also true for NaN.

use super::{cross, dot3, UnitQuaternion};
use crate::error::WeightError;
use crate::linalg::sym_eig;
use crate::scalar::norm3;
use crate::{Error, Quaternion, Real, Result};
#[cfg(not(feature = "std"))]
#[allow(unused_imports)]
use num_traits::Float as _;

/// The result of [`align_vectors`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Alignment<T> {
    /// The rotation `C` minimizing `Σ wᵢ |aᵢ − C bᵢ|²`.
    pub rotation: UnitQuaternion<T>,
    /// The root of the weighted sum of squared distances at the optimum.
    pub rssd: T,
    /// scipy's sensitivity matrix (`None` with an infinite weight or a single pair).
    pub sensitivity: Option<[[T; 3]; 3]>,
}

/// The rotation `C` that best maps the vectors `b` onto `a`, minimizing
/// `Σ wᵢ |aᵢ − C bᵢ|²` (Wahba's problem), as scipy's `Rotation.align_vectors`.
///
/// * Finite weights: Davenport's q-method. With `B = Σ wᵢ aᵢ bᵢᵀ`, the gain
///   `Σ wᵢ aᵢ·C(q)bᵢ = qᵀ K q` is a quadratic form in the quaternion `q = (w, v)`,
///   `K = [[tr B, zᵀ], [z, B + Bᵀ − tr(B) I]]` with `z = Σ wᵢ bᵢ × aᵢ`, and the optimal
///   `q` is its top eigenvector. This is the Kabsch/SVD solution (with the
///   determinant correction) without an SVD: the eigenvalues of `K` are
///   `±s₁ ± s₂ ± s₃'` with an even number of minus signs, where `s₁ ≥ s₂ ≥ |s₃'|` are the
///   singular values of `B` and `s₃' = sign(det B) s₃`, so the singular values,
///   the rssd and scipy's sensitivity matrix `mean(w)/ζ · (κ I + B Bᵀ)` (Markley &
///   Crassidis, *Fundamentals of Spacecraft Attitude Determination*, 2014, §5.5)
///   all follow from the eigenvalues.
/// * One infinite weight, or a single pair: the primary pair is aligned exactly by
///   the minimal rotation, then the rotation about the primary `a` that best aligns
///   the other pairs is applied (a 2D Wahba problem with a closed-form angle).
///   When no other pair constrains that angle it is 0: the minimal rotation.
///
/// # Errors
/// Different lengths, a negative, NaN or second infinite weight, non-finite vectors,
/// a zero primary vector, or (finite weights) a rotation that the data do not
/// determine: `s₂ + s₃' ≈ 0`, as when all vectors are parallel or zero.
pub fn align_vectors<T: Real>(a: &[[T; 3]], b: &[[T; 3]], weights: Option<&[T]>, want_sensitivity: bool) -> Result<Alignment<T>> {
    let n = a.len();
    if b.len() != n {
        return Err(Error::LengthMismatch { what: "vectors in b (one per vector in a)", expected: n, got: b.len() });
    }
    if n == 0 {
        return Err(Error::TooFew { what: "vector pairs", min: 1, got: 0 });
    }
    for (name, v) in [("vector in a", a), ("vector in b", b)] {
        if v.iter().any(|x| !(x[0].is_finite() && x[1].is_finite() && x[2].is_finite())) {
            return Err(Error::NonFinite { what: name });
        }
    }
    let one = [T::one()];
    let w: &[T] = match weights {
        Some(w) => {
            if w.len() != n {
                return Err(Error::LengthMismatch { what: "weights (one per vector pair)", expected: n, got: w.len() });
            }
            if let Some(i) = w.iter().position(|x| !(*x >= T::zero())) {
                return Err(WeightError::Negative { index: i, value: w[i].to_f64().unwrap_or(f64::NAN) }.into());
            }
            w
        }
        None => &one,
    };
    let wt = |i: usize| if weights.is_some() { w[i] } else { T::one() };
    let n_inf = (0..n).filter(|&i| wt(i).is_infinite()).count();
    if n_inf > 1 {
        return Err(WeightError::TwoInfinite.into());
    }
    if n_inf == 1 || n == 1 {
        if want_sensitivity {
            return Err(Error::Undefined { what: "the sensitivity matrix (with an infinite weight or one vector pair)" });
        }
        let p = if n == 1 { 0 } else { (0..n).position(|i| wt(i).is_infinite()).unwrap_or(0) };
        return align_primary(a, b, p, &wt);
    }
    align_davenport(a, b, &wt, want_sensitivity)
}

fn align_davenport<T: Real>(a: &[[T; 3]], b: &[[T; 3]], wt: &impl Fn(usize) -> T, want_sensitivity: bool) -> Result<Alignment<T>> {
    let n = a.len();
    let mut m = [[T::zero(); 3]; 3]; // B = Σ w a bᵀ
    let mut wsum = T::zero();
    for i in 0..n {
        let w = wt(i);
        wsum = wsum + w;
        for r in 0..3 {
            for c in 0..3 {
                m[r][c] = m[r][c] + w * a[i][r] * b[i][c];
            }
        }
    }
    let tr = m[0][0] + m[1][1] + m[2][2];
    let z = [m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]];
    let mut k = [[T::zero(); 4]; 4];
    k[0][0] = tr;
    for r in 0..3 {
        k[0][r + 1] = z[r];
        k[r + 1][0] = z[r];
        for c in 0..3 {
            k[r + 1][c + 1] = m[r][c] + m[c][r];
        }
        k[r + 1][r + 1] = k[r + 1][r + 1] - tr;
    }
    let (lam, vecs) = sym_eig(&k);
    // λ₄ = s₁+s₂+s₃', λ₃ = s₁−s₂−s₃', λ₂ = −s₁+s₂−s₃', λ₁ = −s₁−s₂+s₃' (ascending).
    let s1 = (lam[3] + lam[2]) * T::c(0.5);
    let s2 = (lam[3] + lam[1]) * T::c(0.5);
    let s3 = (lam[3] + lam[0]) * T::c(0.5);
    // s₂ + s₃' = (λ₄ − λ₃)/2: zero exactly when the optimum is not unique.
    let scale = lam[3].abs().max(lam[0].abs());
    if !(lam[3] - lam[2] > T::c(32.0) * T::eps() * scale) {
        return Err(Error::NotUnique { what: "the alignment" });
    }
    let q = Quaternion::from_wxyz([vecs[0][3], vecs[1][3], vecs[2][3], vecs[3][3]]);
    let rotation = UnitQuaternion::try_new(q)?;
    // The residual summed directly, not as `Σ w(|a|² + |b|²) − 2λ_max` (scipy's form):
    // that difference cancels to ~eps·Σ w(|a|² + |b|²) and, under the square root,
    // leaves ~1e-8 of noise where the true rssd is 0 (noiseless data).
    let mut ssd = T::zero();
    for i in 0..n {
        let e = rotation.rotate(b[i]);
        let d = [a[i][0] - e[0], a[i][1] - e[1], a[i][2] - e[2]];
        ssd = ssd + wt(i) * dot3(d, d);
    }
    let rssd = ssd.sqrt();
    let sensitivity = if want_sensitivity {
        let zeta = (s1 + s2) * (s2 + s3) * (s3 + s1);
        let kappa = s1 * s2 + s2 * s3 + s3 * s1;
        let f = wsum / T::c(n as f64) / zeta;
        let mut h = [[T::zero(); 3]; 3];
        for r in 0..3 {
            for c in 0..3 {
                let bbt = m[r][0] * m[c][0] + m[r][1] * m[c][1] + m[r][2] * m[c][2];
                h[r][c] = f * (bbt + if r == c { kappa } else { T::zero() });
            }
        }
        Some(h)
    } else {
        None
    };
    Ok(Alignment { rotation, rssd, sensitivity })
}

/// The minimal rotation taking the direction of `b` to that of `a` (both non-zero):
/// about `b × a` by `θ = atan2(|b × a|, a·b)`, built from the half angle so that it
/// stays accurate near θ = π (where `1 + a·b` cancels). Exactly opposite
/// directions turn by π about `eᵢ × a`, with `eᵢ` the axis where `|a|` is smallest.
pub fn minimal_rotation<T: Real>(a: [T; 3], b: [T; 3]) -> UnitQuaternion<T> {
    let c = cross(b, a);
    let cn = norm3(c[0], c[1], c[2]);
    let half = cn.atan2(dot3(a, b)) * T::c(0.5);
    let axis = if cn > T::zero() {
        [c[0] / cn, c[1] / cn, c[2] / cn]
    } else {
        let ax = [a[0].abs(), a[1].abs(), a[2].abs()];
        let i = if ax[0] <= ax[1] && ax[0] <= ax[2] {
            0
        } else if ax[1] <= ax[2] {
            1
        } else {
            2
        };
        let mut e = [T::zero(); 3];
        e[i] = T::one();
        let p = cross(e, a);
        let pn = norm3(p[0], p[1], p[2]);
        [p[0] / pn, p[1] / pn, p[2] / pn]
    };
    let (s, co) = half.sin_cos();
    UnitQuaternion::new_unchecked(Quaternion::new(co, s * axis[0], s * axis[1], s * axis[2]))
}

fn align_primary<T: Real>(a: &[[T; 3]], b: &[[T; 3]], p: usize, wt: &impl Fn(usize) -> T) -> Result<Alignment<T>> {
    let (ap, bp) = (a[p], b[p]);
    let (na, nb) = (norm3(ap[0], ap[1], ap[2]), norm3(bp[0], bp[1], bp[2]));
    if na == T::zero() || nb == T::zero() {
        return Err(Error::ZeroNorm { what: "primary vector" });
    }
    let ua = [ap[0] / na, ap[1] / na, ap[2] / na];
    let ub = [bp[0] / nb, bp[1] / nb, bp[2] / nb];
    let q_pri = minimal_rotation(ua, ub);
    // The secondary pairs, turned by q_pri, fix the angle φ about ua: the 2D Wahba
    // problem in the plane normal to ua, φ = atan2(Σ w (c × a)·u, Σ w (c·a − (c·u)(a·u))).
    let (mut sn, mut cs) = (T::zero(), T::zero());
    for i in (0..a.len()).filter(|&i| i != p) {
        let c = q_pri.rotate(b[i]);
        let w = wt(i);
        sn = sn + w * dot3(cross(c, a[i]), ua);
        cs = cs + w * (dot3(c, a[i]) - dot3(c, ua) * dot3(a[i], ua));
    }
    let phi = sn.atan2(cs);
    let about = UnitQuaternion::new_unchecked(Quaternion::narrowed(super::axis_angle(ua.map(T::widen), phi.widen())));
    let rotation = if a.len() == 1 { q_pri } else { about * q_pri };
    // The primary pair is aligned exactly and left out of the rssd; a single
    // finite-weight pair keeps its weight.
    let mut ssd = T::zero();
    for i in 0..a.len() {
        let w = wt(i);
        if w.is_infinite() {
            continue;
        }
        let e = rotation.rotate(b[i]);
        let d = [a[i][0] - e[0], a[i][1] - e[1], a[i][2] - e[2]];
        ssd = ssd + w * dot3(d, d);
    }
    Ok(Alignment { rotation, rssd: ssd.sqrt(), sensitivity: None })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rot<T: Real>() -> UnitQuaternion<T> {
        UnitQuaternion::try_new(Quaternion::new(T::c(0.3), T::c(-0.5), T::c(0.7), T::c(0.2))).unwrap()
    }

    macro_rules! both_widths {
        ($name:ident, $body:expr) => {
            #[test]
            fn $name() {
                fn run<T: Real>(tol: f64) {
                    $body(tol, core::marker::PhantomData::<T>);
                }
                run::<f64>(1e-14);
                run::<f32>(1e-5);
            }
        };
    }

    both_widths!(noiseless_data_recovers_the_rotation, |tol: f64, _: core::marker::PhantomData<T>| {
        let c = rot::<T>();
        let b: Vec<[T; 3]> = [[1.0, 2.0, 3.0], [-1.0, 0.5, 0.0], [0.0, 0.0, -2.0]].iter().map(|v| v.map(T::c)).collect();
        let a: Vec<[T; 3]> = b.iter().map(|&v| c.rotate(v)).collect();
        let r = align_vectors(&a, &b, None, true).unwrap();
        assert!(r.rotation.angle_to(c).to_f64().unwrap() < tol);
        assert!(r.rssd.to_f64().unwrap() < tol * 10.0);
    });

    #[test]
    fn minimal_rotation_handles_opposite_vectors() {
        let q = minimal_rotation([1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]);
        assert!((q.magnitude() - core::f64::consts::PI).abs() < 1e-15);
        let v = q.rotate([-1.0, 0.0, 0.0]);
        assert!((v[0] - 1.0).abs() < 1e-15 && v[1].abs() < 1e-15 && v[2].abs() < 1e-15);
    }
}
