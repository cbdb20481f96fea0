//! The display transform (`wgsl/tonemap.wgsl`): exposure, ACES (Narkowicz 2015), sRGB, into
//! the 8-bit display target. An exposure change re-runs only this pass.

use super::{fullscreen_pass, fullscreen_pipeline};
use crate::gpu::bind::{SetGroups, SetLayouts, Shader};
use crate::gpu::shader::ShaderSpec;
use crate::gpu::GpuError;
use crate::render::targets::{Targets, LDR_FORMAT};

/// The display transform's shader.
pub const SHADER: ShaderSpec = ShaderSpec::new("tonemap");

/// The display transform and its exposure uniform.
#[derive(Debug)]
pub struct TonemapPass {
    shader: Shader,
    pipeline: wgpu::RenderPipeline,
    exposure: wgpu::Buffer,
    own: Option<wgpu::BindGroup>,
}

impl TonemapPass {
    /// The pipeline.
    pub fn new(device: &wgpu::Device, sets: &SetLayouts) -> Result<TonemapPass, GpuError> {
        let shader = Shader::new(device, &SHADER, sets, &[])?;
        let pipeline = fullscreen_pipeline(device, &shader, LDR_FORMAT.into());
        let exposure = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("exposure"),
            size: 16,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Ok(TonemapPass { shader, pipeline, exposure, own: None })
    }

    /// Binds the HDR target it reads.
    pub fn rebind(&mut self, device: &wgpu::Device, targets: &Targets) -> Result<(), GpuError> {
        self.own = Some(self.shader.own()?.bind(
            device,
            &[
                ("hdr", wgpu::BindingResource::TextureView(&targets.hdr.view)),
                ("exposure", self.exposure.as_entire_binding()),
            ],
        )?);
        Ok(())
    }

    /// Writes the exposure and the display target.
    pub fn encode(&self, queue: &wgpu::Queue, encoder: &mut wgpu::CommandEncoder, targets: &Targets, exposure: f32) {
        queue.write_buffer(&self.exposure, 0, bytemuck::cast_slice(&[exposure, 0.0, 0.0, 0.0]));
        let mut pass = fullscreen_pass(encoder, "tonemap", &targets.ldr.view, None);
        pass.set_pipeline(&self.pipeline);
        self.shader.bind(&mut pass, &SetGroups::default(), self.own.as_ref(), &[]);
        pass.draw(0..3, 0..1);
    }
}
