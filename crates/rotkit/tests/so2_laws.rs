//! Laws of 2D rotations as unit complex numbers (the notes §2–§6), for f32 and f64.

mod common;

use common::*;
use num_complex::Complex;
use proptest::prelude::*;
use rotkit::so2::complex_matrix;
use rotkit::{Error, Real, UnitComplex};
use std::f64::consts::{FRAC_PI_2, PI};

macro_rules! so2_laws {
    ($T:ident) => {
        use super::*;
        type T = $T;

        fn cdiff(a: Complex<T>, b: Complex<T>) -> f64 {
            max_diff([f(a.re), f(a.im)], [f(b.re), f(b.im)])
        }

        fn point() -> impl Strategy<Value = Complex<T>> {
            (-100.0f64..100.0, -100.0f64..100.0).prop_map(|(a, b)| Complex::new(T::c(a), T::c(b)))
        }

        proptest! {
            #![proptest_config(config())]

            #[test]
            fn e_to_the_i_theta_is_cos_theta_plus_i_sin_theta(theta in -20.0f64..20.0) {
                // Against num-complex's own exp of the pure imaginary iθ.
                let t = T::c(theta);
                let z = UnitComplex::from_angle(t).complex();
                let e = Complex::new(T::zero(), t).exp();
                prop_assert!(cdiff(z, e) <= 4.0 * eps::<T>());
                prop_assert!(cdiff(z, Complex::new(t.cos(), t.sin())) <= 2.0 * eps::<T>());
            }

            #[test]
            fn composition_adds_angles(a in -4.0f64..4.0, b in -4.0f64..4.0) {
                let (ta, tb) = (T::c(a), T::c(b));
                let ab = UnitComplex::from_angle(ta).compose(UnitComplex::from_angle(tb));
                // The exact sum of the angles as given in T, in f64.
                let sum = f(ta) + f(tb);
                let z = ab.complex();
                prop_assert!(max_diff([f(z.re), f(z.im)], [sum.cos(), sum.sin()]) <= 4.0 * eps::<T>());
                prop_assert!(angle_diff(f(ab.angle()), sum) <= 4.0 * eps::<T>());
            }

            #[test]
            fn multiplying_by_i_turns_90_degrees(p in point()) {
                // i (a + bi) = −b + ai exactly, and the angle grows by π/2.
                let i = UnitComplex::new_unchecked(Complex::new(T::zero(), T::one()));
                let q = i.rotate(p);
                prop_assert_eq!(q, Complex::new(-p.im, p.re));
                let quarter = UnitComplex::from_angle(T::c(FRAC_PI_2));
                let scale = f(p.norm()).max(1.0);
                prop_assert!(cdiff(quarter.rotate(p), q) <= 4.0 * eps::<T>() * scale);
                prop_assume!(f(p.norm()) > 1e-3);
                prop_assert!(angle_diff(f(q.arg()), f(p.arg()) + FRAC_PI_2) <= 4.0 * eps::<T>());
            }

            #[test]
            fn rotation_preserves_length(t in -4.0f64..4.0, p in point()) {
                let q = UnitComplex::from_angle(T::c(t)).rotate(p);
                prop_assert!((f(q.norm()) - f(p.norm())).abs() <= 4.0 * eps::<T>() * f(p.norm()).max(1e-30));
            }

            #[test]
            fn rotate_equals_the_rotation_matrix_times_the_point(t in -4.0f64..4.0, p in point()) {
                let r = UnitComplex::from_angle(T::c(t));
                let m = r.matrix();
                prop_assert_eq!(m, complex_matrix(r.complex()));
                let mv = mat_vec(&m, [p.re, p.im]);
                let q = r.rotate_xy([p.re, p.im]);
                let scale = f(p.norm()).max(1.0);
                prop_assert!(max_diff(mv.map(f), q.map(f)) <= 4.0 * eps::<T>() * scale);
                let (s, c) = f(T::c(t)).sin_cos();
                let exact = [f(p.re) * c - f(p.im) * s, f(p.re) * s + f(p.im) * c];
                prop_assert!(max_diff(q.map(f), exact) <= 8.0 * eps::<T>() * scale);
            }

            #[test]
            fn inverse_undoes_the_rotation(t in -4.0f64..4.0, p in point()) {
                let r = UnitComplex::from_angle(T::c(t));
                let back = r.inverse().rotate(r.rotate(p));
                prop_assert!(cdiff(back, p) <= 8.0 * eps::<T>() * f(p.norm()).max(1.0));
            }

            #[test]
            fn angle_is_in_minus_pi_to_pi_and_names_the_rotation(t in -20.0f64..20.0) {
                let r = UnitComplex::from_angle(T::c(t));
                let a = f(r.angle());
                prop_assert!((-PI..=PI).contains(&a) || (a - PI).abs() <= 2.0 * eps::<T>());
                prop_assert!(angle_diff(a, f(T::c(t))) <= 4.0 * eps::<T>() * (1.0 + t.abs()));
            }

            #[test]
            fn power_scales_the_angle(t in -3.0f64..3.0, s in -1.0f64..1.0) {
                let r = UnitComplex::from_angle(T::c(t)).powf(T::c(s));
                prop_assert!(angle_diff(f(r.angle()), f(T::c(s)) * f(T::c(t))) <= 8.0 * eps::<T>());
            }

            #[test]
            fn slerp_hits_the_endpoints_and_grows_the_angle_linearly(a in -3.0f64..3.0, b in -3.0f64..3.0, t in 0.0f64..1.0) {
                let (p, q) = (UnitComplex::from_angle(T::c(a)), UnitComplex::from_angle(T::c(b)));
                let total = f(p.angle_to(q));
                prop_assume!(total < PI - 1e-3);
                prop_assert!(cdiff(p.slerp(q, T::zero()).complex(), p.complex()) <= 4.0 * eps::<T>());
                prop_assert!(cdiff(p.slerp(q, T::one()).complex(), q.complex()) <= 8.0 * eps::<T>());
                let m = p.slerp(q, T::c(t));
                prop_assert!((f(p.angle_to(m)) - t * total).abs() <= 16.0 * eps::<T>());
                prop_assert!((f(m.angle_to(q)) - (1.0 - t) * total).abs() <= 16.0 * eps::<T>());
            }

            #[test]
            fn from_complex_normalizes_any_nonzero_number(k in -2 * emax::<T>()..=2 * emax::<T>(), t in -3.0f64..3.0) {
                let r = 10f64.powi(k);
                let z = Complex::new(T::c(r * t.cos()), T::c(r * t.sin()));
                let u = UnitComplex::try_from_complex(z).unwrap();
                prop_assert!((f(u.complex().norm()) - 1.0).abs() <= 4.0 * eps::<T>());
                prop_assert!(angle_diff(f(u.angle()), t) <= 8.0 * eps::<T>());
            }

            #[test]
            fn from_matrix_of_a_rotation_matrix_gives_its_angle(t in -3.0f64..3.0) {
                let m = UnitComplex::from_angle(T::c(t)).matrix();
                let r = UnitComplex::try_from_matrix(m, T::c(1e-3)).unwrap();
                prop_assert!(angle_diff(f(r.angle()), f(T::c(t))) <= 8.0 * eps::<T>());
            }
        }

        #[test]
        fn from_matrix_rejects_reflections_singular_and_non_finite() {
            let tol = T::c(1e-3);
            let o = T::one();
            let z = T::zero();
            let reflection = [[o, z], [z, -o]];
            assert!(matches!(UnitComplex::try_from_matrix(reflection, tol), Err(Error::NotARotation { .. })));
            let singular = [[o, o], [o, o]];
            assert!(matches!(UnitComplex::try_from_matrix(singular, tol), Err(Error::NotARotation { .. })));
            let zero = [[z, z], [z, z]];
            assert!(UnitComplex::try_from_matrix(zero, tol).is_err());
            let nan = [[T::nan(), z], [z, o]];
            assert!(matches!(UnitComplex::try_from_matrix(nan, tol), Err(Error::NonFinite { .. })));
            let far = [[T::c(2.0), z], [z, o]];
            assert!(matches!(UnitComplex::try_from_matrix(far, tol), Err(Error::NotOrthogonal { .. })));
        }

        #[test]
        fn from_complex_rejects_zero_and_non_finite() {
            assert!(matches!(UnitComplex::<T>::try_from_complex(Complex::new(T::zero(), T::zero())), Err(Error::ZeroNorm { .. })));
            assert!(matches!(UnitComplex::<T>::try_from_complex(Complex::new(T::nan(), T::one())), Err(Error::NonFinite { .. })));
            assert!(matches!(UnitComplex::<T>::try_from_complex(Complex::new(T::one(), T::infinity())), Err(Error::NonFinite { .. })));
        }
    };
}

mod with_f32 {
    so2_laws!(f32);
}

mod with_f64 {
    so2_laws!(f64);
}
