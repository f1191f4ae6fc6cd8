//! 3D rotations as unit quaternions (the notes §10–12).
//!
//! | file         | holds                                          |
//! |--------------|------------------------------------------------|
//! | `mod.rs`     | the type, construction, compose, apply         |
//! | `matrix.rs`  | rotation matrices both ways (Shepperd/Markley) |
//! | `rotvec.rs`  | rotation vectors and modified Rodrigues params |
//! | `interp.rs`  | powers, slerp, nlerp, distance                 |
//!
//! Rotations are active: [`UnitQuaternion::rotate`] computes `q v q*`, which
//! turns the vector `v` by the rotation. `a_q_c = a_q_b * b_q_c` composes
//! "first `b_q_c`, then `a_q_b`".

mod interp;
mod matrix;
mod rotvec;
pub mod align; pub mod mean; pub mod spline; // issue 4: averaging, alignment, keyframe interpolation

pub use matrix::{det3, polar3};

use crate::{Quaternion, Real, Result};
use core::ops::Mul;

/// A rotation of 3D space stored as a unit quaternion.
///
/// Invariant: the 2-norm of the quaternion is 1 within a few ulps. Every
/// constructor but [`new_unchecked`](Self::new_unchecked) establishes it.
/// `q` and `−q` are the same rotation; nothing here assumes a sign unless it says so.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct UnitQuaternion<T>(Quaternion<T>);

/// # Construction
impl<T: Real> UnitQuaternion<T> {
    /// The identity rotation `1 + 0i + 0j + 0k`.
    pub fn identity() -> Self {
        Self(Quaternion::one())
    }

    /// Trusts that `|q| = 1`. Everything downstream silently gives wrong results otherwise.
    #[inline(always)]
    pub fn new_unchecked(q: Quaternion<T>) -> Self {
        Self(q)
    }

    /// A quaternion already unit to a few ulps (`|q|² = 1 + δ`), made unit to `O(δ²)` by
    /// one Newton step for `1/√(|q|²)`: `q (3 − |q|²)/2`, with no square root or division,
    /// so loops over it still vectorize. For the drift of products, and for float32
    /// data read in f64.
    #[inline(always)]
    pub fn from_near_unit(q: Quaternion<T>) -> Self {
        Self(q * ((T::c(3.0) - q.norm2()) * T::c(0.5)))
    }

    /// `q/|q|`, or an error for a zero or non-finite `q`.
    ///
    /// ```
    /// use rotkit::{Quaternion, UnitQuaternion};
    /// let r = UnitQuaternion::try_new(Quaternion::new(0.0, 3.0, 4.0, 0.0)).unwrap();
    /// assert_eq!(r.quaternion().to_wxyz(), [0.0, 0.6, 0.8, 0.0]);
    /// assert!(UnitQuaternion::try_new(Quaternion::<f64>::zero()).is_err());
    /// ```
    #[inline]
    pub fn try_new(q: Quaternion<T>) -> Result<Self> {
        Ok(Self(q.try_normalize()?))
    }

    /// Rotation by `angle` radians about the unit `axis` (right hand rule):
    /// `e^{(θ/2) n} = cos(θ/2) + sin(θ/2) n` (the notes §10, with ERRATA.md's half angle).
    ///
    /// # Preconditions
    /// `axis` has unit length.
    #[inline(always)]
    pub fn from_axis_angle(axis: [T; 3], angle: T) -> Self {
        let (s, c) = (angle * T::c(0.5)).sin_cos();
        Self(Quaternion::new(c, s * axis[0], s * axis[1], s * axis[2]))
    }

    /// The underlying unit quaternion.
    #[inline(always)]
    pub fn quaternion(self) -> Quaternion<T> {
        self.0
    }

    /// The same rotation with `w ≥ 0`. When `w = 0` the first non-zero of
    /// `x, y, z` is made positive, as scipy's `as_quat(canonical=True)` does.
    #[inline(always)]
    pub fn canonical(self) -> Self {
        let q = self.0;
        let flip = if q.w != T::zero() {
            q.w < T::zero()
        } else if q.x != T::zero() {
            q.x < T::zero()
        } else if q.y != T::zero() {
            q.y < T::zero()
        } else {
            q.z < T::zero()
        };
        if flip {
            Self(-q)
        } else {
            self
        }
    }
}

/// # Operations
impl<T: Real> UnitQuaternion<T> {
    /// The inverse rotation: the conjugate, since `|q| = 1`.
    #[inline(always)]
    pub fn inverse(self) -> Self {
        Self(self.0.conj())
    }

    /// `q v q*`, the vector `v` turned by this rotation.
    ///
    /// Two forms, each where it is the more accurate (measured over 2·10⁵ vectors against
    /// an 80-bit reference, benchmarks/accuracy_large.py):
    /// - below a quarter turn (`w² ≥ ½`), `v + w t + u × t` with `t = 2 u × v`: the
    ///   correction to `v` is small and `v` itself is not rounded (small angles: 0.92 eps,
    ///   where the matrix gives 1.79);
    /// - above it, `M v` with `M` from [`to_matrix`](Self::to_matrix), whose diagonal is
    ///   written as differences of squares: the cross form adds terms of size |v| and 2|v|
    ///   that cancel near π (5.4 and 6.1 eps on random and near-π rotations, where the
    ///   matrix gives 3.0 and 3.3).
    ///
    /// Both are computed and one is selected, so the batch loop has no data-dependent branch
    /// (the cross form only if it is finite: its `t` overflows for |v| past half the range).
    ///
    /// ```
    /// use rotkit::UnitQuaternion;
    /// let q = UnitQuaternion::from_axis_angle([0.0, 1.0, 0.0], 40f64.to_radians());
    /// let v = q.rotate([-2.0, 7.0, 2.0]);
    /// assert!((v[0] + 0.24651367).abs() < 1e-8 && (v[2] - 2.81766411).abs() < 1e-8);
    /// ```
    #[inline(always)]
    pub fn rotate(self, v: [T; 3]) -> [T; 3] {
        let q = self.0;
        let by_matrix = mat_vec(&self.to_matrix(), v);
        let u = [q.x, q.y, q.z];
        let c = cross(u, v);
        let t = [c[0] + c[0], c[1] + c[1], c[2] + c[2]];
        let ut = cross(u, t);
        let by_cross = [v[0] + (q.w * t[0] + ut[0]), v[1] + (q.w * t[1] + ut[1]), v[2] + (q.w * t[2] + ut[2])];
        // `t` reaches 2|v|: for |v| past half the float range it overflows where M v does not.
        let small = q.w * q.w >= T::c(0.5) && (by_cross[0].is_finite() && by_cross[1].is_finite() && by_cross[2].is_finite());
        [
            if small { by_cross[0] } else { by_matrix[0] },
            if small { by_cross[1] } else { by_matrix[1] },
            if small { by_cross[2] } else { by_matrix[2] },
        ]
    }

    /// `q* v q`, the vector turned by the inverse rotation.
    #[inline(always)]
    pub fn inverse_rotate(self, v: [T; 3]) -> [T; 3] {
        self.inverse().rotate(v)
    }
}

impl<T: Real> Mul for UnitQuaternion<T> {
    type Output = Self;
    /// Composition: `(a * b).rotate(v) == a.rotate(b.rotate(v))`.
    ///
    /// Computed as [`compose_compensated`]: the Hamilton product with its rounding
    /// errors carried, then renormalized, so the result is nearly the correctly rounded
    /// unit quaternion of the exact product of the operands. The renormalization matters:
    /// each product moves the norm by a few ulps, and in chains such as `r = r * s * r`
    /// that error compounds geometrically (regression: scipy's
    /// `test_multiplication_stability`).
    #[inline(always)]
    fn mul(self, rhs: Self) -> Self {
        Self(compose_compensated(self.0, rhs.0))
    }
}

/// `x₀y₀ + x₁y₁ + x₂y₂ + x₃y₃` as an unevaluated sum `hi + lo`: two fused pairs
/// `x₀y₀ + x₁y₁` and `x₂y₂ + x₃y₃`, joined by Knuth's error-free TwoSum, with the exact
/// rounding errors of the two unfused products (`fma(x, y, −xy)`) added to `lo`.
///
/// Not a full Dot2 (Ogita, Rump and Oishi 2005, which also carries the two fused
/// roundings at three more TwoSums): against an mpmath reference on 3000 pairs per
/// input set, composition through this kept 0.62 eps max where Dot2 kept 0.55 and the
/// plain product 1.07, at 1.6× the plain product's operations where Dot2 takes 2.5×.
#[inline(always)]
fn dot4<T: Real>(x: [T; 4], y: [T; 4]) -> (T, T) {
    let (h1, h3) = (x[1] * y[1], x[3] * y[3]);
    let (l1, l3) = (x[1].mul_add(y[1], -h1), x[3].mul_add(y[3], -h3));
    let (a, b) = (x[0].mul_add(y[0], h1), x[2].mul_add(y[2], h3));
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e + (l1 + l3))
}

/// The unit quaternion of `p q` for quaternions `p`, `q` unit to a few ulps: what
/// `UnitQuaternion * UnitQuaternion` computes.
///
/// Each component of the Hamilton product (the notes §7.2) is kept as `hi + lo`
/// ([`dot4`]). The product is then divided by its norm to first order:
/// `P (1 − δ/2)` with `δ = |P|² − 1`, taken as `|hi|² − 1` by a chain of FMAs plus
/// `2 hi·lo` (the `O(δ²)` rest is 1e-31), and each component is rounded once as
/// `hi + (hi (−δ/2) + lo)`. Measured against mpmath (3000 pairs per set, random,
/// small-angle and near-π operands): 0.62 eps max, where the plain product with a
/// Newton step gave 1.07 and scipy 1.08. The AVX2 build of the batch kernel
/// (`batch::simd::compose_f64`) performs these operations in this order, lane-wise.
#[inline(always)]
pub fn compose_compensated<T: Real>(p: Quaternion<T>, q: Quaternion<T>) -> Quaternion<T> {
    let (a, b, c, d) = (p.w, p.x, p.y, p.z);
    let (e, f, g, h) = (q.w, q.x, q.y, q.z);
    // w = ae − bf − cg − dh, x = be + af − dg + ch, y = ce + df + ag − bh,
    // z = de − cf + bg + ah, each as (first pair) + (second pair).
    let w = dot4([a, -b, -c, -d], [e, f, g, h]);
    let x = dot4([b, a, c, -d], [e, f, h, g]);
    let y = dot4([c, a, d, -b], [e, g, f, h]);
    let z = dot4([d, a, b, -c], [e, h, g, f]);
    let (one, half) = (T::one(), T::c(0.5));
    let n2m1 = x.0.mul_add(x.0, y.0.mul_add(y.0, z.0.mul_add(z.0, w.0.mul_add(w.0, -one))));
    // hi·lo is a correction of 1e-17: summed as a tree, to shorten the chain (its
    // rounding is 1e-33). t = −δ/2 = −(n2m1/2 + hi·lo), rounded once.
    let hl = x.0.mul_add(x.1, y.0 * y.1) + z.0.mul_add(z.1, w.0 * w.1);
    let t = (-hl) - half * n2m1;
    let r = |(hi, lo): (T, T)| hi + hi.mul_add(t, lo);
    Quaternion::new(r(w), r(x), r(y), r(z))
}

/// `M v` for a row-major 3×3 `M`.
///
/// Each row is summed as `(m₀v₀ + m₂v₂) + m₁v₁`, the order numpy's `einsum` uses (and so
/// scipy's `apply`): no order is more accurate in general, and with this one rotkit and
/// scipy give the same bits for the same matrix, so their accuracy reports differ only
/// where the formulas do.
#[inline(always)]
pub fn mat_vec<T: Real>(m: &[[T; 3]; 3], v: [T; 3]) -> [T; 3] {
    [
        m[0][0] * v[0] + m[0][2] * v[2] + m[0][1] * v[1],
        m[1][0] * v[0] + m[1][2] * v[2] + m[1][1] * v[1],
        m[2][0] * v[0] + m[2][2] * v[2] + m[2][1] * v[1],
    ]
}

/// `a × b`.
#[inline(always)]
pub fn cross<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// `a · b`.
#[inline(always)]
pub fn dot3<T: Real>(a: [T; 3], b: [T; 3]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
