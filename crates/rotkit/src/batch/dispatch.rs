//! Which code runs the batch kernels, and the loop that feeds rows to a formula.
//!
//! # Backends
//!
//! | [`Backend`]  | where                         | lanes | chosen when                   |
//! |--------------|-------------------------------|-------|-------------------------------|
//! | `Avx2Fma`    | x86-64 with AVX2 and FMA      | 4     | detected at run time          |
//! | `Neon`       | aarch64 (always has NEON)     | 2     | detected at run time          |
//! | `Portable`   | anywhere                      | 1     | otherwise, or when asked for  |
//!
//! The environment variable `ROTKIT_SIMD` picks the backend when the first kernel runs:
//! `auto` (the default, the best one this CPU has) or `portable`. [`set_backend`] changes
//! it later (tests and benchmarks do; [`backend`] reports it, and Python's
//! `rotkit.simd_backend()` reads it).
//!
//! # One formula, the same bits
//!
//! A kernel is a `Kernel`: a formula generic over [`Lane`], written once in the core.
//! The portable backend calls it with `f64`, one row at a time; the SIMD backends call
//! it with `F64s`, the vector lanes of the CPU's instruction set, a block of rows at a time (the rows are
//! transposed into one vector per component). Every lane operation rounds as its scalar
//! one does ([`crate::lanes`]), so each row's result has the same bits on every backend,
//! and the same bits as the scalar API, which calls the formula with `f64` too.
//! `tests/backends.rs` asserts it for every batch operation, with tails.
//!
//! The last `n mod lanes` rows of a block are computed in a block padded with copies of
//! its first row, so that every row of a call takes the same code.
//!
//! No module here depends on the kernels of `batch/so3.rs` and the rest: they call
//! `run`, which calls back into their formula.
//!
//! # Writing a lane formula
//!
//! `pulp` compiles the block loop for the CPU's instructions, and everything inlined
//! into it inherits them; a function that is not inlined does not, and the intrinsics
//! inside it stay calls (LLVM refuses to inline a target-feature function into one
//! without the feature). So the formulas call no closures and no iterator adapters
//! (`map`, `fold`, `array::from_fn`) around lane operations: those are functions of
//! their own. Measured on `as_euler`: 111 ns per rotation with a `fold` in `atan2`,
//! 16 ns without.

use crate::lanes::{Lane, Mask};
use crate::{Error, Real};

/// The storage types of the batch kernels' rows: `f32` or `f64`, widened to f64 lanes
/// when read and rounded once when written ([`Real::widen`]).
pub(crate) use crate::Real as Storage;
use core::sync::atomic::{AtomicU8, Ordering};

/// A way of running the batch kernels. See the module notes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Backend {
    /// One row at a time, with no instruction-set extension (the baseline of the target).
    Portable,
    /// Four f64 lanes with AVX2 and FMA (x86-64).
    Avx2Fma,
    /// Two f64 lanes with NEON (aarch64).
    Neon,
}

impl Backend {
    /// The name `rotkit.simd_backend()` reports: `"portable"`, `"avx2+fma"` or `"neon"`.
    pub fn name(self) -> &'static str {
        match self {
            Backend::Portable => "portable",
            Backend::Avx2Fma => "avx2+fma",
            Backend::Neon => "neon",
        }
    }

    /// Whether this CPU can run the backend.
    pub fn is_available(self) -> bool {
        match self {
            Backend::Portable => true,
            #[cfg(target_arch = "x86_64")]
            Backend::Avx2Fma => pulp::x86::V3::is_available(),
            #[cfg(target_arch = "aarch64")]
            Backend::Neon => pulp::aarch64::Neon::is_available(),
            #[allow(unreachable_patterns)]
            _ => false,
        }
    }

    /// The fastest backend this CPU can run.
    pub fn best() -> Backend {
        [Backend::Avx2Fma, Backend::Neon].into_iter().find(|b| b.is_available()).unwrap_or(Backend::Portable)
    }

    fn code(self) -> u8 {
        match self {
            Backend::Portable => 1,
            Backend::Avx2Fma => 2,
            Backend::Neon => 3,
        }
    }

    fn from_code(c: u8) -> Backend {
        match c {
            2 => Backend::Avx2Fma,
            3 => Backend::Neon,
            _ => Backend::Portable,
        }
    }
}

impl core::fmt::Display for Backend {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

/// 0 until the first kernel reads `ROTKIT_SIMD`; then [`Backend::code`].
static SELECTED: AtomicU8 = AtomicU8::new(0);

/// The backend the kernels run on: `ROTKIT_SIMD` (`auto` or `portable`) when first
/// asked, or what [`set_backend`] set since. An unrecognized value means `auto`.
pub fn backend() -> Backend {
    match SELECTED.load(Ordering::Relaxed) {
        0 => {
            let chosen = match std::env::var("ROTKIT_SIMD").ok().as_deref().map(str::trim) {
                Some("portable") => Backend::Portable,
                _ => Backend::best(),
            };
            SELECTED.store(chosen.code(), Ordering::Relaxed);
            chosen
        }
        c => Backend::from_code(c),
    }
}

/// Runs later kernels on `b`.
///
/// Results do not depend on the backend (see the module notes), so this changes only
/// speed; tests use it to compare backends in one process.
///
/// # Errors
/// [`Error::Unsupported`] if this CPU cannot run `b`.
pub fn set_backend(b: Backend) -> Result<(), Error> {
    if !b.is_available() {
        return Err(Error::Unsupported { what: b.name() });
    }
    SELECTED.store(b.code(), Ordering::Relaxed);
    Ok(())
}

/// A formula with up to three inputs of `A`, `B` and `C` numbers per row and `D` out
/// (an input of 0 numbers is unused), and a per-row flag: what [`run`] evaluates.
///
/// The flag marks rows the caller must look at again (a rotation vector outside the
/// series' domain, an Euler triple at gimbal lock, ...); [`run`] reports whether any row
/// of the call set it.
pub(crate) trait Kernel<const A: usize, const B: usize, const C: usize, const D: usize>: Sync {
    /// Blocks per step of the SIMD loop, 1 or 2: two independent blocks in flight help
    /// the short formulas that are bound by the latency of their chains, and cost the long
    /// ones spills (chosen per kernel by measurement).
    const UNROLL: usize = 1;
    /// Whether the SIMD loop calls [`eval_group`](Kernel::eval_group), on [`GROUP`]
    /// vectors at a time, rather than [`eval`](Kernel::eval) on one.
    const STAGED: bool = false;
    /// The formula, lane by lane.
    fn eval<L: Lane>(&self, a: [L; A], b: [L; B], c: [L; C]) -> ([L; D], L::Mask);
    /// [`eval`](Kernel::eval) of [`GROUP`] vectors, for a kernel that orders the same
    /// operations differently over a group (in passes, so that the long chains of
    /// different vectors overlap); each lane's bits must be those of `eval`.
    #[inline(always)]
    fn eval_group<L: Lane>(&self, a: &[[L; A]; GROUP], b: &[[L; B]; GROUP], c: &[[L; C]; GROUP], out: &mut [[L; D]; GROUP]) -> L::Mask {
        let (y, mut flag) = self.eval(a[0], b[0], c[0]);
        out[0] = y;
        for j in 1..GROUP {
            let (y, m) = self.eval(a[j], b[j], c[j]);
            out[j] = y;
            flag = flag | m;
        }
        flag
    }
}

/// Vectors per call of [`Kernel::eval_group`].
pub(crate) const GROUP: usize = 8;

/// An input of [`run`]: one row per output row, or one row for all of them.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Arg<'a, R> {
    /// Row `i` for output row `i`.
    Each(&'a [R]),
    /// The same row for every output row (broadcasting).
    All(R),
}

impl<'a, R: Copy> Arg<'a, R> {
    /// The input of output rows `start..start + len`.
    #[inline(always)]
    pub fn at(self, start: usize, len: usize) -> Self {
        match self {
            Arg::Each(s) => Arg::Each(&s[start..start + len]),
            all => all,
        }
    }
    /// A row of length 1 or `n` as an argument for `n` output rows.
    #[inline(always)]
    pub fn broadcast(s: &'a [R], n: usize) -> Self {
        if s.len() == n {
            Arg::Each(s)
        } else {
            Arg::All(s[0])
        }
    }
    #[inline(always)]
    fn row(&self, i: usize) -> R {
        match self {
            Arg::Each(s) => s[i],
            Arg::All(r) => *r,
        }
    }
}

#[inline(always)]
fn widen<T: Real, const K: usize>(r: [T; K]) -> [f64; K] {
    r.map(T::widen)
}

/// `out[i] = k(a[i], b[i], c[i])` on the selected [`Backend`], on the calling thread
/// (the parallel split is `batch`'s). Returns whether `k` flagged any row.
///
/// # Panics
/// If an [`Arg::Each`] input is shorter than `out`.
#[inline(always)]
pub(crate) fn run<T: Storage, K: Kernel<A, B, C, D>, const A: usize, const B: usize, const C: usize, const D: usize>(
    k: &K,
    a: Arg<'_, [T; A]>,
    b: Arg<'_, [T; B]>,
    c: Arg<'_, [T; C]>,
    out: &mut [[T; D]],
) -> bool {
    let n = out.len();
    assert!(covers(&a, n) && covers(&b, n) && covers(&c, n), "dispatch::run: an input has fewer rows than the {n} outputs");
    match backend() {
        #[cfg(target_arch = "x86_64")]
        Backend::Avx2Fma => {
            if let Some(v3) = pulp::x86::V3::try_new() {
                return v3.vectorize(Block { s: v3, k, a, b, c, out });
            }
            portable(k, a, b, c, out)
        }
        #[cfg(target_arch = "aarch64")]
        Backend::Neon => {
            if let Some(neon) = pulp::aarch64::Neon::try_new() {
                return neon.vectorize(Block { s: neon, k, a, b, c, out });
            }
            portable(k, a, b, c, out)
        }
        _ => portable(k, a, b, c, out),
    }
}

/// Whether `a` has a row for each of `n` outputs.
#[inline(always)]
fn covers<R>(a: &Arg<'_, R>, n: usize) -> bool {
    match a {
        Arg::Each(s) => s.len() >= n,
        Arg::All(_) => true,
    }
}

/// The portable backend: the formula at `f64`, row by row.
#[inline(always)]
fn portable<T: Storage, K: Kernel<A, B, C, D>, const A: usize, const B: usize, const C: usize, const D: usize>(
    k: &K,
    a: Arg<'_, [T; A]>,
    b: Arg<'_, [T; B]>,
    c: Arg<'_, [T; C]>,
    out: &mut [[T; D]],
) -> bool {
    let mut flag = false;
    for (i, o) in out.iter_mut().enumerate() {
        let (y, m) = k.eval(widen(a.row(i)), widen(b.row(i)), widen(c.row(i)));
        *o = y.map(T::narrow);
        flag |= m;
    }
    flag
}

/// A SIMD instruction set the kernels run on, with the transposes between rows and
/// vectors of lanes.
#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
pub(crate) trait Vector: pulp::Simd {
    /// Rows per block: the f64 lanes of a vector.
    const ROWS: usize;
    /// `rows` (exactly [`ROWS`](Vector::ROWS) of them), one vector per component, widened.
    fn load<T: Storage, const K: usize>(self, rows: &[[T; K]]) -> [F64s<Self>; K];
    /// The inverse of [`load`](Vector::load), rounding each lane to `T`.
    fn store<T: Storage, const K: usize>(self, v: [F64s<Self>; K], rows: &mut [[T; K]]);
}

#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
use crate::lanes::simd::F64s;

/// A call of [`run`] for a SIMD backend, as the closure `pulp` compiles for it.
#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
struct Block<'k, 'a, S, T, K, const A: usize, const B: usize, const C: usize, const D: usize> {
    s: S,
    k: &'k K,
    a: Arg<'a, [T; A]>,
    b: Arg<'a, [T; B]>,
    c: Arg<'a, [T; C]>,
    out: &'a mut [[T; D]],
}

#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
impl<S: Vector, T: Storage, K: Kernel<A, B, C, D>, const A: usize, const B: usize, const C: usize, const D: usize> pulp::NullaryFnOnce
    for Block<'_, '_, S, T, K, A, B, C, D>
{
    type Output = bool;

    #[inline(always)]
    fn call(self) -> bool {
        let Block { s, k, a, b, c, out } = self;
        let lanes = S::ROWS;
        let n = out.len();
        if n < lanes {
            return Block { s, k, a, b, c, out }.short();
        }
        // Each input as rows to read from and a step: its own rows (step 1), or a block of
        // copies of its one row (step 0), so the loop has no branch on broadcasting.
        let (ba, bb, bc) = (copies(&a), copies(&b), copies(&c));
        let (ra, sa) = source(&a, &ba);
        let (rb, sb) = source(&b, &bb);
        let (rc, sc) = source(&c, &bc);
        let step = lanes * K::UNROLL;
        let full = n - n % step;
        let zero = F64s(s, s.splat_f64s(0.0));
        let mut flag = zero.none();
        let mut i = 0;
        let mut staged_flag = false;
        if K::STAGED {
            let groups = n / (lanes * GROUP) * (lanes * GROUP);
            // Its own function (pulp's `vectorize` of it), so that its code does not
            // depend on what the rest of this one holds (it did, by 15 %).
            staged_flag = s.vectorize(Staged(Block { s, k, a, b, c, out: &mut out[..groups] }));
            i = groups;
        }
        while i < full {
            // `UNROLL` blocks per step: independent chains in flight for the formulas
            // bound by their latency (written out: a loop here would be a closure).
            let (y, m) = k.eval(s.load(rows(ra, i * sa, lanes)), s.load(rows(rb, i * sb, lanes)), s.load(rows(rc, i * sc, lanes)));
            if K::UNROLL == 2 {
                let j = i + lanes;
                let (y2, m2) = k.eval(s.load(rows(ra, j * sa, lanes)), s.load(rows(rb, j * sb, lanes)), s.load(rows(rc, j * sc, lanes)));
                s.store(y, &mut out[i..j]);
                s.store(y2, &mut out[j..j + lanes]);
                flag = flag | m | m2;
            } else {
                s.store(y, &mut out[i..i + lanes]);
                flag = flag | m;
            }
            i += step;
        }
        while i + lanes <= n {
            let (y, m) = k.eval(s.load(rows(ra, i * sa, lanes)), s.load(rows(rb, i * sb, lanes)), s.load(rows(rc, i * sc, lanes)));
            s.store(y, &mut out[i..i + lanes]);
            flag = flag | m;
            i += lanes;
        }
        let tail = Block { s, k, a: a.at(i, n - i), b: b.at(i, n - i), c: c.at(i, n - i), out: &mut out[i..] }.short();
        flag.any() | staged_flag | tail
    }
}

/// The loop of a [`Kernel::STAGED`] kernel over the rows of a [`Block`], whole groups
/// of [`GROUP`] vectors.
#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
struct Staged<X>(X);

#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
impl<S: Vector, T: Storage, K: Kernel<A, B, C, D>, const A: usize, const B: usize, const C: usize, const D: usize> pulp::NullaryFnOnce
    for Staged<Block<'_, '_, S, T, K, A, B, C, D>>
{
    type Output = bool;

    #[inline(always)]
    fn call(self) -> bool {
        let Block { s, k, a, b, c, out } = self.0;
        let (ba, bb, bc) = (copies(&a), copies(&b), copies(&c));
        let ((ra, sa), (rb, sb), (rc, sc)) = (source(&a, &ba), source(&b, &bb), source(&c, &bc));
        let (lanes, n) = (S::ROWS, out.len());
        let step = lanes * GROUP;
        let zero = F64s(s, s.splat_f64s(0.0));
        let mut flag = zero.none();
        let (mut ia, mut ib, mut ic, mut y) = ([[zero; A]; GROUP], [[zero; B]; GROUP], [[zero; C]; GROUP], [[zero; D]; GROUP]);
        let mut i = 0;
        while i + step <= n {
            for j in 0..GROUP {
                let r = i + j * lanes;
                ia[j] = s.load(rows(ra, r * sa, lanes));
                ib[j] = s.load(rows(rb, r * sb, lanes));
                ic[j] = s.load(rows(rc, r * sc, lanes));
            }
            flag = flag | k.eval_group(&ia, &ib, &ic, &mut y);
            for (j, y) in y.iter().enumerate() {
                let r = i + j * lanes;
                s.store(*y, &mut out[r..r + lanes]);
            }
            i += step;
        }
        flag.any()
    }
}

#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
impl<S: Vector, T: Storage, K: Kernel<A, B, C, D>, const A: usize, const B: usize, const C: usize, const D: usize>
    Block<'_, '_, S, T, K, A, B, C, D>
{
    /// Fewer rows than a vector holds (a single rotation, or the last rows of a batch)
    /// as one vector: a single row splatted component by component, or the rows padded
    /// with copies of the first (whose flags are that row's) through a buffer. (A wide
    /// load of narrow stores stalls, which only a single call would notice.) No loop
    /// here: one around the formula made the compiler keep the Euler kernel's main
    /// loop worse.
    #[inline(always)]
    fn short(self) -> bool {
        let Block { s, k, a, b, c, out } = self;
        let (lanes, len) = (S::ROWS, out.len());
        if len == 0 {
            return false;
        }
        if len == 1 {
            let (y, m) = k.eval(splat_row(s, a.row(0)), splat_row(s, b.row(0)), splat_row(s, c.row(0)));
            for (o, v) in out[0].iter_mut().zip(y) {
                *o = T::narrow(pulp::bytemuck::cast_slice::<S::f64s, f64>(core::slice::from_ref(&v.1))[0]);
            }
            return m.any();
        }
        let (pa, pb, pc) = (padded(&a, len), padded(&b, len), padded(&c, len));
        let (y, m) = k.eval(s.load(&pa[..lanes]), s.load(&pb[..lanes]), s.load(&pc[..lanes]));
        let mut rows = [[T::zero(); D]; 8];
        s.store(y, &mut rows[..lanes]);
        for (o, r) in out.iter_mut().zip(&rows) {
            *o = *r;
        }
        m.any()
    }
}

/// The first `len` rows of `arg` (at most 8), then copies of its first row.
#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
#[inline(always)]
fn padded<T: Storage, const K: usize>(arg: &Arg<'_, [T; K]>, len: usize) -> [[T; K]; 8] {
    let mut rows = [arg.row(0); 8];
    for (j, r) in rows.iter_mut().enumerate().take(len).skip(1) {
        *r = arg.row(j);
    }
    rows
}

/// The row `r` in every lane, one vector per component.
#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
#[inline(always)]
fn splat_row<S: Vector, T: Storage, const K: usize>(s: S, r: [T; K]) -> [F64s<S>; K] {
    let mut v = [F64s(s, s.splat_f64s(0.0)); K];
    for (v, x) in v.iter_mut().zip(r) {
        v.1 = s.splat_f64s(x.widen());
    }
    v
}

/// A block of copies of a broadcast input's row (unused for one with its own rows).
#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
#[inline(always)]
fn copies<T: Storage, const K: usize>(arg: &Arg<'_, [T; K]>) -> [[T; K]; 8] {
    match arg {
        Arg::All(r) => [*r; 8],
        Arg::Each(_) => [[T::zero(); K]; 8],
    }
}

/// `lanes` rows of `src` from `start`.
///
/// # Panics
/// If they run past the end (never: [`run`] checks that every input covers the output,
/// and a broadcast input is read from its block of 8 copies at 0).
#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
#[inline(always)]
fn rows<R>(src: &[R], start: usize, lanes: usize) -> &[R] {
    &src[start..start + lanes]
}

/// The rows an input is read from, and the step of its index per output row.
#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
#[inline(always)]
fn source<'s, T: Storage, const K: usize>(arg: &Arg<'s, [T; K]>, copies: &'s [[T; K]; 8]) -> (&'s [[T; K]], usize) {
    match arg {
        Arg::Each(rows) => (rows, 1),
        Arg::All(_) => (&copies[..], 0),
    }
}

/// The component `c` of `rows` as an array of f64, one per row.
#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
#[inline(always)]
fn gather<T: Storage, const K: usize, const N: usize>(rows: &[[T; K]], c: usize) -> [f64; N] {
    core::array::from_fn(|r| rows[r][c].widen())
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    //! The transposes of the AVX2 backend: four rows to one `f64x4` per component.
    //! The row shapes of the hot kernels (quaternions and vectors, float32 and float64)
    //! are shuffled in registers; the rest are gathered element by element.
    use super::{gather, Storage, Vector};
    use crate::lanes::simd::F64s;
    use core::arch::x86_64::{__m128, __m256d};
    use pulp::x86::V3;
    use pulp::{cast, f64x4, Simd};

    /// `_mm_shuffle_ps` control: lanes `i, j` of the first operand, then `k, l` of the second.
    const fn sh(i: i32, j: i32, k: i32, l: i32) -> i32 {
        i | (j << 2) | (k << 4) | (l << 6)
    }

    /// The 4×4 transpose of four `__m128` rows.
    #[inline(always)]
    fn transpose4(s: V3, r: [__m128; 4]) -> [__m128; 4] {
        let t0 = s.sse._mm_unpacklo_ps(r[0], r[1]); // a0 b0 a1 b1
        let t1 = s.sse._mm_unpacklo_ps(r[2], r[3]); // c0 d0 c1 d1
        let t2 = s.sse._mm_unpackhi_ps(r[0], r[1]); // a2 b2 a3 b3
        let t3 = s.sse._mm_unpackhi_ps(r[2], r[3]);
        [s.sse._mm_movelh_ps(t0, t1), s.sse._mm_movehl_ps(t1, t0), s.sse._mm_movelh_ps(t2, t3), s.sse._mm_movehl_ps(t3, t2)]
    }

    #[inline(always)]
    fn m128(s: &[f32]) -> __m128 {
        let a: [f32; 4] = s.try_into().expect("four floats");
        cast(a)
    }

    #[inline(always)]
    fn m256d(s: &[f64]) -> f64x4 {
        let a: [f64; 4] = s.try_into().expect("four doubles");
        cast(a)
    }

    /// `N` vectors as the `[F64s; K]` of a row shape with `K == N`.
    #[inline(always)]
    fn lanes_of<const K: usize, const N: usize>(s: V3, v: [f64x4; N]) -> [F64s<V3>; K] {
        let mut out = [F64s(s, s.splat_f64s(0.0)); K];
        for (o, x) in out.iter_mut().zip(v) {
            o.1 = x;
        }
        out
    }

    impl Vector for V3 {
        const ROWS: usize = 4;

        #[inline(always)]
        fn load<T: Storage, const K: usize>(self, rows: &[[T; K]]) -> [F64s<V3>; K] {
            let s = self;
            let flat = rows.as_flattened();
            if let (4, Some(f)) = (K, T::as_f64s(flat)) {
                let r = [m256d(&f[0..4]), m256d(&f[4..8]), m256d(&f[8..12]), m256d(&f[12..16])];
                let t = s.deinterleave_shfl_f64s(r);
                return lanes_of(s, [t[0], t[1], t[2], t[3]]);
            }
            if let (4, Some(f)) = (K, T::as_f32s(flat)) {
                let t = transpose4(s, [m128(&f[0..4]), m128(&f[4..8]), m128(&f[8..12]), m128(&f[12..16])]);
                let w =
                    [s.avx._mm256_cvtps_pd(t[0]), s.avx._mm256_cvtps_pd(t[1]), s.avx._mm256_cvtps_pd(t[2]), s.avx._mm256_cvtps_pd(t[3])];
                return lanes_of(s, [cast(w[0]), cast(w[1]), cast(w[2]), cast(w[3])]);
            }
            if let (7, Some(f)) = (K, T::as_f64s(flat)) {
                // Rigid motions (t, q): each row read as its first four numbers and its
                // last four (overlapping in the fourth), two 4×4 transposes.
                let lo = s.deinterleave_shfl_f64s([m256d(&f[0..4]), m256d(&f[7..11]), m256d(&f[14..18]), m256d(&f[21..25])]);
                let hi = s.deinterleave_shfl_f64s([m256d(&f[3..7]), m256d(&f[10..14]), m256d(&f[17..21]), m256d(&f[24..28])]);
                return lanes_of(s, [lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], hi[3]]);
            }
            if let (7, Some(f)) = (K, T::as_f32s(flat)) {
                let lo = transpose4(s, [m128(&f[0..4]), m128(&f[7..11]), m128(&f[14..18]), m128(&f[21..25])]);
                let hi = transpose4(s, [m128(&f[3..7]), m128(&f[10..14]), m128(&f[17..21]), m128(&f[24..28])]);
                let w = |x: __m128| -> f64x4 { cast(s.avx._mm256_cvtps_pd(x)) };
                return lanes_of(s, [w(lo[0]), w(lo[1]), w(lo[2]), w(hi[0]), w(hi[1]), w(hi[2]), w(hi[3])]);
            }
            if let (3, Some(f)) = (K, T::as_f64s(flat)) {
                // a = x0 y0 | z0 x1, b = y1 z1 | x2 y2, c = z2 x3 | y3 z3 (128-bit halves).
                let (a, b, c): (__m256d, __m256d, __m256d) = (cast(m256d(&f[0..4])), cast(m256d(&f[4..8])), cast(m256d(&f[8..12])));
                let m1 = s.avx._mm256_permute2f128_pd::<0x30>(a, b); // x0 y0 | x2 y2
                let m2 = s.avx._mm256_permute2f128_pd::<0x21>(a, c); // z0 x1 | z2 x3
                let m3 = s.avx._mm256_permute2f128_pd::<0x30>(b, c); // y1 z1 | y3 z3
                let x = s.avx._mm256_shuffle_pd::<0b1010>(m1, m2);
                let y = s.avx._mm256_shuffle_pd::<0b0101>(m1, m3);
                let z = s.avx._mm256_shuffle_pd::<0b1010>(m2, m3);
                return lanes_of(s, [cast(x), cast(y), cast(z)]);
            }
            if let (3, Some(f)) = (K, T::as_f32s(flat)) {
                // a = x0 y0 z0 x1, b = y1 z1 x2 y2, c = z2 x3 y3 z3.
                let (a, b, c) = (m128(&f[0..4]), m128(&f[4..8]), m128(&f[8..12]));
                let x = s.sse._mm_shuffle_ps::<{ sh(0, 3, 0, 2) }>(a, s.sse._mm_shuffle_ps::<{ sh(2, 2, 1, 1) }>(b, c));
                let y = s.sse._mm_shuffle_ps::<{ sh(0, 2, 0, 2) }>(
                    s.sse._mm_shuffle_ps::<{ sh(1, 1, 0, 0) }>(a, b),
                    s.sse._mm_shuffle_ps::<{ sh(3, 3, 2, 2) }>(b, c),
                );
                let z = s.sse._mm_shuffle_ps::<{ sh(0, 2, 0, 2) }>(
                    s.sse._mm_shuffle_ps::<{ sh(2, 2, 1, 1) }>(a, b),
                    s.sse._mm_shuffle_ps::<{ sh(0, 0, 3, 3) }>(c, c),
                );
                let w = [s.avx._mm256_cvtps_pd(x), s.avx._mm256_cvtps_pd(y), s.avx._mm256_cvtps_pd(z)];
                return lanes_of(s, [cast(w[0]), cast(w[1]), cast(w[2])]);
            }
            let mut out = [F64s(s, s.splat_f64s(0.0)); K];
            for (c, o) in out.iter_mut().enumerate() {
                o.1 = cast::<[f64; 4], f64x4>(gather::<T, K, 4>(rows, c));
            }
            out
        }

        #[inline(always)]
        fn store<T: Storage, const K: usize>(self, v: [F64s<V3>; K], rows: &mut [[T; K]]) {
            let s = self;
            let flat = rows.as_flattened_mut();
            if K == 4 {
                if let Some(f) = T::as_f64s_mut(flat) {
                    let t: [f64x4; 4] = s.interleave_shfl_f64s([v[0].1, v[1].1, v[2].1, v[3].1]);
                    for (i, r) in t.iter().enumerate() {
                        f[4 * i..4 * i + 4].copy_from_slice(&cast::<f64x4, [f64; 4]>(*r));
                    }
                    return;
                }
                if let Some(f) = T::as_f32s_mut(flat) {
                    let c = [
                        s.avx._mm256_cvtpd_ps(cast(v[0].1)),
                        s.avx._mm256_cvtpd_ps(cast(v[1].1)),
                        s.avx._mm256_cvtpd_ps(cast(v[2].1)),
                        s.avx._mm256_cvtpd_ps(cast(v[3].1)),
                    ];
                    for (i, r) in transpose4(s, c).iter().enumerate() {
                        f[4 * i..4 * i + 4].copy_from_slice(&cast::<__m128, [f32; 4]>(*r));
                    }
                    return;
                }
            }
            if K == 7 {
                // The inverse of load's: each row written as its first four numbers, then
                // its last four (the fourth, written twice, is the same number).
                if let Some(f) = T::as_f64s_mut(flat) {
                    let lo: [f64x4; 4] = s.interleave_shfl_f64s([v[0].1, v[1].1, v[2].1, v[3].1]);
                    let hi: [f64x4; 4] = s.interleave_shfl_f64s([v[3].1, v[4].1, v[5].1, v[6].1]);
                    for i in 0..4 {
                        f[7 * i..7 * i + 4].copy_from_slice(&cast::<f64x4, [f64; 4]>(lo[i]));
                        f[7 * i + 3..7 * i + 7].copy_from_slice(&cast::<f64x4, [f64; 4]>(hi[i]));
                    }
                    return;
                }
                if let Some(f) = T::as_f32s_mut(flat) {
                    let c = |k: usize| s.avx._mm256_cvtpd_ps(cast(v[k].1));
                    let lo = transpose4(s, [c(0), c(1), c(2), c(3)]);
                    let hi = transpose4(s, [c(3), c(4), c(5), c(6)]);
                    for i in 0..4 {
                        f[7 * i..7 * i + 4].copy_from_slice(&cast::<__m128, [f32; 4]>(lo[i]));
                        f[7 * i + 3..7 * i + 7].copy_from_slice(&cast::<__m128, [f32; 4]>(hi[i]));
                    }
                    return;
                }
            }
            if K == 3 {
                if let Some(f) = T::as_f64s_mut(flat) {
                    let (x, y, z): (__m256d, __m256d, __m256d) = (cast(v[0].1), cast(v[1].1), cast(v[2].1));
                    let m1 = s.avx._mm256_shuffle_pd::<0b0000>(x, y); // x0 y0 | x2 y2
                    let m2 = s.avx._mm256_shuffle_pd::<0b1010>(z, x); // z0 x1 | z2 x3
                    let m3 = s.avx._mm256_shuffle_pd::<0b1111>(y, z); // y1 z1 | y3 z3
                    let a = s.avx._mm256_permute2f128_pd::<0x20>(m1, m2);
                    let b = s.avx._mm256_permute2f128_pd::<0x30>(m3, m1);
                    let c = s.avx._mm256_permute2f128_pd::<0x31>(m2, m3);
                    for (i, r) in [a, b, c].iter().enumerate() {
                        f[4 * i..4 * i + 4].copy_from_slice(&cast::<__m256d, [f64; 4]>(*r));
                    }
                    return;
                }
                if let Some(f) = T::as_f32s_mut(flat) {
                    let (x, y, z) =
                        (s.avx._mm256_cvtpd_ps(cast(v[0].1)), s.avx._mm256_cvtpd_ps(cast(v[1].1)), s.avx._mm256_cvtpd_ps(cast(v[2].1)));
                    let even = |u: __m128, w: __m128| s.sse._mm_shuffle_ps::<{ sh(0, 2, 0, 2) }>(u, w);
                    let a = even(s.sse._mm_shuffle_ps::<{ sh(0, 0, 0, 0) }>(x, y), s.sse._mm_shuffle_ps::<{ sh(0, 0, 1, 1) }>(z, x));
                    let b = even(s.sse._mm_shuffle_ps::<{ sh(1, 1, 1, 1) }>(y, z), s.sse._mm_shuffle_ps::<{ sh(2, 2, 2, 2) }>(x, y));
                    let c = even(s.sse._mm_shuffle_ps::<{ sh(2, 2, 3, 3) }>(z, x), s.sse._mm_shuffle_ps::<{ sh(3, 3, 3, 3) }>(y, z));
                    for (i, r) in [a, b, c].iter().enumerate() {
                        f[4 * i..4 * i + 4].copy_from_slice(&cast::<__m128, [f32; 4]>(*r));
                    }
                    return;
                }
            }
            let t: [[f64; 4]; K] = core::array::from_fn(|c| cast::<f64x4, [f64; 4]>(v[c].1));
            for (r, row) in rows.iter_mut().enumerate() {
                for (c, x) in row.iter_mut().enumerate() {
                    *x = T::narrow(t[c][r]);
                }
            }
        }
    }
}

#[cfg(target_arch = "aarch64")]
mod neon {
    //! The transposes of the NEON backend: two rows to one `f64x2` per component,
    //! gathered element by element.
    use super::{gather, Storage, Vector};
    use crate::lanes::simd::F64s;
    use pulp::aarch64::Neon;
    use pulp::{cast, f64x2};

    impl Vector for Neon {
        const ROWS: usize = 2;

        #[inline(always)]
        fn load<T: Storage, const K: usize>(self, rows: &[[T; K]]) -> [F64s<Neon>; K] {
            core::array::from_fn(|c| F64s(self, cast::<[f64; 2], f64x2>(gather::<T, K, 2>(rows, c))))
        }

        #[inline(always)]
        fn store<T: Storage, const K: usize>(self, v: [F64s<Neon>; K], rows: &mut [[T; K]]) {
            let t: [[f64; 2]; K] = core::array::from_fn(|c| cast::<f64x2, [f64; 2]>(v[c].1));
            for (r, row) in rows.iter_mut().enumerate() {
                for (c, x) in row.iter_mut().enumerate() {
                    *x = T::narrow(t[c][r]);
                }
            }
        }
    }
}
