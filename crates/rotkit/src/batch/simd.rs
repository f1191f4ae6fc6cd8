//! AVX2 + FMA builds of the float32 compose and apply kernels, and of the compensated
//! float64 compose (at the end of the file).
//!
//! float32 rotations are computed in f64 and rounded once, like every other kernel
//! (see [`Real::Wide`](crate::Real::Wide)), which makes a float32 result correctly
//! rounded or nearly so. Written as a plain loop over the element formula, the f64
//! arithmetic on interleaved float32 rows (`[x, y, z, w]`, `[x, y, z]`) does not
//! vectorize, and float32 then ran slower than float64. Here four elements at a time
//! are transposed into one register per component (structure of arrays: the x of four
//! quaternions, the y, ...), widened to f64, computed lane-wise and rounded back.
//!
//! The formulas are the core's (the Hamilton product, the Newton step of
//! `UnitQuaternion::from_near_unit`, the cross form of `UnitQuaternion::rotate`) with
//! their products fused (FMA), their sums taken as trees and the Newton factor computed
//! beside the product rather than after it: on this Zen 1 machine the loops were bound
//! by the latency of those chains. In f64 the rearrangements change a result by about
//! 1e-16, far below the float32 rounding that follows; `tests/batch_kernels.rs` checks
//! each lane bit for bit against the same formulas written with `f64::mul_add`, and the
//! `batch_f32` fuzz target against the portable loop. The last elements are padded to
//! a block, so every element of a call takes the same path.
//!
//! x86-64 only, chosen at run time ([`available`]); elsewhere, and on CPUs without
//! AVX2, the portable loops of `batch::so3` run (the same formulas unfused).

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;

type Q = [f32; 4];
type V = [f32; 3];

/// Whether this CPU has AVX2 and FMA (`is_x86_feature_detected!` caches the answer).
#[inline(always)]
pub fn available() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

/// Four f64 lanes per component.
#[derive(Clone, Copy)]
struct Q4 {
    x: __m256d,
    y: __m256d,
    z: __m256d,
    w: __m256d,
}
#[derive(Clone, Copy)]
struct V4 {
    x: __m256d,
    y: __m256d,
    z: __m256d,
}

/// The 4×4 transpose of four `__m128` rows.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn transpose4(r0: __m128, r1: __m128, r2: __m128, r3: __m128) -> [__m128; 4] {
    let t0 = _mm_unpacklo_ps(r0, r1); // a0 b0 a1 b1
    let t1 = _mm_unpacklo_ps(r2, r3); // c0 d0 c1 d1
    let t2 = _mm_unpackhi_ps(r0, r1); // a2 b2 a3 b3
    let t3 = _mm_unpackhi_ps(r2, r3);
    [_mm_movelh_ps(t0, t1), _mm_movehl_ps(t1, t0), _mm_movelh_ps(t2, t3), _mm_movehl_ps(t3, t2)]
}

/// Four quaternions `[x, y, z, w]`, widened.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn load_q(q: &[Q; 4]) -> Q4 {
    let p = q.as_ptr().cast::<f32>();
    let [x, y, z, w] = transpose4(_mm_loadu_ps(p), _mm_loadu_ps(p.add(4)), _mm_loadu_ps(p.add(8)), _mm_loadu_ps(p.add(12)));
    Q4 { x: _mm256_cvtps_pd(x), y: _mm256_cvtps_pd(y), z: _mm256_cvtps_pd(z), w: _mm256_cvtps_pd(w) }
}

/// Rounds four quaternions to float32 (to nearest: the default MXCSR mode, as `as f32`).
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn store_q(out: &mut [Q; 4], q: Q4) {
    let p = out.as_mut_ptr().cast::<f32>();
    let [r0, r1, r2, r3] = transpose4(_mm256_cvtpd_ps(q.x), _mm256_cvtpd_ps(q.y), _mm256_cvtpd_ps(q.z), _mm256_cvtpd_ps(q.w));
    _mm_storeu_ps(p, r0);
    _mm_storeu_ps(p.add(4), r1);
    _mm_storeu_ps(p.add(8), r2);
    _mm_storeu_ps(p.add(12), r3);
}

/// `_mm_shuffle_ps` control: lanes `i, j` of the first operand, then `k, l` of the second.
const fn sh(i: i32, j: i32, k: i32, l: i32) -> i32 {
    i | j << 2 | k << 4 | l << 6
}

/// Four vectors, widened. The rows are `a = x0 y0 z0 x1`, `b = y1 z1 x2 y2`,
/// `c = z2 x3 y3 z3`, shuffled into one register per component.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn load_v(v: &[V; 4]) -> V4 {
    let p = v.as_ptr().cast::<f32>();
    let (a, b, c) = (_mm_loadu_ps(p), _mm_loadu_ps(p.add(4)), _mm_loadu_ps(p.add(8)));
    let x = _mm_shuffle_ps::<{ sh(0, 3, 0, 2) }>(a, _mm_shuffle_ps::<{ sh(2, 2, 1, 1) }>(b, c));
    let y = _mm_shuffle_ps::<{ sh(0, 2, 0, 2) }>(_mm_shuffle_ps::<{ sh(1, 1, 0, 0) }>(a, b), _mm_shuffle_ps::<{ sh(3, 3, 2, 2) }>(b, c));
    let z = _mm_shuffle_ps::<{ sh(0, 2, 0, 2) }>(_mm_shuffle_ps::<{ sh(2, 2, 1, 1) }>(a, b), _mm_shuffle_ps::<{ sh(0, 0, 3, 3) }>(c, c));
    V4 { x: _mm256_cvtps_pd(x), y: _mm256_cvtps_pd(y), z: _mm256_cvtps_pd(z) }
}

/// Rounds four vectors to float32 and writes them back as rows (the inverse of [`load_v`]).
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn store_v(out: &mut [V; 4], v: V4) {
    let p = out.as_mut_ptr().cast::<f32>();
    let (x, y, z) = (_mm256_cvtpd_ps(v.x), _mm256_cvtpd_ps(v.y), _mm256_cvtpd_ps(v.z));
    let even = |u: __m128, w: __m128| _mm_shuffle_ps::<{ sh(0, 2, 0, 2) }>(u, w);
    let a = even(_mm_shuffle_ps::<{ sh(0, 0, 0, 0) }>(x, y), _mm_shuffle_ps::<{ sh(0, 0, 1, 1) }>(z, x));
    let b = even(_mm_shuffle_ps::<{ sh(1, 1, 1, 1) }>(y, z), _mm_shuffle_ps::<{ sh(2, 2, 2, 2) }>(x, y));
    let c = even(_mm_shuffle_ps::<{ sh(2, 2, 3, 3) }>(z, x), _mm_shuffle_ps::<{ sh(3, 3, 3, 3) }>(y, z));
    _mm_storeu_ps(p, a);
    _mm_storeu_ps(p.add(4), b);
    _mm_storeu_ps(p.add(8), c);
}

/// `a b + c`.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn fma(a: __m256d, b: __m256d, c: __m256d) -> __m256d {
    _mm256_fmadd_pd(a, b, c)
}
/// `c − a b`.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn fnma(a: __m256d, b: __m256d, c: __m256d) -> __m256d {
    _mm256_fnmadd_pd(a, b, c)
}
/// `a b − c`.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn fms(a: __m256d, b: __m256d, c: __m256d) -> __m256d {
    _mm256_fmsub_pd(a, b, c)
}

/// `|q|² = (x² + y²) + (z² + w²)`.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn norm2(q: Q4) -> __m256d {
    _mm256_add_pd(fma(q.y, q.y, _mm256_mul_pd(q.x, q.x)), fma(q.w, q.w, _mm256_mul_pd(q.z, q.z)))
}

/// The Hamilton product `p q`, each component's four terms summed as two fused pairs:
/// `w = (ae − bf) − (cg + dh)`, `x = (be + af) + (ch − dg)`, `y = (ce + df) + (ag − bh)`,
/// `z = (de − cf) + (bg + ah)`.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn hamilton(p: Q4, q: Q4) -> Q4 {
    let (a, b, c, d) = (p.w, p.x, p.y, p.z);
    let (e, f, g, h) = (q.w, q.x, q.y, q.z);
    let (m, add, sub) = (_mm256_mul_pd, _mm256_add_pd, _mm256_sub_pd);
    Q4 {
        w: sub(fnma(b, f, m(a, e)), fma(d, h, m(c, g))),
        x: add(fma(a, f, m(b, e)), fnma(d, g, m(c, h))),
        y: add(fma(d, f, m(c, e)), fnma(b, h, m(a, g))),
        z: add(fnma(c, f, m(d, e)), fma(a, h, m(b, g))),
    }
}

/// `a × b`, each component `a_i b_j − (a_j b_i)` fused.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn cross(a: V4, b: V4) -> V4 {
    let m = _mm256_mul_pd;
    V4 { x: fms(a.y, b.z, m(a.z, b.y)), y: fms(a.z, b.x, m(a.x, b.z)), z: fms(a.x, b.y, m(a.y, b.x)) }
}

/// `q v q*` for a float32 rotation `q` (unit to float32 rounding, `|q|² = 1 + δ`), by
/// the cross form `v + (w t + u × t)/|q|²`, `t = 2 u × v`, with `1/|q|² ≈ 2 − |q|²`
/// (one Newton step for the reciprocal: off by `δ²`, about 1e-14).
///
/// That is `from_near_unit(q).rotate(v)` to O(δ²): both terms of the correction are
/// quadratic in `q`, so normalizing `q` scales them by `1/|q|²`, and the factor can be
/// applied once at the end, alongside the products rather than before them.
/// `UnitQuaternion::rotate` takes the matrix form above a quarter turn, where the cross
/// form's cancellation costs float64 a few ulps; in f64 for a float32 result that is
/// far below the rounding, and float32 vectors cannot overflow f64 here.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn rotate_near_unit(q: Q4, v: V4) -> V4 {
    let k = _mm256_sub_pd(_mm256_set1_pd(2.0), norm2(q));
    let u = V4 { x: q.x, y: q.y, z: q.z };
    let c = cross(u, v);
    let t = V4 { x: _mm256_add_pd(c.x, c.x), y: _mm256_add_pd(c.y, c.y), z: _mm256_add_pd(c.z, c.z) };
    let ut = cross(u, t);
    V4 { x: fma(k, fma(q.w, t.x, ut.x), v.x), y: fma(k, fma(q.w, t.y, ut.y), v.y), z: fma(k, fma(q.w, t.z, ut.z), v.z) }
}

/// Runs `block` on `n` rows in blocks of `L`; the last `n % L` rows are copied into a
/// block padded with copies of its first row, and only those rows are written back.
#[inline(always)]
fn blocks<const L: usize, A: Copy, B: Copy, O: Copy + Default>(a: &[A], b: &[B], out: &mut [O], mut block: impl FnMut(&[A; L], &[B; L], &mut [O; L])) {
    let n = out.len();
    assert!(a.len() == n && b.len() == n, "simd: operand lengths differ");
    let full = n / L * L;
    let (ab, at) = a.split_at(full);
    let (bb, bt) = b.split_at(full);
    let (ob, ot) = out.split_at_mut(full);
    for ((a4, b4), o4) in ab.as_chunks::<L>().0.iter().zip(bb.as_chunks::<L>().0).zip(ob.as_chunks_mut::<L>().0) {
        block(a4, b4, o4);
    }
    if !ot.is_empty() {
        let pad = |s: &[A]| -> [A; L] { core::array::from_fn(|i| s[if i < s.len() { i } else { 0 }]) };
        let (a4, b4) = (pad(at), core::array::from_fn(|i| bt[if i < bt.len() { i } else { 0 }]));
        let mut o4 = [O::default(); L];
        block(&a4, &b4, &mut o4);
        ot.copy_from_slice(&o4[..ot.len()]);
    }
}

/// `out[i] = a[i] b[i]` for float32 rotations: the Hamilton product in f64, times the
/// Newton factor `(3 − |a|²|b|²)/2` of `UnitQuaternion::from_near_unit` (`|ab|² = |a|²|b|²`,
/// both unit to float32 rounding), rounded once.
///
/// # Safety
/// The CPU must have AVX2 and FMA ([`available`]).
#[target_feature(enable = "avx2,fma")]
pub unsafe fn compose(a: &[Q], b: &[Q], out: &mut [Q]) {
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn one(a: Q4, b: Q4) -> Q4 {
        // |ab|² = |a|²|b|²: the Newton factor from the operands' norms runs alongside the
        // product instead of after it (the loop was bound by that dependency chain).
        let s = fnma(_mm256_set1_pd(0.5), _mm256_mul_pd(norm2(a), norm2(b)), _mm256_set1_pd(1.5));
        let p = hamilton(a, b);
        Q4 { x: _mm256_mul_pd(p.x, s), y: _mm256_mul_pd(p.y, s), z: _mm256_mul_pd(p.z, s), w: _mm256_mul_pd(p.w, s) }
    }
    // Eight elements per step, two independent chains in flight.
    blocks::<8, _, _, _>(a, b, out, |a, b, o| {
        let (a0, a1) = (load_q(a[..4].try_into().unwrap()), load_q(a[4..].try_into().unwrap()));
        let (b0, b1) = (load_q(b[..4].try_into().unwrap()), load_q(b[4..].try_into().unwrap()));
        let (p0, p1) = (one(a0, b0), one(a1, b1));
        let (o0, o1) = o.split_at_mut(4);
        store_q(o0.try_into().unwrap(), p0);
        store_q(o1.try_into().unwrap(), p1);
    });
}

/// `out[i] = q[i] v[i] q[i]*` (or `q[i]* v[i] q[i]` when `inverse`) for float32 data,
/// in f64 by [`rotate_near_unit`], rounded once. The inverse rotation is `q*`, the same
/// rotation as `−q* = (−w, u)`: only the sign of `w` changes.
///
/// # Safety
/// The CPU must have AVX2 and FMA ([`available`]).
#[target_feature(enable = "avx2,fma")]
pub unsafe fn apply(q: &[Q], v: &[V], inverse: bool, out: &mut [V]) {
    let flip = _mm256_set1_pd(if inverse { -0.0 } else { 0.0 });
    blocks::<4, _, _, _>(q, v, out, |q, v, o| {
        let mut r = load_q(q);
        r.w = _mm256_xor_pd(r.w, flip);
        store_v(o, rotate_near_unit(r, load_v(v)));
    });
}

/// [`so3::euler_serial`](super::so3::euler_serial) compiled for AVX2 + FMA: written as
/// a plain loop of branch-free f64 code, which the compiler vectorizes four lanes wide.
///
/// # Safety
/// The CPU must have AVX2 and FMA ([`available`]).
#[target_feature(enable = "avx2,fma")]
pub(super) unsafe fn euler_loop<T: crate::Real<Wide = f64>, const I: usize, const J: usize, const SYM: bool, const EXT: bool>(
    q: &[[T; 4]],
    out: &mut [[T; 3]],
    p: &super::so3::EulerPlan,
) -> bool {
    super::so3::euler_serial::<T, I, J, SYM, EXT>(q, out, p)
}

/// [`so3::slerp_serial`](super::so3::slerp_serial) compiled for AVX2 + FMA.
///
/// # Safety
/// The CPU must have AVX2 and FMA ([`available`]).
#[target_feature(enable = "avx2,fma")]
pub(super) unsafe fn slerp_loop<T: crate::Real<Wide = f64>>(a: &[[T; 4]], b: &[[T; 4]], t: &[T], out: &mut [[T; 4]]) -> bool {
    super::so3::slerp_serial::<T>(a, b, t, out)
}

/// [`vmath::atan2_serial`](super::vmath::atan2_serial) compiled for AVX2 + FMA.
///
/// # Safety
/// The CPU must have AVX2 and FMA ([`available`]).
#[target_feature(enable = "avx2,fma")]
pub(super) unsafe fn atan2_loop(y: &[f64], x: &[f64], out: &mut [f64]) {
    super::vmath::atan2_serial(y, x, out)
}

/// [`vmath::atan2_upper_serial`](super::vmath::atan2_upper_serial) compiled for AVX2 + FMA.
///
/// # Safety
/// The CPU must have AVX2 and FMA ([`available`]).
#[target_feature(enable = "avx2,fma")]
pub(super) unsafe fn atan2_upper_loop(y: &[f64], x: &[f64], offset: bool, out: &mut [f64]) {
    super::vmath::atan2_upper_serial(y, x, offset, out)
}

/// [`so3::rotvec_serial`](super::so3::rotvec_serial) compiled for AVX2 + FMA.
///
/// # Safety
/// The CPU must have AVX2 and FMA ([`available`]).
#[target_feature(enable = "avx2,fma")]
pub(super) unsafe fn rotvec_loop<T: crate::Real<Wide = f64>>(out: &mut [[T; 4]], v: &[[T; 3]]) -> bool {
    super::so3::rotvec_serial::<T>(out, v)
}

// ------------------------------------------------------------------ float64 compose

type Q64 = [f64; 4];

/// Two f64 lanes per component. 128-bit registers, not 256: on Zen 1 a 256-bit operation
/// is split into two, and the compensated product is bound by the latency of its chains
/// (a block of four took about as many split operations as the reorder window holds, so
/// blocks did not overlap). Two lanes, three independent pairs per step: 7.8 ns per
/// element on one core in cache, where four lanes took 8.8 and the portable loop 10.3.
#[derive(Clone, Copy)]
struct P2 {
    x: __m128d,
    y: __m128d,
    z: __m128d,
    w: __m128d,
}

/// `dot4` of `so3::compose_compensated`, lane-wise: `(x₀y₀ + x₁y₁) + (x₂y₂ + x₃y₃)`
/// as `hi + lo`.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn dot4(x: [__m128d; 4], y: [__m128d; 4]) -> (__m128d, __m128d) {
    let (add, sub) = (_mm_add_pd, _mm_sub_pd);
    let (h1, h3) = (_mm_mul_pd(x[1], y[1]), _mm_mul_pd(x[3], y[3]));
    let (l1, l3) = (_mm_fmsub_pd(x[1], y[1], h1), _mm_fmsub_pd(x[3], y[3], h3));
    let (a, b) = (_mm_fmadd_pd(x[0], y[0], h1), _mm_fmadd_pd(x[2], y[2], h3));
    let s = add(a, b);
    let bb = sub(s, a);
    let e = add(sub(a, sub(s, bb)), sub(b, bb));
    (s, add(e, add(l1, l3)))
}

/// `hi + (hi t + lo)`: a component `hi + lo` scaled by `1 + t`, rounded once.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn round_dd((hi, lo): (__m128d, __m128d), t: __m128d) -> __m128d {
    _mm_add_pd(hi, _mm_fmadd_pd(hi, t, lo))
}

/// Two float64 quaternions `[x, y, z, w]` (`p`, `p + 4`), one register per component.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn load_p2(p: *const f64) -> P2 {
    let (xy0, zw0, xy1, zw1) = (_mm_loadu_pd(p), _mm_loadu_pd(p.add(2)), _mm_loadu_pd(p.add(4)), _mm_loadu_pd(p.add(6)));
    P2 { x: _mm_unpacklo_pd(xy0, xy1), y: _mm_unpackhi_pd(xy0, xy1), z: _mm_unpacklo_pd(zw0, zw1), w: _mm_unpackhi_pd(zw0, zw1) }
}
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn store_p2(p: *mut f64, q: P2) {
    _mm_storeu_pd(p, _mm_unpacklo_pd(q.x, q.y));
    _mm_storeu_pd(p.add(2), _mm_unpacklo_pd(q.z, q.w));
    _mm_storeu_pd(p.add(4), _mm_unpackhi_pd(q.x, q.y));
    _mm_storeu_pd(p.add(6), _mm_unpackhi_pd(q.z, q.w));
}
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn splat_p2(q: &Q64) -> P2 {
    P2 { x: _mm_set1_pd(q[0]), y: _mm_set1_pd(q[1]), z: _mm_set1_pd(q[2]), w: _mm_set1_pd(q[3]) }
}

/// `out[i] = a[i] b[i]` for float64 rotations, each operand of the output's length or
/// of length 1: `UnitQuaternion::mul` (`so3::compose_compensated`), the same operations
/// in the same order in each lane, so every element equals the scalar formula bit for
/// bit (`tests/batch_kernels.rs`, the `batch_f64` fuzz target). An odd last element is
/// padded to a pair.
///
/// # Safety
/// The CPU must have AVX2 and FMA ([`available`]).
#[target_feature(enable = "avx2,fma")]
pub unsafe fn compose_f64(a: &[Q64], b: &[Q64], out: &mut [Q64]) {
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn one(p: P2, q: P2) -> P2 {
        let sign = _mm_set1_pd(-0.0);
        let (a, b, c, d) = (p.w, p.x, p.y, p.z);
        let (e, f, g, h) = (q.w, q.x, q.y, q.z);
        let (nb, nc, nd) = (_mm_xor_pd(b, sign), _mm_xor_pd(c, sign), _mm_xor_pd(d, sign));
        let w = dot4([a, nb, nc, nd], [e, f, g, h]);
        let x = dot4([b, a, c, nd], [e, f, h, g]);
        let y = dot4([c, a, d, nb], [e, g, f, h]);
        let z = dot4([d, a, b, nc], [e, h, g, f]);
        let half = _mm_set1_pd(0.5);
        let n2m1 = _mm_fmadd_pd(x.0, x.0, _mm_fmadd_pd(y.0, y.0, _mm_fmadd_pd(z.0, z.0, _mm_fmsub_pd(w.0, w.0, _mm_set1_pd(1.0)))));
        let hl = _mm_add_pd(_mm_fmadd_pd(x.0, x.1, _mm_mul_pd(y.0, y.1)), _mm_fmadd_pd(z.0, z.1, _mm_mul_pd(w.0, w.1)));
        let t = _mm_fnmadd_pd(half, n2m1, _mm_xor_pd(hl, sign));
        P2 { x: round_dd(x, t), y: round_dd(y, t), z: round_dd(z, t), w: round_dd(w, t) }
    }
    let n = out.len();
    assert!((a.len() == n || a.len() == 1) && (b.len() == n || b.len() == 1), "simd: operand lengths do not broadcast");
    if n == 0 {
        return;
    }
    let (sa, sb) = (a.len() != n || n == 1, b.len() != n || n == 1);
    let (pa, pb) = (splat_p2(&a[0]), splat_p2(&b[0]));
    let ld = |s: &[Q64], single: bool, splat: P2, i: usize| if single { splat } else { load_p2(s[i..i + 2].as_ptr().cast()) };
    let full = n / 2 * 2;
    let mut i = 0;
    while i + 6 <= full {
        let r0 = one(ld(a, sa, pa, i), ld(b, sb, pb, i));
        let r1 = one(ld(a, sa, pa, i + 2), ld(b, sb, pb, i + 2));
        let r2 = one(ld(a, sa, pa, i + 4), ld(b, sb, pb, i + 4));
        store_p2(out[i..i + 2].as_mut_ptr().cast(), r0);
        store_p2(out[i + 2..i + 4].as_mut_ptr().cast(), r1);
        store_p2(out[i + 4..i + 6].as_mut_ptr().cast(), r2);
        i += 6;
    }
    while i + 2 <= full {
        let r = one(ld(a, sa, pa, i), ld(b, sb, pb, i));
        store_p2(out[i..i + 2].as_mut_ptr().cast(), r);
        i += 2;
    }
    if full < n {
        let pad = |s: &[Q64], single: bool| -> [Q64; 2] { [s[if single { 0 } else { n - 1 }]; 2] };
        let (x, y) = (pad(a, sa), pad(b, sb));
        let mut o2 = [[0.0; 4]; 2];
        store_p2(o2.as_mut_ptr().cast(), one(load_p2(x.as_ptr().cast()), load_p2(y.as_ptr().cast())));
        out[n - 1] = o2[0];
    }
}

/// [`so3::normalized_serial`](super::so3::normalized_serial) compiled for AVX2 + FMA.
///
/// # Safety
/// The CPU must have AVX2 and FMA ([`available`]).
#[target_feature(enable = "avx2,fma")]
pub(super) unsafe fn normalized_loop<T: crate::Real>(q: &[[T; 4]], s: &[[T; 4]], n: &mut [core::mem::MaybeUninit<[T; 4]>], scalar_first: bool) -> bool {
    super::so3::normalized_serial(q, s, n, scalar_first)
}
