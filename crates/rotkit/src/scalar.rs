//! The float trait every rotkit type is generic over.

use core::fmt::{Debug, Display};
use num_traits::{Float, FloatConst};

/// `f32` or `f64`: the scalar of every rotkit type.
///
/// One generic code path serves both widths, so each formula is written once.
pub trait Real:
    Float + FloatConst + Debug + Display + core::fmt::LowerExp + Default + Send + Sync + 'static + core::iter::Sum
{
    /// Converts a literal. Exact for the small constants used by the Taylor branches.
    fn c(x: f64) -> Self;
    /// Machine epsilon of the type.
    fn eps() -> Self {
        Self::epsilon()
    }
    /// The type the batch kernels compute in: `f64` for both widths. float32 data are
    /// read, widened in registers, computed in f64 and rounded once when stored (as
    /// glibc's `float` functions and scipy do), so a float32 result is correctly
    /// rounded or nearly so, and still moves half the bytes of float64.
    type Wide: Real;
    /// `self` in the wide type (exact).
    fn widen(self) -> Self::Wide;
    /// The nearest `Self` to `x` (round to nearest; out of range gives ±inf).
    fn narrow(x: Self::Wide) -> Self;
}

impl Real for f32 {
    #[inline(always)]
    fn c(x: f64) -> Self {
        x as f32
    }
    type Wide = f64;
    #[inline(always)]
    fn widen(self) -> f64 {
        self as f64
    }
    #[inline(always)]
    fn narrow(x: f64) -> f32 {
        x as f32
    }
}

impl Real for f64 {
    #[inline(always)]
    fn c(x: f64) -> Self {
        x
    }
    type Wide = f64;
    #[inline(always)]
    fn widen(self) -> f64 {
        self
    }
    #[inline(always)]
    fn narrow(x: f64) -> f64 {
        x
    }
}

/// `sin(x)/x`, accurate near 0, where a Taylor branch avoids the 0/0.
#[inline]
pub fn sinc<T: Real>(x: T) -> T {
    // Below x^2 < eps the quadratic term is already below half an ulp of 1;
    // the quartic branch keeps full precision up to x ~ eps^(1/4).
    let x2 = x * x;
    if x2 < T::eps().sqrt() {
        T::one() - x2 / T::c(6.0) + x2 * x2 / T::c(120.0)
    } else {
        x.sin() / x
    }
}

/// `hypot` of four numbers without overflow or underflow: the scale is the largest magnitude.
#[inline(always)]
pub fn norm4<T: Real>(a: T, b: T, c: T, d: T) -> T {
    let n2 = a * a + b * b + c * c + d * d;
    // Fast path: no overflow, and squares that fell into the subnormal range carry an
    // absolute error of at most 4 · 2^-1075 (f64), below half an ulp of n2 once
    // n2 ≥ 4 · MIN_POSITIVE. So only sums under that take the scaled path.
    if n2.is_finite() && n2 >= T::c(4.0) * T::min_positive_value() {
        return n2.sqrt();
    }
    let m = a.abs().max(b.abs()).max(c.abs()).max(d.abs());
    if m == T::zero() || !m.is_finite() {
        return if n2.is_nan() && !m.is_infinite() { n2 } else { m };
    }
    let (a, b, c, d) = (a / m, b / m, c / m, d / m);
    m * (a * a + b * b + c * c + d * d).sqrt()
}

/// `hypot` of three numbers without overflow or underflow.
#[inline]
pub fn norm3<T: Real>(a: T, b: T, c: T) -> T {
    norm4(a, b, c, T::zero())
}
