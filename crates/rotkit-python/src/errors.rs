//! The one place where core errors become Python exceptions.
//!
//! Every [`rotkit::Error`] is a `ValueError`: the input had the right type but a
//! meaningless value. [`message`] writes each variant's text for a Python user, with
//! scipy's wording where scipy has one (its own tests match on it); the core's
//! messages speak of the Rust API and are never shown.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::PyErr;
use rotkit::error::{SequenceError, TimesError, WeightError};
use rotkit::Error;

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

/// `ValueError("<arg>[<index>]: <message>")`.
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
        _ => message(&e),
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
