//! The one error type of the core, and its `Result` alias.
//!
//! Every message names the key, the value and the rule, so the CLI and the Python
//! package can show it unchanged.

/// Everything that can go wrong in the core.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// An input value breaks a rule: `laminate.thickness must be > 0, got -0.1`.
    #[error("{key} must be {rule}, got {value}")]
    Invalid {
        /// Dotted name of the offending input.
        key: String,
        /// The value as given.
        value: String,
        /// The rule it breaks.
        rule: String,
    },
    /// A layup code that cannot be parsed.
    #[error("layup code \"{code}\": {message} at character {position}")]
    Layup {
        /// The code as given.
        code: String,
        /// 1-based character position of the problem.
        position: usize,
        /// What is wrong there.
        message: String,
    },
    /// The structure has rigid-body (zero-frequency) modes that carry normal displacement.
    #[error("structure is unconstrained: {count} zero-frequency modes; add boundary conditions")]
    Unconstrained {
        /// How many zero-frequency modes were found.
        count: usize,
    },
    /// The eigen-solver did not deliver what was asked.
    #[error(
        "eigen-solver did not converge: {converged} of {requested} eigenpairs, largest relative residual {residual:.3e}"
    )]
    EigenNotConverged {
        /// Pairs requested.
        requested: usize,
        /// Pairs that met the tolerance.
        converged: usize,
        /// Largest relative residual ‖Kφ − ω²Mφ‖ / ‖Kφ‖ seen.
        residual: f64,
    },
    /// A factorization or dense decomposition failed.
    #[error("linear algebra failed in {context}: {message}")]
    LinearAlgebra {
        /// Which step failed.
        context: String,
        /// The solver's message.
        message: String,
    },
    /// The problem would need more memory than allowed.
    #[error("problem too large: {message}")]
    TooLarge {
        /// The estimate and the limit.
        message: String,
    },
}

/// The core's result alias.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Shorthand for [`Error::Invalid`].
    pub fn invalid(
        key: impl Into<String>,
        value: impl std::fmt::Display,
        rule: impl Into<String>,
    ) -> Self {
        Error::Invalid {
            key: key.into(),
            value: value.to_string(),
            rule: rule.into(),
        }
    }
    /// Shorthand for [`Error::LinearAlgebra`].
    pub fn linalg(context: impl Into<String>, message: impl std::fmt::Debug) -> Self {
        Error::LinearAlgebra {
            context: context.into(),
            message: format!("{message:?}"),
        }
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(key: &str, value: f64) -> Result<f64> {
    if !value.is_finite() {
        return Err(Error::invalid(key, value, "finite"));
    }
    if value <= 0.0 {
        return Err(Error::invalid(key, value, "> 0"));
    }
    Ok(value)
}

/// Checks that `value` is finite.
pub fn finite(key: &str, value: f64) -> Result<f64> {
    if !value.is_finite() {
        return Err(Error::invalid(key, value, "finite"));
    }
    Ok(value)
}
