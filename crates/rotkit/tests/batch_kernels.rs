//! The batch kernels are loops over the per-element formulas (DESIGN: "each formula is
//! written once, per element"). So each kernel must equal, bit for bit, the element
//! formula applied one at a time in `T::Wide` (f64) and rounded to `T` (the kernels
//! compute float32 data in f64), on both sides of the parallel threshold, with
//! length-1 operands broadcast, and a failing element reported by its index. The
//! exceptions are the kernels with functions of their own where the core calls libm
//! (`to_euler`'s `atan2`, `slerp`'s series): those equal the core's to a few roundings,
//! and the core's bit for bit wherever they hand an element back to it.

mod common;

use common::*;
use rotkit::batch::{self, PAR_MIN};
use rotkit::so3::mat_vec;
use rotkit::{EulerSeq, Quaternion, Real, UnitQuaternion};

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

/// One element, a serial batch, and a parallel one.
const SIZES: [usize; 3] = [1, 257, BIG];

macro_rules! batch_laws {
    ($T:ident) => {
        use super::*;
        type T = $T;
        type W = <T as Real>::Wide;

        /// Rounds a wide result to storage, as the kernels do.
        fn st<const K: usize>(a: [W; K]) -> [T; K] {
            a.map(T::narrow)
        }
        fn wd<const K: usize>(a: [T; K]) -> [W; K] {
            a.map(T::widen)
        }
        fn sq(u: UnitQuaternion<W>) -> [T; 4] {
            st(u.quaternion().to_xyzw())
        }

        fn quats(n: usize, seed: u64) -> Vec<[T; 4]> {
            let mut r = Rng(seed);
            (0..n).map(|_| [r.next(), r.next(), r.next(), r.next()].map(T::c)).collect()
        }

        /// Unit quaternions, `[x, y, z, w]`.
        fn rotations(n: usize, seed: u64) -> Vec<[T; 4]> {
            quats(n, seed).into_iter().map(|a| UnitQuaternion::try_new(Quaternion::from_xyzw(a)).unwrap().quaternion().to_xyzw()).collect()
        }

        fn vectors(n: usize, seed: u64) -> Vec<[T; 3]> {
            let mut r = Rng(seed);
            (0..n).map(|_| [r.next(), r.next(), r.next()].map(|x| T::c(4.0 * x))).collect()
        }

        /// A stored rotation widened as it is (compose: the product takes the Newton step).
        fn rot_w(a: &[T; 4]) -> UnitQuaternion<W> {
            UnitQuaternion::new_unchecked(Quaternion::from_xyzw(wd(*a)))
        }

        /// A stored rotation as the other kernels read it: widened, and for float32 data made
        /// unit in f64 by one Newton step.
        fn rot(a: &[T; 4]) -> UnitQuaternion<W> {
            let q = Quaternion::from_xyzw(wd(*a));
            if T::eps().widen() > W::eps() {
                UnitQuaternion::from_near_unit(q)
            } else {
                UnitQuaternion::new_unchecked(q)
            }
        }

        #[test]
        fn quaternion_product_kernel_is_the_hamilton_product_per_element() {
            for n in SIZES {
                let (a, b) = (quats(n, 1), quats(n, 2));
                let mut out = vec![[T::zero(); 4]; n];
                batch::quat::mul_wxyz(&a, &b, &mut out);
                for i in 0..n {
                    assert_eq!(out[i], st((Quaternion::from_wxyz(wd(a[i])) * Quaternion::from_wxyz(wd(b[i]))).to_wxyz()), "n = {n}, i = {i}");
                }
                // Broadcasting either side from length 1.
                batch::quat::mul_wxyz(&a[..1], &b, &mut out);
                assert!((0..n).all(|i| out[i] == st((Quaternion::from_wxyz(wd(a[0])) * Quaternion::from_wxyz(wd(b[i]))).to_wxyz())));
                batch::quat::mul_wxyz(&a, &b[..1], &mut out);
                assert!((0..n).all(|i| out[i] == st((Quaternion::from_wxyz(wd(a[i])) * Quaternion::from_wxyz(wd(b[0]))).to_wxyz())));
            }
        }

        /// The fused (FMA) formulas of the AVX2 float32 kernels (`batch::simd`), per element.
        fn norm2_fused(q: [W; 4]) -> W {
            q[1].mul_add(q[1], q[0] * q[0]) + q[3].mul_add(q[3], q[2] * q[2])
        }
        fn compose_fused(a: &[T; 4], b: &[T; 4]) -> [T; 4] {
            let (qa, qb) = (wd(*a), wd(*b));
            let ([b_, c, d, a_], [f, g, h, e]) = (qa, qb);
            let (a, b) = (a_, b_);
            let w = (-b).mul_add(f, a * e) - d.mul_add(h, c * g);
            let x = a.mul_add(f, b * e) + (-d).mul_add(g, c * h);
            let y = d.mul_add(f, c * e) + (-b).mul_add(h, a * g);
            let z = (-c).mul_add(f, d * e) + a.mul_add(h, b * g);
            let s = (-0.5f64).mul_add(norm2_fused(qa) * norm2_fused(qb), 1.5);
            st([x, y, z, w].map(|c| c * s))
        }
        fn apply_fused(q: &[T; 4], v: &[T; 3], inverse: bool) -> [T; 3] {
            let q = wd(*q);
            let k = 2.0 - norm2_fused(q);
            let (u, w) = ([q[0], q[1], q[2]], if inverse { -q[3] } else { q[3] });
            let cross = |a: [W; 3], b: [W; 3]| [a[1].mul_add(b[2], -(a[2] * b[1])), a[2].mul_add(b[0], -(a[0] * b[2])), a[0].mul_add(b[1], -(a[1] * b[0]))];
            let v = wd(*v);
            let c = cross(u, v);
            let t = c.map(|c| c + c);
            let ut = cross(u, t);
            st(core::array::from_fn(|i| k.mul_add(w.mul_add(t[i], ut[i]), v[i])))
        }
        /// One composition by the element formula: float64 the compensated product of
        /// `UnitQuaternion * UnitQuaternion`; float32 (widened) the plain Hamilton product
        /// and its Newton step.
        fn compose_element(a: &[T; 4], b: &[T; 4]) -> [T; 4] {
            if T::eps().widen() > W::eps() {
                sq(UnitQuaternion::from_near_unit(rot_w(a).quaternion() * rot_w(b).quaternion()))
            } else {
                sq(rot_w(a) * rot_w(b))
            }
        }
        /// Whether this `T` runs the AVX2 kernels here.
        fn fused() -> bool {
            core::any::TypeId::of::<T>() == core::any::TypeId::of::<f32>() && batch::simd_available()
        }

        #[test]
        fn compose_and_apply_kernels_are_the_element_formulas() {
            // Sizes around the four-element blocks of the AVX2 kernels, too: the blocks and
            // the scalar tail must agree bit for bit.
            for n in [1, 2, 3, 4, 5, 7, 8, 9, 257, BIG] {
                let (a, b, v) = (rotations(n, 3), rotations(n, 4), vectors(n, 5));
                let mut q = vec![[T::zero(); 4]; n];
                batch::so3::compose(&a, &b, &mut q);
                for i in 0..n {
                    let want = if fused() { compose_fused(&a[i], &b[i]) } else { compose_element(&a[i], &b[i]) };
                    assert_eq!(q[i], want, "compose, n = {n}, i = {i}");
                }
                // Broadcasting either side (float64 runs its AVX2 kernel here too).
                batch::so3::compose(&a[..1], &b, &mut q);
                assert!((0..n).all(|i| q[i] == compose_element(&a[0], &b[i])), "compose broadcast a, n = {n}");
                batch::so3::compose(&a, &b[..1], &mut q);
                assert!((0..n).all(|i| q[i] == compose_element(&a[i], &b[0])), "compose broadcast b, n = {n}");
                let mut q1 = [[T::zero(); 4]];
                batch::so3::compose(&a[..1], &b[..1], &mut q1);
                assert_eq!(q1[0], compose_element(&a[0], &b[0]), "compose of one pair");
                let mut w = vec![[T::zero(); 3]; n];
                batch::so3::apply(&a, &v, false, &mut w).unwrap();
                for i in 0..n {
                    let want = if fused() { apply_fused(&a[i], &v[i], false) } else { st(rot(&a[i]).rotate(wd(v[i]))) };
                    assert_eq!(w[i], want, "apply, n = {n}, i = {i}");
                }
                batch::so3::apply(&a, &v, true, &mut w).unwrap();
                for i in 0..n {
                    let want = if fused() { apply_fused(&a[i], &v[i], true) } else { st(rot(&a[i]).inverse_rotate(wd(v[i]))) };
                    assert_eq!(w[i], want, "apply inverse, n = {n}, i = {i}");
                }
                batch::so3::apply(&a[..1], &v, false, &mut w).unwrap();
                assert!((0..n).all(|i| w[i] == if n == 1 { if fused() { apply_fused(&a[0], &v[0], false) } else { st(rot(&a[0]).rotate(wd(v[i]))) } } else { st(mat_vec(&rot(&a[0]).to_matrix(), wd(v[i]))) }), "apply broadcast, n = {n}");
            }
        }

        #[test]
        fn conversion_kernels_are_the_element_formulas() {
            for n in SIZES {
                let a = rotations(n, 6);
                let mut m = vec![[T::zero(); 9]; n];
                batch::so3::to_matrix(&a, &mut m);
                for i in 0..n {
                    let e = rot(&a[i]).to_matrix();
                    assert_eq!(m[i], st([e[0][0], e[0][1], e[0][2], e[1][0], e[1][1], e[1][2], e[2][0], e[2][1], e[2][2]]));
                }
                let mut back = vec![[T::zero(); 4]; n];
                batch::so3::from_matrix(&m, &mut back).unwrap();
                for i in 0..n {
                    let w = wd(m[i]);
                    let e = UnitQuaternion::try_from_matrix_of(&[[w[0], w[1], w[2]], [w[3], w[4], w[5]], [w[6], w[7], w[8]]], T::eps().widen()).unwrap();
                    assert_eq!(back[i], sq(e));
                    assert!(rot_dist(rot(&back[i]), rot(&a[i])) <= 8.0 * eps::<T>());
                }
                let mut v = vec![[T::zero(); 3]; n];
                batch::so3::to_rotvec(&a, &mut v);
                assert!((0..n).all(|i| v[i] == st(rot(&a[i]).to_rotvec())));
                batch::so3::from_rotvec(&v, &mut back).unwrap();
                // Angles ≤ π take the kernel's own series (`vmath::rotvec_quat`), not the
                // core's sin/cos: within an ulp or two of the core, not bit for bit.
                for i in 0..n {
                    let want = sq(UnitQuaternion::from_rotvec(wd(v[i])));
                    let d = (0..4).map(|k| (back[i][k].widen() - want[k].widen()).abs()).fold(0.0, f64::max);
                    assert!(d <= 2.0 * eps::<T>(), "from_rotvec, n = {n}, i = {i}: {:?} against {want:?}", back[i]);
                }
                let raw = quats(n, 7);
                batch::so3::from_quat(&raw, false, &mut back).unwrap();
                assert!((0..n).all(|i| back[i] == sq(UnitQuaternion::try_new(Quaternion::from_xyzw(wd(raw[i]))).unwrap())));
            }
        }

        #[test]
        fn from_quat_keeps_a_float32_quaternion_that_is_already_unit() {
            // Unit to the float's rounding: float32 keeps it bit for bit (re-rounding its
            // normalized value would move the rotation); f64 stores the normalized value.
            // Unit in f64, then rounded to the float.
            let unit: Vec<[T; 4]> = quats(1000, 11).iter().map(|a| sq(UnitQuaternion::try_new(Quaternion::from_xyzw(wd(*a))).unwrap())).collect();
            let band = T::eps().widen() * (1.0 + 1.0 / 256.0);
            let mut out = vec![[T::zero(); 4]; unit.len()];
            batch::so3::from_quat(&unit, false, &mut out).unwrap();
            for (i, (q, o)) in unit.iter().zip(&out).enumerate() {
                let n2 = Quaternion::from_xyzw(wd(*q)).norm2();
                let normalized = sq(UnitQuaternion::try_new(Quaternion::from_xyzw(wd(*q))).unwrap());
                let keep = T::eps().widen() > W::eps() && (n2 - 1.0).abs() <= band;
                assert_eq!(*o, if keep { *q } else { normalized }, "i = {i}, |q|² − 1 = {:e}", n2 - 1.0);
            }
            if T::eps().widen() > W::eps() {
                // Every unit quaternion rounded to the float (these were normalized in f64).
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
            assert_eq!(one[0], sq(UnitQuaternion::try_new(Quaternion::from_xyzw(wd(off))).unwrap()));
        }

        #[test]
        fn euler_kernels_are_the_element_formulas_for_every_convention() {
            // An Euler conversion costs enough that just past PAR_MIN already splits.
            let n = PAR_MIN + 4099;
            let a = rotations(n, 8);
            for seq in SEQUENCES {
                let s = EulerSeq::parse(seq).unwrap();
                let mut ang = vec![[T::zero(); 3]; n];
                batch::so3::to_euler(&s, &a, &mut ang).unwrap();
                // The kernel's formula is the core's with its own `atan2` (about 0.5 ulp,
                // as libm's) and the middle angle by the double angle: the same angles
                // to a few roundings of π.
                let tol = 4.0 * T::eps().widen() * std::f64::consts::PI;
                for i in 0..n {
                    let want = s.from_rotation_of(rot(&a[i]), T::eps().widen()).unwrap().0;
                    for k in 0..3 {
                        let d = (ang[i][k].widen() - want[k]).abs();
                        let d = d.min((d - std::f64::consts::TAU).abs());
                        assert!(d <= tol, "{seq} row {i}: {:?} against {want:?}", ang[i]);
                    }
                }
                let flat: Vec<T> = ang.iter().flatten().copied().collect();
                let mut q = vec![[T::zero(); 4]; n];
                batch::so3::from_euler(&s, &flat, &mut q).unwrap();
                assert!((0..n).all(|i| q[i] == sq(s.to_rotation(&wd(ang[i])))), "{seq}");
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
            a[last] = s.to_rotation(&[T::c(0.2), T::c(std::f64::consts::FRAC_PI_2), T::c(0.1)]).quaternion().to_xyzw();
            assert!(batch::so3::to_euler(&s, &a, &mut ang).unwrap());
            assert_eq!(ang[last][2], T::zero());
        }

        #[test]
        fn slerp_kernel_is_the_cores_slerp_to_rounding_and_broadcasts_bit_for_bit() {
            // The kernel's power is a series (no libm) where the core calls sin, cos and
            // atan2: the same rotation to a few roundings, and a length-1 operand gives
            // the bits of its copies.
            let tol = 8.0 * T::eps().widen();
            for n in SIZES {
                let (a, b) = (rotations(n, 10), rotations(n, 11));
                let t: Vec<T> = (0..n).map(|i| T::c(i as f64 / n as f64)).collect();
                let mut out = vec![[T::zero(); 4]; n];
                batch::so3::slerp(&a, &b, &t, &mut out);
                for i in 0..n {
                    let d = rot_dist(rot(&out[i]), rot(&a[i]).slerp(rot(&b[i]), t[i].widen()));
                    assert!(d <= tol, "n = {n}, row {i}: {d:e}");
                }
                let mut full = vec![[T::zero(); 4]; n];
                let (a0, b0, t0) = (vec![a[0]; n], vec![b[0]; n], vec![t[0]; n]);
                batch::so3::slerp(&a[..1], &b, &t[..1], &mut out);
                batch::so3::slerp(&a0, &b, &t0, &mut full);
                assert_eq!(out, full, "n = {n}");
                batch::so3::slerp(&a[..1], &b[..1], &t, &mut out);
                batch::so3::slerp(&a0, &b0, &t, &mut full);
                assert_eq!(out, full, "n = {n}");
                batch::so3::slerp(&a, &b[..1], &t[..1], &mut out);
                batch::so3::slerp(&a, &b0, &t0, &mut full);
                assert_eq!(out, full, "n = {n}");
            }
        }

        #[test]
        fn nlerp_kernel_is_the_element_formula_with_broadcasting() {
            for n in SIZES {
                let (a, b) = (rotations(n, 14), rotations(n, 15));
                let t: Vec<T> = (0..n).map(|i| T::c(i as f64 / n as f64)).collect();
                let mut out = vec![[T::zero(); 4]; n];
                batch::so3::nlerp(&a, &b, &t, &mut out);
                assert!((0..n).all(|i| out[i] == sq(rot(&a[i]).nlerp(rot(&b[i]), t[i].widen()))), "n = {n}");
                batch::so3::nlerp(&a[..1], &b, &t, &mut out);
                assert!((0..n).all(|i| out[i] == sq(rot(&a[0]).nlerp(rot(&b[i]), t[i].widen()))), "n = {n}");
                batch::so3::nlerp(&a, &b[..1], &t[..1], &mut out);
                assert!((0..n).all(|i| out[i] == sq(rot(&a[i]).nlerp(rot(&b[0]), t[0].widen()))), "n = {n}");
            }
        }

        #[test]
        fn slerp_beyond_the_series_is_the_cores_bit_for_bit() {
            // |t| times the angle beyond π (t outside [0, 1]) leaves the series' domain:
            // those rows are the core's, mixed in one batch with rows the series takes.
            let n = PAR_MIN + 4099;
            let (a, b) = (rotations(n, 12), rotations(n, 13));
            let t: Vec<T> = (0..n).map(|i| T::c(if i % 5 == 0 { 6.0 } else if i % 7 == 0 { -4.0 } else { 0.5 })).collect();
            let mut out = vec![[T::zero(); 4]; n];
            batch::so3::slerp(&a, &b, &t, &mut out);
            let mut far = 0;
            for i in 0..n {
                let want = rot(&a[i]).slerp(rot(&b[i]), t[i].widen());
                let half = rot(&a[i]).angle_to(rot(&b[i])) / 2.0;
                if (t[i].widen() * half).abs() > 0.5 * std::f64::consts::PI * (1.0 + 1e-12) {
                    assert_eq!(out[i], sq(want), "row {i}");
                    far += 1;
                } else {
                    assert!(rot_dist(rot(&out[i]), want) <= 8.0 * T::eps().widen(), "row {i}");
                }
            }
            assert!(far > n / 10, "{far} rows beyond the series");
        }

        /// Rotation vectors of angle beyond π go to the core's `from_rotvec` (bit for bit),
        /// mixed in one batch with those the series takes, on both sides of the threads'
        /// threshold; a non-finite one anywhere is reported by its first index.
        #[test]
        fn from_rotvec_kernel_takes_long_vectors_to_the_core_and_reports_the_first_bad_one() {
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
                for i in 0..n {
                    let w = wd(v[i]);
                    let want = sq(UnitQuaternion::from_rotvec(w));
                    if (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt() > pi * (1.0 + 1e-12) {
                        assert_eq!(out[i], want, "n = {n}, i = {i}");
                    } else {
                        let d = (0..4).map(|k| (out[i][k].widen() - want[k].widen()).abs()).fold(0.0, f64::max);
                        assert!(d <= 2.0 * eps::<T>(), "n = {n}, i = {i}");
                    }
                }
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
        fn failing_kernels_report_the_first_bad_index() {
            for n in SIZES {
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
                assert!(matches!(err, rotkit::Error::NotProperRotation { .. }));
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
    assert!(matches!(e, rotkit::Error::Invalid(_)), "{e}");
}
