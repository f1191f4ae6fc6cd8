//! Borrowing NumPy buffers as slices of fixed-size arrays, and allocating outputs.

use crate::errors::bad_array;
use numpy::{Element, PyArray2, PyArrayMethods, PyReadonlyArray2, PyReadwriteArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;

/// Inputs at least this long release the GIL while the kernel runs.
pub const DETACH_MIN: usize = 1024;

/// A read-only `(n, K)` C-contiguous input.
pub fn input<'py, T: Element>(arg: &str, a: &Bound<'py, PyAny>, k: usize) -> PyResult<PyReadonlyArray2<'py, T>> {
    let arr = a
        .cast::<PyArray2<T>>()
        .map_err(|_| bad_array(arg, &format!("a 2-D array of {} with {k} columns", std::any::type_name::<T>())))?;
    let ro = arr.try_readonly().map_err(|_| bad_array(arg, "an array not being written elsewhere"))?;
    if ro.shape()[1] != k || !ro.is_c_contiguous() {
        return Err(bad_array(arg, &format!("a C-contiguous (n, {k}) array, got shape {:?}", ro.shape())));
    }
    Ok(ro)
}

/// The buffer of an `(n, K)` input as `&[[T; K]]`.
pub fn rows<'a, T: Element, const K: usize>(a: &'a PyReadonlyArray2<'_, T>) -> &'a [[T; K]] {
    let s = a.as_slice().expect("contiguity was checked in input()");
    s.as_chunks::<K>().0
}

/// A fresh `(n, K)` output, uninitialized: every kernel writes all of it or fails.
pub fn output<'py, T: Element>(py: Python<'py>, n: usize, k: usize) -> Bound<'py, PyArray2<T>> {
    // SAFETY: the caller's kernel writes every element before the array is exposed;
    // on failure the array is dropped unread.
    unsafe { PyArray2::<T>::new(py, [n, k], false) }
}

/// A caller-provided `(n, K)` output (`out=`), checked for shape and contiguity.
pub fn output_given<'py, T: Element>(arg: &str, a: &Bound<'py, PyAny>, n: usize, k: usize) -> PyResult<PyReadwriteArray2<'py, T>> {
    let arr = a
        .cast::<PyArray2<T>>()
        .map_err(|_| bad_array(arg, &format!("a writeable 2-D array of {}", std::any::type_name::<T>())))?;
    let rw = arr
        .try_readwrite()
        .map_err(|_| bad_array(arg, "a writeable array that does not overlap the inputs"))?;
    if rw.shape() != [n, k] || !rw.is_c_contiguous() {
        return Err(bad_array(arg, &format!("a C-contiguous ({n}, {k}) array, got shape {:?}", rw.shape())));
    }
    Ok(rw)
}

/// The buffer of an output as `&mut [[T; K]]`.
pub fn rows_mut<'a, T: Element, const K: usize>(a: &'a mut PyReadwriteArray2<'_, T>) -> &'a mut [[T; K]] {
    let s = a.as_slice_mut().expect("contiguity was checked in output_given()");
    s.as_chunks_mut::<K>().0
}

/// Runs `f` with the GIL released when `n` is large enough to be worth it.
pub fn run<R: Send>(py: Python<'_>, n: usize, f: impl FnOnce() -> R + Send) -> R {
    if n >= DETACH_MIN {
        py.detach(f)
    } else {
        f()
    }
}

/// Whether the array is float32 (else float64 is assumed and checked by `input`).
pub fn is_f32(a: &Bound<'_, PyAny>) -> bool {
    a.cast::<PyArray2<f32>>().is_ok()
}

/// The float types the bindings accept.
pub trait Float: rotkit::Real + Element {}
impl Float for f32 {}
impl Float for f64 {}

/// The first failing index and its error, from a fallible kernel.
pub type Fail = (usize, rotkit::Error);

/// `(n, I) -> (n, O)` through an infallible kernel.
pub fn unary<'py, T: Float, const I: usize, const O: usize>(
    py: Python<'py>,
    arg: &str,
    a: &Bound<'py, PyAny>,
    f: impl FnOnce(&[[T; I]], &mut [[T; O]]) + Send,
) -> PyResult<Bound<'py, PyArray2<T>>> {
    try_unary(py, arg, a, |i, o| {
        f(i, o);
        Ok(())
    })
}

/// `(n, I) -> (n, O)` through a kernel that reports its first failing element.
pub fn try_unary<'py, T: Float, const I: usize, const O: usize>(
    py: Python<'py>,
    arg: &str,
    a: &Bound<'py, PyAny>,
    f: impl FnOnce(&[[T; I]], &mut [[T; O]]) -> Result<(), Fail> + Send,
) -> PyResult<Bound<'py, PyArray2<T>>> {
    let a = input::<T>(arg, a, I)?;
    let x = rows::<T, I>(&a);
    let n = x.len();
    let out = output::<T>(py, n, O);
    {
        let mut w = out.readwrite();
        let o = rows_mut::<T, O>(&mut w);
        run(py, n, || f(x, o)).map_err(|e| crate::errors::batch_error(arg, e))?;
    }
    Ok(out)
}

/// Checks that two batch lengths broadcast (equal, or one of them 1) and returns the result length.
pub fn broadcast_len(names: (&str, &str), na: usize, nb: usize) -> PyResult<usize> {
    if na == nb || nb == 1 {
        Ok(na)
    } else if na == 1 {
        Ok(nb)
    } else {
        Err(pyo3::exceptions::PyValueError::new_err(format!(
            "{} and {} do not broadcast: {na} against {nb} (each must be 1 or the same number)",
            names.0, names.1
        )))
    }
}

/// `(na, A), (nb, B) -> (n, O)`, broadcasting a length of 1.
pub fn binary<'py, T: Float, const A: usize, const B: usize, const O: usize>(
    py: Python<'py>,
    (arg_a, a): (&str, &Bound<'py, PyAny>),
    (arg_b, b): (&str, &Bound<'py, PyAny>),
    f: impl FnOnce(&[[T; A]], &[[T; B]], &mut [[T; O]]) + Send,
) -> PyResult<Bound<'py, PyArray2<T>>> {
    let a = input::<T>(arg_a, a, A)?;
    let b = input::<T>(arg_b, b, B)?;
    let (x, y) = (rows::<T, A>(&a), rows::<T, B>(&b));
    let n = broadcast_len((arg_a, arg_b), x.len(), y.len())?;
    let out = output::<T>(py, n, O);
    {
        let mut w = out.readwrite();
        let o = rows_mut::<T, O>(&mut w);
        run(py, n, || f(x, y, o));
    }
    Ok(out)
}
