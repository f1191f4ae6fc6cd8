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
pub trait F: Real {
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
        let u = UnitQuaternion::from_rotvec(v).unwrap();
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
            let d = rot_dist(b64, UnitQuaternion::from_rotvec(v.map(|x| x.f())).unwrap()) / T::eps().f();
            assert!(d <= 4.0, "batch from_rotvec({v:?}) is {d} eps from the core's");
        }
        Err((i, e)) => assert!(i == 0 && !finite(&v), "batch from_rotvec({v:?}): {e}"),
    }
    if let Some(u) = some_rotation::<T>(&mut r) {
        let back = UnitQuaternion::from_rotvec(u.to_rotvec()).unwrap();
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
        let u = UnitQuaternion::from_mrp(p).unwrap();
        assert_unit("from_mrp", &p, u.quaternion());
    }
    if let Some(u) = some_rotation::<T>(&mut r) {
        let m = u.to_mrp();
        assert!(finite(&m), "to_mrp({u:?}) = {m:?}");
        let n: f64 = m.iter().map(|x| x.f() * x.f()).sum::<f64>().sqrt();
        assert!(n <= 1.0 + 4.0 * T::eps().f(), "|mrp| = {n} > 1");
        let back = UnitQuaternion::from_mrp(m).unwrap();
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
        assert_unit(&format!("from_euler {s}"), &a, seq.to_rotation(&a).unwrap().quaternion());
    }
    if let Some(u) = some_rotation::<T>(&mut r) {
        let (ang, _locked) = seq.from_rotation(u).expect("3 axes");
        assert!(finite(&ang), "{s}: as_euler({u:?}) = {ang:?}");
        let pi = std::f64::consts::PI * (1.0 + 4.0 * T::eps().f());
        let (lo, hi) = if seq.is_proper() { (0.0, pi) } else { (-pi / 2.0, pi / 2.0) };
        assert!(ang[0].f().abs() <= pi && ang[2].f().abs() <= pi, "{s}: outer angles {ang:?}");
        assert!(ang[1].f() >= lo - 4.0 * T::eps().f() && ang[1].f() <= hi, "{s}: middle angle {ang:?}");
        let back = seq.to_rotation(&ang).unwrap();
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
        let d = rot_dist(u, seq.to_rotation(&b).unwrap()) / T::eps().f();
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
    let Ok(axes) = davenport_axes(&[col(0), col(1), n3]) else { panic!("a rotation frame {frame:?} was rejected as Davenport axes") };
    let (ang, _) = rotation_to_davenport(u, &axes, intrinsic);
    assert!(finite(&ang), "davenport angles of {u:?}: {ang:?}");
    // Only rotations reachable with these axes come back: λ = 0 or π is a 2-axis set.
    if (s.abs().f()) > 1e-2 {
        let back = davenport_to_rotation(&axes, intrinsic, &ang);
        let d = rot_dist(u, back) / T::eps().f();
        assert!(d <= 64.0, "davenport round trip of {u:?} (λ = {lam:?}) is {d} eps off");
    }
}

/// `rows` repeated to `n` rows.
fn tiled<R: Copy>(rows: Vec<R>, n: usize) -> Vec<R> {
    (0..n).map(|i| rows[i % rows.len()]).collect()
}

/// The batch kernels (`rotkit::batch::so3`) on 1 to 11 rows, or those rows tiled to 37
/// more (so the SIMD blocks of four, the staged groups of 8 vectors, the padded tail
/// and the single-row splat all run), for any input: no panic; `from_quat` errs
/// exactly on a zero or non-finite row and stores unit rows (within 4 eps); and every
/// kernel of the stored rotations (compose and apply with and without broadcasting,
/// the matrix, Euler angles, slerp, powers, rotation vectors) gives, on the portable
/// backend and on the CPU's SIMD one, the same bits as the scalar method applied to
/// each row, `apply` and `from_rotvec` erring at the same first row.
pub fn check_batch<T: F>(data: &[u8]) {
    use rotkit::batch::dispatch::{set_backend, Backend};
    use rotkit::batch::so3;
    let mut r = Reader::new(data);
    let n0 = 1 + (r.byte() % 11) as usize;
    // Half the inputs repeat their rows to 37 more: a whole group of the staged kernels
    // (8 vectors of 4 rows, `dispatch::GROUP`) and then a tail.
    let n = if r.byte() % 2 == 1 { n0 + 37 } else { n0 };
    let raw: Vec<[T; 4]> = tiled((0..n0).map(|_| arr(&mut r)).collect(), n);
    let vs: Vec<[T; 3]> = tiled((0..n0).map(|_| arr(&mut r)).collect(), n);
    let t: Vec<T> = tiled((0..n0).map(|_| T::read(&mut r)).collect(), n);
    let si = (r.byte() % 24) as usize;
    let s = if si < 12 { SEQS[si].to_string() } else { SEQS[si - 12].to_lowercase() };
    let seq = EulerSeq::parse(&s).expect("a valid sequence");
    let mut q = vec![[T::zero(); 4]; n];
    let bad = raw.iter().position(|q| !finite(q) || q.iter().all(|x| *x == T::zero()));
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
    // The normalized rows `as_quat` returns: the scalar `q/|q|` rounded, to an ulp of it
    // (two Newton steps where the row was kept as given); the flag set exactly when some
    // row differs from the stored one.
    let mut stored = vec![[T::zero(); 4]; n];
    let mut nz = vec![[T::zero(); 4]; n];
    let differs = so3::from_quat_and_normalized(&raw, false, &mut stored, &mut nz).expect("checked above");
    assert!(stored == q, "from_quat_and_normalized stores what from_quat stores");
    for i in 0..n {
        let want = UnitQuaternion::try_new(Quaternion::from_xyzw(raw[i])).expect("checked above").to_xyzw();
        for k in 0..4 {
            let d = (nz[i][k].f() - want[k].f()).abs();
            assert!(
                d <= T::eps().f() * want[k].f().abs().max(T::min_positive_value().f()),
                "normalized row {i}: {:?} against {want:?}",
                nz[i]
            );
        }
    }
    assert_eq!(differs, nz != q, "the flag of from_quat_and_normalized");

    let b: Vec<[T; 4]> = q.iter().rev().copied().collect();
    let unit = |a: &[T; 4]| UnitQuaternion::new_unchecked(Quaternion::from_xyzw(*a));
    let bits = |v: &[T]| -> Vec<u64> { v.iter().map(|x| if x.is_nan() { u64::MAX } else { x.f().to_bits() }).collect() };
    // Every kernel's rows, and the same from the scalar methods.
    let run = || -> Vec<(String, Vec<u64>)> {
        let mut got = Vec::new();
        let mut o4 = vec![[T::zero(); 4]; n];
        for (name, x, y) in [("compose", &q[..], &b[..]), ("compose 1", &q[..1], &b[..]), ("compose 2", &q[..], &b[..1])] {
            so3::compose(x, y, &mut o4);
            let want: Vec<[T; 4]> = (0..n).map(|i| (unit(&x[i.min(x.len() - 1)]) * unit(&y[i.min(y.len() - 1)])).to_xyzw()).collect();
            assert_eq!(bits(o4.as_flattened()), bits(want.as_flattened()), "{name}: {x:?} {y:?}");
            got.push((name.to_string(), bits(o4.as_flattened())));
        }
        for inverse in [false, true] {
            let mut o3 = vec![[T::zero(); 3]; n];
            let res = so3::apply(&q, &vs, inverse, &mut o3);
            let want: Vec<[T; 3]> =
                (0..n).map(|i| if inverse { unit(&q[i]).inverse_rotate(vs[i]) } else { unit(&q[i]).rotate(vs[i]) }).collect();
            let first_bad = want.iter().position(|w| !finite(w));
            match (res, first_bad) {
                (Ok(()), None) => assert_eq!(bits(o3.as_flattened()), bits(want.as_flattened()), "apply (inverse {inverse}) of {vs:?}"),
                (Err((i, _)), Some(j)) => assert_eq!(i, j, "apply (inverse {inverse}): first error at {i}, the scalar method's at {j}"),
                (g, f) => panic!("apply (inverse {inverse}): {g:?} where the scalar method's first bad row is {f:?}, q = {q:?}, v = {vs:?}, scalar {want:?}, batch {o3:?}"),
            }
            got.push((format!("apply {inverse}"), bits(o3.as_flattened())));
        }
        let mut m = vec![[T::zero(); 9]; n];
        so3::to_matrix(&q, &mut m);
        let want: Vec<[T; 9]> = q.iter().map(|a| unit(a).to_matrix().as_flattened().try_into().expect("nine")).collect();
        assert_eq!(bits(m.as_flattened()), bits(want.as_flattened()), "to_matrix");
        got.push(("to_matrix".into(), bits(m.as_flattened())));
        let mut ang = vec![[T::zero(); 3]; n];
        so3::to_euler(&seq, &q, &mut ang).expect("3 axes");
        let want: Vec<[T; 3]> = q.iter().map(|a| unit(a).to_euler(seq).expect("3 axes")).collect();
        assert_eq!(bits(ang.as_flattened()), bits(want.as_flattened()), "{s}: to_euler");
        got.push(("to_euler".into(), bits(ang.as_flattened())));
        so3::slerp(&q, &b, &t, &mut o4);
        let want: Vec<[T; 4]> = (0..n).map(|i| unit(&q[i]).slerp(unit(&b[i]), t[i]).to_xyzw()).collect();
        assert_eq!(bits(o4.as_flattened()), bits(want.as_flattened()), "slerp at {t:?}");
        got.push(("slerp".into(), bits(o4.as_flattened())));
        so3::powf(&q, &t, &mut o4);
        let want: Vec<[T; 4]> = (0..n).map(|i| unit(&q[i]).powf(t[i]).to_xyzw()).collect();
        assert_eq!(bits(o4.as_flattened()), bits(want.as_flattened()), "powf at {t:?}");
        got.push(("powf".into(), bits(o4.as_flattened())));
        match so3::from_rotvec(&vs, &mut o4) {
            Ok(()) => {
                let want: Vec<[T; 4]> = vs.iter().map(|v| UnitQuaternion::from_rotvec(*v).expect("finite").to_xyzw()).collect();
                assert_eq!(bits(o4.as_flattened()), bits(want.as_flattened()), "from_rotvec of {vs:?}");
                for (i, u) in o4.iter().enumerate() {
                    assert!(unit_err(u) <= 4.0, "from_rotvec row {i}: {:?} -> {u:?}", vs[i]);
                }
                got.push(("from_rotvec".into(), bits(o4.as_flattened())));
            }
            Err((i, _)) => assert_eq!(Some(i), vs.iter().position(|v| !finite(v)), "from_rotvec erred at {i} for {vs:?}"),
        }
        got
    };
    let best = Backend::best();
    set_backend(Backend::Portable).expect("always available");
    let portable = run();
    set_backend(best).expect("detected");
    let simd = run();
    assert_eq!(portable, simd, "the portable and the {best} backend differ");
}
