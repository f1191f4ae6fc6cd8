//! The worked examples of the notes §2–§6 (2D rotations by complex numbers), with
//! ERRATA.md's corrected values. Exact values are written in closed form with f64
//! `sin`/`cos`/`sqrt` and checked to 1e-12; ERRATA's printed digits are checked to
//! the precision they are printed with.

// 2.718 and 1.618 are the notes' example numbers, not approximations of e and φ.
#![allow(clippy::approx_constant)]

use num_complex::Complex;
use rotkit::so2::complex_matrix;
use rotkit::{Quaternion, UnitComplex};

const TOL: f64 = 1e-12;

fn close(a: Complex<f64>, b: Complex<f64>, tol: f64) -> bool {
    (a.re - b.re).abs() <= tol && (a.im - b.im).abs() <= tol
}

/// `value` agrees with the ERRATA digits `printed`, which have `decimals` decimals.
fn matches_printed(value: f64, printed: f64, decimals: i32) -> bool {
    (value - printed).abs() <= 0.5 * 10f64.powi(-decimals) + 1e-15
}

fn mat2_vec(m: [[f64; 2]; 2], v: [f64; 2]) -> [f64; 2] {
    [m[0][0] * v[0] + m[0][1] * v[1], m[1][0] * v[0] + m[1][1] * v[1]]
}

// §2 -------------------------------------------------------------------------

#[test]
fn multiplying_by_i_walks_3_plus_2i_around_the_square() {
    // i(3+2i) = −2+3i, i(−2+3i) = −3−2i, i(−3−2i) = 2−3i, i(2−3i) = 3+2i.
    let expected = [Complex::new(-2.0, 3.0), Complex::new(-3.0, -2.0), Complex::new(2.0, -3.0), Complex::new(3.0, 2.0)];
    let i = UnitComplex::new_unchecked(Complex::new(0.0, 1.0));
    let quarter = UnitComplex::from_angle(std::f64::consts::FRAC_PI_2);
    let mut p = Complex::new(3.0, 2.0);
    let mut p_turned = p;
    for e in expected {
        p = i.rotate(p);
        assert_eq!(p, e, "multiplication by i is exact on integers");
        p_turned = quarter.rotate(p_turned);
        assert!(close(p_turned, e, TOL), "from_angle(π/2) turns 90°: {p_turned} vs {e}");
    }
}

#[test]
fn multiplying_by_the_quaternion_i_turns_the_complex_plane_90_degrees() {
    // The complex plane sits in the quaternions as w + x i.
    let mut p = Quaternion::new(3.0, 2.0, 0.0, 0.0);
    for e in [[-2.0, 3.0], [-3.0, -2.0], [2.0, -3.0], [3.0, 2.0]] {
        p = Quaternion::i() * p;
        assert_eq!(p.to_wxyz(), [e[0], e[1], 0.0, 0.0]);
    }
}

// §3 -------------------------------------------------------------------------

#[test]
fn rotating_2_minus_2i_by_30_degrees_gives_1_plus_sqrt3_and_1_minus_sqrt3() {
    // (cos30 + i sin30)(2 − 2i) = (2 cos30 + 2 sin30) + (2 sin30 − 2 cos30) i = (√3 + 1) + (1 − √3) i.
    let exact = Complex::new(1.0 + 3f64.sqrt(), 1.0 - 3f64.sqrt());
    // The brief's 17 digits; they round to the same f64 as 1 ± √3.
    #[allow(clippy::excessive_precision)]
    let given = Complex::new(2.7320508075688772, -0.7320508075688772);
    assert!(close(exact, given, 1e-15));
    let r = UnitComplex::from_angle(30f64.to_radians());
    let p = r.rotate(Complex::new(2.0, -2.0));
    assert!(close(p, exact, TOL), "{p}");
    // ERRATA: 2.7320508 − 0.7320508i; the notes' (2.74, −0.74) came from cos 30° ≈ .87.
    assert!(matches_printed(p.re, 2.7320508, 7) && matches_printed(p.im, -0.7320508, 7));
    assert!(!matches_printed(p.re, 2.74, 2), "the notes' rounded value is not the exact one");
}

#[test]
fn complex_rotation_equals_the_rotation_matrix_product() {
    // ERRATA §3: (a cos θ − b sin θ) + (a sin θ + b cos θ) i == R(θ)·[a, b].
    let (a, b) = (2.0, -2.0);
    let t = 30f64.to_radians();
    let r = UnitComplex::from_angle(t);
    let m = r.matrix();
    let expected_m = [[t.cos(), -t.sin()], [t.sin(), t.cos()]];
    for (row, erow) in m.iter().zip(expected_m) {
        for (v, e) in row.iter().zip(erow) {
            assert!((v - e).abs() <= TOL);
        }
    }
    let v = mat2_vec(m, [a, b]);
    let p = r.rotate_xy([a, b]);
    let exact = [a * t.cos() - b * t.sin(), a * t.sin() + b * t.cos()];
    assert!((v[0] - exact[0]).abs() <= TOL && (v[1] - exact[1]).abs() <= TOL);
    assert!((p[0] - exact[0]).abs() <= TOL && (p[1] - exact[1]).abs() <= TOL);
}

// §4 -------------------------------------------------------------------------

#[test]
fn euler_formula_matches_the_taylor_series_of_e_to_the_i_theta() {
    // ERRATA §4: e^{iθ} = Σ (iθ)ⁿ/n! = cos θ + i sin θ. Sum the series in complex arithmetic.
    for deg in [-170.0, -90.0, -30.0, 0.0, 1.0, 45.0, 80.0, 135.0, 180.0] {
        let t = f64::to_radians(deg);
        let mut term = Complex::new(1.0, 0.0);
        let mut sum = term;
        for n in 1..60 {
            term = term * Complex::new(0.0, t) / n as f64;
            sum += term;
        }
        let r = UnitComplex::from_angle(t).complex();
        assert!(close(r, sum, TOL), "θ = {deg}°: {r} vs series {sum}");
        assert!(close(r, Complex::new(t.cos(), t.sin()), TOL));
    }
}

// §5 -------------------------------------------------------------------------

#[test]
fn complex_matrix_of_i_squares_to_minus_identity() {
    // ERRATA §5: i² = −1 (the notes say 1); the matrix product shown, −I, is right.
    let m = complex_matrix(Complex::new(0.0, 1.0));
    assert_eq!(m, [[0.0, -1.0], [1.0, 0.0]]);
    let m2 = [
        [m[0][0] * m[0][0] + m[0][1] * m[1][0], m[0][0] * m[0][1] + m[0][1] * m[1][1]],
        [m[1][0] * m[0][0] + m[1][1] * m[1][0], m[1][0] * m[0][1] + m[1][1] * m[1][1]],
    ];
    assert_eq!(m2, [[-1.0, 0.0], [0.0, -1.0]]);
}

#[test]
fn complex_matrix_represents_complex_multiplication() {
    // [[a, −b], [b, a]]·[c, d] = [ac − bd, bc + ad], the product (a + bi)(c + di).
    let (a, b, c, d) = (1.5, -0.25, 3.0, 7.0);
    let v = mat2_vec(complex_matrix(Complex::new(a, b)), [c, d]);
    assert_eq!(v, [a * c - b * d, b * c + a * d]);
}

#[test]
fn rotating_minus_1_14_plus_2_5i_by_80_degrees_with_the_complex_matrix() {
    let t = 80f64.to_radians();
    let (a, b) = (-1.14, 2.5);
    // Closed form: (a cos θ − b sin θ, a sin θ + b cos θ).
    let exact = [a * t.cos() - b * t.sin(), a * t.sin() + b * t.cos()];
    let m = complex_matrix(UnitComplex::from_angle(t).complex());
    let v = mat2_vec(m, [a, b]);
    assert!((v[0] - exact[0]).abs() <= TOL && (v[1] - exact[1]).abs() <= TOL, "{v:?} vs {exact:?}");
    let p = UnitComplex::from_angle(t).rotate(Complex::new(a, b));
    assert!(close(p, Complex::new(exact[0], exact[1]), TOL));
    // ERRATA: −2.6599783 − 0.6885604i (the notes print (−2.64, −0.69)).
    assert!(matches_printed(v[0], -2.6599783, 7) && matches_printed(v[1], -0.6885604, 7), "{v:?}");
    assert!(!matches_printed(v[0], -2.64, 2), "the notes' −2.64 is off in the second decimal");
}

// §6 -------------------------------------------------------------------------

#[test]
fn complex_times_conjugate_is_the_squared_modulus_1253_477524() {
    // (35.3 + 2.718i)(35.3 − 2.718i) = 35.3² + 2.718² = 1246.09 + 7.387524.
    let z = Complex::new(35.3, 2.718);
    let exact = 1253.477524;
    // Through the complex matrix of z applied to z*.
    let v = mat2_vec(complex_matrix(z), [z.re, -z.im]);
    assert!((v[0] - exact).abs() <= TOL && v[1].abs() <= TOL, "{v:?}");
    // And through the quaternion algebra, where the complex plane is w + x i.
    let q = Quaternion::new(35.3, 2.718, 0.0, 0.0);
    let qq = q * q.conj();
    assert!((qq.w - exact).abs() <= TOL && qq.x.abs() <= TOL && qq.y == 0.0 && qq.z == 0.0);
    assert!((q.norm2() - exact).abs() <= TOL);
    assert!(matches_printed(qq.w, 1253.48, 2), "the notes' 1253.48 is right to the digits shown");
}

#[test]
fn unit_complex_from_a_non_unit_number_keeps_only_the_direction() {
    // 3 + 4i has modulus 5: the rotation is 0.6 + 0.8i, angle atan2(4, 3).
    let r = UnitComplex::try_from_complex(Complex::new(3.0, 4.0)).unwrap();
    assert!(close(r.complex(), Complex::new(0.6, 0.8), 1e-15));
    assert!((r.angle() - 4f64.atan2(3.0)).abs() <= 1e-15);
}
