//! Why the renderer could not do what was asked.

use crate::gpu::GpuError;
use thiserror::Error;

/// A failure of the renderer.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum RenderError {
    /// The GPU layer failed (a shader, a binding, wgpu's validation, readback).
    #[error(transparent)]
    Gpu(#[from] GpuError),
    /// An image size outside what the device and the renderer take.
    #[error("image size {width}x{height} is not within 1x1 to {max}x{max}")]
    Size {
        /// Asked width.
        width: u32,
        /// Asked height.
        height: u32,
        /// The largest side.
        max: u32,
    },
    /// A buffer the request needs is larger than the device binds.
    #[error("{what} would take {bytes} bytes; this device binds at most {limit} in one buffer")]
    Budget {
        /// Which buffer.
        what: &'static str,
        /// What it needs.
        bytes: u64,
        /// The device's limit.
        limit: u64,
    },
    /// More point lights than the shaders hold.
    #[error("the scene has {count} lights; the renderer takes at most {max}")]
    TooManyLights {
        /// Asked.
        count: usize,
        /// `MAX_LIGHTS`.
        max: usize,
    },
    /// A material list of another length than the scene's.
    #[error("set_materials needs as many materials as the scene has ({expected}), got {got}")]
    MaterialCount {
        /// The scene's.
        expected: usize,
        /// Given.
        got: usize,
    },
    /// A reflector subdivision edge that is not a positive length.
    #[error("reflector edge must be positive, got {0}")]
    ReflectorEdge(f32),
    /// More contact-refinement levels than a scene may ask for.
    #[error("contact levels must be at most {max}, got {got}")]
    ContactLevels {
        /// Asked.
        got: u32,
        /// The most allowed (`scene::file::MAX_CONTACT_LEVELS`).
        max: u32,
    },
    /// A pixel outside the image.
    #[error("pixel ({x}, {y}) is outside the {width}x{height} image")]
    Pixel {
        /// Asked column.
        x: u32,
        /// Asked row.
        y: u32,
        /// Image width.
        width: u32,
        /// Image height.
        height: u32,
    },
    /// The scene (or a change to it) is not one the renderer can draw.
    #[error(transparent)]
    Scene(#[from] crate::scene::SceneError),
    /// One of the embedded tables does not load.
    #[error("embedded table: {0}")]
    Table(String),
}
