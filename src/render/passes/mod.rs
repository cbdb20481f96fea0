//! The renderer's passes, one module each, in frame order. Each owns its pipeline, the
//! layout and bind group of its own bindings (group 3 of its WGSL entry) and whatever
//! resource only it writes; all of them read the shared sets ([`crate::gpu::bind`]) that
//! [`super::Renderer`] binds once per frame.
//!
//! | pass | WGSL entry | kind | writes |
//! |---|---|---|---|
//! | [`shadow`] | `shadow_depth.wgsl` | render (depth) | the cube shadow maps |
//! | [`radiance`] | `radiance.wgsl` | compute | each reflector triangle's outgoing radiance |
//! | [`cluster`] | `cluster_radiance.wgsl` | compute | each cluster's radiance, a level a dispatch |
//! | [`gbuffer`] | `gbuffer.wgsl`, `gbuffer_material.wgsl` | render | position, material, normal; albedo, α, F0 |
//! | [`cull`] | `cull.wgsl` | compute | per-tile cuts of the hierarchy: lists and error bounds |
//! | [`reference`](mod@reference) | `reference_accumulate.wgsl` | compute | Monte Carlo sums |
//! | [`receiver`] | `receiver.wgsl` | compute | the interreflection sum, a chunk of triangles a dispatch |
//! | [`compose`] | `compose.wgsl` | render | direct + indirect, linear HDR |
//! | [`tonemap`] | `tonemap.wgsl` | render | the 8-bit display image |

pub mod cluster;
pub mod compose;
pub mod cull;
pub mod gbuffer;
pub mod radiance;
pub mod ranges;
pub mod receiver;
pub mod reference;
pub mod shadow;
pub mod tonemap;

use super::gpu_scene::Vertex;
use super::targets::DEPTH_FORMAT;
use crate::gpu::bind::Shader;
use crate::gpu::shader::ShaderSpec;

/// Every shader the renderer builds: tests/wgsl_modules.rs validates each for WebGPU.
pub fn shaders() -> Vec<ShaderSpec> {
    let mut all = vec![
        shadow::SHADER,
        radiance::SHADER,
        cluster::SHADER,
        gbuffer::SHADER,
        gbuffer::MATERIAL_SHADER,
        cull::SHADER,
        reference::SHADER,
        compose::SHADER,
        tonemap::SHADER,
    ];
    all.extend(receiver::SHADERS);
    all.extend(receiver::ANISOTROPIC_SHADERS);
    all
}

/// How a mesh pipeline uses the depth buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum DepthTest {
    /// Nearest wins, and is written (the G-buffer's geometry, the shadow maps).
    Write,
    /// Only the fragment that won before (same depth) draws; nothing is written.
    Equal,
}

/// A pipeline drawing the scene's vertex buffer with a depth test (entry points `vs`, and `fs`
/// when there are colour `targets`): the G-buffer and the shadow maps.
pub(crate) fn mesh_pipeline(
    device: &wgpu::Device,
    shader: &Shader,
    attributes: &[wgpu::VertexAttribute],
    targets: &[Option<wgpu::ColorTargetState>],
    depth: DepthTest,
    bias: wgpu::DepthBiasState,
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(&shader.label),
        layout: Some(&shader.pipeline_layout),
        vertex: wgpu::VertexState {
            module: &shader.module,
            entry_point: Some("vs"),
            compilation_options: Default::default(),
            buffers: &[Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<Vertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes,
            })],
        },
        fragment: (!targets.is_empty()).then(|| wgpu::FragmentState {
            module: &shader.module,
            entry_point: Some("fs"),
            compilation_options: Default::default(),
            targets,
        }),
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(depth == DepthTest::Write),
            depth_compare: Some(match depth {
                DepthTest::Write => wgpu::CompareFunction::Less,
                DepthTest::Equal => wgpu::CompareFunction::Equal,
            }),
            stencil: Default::default(),
            bias,
        }),
        multisample: Default::default(),
        multiview_mask: None,
        cache: None,
    })
}

/// A pipeline shading every pixel once (`vs` of `wgsl/fullscreen.wgsl`, fragment entry `fs`)
/// into one colour target.
pub fn fullscreen_pipeline(
    device: &wgpu::Device,
    shader: &Shader,
    target: wgpu::ColorTargetState,
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(&shader.label),
        layout: Some(&shader.pipeline_layout),
        vertex: wgpu::VertexState {
            module: &shader.module,
            entry_point: Some("vs"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        fragment: Some(wgpu::FragmentState {
            module: &shader.module,
            entry_point: Some("fs"),
            compilation_options: Default::default(),
            targets: &[Some(target)],
        }),
        primitive: Default::default(),
        depth_stencil: None,
        multisample: Default::default(),
        multiview_mask: None,
        cache: None,
    })
}

/// A render pass into `view`, cleared to black: the start of every full-screen pass.
pub fn fullscreen_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    label: &str,
    view: &wgpu::TextureView,
    timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
) -> wgpu::RenderPass<'e> {
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations { load: wgpu::LoadOp::Clear(wgpu::Color::BLACK), store: wgpu::StoreOp::Store },
        })],
        timestamp_writes: timestamps,
        ..Default::default()
    })
}

/// A storage buffer of `size` bytes (at least 16: bindings may not be empty).
pub(crate) fn storage_buffer(device: &wgpu::Device, label: &str, size: u64, extra: wgpu::BufferUsages) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: size.max(16),
        usage: wgpu::BufferUsages::STORAGE | extra,
        mapped_at_creation: false,
    })
}
