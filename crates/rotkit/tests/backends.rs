//! Every batch operation gives the same bits on the portable backend and on the CPU's
//! SIMD one (`rotkit::batch::dispatch`), float32 and float64, with the tails of the
//! four-lane blocks, broadcasting, and both sides of the thread split. (On a CPU with no
//! SIMD backend the two runs are the same backend, and the test checks nothing more
//! than `tests/batch_kernels.rs`.)
//!
//! One test function per float type, each holding a lock while it switches the global
//! backend, so that the two never interleave.

use rotkit::batch::dispatch::{backend, set_backend, Backend};
use rotkit::batch::{self, PAR_MIN};
use rotkit::{EulerSeq, Quaternion, Real, UnitComplex, UnitQuaternion};
use std::sync::Mutex;

static SWITCH: Mutex<()> = Mutex::new(());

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

/// The results of every batch operation on inputs of `n` rows, as bit patterns.
fn all_ops<T: Real>(n: usize) -> Vec<(String, Vec<u64>)> {
    let mut r = Rng(n as u64 + 7);
    let mut next = || r.next();
    let mut quats: Vec<[T; 4]> = (0..n).map(|_| [next(), next(), next(), next()].map(T::c)).collect();
    let rot: Vec<[T; 4]> = quats.iter().map(|a| UnitQuaternion::try_new(Quaternion::from_xyzw(*a)).unwrap().to_xyzw()).collect();
    // from_quat's other paths: unit rows (kept as given in float32), and in float64
    // rows whose |q|² is subnormal or overflows (normalized after an exact rescale).
    for (i, a) in quats.iter_mut().enumerate() {
        match i % 7 {
            3 => *a = rot[i],
            5 if !T::NARROW => *a = a.map(|x| x * T::c(1e-160)),
            6 if !T::NARROW => *a = a.map(|x| x * T::c(1e160)),
            _ => {}
        }
    }
    let rot_b: Vec<[T; 4]> = rot.iter().rev().copied().collect();
    let vec3: Vec<[T; 3]> = (0..n).map(|_| [next(), next(), next()].map(|x| T::c(2.0 * x))).collect();
    let t: Vec<T> = (0..n).map(|i| T::c(if i % 9 == 4 { 3.5 } else { (i % 11) as f64 / 10.0 })).collect();
    let z: Vec<[T; 2]> =
        (0..n).map(|i| UnitComplex::from_angle(T::c(i as f64 * 0.37))).map(|u: UnitComplex<T>| [u.complex().re, u.complex().im]).collect();
    let bits = |v: &[T]| -> Vec<u64> { v.iter().map(|x| x.widen().to_bits()).collect() };
    let mut got = Vec::new();
    let mut push = |name: &str, v: &[T]| got.push((name.to_string(), bits(v)));

    let mut o4 = vec![[T::zero(); 4]; n];
    let mut o3 = vec![[T::zero(); 3]; n];
    let mut o9 = vec![[T::zero(); 9]; n];
    let mut o1 = vec![T::zero(); n];
    let mut o2 = vec![[T::zero(); 2]; n];
    batch::so3::from_quat(&quats, false, &mut o4).unwrap();
    push("from_quat", o4.as_flattened());
    let mut normalized = vec![[T::zero(); 4]; n];
    batch::so3::from_quat_and_normalized(&quats, true, &mut o4, &mut normalized).unwrap();
    push("from_quat normalized", normalized.as_flattened());
    for (name, a, b) in [("compose", &rot[..], &rot_b[..]), ("compose 1×n", &rot[..1], &rot_b[..]), ("compose n×1", &rot[..], &rot_b[..1])]
    {
        batch::so3::compose(a, b, &mut o4);
        push(name, o4.as_flattened());
    }
    for inverse in [false, true] {
        batch::so3::apply(&rot, &vec3, inverse, &mut o3).unwrap();
        push("apply", o3.as_flattened());
        batch::so3::apply(&rot[..1], &vec3, inverse, &mut o3).unwrap();
        push("apply 1×n", o3.as_flattened());
    }
    batch::so3::to_matrix(&rot, &mut o9);
    push("to_matrix", o9.as_flattened());
    batch::so3::from_matrix(&o9, &mut o4).unwrap();
    push("from_matrix", o4.as_flattened());
    batch::so3::from_rotvec(&vec3, &mut o4).unwrap();
    push("from_rotvec", o4.as_flattened());
    batch::so3::to_rotvec(&rot, &mut o3);
    push("to_rotvec", o3.as_flattened());
    batch::so3::from_mrp(&vec3, &mut o4).unwrap();
    push("from_mrp", o4.as_flattened());
    batch::so3::to_mrp(&rot, &mut o3);
    push("to_mrp", o3.as_flattened());
    for seq in ["ZYX", "xyz", "ZXZ", "yxy"] {
        let s: EulerSeq = seq.parse().unwrap();
        batch::so3::to_euler(&s, &rot, &mut o3).unwrap();
        push(seq, o3.as_flattened());
        batch::so3::from_euler(&s, o3.as_flattened(), &mut o4).unwrap();
        push(seq, o4.as_flattened());
    }
    batch::so3::magnitude(&rot, &mut o1);
    push("magnitude", &o1);
    batch::so3::angle_to(&rot, &rot_b, &mut o1);
    push("angle_to", &o1);
    batch::so3::powf(&rot, &t, &mut o4);
    push("powf", o4.as_flattened());
    batch::so3::slerp(&rot, &rot_b, &t, &mut o4);
    push("slerp", o4.as_flattened());
    batch::so3::slerp(&rot[..1], &rot_b, &t[..1], &mut o4);
    push("slerp broadcast", o4.as_flattened());
    batch::so3::nlerp(&rot, &rot_b, &t, &mut o4);
    push("nlerp", o4.as_flattened());
    batch::quat::mul_wxyz(&quats, &rot, &mut o4);
    push("quat mul", o4.as_flattened());
    batch::quat::inverse_wxyz(&quats, &mut o4).unwrap();
    push("quat inverse", o4.as_flattened());
    batch::quat::exp_wxyz(&quats, &mut o4);
    push("quat exp", o4.as_flattened());
    batch::quat::log_wxyz(&quats, &mut o4);
    push("quat log", o4.as_flattened());
    batch::quat::norm_wxyz(&quats, &mut o1);
    push("quat norm", &o1);
    batch::so2::slerp(&z, &z[..1], &t, &mut o2);
    push("so2 slerp", o2.as_flattened());
    // Rigid motions: rows of 7 (the translation, then the rotation).
    let pose: Vec<[T; 7]> = rot.iter().zip(&vec3).map(|(q, v)| [v[0], v[1], v[2], q[0], q[1], q[2], q[3]]).collect();
    let pose_b: Vec<[T; 7]> = pose.iter().rev().copied().collect();
    let mut o7 = vec![[T::zero(); 7]; n];
    batch::se3::compose(&pose, &pose_b, &mut o7);
    push("se3 compose", o7.as_flattened());
    batch::se3::compose(&pose[..1], &pose_b, &mut o7);
    push("se3 compose 1×n", o7.as_flattened());
    batch::se3::inverse(&pose, &mut o7);
    push("se3 inverse", o7.as_flattened());
    for inverse in [false, true] {
        batch::se3::apply(&pose, &vec3, inverse, &mut o3).unwrap();
        push("se3 apply", o3.as_flattened());
    }
    // Rigid motions of the plane: rows of 4 (the translation, then the unit complex number).
    let pose2: Vec<[T; 4]> = z.iter().zip(&vec3).map(|(z, v)| [v[0], v[1], z[0], z[1]]).collect();
    let pose2_b: Vec<[T; 4]> = pose2.iter().rev().copied().collect();
    let vec2: Vec<[T; 2]> = vec3.iter().map(|v| [v[2], v[0]]).collect();
    batch::se2::compose(&pose2, &pose2_b, &mut o4);
    push("se2 compose", o4.as_flattened());
    batch::se2::compose(&pose2[..1], &pose2_b, &mut o4);
    push("se2 compose 1×n", o4.as_flattened());
    batch::se2::inverse(&pose2, &mut o4);
    push("se2 inverse", o4.as_flattened());
    for inverse in [false, true] {
        batch::se2::apply(&pose2, &vec2, inverse, &mut o2).unwrap();
        push("se2 apply", o2.as_flattened());
        batch::se2::apply(&pose2[..1], &vec2, inverse, &mut o2).unwrap();
        push("se2 apply 1×n", o2.as_flattened());
    }
    got
}

fn compare<T: Real>() {
    let _guard = SWITCH.lock().unwrap_or_else(|e| e.into_inner());
    let best = Backend::best();
    let before = backend();
    let big = PAR_MIN + 4099;
    for n in [1, 2, 3, 4, 5, 6, 7, 9, 63, 257, big] {
        set_backend(Backend::Portable).unwrap();
        let portable = all_ops::<T>(n);
        set_backend(best).unwrap();
        let simd = all_ops::<T>(n);
        for ((name, p), (_, s)) in portable.iter().zip(&simd) {
            let row = p.iter().zip(s).position(|(a, b)| a != b);
            assert!(row.is_none(), "{name}, n = {n}: the portable and the {best} backend differ at value {row:?}");
        }
    }
    set_backend(before).unwrap();
}

#[test]
fn every_float32_batch_operation_has_the_same_bits_on_every_backend() {
    compare::<f32>();
}

#[test]
fn every_float64_batch_operation_has_the_same_bits_on_every_backend() {
    compare::<f64>();
}

#[test]
fn the_backend_is_named_and_can_be_set() {
    let _guard = SWITCH.lock().unwrap_or_else(|e| e.into_inner());
    assert!(Backend::Portable.is_available());
    assert_eq!(Backend::Portable.name(), "portable");
    let best = Backend::best();
    assert!(best.is_available());
    #[cfg(target_arch = "x86_64")]
    assert_eq!(best == Backend::Avx2Fma, std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma"));
    // A backend this CPU lacks is refused.
    for b in [Backend::Avx2Fma, Backend::Neon] {
        assert_eq!(set_backend(b).is_ok(), b.is_available(), "{b}");
    }
    set_backend(best).unwrap();
}
