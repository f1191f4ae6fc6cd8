//! The complex product and conjugate over [`Lane`]s: what [`UnitComplex`](super::UnitComplex)
//! composes and turns points with, and what the rigid motions of the plane
//! (`se2::formulas`) are built from.
//!
//! Complex numbers are `[re, im]` pairs here (a lane type is not a `num_traits::Num`,
//! so `num_complex::Complex<L>` has no product). The product is the textbook one,
//! `(a + bi)(c + di) = (ac − bd) + (ad + bc)i`, with no fused operation: the same
//! operations, in the same order, as `num_complex`'s `Complex * Complex`, so a
//! rotation composed here has the bits it had before the formula moved here.

use crate::lanes::Lane;

/// A complex number `re + im i` as `[re, im]`.
pub type C<L> = [L; 2];

/// `a b = (a₀b₀ − a₁b₁) + (a₀b₁ + a₁b₀) i`.
#[inline(always)]
pub fn mul<L: Lane>(a: C<L>, b: C<L>) -> C<L> {
    [a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]]
}

/// `ā = a₀ − a₁ i` (exact: a sign flip). For a unit number, the inverse rotation.
#[inline(always)]
pub fn conj<L: Lane>(a: C<L>) -> C<L> {
    [a[0], -a[1]]
}
