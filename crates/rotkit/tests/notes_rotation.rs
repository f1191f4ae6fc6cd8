//! The worked examples of the notes §10–§12 (rotations by quaternions), with
//! ERRATA.md's corrected values. Exact values are closed forms in f64 and are
//! checked to 1e-12; ERRATA's printed digits are checked to the digits printed.

mod common;

use common::*;
use proptest::prelude::*;
use rotkit::{EulerSeq, Quaternion, UnitQuaternion};

const TOL: f64 = 1e-12;

fn d(x: f64) -> f64 {
    x.to_radians()
}

fn matches_printed<const N: usize>(value: [f64; N], printed: [f64; N], decimals: i32) -> bool {
    max_diff(value, printed) <= 0.5 * 10f64.powi(-decimals) + 1e-15
}

/// ERRATA's two intermediate products of §11 were rounded twice (to 8 decimals, then
/// to 7), so two printed components are one unit high in the last place:
/// 7 cos 20° = 6.57784834550 prints as 6.5778484, and the k part of example 2,
/// 0.60914094729, prints as 0.6091410. Correctly rounded they are 6.5778483 and
/// 0.6091409. Those lines are checked to one unit of the last printed digit; the
/// closed form beside them is checked to 1e-12.
fn matches_printed_to_last_digit<const N: usize>(value: [f64; N], printed: [f64; N], decimals: i32) -> bool {
    max_diff(value, printed) <= 10f64.powi(-decimals) + 1e-15
}

// §10 ------------------------------------------------------------------------

/// `e^{(α/2) n_z} e^{(β/2) n_y} e^{(γ/2) n_x}` multiplied out by hand.
fn zyx_closed_form(a: f64, b: f64, g: f64) -> [f64; 4] {
    let (sz, cz) = (a / 2.0).sin_cos();
    let (sy, cy) = (b / 2.0).sin_cos();
    let (sx, cx) = (g / 2.0).sin_cos();
    [cz * cy * cx + sz * sy * sx, cz * cy * sx - sz * sy * cx, cz * sy * cx + sz * cy * sx, sz * cy * cx - cz * sy * sx]
}

const Q10: [f64; 4] = [0.18071281, 0.60670195, -0.18071281, -0.75272738];

#[test]
fn zyx_68_122_248_is_the_errata_quaternion() {
    let exact = zyx_closed_form(d(68.0), d(122.0), d(248.0));
    assert!(matches_printed(exact, Q10, 8), "closed form {exact:?} vs ERRATA");
    let q = EulerSeq::parse("ZYX").unwrap().to_rotation(&[d(68.0), d(122.0), d(248.0)]).unwrap().quaternion();
    assert!(max_diff(q.to_wxyz(), exact) <= TOL, "{q}");
    assert!(matches_printed(q.to_wxyz(), Q10, 8));
    // The notes print 0.15 + 0.6i − 0.2j − 0.76k, which is not this rotation.
    assert!(!matches_printed(q.to_wxyz(), [0.15, 0.6, -0.2, -0.76], 2));
}

#[test]
fn intrinsic_zyx_equals_extrinsic_xyz_with_angles_reversed() {
    let exact = zyx_closed_form(d(68.0), d(122.0), d(248.0));
    let q = EulerSeq::parse("xyz").unwrap().to_rotation(&[d(248.0), d(122.0), d(68.0)]).unwrap().quaternion();
    assert!(max_diff(q.to_wxyz(), exact) <= TOL);
}

#[test]
fn zyx_is_the_product_of_half_angle_exponentials() {
    // e^{(θ/2) n} = exp of the pure quaternion (θ/2) n: the half angle of ERRATA §10.
    let e = |axis: [f64; 3], deg: f64| Quaternion::pure(axis.map(|c| c * d(deg) / 2.0)).exp();
    let q = e([0.0, 0.0, 1.0], 68.0) * e([0.0, 1.0, 0.0], 122.0) * e([1.0, 0.0, 0.0], 248.0);
    assert!(max_diff(q.to_wxyz(), zyx_closed_form(d(68.0), d(122.0), d(248.0))) <= TOL);
    let r = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], d(68.0)).unwrap()
        * UnitQuaternion::from_axis_angle([0.0, 1.0, 0.0], d(122.0)).unwrap()
        * UnitQuaternion::from_axis_angle([1.0, 0.0, 0.0], d(248.0)).unwrap();
    assert!(max_diff(r.quaternion().to_wxyz(), q.to_wxyz()) <= TOL);
}

#[test]
fn rotation_about_z_turns_the_xy_plane() {
    // ERRATA §10: n_z turns the xy plane (the notes say xz). 90° about z: x → y, z fixed.
    let q = UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], d(90.0)).unwrap();
    assert!(max_diff(q.rotate([1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]) <= TOL);
    assert!(max_diff(q.rotate([0.0, 0.0, 1.0]), [0.0, 0.0, 1.0]) <= TOL);
}

// §11 #1 ---------------------------------------------------------------------

const V1: [f64; 3] = [-2.0, 7.0, 2.0];

fn example1() -> (f64, f64, Quaternion<f64>) {
    let (s, c) = d(20.0).sin_cos();
    (s, c, Quaternion::new(c, 0.0, s, 0.0))
}

#[test]
fn example_1_left_matrix_is_the_printed_one() {
    let (s, c, q) = example1();
    let printed = [[c, 0.0, -s, 0.0], [0.0, c, 0.0, s], [s, 0.0, c, 0.0], [0.0, -s, 0.0, c]];
    assert_eq!(q.left_matrix(), printed);
}

#[test]
fn example_1_intermediate_product_is_the_errata_value() {
    let (s, c, q) = example1();
    // L(q)·(0, −2, 7, 2) by hand: (−7s, −2c + 2s, 7c, 2s + 2c).
    let exact = [-7.0 * s, -2.0 * c + 2.0 * s, 7.0 * c, 2.0 * s + 2.0 * c];
    let qv = q * Quaternion::pure(V1);
    assert!(max_diff(qv.to_wxyz(), exact) <= TOL, "{qv}");
    assert!(matches_printed_to_last_digit(qv.to_wxyz(), [-2.3941410, -1.1953450, 6.5778484, 2.5634255], 7), "{qv}");
    assert!(matches_printed(qv.to_wxyz(), [-2.3941410, -1.1953450, 6.5778483, 2.5634255], 7), "{qv}");
}

#[test]
fn example_1_turning_minus2_7_2_by_40_degrees_about_y() {
    let (_, _, q) = example1();
    let t = d(40.0);
    // About y: x' = x cos θ + z sin θ, y' = y, z' = −x sin θ + z cos θ.
    let exact = [V1[0] * t.cos() + V1[2] * t.sin(), V1[1], -V1[0] * t.sin() + V1[2] * t.cos()];
    let printed = [-0.24651367, 7.0, 2.81766411];
    assert!(matches_printed(exact, printed, 8));
    // q v q* by two Hamilton products, as the notes do it.
    let qvq = q * Quaternion::pure(V1) * q.conj();
    assert!(qvq.w.abs() <= TOL, "the scalar part vanishes: {qvq}");
    assert!(max_diff(qvq.vector(), exact) <= TOL, "{qvq}");
    // The notes' second step, L(q v)·q*, as a matrix.
    let second = (q * Quaternion::pure(V1)).left_matrix();
    let by_matrix: [f64; 4] = core::array::from_fn(|r| (0..4).map(|k| second[r][k] * q.conj().to_wxyz()[k]).sum());
    assert!(max_diff(by_matrix, [0.0, exact[0], exact[1], exact[2]]) <= TOL);
    // The rotation type, its matrix and rotate() agree.
    let r = UnitQuaternion::from_axis_angle([0.0, 1.0, 0.0], t).unwrap();
    assert!(max_diff(r.quaternion().to_wxyz(), q.to_wxyz()) <= TOL);
    assert!(max_diff(r.rotate(V1), exact) <= TOL);
    assert!(max_diff(mat_vec(&r.to_matrix(), V1), exact) <= TOL);
    assert!(matches_printed(r.rotate(V1), printed, 8));
}

// §11 #2 ---------------------------------------------------------------------

const V2: [f64; 3] = [2.0, -1.0, 2.0];

/// `(cos 17.5° + sin 17.5° j)(cos 50° + sin 50° k)` multiplied out by hand.
fn example2_closed_form() -> [f64; 4] {
    let (sy, cy) = d(17.5).sin_cos();
    let (sz, cz) = d(50.0).sin_cos();
    [cy * cz, sy * sz, sy * cz, cy * sz]
}

#[test]
fn example_2_uses_half_angles_and_is_the_errata_quaternion() {
    let exact = example2_closed_form();
    assert!(matches_printed(exact, [0.61303744, 0.23035401, 0.19328996, 0.73058957], 8));
    let q = UnitQuaternion::from_axis_angle([0.0, 1.0, 0.0], d(35.0)).unwrap()
        * UnitQuaternion::from_axis_angle([0.0, 0.0, 1.0], d(100.0)).unwrap();
    assert!(max_diff(q.quaternion().to_wxyz(), exact) <= TOL);
    // As Euler angles: intrinsic Y then Z', i.e. extrinsic z then y.
    let yz = EulerSeq::parse("YZ").unwrap().to_rotation(&[d(35.0), d(100.0)]).unwrap();
    let zy = EulerSeq::parse("zy").unwrap().to_rotation(&[d(100.0), d(35.0)]).unwrap();
    assert!(max_diff(yz.quaternion().to_wxyz(), exact) <= TOL);
    assert!(max_diff(zy.quaternion().to_wxyz(), exact) <= TOL);
}

#[test]
fn example_2_intermediate_product_is_the_errata_value() {
    let q = Quaternion::from_wxyz(example2_closed_form());
    let exact = hamilton(q.to_wxyz(), [0.0, V2[0], V2[1], V2[2]]);
    let qv = q * Quaternion::pure(V2);
    assert!(max_diff(qv.to_wxyz(), exact) <= TOL);
    assert!(matches_printed_to_last_digit(qv.to_wxyz(), [-1.7285972, 2.3432444, 0.3874337, 0.6091410], 7), "{qv}");
    assert!(matches_printed(qv.to_wxyz(), [-1.7285972, 2.3432444, 0.3874337, 0.6091409], 7), "{qv}");
}

#[test]
fn example_2_turning_2_minus1_2_by_100_about_z_then_35_about_y() {
    let (a, b) = (d(100.0), d(35.0));
    // 100° about z, then 35° about y, by the elementary formulas.
    let u = [V2[0] * a.cos() - V2[1] * a.sin(), V2[0] * a.sin() + V2[1] * a.cos(), V2[2]];
    let exact = [u[0] * b.cos() + u[2] * b.sin(), u[1], -u[0] * b.sin() + u[2] * b.cos()];
    let printed = [1.66937164, 2.14326368, 1.27264257];
    assert!(matches_printed(exact, printed, 8));
    let q = UnitQuaternion::new_unchecked(Quaternion::from_wxyz(example2_closed_form()));
    let qvq = q.quaternion() * Quaternion::pure(V2) * q.quaternion().conj();
    assert!(qvq.w.abs() <= TOL && max_diff(qvq.vector(), exact) <= TOL, "{qvq}");
    assert!(max_diff(q.rotate(V2), exact) <= TOL);
    assert!(max_diff(mat_vec(&q.to_matrix(), V2), exact) <= TOL);
    assert!(matches_printed(q.rotate(V2), printed, 8));
}

// §12 ------------------------------------------------------------------------

/// The notes' §12 formula: roll φ (about x), pitch θ (about y), yaw ψ (about z) of z'y'x'.
fn notes_rpy(q: [f64; 4]) -> [f64; 3] {
    let [w, x, y, z] = q;
    let phi = (2.0 * (w * x + y * z)).atan2(1.0 - 2.0 * (x * x + y * y));
    let s = w * y - x * z;
    let theta = -std::f64::consts::FRAC_PI_2 + 2.0 * (1.0 + 2.0 * s).sqrt().atan2((1.0 - 2.0 * s).sqrt());
    let psi = (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z));
    [phi, theta, psi]
}

#[test]
fn notes_formula_on_the_section_10_quaternion_gives_roll_68_pitch_58_yaw_minus_112() {
    let q = zyx_closed_form(d(68.0), d(122.0), d(248.0));
    let [phi, theta, psi] = notes_rpy(q);
    // ERRATA §12: (φ, θ, ψ) = (68°, 58°, −112°).
    assert!((phi - d(68.0)).abs() <= TOL && (theta - d(58.0)).abs() <= TOL && (psi - d(-112.0)).abs() <= TOL);
}

#[test]
fn zyx_from_rotation_of_the_section_10_quaternion_is_yaw_minus_112_pitch_58_roll_68() {
    // The written order of "ZYX" is (yaw about z, pitch about y', roll about x''): the
    // notes' (φ, θ, ψ) reversed. The pitch 122° is outside [−90°, 90°], so it folds to
    // 180° − 122° = 58°, and yaw and roll each gain 180°: 68 + 180 = 248 ≡ −112, 248 + 180 ≡ 68.
    let seq = EulerSeq::parse("ZYX").unwrap();
    let q = seq.to_rotation(&[d(68.0), d(122.0), d(248.0)]).unwrap();
    let (angles, locked) = seq.from_rotation(q).unwrap();
    assert!(!locked);
    assert!(max_diff(angles, [d(-112.0), d(58.0), d(68.0)]) <= TOL, "{:?}", angles.map(f64::to_degrees));
    let back = seq.to_rotation(&angles).unwrap();
    assert!(rot_dist(back, q) <= TOL, "the folded angles are the same rotation");
}

proptest! {
    #![proptest_config(config())]

    /// The notes' atan2 formula and rotkit's Bernardes–Viollet "ZYX" agree, as
    /// (φ, θ, ψ) = reversed (yaw, pitch, roll), away from the lock where the notes'
    /// φ and ψ are undefined.
    #[test]
    fn notes_atan2_formula_matches_zyx_from_rotation_reversed(q in unit_quat::<f64>()) {
        let w = q.quaternion().to_wxyz();
        let [phi, theta, psi] = notes_rpy(w);
        prop_assume!(theta.abs() < d(89.0));
        let (a, _) = EulerSeq::parse("ZYX").unwrap().from_rotation(q).unwrap();
        // Conditioning of φ, ψ grows like 1/cos θ near the lock.
        let tol = 64.0 * f64::EPSILON / theta.cos();
        prop_assert!(angle_diff(a[2], phi) <= tol, "roll {} vs {}", a[2], phi);
        prop_assert!((a[1] - theta).abs() <= tol, "pitch {} vs {}", a[1], theta);
        prop_assert!(angle_diff(a[0], psi) <= tol, "yaw {} vs {}", a[0], psi);
    }
}

#[test]
fn bernardes_viollet_pitch_is_accurate_where_the_asin_form_is_not() {
    // ERRATA §12: asin(2(q_w q_y − q_x q_z)) loses accuracy near ±90°. The rotation
    // with pitch 90° − δ, built in closed form, must give back δ to full relative-ish
    // accuracy (the quaternion's own rounding bounds the pitch to ~eps absolute).
    let seq = EulerSeq::parse("ZYX").unwrap();
    for k in [3, 5, 7, 9, 11] {
        let delta = 10f64.powi(-k);
        let pitch = std::f64::consts::FRAC_PI_2 - delta;
        let q = UnitQuaternion::new_unchecked(Quaternion::from_wxyz(zyx_closed_form(0.3, pitch, -0.7)));
        let (a, _) = seq.from_rotation(q).unwrap();
        assert!((a[1] - pitch).abs() <= 8.0 * f64::EPSILON, "δ = {delta:e}: pitch error {:e}", a[1] - pitch);
    }
}
