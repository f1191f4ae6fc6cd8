//! Laws of the quaternion algebra (the notes §7–§9), as property tests over random
//! quaternions from 1e-150 to 1e150 in f64 (1e-15 to 1e15 in f32), so that products
//! of two stay finite, and from 1e-300 to 1e300 (1e-30 to 1e30) for laws of one.
//!
//! One body covers f32 and f64 through `quaternion_laws!` (glam style); tolerances are
//! a small multiple of the type's epsilon times the size of the exact result.

mod common;

use common::*;
use proptest::prelude::*;
use rotkit::{Quaternion, Real};

/// `|a − b| ≤ k·eps·scale`, componentwise, with a message naming both.
macro_rules! prop_assert_rel {
    ($a:expr, $b:expr, $k:expr, $scale:expr, $T:ty) => {{
        let (a, b) = ($a, $b);
        let tol = $k * eps::<$T>() * $scale;
        let d = qdiff(a, b);
        prop_assert!(d <= tol, "|{} − {}| = {:e} > {:e}", a, b, d, tol);
    }};
}

macro_rules! quaternion_laws {
    ($T:ident) => {
        use super::*;
        type T = $T;

        fn mat4_mul(a: &[[T; 4]; 4], b: &[[T; 4]; 4]) -> [[T; 4]; 4] {
            mat_mul(a, b)
        }

        proptest! {
            #![proptest_config(config())]

            #[test]
            fn hamilton_product_is_associative(
                (p, ep) in scaled_quat::<T>(), (q, eq) in scaled_quat::<T>(), (r, er) in scaled_quat::<T>()
            ) {
                // Keep |p||q||r| finite and normal in T.
                prop_assume!((ep + eq + er).abs() <= 2 * emax::<T>());
                let scale = qnorm(p) * qnorm(q) * qnorm(r);
                prop_assert_rel!((p * q) * r, p * (q * r), 32.0, scale, T);
            }

            #[test]
            fn hamilton_product_is_bilinear(p in moderate_quat::<T>(), q in moderate_quat::<T>(), r in moderate_quat::<T>(), s in -4.0f64..4.0) {
                let s = T::c(s);
                let scale = qnorm(p) * (qnorm(q) + qnorm(r)) + 1.0;
                prop_assert_rel!(p * (q + r), p * q + p * r, 16.0, scale, T);
                prop_assert_rel!((q + r) * p, q * p + r * p, 16.0, scale, T);
                prop_assert_rel!(p * (q * s), (p * q) * s, 16.0, scale * 4.0, T);
            }

            /// pq − qp = 2 (0, v_p × v_q): the commutator is twice the cross product, so
            /// p and q commute exactly when their vector parts are parallel.
            #[test]
            fn commutator_is_twice_the_cross_product((p, _) in scaled_quat::<T>(), (q, _) in scaled_quat::<T>()) {
                let c = rotkit::so3::cross(p.vector(), q.vector());
                let two = T::c(2.0);
                let expected = Quaternion::pure([two * c[0], two * c[1], two * c[2]]);
                prop_assert_rel!(p * q - q * p, expected, 16.0, qnorm(p) * qnorm(q), T);
            }

            #[test]
            fn norm_is_multiplicative((p, _) in scaled_quat::<T>(), (q, _) in scaled_quat::<T>()) {
                let (np, nq, npq) = (f(p.norm()), f(q.norm()), f((p * q).norm()));
                let tol = 16.0 * eps::<T>() * np * nq;
                prop_assert!((npq - np * nq).abs() <= tol, "|pq| = {:e}, |p||q| = {:e}", npq, np * nq);
            }

            #[test]
            fn norm_does_not_overflow_or_underflow(q in wide_quat::<T>()) {
                // Against a scaled f64 computation of the same components.
                let exact = qnorm(q);
                let n = f(q.norm());
                prop_assert!((n - exact).abs() <= 4.0 * eps::<T>() * exact, "{:e} vs {:e}", n, exact);
            }

            #[test]
            fn quaternion_times_inverse_is_one(q in wide_quat::<T>()) {
                let inv = q.try_inverse().unwrap();
                prop_assert_rel!(q * inv, Quaternion::one(), 16.0, 1.0, T);
                prop_assert_rel!(inv * q, Quaternion::one(), 16.0, 1.0, T);
                // And the inverse is q*/|q|²: |q⁻¹| = 1/|q|.
                let (ni, nq) = (qnorm(inv), qnorm(q));
                prop_assert!((ni * nq - 1.0).abs() <= 8.0 * eps::<T>());
            }

            #[test]
            fn inverse_of_a_product_is_the_reversed_product_of_inverses(p in moderate_quat::<T>(), q in moderate_quat::<T>()) {
                let scale = 1.0 / (qnorm(p) * qnorm(q));
                prop_assert_rel!((p * q).inverse(), q.inverse() * p.inverse(), 32.0, scale, T);
            }

            #[test]
            fn conjugate_of_a_product_is_the_reversed_product_of_conjugates((p, _) in scaled_quat::<T>(), (q, _) in scaled_quat::<T>()) {
                prop_assert_rel!((p * q).conj(), q.conj() * p.conj(), 16.0, qnorm(p) * qnorm(q), T);
            }

            #[test]
            fn quaternion_times_conjugate_is_the_real_squared_norm(q in moderate_quat::<T>()) {
                let n2 = qnorm(q) * qnorm(q);
                let qq = q * q.conj();
                prop_assert!((f(qq.w) - n2).abs() <= 8.0 * eps::<T>() * n2);
                for c in qq.vector() {
                    prop_assert!(f(c).abs() <= 8.0 * eps::<T>() * n2, "{}", qq);
                }
            }

            #[test]
            fn left_matrix_of_a_product_is_the_product_of_left_matrices((p, _) in scaled_quat::<T>(), (q, _) in scaled_quat::<T>()) {
                let lhs = mat4_mul(&p.left_matrix(), &q.left_matrix());
                let rhs = (p * q).left_matrix();
                let tol = 16.0 * eps::<T>() * qnorm(p) * qnorm(q);
                prop_assert!(mat_diff(&lhs, &rhs) <= tol);
            }

            #[test]
            fn right_matrix_of_a_product_is_the_reversed_product_of_right_matrices((p, _) in scaled_quat::<T>(), (q, _) in scaled_quat::<T>()) {
                // R(q)R(p) x = (x p) q = x (pq) = R(pq) x.
                let lhs = mat4_mul(&q.right_matrix(), &p.right_matrix());
                let rhs = (p * q).right_matrix();
                let tol = 16.0 * eps::<T>() * qnorm(p) * qnorm(q);
                prop_assert!(mat_diff(&lhs, &rhs) <= tol);
            }

            #[test]
            fn left_and_right_matrices_commute((p, _) in scaled_quat::<T>(), (q, _) in scaled_quat::<T>()) {
                // L(p)R(q) x = p x q = R(q)L(p) x: associativity in matrix form.
                let lhs = mat4_mul(&p.left_matrix(), &q.right_matrix());
                let rhs = mat4_mul(&q.right_matrix(), &p.left_matrix());
                let tol = 16.0 * eps::<T>() * qnorm(p) * qnorm(q);
                prop_assert!(mat_diff(&lhs, &rhs) <= tol);
            }

            #[test]
            fn matrices_multiply_like_the_hamilton_product((p, _) in scaled_quat::<T>(), (q, _) in scaled_quat::<T>()) {
                let pq = p * q;
                let by_left = Quaternion::from_wxyz(mat_vec(&p.left_matrix(), q.to_wxyz()));
                let by_right = Quaternion::from_wxyz(mat_vec(&q.right_matrix(), p.to_wxyz()));
                let scale = qnorm(p) * qnorm(q);
                prop_assert_rel!(by_left, pq, 8.0, scale, T);
                prop_assert_rel!(by_right, pq, 8.0, scale, T);
                // And like the notes' formula evaluated in f64.
                let oracle = hamilton(wxyz(p), wxyz(q));
                prop_assert!(max_diff(wxyz(pq), oracle) <= 8.0 * eps::<T>() * scale);
            }

            #[test]
            fn exp_of_log_is_the_identity(q in wide_quat::<T>()) {
                // The error of e^{ln|q|} grows with |ln|q||: ln|q| is only known to eps·|ln|q||.
                let ln = qnorm(q).ln().abs();
                prop_assert_rel!(q.log().exp(), q, 16.0 * (1.0 + ln), qnorm(q), T);
            }

            #[test]
            fn log_of_exp_is_the_identity_for_vector_parts_below_pi(w in -3.0f64..3.0, n in unit3(), t in 0.0f64..3.1) {
                let x = Quaternion::new(T::c(w), T::c(t * n[0]), T::c(t * n[1]), T::c(t * n[2]));
                // ln|e^x| carries eps·|w|; the angle from atan2 carries eps·t, even near π,
                // because exp rounds each component relatively and so keeps the axis.
                prop_assert_rel!(x.exp().log(), x, 16.0, 1.0 + w.abs() + t, T);
            }

            #[test]
            fn exp_of_pure_i_theta_is_cos_plus_i_sin(theta in -10.0f64..10.0, axis in 0usize..3) {
                // e^{θu} = cos θ + u sin θ for each unit u = i, j, k (the notes §4 and §10).
                let t = T::c(theta);
                let mut v = [T::zero(); 3];
                v[axis] = t;
                let e = Quaternion::pure(v).exp();
                let mut expected = [t.cos(), T::zero(), T::zero(), T::zero()];
                expected[axis + 1] = t.sin();
                prop_assert_rel!(e, Quaternion::from_wxyz(expected), 4.0, 1.0, T);
            }

            #[test]
            fn exp_is_the_sum_of_its_taylor_series(q in moderate_quat::<T>()) {
                // Σ qⁿ/n! by Hamilton products, in f64 whatever T is.
                let qf = wxyz(q);
                let mut term = [1.0, 0.0, 0.0, 0.0];
                let mut sum = term;
                for n in 1..40 {
                    term = hamilton(term, qf).map(|c| c / n as f64);
                    for (s, t) in sum.iter_mut().zip(term) {
                        *s += t;
                    }
                }
                let e = wxyz(q.exp());
                let scale = qnorm(q).exp();
                prop_assert!(max_diff(e, sum) <= 16.0 * eps::<T>() * scale, "{:?} vs {:?}", e, sum);
            }

            #[test]
            fn exp_of_a_tiny_vector_keeps_full_relative_precision(k in 1i32..30, n in unit3()) {
                // exp(v) = cos|v| + (sin|v|/|v|) v, for |v| = 10^-k: each component of the
                // vector part to a few ulps, where 0/0 or cancellation would lose it.
                let t = 10f64.powi(-k);
                let v = [T::c(t * n[0]), T::c(t * n[1]), T::c(t * n[2])];
                let tv = norm_f64(&vec3(v));
                let sinc = tv.sin() / tv;
                let e = Quaternion::pure(v).exp();
                prop_assert!((f(e.w) - tv.cos()).abs() <= 2.0 * eps::<T>());
                for (c, vc) in e.vector().iter().zip(v) {
                    let exact = sinc * f(vc);
                    prop_assert!((f(*c) - exact).abs() <= 4.0 * eps::<T>() * exact.abs(), "{:e} vs {:e}", f(*c), exact);
                }
            }

            #[test]
            fn powers_add_exponents(q in moderate_quat::<T>(), s in -2.0f64..2.0, t in -2.0f64..2.0) {
                // q^s q^t = q^(s+t): powers of one quaternion commute and add (away from
                // |q| = 0 and from the negative real axis, where log is not continuous).
                prop_assume!(f(q.w) > -0.9 * qnorm(q));
                let (s, t) = (T::c(s), T::c(t));
                let scale = qnorm(q.powf(s + t)).max(1.0);
                prop_assert_rel!(q.powf(s) * q.powf(t), q.powf(s + t), 64.0, scale, T);
            }

            #[test]
            fn integer_powers_are_repeated_products(q in moderate_quat::<T>()) {
                let q3 = q * q * q;
                prop_assert_rel!(q.powf(T::c(2.0)), q * q, 32.0, qnorm(q) * qnorm(q), T);
                prop_assert_rel!(q.powf(T::c(3.0)), q3, 48.0, qnorm(q3), T);
                prop_assert_rel!(q.powf(T::c(-1.0)), q.inverse(), 32.0, 1.0 / qnorm(q), T);
            }

            #[test]
            fn normalize_gives_unit_norm_at_any_scale(q in wide_quat::<T>()) {
                let u = q.try_normalize().unwrap();
                prop_assert!((qnorm(u) - 1.0).abs() <= 4.0 * eps::<T>());
                // Same direction: u |q| = q.
                prop_assert_rel!(u * q.norm(), q, 4.0, qnorm(q), T);
            }
        }

        #[test]
        fn units_do_not_commute() {
            // A witness: ij = k but ji = −k.
            let (i, j) = (Quaternion::<T>::i(), Quaternion::<T>::j());
            assert_eq!(i * j, Quaternion::k());
            assert_eq!(j * i, -Quaternion::k());
            assert_ne!(i * j, j * i);
        }

        #[test]
        fn try_inverse_and_try_normalize_reject_zero_and_non_finite() {
            let bad = [
                Quaternion::<T>::zero(),
                Quaternion::new(T::nan(), T::zero(), T::zero(), T::zero()),
                Quaternion::new(T::one(), T::infinity(), T::zero(), T::zero()),
                Quaternion::new(T::one(), T::zero(), T::neg_infinity(), T::zero()),
            ];
            for q in bad {
                assert!(q.try_inverse().is_err(), "{q}");
                assert!(q.try_normalize().is_err(), "{q}");
            }
        }

        #[test]
        fn log_of_a_negative_real_is_pi_times_a_unit() {
            let l = Quaternion::new(-T::c(2.0), T::zero(), T::zero(), T::zero()).log();
            assert!((f(l.w) - 2f64.ln()).abs() <= 2.0 * eps::<T>());
            let v = l.vector().map(f);
            assert!((norm_f64(&v) - std::f64::consts::PI).abs() <= 4.0 * eps::<T>(), "{l}");
            assert!(((l.exp() - Quaternion::new(-T::c(2.0), T::zero(), T::zero(), T::zero())).norm()).to_f64().unwrap() <= 8.0 * eps::<T>());
        }
    };
}

mod with_f32 {
    quaternion_laws!(f32);
}

mod with_f64 {
    quaternion_laws!(f64);
}

/// Regression (hypothesis, tests/test_quaternion_laws.py): a subnormal vector part near
/// a half turn made `atan2(|v|, w)/|v|` overflow (π/2e-311) and `log` return NaN.
#[test]
fn log_of_a_half_turn_with_a_subnormal_vector_part_is_finite() {
    use rotkit::Quaternion;
    for q in [Quaternion::new(-1.0, 0.0, 0.0, 2.225073858507e-311), Quaternion::new(-3.0, 5e-324, -5e-324, 0.0)] {
        let l = q.log();
        assert!(l.to_wxyz().iter().all(|c| c.is_finite()), "log {q:?} = {l:?}");
        assert!((l.x.powi(2) + l.y.powi(2) + l.z.powi(2)).sqrt() - std::f64::consts::PI < 1e-15, "angle of {l:?}");
        let back = l.exp();
        assert!((back - q).norm() <= 4.0 * f64::EPSILON * q.norm(), "exp(log {q:?}) = {back:?}");
    }
}

#[test]
fn log_of_a_half_turn_with_a_subnormal_vector_part_is_finite_in_f32() {
    use rotkit::Quaternion;
    let q = Quaternion::new(-1.0f32, 1e-45, 0.0, -3e-45);
    let l = q.log();
    assert!(l.to_wxyz().iter().all(|c| c.is_finite()), "log {q:?} = {l:?}");
    let angle = (l.x.powi(2) + l.y.powi(2) + l.z.powi(2)).sqrt();
    assert!((angle - std::f32::consts::PI).abs() <= 4.0 * f32::EPSILON, "angle of {l:?}");
}

/// Fuzz regression: `|q|` past the float maximum made `ln|q|` infinite.
#[test]
fn log_of_a_quaternion_whose_norm_exceeds_the_float_maximum_is_finite() {
    use rotkit::Quaternion;
    let q = Quaternion::new(f64::MAX, -1e-271, -f64::MAX / 4.0, -5e-324);
    let l = q.log();
    assert!(l.to_wxyz().iter().all(|c| c.is_finite()), "log {q:?} = {l:?}");
    // ln|q| = ln(MAX) + ln(√(1 + 1/16))
    let want = f64::MAX.ln() + 0.5 * (1.0f64 + 1.0 / 16.0).ln();
    assert!((l.w - want).abs() <= 4.0 * f64::EPSILON * want, "{} against {want}", l.w);
}
