//! The compose pass (`wgsl/compose.wgsl`): direct lighting plus the interreflection — the
//! receiver passes' sum, or the reference's running mean — into the linear HDR target.

use super::{fullscreen_pass, fullscreen_pipeline};
use crate::gpu::bind::{SetGroups, SetLayouts, Shader};
use crate::gpu::shader::ShaderSpec;
use crate::gpu::GpuError;
use crate::render::targets::{Targets, HDR_FORMAT};

/// The compose pass's shader.
pub const SHADER: ShaderSpec = ShaderSpec::with("compose", &[("MAX_POLY_VERTS", "3u")]);

/// The compose pass.
#[derive(Debug)]
pub struct ComposePass {
    shader: Shader,
    pipeline: wgpu::RenderPipeline,
    own: Option<wgpu::BindGroup>,
}

impl ComposePass {
    /// The pipeline.
    pub fn new(device: &wgpu::Device, sets: &SetLayouts) -> Result<ComposePass, GpuError> {
        let shader = Shader::new(device, &SHADER, sets, &[])?;
        let pipeline = fullscreen_pipeline(device, &shader, HDR_FORMAT.into());
        Ok(ComposePass { shader, pipeline, own: None })
    }

    /// Binds the two sums it reads.
    pub fn rebind(
        &mut self,
        device: &wgpu::Device,
        indirect_sum: &wgpu::Buffer,
        reference_sum: &wgpu::Buffer,
    ) -> Result<(), GpuError> {
        self.own = Some(self.shader.own()?.bind(
            device,
            &[("indirect_sum", indirect_sum.as_entire_binding()), ("reference_sum", reference_sum.as_entire_binding())],
        )?);
        Ok(())
    }

    /// Writes the HDR target.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        sets: &SetGroups<'_>,
        targets: &Targets,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        let mut pass = fullscreen_pass(encoder, "compose", &targets.hdr.view, timestamps);
        pass.set_pipeline(&self.pipeline);
        self.shader.bind(&mut pass, sets, self.own.as_ref(), &[]);
        pass.draw(0..3, 0..1);
    }
}
