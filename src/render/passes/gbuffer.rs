//! The G-buffer of all receivers, in two draws over one depth buffer: `wgsl/gbuffer.wgsl`
//! writes world position and material index, and the shading normal; then
//! `wgsl/gbuffer_material.wgsl`, with an equal depth test, writes each pixel's albedo, α and
//! F0 with the textures sampled. Two draws because four f32 targets exceed WebGPU's 32 bytes
//! of colour attachments per sample. Later passes read them through the derived set.

use super::{mesh_pipeline, DepthTest};
use crate::gpu::bind::{SetGroups, SetLayouts, Shader};
use crate::gpu::shader::ShaderSpec;
use crate::gpu::GpuError;
use crate::render::gpu_scene::{GpuScene, Vertex};
use crate::render::targets::{Targets, GBUFFER_FORMAT};

/// The geometry draw's shader.
pub const SHADER: ShaderSpec = ShaderSpec::new("gbuffer");
/// The material draw's shader.
pub const MATERIAL_SHADER: ShaderSpec = ShaderSpec::new("gbuffer_material");

/// The G-buffer pass.
#[derive(Debug)]
pub struct GBufferPass {
    shader: Shader,
    pipeline: wgpu::RenderPipeline,
    material_shader: Shader,
    material_pipeline: wgpu::RenderPipeline,
    /// The material draw's own group: the material textures and their sampler.
    material_group: Option<wgpu::BindGroup>,
}

impl GBufferPass {
    /// The pipelines.
    pub fn new(device: &wgpu::Device, sets: &SetLayouts) -> Result<GBufferPass, GpuError> {
        let shader = Shader::new(device, &SHADER, sets, &[])?;
        let targets = [Some(GBUFFER_FORMAT.into()), Some(GBUFFER_FORMAT.into())];
        let attributes = Vertex::ATTRIBUTES;
        let pipeline = mesh_pipeline(device, &shader, &attributes, &targets, DepthTest::Write, Default::default());
        let material_shader = Shader::new(device, &MATERIAL_SHADER, sets, &[])?;
        let material_pipeline =
            mesh_pipeline(device, &material_shader, &attributes, &targets, DepthTest::Equal, Default::default());
        Ok(GBufferPass { shader, pipeline, material_shader, material_pipeline, material_group: None })
    }

    /// Binds the scene's material textures.
    pub fn rebind(&mut self, device: &wgpu::Device, scene: &GpuScene) -> Result<(), GpuError> {
        let t = &scene.material_textures;
        self.material_group = Some(self.material_shader.own()?.bind(
            device,
            &[
                ("material_textures", wgpu::BindingResource::TextureView(&t.view)),
                ("material_sampler", wgpu::BindingResource::Sampler(&t.sampler)),
            ],
        )?);
        Ok(())
    }

    /// Draws every mesh twice; background keeps position `w = -1`.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        sets: &SetGroups<'_>,
        targets: &Targets,
        scene: &GpuScene,
    ) {
        let attachment = |view, clear: wgpu::Color| {
            Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(clear), store: wgpu::StoreOp::Store },
            })
        };
        let background = wgpu::Color { r: 0.0, g: 0.0, b: 0.0, a: -1.0 };
        let draws = [
            (&self.pipeline, &self.shader, None, [&targets.position.view, &targets.normal.view], background),
            (
                &self.material_pipeline,
                &self.material_shader,
                self.material_group.as_ref(),
                [&targets.albedo.view, &targets.f0.view],
                wgpu::Color::TRANSPARENT,
            ),
        ];
        for (i, (pipeline, shader, own, views, clear)) in draws.into_iter().enumerate() {
            let depth_load = if i == 0 { wgpu::LoadOp::Clear(1.0) } else { wgpu::LoadOp::Load };
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some(if i == 0 { "gbuffer" } else { "gbuffer_material" }),
                color_attachments: &[attachment(views[0], clear), attachment(views[1], wgpu::Color::TRANSPARENT)],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &targets.depth.view,
                    depth_ops: Some(wgpu::Operations { load: depth_load, store: wgpu::StoreOp::Store }),
                    stencil_ops: None,
                }),
                ..Default::default()
            });
            pass.set_pipeline(pipeline);
            shader.bind(&mut pass, sets, own, &[]);
            pass.set_vertex_buffer(0, scene.vertices.slice(..));
            pass.draw(0..scene.vertex_count, 0..1);
        }
    }
}
