//! Bindings of `rotkit::batch::quat`: general quaternions, `[w, x, y, z]` rows.

use crate::marshal::{binary, is_f32, try_unary, unary, Float};
use pyo3::prelude::*;
use rotkit::batch::quat as k;
use rotkit::Quaternion;

macro_rules! float_fn {
    ($name:ident, $imp:ident, ($($arg:ident),*)) => {
        #[pyfunction]
        fn $name<'py>(py: Python<'py>, $($arg: &Bound<'py, PyAny>),*) -> PyResult<Bound<'py, PyAny>> {
            let first = [$($arg),*][0];
            Ok(if is_f32(first) { $imp::<f32>(py, $($arg),*)?.into_any() } else { $imp::<f64>(py, $($arg),*)?.into_any() })
        }
    };
}
pub(crate) use float_fn;

fn mul<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>, b: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    binary::<T, 4, 4, 4>(py, ("p", a), ("q", b), k::mul_wxyz)
}
fn conj<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 4, 4>(py, "q", a, k::conj_wxyz)
}
fn norm<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 4, 1>(py, "q", a, |i, o| k::norm_wxyz(i, o.as_flattened_mut()))
}
fn norm2<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 4, 1>(py, "q", a, |i, o| k::norm2_wxyz(i, o.as_flattened_mut()))
}
fn dot<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>, b: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    binary::<T, 4, 4, 1>(py, ("p", a), ("q", b), |a, b, o| k::dot_wxyz(a, b, o.as_flattened_mut()))
}
fn inverse<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    try_unary::<T, 4, 4>(py, "q", a, k::inverse_wxyz)
}
fn normalize<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    try_unary::<T, 4, 4>(py, "q", a, k::normalize_wxyz)
}
fn exp<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 4, 4>(py, "q", a, k::exp_wxyz)
}
fn log<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 4, 4>(py, "q", a, k::log_wxyz)
}
fn powf<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    binary::<T, 4, 1, 4>(py, ("q", a), ("t", t), |q, t, o| k::powf_wxyz(q, t.as_flattened(), o))
}
fn left_matrix<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 4, 16>(py, "q", a, k::left_matrix_wxyz)
}
fn right_matrix<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 4, 16>(py, "q", a, k::right_matrix_wxyz)
}

/// [`float_fn`] with a trailing `cls=None`: the result as a new `cls` (`Quaternion`)
/// instance when given ([`crate::marshal::quaternion`]), for the single-quaternion shortcuts.
macro_rules! quaternion_fn {
    ($name:ident, $imp:ident, ($($arg:ident),*)) => {
        #[pyfunction]
        #[pyo3(signature = ($($arg),*, cls=None))]
        pub(crate) fn $name<'py>(py: Python<'py>, $($arg: &Bound<'py, PyAny>),*, cls: Option<&Bound<'py, pyo3::types::PyType>>) -> PyResult<Bound<'py, PyAny>> {
            let first = [$($arg),*][0];
            let r = if is_f32(first) { $imp::<f32>(py, $($arg),*)?.into_any() } else { $imp::<f64>(py, $($arg),*)?.into_any() };
            crate::marshal::quaternion(cls, r)
        }
    };
}

quaternion_fn!(quat_mul, mul, (p, q));
quaternion_fn!(quat_conj, conj, (q));
float_fn!(quat_norm, norm, (q));
float_fn!(quat_norm2, norm2, (q));
float_fn!(quat_dot, dot, (p, q));
float_fn!(quat_inverse, inverse, (q));
float_fn!(quat_normalize, normalize, (q));
float_fn!(quat_exp, exp, (q));
float_fn!(quat_log, log, (q));
float_fn!(quat_powf, powf, (q, t));
float_fn!(quat_left_matrix, left_matrix, (q));
float_fn!(quat_right_matrix, right_matrix, (q));

/// The algebraic form `w + xi + yj + zk` of one quaternion, through the core's `Display`.
#[pyfunction]
#[pyo3(signature = (w, x, y, z, precision=None))]
fn quat_format(w: f64, x: f64, y: f64, z: f64, precision: Option<usize>) -> String {
    let q = Quaternion::new(w, x, y, z);
    match precision {
        Some(p) => format!("{q:.p$}"),
        None => format!("{q}"),
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(quat_mul, m)?)?;
    m.add_function(wrap_pyfunction!(quat_conj, m)?)?;
    m.add_function(wrap_pyfunction!(quat_norm, m)?)?;
    m.add_function(wrap_pyfunction!(quat_norm2, m)?)?;
    m.add_function(wrap_pyfunction!(quat_dot, m)?)?;
    m.add_function(wrap_pyfunction!(quat_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(quat_normalize, m)?)?;
    m.add_function(wrap_pyfunction!(quat_exp, m)?)?;
    m.add_function(wrap_pyfunction!(quat_log, m)?)?;
    m.add_function(wrap_pyfunction!(quat_powf, m)?)?;
    m.add_function(wrap_pyfunction!(quat_left_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(quat_right_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(quat_format, m)?)?;
    Ok(())
}
