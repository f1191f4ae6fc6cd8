//! The errors of the core. The Python bindings map each variant to one exception in one place.

use thiserror::Error;

/// Everything that can go wrong in rotkit. Messages name what was expected and what came in.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// A quaternion or complex number of norm 0 where a unit one is needed.
    #[error("{what} has zero norm; expected a non-zero {what}")]
    ZeroNorm { what: &'static str },
    /// NaN or infinity where a finite number is needed.
    #[error("{what} has a non-finite component (NaN or inf); expected finite values")]
    NonFinite { what: &'static str },
    /// A matrix with determinant <= 0 given as a rotation.
    #[error("matrix is not a rotation: determinant {det:.6e} is not positive beyond rounding (a reflection or a singular matrix)")]
    NotProperRotation { det: f64 },
    /// A matrix too far from orthogonal for the operation.
    #[error("matrix is not orthogonal: |M^T M - I| = {residual:.3e} exceeds {tol:.1e}")]
    NotOrthogonal { residual: f64, tol: f64 },
    /// An Euler sequence that is not three letters of x, y, z, all upper or all lower case.
    #[error("{0}")]
    BadSequence(String),
    /// Anything else, with a ready message.
    #[error("{0}")]
    Invalid(String),
}

/// `Result` with rotkit's [`Error`].
pub type Result<T> = core::result::Result<T, Error>;
