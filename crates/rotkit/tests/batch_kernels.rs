//! Each batch kernel is the scalar API applied row by row (DESIGN: "each formula is
//! written once"): the kernels call the core's formulas, so every row must equal, bit
//! for bit, the method of `UnitQuaternion`, `Quaternion` or `UnitComplex` applied to
//! it, on both sides of the parallel threshold, with the tails of the SIMD blocks,
//! with length-1 operands broadcast, and with a failing row reported by its index.
//!
//! `make test` runs this file on the SIMD backend and again with `ROTKIT_SIMD=portable`;
//! `tests/backends.rs` compares the two in one process.

mod common;

use common::*;
use num_complex::Complex;
use rotkit::batch::{self, PAR_MIN};
use rotkit::{EulerSeq, Quaternion, Real, UnitComplex, UnitQuaternion};

/// Fixed-seed inputs: splitmix64, so the test is the same on every run.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

/// Big enough that the kernels split over threads (above `PAR_MIN`, and past the
/// timed probe's work threshold even for a 1 ns kernel), and not a multiple of a chunk.
const BIG: usize = if PAR_MIN > (1 << 16) { PAR_MIN } else { 1 << 16 } + 4099;

/// One row, the tails of a four-lane block, a serial batch and a parallel one.
const SIZES: [usize; 8] = [1, 2, 3, 5, 7, 9, 257, BIG];

/// Equal bits, NaN included (a NaN result must be the same NaN-ness on both sides).
fn same<T: Real, const K: usize>(a: &[T; K], b: &[T; K]) -> bool {
    a.iter().zip(b).all(|(x, y)| x == y || (x.is_nan() && y.is_nan()))
}

macro_rules! batch_laws {
    ($T:ident) => {
        use super::*;
        type T = $T;

        fn quats(n: usize, seed: u64) -> Vec<[T; 4]> {
            let mut r = Rng(seed);
            (0..n).map(|_| [r.next(), r.next(), r.next(), r.next()].map(T::c)).collect()
        }

        /// Unit quaternions, `[x, y, z, w]`, stored as the kernels store them.
        fn rotations(n: usize, seed: u64) -> Vec<[T; 4]> {
            quats(n, seed).into_iter().map(|a| UnitQuaternion::try_new(Quaternion::from_xyzw(a)).unwrap().to_xyzw()).collect()
        }

        fn vectors(n: usize, seed: u64, scale: f64) -> Vec<[T; 3]> {
            let mut r = Rng(seed);
            (0..n).map(|_| [r.next(), r.next(), r.next()].map(|x| T::c(scale * x))).collect()
        }

        fn rot(a: &[T; 4]) -> UnitQuaternion<T> {
            UnitQuaternion::new_unchecked(Quaternion::from_xyzw(*a))
        }

        fn at<R: Copy>(s: &[R], i: usize) -> R {
            s[if s.len() == 1 { 0 } else { i }]
        }

        /// `got[i]` against `want(i)` for every row.
        fn check<const K: usize>(what: &str, n: usize, got: &[[T; K]], want: impl Fn(usize) -> [T; K]) {
            for i in 0..n {
                let w = want(i);
                assert!(same(&got[i], &w), "{what}, n = {n}, row {i}: {:?} against {w:?}", got[i]);
            }
        }

        #[test]
        fn compose_apply_and_matrix_kernels_are_the_scalar_methods() {
            for n in SIZES {
                let (a, b, v) = (rotations(n, 3), rotations(n, 4), vectors(n, 5, 4.0));
                let mut q = vec![[T::zero(); 4]; n];
                for (x, y) in [(&a[..], &b[..]), (&a[..1], &b[..]), (&a[..], &b[..1])] {
                    batch::so3::compose(x, y, &mut q);
                    check("compose", n, &q, |i| (rot(&at(x, i)) * rot(&at(y, i))).to_xyzw());
                }
                let mut w = vec![[T::zero(); 3]; n];
                for inverse in [false, true] {
                    batch::so3::apply(&a, &v, inverse, &mut w).unwrap();
                    let f = |i: usize| if inverse { rot(&a[i]).inverse_rotate(v[i]) } else { rot(&a[i]).rotate(v[i]) };
                    check("apply", n, &w, f);
                    // One rotation for every vector: its matrix, built once.
                    batch::so3::apply(&a[..1], &v, inverse, &mut w).unwrap();
                    let r = if inverse { rot(&a[0]).inverse() } else { rot(&a[0]) }.quaternion();
                    let r = Quaternion::new(r.w.widen(), r.x.widen(), r.y.widen(), r.z.widen());
                    // The matrix of the rotation as the float32 reads take it (a Newton step).
                    let u = if T::NARROW { UnitQuaternion::from_near_unit(r) } else { UnitQuaternion::new_unchecked(r) };
                    let m = u.to_matrix();
                    if n > 1 {
                        check("apply 1×n", n, &w, |i| rotkit::so3::mat_vec(&m, v[i].map(T::widen)).map(T::narrow));
                    }
                }
                let mut m = vec![[T::zero(); 9]; n];
                batch::so3::to_matrix(&a, &mut m);
                check("to_matrix", n, &m, |i| {
                    let e = rot(&a[i]).to_matrix();
                    [e[0][0], e[0][1], e[0][2], e[1][0], e[1][1], e[1][2], e[2][0], e[2][1], e[2][2]]
                });
                batch::so3::from_matrix(&m, &mut q).unwrap();
                check("from_matrix", n, &q, |i| {
                    let e = [[m[i][0], m[i][1], m[i][2]], [m[i][3], m[i][4], m[i][5]], [m[i][6], m[i][7], m[i][8]]];
                    UnitQuaternion::try_from_matrix(&e).unwrap().to_xyzw()
                });
                batch::so3::inverse(&a, &mut q);
                check("inverse", n, &q, |i| rot(&a[i]).inverse().to_xyzw());
            }
        }

        #[test]
        fn conversion_kernels_are_the_scalar_methods() {
            for n in SIZES {
                let a = rotations(n, 6);
                let mut v = vec![[T::zero(); 3]; n];
                batch::so3::to_rotvec(&a, &mut v);
                check("to_rotvec", n, &v, |i| rot(&a[i]).to_rotvec());
                let mut q = vec![[T::zero(); 4]; n];
                batch::so3::from_rotvec(&v, &mut q).unwrap();
                check("from_rotvec", n, &q, |i| UnitQuaternion::from_rotvec(v[i]).unwrap().to_xyzw());
                batch::so3::to_mrp(&a, &mut v);
                check("to_mrp", n, &v, |i| rot(&a[i]).to_mrp());
                batch::so3::from_mrp(&v, &mut q).unwrap();
                check("from_mrp", n, &q, |i| UnitQuaternion::from_mrp(v[i]).unwrap().to_xyzw());
                let raw = quats(n, 7);
                batch::so3::from_quat(&raw, false, &mut q).unwrap();
                if !T::NARROW {
                    // (float32 keeps rows that are unit as given: from_quat_keeps_... below)
                    check("from_quat", n, &q, |i| UnitQuaternion::try_new(Quaternion::from_xyzw(raw[i])).unwrap().to_xyzw());
                }
                let mut normalized = vec![[T::zero(); 4]; n];
                batch::so3::from_quat_and_normalized(&raw, false, &mut q, &mut normalized).unwrap();
                check("from_quat normalized", n, &normalized, |i| {
                    UnitQuaternion::try_new(Quaternion::from_xyzw(raw[i])).unwrap().to_xyzw()
                });
                let mut s = vec![[T::zero(); 1]; n];
                batch::so3::magnitude(&a, s.as_flattened_mut());
                check("magnitude", n, &s, |i| [rot(&a[i]).magnitude()]);
                let b = rotations(n, 8);
                batch::so3::angle_to(&a, &b, s.as_flattened_mut());
                check("angle_to", n, &s, |i| [rot(&a[i]).angle_to(rot(&b[i]))]);
                let t: Vec<T> = (0..n).map(|i| T::c(3.0 * (i % 7) as f64 / 7.0 - 1.2)).collect();
                batch::so3::powf(&a, &t, &mut q);
                check("powf", n, &q, |i| rot(&a[i]).powf(t[i]).to_xyzw());
                batch::so3::powf(&a, &t[..1], &mut q);
                check("powf broadcast t", n, &q, |i| rot(&a[i]).powf(t[0]).to_xyzw());
            }
        }

        #[test]
        fn from_quat_keeps_a_float32_quaternion_that_is_already_unit() {
            // Unit to the float's rounding: float32 keeps it bit for bit (re-rounding its
            // normalized value would move the rotation); f64 stores the normalized value.
            let unit: Vec<[T; 4]> = rotations(1000, 11);
            let band = T::eps().widen() * (1.0 + 1.0 / 256.0);
            let mut out = vec![[T::zero(); 4]; unit.len()];
            batch::so3::from_quat(&unit, false, &mut out).unwrap();
            for (i, (q, o)) in unit.iter().zip(&out).enumerate() {
                let n2: f64 = q.iter().map(|c| c.widen() * c.widen()).sum();
                let normalized = UnitQuaternion::try_new(Quaternion::from_xyzw(*q)).unwrap().to_xyzw();
                let keep = T::NARROW && (n2 - 1.0).abs() <= band;
                assert_eq!(*o, if keep { *q } else { normalized }, "i = {i}, |q|² − 1 = {:e}", n2 - 1.0);
            }
            if T::NARROW {
                assert!(unit.iter().zip(&out).all(|(q, o)| q == o), "every rounded unit quaternion is kept");
            }
            // scalar_first reorders what it keeps.
            let wxyz: Vec<[T; 4]> = unit.iter().map(|q| [q[3], q[0], q[1], q[2]]).collect();
            let mut out2 = vec![[T::zero(); 4]; unit.len()];
            batch::so3::from_quat(&wxyz, true, &mut out2).unwrap();
            assert_eq!(out, out2);
            // Just outside the band: normalized.
            let off = [T::c(0.6) * (T::one() + T::c(3.0) * T::eps()), T::c(0.8), T::zero(), T::zero()];
            let mut one = [[T::zero(); 4]];
            batch::so3::from_quat(&[off], false, &mut one).unwrap();
            assert_eq!(one[0], UnitQuaternion::try_new(Quaternion::from_xyzw(off)).unwrap().to_xyzw());
        }

        #[test]
        fn euler_kernels_are_the_scalar_methods_for_every_convention() {
            // An Euler conversion costs enough that just past PAR_MIN already splits.
            for n in [1, 3, 7, 9, PAR_MIN + 4099] {
                let a = rotations(n, 8);
                for seq in SEQUENCES {
                    let s = EulerSeq::parse(seq).unwrap();
                    let mut ang = vec![[T::zero(); 3]; n];
                    batch::so3::to_euler(&s, &a, &mut ang).unwrap();
                    check(seq, n, &ang, |i| rot(&a[i]).to_euler(s).unwrap());
                    let flat: Vec<T> = ang.iter().flatten().copied().collect();
                    let mut q = vec![[T::zero(); 4]; n];
                    batch::so3::from_euler(&s, &flat, &mut q).unwrap();
                    check(seq, n, &q, |i| UnitQuaternion::from_euler(s, ang[i]).unwrap().to_xyzw());
                }
            }
        }

        #[test]
        fn davenport_kernels_are_the_scalar_functions() {
            let n = 301;
            let a = rotations(n, 9);
            let h = 0.5f64.sqrt();
            let axes = [[[T::one(), T::zero(), T::zero()], [T::zero(), T::one(), T::zero()], [T::c(h), T::zero(), T::c(h)]]];
            let mut ang = vec![[T::zero(); 3]; n];
            for intrinsic in [false, true] {
                batch::so3::to_davenport(&axes, intrinsic, &a, &mut ang);
                check("to_davenport", n, &ang, |i| rotkit::euler::rotation_to_davenport(rot(&a[i]), &axes[0], intrinsic).0);
                let mut q = vec![[T::zero(); 4]; n];
                batch::so3::from_davenport(&axes, intrinsic, &ang, &mut q);
                check("from_davenport", n, &q, |i| rotkit::euler::davenport_to_rotation(&axes[0], intrinsic, &ang[i]).to_xyzw());
            }
        }

        #[test]
        fn to_euler_kernel_reports_gimbal_lock_when_any_element_is_locked() {
            let s = EulerSeq::parse("ZYX").unwrap();
            let mut a = rotations(BIG, 9);
            let mut ang = vec![[T::zero(); 3]; a.len()];
            // Random rotations are not locked ...
            assert!(!batch::so3::to_euler(&s, &a, &mut ang).unwrap());
            // ... until one has pitch exactly π/2, far into the parallel range.
            let last = a.len() - 3;
            a[last] = s.to_rotation(&[T::c(0.2), T::c(std::f64::consts::FRAC_PI_2), T::c(0.1)]).unwrap().to_xyzw();
            assert!(batch::so3::to_euler(&s, &a, &mut ang).unwrap());
            assert_eq!(ang[last][2], T::zero());
        }

        #[test]
        fn slerp_and_nlerp_kernels_are_the_scalar_methods_with_broadcasting() {
            for n in SIZES {
                let (a, b) = (rotations(n, 10), rotations(n, 11));
                // t outside [0, 1] too: |t| times the angle beyond π leaves the series, and
                // those rows take libm's power, mixed in one batch with the others.
                let t: Vec<T> = (0..n)
                    .map(|i| {
                        T::c(if i % 5 == 0 {
                            6.0
                        } else if i % 7 == 0 {
                            -4.0
                        } else {
                            i as f64 / n as f64
                        })
                    })
                    .collect();
                let mut out = vec![[T::zero(); 4]; n];
                for (x, y, s) in
                    [(&a[..], &b[..], &t[..]), (&a[..1], &b[..], &t[..1]), (&a[..1], &b[..1], &t[..]), (&a[..], &b[..1], &t[..1])]
                {
                    batch::so3::slerp(x, y, s, &mut out);
                    check("slerp", n, &out, |i| rot(&at(x, i)).slerp(rot(&at(y, i)), at(s, i)).to_xyzw());
                    batch::so3::nlerp(x, y, s, &mut out);
                    check("nlerp", n, &out, |i| rot(&at(x, i)).nlerp(rot(&at(y, i)), at(s, i)).to_xyzw());
                }
            }
        }

        #[test]
        fn from_rotvec_kernel_takes_long_vectors_to_libm_and_reports_the_first_bad_one() {
            let pi = std::f64::consts::PI;
            for n in SIZES {
                let mut r = Rng(21);
                let v: Vec<[T; 3]> = (0..n)
                    .map(|i| {
                        let a = [r.next(), r.next(), r.next()];
                        let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt().max(1e-3);
                        // Every third beyond π (up to 100 rad), the others up to π.
                        let theta = if i % 3 == 0 { pi + (r.next() + 1.0) * 50.0 } else { (r.next() + 1.0) * 0.5 * pi };
                        a.map(|c| T::c(c / l * theta))
                    })
                    .collect();
                let mut out = vec![[T::zero(); 4]; n];
                batch::so3::from_rotvec(&v, &mut out).unwrap();
                check("from_rotvec", n, &out, |i| UnitQuaternion::from_rotvec(v[i]).unwrap().to_xyzw());
                // Closed form: a quarter turn about each axis, and the half turn.
                for (theta, s, c) in [(pi / 2.0, (pi / 4.0).sin(), (pi / 4.0).cos()), (pi, 1.0, 0.0)] {
                    for k in 0..3 {
                        let mut a = [T::zero(); 3];
                        a[k] = T::c(theta);
                        let mut q = [[T::zero(); 4]];
                        batch::so3::from_rotvec(&[a], &mut q).unwrap();
                        let mut want = [0.0; 4];
                        want[k] = s * theta / T::c(theta).widen();
                        want[3] = c;
                        let d = (0..4).map(|j| (q[0][j].widen() - want[j]).abs()).fold(0.0, f64::max);
                        assert!(d <= eps::<T>(), "theta = {theta}, axis {k}: {:?}", q[0]);
                    }
                }
                let mut bad = v.clone();
                bad[n - 1][2] = T::infinity();
                bad[n / 2][0] = T::nan();
                let (idx, err) = batch::so3::from_rotvec(&bad, &mut out).unwrap_err();
                assert_eq!(idx, n / 2, "n = {n}");
                assert!(matches!(err, rotkit::Error::NonFinite { .. }));
            }
        }

        #[test]
        fn quaternion_kernels_are_the_algebra_per_row() {
            for n in SIZES {
                let (a, b) = (quats(n, 1), quats(n, 2));
                let q = |x: [T; 4]| Quaternion::from_wxyz(x);
                let mut out = vec![[T::zero(); 4]; n];
                for (x, y) in [(&a[..], &b[..]), (&a[..1], &b[..]), (&a[..], &b[..1])] {
                    batch::quat::mul_wxyz(x, y, &mut out);
                    check("mul", n, &out, |i| (q(at(x, i)) * q(at(y, i))).to_wxyz());
                }
                let mut s = vec![[T::zero(); 1]; n];
                batch::quat::dot_wxyz(&a, &b, s.as_flattened_mut());
                check("dot", n, &s, |i| [q(a[i]).dot(q(b[i]))]);
                batch::quat::norm2_wxyz(&a, s.as_flattened_mut());
                check("norm2", n, &s, |i| [q(a[i]).norm2()]);
                batch::quat::norm_wxyz(&a, s.as_flattened_mut());
                check("norm", n, &s, |i| [q(a[i]).norm()]);
                batch::quat::inverse_wxyz(&a, &mut out).unwrap();
                check("inverse", n, &out, |i| q(a[i]).inverse().to_wxyz());
                batch::quat::exp_wxyz(&a, &mut out);
                check("exp", n, &out, |i| q(a[i]).exp().to_wxyz());
            }
        }

        #[test]
        fn planar_kernels_are_the_unit_complex_methods() {
            for n in SIZES {
                let z = |s: u64| -> Vec<[T; 2]> {
                    let mut r = Rng(s);
                    (0..n).map(|_| UnitComplex::from_angle(T::c(3.0 * r.next()))).map(|u| [u.complex().re, u.complex().im]).collect()
                };
                let (a, b) = (z(31), z(32));
                let uc = |x: [T; 2]| UnitComplex::new_unchecked(Complex::new(x[0], x[1]));
                let pair = |u: UnitComplex<T>| [u.complex().re, u.complex().im];
                let t: Vec<T> = (0..n).map(|i| T::c(i as f64 / n as f64)).collect();
                let mut out = vec![[T::zero(); 2]; n];
                batch::so2::slerp(&a, &b, &t, &mut out);
                check("so2 slerp", n, &out, |i| pair(uc(a[i]).slerp(uc(b[i]), t[i])));
                batch::so2::inverse(&a, &mut out);
                check("so2 inverse", n, &out, |i| pair(uc(a[i]).inverse()));
                batch::so2::compose(&a, &b[..1], &mut out);
                check("so2 compose", n, &out, |i| pair(uc(a[i]) * uc(b[0])));
                let mut s = vec![[T::zero(); 1]; n];
                batch::so2::angle_to(&a, &b, s.as_flattened_mut());
                check("so2 angle_to", n, &s, |i| [uc(a[i]).angle_to(uc(b[i]))]);
            }
        }

        #[test]
        fn failing_kernels_report_the_first_bad_index() {
            for n in [1, 257, BIG] {
                let mut raw = quats(n, 12);
                let bad = [n - 1, n / 2, n / 3];
                for &i in &bad {
                    raw[i] = [T::zero(); 4];
                }
                let mut out = vec![[T::zero(); 4]; n];
                let (idx, err) = batch::so3::from_quat(&raw, true, &mut out).unwrap_err();
                assert_eq!(idx, n / 3, "n = {n}");
                assert!(matches!(err, rotkit::Error::ZeroNorm { .. }));
                // A NaN early on, where a serial head may run, wins over the later zeros.
                let early = (n / 3).min(100);
                raw[early][1] = T::nan();
                let (idx, err) = batch::so3::from_quat(&raw, true, &mut out).unwrap_err();
                assert_eq!(idx, early, "n = {n}");
                assert!(matches!(err, rotkit::Error::NonFinite { .. }));
                // A reflection among matrices, in the parallel range.
                let rots = rotations(n, 13);
                let mut m = vec![[T::zero(); 9]; n];
                batch::so3::to_matrix(&rots, &mut m);
                let j = n - 1;
                m[j] = m[j].map(|x| -x);
                let (idx, err) = batch::so3::from_matrix(&m, &mut out).unwrap_err();
                assert_eq!(idx, j);
                assert!(matches!(err, rotkit::Error::NotARotation { .. }));
            }
        }
    };
}

mod with_f32 {
    batch_laws!(f32);
}

mod with_f64 {
    batch_laws!(f64);
}

/// Regression: a NaN vector used to come out of `apply` as a NaN "result".
#[test]
fn apply_rejects_non_finite_vectors() {
    let q = [[0.0, 0.0, 0.0, 1.0_f64]];
    let v = [[1.0, 2.0, 3.0], [f64::NAN, 0.0, 0.0], [f64::INFINITY, 0.0, 0.0]];
    let mut out = [[7.0; 3]; 3];
    let err = batch::so3::apply(&q, &v, false, &mut out).unwrap_err();
    assert_eq!(err.0, 1);
    assert!(matches!(err.1, rotkit::Error::NonFinite { .. }));
    // The read-only check, for callers that must not write anything.
    assert_eq!(batch::so3::check_vectors(&v).unwrap_err().0, 1);
    // N rotations with N vectors, the bad one deep in the parallel range.
    let n = 1 << 17;
    let qs = vec![[0.0, 0.0, 0.5_f64.sqrt(), 0.5_f64.sqrt()]; n];
    let mut vs = vec![[1.0, 2.0, 3.0_f64]; n];
    vs[n - 5][2] = f64::NEG_INFINITY;
    vs[n - 2][0] = f64::NAN;
    let mut out = vec![[0.0; 3]; n];
    assert_eq!(batch::so3::apply(&qs, &vs, false, &mut out).unwrap_err().0, n - 5);
    assert_eq!(batch::so3::apply(&qs[..1], &vs, true, &mut out).unwrap_err().0, n - 5);
}

/// A finite vector whose turned image overflows is an error, not an inf "result".
#[test]
fn apply_rejects_a_vector_that_overflows_when_turned() {
    let h = 0.5_f64.sqrt();
    let q = [[0.0, 0.0, (0.5 * (1.0 - h)).sqrt(), (0.5 * (1.0 + h)).sqrt()]]; // 45° about z
    let v = [[1.0, 1.0, 0.0], [1.5e308, 1.5e308, 0.0]];
    let mut out = [[0.0; 3]; 2];
    let (i, e) = batch::so3::apply(&q, &v, false, &mut out).unwrap_err();
    assert_eq!(i, 1);
    assert!(matches!(e, rotkit::Error::Overflow { .. }), "{e}");
}
