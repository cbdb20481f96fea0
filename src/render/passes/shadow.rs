//! Cube shadow maps of the point lights: six depth layers per light, drawn from the light's
//! position (`wgsl/shadow_depth.wgsl`), read by `wgsl/shadow.wgsl` through the scene set.

use super::{mesh_pipeline, DepthTest};
use crate::gpu::bind::{SetGroups, SetLayouts, Shader};
use crate::gpu::shader::ShaderSpec;
use crate::gpu::GpuError;
use crate::render::gpu_scene::{GpuScene, Vertex, MAX_LIGHTS};
use crate::render::targets::DEPTH_FORMAT;

/// The shadow pass's shader.
pub const SHADER: ShaderSpec = ShaderSpec::new("shadow_depth");
/// Resolution of each cube-map face.
pub const SHADOW_RESOLUTION: u32 = 512;
/// Cube faces of all lights (`SHADOW_LAYERS` in `wgsl/scene_types.wgsl`).
pub const SHADOW_LAYERS: u32 = 6 * MAX_LIGHTS as u32;
/// Dynamic-offset stride of the per-face matrices.
const FACE_STRIDE: u64 = 256;

/// The shadow maps and the pass that draws them.
#[derive(Debug)]
pub struct ShadowPass {
    shader: Shader,
    pipeline: wgpu::RenderPipeline,
    /// Face matrices at [`FACE_STRIDE`], for the depth pass's dynamic offset.
    faces: wgpu::Buffer,
    own: wgpu::BindGroup,
    layers: Vec<wgpu::TextureView>,
    /// Every layer, as the scene set binds it (`shadow_maps`).
    pub array: wgpu::TextureView,
    /// The comparison sampler (`shadow_sampler`).
    pub sampler: wgpu::Sampler,
    /// Face matrices, packed (`shadow_matrices`).
    pub matrices: wgpu::Buffer,
}

impl ShadowPass {
    /// The depth texture, its views and the pipeline.
    pub fn new(device: &wgpu::Device, sets: &SetLayouts) -> Result<ShadowPass, GpuError> {
        let shader = Shader::new(device, &SHADER, sets, &["face"])?;
        let bias = wgpu::DepthBiasState { constant: 2, slope_scale: 2.0, clamp: 0.0 };
        let pipeline = mesh_pipeline(device, &shader, &Vertex::ATTRIBUTES[..1], &[], DepthTest::Write, bias);
        let uniform = |label, size| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        let faces = uniform("shadow_faces", FACE_STRIDE * SHADOW_LAYERS as u64);
        let matrices = uniform("shadow_matrices", 64 * SHADOW_LAYERS as u64);
        let own = shader.own()?.bind(device, &[("face", shader.own()?.dynamic_window("face", &faces))])?;
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("shadow_maps"),
            size: wgpu::Extent3d {
                width: SHADOW_RESOLUTION,
                height: SHADOW_RESOLUTION,
                depth_or_array_layers: SHADOW_LAYERS,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: DEPTH_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        });
        let layers = (0..SHADOW_LAYERS)
            .map(|layer| {
                texture.create_view(&wgpu::TextureViewDescriptor {
                    dimension: Some(wgpu::TextureViewDimension::D2),
                    base_array_layer: layer,
                    array_layer_count: Some(1),
                    ..Default::default()
                })
            })
            .collect();
        let array = texture.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(wgpu::TextureViewDimension::D2Array),
            ..Default::default()
        });
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("shadow"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            compare: Some(wgpu::CompareFunction::LessEqual),
            ..Default::default()
        });
        Ok(ShadowPass { shader, pipeline, faces, own, layers, array, sampler, matrices })
    }

    /// Writes the face matrices of every light and draws its six faces.
    pub fn encode(
        &self,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        scene: &GpuScene,
        faces: &[[glam::Mat4; 6]],
    ) {
        let mut padded = vec![0u8; (FACE_STRIDE * SHADOW_LAYERS as u64) as usize];
        let mut packed = vec![0f32; 16 * SHADOW_LAYERS as usize];
        for (l, light) in faces.iter().enumerate().take(MAX_LIGHTS) {
            for (f, m) in light.iter().enumerate() {
                let layer = l * 6 + f;
                let cols = m.to_cols_array();
                let start = layer * FACE_STRIDE as usize;
                padded[start..start + 64].copy_from_slice(bytemuck::cast_slice(&cols));
                packed[layer * 16..layer * 16 + 16].copy_from_slice(&cols);
            }
        }
        queue.write_buffer(&self.faces, 0, &padded);
        queue.write_buffer(&self.matrices, 0, bytemuck::cast_slice(&packed));
        for layer in 0..faces.len().min(MAX_LIGHTS) * 6 {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("shadow"),
                color_attachments: &[],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.layers[layer],
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                    stencil_ops: None,
                }),
                ..Default::default()
            });
            pass.set_pipeline(&self.pipeline);
            let offset = (layer as u64 * FACE_STRIDE) as u32;
            self.shader.bind(&mut pass, &SetGroups::default(), Some(&self.own), &[offset]);
            pass.set_vertex_buffer(0, scene.vertices.slice(..));
            pass.draw(0..scene.vertex_count, 0..1);
        }
    }
}
