//! Criterion benches of the core batch kernels at N = 1 (per-call overhead) and
//! N = 10⁶ (throughput, threads included), f64.
//!
//! Inputs are generated once from a fixed seed (splitmix64) before any timing, and
//! outputs are preallocated, so a sample times the kernel alone. Run one group with
//! `cargo bench -p rotkit --bench kernels -- compose`. The ratios against scipy and the
//! other Python libraries are `benchmarks/`'s job; these are for regressions in Rust.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use rotkit::batch;
use rotkit::{EulerSeq, Quaternion, UnitQuaternion};
use std::hint::black_box;
use std::time::Duration;

const SIZES: [usize; 2] = [1, 1_000_000];

/// splitmix64: a fixed, dependency-free stream of uniforms in [-1, 1).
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

/// Every input a kernel needs, for the largest N; smaller N use a prefix.
struct Inputs {
    quats_wxyz: Vec<[f64; 4]>,
    quats_wxyz_b: Vec<[f64; 4]>,
    raw_xyzw: Vec<[f64; 4]>,
    rot: Vec<[f64; 4]>,
    rot_b: Vec<[f64; 4]>,
    vectors: Vec<[f64; 3]>,
    rotvecs: Vec<[f64; 3]>,
    matrices: Vec<[f64; 9]>,
    euler_flat: Vec<f64>,
    t: Vec<f64>,
}

impl Inputs {
    fn new(n: usize) -> Self {
        let mut r = Rng(0x5EED_2026);
        let q4 = |r: &mut Rng| [r.next(), r.next(), r.next(), r.next()];
        let quats_wxyz: Vec<_> = (0..n).map(|_| q4(&mut r)).collect();
        let quats_wxyz_b: Vec<_> = (0..n).map(|_| q4(&mut r)).collect();
        let raw_xyzw: Vec<_> = (0..n).map(|_| q4(&mut r)).collect();
        let unit = |a: [f64; 4]| UnitQuaternion::try_new(Quaternion::from_xyzw(a)).unwrap().quaternion().to_xyzw();
        let rot: Vec<_> = raw_xyzw.iter().map(|a| unit(*a)).collect();
        let rot_b: Vec<_> = (0..n).map(|_| unit(q4(&mut r))).collect();
        let vectors: Vec<_> = (0..n).map(|_| [r.next(), r.next(), r.next()].map(|x| 10.0 * x)).collect();
        let rotvecs: Vec<_> = (0..n).map(|_| [r.next(), r.next(), r.next()].map(|x| 1.8 * x)).collect();
        let mut matrices = vec![[0.0; 9]; n];
        batch::so3::to_matrix(&rot, &mut matrices);
        let euler_flat: Vec<f64> = (0..3 * n).map(|_| std::f64::consts::PI * r.next()).collect();
        let t: Vec<f64> = (0..n).map(|_| 0.5 * (r.next() + 1.0)).collect();
        Self { quats_wxyz, quats_wxyz_b, raw_xyzw, rot, rot_b, vectors, rotvecs, matrices, euler_flat, t }
    }
}

/// Runs `f(n)` for each N in its own benchmark id, with element throughput.
fn group<'a>(c: &mut Criterion, name: &str, mut f: impl FnMut(usize) -> Box<dyn FnMut() + 'a>) {
    let mut g = c.benchmark_group(name);
    for n in SIZES {
        g.throughput(Throughput::Elements(n as u64));
        if n > 1000 {
            // 10⁶ elements take milliseconds: fewer, longer samples keep the run short.
            g.sample_size(10).warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(3));
        } else {
            g.sample_size(100).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
        }
        let mut run = f(n);
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| b.iter(&mut run));
    }
    g.finish();
}

fn kernels(c: &mut Criterion) {
    let inp = Inputs::new(*SIZES.iter().max().unwrap());
    let inp = &inp;
    let zyx = EulerSeq::parse("ZYX").unwrap();

    group(c, "quat_mul", |n| {
        let mut out = vec![[0.0; 4]; n];
        Box::new(move || {
            batch::quat::mul_wxyz(black_box(&inp.quats_wxyz[..n]), black_box(&inp.quats_wxyz_b[..n]), &mut out);
            black_box(&out);
        })
    });
    group(c, "compose", |n| {
        let mut out = vec![[0.0; 4]; n];
        Box::new(move || {
            batch::so3::compose(black_box(&inp.rot[..n]), black_box(&inp.rot_b[..n]), &mut out);
            black_box(&out);
        })
    });
    group(c, "apply", |n| {
        let mut out = vec![[0.0; 3]; n];
        Box::new(move || {
            batch::so3::apply(black_box(&inp.rot[..n]), black_box(&inp.vectors[..n]), false, &mut out).unwrap();
            black_box(&out);
        })
    });
    group(c, "from_quat", |n| {
        let mut out = vec![[0.0; 4]; n];
        Box::new(move || {
            batch::so3::from_quat(black_box(&inp.raw_xyzw[..n]), false, &mut out).unwrap();
            black_box(&out);
        })
    });
    group(c, "to_matrix", |n| {
        let mut out = vec![[0.0; 9]; n];
        Box::new(move || {
            batch::so3::to_matrix(black_box(&inp.rot[..n]), &mut out);
            black_box(&out);
        })
    });
    group(c, "from_matrix", |n| {
        let mut out = vec![[0.0; 4]; n];
        Box::new(move || {
            batch::so3::from_matrix(black_box(&inp.matrices[..n]), &mut out).unwrap();
            black_box(&out);
        })
    });
    group(c, "from_euler_ZYX", |n| {
        let mut out = vec![[0.0; 4]; n];
        Box::new(move || {
            batch::so3::from_euler(&zyx, black_box(&inp.euler_flat[..3 * n]), &mut out).unwrap();
            black_box(&out);
        })
    });
    group(c, "to_euler_ZYX", |n| {
        let mut out = vec![[0.0; 3]; n];
        Box::new(move || {
            black_box(batch::so3::to_euler(&zyx, black_box(&inp.rot[..n]), &mut out).unwrap());
            black_box(&out);
        })
    });
    group(c, "from_rotvec", |n| {
        let mut out = vec![[0.0; 4]; n];
        Box::new(move || {
            batch::so3::from_rotvec(black_box(&inp.rotvecs[..n]), &mut out).unwrap();
            black_box(&out);
        })
    });
    group(c, "to_rotvec", |n| {
        let mut out = vec![[0.0; 3]; n];
        Box::new(move || {
            batch::so3::to_rotvec(black_box(&inp.rot[..n]), &mut out);
            black_box(&out);
        })
    });
    group(c, "slerp", |n| {
        let mut out = vec![[0.0; 4]; n];
        Box::new(move || {
            batch::so3::slerp(black_box(&inp.rot[..n]), black_box(&inp.rot_b[..n]), black_box(&inp.t[..n]), &mut out);
            black_box(&out);
        })
    });
}

criterion_group!(benches, kernels);
criterion_main!(benches);
