//! Laws of 3D rotations as unit quaternions (the notes §10–§11): rotating vectors,
//! composing, the matrix form, powers and interpolation. For f32 and f64 alike.

mod common;

use common::*;
use proptest::prelude::*;
use rotkit::{Quaternion, Real, UnitQuaternion};
use std::f64::consts::PI;

macro_rules! so3_laws {
    ($T:ident) => {
        use super::*;
        type T = $T;

        fn v3diff(a: [T; 3], b: [T; 3]) -> f64 {
            max_diff(vec3(a), vec3(b))
        }

        fn len(v: [T; 3]) -> f64 {
            norm_f64(&vec3(v))
        }

        /// `q v q*` by two Hamilton products, as the notes §11 computes it.
        fn sandwich(q: UnitQuaternion<T>, v: [T; 3]) -> Quaternion<T> {
            let q = q.quaternion();
            q * Quaternion::pure(v) * q.conj()
        }

        proptest! {
            #![proptest_config(config())]

            #[test]
            fn rotate_equals_q_v_q_conj_by_two_hamilton_products(q in unit_quat::<T>(), v in vector3::<T>()) {
                let s = sandwich(q, v);
                let tol = 16.0 * eps::<T>() * len(v).max(1e-300);
                prop_assert!(f(s.w).abs() <= tol, "scalar part of q v q*: {}", s);
                prop_assert!(v3diff(q.rotate(v), s.vector()) <= tol);
            }

            #[test]
            fn to_matrix_agrees_with_q_v_q_conj(q in unit_quat::<T>(), v in vector3::<T>()) {
                let mv = mat_vec(&q.to_matrix(), v);
                prop_assert!(v3diff(mv, sandwich(q, v).vector()) <= 16.0 * eps::<T>() * len(v));
            }

            #[test]
            fn to_matrix_is_orthogonal_with_determinant_one(q in unit_quat::<T>()) {
                let m = q.to_matrix();
                let mtm = mat_mul(&transpose3(&m), &m);
                let id = [[T::one(), T::zero(), T::zero()], [T::zero(), T::one(), T::zero()], [T::zero(), T::zero(), T::one()]];
                prop_assert!(mat_diff(&mtm, &id) <= 16.0 * eps::<T>());
                let mf = m.map(|r| r.map(f));
                prop_assert!((det3_f64(&mf) - 1.0).abs() <= 16.0 * eps::<T>());
            }

            #[test]
            fn axis_angle_matrix_is_rodrigues_formula(n in unit3(), a in rotation_angle()) {
                let axis = n.map(T::c);
                let angle = T::c(a);
                let q = UnitQuaternion::from_axis_angle(axis, angle).unwrap();
                prop_assert!(mat_diff(&q.to_matrix(), &rodrigues(axis, angle)) <= 16.0 * eps::<T>());
                // The axis is fixed and the angle is the magnitude.
                prop_assert!(v3diff(q.rotate(axis), axis) <= 8.0 * eps::<T>());
                prop_assert!((f(q.magnitude()) - f(angle)).abs() <= 8.0 * eps::<T>());
            }

            #[test]
            fn rotation_preserves_lengths_and_angles(q in unit_quat::<T>(), a in vector3::<T>(), b in vector3::<T>()) {
                let (ra, rb) = (q.rotate(a), q.rotate(b));
                prop_assert!((len(ra) - len(a)).abs() <= 16.0 * eps::<T>() * len(a));
                let dot = |x: [T; 3], y: [T; 3]| vec3(x).iter().zip(vec3(y)).map(|(p, q)| p * q).sum::<f64>();
                prop_assert!((dot(ra, rb) - dot(a, b)).abs() <= 32.0 * eps::<T>() * len(a) * len(b));
                // And handedness: R(a × b) = Ra × Rb.
                let c = rotkit::so3::cross(a, b);
                prop_assert!(v3diff(q.rotate(c), rotkit::so3::cross(ra, rb)) <= 64.0 * eps::<T>() * len(a) * len(b));
            }

            #[test]
            fn composition_rotates_by_the_right_factor_first(p in unit_quat::<T>(), q in unit_quat::<T>(), v in vector3::<T>()) {
                // (p q) v = p (q v): active rotations, the right factor acts first.
                let tol = 32.0 * eps::<T>() * len(v);
                prop_assert!(v3diff((p * q).rotate(v), p.rotate(q.rotate(v))) <= tol);
                let m = mat_mul(&p.to_matrix(), &q.to_matrix());
                prop_assert!(mat_diff(&(p * q).to_matrix(), &m) <= 32.0 * eps::<T>());
            }

            #[test]
            fn inverse_undoes_the_rotation(q in unit_quat::<T>(), v in vector3::<T>()) {
                let tol = 32.0 * eps::<T>() * len(v);
                prop_assert!(v3diff(q.inverse().rotate(q.rotate(v)), v) <= tol);
                prop_assert!(v3diff(q.inverse_rotate(q.rotate(v)), v) <= tol);
                prop_assert!(rot_dist(q * q.inverse(), UnitQuaternion::identity()) <= 4.0 * eps::<T>());
            }

            #[test]
            fn q_and_minus_q_are_the_same_rotation(q in unit_quat::<T>(), v in vector3::<T>()) {
                let m = UnitQuaternion::new_unchecked(-q.quaternion());
                prop_assert!(v3diff(q.rotate(v), m.rotate(v)) <= 4.0 * eps::<T>() * len(v));
                prop_assert!(mat_diff(&q.to_matrix(), &m.to_matrix()) == 0.0);
                prop_assert_eq!(q.canonical().quaternion(), m.canonical().quaternion());
            }

            #[test]
            fn canonical_has_non_negative_scalar_part_and_is_the_same_rotation(q in unit_quat::<T>()) {
                let c = q.canonical();
                prop_assert!(c.quaternion().w >= T::zero());
                prop_assert!(rot_dist(c, q) == 0.0);
            }

            #[test]
            fn magnitude_is_the_angle_in_zero_to_pi(n in unit3(), a in rotation_angle(), flip in any::<bool>()) {
                let q = UnitQuaternion::from_axis_angle(n.map(T::c), T::c(a)).unwrap();
                let q = if flip { UnitQuaternion::new_unchecked(-q.quaternion()) } else { q };
                let m = f(q.magnitude());
                prop_assert!((0.0..=PI + 4.0 * eps::<T>()).contains(&m));
                prop_assert!((m - f(T::c(a))).abs() <= 8.0 * eps::<T>(), "{} vs {}", m, a);
            }

            #[test]
            fn angle_to_is_a_symmetric_invariant_distance(p in unit_quat::<T>(), q in unit_quat::<T>(), r in unit_quat::<T>()) {
                let d = f(p.angle_to(q));
                prop_assert!((d - f(q.angle_to(p))).abs() <= 8.0 * eps::<T>());
                // Left-invariant: the distance from r p to r q is that from p to q.
                prop_assert!((f((r * p).angle_to(r * q)) - d).abs() <= 16.0 * eps::<T>());
                prop_assert!(f(p.angle_to(p)) <= 4.0 * eps::<T>());
            }

            #[test]
            fn slerp_hits_the_endpoints(p in unit_quat::<T>(), q in unit_quat::<T>()) {
                prop_assert!(rot_dist(p.slerp(q, T::zero()), p) <= 4.0 * eps::<T>());
                prop_assert!(rot_dist(p.slerp(q, T::one()), q) <= 16.0 * eps::<T>());
            }

            #[test]
            fn slerp_angle_grows_linearly_along_the_geodesic(p in unit_quat::<T>(), q in unit_quat::<T>(), t in 0.0f64..=1.0) {
                let total = f(p.angle_to(q));
                let tt = f(T::c(t));
                let m = p.slerp(q, T::c(t));
                prop_assert!((f(p.angle_to(m)) - tt * total).abs() <= 32.0 * eps::<T>(), "{} vs {}", f(p.angle_to(m)), tt * total);
                prop_assert!((f(m.angle_to(q)) - (1.0 - tt) * total).abs() <= 32.0 * eps::<T>());
                prop_assert!((qnorm(m.quaternion()) - 1.0).abs() <= 8.0 * eps::<T>());
            }

            #[test]
            fn slerp_takes_the_shorter_arc(p in unit_quat::<T>(), q in unit_quat::<T>(), t in 0.0f64..=1.0) {
                // −q is the same rotation, so the path must not depend on the sign.
                prop_assume!(f(p.quaternion().dot(q.quaternion())).abs() > 1e-3);
                let mq = UnitQuaternion::new_unchecked(-q.quaternion());
                prop_assert!(rot_dist(p.slerp(q, T::c(t)), p.slerp(mq, T::c(t))) <= 32.0 * eps::<T>());
                prop_assert!(f(p.angle_to(q)) <= PI + 8.0 * eps::<T>());
            }

            #[test]
            fn slerp_of_nearly_equal_rotations_stays_accurate(p in unit_quat::<T>(), n in unit3(), k in 4i32..=14, t in 0.0f64..=1.0) {
                // A tiny step: no 0/0 from sin θ in the denominator.
                let a = 10f64.powi(-k);
                let step = UnitQuaternion::from_axis_angle(n.map(T::c), T::c(a)).unwrap();
                let q = p * step;
                let m = p.slerp(q, T::c(t));
                let expected = p * UnitQuaternion::from_axis_angle(n.map(T::c), T::c(a * t)).unwrap();
                prop_assert!(rot_dist(m, expected) <= 16.0 * eps::<T>());
            }

            #[test]
            fn nlerp_hits_the_endpoints_and_stays_on_the_geodesic(p in unit_quat::<T>(), q in unit_quat::<T>(), t in 0.0f64..=1.0) {
                prop_assume!(f(p.angle_to(q)) < PI - 1e-2);
                prop_assert!(rot_dist(p.nlerp(q, T::zero()), p) <= 4.0 * eps::<T>());
                prop_assert!(rot_dist(p.nlerp(q, T::one()), q) <= 4.0 * eps::<T>());
                let m = p.nlerp(q, T::c(t));
                let (a, b, total) = (f(p.angle_to(m)), f(m.angle_to(q)), f(p.angle_to(q)));
                // nlerp stays in the plane of p and q, so on the great circle between them.
                prop_assert!((a + b - total).abs() <= 32.0 * eps::<T>());
                prop_assert!((qnorm(m.quaternion()) - 1.0).abs() <= 4.0 * eps::<T>());
            }

            #[test]
            fn power_scales_the_angle_about_the_same_axis(n in unit3(), a in 0.0f64..3.1, s in -1.0f64..1.0) {
                let axis = n.map(T::c);
                let q = UnitQuaternion::from_axis_angle(axis, T::c(a)).unwrap();
                let expected = UnitQuaternion::from_axis_angle(axis, T::c(f(T::c(a)) * f(T::c(s)))).unwrap();
                prop_assert!(rot_dist(q.powf(T::c(s)), expected) <= 16.0 * eps::<T>());
            }

            #[test]
            fn power_two_is_the_square_and_half_powers_compose(q in unit_quat::<T>()) {
                prop_assert!(rot_dist(q.powf(T::c(2.0)), q * q) <= 16.0 * eps::<T>());
                let h = q.powf(T::c(0.5));
                prop_assert!(rot_dist(h * h, q) <= 16.0 * eps::<T>());
                prop_assert!(rot_dist(q.powf(T::c(-1.0)), q.inverse()) <= 16.0 * eps::<T>());
                prop_assert!(rot_dist(q.powf(T::zero()), UnitQuaternion::identity()) == 0.0);
            }
        }

        #[test]
        fn try_new_rejects_zero_and_non_finite_quaternions() {
            assert!(UnitQuaternion::try_new(Quaternion::<T>::zero()).is_err());
            assert!(UnitQuaternion::try_new(Quaternion::new(T::nan(), T::one(), T::zero(), T::zero())).is_err());
            assert!(UnitQuaternion::try_new(Quaternion::new(T::one(), T::zero(), T::infinity(), T::zero())).is_err());
        }

        #[test]
        fn try_new_normalizes_tiny_and_huge_quaternions() {
            for s in [T::min_positive_value(), T::c(1e-30), T::c(1e30), T::max_value() / T::c(4.0)] {
                let q = UnitQuaternion::try_new(Quaternion::new(s, s, s, s)).unwrap();
                assert!(qdiff(q.quaternion(), Quaternion::new(T::c(0.5), T::c(0.5), T::c(0.5), T::c(0.5))) <= 4.0 * eps::<T>(), "{s:e}");
            }
        }

        #[test]
        fn slerp_of_opposite_rotations_is_half_way() {
            // 180° apart: both arcs are equally short, and either is a valid answer, but the
            // half-way point must be 90° from both ends.
            let p = UnitQuaternion::<T>::identity();
            let q = UnitQuaternion::from_axis_angle([T::zero(), T::zero(), T::one()], T::c(PI)).unwrap();
            let m = p.slerp(q, T::c(0.5));
            assert!((f(p.angle_to(m)) - PI / 2.0).abs() <= 8.0 * eps::<T>());
            assert!((f(m.angle_to(q)) - PI / 2.0).abs() <= 8.0 * eps::<T>());
        }
    };
}

mod with_f32 {
    so3_laws!(f32);
}

mod with_f64 {
    so3_laws!(f64);
}
