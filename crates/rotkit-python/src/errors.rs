//! The one place where core errors become Python exceptions.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::PyErr;
use rotkit::Error;

/// `ValueError("<arg>[<index>]: <message>")`. Every core [`Error`] is a value error:
/// the input had the right type but a meaningless value.
pub fn value_error(arg: &str, index: Option<usize>, e: Error) -> PyErr {
    let at = match index {
        Some(i) => format!("{arg}[{i}]"),
        None => arg.to_string(),
    };
    let msg = match &e {
        Error::BadSequence(m) | Error::Invalid(m) => m.clone(),
        other => other.to_string(),
    };
    PyValueError::new_err(format!("{at}: {msg}"))
}

/// A failed batch kernel: `(first failing index, error)`.
pub fn batch_error(arg: &str, (i, e): (usize, Error)) -> PyErr {
    value_error(arg, Some(i), e)
}

/// The array handed over is not what the façade promised (a bug in `python/rotkit`
/// or a direct call into `_rotkit`).
pub fn bad_array(arg: &str, expected: &str) -> PyErr {
    PyTypeError::new_err(format!("{arg} must be {expected}"))
}
