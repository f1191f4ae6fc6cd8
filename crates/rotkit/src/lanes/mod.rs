//! The number types every formula of rotkit is written over, once: a single `f64`, or a
//! SIMD vector of f64 lanes.
//!
//! A formula such as the compensated quaternion product is a generic function over
//! [`Lane`]. The scalar API ([`UnitQuaternion`](crate::UnitQuaternion) and the rest)
//! calls it with `f64`; the batch kernels call the same function with `f64` on the
//! portable backend and with a vector of four f64 lanes on the SIMD one
//! ([`crate::batch::dispatch`]). Every operation of the trait is an IEEE-754 operation
//! with one rounding (or none), so the three give the same bits for the same inputs.
//!
//! | operation                | one rounding?                                     |
//! |--------------------------|---------------------------------------------------|
//! | `+ - * /`, `sqrt`        | yes, as IEEE-754 requires                         |
//! | [`Lane::mul_add`]        | yes: always fused (hardware FMA, or libm's `fma`) |
//! | `-x`, `abs`, `copysign`  | exact (sign bit only)                             |
//! | comparisons, `select`    | exact                                             |
//!
//! float32 data are widened to f64 where they are read and rounded once where they are
//! stored ([`Real::widen`](crate::Real::widen)), so one set of formulas, over f64 lanes,
//! serves both storage types: a float32 result is then correctly rounded or nearly so.
//! (Eight f32 lanes would be twice as wide, but the error-free transformations and the
//! polynomial constants of the formulas are f64's.)
//!
//! Constants enter through [`Lane::splat`], which takes `self` so that a vector lane
//! type can only be made from a vector that exists: a SIMD vector exists only inside a
//! function compiled for its instructions (see `lanes::simd`).
//!
//! | file        | holds                                                           |
//! |-------------|-----------------------------------------------------------------|
//! | `mod.rs`    | [`Lane`], [`Mask`] and their scalar implementations             |
//! | `simd.rs`   | the vector lane over `pulp` (with `std`, x86-64 and aarch64)    |
//! | `atan2.rs`  | `atan2` to within 0.7 ulp with no branch, table or call         |
//! | `series.rs` | `sin(h)/h` and `cos h` of a half angle by polynomials           |

mod atan2;
mod series;
#[cfg(all(feature = "std", any(target_arch = "x86_64", target_arch = "aarch64")))]
pub(crate) mod simd;

pub(crate) use atan2::atan2_nonneg;
pub use atan2::{atan2, atan2_minus_half_pi};
pub use series::half_angle_sincos;
pub(crate) use series::PI2;

use core::ops::{Add, BitAnd, BitOr, BitXor, Div, Mul, Neg, Not, Sub};

/// Runs `f`, a formula of the scalar API, with [`Lane::mul_add`] as the CPU's FMA
/// instruction where it has one.
///
/// The default x86-64 target does not assume FMA, so there `f64::mul_add` is a call to
/// libm's `fma` (26 of them in one compensated product). With `std` on x86-64, `f` is
/// instead inlined into a copy compiled for FMA when the CPU reports it (a cached
/// check). Both are the same exactly rounded operation: the bits do not change, only
/// the time. Measured on the 2-core EPYC (Zen 1) of docs/benchmarks.md, ns per call
/// before → after: `a * b` 115 → 36, `q * v` 48 → 29, `slerp` 390 → 128, `to_euler`
/// 170 → 50, `from_rotvec` 69 → 35, `Quaternion * Quaternion` 37 → 8.
///
/// The closure must be `#[inline(always)]`: a closure that is not inlined keeps its
/// libm calls.
#[inline(always)]
pub fn fused<R>(f: impl FnOnce() -> R) -> R {
    #[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "fma")))]
    if std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: `with_fma` needs only the FMA instructions, which the CPU has (checked
        // on the line above).
        return unsafe { with_fma(f) };
    }
    f()
}

/// `f()` compiled with FMA enabled: `f` is inlined here, so its `mul_add`s become
/// `vfmadd` instructions.
#[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "fma")))]
#[target_feature(enable = "fma")]
#[inline]
fn with_fma<R>(f: impl FnOnce() -> R) -> R {
    f()
}

/// A per-lane boolean: `bool` for one value, a bit mask for a vector.
pub trait Mask: Copy + BitAnd<Output = Self> + BitOr<Output = Self> + BitXor<Output = Self> + Not<Output = Self> {
    /// True if any lane is true.
    fn any(self) -> bool;
}

impl Mask for bool {
    #[inline(always)]
    fn any(self) -> bool {
        self
    }
}

/// An `f64`, or a vector of f64 lanes computed lane by lane: what every formula of
/// rotkit is written over.
///
/// # Contract
/// Every method rounds as IEEE-754 does for the single operation it names (once, or
/// not at all), so an implementation for a vector type gives in each lane the bits the
/// scalar implementation gives. In particular [`mul_add`](Lane::mul_add) is fused on
/// every implementation, and [`max`](Lane::max), [`min`](Lane::min) are defined by
/// [`select`](Lane::select), not by the hardware's `max`, whose NaN and signed-zero
/// rules differ between instruction sets.
pub trait Lane: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self> {
    /// The result of a comparison.
    type Mask: Mask;

    /// The constant `x` in a lane of the same kind as `self`.
    fn splat(self, x: f64) -> Self;
    /// `self · a + b` with one rounding.
    fn mul_add(self, a: Self, b: Self) -> Self;
    /// The correctly rounded square root.
    fn sqrt(self) -> Self;
    /// `|self|`.
    fn abs(self) -> Self;
    /// `|self|` with the sign of `sign`.
    fn copysign(self, sign: Self) -> Self;
    /// `self < o`.
    fn lt(self, o: Self) -> Self::Mask;
    /// `self <= o`.
    fn le(self, o: Self) -> Self::Mask;
    /// `self == o`.
    fn eq(self, o: Self) -> Self::Mask;
    /// Whether the sign bit is set (`-0.0` included).
    fn is_sign_negative(self) -> Self::Mask;
    /// `if m { a } else { b }`, lane by lane.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;

    /// `self > o`.
    #[inline(always)]
    fn gt(self, o: Self) -> Self::Mask {
        o.lt(self)
    }
    /// `self >= o`.
    #[inline(always)]
    fn ge(self, o: Self) -> Self::Mask {
        o.le(self)
    }
    /// Neither NaN nor infinite: `self − self` is 0 exactly then.
    #[inline(always)]
    #[allow(clippy::eq_op)] // x − x is the test: NaN for inf and NaN, 0 otherwise
    fn is_finite(self) -> Self::Mask {
        (self - self).eq(self.splat(0.0))
    }
    /// The larger of the two; `o` when they compare equal or either is NaN.
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Self::select(self.gt(o), self, o)
    }
    /// The smaller of the two; `o` when they compare equal or either is NaN.
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Self::select(self.lt(o), self, o)
    }
    /// `-self` where `m` holds, else `self` (a sign flip: exact).
    #[inline(always)]
    fn neg_if(self, m: Self::Mask) -> Self {
        Self::select(m, -self, self)
    }
    /// A mask that is false in every lane.
    #[inline(always)]
    fn none(self) -> Self::Mask {
        self.lt(self)
    }
}

macro_rules! scalar_lane {
    ($t:ty) => {
        impl Lane for $t {
            type Mask = bool;
            #[inline(always)]
            fn splat(self, x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn mul_add(self, a: Self, b: Self) -> Self {
                // A fused multiply-add: the instruction where the target has it, else
                // libm's correctly rounded `fma` (`core` has no software fallback).
                #[cfg(feature = "std")]
                return <$t>::mul_add(self, a, b);
                #[cfg(not(feature = "std"))]
                return num_traits::Float::mul_add(self, a, b);
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                #[cfg(feature = "std")]
                return <$t>::sqrt(self);
                #[cfg(not(feature = "std"))]
                return num_traits::Float::sqrt(self);
            }
            #[inline(always)]
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
            #[inline(always)]
            fn copysign(self, sign: Self) -> Self {
                <$t>::copysign(self, sign)
            }
            #[inline(always)]
            fn lt(self, o: Self) -> bool {
                self < o
            }
            #[inline(always)]
            fn le(self, o: Self) -> bool {
                self <= o
            }
            #[inline(always)]
            fn eq(self, o: Self) -> bool {
                self == o
            }
            #[inline(always)]
            fn is_sign_negative(self) -> bool {
                <$t>::is_sign_negative(self)
            }
            #[inline(always)]
            fn select(m: bool, a: Self, b: Self) -> Self {
                if m {
                    a
                } else {
                    b
                }
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            #[inline(always)]
            fn neg_if(self, m: bool) -> Self {
                // The sign bit flipped by an xor, not a branch: the mask of a sign test
                // (`canonical`) is a coin toss, which a branch mispredicts half the time.
                <$t>::from_bits(self.to_bits() ^ ((m as u64) << 63))
            }
        }
    };
}
scalar_lane!(f64);

#[cfg(test)]
mod tests {
    use super::*;

    /// The provided methods agree with the scalar ones they stand for.
    #[test]
    fn provided_methods_agree_with_the_scalar_operations() {
        let xs = [0.0, -0.0, 1.5, -2.0, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 1e-310];
        for &x in &xs {
            assert_eq!(Lane::is_finite(x), x.is_finite(), "{x}");
            for &y in &xs {
                if !x.is_nan() && !y.is_nan() && x != y {
                    assert_eq!(Lane::max(x, y), x.max(y));
                    assert_eq!(Lane::min(x, y), x.min(y));
                }
                assert_eq!(Lane::gt(x, y), x > y);
                assert_eq!(Lane::ge(x, y), x >= y);
            }
        }
        assert!(!Lane::none(f64::NAN));
    }
}
