//! The worked examples of the notes §7–§9 (quaternion algebra), with ERRATA.md's
//! corrected values. Integer examples are checked exactly; the rest to 1e-12 against
//! closed forms, and to ERRATA's printed digits.

// 2.718 and 1.618 are the notes' example numbers, not approximations of e and φ.
#![allow(clippy::approx_constant)]

mod common;

use common::hamilton;
use rotkit::so3::{cross, dot3};
use rotkit::Quaternion;

const TOL: f64 = 1e-12;

fn matches_printed(value: f64, printed: f64, decimals: i32) -> bool {
    (value - printed).abs() <= 0.5 * 10f64.powi(-decimals) + 1e-15
}

fn mat4_vec(m: [[f64; 4]; 4], v: [f64; 4]) -> [f64; 4] {
    core::array::from_fn(|r| (0..4).map(|c| m[r][c] * v[c]).sum())
}

fn mat4_mul(a: [[f64; 4]; 4], b: [[f64; 4]; 4]) -> [[f64; 4]; 4] {
    core::array::from_fn(|r| core::array::from_fn(|c| (0..4).map(|k| a[r][k] * b[k][c]).sum()))
}

const MINUS_I4: [[f64; 4]; 4] = [[-1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 0.0, 0.0, -1.0]];

// §7 -------------------------------------------------------------------------

#[test]
fn units_square_to_minus_one_and_ijk_is_minus_one() {
    let (i, j, k) = (Quaternion::<f64>::i(), Quaternion::j(), Quaternion::k());
    let minus_one = -Quaternion::one();
    assert_eq!(i * i, minus_one);
    assert_eq!(j * j, minus_one);
    assert_eq!(k * k, minus_one);
    assert_eq!(i * j * k, minus_one);
    assert_eq!(i * (j * k), minus_one);
}

#[test]
fn hamilton_product_follows_the_multiplication_table() {
    // The notes' §7 table, row times column: i j = k, j i = −k, ...
    let (one, i, j, k) = (Quaternion::<f64>::one(), Quaternion::i(), Quaternion::j(), Quaternion::k());
    let units = [i, j, k];
    let table = [[-one, k, -j], [-k, -one, i], [j, -i, -one]];
    for (r, row) in table.iter().enumerate() {
        for (c, expected) in row.iter().enumerate() {
            assert_eq!(units[r] * units[c], *expected, "unit {r} times unit {c}");
        }
    }
}

#[test]
fn quaternion_displays_in_algebraic_form_with_ordered_set_components() {
    // ERRATA §7.1: (a, b, c, d) = (scalar, i, j, k).
    let q = Quaternion::new(1.0, 2.0, 3.0, 4.0);
    assert_eq!(q.to_string(), "1 + 2i + 3j + 4k");
    assert_eq!((q.w, q.x, q.y, q.z), (1.0, 2.0, 3.0, 4.0));
    assert_eq!(q.to_wxyz(), [1.0, 2.0, 3.0, 4.0]);
    assert_eq!(q.to_xyzw(), [2.0, 3.0, 4.0, 1.0]);
    assert_eq!(Quaternion::from_xyzw([2.0, 3.0, 4.0, 1.0]), q);
    assert_eq!(Quaternion::new(-28.0, -19.0, 26.0, -3.0).to_string(), "-28 - 19i + 26j - 3k");
}

#[test]
fn product_of_1234_and_0560_is_minus28_minus19_26_minus3_by_hamilton_product() {
    let p = Quaternion::new(1.0, 2.0, 3.0, 4.0);
    let q = Quaternion::new(0.0, 5.0, 6.0, 0.0);
    assert_eq!((p * q).to_wxyz(), [-28.0, -19.0, 26.0, -3.0]);
    assert_eq!(hamilton([1.0, 2.0, 3.0, 4.0], [0.0, 5.0, 6.0, 0.0]), [-28.0, -19.0, 26.0, -3.0]);
}

#[test]
fn product_of_1234_and_0560_by_the_left_matrix() {
    let l = Quaternion::new(1.0, 2.0, 3.0, 4.0).left_matrix();
    assert_eq!(l, [[1.0, -2.0, -3.0, -4.0], [2.0, 1.0, -4.0, 3.0], [3.0, 4.0, 1.0, -2.0], [4.0, -3.0, 2.0, 1.0]]);
    assert_eq!(mat4_vec(l, [0.0, 5.0, 6.0, 0.0]), [-28.0, -19.0, 26.0, -3.0]);
    // The right matrix reaches the same product from the other side.
    let r = Quaternion::new(0.0, 5.0, 6.0, 0.0).right_matrix();
    assert_eq!(mat4_vec(r, [1.0, 2.0, 3.0, 4.0]), [-28.0, -19.0, 26.0, -3.0]);
}

#[test]
fn product_of_1234_and_0560_by_the_scalar_vector_formula() {
    // (w1 w2 − v1·v2, w1 v2 + w2 v1 + v1 × v2), with v1 × v2 = (−24, 20, −3).
    let (w1, v1) = (1.0, [2.0, 3.0, 4.0]);
    let (w2, v2) = (0.0, [5.0, 6.0, 0.0]);
    let c = cross(v1, v2);
    assert_eq!(c, [-24.0, 20.0, -3.0]);
    assert_eq!(dot3(v1, v2), 28.0);
    let w = w1 * w2 - dot3(v1, v2);
    let v: [f64; 3] = core::array::from_fn(|n| w1 * v2[n] + w2 * v1[n] + c[n]);
    let by_formula = Quaternion::from_scalar_vector(w, v);
    assert_eq!(by_formula.to_wxyz(), [-28.0, -19.0, 26.0, -3.0]);
    let p = Quaternion::from_scalar_vector(w1, v1);
    let q = Quaternion::from_scalar_vector(w2, v2);
    assert_eq!(p * q, by_formula);
    assert_eq!((p.scalar(), p.vector()), (w1, v1));
}

// §8 -------------------------------------------------------------------------

#[test]
fn left_matrix_of_3_minus7_2_minus2_is_the_printed_matrix_and_gives_minus101_225_82_minus98() {
    let l = Quaternion::new(3.0, -7.0, 2.0, -2.0).left_matrix();
    let printed = [[3.0, 7.0, -2.0, 2.0], [-7.0, 3.0, 2.0, 2.0], [2.0, -2.0, 3.0, 7.0], [-2.0, -2.0, -7.0, 3.0]];
    assert_eq!(l, printed);
    assert_eq!(mat4_vec(l, [-23.0, 0.0, 24.0, 8.0]), [-101.0, 225.0, 82.0, -98.0]);
    let pq = Quaternion::new(3.0, -7.0, 2.0, -2.0) * Quaternion::new(-23.0, 0.0, 24.0, 8.0);
    assert_eq!(pq.to_wxyz(), [-101.0, 225.0, 82.0, -98.0]);
}

#[test]
fn matrices_of_i_j_k_are_the_printed_ones() {
    let i = [[0.0, -1.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, -1.0], [0.0, 0.0, 1.0, 0.0]];
    let j = [[0.0, 0.0, -1.0, 0.0], [0.0, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0]];
    let k = [[0.0, 0.0, 0.0, -1.0], [0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]];
    assert_eq!(Quaternion::<f64>::i().left_matrix(), i);
    assert_eq!(Quaternion::<f64>::j().left_matrix(), j);
    assert_eq!(Quaternion::<f64>::k().left_matrix(), k);
}

#[test]
fn matrices_of_i_j_k_square_to_minus_identity_and_their_product_is_minus_identity() {
    let [i, j, k] = [Quaternion::<f64>::i(), Quaternion::j(), Quaternion::k()].map(|u| u.left_matrix());
    assert_eq!(mat4_mul(i, i), MINUS_I4);
    assert_eq!(mat4_mul(j, j), MINUS_I4);
    assert_eq!(mat4_mul(k, k), MINUS_I4);
    assert_eq!(mat4_mul(mat4_mul(i, j), k), MINUS_I4);
    // And the rest of the table: ij = k, jk = i, ki = j.
    assert_eq!(mat4_mul(i, j), k);
    assert_eq!(mat4_mul(j, k), i);
    assert_eq!(mat4_mul(k, i), j);
}

// §9 -------------------------------------------------------------------------

const Q9: [f64; 4] = [-3.14, 2.718, 1.618, -0.618];
/// 3.14² + 2.718² + 1.618² + 0.618² = 9.8596 + 7.387524 + 2.617924 + 0.381924.
const Q9_NORM2: f64 = 20.246972;

#[test]
fn conjugate_negates_the_vector_part() {
    let q = Quaternion::from_wxyz(Q9);
    assert_eq!(q.conj().to_wxyz(), [-3.14, -2.718, -1.618, 0.618]);
}

#[test]
fn quaternion_times_conjugate_is_the_real_number_20_246972() {
    let q = Quaternion::from_wxyz(Q9);
    let qq = q * q.conj();
    assert!((qq.w - Q9_NORM2).abs() <= TOL, "{qq}");
    assert!(qq.x.abs() <= TOL && qq.y.abs() <= TOL && qq.z.abs() <= TOL, "{qq}");
    assert!((q.norm2() - Q9_NORM2).abs() <= TOL);
    assert!((q.norm() - Q9_NORM2.sqrt()).abs() <= TOL);
    // ERRATA: 20.2469720 (the notes round to 20.25).
    assert!(matches_printed(qq.w, 20.2469720, 7));
    // The same product by the notes' matrix form: L(q)·q*.
    let by_matrix = mat4_vec(q.left_matrix(), q.conj().to_wxyz());
    assert!((by_matrix[0] - Q9_NORM2).abs() <= TOL && by_matrix[1..].iter().all(|v| v.abs() <= TOL));
}

#[test]
fn inverse_is_conjugate_over_squared_norm() {
    // ERRATA §9: q⁻¹ = q*/|q|², not q*/|q|.
    let q = Quaternion::from_wxyz(Q9);
    let inv = q.inverse();
    let exact = [-3.14, -2.718, -1.618, 0.618].map(|c| c / Q9_NORM2);
    for (v, e) in inv.to_wxyz().iter().zip(exact) {
        assert!((v - e).abs() <= TOL, "{inv}");
    }
    let printed = [-0.15508492, -0.13424230, -0.07991318, 0.03052308];
    for (v, p) in inv.to_wxyz().iter().zip(printed) {
        assert!(matches_printed(*v, p, 8), "{v} vs ERRATA {p}");
    }
    assert_eq!(q.try_inverse().unwrap(), inv);
}

#[test]
fn quaternion_times_its_inverse_is_one_but_the_notes_formula_gives_the_norm() {
    let q = Quaternion::from_wxyz(Q9);
    let one = q * q.inverse();
    assert!((one.w - 1.0).abs() <= TOL && one.x.abs() <= TOL && one.y.abs() <= TOL && one.z.abs() <= TOL);
    let one_left = q.inverse() * q;
    assert!((one_left - Quaternion::one()).norm() <= TOL);
    // Dividing by |q| as printed gives q q⁻¹ = |q| = 4.4997 (ERRATA §9), not 1.
    let wrong = q * (q.conj() / q.norm());
    assert!(matches_printed(wrong.w, 4.4997, 4), "{wrong}");
}
