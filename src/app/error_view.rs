//! The error view on the GPU: the HDR images of two modes, copied out of the renderer, and
//! a pass that colour-maps `|a − b|` into a display texture. No readback, so the browser
//! (which cannot block on the GPU) shows it the same way as the native viewer.

use super::error::AppError;
use crate::gpu::bind::{SetGroups, SetLayouts, Shader};
use crate::gpu::shader::ShaderSpec;
use crate::gpu::Gpu;
use crate::plot::{colormap, Colormap};
use crate::render::passes::{fullscreen_pass, fullscreen_pipeline};
use crate::render::targets::{HDR_FORMAT, LDR_FORMAT};
use crate::render::Renderer;

/// Which of the two HDR copies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// The current mode.
    A,
    /// The reference mode.
    B,
}

/// Two HDR copies of the renderer's image and the pass that colour-maps their difference.
pub struct ErrorView {
    /// Image width in pixels; the renderer's images must have this size.
    pub width: u32,
    /// Image height in pixels; the renderer's images must have this size.
    pub height: u32,
    a: wgpu::Texture,
    b: wgpu::Texture,
    out: wgpu::Texture,
    /// View of the colour-mapped output (an `LDR_FORMAT` texture), which egui shows.
    pub out_view: wgpu::TextureView,
    params: wgpu::Buffer,
    bind: wgpu::BindGroup,
    shader: Shader,
    pipeline: wgpu::RenderPipeline,
}

/// The error view's shader.
pub const SHADER: ShaderSpec = ShaderSpec::new("error_view");

impl ErrorView {
    /// Creates the copies, the output and the pass for `width × height` images; `Err` if the shader does not build.
    pub fn new(gpu: &Gpu, width: u32, height: u32) -> Result<ErrorView, AppError> {
        let device = &gpu.device;
        let texture = |label, format, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let copy_in =
            wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST | wgpu::TextureUsages::COPY_SRC;
        let a = texture("error_a", HDR_FORMAT, copy_in);
        let b = texture("error_b", HDR_FORMAT, copy_in);
        let out = texture(
            "error_out",
            LDR_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
        );
        let lut = lut_texture(gpu);
        let params = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("error_params"),
            size: 16,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let sets = SetLayouts::new(device)?;
        let shader = Shader::new(device, &SHADER, &sets, &[])?;
        let view = |t: &wgpu::Texture| t.create_view(&Default::default());
        let (va, vb, vl) = (view(&a), view(&b), view(&lut));
        use wgpu::BindingResource as R;
        let bind = shader.own().and_then(|own| {
            own.bind(
                device,
                &[
                    ("image_a", R::TextureView(&va)),
                    ("image_b", R::TextureView(&vb)),
                    ("lut", R::TextureView(&vl)),
                    ("params", params.as_entire_binding()),
                ],
            )
        })?;
        let pipeline = fullscreen_pipeline(device, &shader, LDR_FORMAT.into());
        let out_view = view(&out);
        Ok(ErrorView { width, height, a, b, out, out_view, params, bind, shader, pipeline })
    }

    /// Copies the renderer's last HDR image into `slot`.
    pub fn capture(&self, gpu: &Gpu, renderer: &Renderer, slot: Slot) {
        let mut encoder =
            gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("error_copy") });
        encoder.copy_texture_to_texture(
            renderer.hdr_texture().as_image_copy(),
            self.slot(slot).as_image_copy(),
            wgpu::Extent3d { width: self.width, height: self.height, depth_or_array_layers: 1 },
        );
        gpu.queue.submit([encoder.finish()]);
    }

    /// Writes the colour-mapped error of the two slots into the output texture.
    pub fn draw(&self, gpu: &Gpu, scale: f32) {
        let inv = if scale.is_finite() && scale > 0.0 { 1.0 / scale } else { 1.0 };
        gpu.queue.write_buffer(&self.params, 0, bytemuck::cast_slice(&[inv, 0.0, 0.0, 0.0]));
        let mut encoder =
            gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("error_view") });
        {
            let mut pass = fullscreen_pass(&mut encoder, "error_view", &self.out_view, None);
            pass.set_pipeline(&self.pipeline);
            self.shader.bind(&mut pass, &SetGroups::default(), Some(&self.bind), &[]);
            pass.draw(0..3, 0..1);
        }
        gpu.queue.submit([encoder.finish()]);
    }

    fn slot(&self, slot: Slot) -> &wgpu::Texture {
        match slot {
            Slot::A => &self.a,
            Slot::B => &self.b,
        }
    }

    /// RMSE and relative RMSE (against B) of the two slots, read back: native only, where
    /// blocking on the GPU is allowed.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn rmse(&self, gpu: &Gpu) -> Result<(f64, f64), AppError> {
        use crate::render::readback::read_hdr_texture;
        let a = read_hdr_texture(&gpu.device, &gpu.queue, &self.a)?;
        let b = read_hdr_texture(&gpu.device, &gpu.queue, &self.b)?;
        Ok(crate::render::output::rmse(&a.rgb, &b.rgb))
    }

    /// The output texture (kept alive with the view).
    pub fn output(&self) -> &wgpu::Texture {
        &self.out
    }
}

/// The inferno map of `sgltc compare`, as a 256×1 texture of sRGB-encoded bytes.
fn lut_texture(gpu: &Gpu) -> wgpu::Texture {
    let bytes: Vec<u8> = (0..256)
        .flat_map(|i| {
            let [r, g, b] = colormap(Colormap::Inferno, i as f64 / 255.0);
            [r, g, b, 255]
        })
        .collect();
    let size = wgpu::Extent3d { width: 256, height: 1, depth_or_array_layers: 1 };
    let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("error_lut"),
        size,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    gpu.queue.write_texture(
        texture.as_image_copy(),
        &bytes,
        wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(256 * 4), rows_per_image: Some(1) },
        size,
    );
    texture
}
