//! Euler angles in all 24 conventions (12 axis sequences, intrinsic upper case and
//! extrinsic lower case), for f32 and f64: the textbook matrix product, round trips
//! compared as rotations, the documented ranges, and the gimbal lock.

mod common;

use common::*;
use proptest::prelude::*;
use rotkit::euler::{davenport_axes, davenport_to_rotation, rotation_to_davenport};
use rotkit::{EulerSeq, Real, UnitQuaternion};
use std::f64::consts::{FRAC_PI_2, PI};

fn sequence() -> impl Strategy<Value = &'static str> {
    proptest::sample::select(&SEQUENCES[..])
}

fn is_proper(seq: &str) -> bool {
    let b = seq.as_bytes();
    b[0] == b[2]
}

/// The middle angle's range: [−π/2, π/2] for Tait–Bryan, [0, π] for proper Euler.
fn middle_range(seq: &str) -> (f64, f64) {
    if is_proper(seq) {
        (0.0, PI)
    } else {
        (-FRAC_PI_2, FRAC_PI_2)
    }
}

/// The middle angle where the sequence locks: ±π/2 for Tait–Bryan, 0 and π for proper.
fn lock_angles(seq: &str) -> [f64; 2] {
    if is_proper(seq) {
        [0.0, PI]
    } else {
        [FRAC_PI_2, -FRAC_PI_2]
    }
}

macro_rules! euler_laws {
    ($T:ident) => {
        use super::*;
        type T = $T;

        fn angles() -> impl Strategy<Value = [f64; 3]> {
            [-PI..PI, -PI..PI, -PI..PI]
        }

        fn in_range(x: f64, lo: f64, hi: f64) -> bool {
            let slack = 4.0 * eps::<T>() * PI;
            x >= lo - slack && x <= hi + slack
        }

        proptest! {
            #![proptest_config(config())]

            #[test]
            fn to_rotation_is_the_product_of_elementary_rotations(seq in sequence(), a in angles()) {
                // Intrinsic "ABC" = R_A R_B R_C; extrinsic "abc" = R_C R_B R_A.
                let a = a.map(T::c);
                let q = EulerSeq::parse(seq).unwrap().to_rotation(&a).unwrap();
                prop_assert!(mat_diff(&q.to_matrix(), &euler_matrix(seq, a)) <= 16.0 * eps::<T>());
            }

            #[test]
            fn intrinsic_equals_extrinsic_reversed(seq in sequence(), a in angles()) {
                let a = a.map(T::c);
                let rev: String = seq.chars().rev().map(|c| if c.is_ascii_uppercase() { c.to_ascii_lowercase() } else { c.to_ascii_uppercase() }).collect();
                let p = EulerSeq::parse(seq).unwrap().to_rotation(&a).unwrap();
                let q = EulerSeq::parse(&rev).unwrap().to_rotation(&[a[2], a[1], a[0]]).unwrap();
                prop_assert!(rot_dist(p, q) <= 8.0 * eps::<T>());
            }

            #[test]
            fn rotation_to_euler_and_back_is_the_same_rotation(seq in sequence(), q in unit_quat::<T>()) {
                let s = EulerSeq::parse(seq).unwrap();
                let (a, _) = s.from_rotation(q).unwrap();
                prop_assert!(rot_dist(s.to_rotation(&a).unwrap(), q) <= 16.0 * eps::<T>(), "{} {:?}", seq, a);
            }

            #[test]
            fn euler_angles_come_back_in_the_documented_ranges(seq in sequence(), q in unit_quat::<T>()) {
                let (a, _) = EulerSeq::parse(seq).unwrap().from_rotation(q).unwrap();
                let (lo, hi) = middle_range(seq);
                let a = vec3(a);
                prop_assert!(in_range(a[0], -PI, PI) && in_range(a[2], -PI, PI), "{} {:?}", seq, a);
                prop_assert!(in_range(a[1], lo, hi), "{} {:?}", seq, a);
            }

            #[test]
            fn angles_inside_the_ranges_round_trip_to_themselves(seq in sequence(), a in angles()) {
                // Map the middle angle into its range, away from the lock, where the angles are unique.
                let (lo, hi) = middle_range(seq);
                let mid = lo + (hi - lo) * (0.02 + 0.96 * (a[1] + PI) / (2.0 * PI));
                let given = [a[0], mid, a[2]].map(T::c);
                let s = EulerSeq::parse(seq).unwrap();
                let (back, locked) = s.from_rotation(s.to_rotation(&given).unwrap()).unwrap();
                prop_assert!(!locked);
                // Conditioning of the outer angles grows like 1/sin of the distance to the lock.
                let dist = lock_angles(seq).iter().map(|l| (f(given[1]) - l).abs()).fold(PI, f64::min);
                let tol = 32.0 * eps::<T>() / dist.sin();
                for k in 0..3 {
                    prop_assert!(angle_diff(f(back[k]), f(given[k])) <= tol, "{} {:?} -> {:?}", seq, given, back);
                }
            }

            #[test]
            fn euler_near_gimbal_lock_round_trips_to_a_few_eps(
                seq in sequence(), a in angles(), which in 0usize..2, k in 0i32..=16, sign in any::<bool>()
            ) {
                // The middle angle at the lock, or 10^-k away from it (k = 0 means exactly).
                let delta = if k == 0 { 0.0 } else { 10f64.powi(-k) * if sign { 1.0 } else { -1.0 } };
                let mid = lock_angles(seq)[which] + delta;
                let given = [a[0], mid, a[2]].map(T::c);
                let s = EulerSeq::parse(seq).unwrap();
                let q = s.to_rotation(&given).unwrap();
                let (back, locked) = s.from_rotation(q).unwrap();
                prop_assert!(rot_dist(s.to_rotation(&back).unwrap(), q) <= 8.0 * eps::<T>(), "{} {:?} -> {:?}", seq, given, back);
                let (lo, hi) = middle_range(seq);
                prop_assert!(in_range(f(back[1]), lo, hi));
                if delta.abs() > 1e-5 {
                    prop_assert!(!locked, "{} is not locked at {} from the lock", seq, delta);
                }
            }

            #[test]
            fn davenport_with_coordinate_axes_is_euler(seq in sequence(), a in angles()) {
                let e = |i: usize| { let mut v = [T::zero(); 3]; v[i] = T::one(); v };
                let axes: [[T; 3]; 3] = core::array::from_fn(|n| e(axis_index(seq.as_bytes()[n] as char)));
                let intrinsic = seq.as_bytes()[0].is_ascii_uppercase();
                let a = a.map(T::c);
                let q = davenport_to_rotation(&axes, intrinsic, &a);
                prop_assert!(rot_dist(q, EulerSeq::parse(seq).unwrap().to_rotation(&a).unwrap()) <= 8.0 * eps::<T>());
                let (back, _) = rotation_to_davenport(q, &axes, intrinsic);
                prop_assert!(rot_dist(davenport_to_rotation(&axes, intrinsic, &back), q) <= 16.0 * eps::<T>());
            }

            #[test]
            fn davenport_about_tilted_orthogonal_axes_round_trips(r in unit_quat::<T>(), q in unit_quat::<T>(), intrinsic in any::<bool>(), proper in any::<bool>()) {
                // Axes r·e_z, r·e_y, and r·e_x (Tait–Bryan-like) or r·e_z (proper): consecutive ones orthogonal.
                let e = |i: usize| { let mut v = [T::zero(); 3]; v[i] = T::one(); r.rotate(v) };
                let axes = davenport_axes(&[e(2), e(1), if proper { e(2) } else { e(0) }]).unwrap();
                let (a, _) = rotation_to_davenport(q, &axes, intrinsic);
                prop_assert!(rot_dist(davenport_to_rotation(&axes, intrinsic, &a), q) <= 32.0 * eps::<T>());
            }
        }

        #[test]
        fn exact_gimbal_lock_is_reported_and_the_third_angle_is_zero() {
            for seq in SEQUENCES {
                let s = EulerSeq::parse(seq).unwrap();
                for lock in lock_angles(seq) {
                    let given = [T::c(0.7), T::c(lock), T::c(-0.4)];
                    let q = s.to_rotation(&given).unwrap();
                    let (back, locked) = s.from_rotation(q).unwrap();
                    assert!(locked, "{seq} at middle angle {lock}");
                    assert_eq!(back[2], T::zero(), "{seq}: the third angle is 0 at the lock: {back:?}");
                    assert!(rot_dist(s.to_rotation(&back).unwrap(), q) <= 8.0 * eps::<T>(), "{seq}: {given:?} -> {back:?}");
                }
            }
        }

        #[test]
        fn identity_has_zero_angles_in_every_tait_bryan_sequence() {
            for seq in SEQUENCES.iter().filter(|s| !is_proper(s)) {
                let (a, locked) = EulerSeq::parse(seq).unwrap().from_rotation(UnitQuaternion::<T>::identity()).unwrap();
                assert!(!locked);
                assert!(vec3(a).iter().all(|x| x.abs() <= 2.0 * eps::<T>()), "{seq}: {a:?}");
            }
        }

        #[test]
        fn single_axis_sequences_are_elementary_rotations() {
            for (seq, axis) in [("X", 0), ("y", 1), ("Z", 2)] {
                let q = EulerSeq::parse(seq).unwrap().to_rotation(&[T::c(0.3)]).unwrap();
                assert!(mat_diff(&q.to_matrix(), &elementary_matrix(axis, T::c(0.3))) <= 4.0 * eps::<T>());
                assert!(EulerSeq::parse(seq).unwrap().from_rotation(q).is_err(), "angles need 3 axes");
            }
        }
    };
}

mod with_f32 {
    euler_laws!(f32);
}

mod with_f64 {
    euler_laws!(f64);
}

#[test]
fn every_convention_parses_with_its_case_deciding_intrinsic() {
    for seq in SEQUENCES {
        let s = EulerSeq::parse(seq).unwrap();
        assert_eq!(s.is_intrinsic(), seq.as_bytes()[0].is_ascii_uppercase(), "{seq}");
        assert_eq!(s.is_proper(), is_proper(seq), "{seq}");
        assert_eq!(s.axes(), seq.chars().map(axis_index).collect::<Vec<_>>().as_slice());
    }
}

#[test]
fn parse_rejects_mixed_case_repeats_and_bad_letters() {
    for bad in ["", "xyZ", "XXY", "xyy", "abc", "XYZX", "x y", "XYz"] {
        assert!(EulerSeq::parse(bad).is_err(), "{bad:?}");
    }
}
