//! The fuzz properties, written once and shared by the cargo-fuzz targets
//! (`fuzz/fuzz_targets/*.rs`) and the deterministic loop in
//! `crates/rotkit/tests/fuzz_like.rs` (which includes this file by path).
//!
//! Each `check_*` decodes raw bytes into f32 or f64 inputs (every bit pattern,
//! so NaN, ±inf, subnormals and huge values all occur) and asserts what the core
//! promises for *any* input: no panic; a fallible constructor errs exactly on
//! the documented inputs; every rotation it returns is finite with unit norm
//! within 4 eps; and the documented round trips hold.

#![allow(dead_code)]

use rotkit::{EulerSeq, Quaternion, Real, UnitComplex, UnitQuaternion};

/// Reads floats of type T from bytes, cycling if the input is short.
pub struct Reader<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Self { data, pos: 0 }
    }
    pub fn byte(&mut self) -> u8 {
        if self.data.is_empty() {
            return 0;
        }
        let b = self.data[self.pos % self.data.len()];
        self.pos += 1;
        b
    }
    pub fn f64(&mut self) -> f64 {
        let mut b = [0u8; 8];
        for v in b.iter_mut() {
            *v = self.byte();
        }
        f64::from_le_bytes(b)
    }
    pub fn f32(&mut self) -> f32 {
        let mut b = [0u8; 4];
        for v in b.iter_mut() {
            *v = self.byte();
        }
        f32::from_le_bytes(b)
    }
}

/// A float type the checks run over.
pub trait F: Real<Wide = f64> {
    fn read(r: &mut Reader) -> Self;
    fn f(self) -> f64 {
        self.to_f64().unwrap()
    }
}
impl F for f32 {
    fn read(r: &mut Reader) -> Self {
        r.f32()
    }
}
impl F for f64 {
    fn read(r: &mut Reader) -> Self {
        r.f64()
    }
}

fn arr<T: F, const N: usize>(r: &mut Reader) -> [T; N] {
    core::array::from_fn(|_| T::read(r))
}

fn finite<T: F>(v: &[T]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// `|‖q‖ − 1|` in units of T's epsilon, with ‖q‖² summed error-free (fma) in f64.
pub fn unit_err<T: F>(q: &[T]) -> f64 {
    let (mut s, mut e) = (0.0f64, 0.0f64);
    for x in q {
        let x = x.f();
        let p = x * x;
        e += x.mul_add(x, -p);
        s += p;
    }
    let n2 = s + e;
    // ‖q‖ − 1 = (‖q‖² − 1)/(‖q‖ + 1)
    ((n2 - 1.0) / (n2.sqrt() + 1.0)).abs() / T::eps().f()
}

fn assert_unit<T: F>(what: &str, input: &[T], q: Quaternion<T>) {
    let c = q.to_wxyz();
    assert!(finite(&c), "{what}: non-finite result {c:?} for input {input:?}");
    let e = unit_err(&c);
    assert!(e <= 4.0, "{what}: |norm - 1| = {e} eps for input {input:?} -> {c:?}");
}

/// The angle between two rotations, in f64.
fn rot_dist<T: F>(a: UnitQuaternion<T>, b: UnitQuaternion<T>) -> f64 {
    let (a, b) = (a.quaternion().to_wxyz(), b.quaternion().to_wxyz());
    let (mut dot, mut na, mut nb) = (0.0, 0.0, 0.0);
    for i in 0..4 {
        dot += a[i].f() * b[i].f();
        na += a[i].f() * a[i].f();
        nb += b[i].f() * b[i].f();
    }
    let c = (dot.abs() / (na * nb).sqrt()).min(1.0);
    // 2·acos(c) loses digits near c = 1; the chord form does not.
    let mut d2 = 0.0;
    let s = if dot < 0.0 { -1.0 } else { 1.0 };
    for i in 0..4 {
        let d = a[i].f() / na.sqrt() - s * b[i].f() / nb.sqrt();
        d2 += d * d;
    }
    let _ = c;
    4.0 * (d2.sqrt() / 2.0).asin()
}

/// A unit quaternion from arbitrary finite bytes, or None.
fn some_rotation<T: F>(r: &mut Reader) -> Option<UnitQuaternion<T>> {
    let q: [T; 4] = arr(r);
    UnitQuaternion::try_new(Quaternion::from_wxyz(q)).ok()
}

/// `UnitQuaternion::try_new`: errs exactly on zero or non-finite input, else unit.
pub fn check_from_quat<T: F>(data: &[u8]) {
    let mut r = Reader::new(data);
    let q: [T; 4] = arr(&mut r);
    let res = UnitQuaternion::try_new(Quaternion::from_wxyz(q));
    let bad = !finite(&q) || q.iter().all(|x| *x == T::zero());
    match res {
        Ok(u) => {
            assert!(!bad, "try_new accepted {q:?}");
            assert_unit("try_new", &q, u.quaternion());
        }
        Err(_) => assert!(bad, "try_new rejected a finite non-zero quaternion {q:?}"),
    }
}

/// Matrices both ways: `try_from_matrix` never panics and returns only unit
/// quaternions; `to_matrix` of a rotation reads back to the same rotation.
pub fn check_matrix<T: F>(data: &[u8]) {
    let mut r = Reader::new(data);
    let m: [T; 9] = arr(&mut r);
    let m3 = [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]];
    if let Ok(u) = UnitQuaternion::try_from_matrix(&m3) {
        assert!(finite(&m), "try_from_matrix accepted non-finite {m:?}");
        assert_unit("try_from_matrix", &m, u.quaternion());
    }
    if let Some(u) = some_rotation::<T>(&mut r) {
        let back = UnitQuaternion::try_from_matrix(&u.to_matrix());
        let back = back.unwrap_or_else(|e| panic!("to_matrix of {u:?} did not read back: {e}"));
        assert_unit("matrix round trip", &[], back.quaternion());
        let d = rot_dist(u, back) / T::eps().f();
        assert!(d <= 16.0, "matrix round trip of {u:?} is {d} eps off");
    }
}

/// Rotation vectors: any finite vector gives a unit quaternion; `to_rotvec` of any
/// rotation has norm ≤ π; the round trip holds for |v| < π.
pub fn check_rotvec<T: F>(data: &[u8]) {
    let mut r = Reader::new(data);
    let v: [T; 3] = arr(&mut r);
    if finite(&v) {
        let u = UnitQuaternion::from_rotvec(v);
        assert_unit("from_rotvec", &v, u.quaternion());
        let back = u.to_rotvec();
        assert!(finite(&back), "to_rotvec(from_rotvec({v:?})) = {back:?}");
        let n: f64 = back.iter().map(|x| x.f() * x.f()).sum::<f64>().sqrt();
        assert!(n <= std::f64::consts::PI * (1.0 + 4.0 * T::eps().f()), "|rotvec| = {n} > pi");
        let nv: f64 = v.iter().map(|x| x.f() * x.f()).sum::<f64>().sqrt();
        if nv < 3.0 && nv > 0.0 {
            let err: f64 = v.iter().zip(&back).map(|(a, b)| (a.f() - b.f()).powi(2)).sum::<f64>().sqrt();
            // Absolute floor: a few steps of T's subnormal grid, where relative error is meaningless.
            let floor = 4.0 * T::min_positive_value().f() * T::eps().f();
            assert!(err <= 8.0 * T::eps().f() * nv + floor, "rotvec round trip {v:?} -> {back:?}");
        }
    }
    // The batch kernel (a series for θ ≤ π, the core beyond it): the first
    // non-finite vector's error, else a unit quaternion of the core's rotation.
    let mut out = [[T::zero(); 4]];
    match rotkit::batch::so3::from_rotvec(&[v], &mut out) {
        Ok(()) => {
            assert!(finite(&v), "batch from_rotvec accepted {v:?}");
            let b = Quaternion::from_xyzw(out[0]);
            assert_unit("batch from_rotvec", &v, b);
            // The kernels compute float32 in f64: against the core in f64 (in f32 the
            // core's own half angle is off by ~θ·2⁻²⁴).
            let b64 = UnitQuaternion::new_unchecked(Quaternion::from_xyzw(out[0].map(|x| x.f())));
            let d = rot_dist(b64, UnitQuaternion::from_rotvec(v.map(|x| x.f()))) / T::eps().f();
            assert!(d <= 4.0, "batch from_rotvec({v:?}) is {d} eps from the core's");
        }
        Err((i, e)) => assert!(i == 0 && !finite(&v), "batch from_rotvec({v:?}): {e}"),
    }
    if let Some(u) = some_rotation::<T>(&mut r) {
        let back = UnitQuaternion::from_rotvec(u.to_rotvec());
        let d = rot_dist(u, back) / T::eps().f();
        assert!(d <= 16.0, "from_rotvec(to_rotvec({u:?})) is {d} eps off");
    }
}

/// Modified Rodrigues parameters: any finite p gives a unit quaternion; `to_mrp`
/// has norm ≤ 1 and reads back.
pub fn check_mrp<T: F>(data: &[u8]) {
    let mut r = Reader::new(data);
    let p: [T; 3] = arr(&mut r);
    if finite(&p) {
        let u = UnitQuaternion::from_mrp(p);
        assert_unit("from_mrp", &p, u.quaternion());
    }
    if let Some(u) = some_rotation::<T>(&mut r) {
        let m = u.to_mrp();
        assert!(finite(&m), "to_mrp({u:?}) = {m:?}");
        let n: f64 = m.iter().map(|x| x.f() * x.f()).sum::<f64>().sqrt();
        assert!(n <= 1.0 + 4.0 * T::eps().f(), "|mrp| = {n} > 1");
        let back = UnitQuaternion::from_mrp(m);
        let d = rot_dist(u, back) / T::eps().f();
        assert!(d <= 16.0, "from_mrp(to_mrp({u:?})) is {d} eps off");
    }
}

const SEQS: [&str; 12] = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"];

/// Euler angles, all 24 conventions: finite angles give a unit quaternion; any
/// rotation gives finite angles in the documented ranges that reproduce it.
pub fn check_euler<T: F>(data: &[u8]) {
    let mut r = Reader::new(data);
    let b = r.byte() as usize;
    let s = SEQS[b % 12];
    let s = if (b / 12) % 2 == 1 { s.to_lowercase() } else { s.to_string() };
    let seq = EulerSeq::parse(&s).expect("a valid sequence");
    let a: [T; 3] = arr(&mut r);
    if finite(&a) {
        assert_unit(&format!("from_euler {s}"), &a, seq.to_rotation(&a).quaternion());
    }
    if let Some(u) = some_rotation::<T>(&mut r) {
        let (ang, _locked) = seq.from_rotation(u).expect("3 axes");
        assert!(finite(&ang), "{s}: as_euler({u:?}) = {ang:?}");
        let pi = std::f64::consts::PI * (1.0 + 4.0 * T::eps().f());
        let (lo, hi) = if seq.is_proper() { (0.0, pi) } else { (-pi / 2.0, pi / 2.0) };
        assert!(ang[0].f().abs() <= pi && ang[2].f().abs() <= pi, "{s}: outer angles {ang:?}");
        assert!(ang[1].f() >= lo - 4.0 * T::eps().f() && ang[1].f() <= hi, "{s}: middle angle {ang:?}");
        let back = seq.to_rotation(&ang);
        let d = rot_dist(u, back) / T::eps().f();
        assert!(d <= 16.0, "{s}: from_euler(as_euler({u:?})) is {d} eps off");
        // The batch kernel (its own atan2, the double-angle middle angle, AVX2 where
        // the CPU has it): the same checks.
        let mut out = [[T::zero(); 3]];
        rotkit::batch::so3::to_euler(&seq, &[u.quaternion().to_xyzw()], &mut out).expect("3 axes");
        let b = out[0];
        assert!(finite(&b), "{s}: batch as_euler({u:?}) = {b:?}");
        assert!(b[0].f().abs() <= pi && b[2].f().abs() <= pi, "{s}: batch outer angles {b:?}");
        assert!(b[1].f() >= lo - 4.0 * T::eps().f() && b[1].f() <= hi, "{s}: batch middle angle {b:?}");
        let d = rot_dist(u, seq.to_rotation(&b)) / T::eps().f();
        assert!(d <= 16.0, "{s}: from_euler(batch as_euler({u:?})) is {d} eps off");
    }
}

/// The parser: never panics; accepts exactly 1–3 letters of one case from xyz
/// with no repeated neighbours.
pub fn check_euler_parse(data: &[u8]) {
    let s = String::from_utf8_lossy(data);
    let ok = EulerSeq::parse(&s).is_ok();
    let c: Vec<char> = s.chars().collect();
    let upper = c.iter().all(|c| "XYZ".contains(*c));
    let lower = c.iter().all(|c| "xyz".contains(*c));
    let expect = (1..=3).contains(&c.len()) && (upper || lower) && c.windows(2).all(|w| w[0] != w[1]);
    assert_eq!(ok, expect, "parse({s:?})");
    if let Ok(seq) = EulerSeq::parse(&s) {
        assert_eq!(seq.len(), c.len());
        assert_eq!(seq.from_rotation(UnitQuaternion::<f64>::identity()).is_ok(), c.len() == 3);
    }
}

/// Slerp, nlerp, powers and distances: finite, unit, t = 0 and 1 hit the ends.
pub fn check_interp<T: F>(data: &[u8]) {
    let mut r = Reader::new(data);
    let t = T::read(&mut r);
    let (Some(a), Some(b)) = (some_rotation::<T>(&mut r), some_rotation::<T>(&mut r)) else { return };
    let m = a.magnitude();
    assert!(m.is_finite() && m >= T::zero() && m.f() <= std::f64::consts::PI * (1.0 + 4.0 * T::eps().f()));
    assert!(a.angle_to(b).is_finite());
    if t.is_finite() && t.abs() <= T::c(1e6) {
        assert_unit("slerp", &[t], a.slerp(b, t).quaternion());
        assert_unit("powf", &[t], a.powf(t).quaternion());
        if t >= T::zero() && t <= T::one() {
            assert_unit("nlerp", &[t], a.nlerp(b, t).quaternion());
        }
    }
    let d0 = rot_dist(a.slerp(b, T::zero()), a) / T::eps().f();
    let d1 = rot_dist(a.slerp(b, T::one()), b) / T::eps().f();
    assert!(d0 <= 16.0 && d1 <= 16.0, "slerp ends {d0} {d1} eps off for {a:?} {b:?}");
    assert_unit("compose", &[], (a * b).quaternion());
    let v: [T; 3] = arr(&mut r);
    if finite(&v) && v.iter().all(|x| x.abs() < T::c(1e30)) {
        let w = a.rotate(v);
        assert!(finite(&w), "rotate({a:?}, {v:?}) = {w:?}");
    }
}

/// General quaternion algebra: `try_inverse`/`try_normalize` err exactly on zero or
/// non-finite input (or an inverse that overflows); `q q⁻¹ = 1`.
pub fn check_quat_algebra<T: F>(data: &[u8]) {
    let mut r = Reader::new(data);
    let q = Quaternion::from_wxyz(arr::<T, 4>(&mut r));
    let bad = !q.is_finite() || q == Quaternion::zero();
    match q.try_normalize() {
        Ok(n) => {
            assert!(!bad);
            assert_unit("try_normalize", &q.to_wxyz(), n);
        }
        Err(_) => assert!(bad, "try_normalize rejected {q:?}"),
    }
    if let Ok(inv) = q.try_inverse() {
        assert!(!bad && inv.is_finite());
    }
    if q.is_finite() {
        let _ = q.exp();
        assert!(q.norm() >= T::zero());
        if q != Quaternion::zero() {
            // log q = (ln|q|, θ n) with θ in [0, π]: finite for every finite non-zero q
            // (a subnormal vector part at a half turn once gave NaN).
            let l = q.log();
            assert!(l.is_finite(), "log {q:?} = {l:?}");
            let angle = (l.x.f().powi(2) + l.y.f().powi(2) + l.z.f().powi(2)).sqrt();
            assert!(angle <= std::f64::consts::PI * (1.0 + 4.0 * T::eps().f()), "log {q:?}: angle {angle}");
        }
    }
}

/// 2D: `try_from_complex` and `try_from_matrix` err or give unit complex numbers.
pub fn check_so2<T: F>(data: &[u8]) {
    use num_complex::Complex;
    let mut r = Reader::new(data);
    let z: [T; 2] = arr(&mut r);
    match UnitComplex::try_from_complex(Complex::new(z[0], z[1])) {
        Ok(u) => {
            let c = u.complex();
            assert!(finite(&z) && unit_err(&[c.re, c.im]) <= 4.0, "from_complex {z:?} -> {c:?}");
        }
        Err(_) => assert!(!finite(&z) || (z[0] == T::zero() && z[1] == T::zero()), "from_complex rejected {z:?}"),
    }
    let m: [T; 4] = arr(&mut r);
    if let Ok(u) = UnitComplex::try_from_matrix([[m[0], m[1]], [m[2], m[3]]], T::c(1e-4)) {
        let c = u.complex();
        assert!(unit_err(&[c.re, c.im]) <= 4.0, "from_matrix {m:?} -> {c:?}");
    }
    let t = T::read(&mut r);
    if t.is_finite() {
        let u = UnitComplex::from_angle(t);
        let c = u.complex();
        assert!(unit_err(&[c.re, c.im]) <= 4.0, "from_angle {t:?} -> {c:?}");
    }
}

/// Davenport angles: arbitrary axes are validated (finite, non-zero, neighbours
/// orthogonal) without panicking; for a valid frame (rows of a rotation matrix, the
/// last axis at any angle λ to the first in the plane orthogonal to the middle one)
/// angles of any rotation are finite and reproduce it.
pub fn check_davenport<T: F>(data: &[u8]) {
    use rotkit::euler::{davenport_axes, davenport_to_rotation, rotation_to_davenport};
    let mut r = Reader::new(data);
    let raw: [T; 9] = arr(&mut r);
    let _ = davenport_axes(&[[raw[0], raw[1], raw[2]], [raw[3], raw[4], raw[5]], [raw[6], raw[7], raw[8]]]);
    let intrinsic = r.byte() % 2 == 1;
    let (Some(frame), Some(u)) = (some_rotation::<T>(&mut r), some_rotation::<T>(&mut r)) else { return };
    let lam = T::read(&mut r);
    if !lam.is_finite() || lam.abs() > T::c(10.0) {
        return;
    }
    let m = frame.to_matrix();
    let col = |j: usize| [m[0][j], m[1][j], m[2][j]];
    let (c, s) = (lam.cos(), lam.sin());
    let n3 = [c * m[0][0] + s * m[0][2], c * m[1][0] + s * m[1][2], c * m[2][0] + s * m[2][2]];
    let Ok(axes) = davenport_axes(&[col(0), col(1), n3]) else {
        panic!("a rotation frame {frame:?} was rejected as Davenport axes")
    };
    let (ang, _) = rotation_to_davenport(u, &axes, intrinsic);
    assert!(finite(&ang), "davenport angles of {u:?}: {ang:?}");
    // Only rotations reachable with these axes come back: λ = 0 or π is a 2-axis set.
    if (s.abs().f()) > 1e-2 {
        let back = davenport_to_rotation(&axes, intrinsic, &ang);
        let d = rot_dist(u, back) / T::eps().f();
        assert!(d <= 64.0, "davenport round trip of {u:?} (λ = {lam:?}) is {d} eps off");
    }
}

/// The float32 batch kernels (`rotkit::batch::so3`): `from_quat`, then `compose` and
/// `apply` both ways, on up to 11 rows (so the AVX2 blocks of four and the padded tail
/// both run). Equal lengths take the AVX2 path where the CPU has it; a length-1 operand
/// against two copies takes the portable loop. For any input: no panic; `from_quat`
/// errs exactly on a zero or non-finite row and stores unit rows (within 4 eps); the
/// two paths of `compose` give unit results that agree to an ulp; `apply` errs exactly
/// when the portable path's result is not finite, and otherwise the two agree to an
/// ulp of `|v|`; `to_euler` (float32 data in f64, with the float32 lock band) gives finite
/// angles in range that `from_euler` turns back into the same rotation within 4 eps.
const T32_EPS: f64 = f32::EPSILON as f64;

pub fn check_batch_f32(data: &[u8]) {
    use rotkit::batch::so3;
    let mut r = Reader::new(data);
    let n = 1 + (r.byte() % 11) as usize;
    let raw: Vec<[f32; 4]> = (0..n).map(|_| arr(&mut r)).collect();
    let vs: Vec<[f32; 3]> = (0..n).map(|_| arr(&mut r)).collect();
    let mut q = vec![[0.0f32; 4]; n];
    let bad = raw.iter().position(|q| !finite(q) || q.iter().all(|x| *x == 0.0));
    match so3::from_quat(&raw, false, &mut q) {
        Ok(()) => assert!(bad.is_none(), "from_quat accepted {:?}", raw[bad.unwrap()]),
        Err((i, _)) => {
            assert_eq!(Some(i), bad, "from_quat rejected row {i} {:?}", raw[i]);
            return;
        }
    }
    for (i, u) in q.iter().enumerate() {
        let e = unit_err(u);
        assert!(finite(u) && e <= 4.0, "from_quat row {i}: {:?} -> {u:?}, |norm - 1| = {e} eps", raw[i]);
    }
    // The normalized rows `as_quat` returns: the core's `q/|q|` in f64 (a square root
    // and a division), rounded, to an ulp; equal to the stored row wherever that was
    // normalized; and the flag set exactly when some row differs from the stored one.
    let mut stored = vec![[0.0f32; 4]; n];
    let mut nb = vec![std::mem::MaybeUninit::<[f32; 4]>::uninit(); n];
    let differs = so3::from_quat_and_normalized(&raw, false, &mut stored, &mut nb).expect("checked above");
    assert_eq!(stored, q, "from_quat_and_normalized stores what from_quat stores");
    // SAFETY: the kernel writes every row.
    let nz: Vec<[f32; 4]> = nb.iter().map(|v| unsafe { v.assume_init() }).collect();
    for i in 0..n {
        let u = UnitQuaternion::try_new(Quaternion::from_xyzw(raw[i].map(f64::from))).expect("checked above");
        let want = u.quaternion().to_xyzw().map(|x| x as f32);
        for k in 0..4 {
            let d = (f64::from(nz[i][k]) - f64::from(want[k])).abs();
            assert!(d <= f64::from(f32::EPSILON) * f64::from(want[k].abs()).max(f64::from(f32::MIN_POSITIVE)), "normalized row {i}: {:?} against {want:?}", nz[i]);
        }
        if q[i] != raw[i] {
            assert_eq!(nz[i], q[i], "row {i} was stored normalized");
        }
    }
    assert_eq!(differs, nz != q, "the flag of from_quat_and_normalized");
    let ulp = |x: f64| f64::from(f32::EPSILON) * x.abs().max(f64::from(f32::MIN_POSITIVE));
    let b: Vec<[f32; 4]> = q.iter().rev().copied().collect();
    let mut fast = vec![[0.0f32; 4]; n];
    so3::compose(&q, &b, &mut fast);
    for i in 0..n {
        let mut slow = [[0.0f32; 4]; 2];
        so3::compose(&q[i..=i], &[b[i], b[i]], &mut slow);
        let e = unit_err(&fast[i]);
        assert!(finite(&fast[i]) && e <= 4.0, "compose row {i}: {:?} -> |norm - 1| = {e} eps", fast[i]);
        for k in 0..4 {
            let d = (f64::from(fast[i][k]) - f64::from(slow[0][k])).abs();
            assert!(d <= ulp(1.0), "compose row {i}: {:?} (AVX2) against {:?} (portable)", fast[i], slow[0]);
        }
    }
    // Euler angles of the float32 rotations, computed in f64 (with the float32 lock band)
    // and rounded: finite, in range, and back to the same rotation within 4 eps.
    let si = (r.byte() % 24) as usize;
    let s = if si < 12 { SEQS[si].to_string() } else { SEQS[si - 12].to_lowercase() };
    let seq = EulerSeq::parse(&s).expect("a valid sequence");
    let mut ang = vec![[0.0f32; 3]; n];
    so3::to_euler(&seq, &q, &mut ang).expect("3 axes");
    let mut back = vec![[0.0f32; 4]; n];
    so3::from_euler(&seq, ang.as_flattened(), &mut back).expect("finite angles");
    for i in 0..n {
        let pi = std::f64::consts::PI * (1.0 + 4.0 * f64::from(f32::EPSILON));
        assert!(finite(&ang[i]) && ang[i].iter().all(|a| f64::from(*a).abs() <= pi), "{s}: as_euler({:?}) = {:?}", q[i], ang[i]);
        let u = |x: &[f32; 4]| UnitQuaternion::new_unchecked(Quaternion::from_xyzw(*x));
        let d = rot_dist(u(&q[i]), u(&back[i])) / T32_EPS;
        assert!(d <= 4.0, "{s}: from_euler(as_euler({:?})) = {:?} via {:?} is {d} eps off", q[i], back[i], ang[i]);
    }
    for inverse in [false, true] {
        let mut fast = vec![[0.0f32; 3]; n];
        let got = so3::apply(&q, &vs, inverse, &mut fast);
        let mut first_bad = None;
        for i in 0..n {
            let mut slow = [[0.0f32; 3]; 2];
            let one = so3::apply(&q[i..=i], &[vs[i], vs[i]], inverse, &mut slow);
            if one.is_err() {
                first_bad.get_or_insert(i);
                continue;
            }
            if got.is_ok() {
                let scale = vs[i].iter().map(|x| f64::from(*x).powi(2)).sum::<f64>().sqrt();
                for k in 0..3 {
                    let d = (f64::from(fast[i][k]) - f64::from(slow[0][k])).abs();
                    assert!(d <= 2.0 * ulp(scale), "apply row {i} (inverse {inverse}): {:?} (AVX2) against {:?} (portable), v = {:?}", fast[i], slow[0], vs[i]);
                }
            }
        }
        match (got, first_bad) {
            (Ok(()), None) => {}
            (Err((i, _)), Some(j)) => assert_eq!(i, j, "apply (inverse {inverse}): first error at {i}, portable path at {j}"),
            (g, f) => panic!("apply (inverse {inverse}): AVX2 path {g:?}, portable path's first error {f:?}, v = {vs:?}"),
        }
    }
}

/// The float64 compose kernel (`rotkit::batch::so3::compose`, AVX2 where the CPU has it)
/// on up to 11 rows made unit by `from_quat`: equal lengths, and either side broadcast
/// from length 1, each equal bit for bit to the core's `UnitQuaternion * UnitQuaternion`
/// (the compensated product) on every row, and unit within 4 eps.
pub fn check_batch_f64(data: &[u8]) {
    use rotkit::batch::so3;
    let mut r = Reader::new(data);
    let n = 1 + (r.byte() % 11) as usize;
    let raw: Vec<[f64; 4]> = (0..n).map(|_| arr(&mut r)).collect();
    let mut q = vec![[0.0f64; 4]; n];
    if so3::from_quat(&raw, false, &mut q).is_err() {
        return;
    }
    let b: Vec<[f64; 4]> = q.iter().rev().copied().collect();
    let unit = |a: &[f64; 4]| UnitQuaternion::new_unchecked(Quaternion::from_xyzw(*a));
    let core = |a: &[f64; 4], b: &[f64; 4]| (unit(a) * unit(b)).quaternion().to_xyzw();
    let mut out = vec![[0.0f64; 4]; n];
    so3::compose(&q, &b, &mut out);
    for i in 0..n {
        assert_eq!(out[i], core(&q[i], &b[i]), "compose row {i}: {:?} * {:?}", q[i], b[i]);
        let e = unit_err(&out[i]);
        assert!(e <= 4.0, "compose row {i}: {:?} -> |norm - 1| = {e} eps", out[i]);
    }
    so3::compose(&q[..1], &b, &mut out);
    assert!((0..n).all(|i| out[i] == core(&q[0], &b[i])), "compose broadcast a: {:?} * {b:?}", q[0]);
    so3::compose(&q, &b[..1], &mut out);
    assert!((0..n).all(|i| out[i] == core(&q[i], &b[0])), "compose broadcast b: {q:?} * {:?}", b[0]);
    // slerp: its series against the core's libm form, unit, and broadcast as copies.
    let t: Vec<f64> = (0..n).map(|_| r.f64()).filter(|t| t.is_finite() && t.abs() <= 1e6).collect();
    if t.len() == n {
        so3::slerp(&q, &b, &t, &mut out);
        for i in 0..n {
            let want = unit(&q[i]).slerp(unit(&b[i]), t[i]);
            let d = rot_dist(unit(&out[i]), want) / f64::EPSILON;
            assert!(d <= 16.0 * t[i].abs().max(1.0), "slerp row {i}: {:?} {:?} at {}: {d} eps from the core", q[i], b[i], t[i]);
            let e = unit_err(&out[i]);
            assert!(e <= 4.0, "slerp row {i}: |norm - 1| = {e} eps");
        }
        let mut full = vec![[0.0f64; 4]; n];
        so3::slerp(&q[..1], &b, &t[..1], &mut out);
        so3::slerp(&vec![q[0]; n], &b, &vec![t[0]; n], &mut full);
        assert_eq!(out, full, "slerp broadcast a, t");
    }
}
