//! Why the viewer could not do something; shown in its panel, or, for `--frames` runs and the
//! browser page, returned to the caller.

use crate::gpu::GpuError;
use crate::render::RenderError;
use crate::scene::SceneError;
use thiserror::Error;

/// A failure of the viewer.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum AppError {
    /// A flag or page option out of range.
    #[error("{option}: {problem}")]
    Option {
        /// The option's name.
        option: &'static str,
        /// What is wrong with its value.
        problem: String,
    },
    /// The page's options are not valid JSON for the viewer.
    #[error("bad viewer options: {0}")]
    OptionsJson(String),
    /// The renderer failed.
    #[error(transparent)]
    Render(#[from] RenderError),
    /// The GPU layer failed (the error view).
    #[error(transparent)]
    Gpu(#[from] GpuError),
    /// A scene did not load.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// A file could not be read (a drop, a picked file).
    #[error("cannot read {name}: {cause}")]
    Read {
        /// The file.
        name: String,
        /// Why.
        cause: String,
    },
    /// A screenshot could not be cut or written.
    #[error("screenshot: {0}")]
    Screenshot(String),
    /// The viewer could not start (no scene, no renderer); the message it showed.
    #[error("{0}")]
    Start(String),
    /// eframe gave the viewer no wgpu device.
    #[error("eframe started without a wgpu device")]
    NoDevice,
}
