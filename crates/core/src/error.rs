//! The error type of `imoabc-core`: no panic crosses the API.

/// An error raised by a problem's own evaluation code (for example a Python objective
/// that raised): carried unchanged to the caller.
pub type ProblemError = Box<dyn std::error::Error + Send + Sync + 'static>;

/// Everything that can go wrong when configuring or running an optimizer.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A configuration parameter is out of its valid range (zero colony, NaN rate, ...).
    #[error("invalid configuration: {0}")]
    InvalidConfig(String),
    /// The problem is malformed (zero dimension, NaN or inverted bounds, ...).
    #[error("invalid problem: {0}")]
    InvalidProblem(String),
    /// The problem's evaluation failed; the original error is kept as the source.
    #[error("evaluation failed: {0}")]
    Evaluation(#[source] ProblemError),
}

/// `Result` with [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
