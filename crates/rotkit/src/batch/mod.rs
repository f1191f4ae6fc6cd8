//! Slice kernels: the per-element formulas of the core, looped over contiguous
//! arrays, in parallel (rayon) above a size threshold.
//!
//! Every kernel takes the input as slices of fixed-size arrays and writes into a
//! caller-provided output, so the Python bindings hand over NumPy buffers without
//! copying. Each kernel names its component order: `_wxyz` for [`Quaternion`](crate::Quaternion)
//! data, `_xyzw` for rotations (scipy's storage order).
//!
//! Broadcasting: binary kernels accept an operand of length 1 against one of length `n`.

pub mod quat;
pub mod so2;
pub mod so3;
pub mod interp;
mod simd;
pub mod vmath;

use crate::{Error, Result};
use rayon::prelude::*;
use std::sync::{Arc, Mutex, OnceLock};

/// Below this many elements a kernel always runs on the calling thread.
///
/// Above it, the kernel runs its first [`PROBE`] elements on the calling thread,
/// times them, and splits the rest over the pool only if the rest is estimated to
/// take at least [`PAR_WORK_NS`]: waking the pool and joining costs a fixed time,
/// so the right element count differs a hundredfold between a 1 ns conjugate and a
/// 100 ns Euler conversion. Both constants come from `benchmarks/threads.py`.
pub const PAR_MIN: usize = 1 << 12;
/// Elements timed before deciding whether to split (a fraction of [`PAR_MIN`]).
pub const PROBE: usize = 256;
/// Estimated remaining work, in nanoseconds, above which splitting pays on this
/// machine (measured: the 1- and 2-thread curves of `benchmarks/threads.py` cross
/// at a few tens of microseconds of work).
pub const PAR_WORK_NS: u128 = 40_000;
const CHUNK: usize = 1 << 12;

static POOL: OnceLock<Mutex<Option<(usize, Arc<rayon::ThreadPool>)>>> = OnceLock::new();
static THREADS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// The number of threads kernels use: `set_num_threads`, else `ROTKIT_NUM_THREADS`,
/// else the number of cores.
pub fn num_threads() -> usize {
    let n = THREADS.load(std::sync::atomic::Ordering::Relaxed);
    if n > 0 {
        return n;
    }
    let n = std::env::var("ROTKIT_NUM_THREADS")
        .ok()
        .and_then(|s| s.trim().parse::<usize>().ok())
        .filter(|&n| n > 0)
        .unwrap_or_else(|| std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1));
    THREADS.store(n, std::sync::atomic::Ordering::Relaxed);
    n
}

/// Sets the thread count for all later kernels. The only global state in rotkit.
pub fn set_num_threads(n: usize) -> Result<()> {
    if n == 0 {
        return Err(Error::Invalid("n must be a positive number of threads; got 0".into()));
    }
    THREADS.store(n, std::sync::atomic::Ordering::Relaxed);
    Ok(())
}

fn pool() -> Arc<rayon::ThreadPool> {
    let n = num_threads();
    let mut guard = POOL.get_or_init(|| Mutex::new(None)).lock().unwrap_or_else(|e| e.into_inner());
    if let Some((m, p)) = guard.as_ref() {
        if *m == n {
            return p.clone();
        }
    }
    let p = Arc::new(
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .thread_name(|i| format!("rotkit-{i}"))
            .build()
            .expect("rayon thread pool"),
    );
    *guard = Some((n, p.clone()));
    p
}

/// Runs the head of a batch on the calling thread and decides about the rest.
///
/// `head(p)` must process elements `..p`. Returns `(p, split)`: how many elements
/// were done, and whether the remaining `n - p` are worth splitting over the pool.
fn probe(n: usize, head: impl FnOnce(usize)) -> (usize, bool) {
    if n < PAR_MIN || num_threads() < 2 {
        return (0, false);
    }
    let t = std::time::Instant::now();
    head(PROBE);
    let ns = t.elapsed().as_nanos();
    (PROBE, ns * ((n - PROBE) as u128) >= PAR_WORK_NS * PROBE as u128)
}

/// Whether the float32 compose and apply kernels run their AVX2 + FMA build on this
/// CPU (x86-64 with both features); otherwise the portable loops run. The two differ
/// in float64 rounding of the intermediate values only (see `batch::simd`).
pub fn simd_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    return simd::available();
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// `out[i] = f(inp[i])`.
pub fn map<I: Sync, O: Send>(inp: &[I], out: &mut [O], f: impl Fn(&I) -> O + Sync) {
    assert_eq!(inp.len(), out.len(), "map: input and output lengths differ");
    map_chunks(inp, out, |o, i| {
        for (o, i) in o.iter_mut().zip(i) {
            *o = f(i);
        }
    });
}

/// `g(out, inp)` over chunks: the driver of [`map`], for kernels that take a whole
/// chunk at a time (the AVX2 ones).
pub fn map_chunks<I: Sync, O: Send>(inp: &[I], out: &mut [O], g: impl Fn(&mut [O], &[I]) + Sync) {
    assert_eq!(inp.len(), out.len(), "map_chunks: input and output lengths differ");
    chunks_at(out, |o, i| g(o, &inp[i..i + o.len()]));
}

/// `g(chunk, start)` over chunks of `out`, `start` being the index of the chunk's first
/// element: the head on the calling thread ([`probe`]), the rest split over the pool
/// if it is worth it. The driver of [`map_chunks`], [`zip_chunks`] and of kernels whose
/// operands broadcast in more ways than those take.
pub fn chunks_at<O: Send>(out: &mut [O], g: impl Fn(&mut [O], usize) + Sync) {
    let (p, split) = probe(out.len(), |p| g(&mut out[..p], 0));
    let out = &mut out[p..];
    if split {
        pool().install(|| out.par_chunks_mut(CHUNK).enumerate().for_each(|(c, o)| g(o, p + c * CHUNK)));
    } else {
        g(out, p);
    }
}

/// `out[i] = f(inp[i])?`. On failure returns the first failing index and its error;
/// `out` is then partly written, and the caller must discard it.
pub fn try_map<I: Sync, O: Send>(
    inp: &[I],
    out: &mut [O],
    f: impl Fn(&I) -> Result<O> + Sync,
) -> core::result::Result<(), (usize, Error)> {
    assert_eq!(inp.len(), out.len(), "try_map: input and output lengths differ");
    let run = |base: usize, o: &mut [O], i: &[I]| -> core::result::Result<(), (usize, Error)> {
        for (n, (o, i)) in o.iter_mut().zip(i).enumerate() {
            *o = f(i).map_err(|e| (base + n, e))?;
        }
        Ok(())
    };
    let mut head = Ok(());
    let (p, split) = probe(inp.len(), |p| head = run(0, &mut out[..p], &inp[..p]));
    head?;
    let (out, inp) = (&mut out[p..], &inp[p..]);
    if split {
        let errs: Vec<(usize, Error)> = pool().install(|| {
            out.par_chunks_mut(CHUNK)
                .zip(inp.par_chunks(CHUNK))
                .enumerate()
                .filter_map(|(c, (o, i))| run(p + c * CHUNK, o, i).err())
                .collect()
        });
        match errs.into_iter().min_by_key(|(i, _)| *i) {
            Some(e) => Err(e),
            None => Ok(()),
        }
    } else {
        run(p, out, inp)
    }
}

/// `out[i] = f(a[i], b[i])`, where `a` or `b` may have length 1 (broadcast).
pub fn zip_map<A: Sync, B: Sync, O: Send>(a: &[A], b: &[B], out: &mut [O], f: impl Fn(&A, &B) -> O + Sync) {
    let n = out.len();
    assert!(
        (a.len() == n || a.len() == 1) && (b.len() == n || b.len() == 1),
        "zip_map: operand lengths {} and {} do not broadcast to {}",
        a.len(),
        b.len(),
        n
    );
    match (a.len() == n, b.len() == n) {
        (true, true) => zip_chunks(a, b, out, each(f)),
        (true, false) => map(a, out, |a| f(a, &b[0])),
        (false, true) => map(b, out, |b| f(&a[0], b)),
        (false, false) => {
            for o in out.iter_mut() {
                *o = f(&a[0], &b[0]);
            }
        }
    }
}

/// `g(out, a, b)` over chunks of operands of equal length: the driver of
/// [`zip_map`], for kernels that take a whole chunk at a time (the AVX2 ones).
pub fn zip_chunks<A: Sync, B: Sync, O: Send>(a: &[A], b: &[B], out: &mut [O], g: impl Fn(&mut [O], &[A], &[B]) + Sync) {
    let n = out.len();
    assert!(a.len() == n && b.len() == n, "zip_chunks: operand lengths {} and {} differ from {}", a.len(), b.len(), n);
    chunks_at(out, |o, i| g(o, &a[i..i + o.len()], &b[i..i + o.len()]));
}

/// [`map`], then the index of the first output row for which `bad` holds.
///
/// The check runs chunk by chunk right after each chunk is written, while it is still
/// in cache, so it costs no second pass over memory (a separate pre-pass over the
/// input measured 1.5× the traffic of the op). On `Some(i)`, `out` is written and
/// must be discarded.
pub fn map_check<I: Sync, O: Send>(inp: &[I], out: &mut [O], f: impl Fn(&I) -> O + Sync, bad: impl Fn(&O) -> bool + Sync) -> Option<usize> {
    assert_eq!(inp.len(), out.len(), "map_check: input and output lengths differ");
    // The second operand is the same slice, unused: one loop serves both functions.
    zip_check(inp, inp, out, each(|i, _| f(i)), bad)
}

/// [`zip_map`] (with its broadcasting), then the first output row for which `bad`
/// holds, checked as in [`map_check`].
pub fn zip_map_check<A: Sync, B: Sync, O: Send>(
    a: &[A],
    b: &[B],
    out: &mut [O],
    f: impl Fn(&A, &B) -> O + Sync,
    bad: impl Fn(&O) -> bool + Sync,
) -> Option<usize> {
    let n = out.len();
    assert!(
        (a.len() == n || a.len() == 1) && (b.len() == n || b.len() == 1),
        "zip_map_check: operand lengths {} and {} do not broadcast to {}",
        a.len(),
        b.len(),
        n
    );
    match (a.len() == n, b.len() == n) {
        (true, true) => zip_check(a, b, out, each(f), bad),
        (true, false) => map_check(a, out, |a| f(a, &b[0]), bad),
        (false, true) => map_check(b, out, |b| f(&a[0], b), bad),
        (false, false) => {
            for o in out.iter_mut() {
                *o = f(&a[0], &b[0]);
            }
            out.iter().position(&bad)
        }
    }
}

/// A per-element function as a chunk function.
#[inline(always)]
fn each<A, B, O>(f: impl Fn(&A, &B) -> O + Sync) -> impl Fn(&mut [O], &[A], &[B]) + Sync {
    move |o, a, b| {
        for ((o, a), b) in o.iter_mut().zip(a).zip(b) {
            *o = f(a, b);
        }
    }
}

/// The loop of [`map_check`] and [`zip_map_check`], for operands of the output's length:
/// `g(out, a, b)` chunk by chunk, each chunk checked with `bad` right after.
pub fn zip_check<A: Sync, B: Sync, O: Send>(
    a: &[A],
    b: &[B],
    out: &mut [O],
    g: impl Fn(&mut [O], &[A], &[B]) + Sync,
    bad: impl Fn(&O) -> bool + Sync,
) -> Option<usize> {
    let run = |base: usize, o: &mut [O], a: &[A], b: &[B]| -> Option<usize> {
        let mut k = base;
        for ((oc, ac), bc) in o.chunks_mut(CHUNK).zip(a.chunks(CHUNK)).zip(b.chunks(CHUNK)) {
            g(oc, ac, bc);
            if let Some(j) = oc.iter().position(&bad) {
                return Some(k + j);
            }
            k += oc.len();
        }
        None
    };
    let mut head = None;
    let (p, split) = probe(out.len(), |p| head = run(0, &mut out[..p], &a[..p], &b[..p]));
    if head.is_some() {
        return head;
    }
    let (out, a, b) = (&mut out[p..], &a[p..], &b[p..]);
    if split {
        pool().install(|| {
            out.par_chunks_mut(CHUNK)
                .zip(a.par_chunks(CHUNK))
                .zip(b.par_chunks(CHUNK))
                .enumerate()
                .filter_map(|(c, ((o, a), b))| run(p + c * CHUNK, o, a, b))
                .min()
        })
    } else {
        run(p, out, a, b)
    }
}

/// The index of the first element for which `pred` holds: a read-only scan, split over
/// the pool for long inputs (at about a nanosecond per element, splitting pays from a
/// few tens of thousands of elements; see [`PAR_WORK_NS`]).
pub fn find_first<I: Sync>(inp: &[I], pred: impl Fn(&I) -> bool + Sync) -> Option<usize> {
    const SCAN_MIN: usize = 1 << 16;
    if inp.len() < SCAN_MIN || num_threads() < 2 {
        return inp.iter().position(&pred);
    }
    pool().install(|| {
        inp.par_chunks(CHUNK)
            .enumerate()
            .filter_map(|(c, ch)| ch.iter().position(&pred).map(|j| c * CHUNK + j))
            .min()
    })
}

/// The bandwidth floor of the benchmarks: reads each input row and writes an
/// output row holding its values repeated, with no arithmetic, through [`map`]
/// (so the same threading and splitting as every kernel). An op that reads `A`
/// and writes `B` numbers per element is compared with `copy_floor::<_, A, B>`.
pub fn copy_floor<T: Copy + Send + Sync, const A: usize, const B: usize>(inp: &[[T; A]], out: &mut [[T; B]]) {
    map(inp, out, |r| core::array::from_fn(|j| r[j % A]));
}

/// Runs `f` on the kernel thread pool (for callers that parallelize by hand).
pub fn install<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    pool().install(f)
}
