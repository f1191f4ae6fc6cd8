//! Dual quaternions (`rotkit::DualQuaternion`, `rotkit::batch::dual`): the product as
//! composition of motions, exp and log against central differences of the quaternion
//! exp and log (their dual parts are derivatives), laws, batch == scalar.

use rotkit::batch::dual as k;
use rotkit::{DualQuaternion, Error, Quaternion, RigidTransform, UnitQuaternion};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
    fn quat(&mut self, s: f64) -> Quaternion<f64> {
        Quaternion::new(s * self.next(), s * self.next(), s * self.next(), s * self.next())
    }
}

fn motion(r: &mut Rng) -> RigidTransform<f64> {
    let q = UnitQuaternion::try_new(r.quat(1.0)).unwrap();
    RigidTransform::from_parts([3.0 * r.next(), 3.0 * r.next(), 3.0 * r.next()], q)
}

fn dist(a: Quaternion<f64>, b: Quaternion<f64>) -> f64 {
    (a - b).norm()
}

/// `(a, b)` equal up to the sign of the pair (a dual quaternion and its negative are
/// the same motion).
fn same_motion(p: DualQuaternion<f64>, q: DualQuaternion<f64>, tol: f64) -> bool {
    let s = if p.real.dot(q.real) < 0.0 { -1.0 } else { 1.0 };
    dist(p.real, q.real * s) <= tol && dist(p.dual, q.dual * s) <= tol
}

#[test]
fn the_product_composes_motions() {
    let mut r = Rng(1);
    for _ in 0..200 {
        let (a, b) = (motion(&mut r), motion(&mut r));
        let p = DualQuaternion::from_rigid(a) * DualQuaternion::from_rigid(b);
        assert!(same_motion(p, DualQuaternion::from_rigid(a * b), 1e-14));
        let t = p.to_rigid().unwrap();
        let want = (a * b).to_matrix();
        assert!(t.to_matrix().iter().flatten().zip(want.iter().flatten()).all(|(x, y)| (x - y).abs() < 1e-13));
    }
}

#[test]
fn exp_and_log_dual_parts_are_derivatives() {
    // Central differences of the quaternion exp and log along the dual part: O(h²) = 1e-10.
    let mut r = Rng(2);
    let h = 1e-5;
    let mut cases: Vec<(Quaternion<f64>, Quaternion<f64>)> = (0..200).map(|_| (r.quat(2.0), r.quat(1.0))).collect();
    // The series branches: a vector part small next to w (log), and near 0 (exp).
    cases.push((Quaternion::new(1.3, 1e-3, -2e-3, 5e-4), Quaternion::new(0.2, -0.7, 0.4, 0.9)));
    cases.push((Quaternion::new(0.8, 0.1, 0.05, -0.02), Quaternion::new(-0.3, 0.2, 0.6, -0.1)));
    cases.push((Quaternion::new(0.4, 1e-9, 0.0, 0.0), Quaternion::new(0.5, 0.3, -0.2, 0.8)));
    cases.push((Quaternion::new(-0.9, 0.3, 0.2, -0.1), Quaternion::new(0.1, 0.1, 0.1, 0.1)));
    for (a, b) in cases {
        let q = DualQuaternion::new(a, b);
        let e = q.exp();
        let fd = (((a + b * h).exp()) - ((a - b * h).exp())) * (0.5 / h);
        assert!(dist(e.real, a.exp()) <= 1e-15 * a.exp().norm().max(1.0));
        assert!(dist(e.dual, fd) <= 1e-8 * (1.0 + fd.norm()), "exp {a:?} {b:?}: {:?} against {fd:?}", e.dual);
        let l = q.log().unwrap();
        let fd = (((a + b * h).log()) - ((a - b * h).log())) * (0.5 / h);
        assert!(dist(l.real, a.log()) <= 1e-15 * (1.0 + a.log().norm()));
        assert!(dist(l.dual, fd) <= 1e-7 * (1.0 + fd.norm()), "log {a:?} {b:?}: {:?} against {fd:?}", l.dual);
        // Round trip.
        let back = l.exp();
        assert!(dist(back.real, a) <= 1e-14 * (1.0 + a.norm()) && dist(back.dual, b) <= 1e-13 * (1.0 + b.norm()));
    }
}

#[test]
fn exp_of_half_the_exp_coords_is_the_motion() {
    let mut r = Rng(3);
    for _ in 0..100 {
        let m = motion(&mut r);
        let xi = m.log();
        let pure = DualQuaternion::new(
            Quaternion::new(0.0, 0.5 * xi[0], 0.5 * xi[1], 0.5 * xi[2]),
            Quaternion::new(0.0, 0.5 * xi[3], 0.5 * xi[4], 0.5 * xi[5]),
        );
        assert!(same_motion(pure.exp(), DualQuaternion::from_rigid(m), 1e-14));
    }
}

#[test]
fn inverse_normalization_and_powers() {
    let mut r = Rng(4);
    for _ in 0..100 {
        let q = DualQuaternion::new(r.quat(2.0), r.quat(2.0));
        let one = q * q.try_inverse().unwrap();
        assert!(dist(one.real, Quaternion::one()) < 1e-13 && one.dual.norm() < 1e-12);
        let u = q.try_normalize().unwrap();
        let (n, m) = u.norm();
        assert!((n - 1.0).abs() < 1e-15 && m.abs() < 1e-14, "{n} {m}");
        let sq = q.powf(2.0).unwrap();
        let qq = q * q;
        assert!(dist(sq.real, qq.real) < 1e-12 * qq.real.norm() && dist(sq.dual, qq.dual) < 1e-11 * (1.0 + qq.dual.norm()));
        let half = q.powf(0.5).unwrap();
        let back = half * half;
        assert!(dist(back.real, q.real) < 1e-13 * q.real.norm() && dist(back.dual, q.dual) < 1e-12 * (1.0 + q.dual.norm()));
    }
}

#[test]
fn bad_input() {
    let z = DualQuaternion::new(Quaternion::<f64>::zero(), Quaternion::one());
    assert!(matches!(z.try_inverse(), Err(Error::ZeroNorm { .. })));
    assert!(matches!(z.try_normalize(), Err(Error::ZeroNorm { .. })));
    assert!(matches!(z.log(), Err(Error::ZeroNorm { .. })));
    assert_eq!(z.norm(), (0.0, 0.0));
    let neg = DualQuaternion::new(Quaternion::new(-2.0, 0.0, 0.0, 0.0), Quaternion::one());
    assert!(matches!(neg.log(), Err(Error::Undefined { .. })));
    let nan = DualQuaternion::new(Quaternion::new(1.0, f64::NAN, 0.0, 0.0), Quaternion::one());
    assert!(matches!(nan.try_inverse(), Err(Error::NonFinite { .. })));
    assert!(DualQuaternion::<f64>::one().powf(f64::INFINITY).is_err());
}

#[test]
fn batch_rows_are_the_methods() {
    let mut r = Rng(5);
    let n = rotkit::batch::PAR_MIN + 33;
    let rows: Vec<[f64; 8]> = (0..n).map(|_| core::array::from_fn(|_| 2.0 * r.next())).collect();
    let q = |a: &[f64; 8]| DualQuaternion::new(Quaternion::new(a[0], a[1], a[2], a[3]), Quaternion::new(a[4], a[5], a[6], a[7]));
    let row = |d: DualQuaternion<f64>| -> [f64; 8] {
        let (a, b) = (d.real.to_wxyz(), d.dual.to_wxyz());
        [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]]
    };
    let mut o = vec![[0.0; 8]; n];
    k::mul(&rows, &rows[..1], &mut o);
    assert!((0..n).all(|i| o[i] == row(q(&rows[i]) * q(&rows[0]))));
    k::exp(&rows, &mut o);
    assert!((0..n).all(|i| o[i] == row(q(&rows[i]).exp())));
    k::log(&rows, &mut o).unwrap();
    assert!((0..n).all(|i| o[i] == row(q(&rows[i]).log().unwrap())));
    let mut bad = rows.clone();
    bad[7][..4].copy_from_slice(&[0.0; 4]);
    assert!(matches!(k::inverse(&bad, &mut o), Err((7, Error::ZeroNorm { .. }))));
}
