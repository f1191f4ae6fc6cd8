//! The float trait every rotkit type is generic over, and the norms without overflow.

use crate::lanes::{Lane, Mask};
use core::fmt::{Debug, Display};
#[cfg(not(feature = "std"))]
#[allow(unused_imports)]
use num_traits::Float as _;
use num_traits::{Float, FloatConst};

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// `f32` or `f64`: the scalar of every rotkit type. Sealed: rotkit's formulas are
/// written and checked for these two.
///
/// Either way the formulas compute in f64: float32 values are widened where they are
/// read, computed in f64 and rounded once where they are stored, as glibc's `float`
/// functions and scipy do. A float32 result is then correctly rounded or nearly so,
/// and float32 arrays still move half the bytes of float64 ones. On targets whose FPU
/// has no f64 arithmetic that costs software emulation; rotkit chooses the accuracy.
pub trait Real:
    Float + FloatConst + Debug + Display + core::fmt::LowerExp + Default + Send + Sync + 'static + core::iter::Sum + sealed::Sealed
{
    /// Whether this type is narrower than f64 (float32): its values are unit only to
    /// its own rounding, and the formulas that need `|q| = 1` take a Newton step in f64
    /// first ([`UnitQuaternion::from_near_unit`](crate::UnitQuaternion::from_near_unit)).
    const NARROW: bool;
    /// The least magnitude in f64 that [`narrow`](Real::narrow) takes to infinity:
    /// `2¹²⁸ − 2¹⁰³` for f32 (`f32::MAX` plus half its ulp, which rounds up: the last
    /// bit of `f32::MAX` is odd), infinity for f64. A result is representable in `Self`
    /// exactly when its magnitude is below this.
    const INF_FROM: f64;
    /// Converts a literal. Exact for the small constants used by the Taylor branches.
    fn c(x: f64) -> Self;
    /// Machine epsilon of the type.
    fn eps() -> Self {
        Self::epsilon()
    }
    /// `self` as f64 (exact).
    fn widen(self) -> f64;
    /// The nearest `Self` to `x` (round to nearest; out of range gives ±inf).
    fn narrow(x: f64) -> Self;

    #[doc(hidden)]
    /// `s` as `f64`s when `Self` is `f64` (for the kernels' row transposes).
    fn as_f64s(s: &[Self]) -> Option<&[f64]>;
    #[doc(hidden)]
    /// `s` as `f32`s when `Self` is `f32`.
    fn as_f32s(s: &[Self]) -> Option<&[f32]>;
    #[doc(hidden)]
    /// [`as_f64s`](Real::as_f64s), writable.
    fn as_f64s_mut(s: &mut [Self]) -> Option<&mut [f64]>;
    #[doc(hidden)]
    /// [`as_f32s`](Real::as_f32s), writable.
    fn as_f32s_mut(s: &mut [Self]) -> Option<&mut [f32]>;
}

impl Real for f32 {
    const NARROW: bool = true;
    const INF_FROM: f64 = 340282356779733661637539395458142568448.0; // 2^128 - 2^103
    #[inline(always)]
    fn c(x: f64) -> Self {
        x as f32
    }
    #[inline(always)]
    fn widen(self) -> f64 {
        self as f64
    }
    #[inline(always)]
    fn narrow(x: f64) -> f32 {
        x as f32
    }
    #[inline(always)]
    fn as_f64s(_: &[f32]) -> Option<&[f64]> {
        None
    }
    #[inline(always)]
    fn as_f32s(s: &[f32]) -> Option<&[f32]> {
        Some(s)
    }
    #[inline(always)]
    fn as_f64s_mut(_: &mut [f32]) -> Option<&mut [f64]> {
        None
    }
    #[inline(always)]
    fn as_f32s_mut(s: &mut [f32]) -> Option<&mut [f32]> {
        Some(s)
    }
}

impl Real for f64 {
    const NARROW: bool = false;
    const INF_FROM: f64 = f64::INFINITY;
    #[inline(always)]
    fn c(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn widen(self) -> f64 {
        self
    }
    #[inline(always)]
    fn narrow(x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn as_f64s(s: &[f64]) -> Option<&[f64]> {
        Some(s)
    }
    #[inline(always)]
    fn as_f32s(_: &[f64]) -> Option<&[f32]> {
        None
    }
    #[inline(always)]
    fn as_f64s_mut(s: &mut [f64]) -> Option<&mut [f64]> {
        Some(s)
    }
    #[inline(always)]
    fn as_f32s_mut(_: &mut [f64]) -> Option<&mut [f32]> {
        None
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

/// `√(a² + b² + c² + d²)` without overflow or underflow.
///
/// Summed as `((a² + b²) + c²) + d²`. Where that sum is finite and at least
/// `4 · MIN_POSITIVE` it is the result's square (squares that fell into the subnormal
/// range carry an absolute error of at most `4 · 2⁻¹⁰⁷⁵`, below half an ulp of it);
/// otherwise the components are scaled by `2⁶⁰⁰` (tiny) or `2⁻⁶⁰⁰` (huge) first and the
/// root scaled back: powers of two, so the scaling itself is exact. (That path runs
/// only when some lane needs it.)
#[inline(always)]
pub fn norm4_lanes<L: Lane>(a: L, b: L, c: L, d: L) -> L {
    let one = a.splat(1.0);
    let n2 = sum_squares(a, b, c, d, one);
    let tiny = n2.lt(a.splat(4.0 * f64::MIN_POSITIVE));
    let huge = !n2.is_finite();
    if !(tiny | huge).any() {
        // The common case, the same bits as the scaled path with a scale of 1.
        return n2.sqrt();
    }
    let up = a.splat(f64::from_bits(0x657 << 52)); // 2^600
    let down = a.splat(f64::from_bits(0x1a7 << 52)); // 2^-600
    let s = L::select(tiny, up, L::select(huge, down, one));
    let scaled = L::select(tiny | huge, sum_squares(a, b, c, d, s), n2);
    let r = scaled.sqrt() * L::select(tiny, down, L::select(huge, up, one));
    // An infinite component gives +inf even beside a NaN, as C's `hypot`.
    let inf = a.splat(f64::INFINITY);
    let any_inf = a.abs().eq(inf) | b.abs().eq(inf) | c.abs().eq(inf) | d.abs().eq(inf);
    L::select(any_inf, inf, r)
}

/// `((a s)² + (b s)²) + (c s)²) + (d s)²`.
#[inline(always)]
fn sum_squares<L: Lane>(a: L, b: L, c: L, d: L, s: L) -> L {
    let (a, b, c, d) = (a * s, b * s, c * s, d * s);
    ((a * a + b * b) + c * c) + d * d
}

/// `hypot` of four numbers without overflow or underflow ([`norm4_lanes`] at `T`'s
/// precision: computed in f64 and rounded once).
#[inline(always)]
pub fn norm4<T: Real>(a: T, b: T, c: T, d: T) -> T {
    T::narrow(norm4_lanes(a.widen(), b.widen(), c.widen(), d.widen()))
}

/// `hypot` of three numbers without overflow or underflow.
#[inline]
pub fn norm3<T: Real>(a: T, b: T, c: T) -> T {
    norm4(a, b, c, T::zero())
}
