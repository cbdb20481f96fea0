//! The error type of the plotting module.
//!
//! Every variant carries the path or input it concerns, so a failure in a
//! long batch run can be traced without extra context.

use std::fmt;
use std::io;
use std::path::PathBuf;

/// Errors from writing figures or from malformed plot input.
#[derive(Debug)]
pub enum PlotError {
    /// The directory that should contain `path` does not exist.
    MissingDirectory {
        /// The file that was to be written.
        path: PathBuf,
        /// The directory that should hold it (`.` for a bare file name).
        dir: PathBuf,
    },
    /// `path` does not name a file (e.g. it is empty or ends in `..`).
    InvalidPath {
        /// The path as given.
        path: PathBuf,
    },
    /// PNG encoding failed before anything was written.
    Encode {
        /// The file that was to be written.
        path: PathBuf,
        /// The encoder's error.
        source: image::ImageError,
    },
    /// A filesystem operation failed; `action` says which step.
    Io {
        /// The file being written (the final path, not the temporary one).
        path: PathBuf,
        /// The step that failed, e.g. `"renaming temporary file"`.
        action: &'static str,
        /// The operating system's error.
        source: io::Error,
    },
    /// Input data are inconsistent, e.g. a grid whose length is not w*h.
    InvalidInput(String),
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlotError::MissingDirectory { path, dir } => {
                write!(f, "cannot write {}: directory {} does not exist", path.display(), dir.display())
            }
            PlotError::InvalidPath { path } => {
                write!(f, "cannot write {}: not a file path", path.display())
            }
            PlotError::Encode { path, source } => {
                write!(f, "cannot encode PNG for {}: {source}", path.display())
            }
            PlotError::Io { path, action, source } => {
                write!(f, "cannot write {}: {action}: {source}", path.display())
            }
            PlotError::InvalidInput(msg) => write!(f, "invalid plot input: {msg}"),
        }
    }
}

impl std::error::Error for PlotError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            PlotError::Encode { source, .. } => Some(source),
            PlotError::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}
