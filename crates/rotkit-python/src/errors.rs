//! The one place where core errors become Python exceptions.
//!
//! Every [`rotkit::Error`] is a bad value: the input had the right type but a value
//! rotkit cannot use. [`class`] maps each variant to exactly one class of
//! `rotkit.exceptions`, all subclasses of `RotkitError(ValueError)`, and [`message`]
//! writes its text for a Python user, with scipy's wording where scipy has one (its
//! own tests match on it); the core's messages speak of the Rust API and are never
//! shown. A wrong Python type is a `TypeError` ([`bad_array`]).
//!
//! The classes are defined in Python (`python/rotkit/exceptions.py`) and looked up
//! here once, on the first error ([`CLASSES`]), rather than made with
//! `create_exception!` and re-exported: so they are ordinary Python classes with their
//! docstrings, in the module their `__module__` names (pickle, `help()` and the stubs
//! need nothing special), and the pure-Python façade raises the very same classes
//! without importing the extension for them. The lookup is lazy because
//! `rotkit/__init__.py` imports `_rotkit` before `rotkit.exceptions`; by the time any
//! kernel fails, importing it is safe (it imports nothing from rotkit).

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyType;
use rotkit::error::{SequenceError, TimesError, WeightError};
use rotkit::Error;

/// A class of `rotkit.exceptions`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    /// `RotkitError`, the base: a bad value no subclass describes.
    Rotkit,
    /// `NonFiniteError`: NaN or inf, or a result that would overflow.
    NonFinite,
    /// `ZeroNormError`: a zero quaternion, complex number or axis.
    ZeroNorm,
    /// `NotARotationError`: a matrix with det <= 0, or too far from orthogonal.
    NotARotation,
    /// `ShapeError`: a wrong shape, or lengths that do not match.
    Shape,
    /// `SequenceError`: a bad Euler sequence or Davenport axes/order.
    Sequence,
    /// `OutOfRangeError`: a number outside the values it may take.
    OutOfRange,
    /// `NotUniqueError`: inputs that do not determine the result.
    NotUnique,
}

impl Class {
    /// Every class, in the order of the enum (the index into [`CLASSES`]).
    const ALL: [Class; 8] = [
        Class::Rotkit,
        Class::NonFinite,
        Class::ZeroNorm,
        Class::NotARotation,
        Class::Shape,
        Class::Sequence,
        Class::OutOfRange,
        Class::NotUnique,
    ];

    /// Its name in `rotkit.exceptions`.
    pub const fn name(self) -> &'static str {
        match self {
            Class::Rotkit => "RotkitError",
            Class::NonFinite => "NonFiniteError",
            Class::ZeroNorm => "ZeroNormError",
            Class::NotARotation => "NotARotationError",
            Class::Shape => "ShapeError",
            Class::Sequence => "SequenceError",
            Class::OutOfRange => "OutOfRangeError",
            Class::NotUnique => "NotUniqueError",
        }
    }
}

/// The class of each core error: the one mapping from [`rotkit::Error`] to Python.
///
/// A variant that wraps a finer error (`BadSequence`, `BadWeights`, `BadTimes`) maps
/// each of its cases, so that a non-finite weight is a `NonFiniteError` like any other
/// non-finite input.
pub fn class(e: &Error) -> Class {
    match e {
        Error::NonFinite { .. } | Error::Overflow { .. } => Class::NonFinite,
        Error::ZeroNorm { .. } => Class::ZeroNorm,
        Error::NotARotation { .. } | Error::NotOrthogonal { .. } | Error::NotRigid { .. } => Class::NotARotation,
        Error::LengthMismatch { .. } | Error::TooFew { .. } => Class::Shape,
        Error::BadSequence(SequenceError::AngleCount { .. }) => Class::Shape,
        Error::BadSequence(_) | Error::AxesNotOrthogonal { .. } => Class::Sequence,
        Error::OutOfRange { .. } | Error::BadOption { .. } | Error::Domain { .. } => Class::OutOfRange,
        Error::NotUnique { .. } | Error::Undefined { .. } => Class::NotUnique,
        // The core reports a NaN weight as "negative or NaN".
        Error::BadWeights(WeightError::Negative { value, .. }) if value.is_nan() => Class::NonFinite,
        Error::BadWeights(WeightError::Negative { .. }) => Class::OutOfRange,
        Error::BadWeights(WeightError::NonFinite { .. }) | Error::BadTimes(TimesError::NonFinite { .. }) => Class::NonFinite,
        // Two infinite weights, all weights zero, times not strictly increasing: each
        // value is fine, the set is not.
        Error::BadWeights(_) | Error::BadTimes(_) => Class::Rotkit,
        // Unsupported (a SIMD backend this CPU lacks), and variants added later.
        _ => Class::Rotkit,
    }
}

/// The classes, imported from `rotkit.exceptions` on the first error.
static CLASSES: PyOnceLock<Vec<Py<PyType>>> = PyOnceLock::new();

fn import_classes(py: Python<'_>) -> PyResult<Vec<Py<PyType>>> {
    let m = py.import("rotkit.exceptions")?;
    Class::ALL.iter().map(|c| Ok(m.getattr(c.name())?.cast_into::<PyType>()?.unbind())).collect()
}

/// `cls(msg)`. Should `rotkit.exceptions` fail to import (a broken install), a plain
/// `ValueError` with the same message, which is what every class is.
pub fn new_err(cls: Class, msg: String) -> PyErr {
    // Every caller holds the GIL already (errors are mapped after `py.detach`), so
    // attaching is only a thread-state check.
    Python::attach(|py| match CLASSES.get_or_try_init(py, || import_classes(py)) {
        Ok(all) => PyErr::from_type(all[cls as usize].bind(py).clone(), msg),
        Err(_) => PyValueError::new_err(msg),
    })
}

/// The Python message of a core error, without the argument prefix.
pub fn message(e: &Error) -> String {
    match e {
        Error::ZeroNorm { what: "primary vector" } => "Cannot align zero length primary vectors".into(),
        Error::ZeroNorm { what: "axis" } | Error::NonFinite { what: "axis" } => "axes must be finite, non-zero vectors".into(),
        Error::ZeroNorm { what } => format!("{what} has zero norm; expected a non-zero {what}"),
        Error::NonFinite { what: "vector in a" } => "`a` has a non-finite component; expected finite vectors".into(),
        Error::NonFinite { what: "vector in b" } => "`b` has a non-finite component; expected finite vectors".into(),
        Error::NonFinite { what: "angle" } => "angle triple has a non-finite component (NaN or inf); expected finite values".into(),
        Error::NonFinite { what: "time" } => "`times` must be finite".into(),
        Error::NonFinite { what } => format!("{what} has a non-finite component (NaN or inf); expected finite values"),
        Error::NotARotation { det } => {
            format!("matrix is not a rotation: determinant {det:.6e} is not positive beyond rounding (a reflection or a singular matrix)")
        }
        Error::NotOrthogonal { residual, tol } => format!("matrix is not orthogonal: |M^T M - I| = {residual:.3e} exceeds {tol:.1e}"),
        Error::AxesNotOrthogonal { .. } => "Consecutive axes must be orthogonal.".into(),
        Error::NotRigid { what } => format!("not a rigid transformation: {what}"),
        Error::Overflow { what: "the turned vector" } => {
            "the turned vector is not finite: the vector is too large to turn in this precision (|v| near the float maximum)".into()
        }
        Error::Overflow { what: "the inverse" } => "quaternion norm is too small to invert in this precision".into(),
        Error::Overflow { what } => format!("{what} overflows this precision: its norm is out of range"),
        Error::LengthMismatch { what: "vectors in b (one per vector in a)", expected, got } => {
            format!("Expected inputs `a` and `b` to have same shapes, got {expected} and {got} vectors respectively.")
        }
        Error::LengthMismatch { what: "weights (one per vector pair)", expected, got } => format!(
            "Expected `weights` to have number of values equal to number of input vectors, got {got} values and {expected} vectors."
        ),
        Error::LengthMismatch { what: "weights (one per rotation)", expected, got } => {
            format!("Expected `weights` to have number of values equal to number of rotations, got {got} values and {expected} rotations.")
        }
        Error::LengthMismatch { what: "times (one per rotation)", expected, got } => format!(
            "Expected number of rotations to be equal to number of timestamps given, got {expected} rotations and {got} timestamps."
        ),
        Error::LengthMismatch { what: "rotations (a multiple of the groups)", expected, got } => {
            format!("{got} rotations do not split into {expected} equal groups")
        }
        Error::LengthMismatch { what, expected, got } => format!("expected {expected} {what}, got {got}"),
        Error::TooFew { what: "vector pairs", got, .. } => format!("Expected at least one vector pair in `a` and `b`, got {got}"),
        Error::TooFew { what: "rotations to average", .. } => "Mean of an empty rotation set is undefined.".into(),
        Error::TooFew { what: "keyframe rotations", got, .. } => {
            format!("`rotations` must be a sequence of at least 2 rotations; got {got}")
        }
        Error::TooFew { what, min, got } => format!("expected at least {min} {what}, got {got}"),
        Error::BadWeights(w) => match w {
            WeightError::Negative { index, value } => {
                format!("`weights` may not contain negative values (or NaN): weights must be non-negative; weights[{index}] is {value}")
            }
            WeightError::NonFinite { index, value } => format!("`weights` must be non-negative and finite; weights[{index}] is {value}"),
            WeightError::TwoInfinite => "Only one infinite weight is allowed".into(),
            WeightError::AllZero => "`weights` must not all be zero: the mean of nothing is undefined".into(),
            other => other.to_string(),
        },
        Error::NotUnique { what: "the mean" } => "the mean rotation is not unique for these rotations and weights".into(),
        Error::NotUnique { what: "the alignment" } => "the optimal rotation is not uniquely defined for the given vectors: they are all \
             parallel (or zero, or zero-weighted), or their turns cancel; give two non-parallel vector pairs or an infinite weight"
            .into(),
        Error::BadTimes(t) => match t {
            TimesError::NonFinite { index, value } => format!("Values in `times` must be finite; times[{index}] is {value}"),
            TimesError::NotIncreasing { index, value, previous } => format!(
                "Values in `times` must be in strictly increasing order; times[{index}] = {value} follows times[{}] = {previous}",
                index - 1
            ),
            other => other.to_string(),
        },
        Error::OutOfRange { t, first, last } => {
            format!("Interpolation times must be within the range [{first}, {last}], both inclusive; got {t}")
        }
        Error::BadOption { what: "the derivative order", got, .. } => format!("`order` must be 0, 1 or 2; got {got}"),
        Error::BadOption { what: "the number of threads", got, .. } => format!("n must be a positive number of threads; got {got}"),
        Error::Undefined { what: "the logarithm at a negative real part" } => {
            "the logarithm of a dual quaternion whose real part is a negative real number is not unique (every axis is as good)".into()
        }
        Error::Undefined { .. } => "Cannot return sensitivity matrix with an infinite weight or one vector pair".into(),
        Error::Domain { what: "y >= 0" } => "y must be >= 0".into(),
        Error::Domain { what } => format!("y, x must have {what}"),
        Error::BadSequence(s) => sequence_message(s, None),
        other => other.to_string(),
    }
}

/// The message for a bad Euler sequence, quoting it when known.
pub fn sequence_message(e: &SequenceError, seq: Option<&str>) -> String {
    let got = seq.map(|s| format!("; got {s:?}")).unwrap_or_default();
    let rule = "seq must be 1 to 3 letters from 'xyz' (extrinsic) or 'XYZ' (intrinsic), not mixed, with no letter repeated next to itself";
    match e {
        SequenceError::Length(_) => format!("{rule}{got} (wrong length)"),
        SequenceError::Letters => format!("{rule}{got} (unknown or mixed-case letters)"),
        SequenceError::Repeated => format!("{rule}{got} (consecutive axes repeat)"),
        SequenceError::NotThreeAxes(n) => format!("seq must have 3 axes to convert a rotation to angles; got {n} axes"),
        other => other.to_string(),
    }
}

/// The exception of a core error: `<class>("<arg>[<index>]: <message>")`, or
/// `"<arg>: <message>"` without an index (a single input, or an error about the
/// argument as a whole).
pub fn value_error(arg: &str, index: Option<usize>, e: Error) -> PyErr {
    let at = match index {
        Some(i) => format!("{arg}[{i}]"),
        None => arg.to_string(),
    };
    let msg = match (&e, index) {
        // scipy's wording first, which its tests match on.
        (Error::NotARotation { .. }, Some(i)) => {
            format!("Non-positive determinant (left-handed or null coordinate frame) in rotation matrix {i}: {}", message(&e))
        }
        (Error::NotARotation { .. }, None) => {
            format!("Non-positive determinant (left-handed or null coordinate frame) in rotation matrix: {}", message(&e))
        }
        (Error::NotRigid { what }, i) => {
            let i = i.map(|i| format!(" {i}")).unwrap_or_default();
            // The plane's 3x3 matrices (rotkit::RigidTransform2D), else space's 4x4.
            let row = if *what == "the last row of the matrix is not exactly (0, 0, 1)" { "[0, 0, 1]" } else { "[0, 0, 0, 1]" };
            format!("Expected last row of transformation matrix{i} to be exactly {row}: {}", message(&e))
        }
        _ => message(&e),
    };
    new_err(class(&e), format!("{at}: {msg}"))
}

/// A failed kernel over a batch: `(first failing index, error)`, always with the index.
pub fn batch_error(arg: &str, (i, e): (usize, Error)) -> PyErr {
    value_error(arg, Some(i), e)
}

/// A failed kernel over the rows of `arg`: with the index for a batch, without it when
/// the caller passed a single row (`marshal::In::single`), where `quat[0]` would
/// suggest a batch that was never given.
pub fn kernel_error(arg: &str, single: bool, (i, e): (usize, Error)) -> PyErr {
    value_error(arg, (!single).then_some(i), e)
}

/// `SequenceError` for the Euler sequence `seq`, quoting it.
pub fn sequence_error(e: SequenceError, seq: &str) -> PyErr {
    new_err(class(&Error::BadSequence(e)), format!("seq: {}", sequence_message(&e, Some(seq))))
}

/// The array handed over is not what the façade promised (a bug in `python/rotkit`
/// or a direct call into `_rotkit`).
pub fn bad_array(arg: &str, expected: &str) -> PyErr {
    PyTypeError::new_err(format!("{arg} must be {expected}"))
}
