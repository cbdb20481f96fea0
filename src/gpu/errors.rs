//! The GPU layer's errors, and wgpu's validation errors caught in error scopes.
//!
//! sgltc never installs an uncaptured-error handler: a device shared with a host
//! application (the viewer's, eframe's) keeps the host's. Instead every call that records
//! GPU work runs inside a validation error scope ([`checked`]). Natively the scope resolves
//! at once and its error is returned by that call. In the browser it resolves later, so the
//! error is kept in an [`ErrorLog`] and returned by the next checked call.

use super::shader::ShaderError;
use std::sync::{Arc, Mutex};
use thiserror::Error;

/// How to get the software adapter this project's tests run on.
pub const INSTALL_HINT: &str = "install a GPU driver or the software Vulkan adapter lavapipe \
(Debian/Ubuntu: apt-get install -y mesa-vulkan-drivers libvulkan1), or use OpenGL through \
llvmpipe with WGPU_BACKEND=gl (apt-get install -y libegl1 libgles2 libegl-mesa0)";

/// A failure of the GPU layer.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum GpuError {
    /// wgpu found no adapter.
    #[error("no GPU adapter found ({0}); {INSTALL_HINT}")]
    NoAdapter(String),
    /// The adapter refused a device.
    #[error("could not create a GPU device: {0}")]
    Device(String),
    /// Mapping a buffer for reading failed.
    #[error("could not read results back from the GPU: {0}")]
    Readback(String),
    /// The work does not fit this adapter or the shaders' fixed sizes.
    #[error("not supported on this adapter: {0}")]
    Unsupported(String),
    /// A WGSL module could not be composed or read.
    #[error(transparent)]
    Shader(#[from] ShaderError),
    /// Rust and WGSL disagree about a binding.
    #[error("{shader}: binding `{name}` {problem}")]
    Binding {
        /// The shader or set.
        shader: String,
        /// The binding's WGSL name.
        name: String,
        /// What is wrong, in words.
        problem: String,
    },
    /// wgpu rejected a call (caught by an error scope).
    #[error("GPU validation: {0}")]
    Validation(String),
}

/// Errors that error scopes reported after the call that opened them returned (the browser's
/// scopes resolve asynchronously). Cloning shares the log.
#[derive(Clone, Debug, Default)]
pub struct ErrorLog(Arc<Mutex<Vec<String>>>);

impl ErrorLog {
    /// The first error logged since the last call, if any.
    pub fn take(&self) -> Result<(), GpuError> {
        let mut v = self.0.lock().unwrap_or_else(|e| e.into_inner());
        let first = v.first().cloned();
        v.clear();
        first.map_or(Ok(()), |e| Err(GpuError::Validation(e)))
    }

    #[cfg(target_arch = "wasm32")]
    fn push(&self, e: String) {
        self.0.lock().unwrap_or_else(|e| e.into_inner()).push(e);
    }
}

/// Runs `work` inside a validation error scope of `device` and returns its result, or the
/// validation error it caused, or one that an earlier scope logged in `log`.
pub fn checked<T, E: From<GpuError>>(
    device: &wgpu::Device,
    log: &ErrorLog,
    work: impl FnOnce() -> Result<T, E>,
) -> Result<T, E> {
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let out = work();
    let popped = scope.pop();
    #[cfg(not(target_arch = "wasm32"))]
    if let Some(e) = pollster::block_on(popped) {
        return Err(GpuError::Validation(e.to_string()).into());
    }
    #[cfg(target_arch = "wasm32")]
    {
        let log = log.clone();
        wasm_bindgen_futures::spawn_local(async move {
            if let Some(e) = popped.await {
                log.push(e.to_string());
            }
        });
    }
    let out = out?;
    log.take()?;
    Ok(out)
}
