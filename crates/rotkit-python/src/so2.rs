//! Bindings of `rotkit::batch::so2`: 2D rotations as `[cos θ, sin θ]` rows.

use crate::marshal::{binary, broadcast_len, input, is_f32, output, rows, rows_mut, run, try_unary, unary, Float};
use crate::quat::float_fn;
use numpy::PyArrayMethods;
use pyo3::prelude::*;
use rotkit::batch::so2 as k;

fn from_angle<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 1, 2>(py, "angle", a, |i, o| k::from_angle(i.as_flattened(), o))
}
fn from_complex<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    try_unary::<T, 2, 2>(py, "z", a, k::from_complex)
}
fn angle<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 2, 1>(py, "r", a, |i, o| k::angle(i, o.as_flattened_mut()))
}
fn compose<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>, b: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    binary::<T, 2, 2, 2>(py, ("self", a), ("other", b), k::compose)
}
fn apply<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>, b: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    binary::<T, 2, 2, 2>(py, ("rotations", a), ("points", b), k::apply)
}
fn powf<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    binary::<T, 2, 1, 2>(py, ("rotations", a), ("t", t), |r, t, o| k::powf(r, t.as_flattened(), o))
}

fn inverse<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 2, 2>(py, "r", a, k::inverse)
}
fn angle_to<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>, b: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    binary::<T, 2, 2, 1>(py, ("self", a), ("other", b), |a, b, o| k::angle_to(a, b, o.as_flattened_mut()))
}

fn matrix<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 2, 4>(py, "z", a, k::matrix)
}

float_fn!(so2_matrix, matrix, (z));
float_fn!(so2_from_angle, from_angle, (angle));
float_fn!(so2_from_complex, from_complex, (z));
float_fn!(so2_angle, angle, (r));
float_fn!(so2_compose, compose, (a, b));
float_fn!(so2_apply, apply, (r, p));
float_fn!(so2_powf, powf, (r, t));
float_fn!(so2_inverse, inverse, (r));
float_fn!(so2_angle_to, angle_to, (a, b));

/// Slerp from `(n, 2)` rotations `a` to `b` at `(n, 1)` times `t`; each of length 1 or n.
#[pyfunction]
fn so2_slerp<'py>(py: Python<'py>, a: &Bound<'py, PyAny>, b: &Bound<'py, PyAny>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    fn imp<'py, T: Float>(
        py: Python<'py>,
        a: &Bound<'py, PyAny>,
        b: &Bound<'py, PyAny>,
        t: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (aa, ba, ta) = (input::<T>("self", a, 2)?, input::<T>("other", b, 2)?, input::<T>("t", t, 1)?);
        let (x, y, tt) = (rows::<T, 2>(&aa), rows::<T, 2>(&ba), rows::<T, 1>(&ta).as_flattened());
        let n = broadcast_len(("self", "other"), x.len(), y.len())?;
        let n = broadcast_len(("rotations", "t"), n, tt.len())?;
        let out = output::<T>(py, n, 2);
        {
            let mut w = out.readwrite();
            let o = rows_mut::<T, 2>(&mut w);
            run(py, n, || k::slerp(x, y, tt, o));
        }
        Ok(out.into_any())
    }
    Ok(if is_f32(a) { imp::<f32>(py, a, b, t)?.into_any() } else { imp::<f64>(py, a, b, t)?.into_any() })
}

/// From `(n, 4)` row-major 2×2 matrices; those within `tol` of orthogonal are projected.
#[pyfunction]
fn so2_from_matrix<'py>(py: Python<'py>, m: &Bound<'py, PyAny>, tol: f64) -> PyResult<Bound<'py, PyAny>> {
    fn imp<'py, T: Float>(py: Python<'py>, m: &Bound<'py, PyAny>, tol: f64) -> PyResult<Bound<'py, PyAny>> {
        try_unary::<T, 4, 2>(py, "matrix", m, |i, o| k::from_matrix(i, T::c(tol), o))
    }
    Ok(if is_f32(m) { imp::<f32>(py, m, tol)?.into_any() } else { imp::<f64>(py, m, tol)?.into_any() })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(so2_from_angle, m)?)?;
    m.add_function(wrap_pyfunction!(so2_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(so2_from_complex, m)?)?;
    m.add_function(wrap_pyfunction!(so2_from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(so2_angle, m)?)?;
    m.add_function(wrap_pyfunction!(so2_compose, m)?)?;
    m.add_function(wrap_pyfunction!(so2_apply, m)?)?;
    m.add_function(wrap_pyfunction!(so2_powf, m)?)?;
    m.add_function(wrap_pyfunction!(so2_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(so2_angle_to, m)?)?;
    m.add_function(wrap_pyfunction!(so2_slerp, m)?)?;
    Ok(())
}
