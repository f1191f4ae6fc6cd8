//! [`Lane`] for a vector of f64 lanes of any `pulp` instruction set ([`pulp::Simd`]):
//! AVX2 + FMA on x86-64 (four lanes), NEON on aarch64 (two).
//!
//! `pulp` makes SIMD safe: its instruction-set tokens (`pulp::x86::V3`, ...) exist only
//! where the CPU has the instructions, and code that receives one runs compiled for
//! them. [`F64s`] carries its token, so a vector, and every constant made from one with
//! [`Lane::splat`], can only exist in such code. `pulp`'s `mul_add_f64s` is the fused
//! multiply-add on every instruction set (its `mul_add_e_f64s` is the unfused one that
//! this module never uses), which is what makes each lane's bits those of the scalar
//! formula.

use super::{Lane, Mask};
use core::ops::{Add, BitAnd, BitOr, BitXor, Div, Mul, Neg, Not, Sub};
use pulp::Simd;

/// Four (AVX2) or two (NEON) f64 lanes, with the token of their instruction set.
#[derive(Clone, Copy, Debug)]
pub(crate) struct F64s<S: Simd>(pub S, pub S::f64s);

/// The mask of [`F64s`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct M64s<S: Simd>(S, S::m64s);

macro_rules! binop {
    ($tr:ident, $f:ident, $op:ident) => {
        impl<S: Simd> $tr for F64s<S> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                F64s(self.0, self.0.$op(self.1, o.1))
            }
        }
    };
}
binop!(Add, add, add_f64s);
binop!(Sub, sub, sub_f64s);
binop!(Mul, mul, mul_f64s);
binop!(Div, div, div_f64s);

impl<S: Simd> Neg for F64s<S> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        F64s(self.0, self.0.neg_f64s(self.1))
    }
}

impl<S: Simd> BitAnd for M64s<S> {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        M64s(self.0, self.0.and_m64s(self.1, o.1))
    }
}
impl<S: Simd> BitOr for M64s<S> {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        M64s(self.0, self.0.or_m64s(self.1, o.1))
    }
}
impl<S: Simd> BitXor for M64s<S> {
    type Output = Self;
    #[inline(always)]
    fn bitxor(self, o: Self) -> Self {
        M64s(self.0, self.0.xor_m64s(self.1, o.1))
    }
}
impl<S: Simd> Not for M64s<S> {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        M64s(self.0, self.0.not_m64s(self.1))
    }
}
impl<S: Simd> Mask for M64s<S> {
    #[inline(always)]
    fn any(self) -> bool {
        let bits: S::u64s = self.0.transmute_u64s_m64s(self.1);
        bytemuck_any(self.0, bits)
    }
}

/// Whether any lane of `bits` is non-zero.
#[inline(always)]
fn bytemuck_any<S: Simd>(s: S, bits: S::u64s) -> bool {
    let _ = s;
    pulp::bytemuck::cast_slice::<S::u64s, u64>(core::slice::from_ref(&bits)).iter().any(|&b| b != 0)
}

impl<S: Simd> Lane for F64s<S> {
    type Mask = M64s<S>;
    #[inline(always)]
    fn splat(self, x: f64) -> Self {
        F64s(self.0, self.0.splat_f64s(x))
    }
    #[inline(always)]
    fn mul_add(self, a: Self, b: Self) -> Self {
        F64s(self.0, self.0.mul_add_f64s(self.1, a.1, b.1))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F64s(self.0, self.0.sqrt_f64s(self.1))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F64s(self.0, self.0.abs_f64s(self.1))
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        let s = self.0;
        let bit = s.splat_f64s(-0.0);
        F64s(s, s.or_f64s(s.abs_f64s(self.1), s.and_f64s(sign.1, bit)))
    }
    #[inline(always)]
    fn lt(self, o: Self) -> M64s<S> {
        M64s(self.0, self.0.less_than_f64s(self.1, o.1))
    }
    #[inline(always)]
    fn le(self, o: Self) -> M64s<S> {
        M64s(self.0, self.0.less_than_or_equal_f64s(self.1, o.1))
    }
    #[inline(always)]
    fn eq(self, o: Self) -> M64s<S> {
        M64s(self.0, self.0.equal_f64s(self.1, o.1))
    }
    #[inline(always)]
    fn is_sign_negative(self) -> M64s<S> {
        // The sign bit moved to the top of a u64 lane, compared as a signed integer.
        let s = self.0;
        let bits: S::i64s = s.transmute_i64s_f64s(self.1);
        M64s(s, s.less_than_i64s(bits, s.splat_i64s(0)))
    }
    #[inline(always)]
    fn select(m: M64s<S>, a: Self, b: Self) -> Self {
        F64s(a.0, a.0.select_f64s(m.1, a.1, b.1))
    }
    #[inline(always)]
    fn neg_if(self, m: M64s<S>) -> Self {
        // The sign bit where the mask is set, flipped: one `and` and one `xor`, where the
        // default's negation and blend take two operations and a dependent select.
        let s = self.0;
        let bits: S::f64s = s.transmute_f64s_u64s(s.transmute_u64s_m64s(m.1));
        F64s(s, s.xor_f64s(self.1, s.and_f64s(bits, s.splat_f64s(-0.0))))
    }
}
