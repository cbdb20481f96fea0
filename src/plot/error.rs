//! The error type of the plotting module.
//!
//! Every variant carries the path or input it concerns, so a failure in a
//! long batch run can be traced without extra context.

use std::fmt;
use std::path::PathBuf;

/// Errors from writing figures or from malformed plot input.
#[derive(Debug)]
pub enum PlotError {
    /// The file could not be written (a missing directory, a full disk, …).
    Write(crate::files::WriteError),
    /// PNG encoding failed before anything was written.
    Encode {
        /// The file that was to be written.
        path: PathBuf,
        /// The encoder's error.
        source: image::ImageError,
    },
    /// Input data are inconsistent, e.g. a grid whose length is not w*h.
    InvalidInput(String),
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlotError::Write(e) => write!(f, "{e}"),
            PlotError::Encode { path, source } => {
                write!(f, "cannot encode PNG for {}: {source}", path.display())
            }
            PlotError::InvalidInput(msg) => write!(f, "invalid plot input: {msg}"),
        }
    }
}

impl std::error::Error for PlotError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            PlotError::Encode { source, .. } => Some(source),
            PlotError::Write(e) => Some(e),
            _ => None,
        }
    }
}

impl From<crate::files::WriteError> for PlotError {
    fn from(e: crate::files::WriteError) -> PlotError {
        PlotError::Write(e)
    }
}
