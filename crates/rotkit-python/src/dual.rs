//! Bindings of `rotkit::batch::dual`: dual quaternions as `[rw, rx, ry, rz, dw, dx, dy, dz]` rows.

use crate::errors::kernel_error;
use crate::marshal::{binary, is_f32, try_unary, unary, Float};
use crate::quat::float_fn;
use numpy::PyUntypedArrayMethods;
use pyo3::prelude::*;
use rotkit::batch::dual as k;

fn mul<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>, b: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    binary::<T, 8, 8, 8>(py, ("self", a), ("other", b), k::mul)
}
fn conj<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 8, 8>(py, "d", a, k::conj)
}
fn dual_conj<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 8, 8>(py, "d", a, k::dual_conj)
}
fn norm<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 8, 2>(py, "d", a, k::norm)
}
fn inverse<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    try_unary::<T, 8, 8>(py, "d", a, k::inverse)
}
fn normalize<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    try_unary::<T, 8, 8>(py, "d", a, k::normalize)
}
fn exp<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 8, 8>(py, "d", a, k::exp)
}
fn log<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    try_unary::<T, 8, 8>(py, "d", a, k::log)
}

float_fn!(dual_mul, mul, (a, b));
float_fn!(dual_conj_q, conj, (a));
float_fn!(dual_dual_conj, dual_conj, (a));
float_fn!(dual_norm, norm, (a));
float_fn!(dual_inverse, inverse, (a));
float_fn!(dual_normalize, normalize, (a));
float_fn!(dual_exp, exp, (a));
float_fn!(dual_log, log, (a));

/// `a[i] ** t[i]`, `(n, 8)` and `(n, 1)` (n equal or 1).
#[pyfunction]
fn dual_powf<'py>(py: Python<'py>, a: &Bound<'py, PyAny>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    fn imp<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let mut res = Ok(());
        let arr = binary::<T, 8, 1, 8>(py, ("self", a), ("n", t), |a, t, o| res = k::powf(a, t.as_flattened(), o))?;
        let single = a.cast::<numpy::PyUntypedArray>().is_ok_and(|x| x.ndim() == 1);
        res.map_err(|e| kernel_error("d", single, e))?;
        Ok(arr)
    }
    Ok(if is_f32(a) { imp::<f32>(py, a, t)? } else { imp::<f64>(py, a, t)? })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(dual_mul, m)?)?;
    m.add_function(wrap_pyfunction!(dual_conj_q, m)?)?;
    m.add_function(wrap_pyfunction!(dual_dual_conj, m)?)?;
    m.add_function(wrap_pyfunction!(dual_norm, m)?)?;
    m.add_function(wrap_pyfunction!(dual_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(dual_normalize, m)?)?;
    m.add_function(wrap_pyfunction!(dual_exp, m)?)?;
    m.add_function(wrap_pyfunction!(dual_log, m)?)?;
    m.add_function(wrap_pyfunction!(dual_powf, m)?)?;
    Ok(())
}
