//! Shared oracles, distances and proptest strategies for the integration tests.
//!
//! Every expected value in the tests comes from the notes, ERRATA.md, closed-form
//! math written out here, or an algebraic law. Nothing here calls into rotkit to
//! produce an expected value; the helpers only build inputs and measure distances.
//!
//! Distances are computed in f64, so that comparing f64 values near 1e300 cannot
//! overflow and f32 results are measured without further rounding.
#![allow(dead_code)]

pub use num_traits::{Float, One, ToPrimitive, Zero};
use proptest::prelude::*;
use rotkit::{Quaternion, Real, UnitQuaternion};

/// Machine epsilon of `T`, as f64, for tolerances written `k * eps::<T>()`.
pub fn eps<T: Real>() -> f64 {
    T::eps().to_f64().unwrap()
}

pub fn f<T: Real>(x: T) -> f64 {
    x.to_f64().unwrap()
}

pub fn quat<T: Real>(a: [f64; 4]) -> Quaternion<T> {
    Quaternion::new(T::c(a[0]), T::c(a[1]), T::c(a[2]), T::c(a[3]))
}

pub fn wxyz<T: Real>(q: Quaternion<T>) -> [f64; 4] {
    q.to_wxyz().map(f)
}

pub fn vec3<T: Real>(v: [T; 3]) -> [f64; 3] {
    v.map(f)
}

/// `max` that lets NaN through (`f64::max` drops it, which would let a NaN result pass).
pub fn nan_max(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

/// Largest componentwise difference; NaN if any component is NaN, so `d <= tol` fails.
pub fn max_diff<const N: usize>(a: [f64; N], b: [f64; N]) -> f64 {
    a.iter().zip(b.iter()).map(|(x, y)| (x - y).abs()).fold(0.0, nan_max)
}

pub fn qdiff<T: Real>(a: Quaternion<T>, b: Quaternion<T>) -> f64 {
    max_diff(wxyz(a), wxyz(b))
}

/// 2-norm computed in f64 with scaling, so it neither overflows nor underflows.
pub fn norm_f64(a: &[f64]) -> f64 {
    let m = a.iter().fold(0.0f64, |m, x| nan_max(m, x.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * a.iter().map(|x| (x / m) * (x / m)).sum::<f64>().sqrt()
}

pub fn qnorm<T: Real>(q: Quaternion<T>) -> f64 {
    norm_f64(&wxyz(q))
}

/// Distance between two rotations as unit quaternions, up to the sign `q ~ −q`.
pub fn rot_dist<T: Real>(a: UnitQuaternion<T>, b: UnitQuaternion<T>) -> f64 {
    let (a, b) = (wxyz(a.quaternion()), wxyz(b.quaternion()));
    let minus = [-b[0], -b[1], -b[2], -b[3]];
    let (d1, d2) = (max_diff(a, b), max_diff(a, minus));
    if d1.is_nan() || d2.is_nan() {
        return f64::NAN;
    }
    d1.min(d2)
}

/// Difference of two angles modulo 2π, in [0, π].
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

// ---------------------------------------------------------------------------
// Oracles: closed-form math written independently of rotkit.

/// The notes' §7.2 ordered-set formula for the Hamilton product, in f64.
pub fn hamilton(p: [f64; 4], q: [f64; 4]) -> [f64; 4] {
    let [a, b, c, d] = p;
    let [e, f, g, h] = q;
    [a * e - b * f - c * g - d * h, b * e + a * f - d * g + c * h, c * e + d * f + a * g - b * h, d * e - c * f + b * g + a * h]
}

pub fn mat_vec<const N: usize, T: Real>(m: &[[T; N]; N], v: [T; N]) -> [T; N] {
    core::array::from_fn(|r| (0..N).fold(T::zero(), |s, c| s + m[r][c] * v[c]))
}

pub fn mat_mul<const N: usize, T: Real>(a: &[[T; N]; N], b: &[[T; N]; N]) -> [[T; N]; N] {
    core::array::from_fn(|r| core::array::from_fn(|c| (0..N).fold(T::zero(), |s, k| s + a[r][k] * b[k][c])))
}

pub fn transpose3<T: Real>(m: &[[T; 3]; 3]) -> [[T; 3]; 3] {
    core::array::from_fn(|r| core::array::from_fn(|c| m[c][r]))
}

pub fn mat_diff<const N: usize, T: Real>(a: &[[T; N]; N], b: &[[T; N]; N]) -> f64 {
    let mut d = 0.0f64;
    for r in 0..N {
        for c in 0..N {
            d = nan_max(d, (f(a[r][c]) - f(b[r][c])).abs());
        }
    }
    d
}

pub fn frobenius<T: Real>(m: &[[T; 3]; 3]) -> f64 {
    norm_f64(&m.iter().flatten().map(|v| f(*v)).collect::<Vec<_>>())
}

pub fn det3_f64(m: &[[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// The elementary rotation matrix about axis 0 = x, 1 = y, 2 = z (right hand rule).
pub fn elementary_matrix<T: Real>(axis: usize, angle: T) -> [[T; 3]; 3] {
    let (s, c) = angle.sin_cos();
    let (o, z) = (T::one(), T::zero());
    match axis {
        0 => [[o, z, z], [z, c, -s], [z, s, c]],
        1 => [[c, z, s], [z, o, z], [-s, z, c]],
        _ => [[c, -s, z], [s, c, z], [z, z, o]],
    }
}

/// Rodrigues' formula `I + sin θ K + (1 − cos θ) K²` for the unit axis `n`.
pub fn rodrigues<T: Real>(n: [T; 3], angle: T) -> [[T; 3]; 3] {
    let (s, c) = angle.sin_cos();
    let k = [[T::zero(), -n[2], n[1]], [n[2], T::zero(), -n[0]], [-n[1], n[0], T::zero()]];
    let k2 = mat_mul(&k, &k);
    core::array::from_fn(|r| {
        core::array::from_fn(|col| {
            let id = if r == col { T::one() } else { T::zero() };
            id + s * k[r][col] + (T::one() - c) * k2[r][col]
        })
    })
}

/// All 24 Euler conventions: 12 axis sequences, intrinsic (upper) and extrinsic (lower).
pub const SEQUENCES: [&str; 24] = [
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ", "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx",
    "xzx", "yxy", "yzy", "zxz", "zyz",
];

pub fn axis_index(c: char) -> usize {
    match c.to_ascii_lowercase() {
        'x' => 0,
        'y' => 1,
        _ => 2,
    }
}

/// The rotation matrix of Euler angles by the textbook definition: intrinsic
/// `"ABC"(a, b, c) = R_A(a) R_B(b) R_C(c)`, extrinsic `"abc"(a, b, c) = R_C(c) R_B(b) R_A(a)`.
pub fn euler_matrix<T: Real>(seq: &str, angles: [T; 3]) -> [[T; 3]; 3] {
    let axes: Vec<usize> = seq.chars().map(axis_index).collect();
    let intrinsic = seq.chars().next().unwrap().is_ascii_uppercase();
    let m: Vec<_> = (0..3).map(|n| elementary_matrix(axes[n], angles[n])).collect();
    if intrinsic {
        mat_mul(&mat_mul(&m[0], &m[1]), &m[2])
    } else {
        mat_mul(&mat_mul(&m[2], &m[1]), &m[0])
    }
}

// ---------------------------------------------------------------------------
// Strategies.

/// The decimal exponent range of the random magnitudes: 10^±150 for f64, 10^±15 for f32,
/// so that the product of two stays finite and normal in `T`.
pub fn emax<T: Real>() -> i32 {
    (f(T::max_value()).log10() / 2.0).floor() as i32 - 4
}

fn component() -> impl Strategy<Value = f64> {
    prop_oneof![8 => -1.0f64..1.0, 1 => Just(0.0), 1 => (-1.0f64..1.0).prop_map(|x| x * 1e-6)]
}

/// A direction in R⁴ with norm in [0.25, 2].
pub fn direction4() -> impl Strategy<Value = [f64; 4]> {
    [component(), component(), component(), component()].prop_filter("direction too short", |a| {
        let n = norm_f64(a);
        n >= 0.25
    })
}

/// A quaternion of magnitude about 10^e for e in ±emax (1e±150 for f64), with e.
pub fn scaled_quat<T: Real>() -> impl Strategy<Value = (Quaternion<T>, i32)> {
    let e = emax::<T>();
    (direction4(), -e..=e).prop_map(|(d, e)| {
        let s = 10f64.powi(e);
        (quat(d.map(|x| x * s)), e)
    })
}

/// A quaternion of magnitude 10^±emax, without the exponent.
pub fn any_quat<T: Real>() -> impl Strategy<Value = Quaternion<T>> {
    scaled_quat::<T>().prop_map(|(q, _)| q)
}

/// A quaternion of magnitude 10^±(2 emax) (1e±300 in f64, 1e±30 in f32): its squared
/// components overflow or underflow, for laws of a single quaternion (norm, inverse,
/// normalize, log) that must not square naively.
pub fn wide_quat<T: Real>() -> impl Strategy<Value = Quaternion<T>> {
    let e = 2 * emax::<T>();
    (direction4(), -e..=e).prop_map(|(d, e)| quat(d.map(|x| x * 10f64.powi(e))))
}

/// A quaternion of moderate size (|q| in [0.25, 2]), for laws whose error grows with ln|q|.
pub fn moderate_quat<T: Real>() -> impl Strategy<Value = Quaternion<T>> {
    direction4().prop_map(quat)
}

/// A unit vector in R³.
pub fn unit3() -> impl Strategy<Value = [f64; 3]> {
    [-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0].prop_filter("axis too short", |a| norm_f64(a) > 0.1).prop_map(|a| {
        let n = norm_f64(&a);
        a.map(|x| x / n)
    })
}

pub fn vector3<T: Real>() -> impl Strategy<Value = [T; 3]> {
    [-10.0f64..10.0, -10.0f64..10.0, -10.0f64..10.0].prop_map(|v| v.map(T::c))
}

/// Angles in (0, π] that include the adversarial ends: tiny and near π.
pub fn rotation_angle() -> impl Strategy<Value = f64> {
    use std::f64::consts::PI;
    prop_oneof![
        4 => 0.0f64..PI,
        1 => (1i32..=15).prop_map(|k| 10f64.powi(-k)),
        1 => (1i32..=15).prop_map(|k| PI - 10f64.powi(-k)),
        1 => Just(PI),
    ]
}

/// A random rotation, built in f64 and normalized in `T`: uniform-ish on S³, plus
/// tiny angles, angles near π, exact π, and the identity.
pub fn unit_quat<T: Real>() -> impl Strategy<Value = UnitQuaternion<T>> {
    prop_oneof![
        4 => direction4().prop_map(|d| UnitQuaternion::try_new(quat::<T>(d)).unwrap()),
        3 => (unit3(), rotation_angle(), any::<bool>()).prop_map(|(n, a, neg)| {
            let (s, c) = (a / 2.0).sin_cos();
            let q = [c, s * n[0], s * n[1], s * n[2]];
            let q = if neg { q.map(|x| -x) } else { q };
            UnitQuaternion::try_new(quat::<T>(q)).unwrap()
        }),
        1 => Just(UnitQuaternion::identity()),
    ]
}

/// Proptest config: enough cases to find edge cases, few enough for a shared 2-core machine.
pub fn config() -> ProptestConfig {
    ProptestConfig { cases: 256, ..ProptestConfig::default() }
}
