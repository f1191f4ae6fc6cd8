//! Conversions of 3D rotations and their round trips: matrices, rotation vectors and
//! modified Rodrigues parameters, compared as rotations (up to q → −q). f32 and f64.

mod common;

use common::*;
use proptest::prelude::*;
use rotkit::{Real, UnitQuaternion};
use std::f64::consts::PI;

macro_rules! round_trips {
    ($T:ident) => {
        use super::*;
        type T = $T;

        /// A rotation vector with angle in [0, π): uniform, tiny, and near π.
        fn rotvec() -> impl Strategy<Value = [f64; 3]> {
            (unit3(), prop_oneof![4 => 0.0f64..3.1, 1 => (1i32..=30).prop_map(|k| 10f64.powi(-k)), 1 => (3i32..=6).prop_map(|k| PI - 10f64.powi(-k))])
                .prop_map(|(n, a)| n.map(|c| c * a))
        }

        proptest! {
            #![proptest_config(config())]

            #[test]
            fn matrix_round_trip_gives_the_same_rotation(q in unit_quat::<T>()) {
                let back = UnitQuaternion::try_from_matrix(&q.to_matrix()).unwrap();
                prop_assert!(rot_dist(back, q) <= 8.0 * eps::<T>(), "{:?} vs {:?}", back, q);
            }

            #[test]
            fn matrix_of_a_rotation_read_back_is_the_same_matrix(q in unit_quat::<T>()) {
                let m = q.to_matrix();
                let m2 = UnitQuaternion::try_from_matrix(&m).unwrap().to_matrix();
                prop_assert!(mat_diff(&m, &m2) <= 16.0 * eps::<T>());
            }

            #[test]
            fn matrix_of_an_axis_angle_is_read_as_that_axis_angle(n in unit3(), a in rotation_angle()) {
                // Rodrigues' matrix in f64, read back: cos(a/2) + sin(a/2) n up to sign.
                let m = rodrigues(n, a).map(|r| r.map(T::c));
                let q = UnitQuaternion::try_from_matrix(&m).unwrap();
                let (s, c) = (a / 2.0).sin_cos();
                let exact = [c, s * n[0], s * n[1], s * n[2]];
                let got = wxyz(q.quaternion());
                let d = max_diff(got, exact).min(max_diff(got, exact.map(|x| -x)));
                prop_assert!(d <= 8.0 * eps::<T>(), "{:?} vs {:?}", got, exact);
            }

            #[test]
            fn rotvec_round_trip_gives_the_same_vector(v in rotvec()) {
                let v = v.map(T::c);
                let back = UnitQuaternion::from_rotvec(v).unwrap().to_rotvec();
                let scale = norm_f64(&vec3(v));
                // Relative for tiny vectors, where the Taylor branch keeps every digit.
                prop_assert!(max_diff(vec3(back), vec3(v)) <= 8.0 * eps::<T>() * scale.max(1e-300), "{:?} vs {:?}", back, v);
            }

            #[test]
            fn rotvec_round_trip_gives_the_same_rotation(q in unit_quat::<T>()) {
                let back = UnitQuaternion::from_rotvec(q.to_rotvec()).unwrap();
                prop_assert!(rot_dist(back, q) <= 8.0 * eps::<T>());
            }

            #[test]
            fn rotvec_is_the_axis_times_the_angle_in_zero_to_pi(n in unit3(), a in rotation_angle(), flip in any::<bool>()) {
                let q = UnitQuaternion::from_axis_angle(n.map(T::c), T::c(a)).unwrap();
                let q = if flip { UnitQuaternion::new_unchecked(-q.quaternion()) } else { q };
                let v = vec3(q.to_rotvec());
                let a = f(T::c(a));
                // f32's nearest π is above π: that rotation comes back as 2π − a about −n.
                let a = if a > PI { 2.0 * PI - a } else { a };
                prop_assert!((norm_f64(&v) - a).abs() <= 8.0 * eps::<T>() * a.max(1e-300));
                prop_assert!(norm_f64(&v) <= PI + 4.0 * eps::<T>());
                if a < PI - 1e-3 {
                    let exact = n.map(|c| c * a);
                    prop_assert!(max_diff(v, exact) <= 8.0 * eps::<T>() * a.max(1e-300));
                }
            }

            #[test]
            fn from_rotvec_is_cos_half_plus_sin_half_axis(v in rotvec()) {
                let v = v.map(T::c);
                let vf = vec3(v);
                let a = norm_f64(&vf);
                prop_assume!(a > 0.0);
                let (s, c) = (a / 2.0).sin_cos();
                let exact = [c, s * vf[0] / a, s * vf[1] / a, s * vf[2] / a];
                let got = wxyz(UnitQuaternion::from_rotvec(v).unwrap().quaternion());
                prop_assert!(max_diff(got, exact) <= 4.0 * eps::<T>(), "{:?} vs {:?}", got, exact);
                for k in 1..4 {
                    prop_assert!((got[k] - exact[k]).abs() <= 4.0 * eps::<T>() * exact[k].abs().max(1e-300), "component {}", k);
                }
            }

            #[test]
            fn rotvec_of_a_composition_about_one_axis_adds_angles(n in unit3(), a in 0.0f64..1.5, b in 0.0f64..1.5) {
                let (va, vb) = (n.map(|c| T::c(c * a)), n.map(|c| T::c(c * b)));
                let q = UnitQuaternion::from_rotvec(va).unwrap() * UnitQuaternion::from_rotvec(vb).unwrap();
                let sum: [f64; 3] = core::array::from_fn(|k| f(va[k]) + f(vb[k]));
                prop_assert!(max_diff(vec3(q.to_rotvec()), sum) <= 16.0 * eps::<T>());
            }

            #[test]
            fn mrp_round_trip_gives_the_same_rotation(q in unit_quat::<T>()) {
                let p = q.to_mrp();
                prop_assert!(norm_f64(&vec3(p)) <= 1.0 + 4.0 * eps::<T>(), "the shadow set is never returned");
                prop_assert!(rot_dist(UnitQuaternion::from_mrp(p).unwrap(), q) <= 8.0 * eps::<T>());
            }

            #[test]
            fn mrp_is_the_axis_times_tan_of_a_quarter_angle(n in unit3(), a in rotation_angle()) {
                let q = UnitQuaternion::from_axis_angle(n.map(T::c), T::c(a)).unwrap();
                let a = f(T::c(a));
                // Past π (f32's nearest π is above it) the MRP of norm ≤ 1 is that of 2π − a about −n.
                let exact = if a > PI { n.map(|c| -c * ((2.0 * PI - a) / 4.0).tan()) } else { n.map(|c| c * (a / 4.0).tan()) };
                prop_assert!(max_diff(vec3(q.to_mrp()), exact) <= 8.0 * eps::<T>());
            }

            #[test]
            fn mrp_inside_the_unit_ball_round_trips(p in [-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0]) {
                prop_assume!(norm_f64(&p) < 1.0 - 1e-3);
                let p = p.map(T::c);
                let back = UnitQuaternion::from_mrp(p).unwrap().to_mrp();
                prop_assert!(max_diff(vec3(back), vec3(p)) <= 8.0 * eps::<T>());
            }
        }

        #[test]
        fn from_rotvec_of_zero_is_the_identity_and_back() {
            let q = UnitQuaternion::<T>::from_rotvec([T::zero(); 3]).unwrap();
            assert_eq!(q, UnitQuaternion::identity());
            assert_eq!(q.to_rotvec(), [T::zero(); 3]);
            assert_eq!(q.to_mrp(), [T::zero(); 3]);
        }

        #[test]
        fn rotvec_of_a_half_turn_has_length_pi() {
            for axis in 0..3 {
                let mut v = [T::zero(); 3];
                v[axis] = T::c(PI);
                let back = UnitQuaternion::from_rotvec(v).unwrap().to_rotvec();
                assert!((norm_f64(&vec3(back)) - PI).abs() <= 4.0 * eps::<T>());
                // At exactly π, v and −v are the same rotation; either may come back.
                assert!((f(back[axis]).abs() - PI).abs() <= 4.0 * eps::<T>(), "{back:?}");
            }
        }

        #[test]
        fn matrix_near_half_turns_about_each_axis_picks_the_largest_component() {
            // Shepperd's method must not divide by the small w of a near-π rotation.
            for axis in 0..3 {
                for k in [0, 4, 8, 12] {
                    let a = PI - if k == 0 { 0.0 } else { 10f64.powi(-k) };
                    let mut n = [0.0; 3];
                    n[axis] = 1.0;
                    let m = rodrigues(n, a).map(|r| r.map(T::c));
                    let q = UnitQuaternion::try_from_matrix(&m).unwrap();
                    let exact = UnitQuaternion::from_axis_angle(n.map(T::c), T::c(a)).unwrap();
                    assert!(rot_dist(q, exact) <= 8.0 * eps::<T>(), "axis {axis}, π − 1e-{k}: {q:?}");
                }
            }
        }
    };
}

mod with_f32 {
    round_trips!(f32);
}

mod with_f64 {
    round_trips!(f64);
}

/// Regression (cargo fuzz, target `rotvec`): a finite rotation vector whose norm
/// overflows came back 4.000000000000002 ulps off unit norm.
#[test]
fn from_rotvec_of_an_overflowing_vector_is_unit() {
    let v = [-1.797692702900556e308_f64, -8.549023623473574e304, -8.229185841591625e304];
    let q = rotkit::UnitQuaternion::from_rotvec(v).unwrap().quaternion();
    let n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    assert!(((n2 - 1.0) / (n2.sqrt() + 1.0)).abs() <= 2.0 * f64::EPSILON, "{q:?}");
}
