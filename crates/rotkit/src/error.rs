//! The errors of the core: one variant per kind of bad input, carrying its data.
//!
//! The messages ([`Display`](core::fmt::Display)) are the core's own, in terms of the
//! Rust API. The Python bindings never show them: they map each variant, once, to an
//! exception whose message names the Python argument (`crates/rotkit-python/src/errors.rs`).

use thiserror::Error;

/// Everything that can go wrong in rotkit.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A quaternion, complex number or vector of norm 0 where a direction is needed.
    #[error("{what} has zero norm")]
    ZeroNorm {
        /// What had zero norm (`"quaternion"`, `"axis"`, ...).
        what: &'static str,
    },
    /// NaN or infinity where a finite number is needed.
    #[error("{what} is not finite (NaN or infinite)")]
    NonFinite {
        /// What was not finite (`"quaternion"`, `"vector"`, `"angle"`, ...).
        what: &'static str,
    },
    /// A matrix with determinant ≤ 0 (a reflection, or singular) given as a rotation.
    #[error("matrix is not a rotation: its determinant {det:.6e} is not positive beyond rounding (a reflection or a singular matrix)")]
    NotARotation {
        /// The determinant.
        det: f64,
    },
    /// A matrix given as a rigid motion that is not one (its last row is not
    /// `(0, 0, 0, 1)`, or `(0, 0, 1)` in the plane).
    #[error("not a rigid motion: {what}")]
    NotRigid {
        /// What is wrong.
        what: &'static str,
    },
    /// A matrix too far from orthogonal for the operation (or too ill-conditioned to
    /// project in this precision).
    #[error("matrix is not orthogonal: |MᵀM − I| = {residual:.3e} exceeds {tol:.1e}")]
    NotOrthogonal {
        /// The largest entry of `MᵀM − I`.
        residual: f64,
        /// The tolerance it exceeds.
        tol: f64,
    },
    /// Consecutive Davenport axes that are not orthogonal.
    #[error("consecutive axes {first} and {second} are not orthogonal")]
    AxesNotOrthogonal {
        /// The first of the two axes (0, 1).
        first: usize,
        /// The second (1, 2).
        second: usize,
    },
    /// A string that is not an Euler sequence.
    #[error("invalid Euler sequence: {0}")]
    BadSequence(SequenceError),
    /// A result too large for the precision (the inverse of a quaternion of norm
    /// 1e-20 in float32, a vector near the float maximum turned).
    #[error("{what} overflows this precision")]
    Overflow {
        /// What overflowed.
        what: &'static str,
    },
    /// Inputs of different lengths that must match.
    #[error("{what}: expected {expected}, got {got}")]
    LengthMismatch {
        /// What was counted (`"weights per rotation"`, ...).
        what: &'static str,
        /// The length needed.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// Fewer items than the operation needs.
    #[error("{what}: at least {min} needed, got {got}")]
    TooFew {
        /// What was counted (`"rotations"`, `"vector pairs"`, ...).
        what: &'static str,
        /// The least number that works.
        min: usize,
        /// The number given.
        got: usize,
    },
    /// A weight that is negative, NaN, or infinite where that is not allowed, or weights
    /// that sum to zero.
    #[error("bad weights: {0}")]
    BadWeights(WeightError),
    /// A result that the data do not determine (the mean of two rotations π apart, the
    /// alignment of parallel vectors).
    #[error("{what} is not unique for these inputs")]
    NotUnique {
        /// What is not unique (`"mean"`, `"alignment"`).
        what: &'static str,
    },
    /// Keyframe times that are not finite or not strictly increasing.
    #[error("bad times: {0}")]
    BadTimes(TimesError),
    /// An interpolation time outside the keyframes' range.
    #[error("time {t} is outside [{first}, {last}]")]
    OutOfRange {
        /// The time asked for.
        t: f64,
        /// The first keyframe time.
        first: f64,
        /// The last keyframe time.
        last: f64,
    },
    /// An option value outside its set (a derivative order other than 0, 1 or 2, a
    /// thread count of 0).
    #[error("{what} must be {expected}; got {got}")]
    BadOption {
        /// The option.
        what: &'static str,
        /// Its allowed values.
        expected: &'static str,
        /// The value given.
        got: i64,
    },
    /// A quantity that the inputs do not define (a sensitivity matrix with an infinite
    /// weight).
    #[error("{what} is not defined for these inputs")]
    Undefined {
        /// What is not defined.
        what: &'static str,
    },
    /// An argument outside the domain of a function.
    #[error("{what}")]
    Domain {
        /// The domain that was left, stated as a condition (`"y >= 0"`).
        what: &'static str,
    },
    /// Something this build or CPU cannot do (a SIMD backend it lacks).
    #[error("{what} is not supported here")]
    Unsupported {
        /// What is not supported.
        what: &'static str,
    },
}

/// Why a string is not an Euler sequence.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum SequenceError {
    /// Not 1 to 3 letters.
    #[error("expected 1 to 3 axes, got {0} characters")]
    Length(usize),
    /// A letter that is not one of `xyz`/`XYZ`, or upper and lower case mixed.
    #[error("letters must be all of xyz (extrinsic) or all of XYZ (intrinsic)")]
    Letters,
    /// The same axis twice in a row (`"XXY"`).
    #[error("consecutive axes repeat")]
    Repeated,
    /// A conversion to angles of a sequence with fewer than 3 axes.
    #[error("converting to angles needs 3 axes, the sequence has {0}")]
    NotThreeAxes(usize),
    /// A number of angles that does not match the sequence.
    #[error("the sequence has {axes} axes, got {angles} angles")]
    AngleCount {
        /// Axes of the sequence.
        axes: usize,
        /// Angles given.
        angles: usize,
    },
}

/// What is wrong with a set of weights.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[non_exhaustive]
pub enum WeightError {
    /// `weights[index]` is negative or NaN.
    #[error("weights[{index}] = {value} is negative or NaN")]
    Negative {
        /// Its index.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// `weights[index]` is infinite where only finite weights are allowed.
    #[error("weights[{index}] = {value} is not finite")]
    NonFinite {
        /// Its index.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// More than one infinite weight.
    #[error("at most one weight may be infinite")]
    TwoInfinite,
    /// Every weight is zero.
    #[error("the weights are all zero")]
    AllZero,
}

/// What is wrong with a set of keyframe times.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[non_exhaustive]
pub enum TimesError {
    /// `times[index]` is NaN or infinite.
    #[error("times[{index}] = {value} is not finite")]
    NonFinite {
        /// Its index.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// `times[index]` does not exceed `times[index − 1]`.
    #[error("times[{index}] = {value} does not exceed times[{}] = {previous}", index - 1)]
    NotIncreasing {
        /// Its index.
        index: usize,
        /// Its value.
        value: f64,
        /// The value before it.
        previous: f64,
    },
}

impl From<SequenceError> for Error {
    fn from(e: SequenceError) -> Self {
        Error::BadSequence(e)
    }
}
impl From<WeightError> for Error {
    fn from(e: WeightError) -> Self {
        Error::BadWeights(e)
    }
}
impl From<TimesError> for Error {
    fn from(e: TimesError) -> Self {
        Error::BadTimes(e)
    }
}

/// `Result` with rotkit's [`Error`](enum@Error).
pub type Result<T> = core::result::Result<T, Error>;
