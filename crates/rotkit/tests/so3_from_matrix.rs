//! Reading rotations from arbitrary 3×3 matrices: rejecting what is not a rotation
//! (reflections, singular and non-finite matrices) and projecting a perturbed one to
//! the nearest rotation, the orthogonal polar factor. f32 and f64.
//!
//! The polar factor `R` of a non-singular `M` is characterized by `Rᵀ M` being
//! symmetric positive definite; that, not rotkit's output, is the oracle here.

mod common;

use common::*;
use proptest::prelude::*;
use rotkit::so3::{det3, polar3};
use rotkit::{Error, Real, UnitQuaternion};

macro_rules! from_matrix_laws {
    ($T:ident) => {
        use super::*;
        type T = $T;
        type M = [[T; 3]; 3];

        fn to_t(m: [[f64; 3]; 3]) -> M {
            m.map(|r| r.map(T::c))
        }

        fn random_matrix() -> impl Strategy<Value = [[f64; 3]; 3]> {
            [[-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0], [-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0], [-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0]]
        }

        /// The size of perturbation the type can resolve: from well above T's
        /// orthogonality tolerance up to 1e-2.
        fn perturbation() -> impl Strategy<Value = f64> {
            let lo = if eps::<T>() < 1e-10 { -9 } else { -4 };
            (lo..=-2i32).prop_map(|k| 10f64.powi(k))
        }

        /// `Rᵀ M` symmetric to `tol·‖M‖` and positive definite (leading minors > 0).
        fn is_polar_factor(r: &M, m: &M, tol: f64) -> Result<(), String> {
            let h = mat_mul(&transpose3(r), m).map(|row| row.map(f));
            let asym = (0..3).flat_map(|i| (0..3).map(move |j| (i, j))).map(|(i, j)| (h[i][j] - h[j][i]).abs()).fold(0.0, nan_max);
            if asym.is_nan() || asym > tol * frobenius(m) {
                return Err(format!("Rᵀ M is not symmetric: {asym:e} (tolerance {:e})", tol * frobenius(m)));
            }
            let m1 = h[0][0];
            let m2 = h[0][0] * h[1][1] - h[0][1] * h[1][0];
            let m3 = det3_f64(&h);
            if !(m1 > 0.0 && m2 > 0.0 && m3 > 0.0) {
                return Err(format!("Rᵀ M is not positive definite: minors {m1:e} {m2:e} {m3:e}"));
            }
            Ok(())
        }

        proptest! {
            #![proptest_config(config())]

            #[test]
            fn from_matrix_rejects_reflections(q in unit_quat::<T>(), which in 0usize..4) {
                let r = q.to_matrix();
                // −R, or R with one row negated: det = −1.
                let m: M = core::array::from_fn(|i| core::array::from_fn(|j| if which == 3 || i == which { -r[i][j] } else { r[i][j] }));
                let res = UnitQuaternion::try_from_matrix(&m);
                prop_assert!(matches!(res, Err(Error::NotARotation { .. })), "{:?}", res);
            }

            #[test]
            fn from_matrix_rejects_singular_matrices(m in random_matrix(), col in 0usize..3, k in 0usize..4, a in -2.0f64..2.0, b in -2.0f64..2.0) {
                // Make one column zero, a multiple of another, or a combination of the other
                // two: rank ≤ 2, det = 0 exactly or to rounding, which must not count as a rotation.
                let mut m = to_t(m);
                let (c1, c2) = ((col + 1) % 3, (col + 2) % 3);
                for r in 0..3 {
                    m[r][col] = match k {
                        0 => T::zero(),
                        1 => m[r][c1] * T::c(2.0),
                        2 => m[r][c1] * T::c(a),
                        _ => m[r][c1] * T::c(a) + m[r][c2] * T::c(b),
                    };
                }
                let res = UnitQuaternion::try_from_matrix(&m);
                prop_assert!(res.is_err(), "det = {:e}, got {:?}", f(det3(&m)), res);
            }

            #[test]
            fn from_matrix_rejects_non_finite_entries(q in unit_quat::<T>(), i in 0usize..3, j in 0usize..3, kind in 0usize..3) {
                let mut m = q.to_matrix();
                m[i][j] = [T::nan(), T::infinity(), T::neg_infinity()][kind];
                let res = UnitQuaternion::try_from_matrix(&m);
                prop_assert!(matches!(res, Err(Error::NonFinite { .. })), "{:?}", res);
            }

            #[test]
            fn projection_of_a_perturbed_rotation_is_close_and_orthogonal(q in unit_quat::<T>(), e in random_matrix(), s in perturbation()) {
                let r0 = q.to_matrix();
                let m: M = core::array::from_fn(|i| core::array::from_fn(|j| r0[i][j] + T::c(s * e[i][j])));
                let r = UnitQuaternion::try_from_matrix(&m).unwrap().to_matrix();
                // Orthogonal with det 1 (it comes from a unit quaternion) ...
                let id = to_t([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
                prop_assert!(mat_diff(&mat_mul(&transpose3(&r), &r), &id) <= 16.0 * eps::<T>());
                // ... the polar factor of m ...
                is_polar_factor(&r, &m, 64.0 * eps::<T>()).map_err(TestCaseError::fail)?;
                // ... so no farther from m than the rotation m was made from, and close to it.
                let dist = |a: &M| frobenius(&core::array::from_fn::<[T; 3], 3, _>(|i| core::array::from_fn(|j| a[i][j] - m[i][j])));
                prop_assert!(dist(&r) <= dist(&r0) * (1.0 + 1e-6) + 16.0 * eps::<T>());
                prop_assert!(mat_diff(&r, &r0) <= 6.0 * s + 16.0 * eps::<T>());
            }

            #[test]
            fn projection_of_any_matrix_with_positive_determinant_is_its_polar_factor(m in random_matrix()) {
                let m = to_t(m);
                let d = f(det3(&m));
                // Away from singular. Newton's last step starts from a near-orthogonal X, so
                // its rounding, and so the asymmetry of Rᵀ M, is a few eps whatever σ_min.
                prop_assume!(d > 0.05);
                let r = UnitQuaternion::try_from_matrix(&m).unwrap().to_matrix();
                is_polar_factor(&r, &m, 64.0 * eps::<T>()).map_err(TestCaseError::fail)?;
                let p = polar3(&m).unwrap();
                is_polar_factor(&p, &m, 64.0 * eps::<T>()).map_err(TestCaseError::fail)?;
                prop_assert!((det3_f64(&p.map(|r| r.map(f))) - 1.0).abs() <= 16.0 * eps::<T>());
            }

            #[test]
            fn projection_ignores_a_positive_scale(q in unit_quat::<T>(), e in random_matrix(), k in -20i32..=20) {
                // s M has the same polar factor as M, even when s M's entries are tiny or huge.
                let k = k.clamp(-emax::<T>() / 2, emax::<T>() / 2);
                let sc = 10f64.powi(k);
                let r0 = q.to_matrix();
                let m: M = core::array::from_fn(|i| core::array::from_fn(|j| r0[i][j] + T::c(1e-2 * e[i][j])));
                let ms: M = m.map(|row| row.map(|v| v * T::c(sc)));
                let a = UnitQuaternion::try_from_matrix(&m).unwrap();
                let b = UnitQuaternion::try_from_matrix(&ms).unwrap();
                prop_assert!(rot_dist(a, b) <= 32.0 * eps::<T>());
            }

            #[test]
            fn rotation_matrices_scaled_by_a_positive_number_read_as_the_rotation(q in unit_quat::<T>(), k in -emax::<T>()..=emax::<T>()) {
                // det(s R) = s³ is outside the range of T for |k| > emax/1.5: the sign of the
                // determinant, not its value, decides.
                let s = T::c(10f64.powi(k));
                let m = q.to_matrix().map(|row| row.map(|v| v * s));
                let back = UnitQuaternion::try_from_matrix(&m).unwrap();
                prop_assert!(rot_dist(back, q) <= 32.0 * eps::<T>());
            }
        }

        #[test]
        fn from_matrix_rejects_the_zero_matrix_and_the_point_reflection() {
            let z = [[T::zero(); 3]; 3];
            assert!(matches!(UnitQuaternion::try_from_matrix(&z), Err(Error::NotARotation { .. })));
            let o = T::one();
            let minus_id = [[-o, T::zero(), T::zero()], [T::zero(), -o, T::zero()], [T::zero(), T::zero(), -o]];
            assert!(matches!(UnitQuaternion::try_from_matrix(&minus_id), Err(Error::NotARotation { .. })));
        }

        #[test]
        fn from_matrix_reads_the_identity_and_quarter_turns_exactly() {
            let o = T::one();
            let z = T::zero();
            let id = [[o, z, z], [z, o, z], [z, z, o]];
            assert_eq!(UnitQuaternion::try_from_matrix(&id).unwrap(), UnitQuaternion::identity());
            // 90° about z: x → y.
            let rz = [[z, -o, z], [o, z, z], [z, z, o]];
            let h = T::c(0.5f64.sqrt());
            let q = UnitQuaternion::try_from_matrix(&rz).unwrap();
            assert!(rot_dist(q, UnitQuaternion::new_unchecked(rotkit::Quaternion::new(h, z, z, h))) <= 2.0 * eps::<T>());
        }
    };
}

mod with_f32 {
    from_matrix_laws!(f32);
}

mod with_f64 {
    from_matrix_laws!(f64);
}
