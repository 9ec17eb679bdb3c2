//! One error type for the whole core: every message says what was wrong and what is allowed.

use std::fmt;

/// Why a request was refused. The message is meant for a person and names the limit.
#[derive(Debug, Clone, PartialEq, Eq)]
///
/// # Example
/// ```
/// let e = ldsample::points("sobol", 4, 0, "none", None, &ldsample::Params::new()).unwrap_err();
/// assert!(e.message().contains("d must be >= 1"));
/// ```
pub enum Error {
    /// A parameter value outside what the generator accepts.
    InvalidArgument(String),
    /// A name (generator, randomization, parameter) that is not known.
    UnknownName(String),
    /// The output would not fit in memory, or an index would overflow.
    TooLarge(String),
    /// A construction that could not finish (e.g. dart throwing ran out of attempts).
    Failed(String),
    /// The call was interrupted (Ctrl-C) before it finished.
    Interrupted(String),
}

impl Error {
    /// An invalid argument.
    pub fn invalid(msg: impl Into<String>) -> Self {
        Error::InvalidArgument(msg.into())
    }
    /// An unknown name.
    pub fn unknown(msg: impl Into<String>) -> Self {
        Error::UnknownName(msg.into())
    }
    /// A request too large for memory or for the index range.
    pub fn too_large(msg: impl Into<String>) -> Self {
        Error::TooLarge(msg.into())
    }
    /// A construction that could not finish.
    pub fn failed(msg: impl Into<String>) -> Self {
        Error::Failed(msg.into())
    }
    /// The bare message, without the kind.
    pub fn message(&self) -> &str {
        match self {
            Error::InvalidArgument(m) | Error::UnknownName(m) | Error::TooLarge(m) | Error::Failed(m) | Error::Interrupted(m) => m,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message())
    }
}

impl std::error::Error for Error {}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, Error>;
