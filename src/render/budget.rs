//! What a request costs on the GPU, checked against the device's limits before anything is
//! allocated, so that a too-large image or scene is an error with the numbers in it rather
//! than an allocation failure (or a wgpu validation error) halfway through.

use super::gpu_scene::RADIANCE_STRIDE;
use super::RenderError;

/// Largest image side the renderer accepts.
pub const MAX_SIZE: u32 = 8192;
/// Bytes per pixel of the largest per-pixel storage buffer: the reference's two `vec4f` (its
/// sum, and the unshadowed sum of the SG modes' visibility ratio); the receiver passes' is one.
const PIXEL_SUM_BYTES: u64 = 32;

/// Checks an image of `width` × `height` and `reflectors` reflector triangles against
/// `limits`: the texture size, and every storage buffer against the largest binding.
pub fn check(limits: &wgpu::Limits, width: u32, height: u32, reflectors: u64) -> Result<(), RenderError> {
    let max = limits.max_texture_dimension_2d.min(MAX_SIZE);
    if width == 0 || height == 0 || width > max || height > max {
        return Err(RenderError::Size { width, height, max });
    }
    let binding = limits.max_storage_buffer_binding_size.min(limits.max_buffer_size);
    let pixels = width as u64 * height as u64;
    let need = |what: &'static str, bytes: u64| {
        if bytes > binding {
            Err(RenderError::Budget { what, bytes, limit: binding })
        } else {
            Ok(())
        }
    };
    need("the per-pixel sums (32 bytes a pixel)", pixels * PIXEL_SUM_BYTES)?;
    // A record per triangle and per cluster of the hierarchy (2N − 1).
    need("the reflectors' radiance (288 bytes a triangle, with the hierarchy's)", reflectors * 2 * RADIANCE_STRIDE)
}
