//! Reading the renderer's images and buffers back to the host, waiting for the GPU: the
//! command line, the tests and the native viewer. Native only: the browser cannot block on
//! the GPU, and the viewer there shows textures without reading them back.

use super::gpu_scene::GpuRadiance;
use super::mirror::radiance::Radiance;
use super::output::HdrImage;
use super::{RenderError, Renderer, TileCut, CULL_TILE};
use crate::gpu::context::read_buffer;
use crate::gpu::errors::{checked, ErrorLog};
use crate::gpu::GpuError;

/// The rows of `texture` (`texel` bytes per pixel), without the copy's row padding.
fn read_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    texel: u32,
) -> Result<Vec<u8>, GpuError> {
    let (width, height) = (texture.width(), texture.height());
    checked(device, &ErrorLog::default(), || {
        let row = width * texel;
        let padded = row.div_ceil(256) * 256;
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: padded as u64 * height as u64,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut encoder = device.create_command_encoder(&Default::default());
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded),
                    rows_per_image: Some(height),
                },
            },
            wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        );
        queue.submit([encoder.finish()]);
        let bytes = read_buffer(device, &buffer)?;
        let mut out = Vec::with_capacity((row * height) as usize);
        for y in 0..height as usize {
            out.extend_from_slice(&bytes[y * padded as usize..y * padded as usize + row as usize]);
        }
        Ok(out)
    })
}

/// An `Rgba32Float` texture as linear RGB.
pub fn read_hdr_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
) -> Result<HdrImage, GpuError> {
    let bytes = read_texture(device, queue, texture, 16)?;
    let rgb = bytemuck::cast_slice::<u8, f32>(&bytes).chunks_exact(4).map(|p| [p[0], p[1], p[2]]).collect();
    Ok(HdrImage { width: texture.width(), height: texture.height(), rgb })
}

/// A copy of `buffer` (which needs `COPY_SRC`).
fn read_whole(device: &wgpu::Device, queue: &wgpu::Queue, buffer: &wgpu::Buffer) -> Result<Vec<u8>, GpuError> {
    checked(device, &ErrorLog::default(), || {
        let copy = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: buffer.size(),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut encoder = device.create_command_encoder(&Default::default());
        encoder.copy_buffer_to_buffer(buffer, 0, &copy, 0, buffer.size());
        queue.submit([encoder.finish()]);
        read_buffer(device, &copy)
    })
}

impl Renderer {
    /// The linear HDR image, row-major RGB.
    pub fn read_hdr(&self) -> Result<HdrImage, RenderError> {
        Ok(read_hdr_texture(&self.res.device, &self.res.queue, &self.res.targets.hdr.texture)?)
    }

    /// The display image (exposure, ACES, sRGB).
    pub fn read_ldr(&self) -> Result<image::RgbaImage, RenderError> {
        let (w, h) = self.size();
        let bytes = read_texture(&self.res.device, &self.res.queue, &self.res.targets.ldr.texture, 4)?;
        image::RgbaImage::from_raw(w, h, bytes)
            .ok_or_else(|| GpuError::Readback("the display image has the wrong size".into()).into())
    }

    /// The G-buffer at pixel `(x, y)` (positions in GPU units, see
    /// [`Renderer::gpu_units_scene`]), or `None` for background.
    pub fn read_gbuffer_pixel(&self, x: u32, y: u32) -> Result<Option<GBufferPixel>, RenderError> {
        let (width, height) = self.size();
        if x >= width || y >= height {
            return Err(RenderError::Pixel { x, y, width, height });
        }
        let rgba = |t: &wgpu::Texture| -> Result<Vec<[f32; 4]>, GpuError> {
            Ok(bytemuck::cast_slice::<u8, [f32; 4]>(&read_texture(&self.res.device, &self.res.queue, t, 16)?).to_vec())
        };
        let targets = &self.res.targets;
        let i = (y * width + x) as usize;
        let p = rgba(&targets.position.texture)?[i];
        if p[3] < 0.0 {
            return Ok(None);
        }
        let (n, a, f) =
            (rgba(&targets.normal.texture)?[i], rgba(&targets.albedo.texture)?[i], rgba(&targets.f0.texture)?[i]);
        let v = |a: [f32; 4]| glam::Vec3::new(a[0], a[1], a[2]);
        // The tangent's angle in the normal's frame, as surface.wgsl reads it.
        let normal = v(n).normalize();
        let (t1, t2) = crate::math::frame::basis(normal.as_dvec3());
        let (c, s) = ((n[3] as f64).cos(), (n[3] as f64).sin());
        Ok(Some(GBufferPixel {
            position: v(p),
            material: p[3] as usize,
            normal: v(n),
            albedo: v(a),
            alpha: a[3],
            f0: v(f),
            alpha_t: f[3],
            tangent: (t1 * c + t2 * s).as_vec3(),
        }))
    }

    /// Every reflector's outgoing radiance as the radiance pass left it.
    pub fn read_radiance(&self) -> Result<Vec<Radiance>, RenderError> {
        let bytes = read_whole(&self.res.device, &self.res.queue, &self.res.gpu_scene.radiance)?;
        let records: &[GpuRadiance] = bytemuck::cast_slice(&bytes);
        Ok(records.iter().take(self.reflector_count() as usize).map(Radiance::from_gpu).collect())
    }

    /// Per tile, after a culled frame, what its cut holds ([`TileCut`]) and the pixels it
    /// covers: Σ count × pixels is the frame's pixel-entry evaluations.
    pub fn read_tile_cuts(&self) -> Result<Vec<(TileCut, u32)>, RenderError> {
        let tiles = &self.res.tiles;
        let bytes = read_whole(&self.res.device, &self.res.queue, &tiles.cuts)?;
        let (w, h) = self.size();
        Ok(bytemuck::cast_slice::<u8, TileCut>(&bytes)
            .iter()
            .take(tiles.count() as usize)
            .enumerate()
            .map(|(i, &c)| {
                let (tx, ty) = (i as u32 % tiles.across, i as u32 / tiles.across);
                let pw = (w - tx * CULL_TILE).min(CULL_TILE);
                let ph = (h - ty * CULL_TILE).min(CULL_TILE);
                (c, pw * ph)
            })
            .collect())
    }

    /// Per tile, after a culled frame, its list's length and the pixels it covers.
    pub fn read_tile_counts(&self) -> Result<Vec<(u32, u32)>, RenderError> {
        Ok(self.read_tile_cuts()?.into_iter().map(|(c, px)| (c.count, px)).collect())
    }
}

/// One pixel of the G-buffer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GBufferPixel {
    /// World position.
    pub position: glam::Vec3,
    /// Material index.
    pub material: usize,
    /// Unit shading normal, facing the viewer.
    pub normal: glam::Vec3,
    /// Albedo, textures applied.
    pub albedo: glam::Vec3,
    /// GGX α, textures applied.
    pub alpha: f32,
    /// F0, textures applied.
    pub f0: glam::Vec3,
    /// GGX α along `tangent` (`alpha`: isotropic).
    pub alpha_t: f32,
    /// Unit anisotropy tangent, across the normal.
    pub tangent: glam::Vec3,
}
