//! Outgoing radiance of every reflector triangle (`wgsl/radiance.wgsl`, compute): a diffuse
//! part and one SG per light. Its f64 mirror is [`crate::render::mirror::radiance`].

use crate::gpu::bind::{SetGroups, SetLayouts, Shader};
use crate::gpu::shader::ShaderSpec;
use crate::gpu::GpuError;
use crate::render::gpu_scene::GpuScene;

/// The radiance pass's shader.
pub const SHADER: ShaderSpec = ShaderSpec::with("radiance", &[("MAX_POLY_VERTS", "3u")]);

/// The radiance pass.
#[derive(Debug)]
pub struct RadiancePass {
    shader: Shader,
    pipeline: wgpu::ComputePipeline,
    own: Option<wgpu::BindGroup>,
}

impl RadiancePass {
    /// The pipeline.
    pub fn new(device: &wgpu::Device, sets: &SetLayouts) -> Result<RadiancePass, GpuError> {
        let shader = Shader::new(device, &SHADER, sets, &[])?;
        let pipeline = shader.compute_pipeline(device, "main");
        Ok(RadiancePass { shader, pipeline, own: None })
    }

    /// Binds the scene's radiance buffer as the output (after the reflectors changed).
    pub fn rebind(&mut self, device: &wgpu::Device, scene: &GpuScene) -> Result<(), GpuError> {
        self.own = Some(self.shader.own()?.bind(device, &[("radiance", scene.radiance.as_entire_binding())])?);
        Ok(())
    }

    /// One invocation per reflector triangle.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        sets: &SetGroups<'_>,
        reflectors: u32,
    ) -> Result<(), GpuError> {
        let [x, _, _] = self.shader.workgroups("main", [reflectors, 1, 1])?;
        let mut pass = encoder
            .begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("radiance"), timestamp_writes: None });
        pass.set_pipeline(&self.pipeline);
        self.shader.bind(&mut pass, sets, self.own.as_ref(), &[]);
        pass.dispatch_workgroups(x, 1, 1);
        Ok(())
    }
}
