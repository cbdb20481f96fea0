//! The G-buffer of all receivers (`wgsl/gbuffer.wgsl`): world position and material index,
//! and the shading normal, read by later passes through the derived set.

use super::mesh_pipeline;
use crate::gpu::bind::{SetGroups, SetLayouts, Shader};
use crate::gpu::shader::ShaderSpec;
use crate::gpu::GpuError;
use crate::render::gpu_scene::GpuScene;
use crate::render::targets::{Targets, GBUFFER_FORMAT};

/// The G-buffer pass's shader.
pub const SHADER: ShaderSpec = ShaderSpec::new("gbuffer");

/// The G-buffer pass.
#[derive(Debug)]
pub struct GBufferPass {
    shader: Shader,
    pipeline: wgpu::RenderPipeline,
}

impl GBufferPass {
    /// The pipeline.
    pub fn new(device: &wgpu::Device, sets: &SetLayouts) -> Result<GBufferPass, GpuError> {
        let shader = Shader::new(device, &SHADER, sets, &[])?;
        let targets = [Some(GBUFFER_FORMAT.into()), Some(GBUFFER_FORMAT.into())];
        let attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Uint32];
        let pipeline = mesh_pipeline(device, &shader, &attributes, &targets, Default::default());
        Ok(GBufferPass { shader, pipeline })
    }

    /// Draws every mesh; background keeps position `w = -1`.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        sets: &SetGroups<'_>,
        targets: &Targets,
        scene: &GpuScene,
    ) {
        let clear = |c: wgpu::Color| wgpu::Operations { load: wgpu::LoadOp::Clear(c), store: wgpu::StoreOp::Store };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("gbuffer"),
            color_attachments: &[
                Some(wgpu::RenderPassColorAttachment {
                    view: &targets.position.view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: clear(wgpu::Color { r: 0.0, g: 0.0, b: 0.0, a: -1.0 }),
                }),
                Some(wgpu::RenderPassColorAttachment {
                    view: &targets.normal.view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: clear(wgpu::Color::TRANSPARENT),
                }),
            ],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &targets.depth.view,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                stencil_ops: None,
            }),
            ..Default::default()
        });
        pass.set_pipeline(&self.pipeline);
        self.shader.bind(&mut pass, sets, None, &[]);
        pass.set_vertex_buffer(0, scene.vertices.slice(..));
        pass.draw(0..scene.vertex_count, 0..1);
    }
}
