//! A deterministic, libFuzzer-free run of the fuzz properties in `fuzz/src/checks.rs`
//! (the same file the cargo-fuzz targets use), so that CI exercises them in a few
//! seconds on stable Rust.
//!
//! Inputs mix special values (±0, ±inf, NaN, subnormals, the extremes, values near
//! π and the gimbal lock), random moderate floats and raw random bit patterns,
//! from a fixed-seed splitmix64 generator. `ROTKIT_FUZZ_ITERS` scales the count.

#[path = "../../../fuzz/src/checks.rs"]
mod checks;

use checks::*;

struct SplitMix(u64);
impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

const SPECIAL: [f64; 22] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
    f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    f64::MAX,
    f64::MIN,
    1e-150,
    1e150,
    1e-300,
    1e300,
    std::f64::consts::PI,
    std::f64::consts::FRAC_PI_2,
    1e-8,
    3.0,
];

/// One float, as f64: special, moderate, log-uniform from 1e-300 to 1e300, or raw bits.
fn value(g: &mut SplitMix) -> f64 {
    let s = if g.next() & 1 == 0 { 1.0 } else { -1.0 };
    match g.next() % 8 {
        0 | 1 => SPECIAL[(g.next() % SPECIAL.len() as u64) as usize],
        2..=4 => s * g.unit() * 4.0,
        5 => s * 10f64.powf(g.unit() * 600.0 - 300.0),
        6 => std::f64::consts::PI * (1.0 - 10f64.powf(-g.unit() * 15.0)) * s,
        _ => f64::from_bits(g.next()),
    }
}

fn bytes_f64(g: &mut SplitMix, n: usize) -> Vec<u8> {
    let mut b = Vec::new();
    for _ in 0..n {
        b.extend_from_slice(&value(g).to_le_bytes());
    }
    b
}

fn bytes_f32(g: &mut SplitMix, n: usize) -> Vec<u8> {
    let mut b = Vec::new();
    for _ in 0..n {
        let v = if g.next() % 8 == 7 { f32::from_bits(g.next() as u32) } else { value(g) as f32 };
        b.extend_from_slice(&v.to_le_bytes());
    }
    b
}

fn iters() -> usize {
    std::env::var("ROTKIT_FUZZ_ITERS").ok().and_then(|s| s.parse().ok()).unwrap_or(20_000)
}

/// Runs `check` on f64- and f32-shaped inputs. `lead` prefixes one byte (the Euler target).
fn run(seed: u64, n_floats: usize, lead: bool, check64: fn(&[u8]), check32: fn(&[u8])) {
    let mut g = SplitMix(seed);
    for _ in 0..iters() {
        let mut b = if lead { vec![(g.next() % 256) as u8] } else { Vec::new() };
        b.extend(bytes_f64(&mut g, n_floats));
        check64(&b);
        let mut b = if lead { vec![(g.next() % 256) as u8] } else { Vec::new() };
        b.extend(bytes_f32(&mut g, n_floats));
        check32(&b);
    }
}

#[test]
fn fuzz_like_from_quat() {
    run(1, 4, false, check_from_quat::<f64>, check_from_quat::<f32>);
}

#[test]
fn fuzz_like_matrix() {
    run(2, 13, false, check_matrix::<f64>, check_matrix::<f32>);
}

#[test]
fn fuzz_like_rotvec() {
    run(3, 7, false, check_rotvec::<f64>, check_rotvec::<f32>);
}

#[test]
fn fuzz_like_mrp() {
    run(4, 7, false, check_mrp::<f64>, check_mrp::<f32>);
}

#[test]
fn fuzz_like_euler() {
    run(5, 7, true, check_euler::<f64>, check_euler::<f32>);
}

#[test]
fn fuzz_like_interp() {
    run(6, 12, false, check_interp::<f64>, check_interp::<f32>);
}

#[test]
fn fuzz_like_quat_algebra() {
    run(7, 4, false, check_quat_algebra::<f64>, check_quat_algebra::<f32>);
}

#[test]
fn fuzz_like_so2() {
    run(8, 7, false, check_so2::<f64>, check_so2::<f32>);
}

#[test]
fn fuzz_like_euler_parse() {
    let mut g = SplitMix(9);
    let alphabet: Vec<char> = "xyzXYZ xyzXYZé\u{0}aZ".chars().collect();
    for _ in 0..iters() {
        let n = (g.next() % 6) as usize;
        let s: String = (0..n).map(|_| alphabet[(g.next() % alphabet.len() as u64) as usize]).collect();
        check_euler_parse(s.as_bytes());
        let raw: Vec<u8> = (0..(g.next() % 8)).map(|_| g.next() as u8).collect();
        check_euler_parse(&raw);
    }
}

/// Found by `fuzz_like_euler` (ROTKIT_FUZZ_ITERS=500000): a rotation by ~π about y,
/// 1e-15 from the proper-Euler lock of `zxz`, whose angles did not reproduce it.
#[test]
fn euler_round_trip_near_proper_lock_at_pi() {
    let q = rotkit::Quaternion::<f64>::new(-7.126833925121064e-191, 1.0444304263978824e-190, -1.0, -1.0380099425169712e-15);
    let u = rotkit::UnitQuaternion::new_unchecked(q);
    let seq = rotkit::EulerSeq::parse("zxz").unwrap();
    let (ang, _) = seq.from_rotation(u).unwrap();
    let back = seq.to_rotation(&ang).unwrap().quaternion();
    let d = (back - q).norm().min((back + q).norm());
    assert!(d <= 4.0 * f64::EPSILON, "zxz angles {ang:?} give {back:?}, {} eps from {q:?}", d / f64::EPSILON);
}

#[test]
fn fuzz_like_davenport() {
    run(10, 20, false, check_davenport::<f64>, check_davenport::<f32>);
}

#[test]
fn fuzz_like_batch_f32() {
    // The first byte sets the row count; the rest are f32 bit patterns (both shapes of
    // input decode as f32 here).
    run(11, 80, true, check_batch::<f32>, check_batch::<f32>);
}

#[test]
fn fuzz_like_batch_f64() {
    // The first byte sets the row count; f32-shaped inputs decode as f64 bit patterns too.
    run(12, 80, true, check_batch::<f64>, check_batch::<f64>);
}

/// Inputs cargo fuzz found, kept as regressions.
#[test]
fn fuzz_found() {
    // float32 vectors near f32::MAX: a rotated component rounds past it (batch `apply`
    // against the scalar `rotate`).
    check_batch::<f32>(&[255, 0, 126]);
    // The bound the kernels test against: the first f64 that rounds to an infinite f32.
    use rotkit::Real;
    let b = <f32 as Real>::INF_FROM;
    assert_eq!(b, 2f64.powi(128) - 2f64.powi(103));
    assert!((b as f32).is_infinite() && f64::from_bits(b.to_bits() - 1) as f32 == f32::MAX);
}
