//! The complex product, the rotations' composition and the conjugate over [`Lane`]s: what [`UnitComplex`](super::UnitComplex)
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

/// The composition of two rotations unit to a few ulps: [`mul`] times the Newton
/// factor `(3 − |ab|²)/2`, so that the result is unit to `O(δ²)` (`|ab|² = 1 + δ`).
/// Without it each product moves the norm by a few ulps, and in chains such as
/// `r = r * s * r`, where the norm's error doubles every step, it grows geometrically:
/// 6e-8 after 30 steps, 3.5e29 after 60 (found building `RigidTransform2D`; scipy's
/// `test_multiplication_stability` is the same test for 3D rotations).
#[inline(always)]
pub fn compose<L: Lane>(a: C<L>, b: C<L>) -> C<L> {
    let p = mul(a, b);
    let n2 = p[1].mul_add(p[1], p[0] * p[0]);
    let k = p[0].splat(-0.5).mul_add(n2, p[0].splat(1.5));
    [p[0] * k, p[1] * k]
}

/// `ā = a₀ − a₁ i` (exact: a sign flip). For a unit number, the inverse rotation.
#[inline(always)]
pub fn conj<L: Lane>(a: C<L>) -> C<L> {
    [a[0], -a[1]]
}
