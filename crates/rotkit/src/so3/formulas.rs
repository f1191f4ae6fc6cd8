//! The formulas of composition, rotation and the rotation matrix, over [`Lane`]s.
//!
//! Each is written once. [`UnitQuaternion`](super::UnitQuaternion)'s methods call them
//! with `f64` (a float32 rotation widened first), and the batch kernels of
//! `batch::so3` with `f64` or a SIMD vector, so one value and a batch give the same
//! bits. The functions named `*_stored` take a rotation as stored with precision `T`
//! and pick the formula for it:
//!
//! | stored as | compose                   | rotate                 | read (matrix, ...)   |
//! |-----------|---------------------------|------------------------|----------------------|
//! | `f64`     | [`compose_compensated`]   | [`rotate`]             | as is                |
//! | `f32`     | [`mul_near_unit`]         | [`rotate_near_unit`]   | [`near_unit`] first  |
//!
//! A float32 rotation is unit only to float32 rounding (`|q|² = 1 ± 1e-7`), and a
//! formula that assumes `|q| = 1` would carry that error into its result; the `f32`
//! forms take a Newton step for `1/|q|` in f64 first (or alongside), which leaves
//! 1e-14, far below the float32 rounding of the result. The `f64` forms need no step.

use crate::lanes::Lane;
use crate::{Quaternion, Real};

type V<L> = [L; 3];
type M3<L> = [[L; 3]; 3];

/// The Hamilton product `p q` (the notes §7.2), each component's four terms summed
/// as two fused pairs: `w = (ae − bf) − (cg + dh)`, `x = (af + be) + (ch − dg)`,
/// `y = (df + ce) + (ag − bh)`, `z = (de − cf) + (ah + bg)` with `p = a + bi + cj + dk`,
/// `q = e + fi + gj + hk`. Two roundings fewer per component than the plain sum, and
/// half the dependent chain.
#[inline(always)]
pub fn hamilton<L: Lane>(p: Quaternion<L>, q: Quaternion<L>) -> Quaternion<L> {
    let (a, b, c, d) = (p.w, p.x, p.y, p.z);
    let (e, f, g, h) = (q.w, q.x, q.y, q.z);
    Quaternion {
        w: (-b).mul_add(f, a * e) - d.mul_add(h, c * g),
        x: a.mul_add(f, b * e) + (-d).mul_add(g, c * h),
        y: d.mul_add(f, c * e) + (-b).mul_add(h, a * g),
        z: (-c).mul_add(f, d * e) + a.mul_add(h, b * g),
    }
}

/// `|q|²` as `(x² + y²) + (z² + w²)`, each pair fused: the norms of the Newton factors
/// in [`mul_near_unit`] and [`rotate_near_unit`] (two short chains, where the algebra's
/// `Quaternion::norm2` sums in one chain with `w²` last, for accuracy near the identity).
#[inline(always)]
fn norm2_pairs<L: Lane>(q: Quaternion<L>) -> L {
    q.y.mul_add(q.y, q.x * q.x) + q.w.mul_add(q.w, q.z * q.z)
}

/// `q (3 − |q|²)/2`: one Newton step for `q/|q|` with no square root or division, for
/// a `q` unit to a few ulps of float32 (`|q|² = 1 + δ`): the result is unit to `O(δ²)`.
#[inline(always)]
pub fn near_unit<L: Lane>(q: Quaternion<L>) -> Quaternion<L> {
    let k = q.w.splat(0.5) * (q.w.splat(3.0) - q.norm2_lanes());
    q.scale(k)
}

/// A rotation stored with precision `T`, as the formulas read it: float32 rotations
/// made unit by [`near_unit`], float64 ones as they are.
#[inline(always)]
pub fn read_stored<T: Real, L: Lane>(q: Quaternion<L>) -> Quaternion<L> {
    if T::NARROW {
        near_unit(q)
    } else {
        q
    }
}

/// The same rotation with `w ≥ 0`; when `w = 0`, the first non-zero of `x, y, z` made
/// positive (scipy's `as_quat(canonical=True)`). Sign flips only: exact.
#[inline(always)]
pub fn canonical<L: Lane>(q: Quaternion<L>) -> Quaternion<L> {
    q.neg_if(canonical_flip(q))
}

/// The lanes where [`canonical`] negates `q`.
#[inline(always)]
pub fn canonical_flip<L: Lane>(q: Quaternion<L>) -> L::Mask {
    let zero = q.w.splat(0.0);
    let (w0, x0, y0) = (q.w.eq(zero), q.x.eq(zero), q.y.eq(zero));
    (!w0 & q.w.lt(zero)) | (w0 & !x0 & q.x.lt(zero)) | (w0 & x0 & !y0 & q.y.lt(zero)) | (w0 & x0 & y0 & q.z.lt(zero))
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
fn dot4<L: Lane>(x: [L; 4], y: [L; 4]) -> (L, L) {
    let (h1, h3) = (x[1] * y[1], x[3] * y[3]);
    let (l1, l3) = (x[1].mul_add(y[1], -h1), x[3].mul_add(y[3], -h3));
    let (a, b) = (x[0].mul_add(y[0], h1), x[2].mul_add(y[2], h3));
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e + (l1 + l3))
}

/// The unit quaternion of `p q` for quaternions `p`, `q` unit to a few ulps of f64:
/// what `UnitQuaternion * UnitQuaternion` computes for float64 rotations.
///
/// Each component of the Hamilton product is kept as `hi + lo` ([`dot4`]). The product
/// is then divided by its norm to first order: `P (1 − δ/2)` with `δ = |P|² − 1`, taken
/// as `|hi|² − 1` by a chain of FMAs plus `2 hi·lo` (the `O(δ²)` rest is 1e-31), and each
/// component is rounded once as `hi + (hi (−δ/2) + lo)`. Measured against mpmath (3000
/// pairs per set, random, small-angle and near-π operands): 0.62 eps max, where the
/// plain product with a Newton step gave 1.07 and scipy 1.08. The renormalization
/// matters: each product moves the norm by a few ulps, and in chains such as
/// `r = r * s * r` that error compounds geometrically (regression: scipy's
/// `test_multiplication_stability`).
#[inline(always)]
pub fn compose_compensated<L: Lane>(p: Quaternion<L>, q: Quaternion<L>) -> Quaternion<L> {
    let (a, b, c, d) = (p.w, p.x, p.y, p.z);
    let (e, f, g, h) = (q.w, q.x, q.y, q.z);
    // w = ae − bf − cg − dh, x = be + af − dg + ch, y = ce + df + ag − bh,
    // z = de − cf + bg + ah, each as (first pair) + (second pair).
    let w = dot4([a, -b, -c, -d], [e, f, g, h]);
    let x = dot4([b, a, c, -d], [e, f, h, g]);
    let y = dot4([c, a, d, -b], [e, g, f, h]);
    let z = dot4([d, a, b, -c], [e, h, g, f]);
    let (one, half) = (a.splat(1.0), a.splat(0.5));
    let n2m1 = x.0.mul_add(x.0, y.0.mul_add(y.0, z.0.mul_add(z.0, w.0.mul_add(w.0, -one))));
    // hi·lo is a correction of 1e-17: summed as a tree, to shorten the chain (its
    // rounding is 1e-33). t = −δ/2 = −(n2m1/2 + hi·lo), rounded once.
    let hl = x.0.mul_add(x.1, y.0 * y.1) + z.0.mul_add(z.1, w.0 * w.1);
    let t = (-hl) - half * n2m1;
    Quaternion { w: round_dd(w, t), x: round_dd(x, t), y: round_dd(y, t), z: round_dd(z, t) }
}

/// `hi + (hi t + lo)`: a component `hi + lo` scaled by `1 + t`, rounded once.
#[inline(always)]
fn round_dd<L: Lane>((hi, lo): (L, L), t: L) -> L {
    hi + hi.mul_add(t, lo)
}

/// `p q` for rotations unit to float32 rounding, computed in f64: the [`hamilton`]
/// product times the Newton factor `(3 − |p|²|q|²)/2` (`|pq|² = |p|²|q|²`, so the factor
/// of [`near_unit`] comes from the operands' norms, alongside the product rather than
/// after it: the float32 kernel was bound by that chain). Its rounding errors, about
/// 1e-16, are far below the float32 rounding that follows.
#[inline(always)]
pub fn mul_near_unit<L: Lane>(p: Quaternion<L>, q: Quaternion<L>) -> Quaternion<L> {
    let s = p.w.splat(-0.5).mul_add(norm2_pairs(p) * norm2_pairs(q), p.w.splat(1.5));
    hamilton(p, q).scale(s)
}

/// The composition of two rotations stored with precision `T` (see the module table).
#[inline(always)]
pub fn compose_stored<T: Real, L: Lane>(p: Quaternion<L>, q: Quaternion<L>) -> Quaternion<L> {
    if T::NARROW {
        mul_near_unit(p, q)
    } else {
        compose_compensated(p, q)
    }
}

/// `a × b`, each component `aᵢbⱼ − aⱼbᵢ` with the first product fused.
#[inline(always)]
pub fn cross<L: Lane>(a: V<L>, b: V<L>) -> V<L> {
    [a[1].mul_add(b[2], -(a[2] * b[1])), a[2].mul_add(b[0], -(a[0] * b[2])), a[0].mul_add(b[1], -(a[1] * b[0]))]
}

/// `a · b`.
#[inline(always)]
pub fn dot3<L: Lane>(a: V<L>, b: V<L>) -> L {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The rotation matrix of a unit quaternion, row-major, with `M v == q v q*`:
///
/// ```text
/// [ w² + x² − y² − z²   2(xy − wz)          2(xz + wy)        ]
/// [ 2(xy + wz)          w² − x² + y² − z²   2(yz − wx)        ]
/// [ 2(xz − wy)          2(yz + wx)          w² − x² − y² + z² ]
/// ```
///
/// The diagonal is written as differences of squares rather than `1 − 2(y² + z²)`:
/// for a quarter turn such as `(w, z) = (√½, √½)` the squares cancel exactly and the
/// entry is exactly 0, where `1 − 2·0.5000000000000001` leaves 2.2e-16 (as scipy does).
#[inline(always)]
pub fn to_matrix<L: Lane>(q: Quaternion<L>) -> M3<L> {
    let Quaternion { w, x, y, z } = q;
    let two = w.splat(2.0);
    let (ww, xx, yy, zz) = (w * w, x * x, y * y, z * z);
    let (xy, xz, yz) = (x * y, x * z, y * z);
    let (wx, wy, wz) = (w * x, w * y, w * z);
    [
        [xx - yy - zz + ww, two * (xy - wz), two * (xz + wy)],
        [two * (xy + wz), -xx + yy - zz + ww, two * (yz - wx)],
        [two * (xz - wy), two * (yz + wx), -xx - yy + zz + ww],
    ]
}

/// `M v` for a row-major 3×3 `M`.
///
/// Each row is summed as `(m₀v₀ + m₂v₂) + m₁v₁`, the order numpy's `einsum` uses (and so
/// scipy's `apply`): no order is more accurate in general, and with this one rotkit and
/// scipy give the same bits for the same matrix, so their accuracy reports differ only
/// where the formulas do.
#[inline(always)]
pub fn mat_vec<L: Lane>(m: &M3<L>, v: V<L>) -> V<L> {
    [
        m[0][0] * v[0] + m[0][2] * v[2] + m[0][1] * v[1],
        m[1][0] * v[0] + m[1][2] * v[2] + m[1][1] * v[1],
        m[2][0] * v[0] + m[2][2] * v[2] + m[2][1] * v[1],
    ]
}

/// `q v q*` for a unit quaternion `q`: the vector `v` turned by the rotation.
///
/// Two forms, each where it is the more accurate (measured over 2·10⁵ vectors against
/// an 80-bit reference, benchmarks/accuracy_large.py):
/// - below a quarter turn (`w² ≥ ½`), `v + (w t + u × t)` with `t = 2 u × v`: the
///   correction to `v` is small and `v` itself is not rounded (small angles: 0.92 eps,
///   where the matrix gives 1.79);
/// - above it, `M v` with `M` from [`to_matrix`], whose diagonal is written as
///   differences of squares: the cross form adds terms of size |v| and 2|v| that cancel
///   near π (5.4 and 6.1 eps on random and near-π rotations, where the matrix gives 3.0
///   and 3.3).
///
/// Both are computed and one is selected, with no data-dependent branch (the cross form
/// only if it is finite: its `t` overflows for |v| past half the range).
#[inline(always)]
pub fn rotate<L: Lane>(q: Quaternion<L>, v: V<L>) -> V<L> {
    let by_matrix = mat_vec(&to_matrix(q), v);
    let u = [q.x, q.y, q.z];
    let c = cross(u, v);
    let t = [c[0] + c[0], c[1] + c[1], c[2] + c[2]];
    let ut = cross(u, t);
    let by_cross = [v[0] + q.w.mul_add(t[0], ut[0]), v[1] + q.w.mul_add(t[1], ut[1]), v[2] + q.w.mul_add(t[2], ut[2])];
    let small = q.w.splat(0.5).le(q.w * q.w) & by_cross[0].is_finite() & by_cross[1].is_finite() & by_cross[2].is_finite();
    [L::select(small, by_cross[0], by_matrix[0]), L::select(small, by_cross[1], by_matrix[1]), L::select(small, by_cross[2], by_matrix[2])]
}

/// `q v q*` for a rotation unit to float32 rounding (`|q|² = 1 + δ`), in f64, by the
/// cross form `v + (w t + u × t)/|q|²`, `t = 2 u × v`, with `1/|q|² ≈ 2 − |q|²` (one
/// Newton step for the reciprocal: off by `δ²`, about 1e-14).
///
/// That is `rotate(near_unit(q), v)`'s cross form to O(δ²): both terms of the correction
/// are quadratic in `q`, so normalizing `q` scales them by `1/|q|²`, and the factor can
/// be applied once at the end, alongside the products rather than before them. The
/// matrix form that [`rotate`] takes above a quarter turn is not needed: its
/// cancellation costs a few f64 ulps, far below the float32 rounding of the result, and
/// float32 vectors cannot overflow f64 here.
#[inline(always)]
pub fn rotate_near_unit<L: Lane>(q: Quaternion<L>, v: V<L>) -> V<L> {
    let k = q.w.splat(2.0) - norm2_pairs(q);
    let u = [q.x, q.y, q.z];
    let c = cross(u, v);
    let t = [c[0] + c[0], c[1] + c[1], c[2] + c[2]];
    let ut = cross(u, t);
    [k.mul_add(q.w.mul_add(t[0], ut[0]), v[0]), k.mul_add(q.w.mul_add(t[1], ut[1]), v[1]), k.mul_add(q.w.mul_add(t[2], ut[2]), v[2])]
}

/// The vector `v` turned by a rotation stored with precision `T` (see the module table).
#[inline(always)]
pub fn rotate_stored<T: Real, L: Lane>(q: Quaternion<L>, v: V<L>) -> V<L> {
    if T::NARROW {
        rotate_near_unit(q, v)
    } else {
        rotate(q, v)
    }
}
