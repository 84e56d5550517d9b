//! The one error type of the CLI: a one-line message (printed as
//! `error: <message>`, exit status 2) and, for failures of external tools,
//! their output, shown with `--verbose` only.

use std::fmt;

/// A failure the user can act on.
#[derive(Debug, Clone, PartialEq)]
pub struct CliError {
    /// One line naming the problem.
    pub message: String,
    /// Longer output (e.g. cargo's stderr), shown with `--verbose`.
    pub detail: Option<String>,
}

impl CliError {
    /// An error with this message (newlines are folded into spaces, so the
    /// message stays one line).
    pub fn new(message: impl Into<String>) -> CliError {
        let message: String = message.into();
        let message = if message.contains('\n') {
            message
                .lines()
                .map(str::trim)
                .filter(|l| !l.is_empty())
                .collect::<Vec<_>>()
                .join(" ")
        } else {
            message
        };
        CliError {
            message,
            detail: None,
        }
    }

    /// Attaches the long output shown with `--verbose`.
    pub fn with_detail(mut self, detail: impl Into<String>) -> CliError {
        self.detail = Some(detail.into());
        self
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl From<kinodyn_model::Error> for CliError {
    fn from(e: kinodyn_model::Error) -> CliError {
        CliError::new(e.to_string())
    }
}

/// Shorthand for the CLI's results.
pub type Result<T> = std::result::Result<T, CliError>;

/// `Err(CliError::new(format!(...)))`.
#[macro_export]
macro_rules! fail {
    ($($arg:tt)*) => {
        return Err($crate::error::CliError::new(format!($($arg)*)))
    };
}
