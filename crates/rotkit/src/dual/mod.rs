//! Dual quaternions `q = r + ε d` with `ε² = 0` (and `ε` commuting with everything):
//! the algebra in which a unit dual quaternion is a rigid motion, `r` its rotation and
//! `d = ½ t r` its translation ([`RigidTransform::to_dual_quat`]).
//!
//! | operation            | formula                                                |
//! |----------------------|--------------------------------------------------------|
//! | product              | `(r₁ + ε d₁)(r₂ + ε d₂) = r₁r₂ + ε (r₁d₂ + d₁r₂)`      |
//! | quaternion conjugate | `r* + ε d*`                                            |
//! | dual conjugate       | `r − ε d`                                              |
//! | norm (a dual number) | `|r| + ε (r·d)/|r|`                                    |
//! | inverse              | `r⁻¹ − ε r⁻¹ d r⁻¹`                                    |
//! | `exp`, `log`         | the quaternion `exp`/`log` of `r`, with `ε` times their derivative along `d` |
//!
//! `f(r + ε d) = f(r) + ε Df(r)[d]` holds for every power series `f` (each power
//! `(r + ε d)ⁿ = rⁿ + ε Σ rᵏ d rⁿ⁻¹⁻ᵏ` is the derivative of `rⁿ` along `d`), so `exp` and
//! `log` are the quaternion closed forms evaluated on dual numbers (forward-mode
//! differentiation), with series where the closed forms would divide 0 by 0. Every
//! operation computes in f64 and rounds once to `T`.

use crate::{Error, Quaternion, Real, Result, RigidTransform};
use core::ops::{Add, Mul, Neg, Sub};
#[cfg(not(feature = "std"))]
#[allow(unused_imports)]
use num_traits::Float as _;

/// A dual quaternion `real + ε dual`.
///
/// ```
/// use rotkit::{DualQuaternion, Quaternion, RigidTransform, UnitQuaternion};
/// let quarter = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2)?;
/// let a = DualQuaternion::from_rigid(RigidTransform::from_parts([1.0, 0.0, 0.0], quarter));
/// let b = DualQuaternion::from_rigid(RigidTransform::from_translation([0.0, 2.0, 0.0]));
/// let t = (a * b).to_rigid()?; // first b, then a: (0, 2, 0) turned to (-2, 0, 0), then + (1, 0, 0)
/// assert!((t.translation()[0] + 1.0).abs() < 1e-15 && t.translation()[1].abs() < 1e-15);
/// # Ok::<(), rotkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DualQuaternion<T> {
    /// The real part.
    pub real: Quaternion<T>,
    /// The dual part, the coefficient of `ε`.
    pub dual: Quaternion<T>,
}

/// A dual number `a + ε b`, f64: the arithmetic of [`DualQuaternion::exp`] and
/// [`DualQuaternion::log`].
#[derive(Clone, Copy)]
struct Dn {
    a: f64,
    b: f64,
}

impl Dn {
    fn mul(self, o: Dn) -> Dn {
        Dn { a: self.a * o.a, b: self.a.mul_add(o.b, self.b * o.a) }
    }
}

/// `sin x / x` and its derivative `(x cos x − sin x)/x²`, with Taylor series below
/// `x² = 1/16` (the first omitted terms below 1e-17 of the sums).
fn sinc_and_derivative(x: f64) -> (f64, f64) {
    let x2 = x * x;
    if x2 < 1.0 / 16.0 {
        let s = [1.0, -1.0 / 6.0, 1.0 / 120.0, -1.0 / 5040.0, 1.0 / 362_880.0, -1.0 / 39_916_800.0];
        // d/dx Σ cₖ x²ᵏ = x Σ 2k cₖ x²⁽ᵏ⁻¹⁾.
        let d = [-2.0 / 6.0, 4.0 / 120.0, -6.0 / 5040.0, 8.0 / 362_880.0, -10.0 / 39_916_800.0, 12.0 / 6_227_020_800.0];
        let p = s.iter().rev().fold(0.0_f64, |acc, &c| acc.mul_add(x2, c));
        let dp = d.iter().rev().fold(0.0_f64, |acc, &c| acc.mul_add(x2, c));
        (p, x * dp)
    } else {
        let (s, c) = x.sin_cos();
        (s / x, (x * c - s) / x2)
    }
}

/// `g(z) = atan(√z)/√z` and `g'(z)` for `0 ≤ z` below [`SMALL_Z`], by their series.
fn atan_ratio_series(z: f64) -> (f64, f64) {
    // g = Σ (−z)ᵏ/(2k + 1); g' = Σ (k + 1)(−1)ᵏ⁺¹ zᵏ/(2k + 3).
    let mut g = 0.0;
    let mut dg = 0.0;
    for k in (0..14).rev() {
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        g = g * z + sign / (2 * k + 1) as f64;
        dg = dg * z - sign * (k + 1) as f64 / (2 * k + 3) as f64;
    }
    (g, dg)
}

/// Below this `z = |v|²/w²` the logarithm's `atan2(|v|, w)/|v|` and its derivative are
/// taken from their series in `z` (14 terms: the first omitted is below 1e-19), where
/// the closed form's derivative would lose `1/z` of its digits.
const SMALL_Z: f64 = 0.04;

impl<T: Real> DualQuaternion<T> {
    /// `real + ε dual`.
    pub fn new(real: Quaternion<T>, dual: Quaternion<T>) -> Self {
        Self { real, dual }
    }

    /// The identity `1 + ε 0`.
    pub fn one() -> Self {
        Self::new(Quaternion::one(), Quaternion::zero())
    }

    /// The unit dual quaternion of a rigid motion ([`RigidTransform::to_dual_quat`]).
    pub fn from_rigid(t: RigidTransform<T>) -> Self {
        let (r, d) = t.to_dual_quat();
        Self::new(r, d)
    }

    /// The rigid motion, normalizing first as [`RigidTransform::try_from_dual_quat`] does.
    ///
    /// # Errors
    /// [`Error::ZeroNorm`] for a zero real part; [`Error::NonFinite`].
    pub fn to_rigid(self) -> Result<RigidTransform<T>> {
        RigidTransform::try_from_dual_quat(self.real, self.dual)
    }

    /// The quaternion conjugate `r* + ε d*`: for a unit dual quaternion, the inverse.
    pub fn conj(self) -> Self {
        Self::new(self.real.conj(), self.dual.conj())
    }

    /// The dual conjugate `r − ε d`.
    pub fn dual_conj(self) -> Self {
        Self::new(self.real, -self.dual)
    }

    /// The norm, a dual number `(|r|, (r·d)/|r|)`; `(0, 0)` for a zero real part (the
    /// norm of `ε d` is `√(ε²|d|²) = 0`).
    pub fn norm(self) -> (T, T) {
        let (r, d) = (self.real.wide(), self.dual.wide());
        let n = r.norm();
        let m = if n == 0.0 { 0.0 } else { r.dot(d) / n };
        (T::narrow(n), T::narrow(m))
    }

    /// `q⁻¹ = r⁻¹ − ε r⁻¹ d r⁻¹`.
    ///
    /// # Errors
    /// [`Error::ZeroNorm`] for a zero real part (a pure dual has no inverse);
    /// [`Error::NonFinite`].
    pub fn try_inverse(self) -> Result<Self> {
        self.check()?;
        let (r, d) = (self.real.wide(), self.dual.wide());
        let ri = r.try_inverse()?;
        Ok(Self::new(Quaternion::narrowed(ri), Quaternion::narrowed(-(ri * d * ri))))
    }

    /// `q / |q|`, a unit dual quaternion: `r/n + ε (d/n − r m/n²)` for the norm
    /// `n + ε m`. (Its real part is unit and `r·d = 0`, the conditions of a rigid motion.)
    ///
    /// # Errors
    /// [`Error::ZeroNorm`] for a zero real part; [`Error::NonFinite`].
    pub fn try_normalize(self) -> Result<Self> {
        self.check()?;
        let (r, d) = (self.real.wide(), self.dual.wide());
        let n = r.norm();
        if n == 0.0 {
            return Err(Error::ZeroNorm { what: "real part of the dual quaternion" });
        }
        let m = r.dot(d) / n;
        Ok(Self::new(Quaternion::narrowed(r * (1.0 / n)), Quaternion::narrowed(d * (1.0 / n) - r * (m / (n * n)))))
    }

    /// The exponential `exp(r) + ε Dexp(r)[d]` (see the module notes): for a pure dual
    /// quaternion `½(ω + ε v)`, the unit dual quaternion of the motion with exponential
    /// coordinates `(ω, v)`.
    pub fn exp(self) -> Self {
        let (r, d) = (self.real.wide(), self.dual.wide());
        let (ua, ub) = ([r.x, r.y, r.z], [d.x, d.y, d.z]);
        let na = crate::scalar::norm3(ua[0], ua[1], ua[2]);
        let nb = if na == 0.0 { 0.0 } else { crate::so3::formulas::dot3(ua, ub) / na };
        let ew = Dn { a: r.w.exp(), b: r.w.exp() * d.w };
        let (sa, sd) = sinc_and_derivative(na);
        let cos_n = Dn { a: na.cos(), b: -na.sin() * nb };
        let s = ew.mul(Dn { a: sa, b: sd * nb });
        let w = ew.mul(cos_n);
        let v = |k: usize| s.mul(Dn { a: ua[k], b: ub[k] });
        let (x, y, z) = (v(0), v(1), v(2));
        Self::new(Quaternion::narrowed(Quaternion::new(w.a, x.a, y.a, z.a)), Quaternion::narrowed(Quaternion::new(w.b, x.b, y.b, z.b)))
    }

    /// The principal logarithm `log(r) + ε Dlog(r)[d]` (see the module notes), the
    /// inverse of [`exp`](Self::exp) where the rotation angle of `r` is below 2π.
    ///
    /// # Errors
    /// [`Error::ZeroNorm`] for a zero real part; [`Error::Undefined`] where the real
    /// part is a negative real number (the branch point: every axis is as good);
    /// [`Error::NonFinite`].
    pub fn log(self) -> Result<Self> {
        self.check()?;
        let (r, d) = (self.real.wide(), self.dual.wide());
        let qn = r.norm();
        if qn == 0.0 {
            return Err(Error::ZeroNorm { what: "real part of the dual quaternion" });
        }
        let (va, vb) = ([r.x, r.y, r.z], [d.x, d.y, d.z]);
        let na = crate::scalar::norm3(va[0], va[1], va[2]);
        if na == 0.0 && r.w < 0.0 {
            return Err(Error::Undefined { what: "the logarithm at a negative real part" });
        }
        // ln|q| as a dual number.
        let lw = Dn { a: qn.ln(), b: r.dot(d) / (qn * qn) };
        // s = atan2(|v|, w)/|v| as a dual number; its derivative along d takes |v|² = z w²
        // so that nothing divides by |v| where it is small.
        let vv = crate::so3::formulas::dot3(va, vb);
        let s = if r.w > 0.0 && na * na < SMALL_Z * r.w * r.w {
            let w = r.w;
            let z = na * na / (w * w);
            let (g, dg) = atan_ratio_series(z);
            // s = g(z)/w with z = |v|²/w²: ∂s/∂w = −(g + 2 z g')/w², ∂s/∂|v|² = g'/w³.
            Dn { a: g / w, b: -(g + 2.0 * z * dg) / (w * w) * d.w + dg / (w * w * w) * (2.0 * vv) }
        } else {
            let nb = vv / na;
            let aa = na.atan2(r.w);
            let ab = (r.w * nb - na * d.w) / (na * na + r.w * r.w);
            let sa = aa / na;
            Dn { a: sa, b: (ab - sa * nb) / na }
        };
        let v = |k: usize| s.mul(Dn { a: va[k], b: vb[k] });
        let (x, y, z) = (v(0), v(1), v(2));
        Ok(Self::new(
            Quaternion::narrowed(Quaternion::new(lw.a, x.a, y.a, z.a)),
            Quaternion::narrowed(Quaternion::new(lw.b, x.b, y.b, z.b)),
        ))
    }

    /// `q^t = exp(t log q)` for any real `t`.
    ///
    /// # Errors
    /// Those of [`log`](Self::log), and [`Error::NonFinite`] for a NaN or infinite `t`.
    pub fn powf(self, t: T) -> Result<Self> {
        if !t.is_finite() {
            return Err(Error::NonFinite { what: "exponent" });
        }
        let l = self.log()?;
        let t = t.widen();
        let (r, d) = (l.real.wide() * t, l.dual.wide() * t);
        Ok(DualQuaternion::<f64>::new(r, d).exp().narrow())
    }

    fn check(self) -> Result<()> {
        let all = self.real.to_wxyz().into_iter().chain(self.dual.to_wxyz());
        if all.into_iter().all(|c| c.is_finite()) {
            Ok(())
        } else {
            Err(Error::NonFinite { what: "dual quaternion" })
        }
    }
}

impl DualQuaternion<f64> {
    fn narrow<T: Real>(self) -> DualQuaternion<T> {
        DualQuaternion::new(Quaternion::narrowed(self.real), Quaternion::narrowed(self.dual))
    }
}

impl<T: Real> Mul for DualQuaternion<T> {
    type Output = Self;
    /// `r₁r₂ + ε (r₁d₂ + d₁r₂)`, computed in f64 and rounded once.
    fn mul(self, o: Self) -> Self {
        let (a, b, c, d) = (self.real.wide(), self.dual.wide(), o.real.wide(), o.dual.wide());
        Self::new(Quaternion::narrowed(a * c), Quaternion::narrowed(a * d + b * c))
    }
}

impl<T: Real> Add for DualQuaternion<T> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self::new(self.real + o.real, self.dual + o.dual)
    }
}

impl<T: Real> Sub for DualQuaternion<T> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self::new(self.real - o.real, self.dual - o.dual)
    }
}

impl<T: Real> Neg for DualQuaternion<T> {
    type Output = Self;
    fn neg(self) -> Self {
        Self::new(-self.real, -self.dual)
    }
}

impl<T: Real> Mul<T> for DualQuaternion<T> {
    type Output = Self;
    /// Scaling by a real number.
    fn mul(self, s: T) -> Self {
        Self::new(self.real * s, self.dual * s)
    }
}
