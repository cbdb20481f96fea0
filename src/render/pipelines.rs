//! Pipelines, bind groups and pass encoding of the renderer (see `mod.rs` for the order).

use super::gpu_scene::{GpuScene, Vertex, MAX_LIGHTS};
use super::targets::{Targets, DEPTH_FORMAT, GBUFFER_FORMAT, HDR_FORMAT, LDR_FORMAT};
use super::Tiles;
use crate::gpu::shader;
use wgpu::{BindingType as B, ShaderStages as S};

/// Resolution of each cube-map face of a light's shadow map.
pub const SHADOW_RESOLUTION: u32 = 512;
const SHADOW_LAYERS: u32 = 6 * MAX_LIGHTS as u32;
/// Dynamic-offset stride of the per-face matrices and of the chunk uniforms.
const FACE_STRIDE: u64 = 256;
pub const CHUNK_STRIDE: u64 = 256;

fn entry(binding: u32, visibility: S, ty: B) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry { binding, visibility, ty, count: None }
}
fn uniform() -> B {
    B::Buffer { ty: wgpu::BufferBindingType::Uniform, has_dynamic_offset: false, min_binding_size: None }
}
/// A uniform bound at a per-draw offset (shadow faces, receiver-pass chunks).
fn dynamic_uniform() -> B {
    B::Buffer { ty: wgpu::BufferBindingType::Uniform, has_dynamic_offset: true, min_binding_size: None }
}
fn storage(read_only: bool) -> B {
    B::Buffer { ty: wgpu::BufferBindingType::Storage { read_only }, has_dynamic_offset: false, min_binding_size: None }
}
fn float_texture() -> B {
    B::Texture {
        sample_type: wgpu::TextureSampleType::Float { filterable: false },
        view_dimension: wgpu::TextureViewDimension::D2,
        multisampled: false,
    }
}
fn depth_array() -> B {
    B::Texture {
        sample_type: wgpu::TextureSampleType::Depth,
        view_dimension: wgpu::TextureViewDimension::D2Array,
        multisampled: false,
    }
}
fn comparison() -> B {
    B::Sampler(wgpu::SamplerBindingType::Comparison)
}

fn layout(device: &wgpu::Device, label: &str, entries: &[wgpu::BindGroupLayoutEntry]) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: Some(label), entries })
}

fn module(device: &wgpu::Device, entry: &str, constants: &[(&str, &str)]) -> Result<wgpu::ShaderModule, String> {
    shader::create_module(device, entry, constants).map_err(|e| e.to_string())
}

fn pipeline_layout(device: &wgpu::Device, bgl: &wgpu::BindGroupLayout) -> wgpu::PipelineLayout {
    device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: None,
        bind_group_layouts: &[Some(bgl)],
        immediate_size: 0,
    })
}

const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Uint32];
const POSITION_ATTRIBUTE: [wgpu::VertexAttribute; 1] = wgpu::vertex_attr_array![0 => Float32x3];

pub struct Pipelines {
    gbuffer: wgpu::RenderPipeline,
    gbuffer_layout: wgpu::BindGroupLayout,
    gbuffer_bind: Option<wgpu::BindGroup>,
    shadow: wgpu::RenderPipeline,
    shadow_layout: wgpu::BindGroupLayout,
    shadow_bind: wgpu::BindGroup,
    shadow_faces: wgpu::Buffer,
    shadow_matrices: wgpu::Buffer,
    shadow_layers: Vec<wgpu::TextureView>,
    shadow_array: wgpu::TextureView,
    shadow_sampler: wgpu::Sampler,
    radiance: wgpu::ComputePipeline,
    radiance_layout: wgpu::BindGroupLayout,
    radiance_bind: Option<wgpu::BindGroup>,
    /// `fs_indirect` per SG_METHOD (ltc, taylor, exact).
    indirect: Vec<wgpu::RenderPipeline>,
    compose: wgpu::RenderPipeline,
    shade_layout: wgpu::BindGroupLayout,
    shade_bind: Option<wgpu::BindGroup>,
    reference: wgpu::ComputePipeline,
    reference_layout: wgpu::BindGroupLayout,
    reference_bind: Option<wgpu::BindGroup>,
    tonemap: wgpu::RenderPipeline,
    tonemap_layout: wgpu::BindGroupLayout,
    tonemap_bind: Option<wgpu::BindGroup>,
    cull: wgpu::ComputePipeline,
    cull_layout: wgpu::BindGroupLayout,
    cull_bind: Option<wgpu::BindGroup>,
}

impl Pipelines {
    pub fn new(device: &wgpu::Device) -> Result<Pipelines, String> {
        let vf = S::VERTEX_FRAGMENT;
        let fr = S::FRAGMENT;
        let cs = S::COMPUTE;
        // G-buffer.
        let gbuffer_layout = layout(device, "gbuffer", &[entry(0, vf, uniform())]);
        let gbuffer_targets = [Some(GBUFFER_FORMAT.into()), Some(GBUFFER_FORMAT.into())];
        let gbuffer = mesh_pipeline(
            device,
            "gbuffer",
            &gbuffer_layout,
            &VERTEX_ATTRIBUTES,
            &gbuffer_targets,
            Default::default(),
        )?;
        // Shadow maps.
        let shadow_layout = layout(device, "shadow_depth", &[entry(0, S::VERTEX, dynamic_uniform())]);
        let shadow_bias = wgpu::DepthBiasState { constant: 2, slope_scale: 2.0, clamp: 0.0 };
        let shadow = mesh_pipeline(device, "shadow_depth", &shadow_layout, &POSITION_ATTRIBUTE, &[], shadow_bias)?;
        let shadow_faces = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("shadow_faces"),
            size: FACE_STRIDE * SHADOW_LAYERS as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let shadow_matrices = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("shadow_matrices"),
            size: 64 * SHADOW_LAYERS as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let shadow_bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("shadow_depth"),
            layout: &shadow_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                    buffer: &shadow_faces,
                    offset: 0,
                    size: wgpu::BufferSize::new(64),
                }),
            }],
        });
        let shadow_texture = device.create_texture(&wgpu::TextureDescriptor {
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
        let shadow_layers = (0..SHADOW_LAYERS)
            .map(|layer| {
                shadow_texture.create_view(&wgpu::TextureViewDescriptor {
                    dimension: Some(wgpu::TextureViewDimension::D2),
                    base_array_layer: layer,
                    array_layer_count: Some(1),
                    ..Default::default()
                })
            })
            .collect();
        let shadow_array = shadow_texture.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(wgpu::TextureViewDimension::D2Array),
            ..Default::default()
        });
        let shadow_sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("shadow"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            compare: Some(wgpu::CompareFunction::LessEqual),
            ..Default::default()
        });
        // Reflector radiance.
        let radiance_layout = layout(
            device,
            "radiance",
            &[
                entry(0, cs, uniform()),
                entry(1, cs, storage(true)),
                entry(2, cs, storage(true)),
                entry(3, cs, storage(true)),
                entry(4, cs, storage(false)),
                entry(5, cs, depth_array()),
                entry(6, cs, comparison()),
                entry(7, cs, uniform()),
            ],
        );
        let radiance = compute(device, &radiance_layout, "radiance")?;
        // Receiver pass, one pipeline per SG_METHOD.
        let shade_layout = layout(
            device,
            "shade",
            &[
                entry(0, fr, uniform()),
                entry(1, fr, uniform()),
                entry(2, fr, storage(true)),
                entry(3, fr, storage(true)),
                entry(4, fr, storage(true)),
                entry(5, fr, storage(true)),
                entry(6, fr, float_texture()),
                entry(7, fr, float_texture()),
                entry(8, fr, depth_array()),
                entry(9, fr, comparison()),
                entry(10, fr, uniform()),
                entry(11, fr, storage(true)),
                entry(12, fr, storage(true)),
                entry(13, fr, storage(true)),
                entry(14, fr, storage(false)),
                entry(15, fr, dynamic_uniform()),
                entry(16, fr, uniform()),
            ],
        );
        let shade_pl = pipeline_layout(device, &shade_layout);
        let mut indirect = Vec::new();
        let silent = wgpu::ColorTargetState { format: HDR_FORMAT, blend: None, write_mask: wgpu::ColorWrites::empty() };
        let mut compose = None;
        for method in 0..3 {
            let m = module(device, "shade", &[("SG_METHOD", &format!("{method}u"))])?;
            indirect.push(fullscreen(device, &shade_pl, &m, "fs_indirect", silent.clone(), "indirect"));
            if method == 1 {
                compose = Some(fullscreen(device, &shade_pl, &m, "fs_compose", HDR_FORMAT.into(), "compose"));
            }
        }
        let compose = compose.ok_or("no compose pipeline")?;
        // Reference accumulation.
        let reference_layout = layout(
            device,
            "reference",
            &[
                entry(1, cs, uniform()),
                entry(2, cs, storage(true)),
                entry(3, cs, storage(true)),
                entry(4, cs, storage(true)),
                entry(5, cs, storage(true)),
                entry(6, cs, float_texture()),
                entry(7, cs, float_texture()),
                entry(8, cs, depth_array()),
                entry(9, cs, comparison()),
                entry(10, cs, uniform()),
                entry(11, cs, storage(false)),
            ],
        );
        let reference = compute(device, &reference_layout, "reference_accumulate")?;
        // Per-tile culling.
        let cull_layout = layout(
            device,
            "cull",
            &[
                entry(1, cs, uniform()),
                entry(3, cs, storage(true)),
                entry(4, cs, storage(true)),
                entry(5, cs, storage(true)),
                entry(6, cs, float_texture()),
                entry(7, cs, float_texture()),
                entry(12, cs, storage(false)),
                entry(13, cs, storage(false)),
            ],
        );
        let cull = compute(device, &cull_layout, "cull")?;
        // Display transform.
        let tonemap_layout = layout(device, "tonemap", &[entry(0, fr, float_texture()), entry(1, fr, uniform())]);
        let tm = module(device, "tonemap", &[])?;
        let tonemap =
            fullscreen(device, &pipeline_layout(device, &tonemap_layout), &tm, "fs", LDR_FORMAT.into(), "tonemap");
        Ok(Pipelines {
            gbuffer,
            gbuffer_layout,
            gbuffer_bind: None,
            shadow,
            shadow_layout,
            shadow_bind,
            shadow_faces,
            shadow_matrices,
            shadow_layers,
            shadow_array,
            shadow_sampler,
            radiance,
            radiance_layout,
            radiance_bind: None,
            indirect,
            compose,
            shade_layout,
            shade_bind: None,
            reference,
            reference_layout,
            reference_bind: None,
            tonemap,
            tonemap_layout,
            tonemap_bind: None,
            cull,
            cull_layout,
            cull_bind: None,
        })
    }

    /// (Re)creates the bind groups after buffers or targets changed.
    #[allow(clippy::too_many_arguments)]
    pub fn rebind(
        &mut self,
        device: &wgpu::Device,
        scene: &GpuScene,
        targets: &Targets,
        frame: &wgpu::Buffer,
        exposure: &wgpu::Buffer,
        table: &wgpu::Buffer,
        reference_sum: &wgpu::Buffer,
        tiles: &Tiles,
        indirect_sum: &wgpu::Buffer,
        chunks: &wgpu::Buffer,
        ggx_table: &wgpu::Buffer,
    ) {
        use wgpu::BindingResource as R;
        let bind = |layout: &wgpu::BindGroupLayout, entries: &[(u32, R)]| {
            let entries: Vec<wgpu::BindGroupEntry> =
                entries.iter().map(|(b, r)| wgpu::BindGroupEntry { binding: *b, resource: r.clone() }).collect();
            device.create_bind_group(&wgpu::BindGroupDescriptor { label: None, layout, entries: &entries })
        };
        let _ = &self.shadow_layout;
        self.gbuffer_bind = Some(bind(&self.gbuffer_layout, &[(0, frame.as_entire_binding())]));
        self.radiance_bind = Some(bind(
            &self.radiance_layout,
            &[
                (0, frame.as_entire_binding()),
                (1, scene.lights.as_entire_binding()),
                (2, scene.materials.as_entire_binding()),
                (3, scene.reflectors.as_entire_binding()),
                (4, scene.radiance.as_entire_binding()),
                (5, R::TextureView(&self.shadow_array)),
                (6, R::Sampler(&self.shadow_sampler)),
                (7, self.shadow_matrices.as_entire_binding()),
            ],
        ));
        self.shade_bind = Some(bind(
            &self.shade_layout,
            &[
                (0, table.as_entire_binding()),
                (1, frame.as_entire_binding()),
                (2, scene.lights.as_entire_binding()),
                (3, scene.materials.as_entire_binding()),
                (4, scene.reflectors.as_entire_binding()),
                (5, scene.radiance.as_entire_binding()),
                (6, R::TextureView(&targets.position.view)),
                (7, R::TextureView(&targets.normal.view)),
                (8, R::TextureView(&self.shadow_array)),
                (9, R::Sampler(&self.shadow_sampler)),
                (10, self.shadow_matrices.as_entire_binding()),
                (11, reference_sum.as_entire_binding()),
                (12, tiles.counts.as_entire_binding()),
                (13, tiles.lists.as_entire_binding()),
                (14, indirect_sum.as_entire_binding()),
                (15, R::Buffer(wgpu::BufferBinding { buffer: chunks, offset: 0, size: wgpu::BufferSize::new(16) })),
                (16, ggx_table.as_entire_binding()),
            ],
        ));
        self.cull_bind = Some(bind(
            &self.cull_layout,
            &[
                (1, frame.as_entire_binding()),
                (3, scene.materials.as_entire_binding()),
                (4, scene.reflectors.as_entire_binding()),
                (5, scene.radiance.as_entire_binding()),
                (6, R::TextureView(&targets.position.view)),
                (7, R::TextureView(&targets.normal.view)),
                (12, tiles.counts.as_entire_binding()),
                (13, tiles.lists.as_entire_binding()),
            ],
        ));
        self.reference_bind = Some(bind(
            &self.reference_layout,
            &[
                (1, frame.as_entire_binding()),
                (2, scene.lights.as_entire_binding()),
                (3, scene.materials.as_entire_binding()),
                (4, scene.reflectors.as_entire_binding()),
                (5, scene.reflector_cdf.as_entire_binding()),
                (6, R::TextureView(&targets.position.view)),
                (7, R::TextureView(&targets.normal.view)),
                (8, R::TextureView(&self.shadow_array)),
                (9, R::Sampler(&self.shadow_sampler)),
                (10, self.shadow_matrices.as_entire_binding()),
                (11, reference_sum.as_entire_binding()),
            ],
        ));
        self.tonemap_bind = Some(bind(
            &self.tonemap_layout,
            &[(0, R::TextureView(&targets.hdr.view)), (1, exposure.as_entire_binding())],
        ));
    }

    pub fn encode_shadows(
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
        queue.write_buffer(&self.shadow_faces, 0, &padded);
        queue.write_buffer(&self.shadow_matrices, 0, bytemuck::cast_slice(&packed));
        for layer in 0..faces.len().min(MAX_LIGHTS) * 6 {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("shadow"),
                color_attachments: &[],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.shadow_layers[layer],
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                    stencil_ops: None,
                }),
                ..Default::default()
            });
            pass.set_pipeline(&self.shadow);
            pass.set_bind_group(0, &self.shadow_bind, &[(layer as u64 * FACE_STRIDE) as u32]);
            pass.set_vertex_buffer(0, scene.vertices.slice(..));
            pass.draw(0..scene.vertex_count, 0..1);
        }
    }

    pub fn encode_radiance(&self, encoder: &mut wgpu::CommandEncoder, reflectors: u32) {
        let mut pass = encoder.begin_compute_pass(&Default::default());
        pass.set_pipeline(&self.radiance);
        pass.set_bind_group(0, self.radiance_bind.as_ref(), &[]);
        pass.dispatch_workgroups(reflectors.div_ceil(64).max(1), 1, 1);
    }

    pub fn encode_gbuffer(&self, encoder: &mut wgpu::CommandEncoder, targets: &Targets, scene: &GpuScene) {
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
        pass.set_pipeline(&self.gbuffer);
        pass.set_bind_group(0, self.gbuffer_bind.as_ref(), &[]);
        pass.set_vertex_buffer(0, scene.vertices.slice(..));
        pass.draw(0..scene.vertex_count, 0..1);
    }

    pub fn encode_cull(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        tiles: u32,
        timestamps: Option<wgpu::ComputePassTimestampWrites<'_>>,
    ) {
        let mut pass = encoder
            .begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("cull"), timestamp_writes: timestamps });
        pass.set_pipeline(&self.cull);
        pass.set_bind_group(0, self.cull_bind.as_ref(), &[]);
        pass.dispatch_workgroups(tiles.div_ceil(64).max(1), 1, 1);
    }

    pub fn encode_reference(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        targets: &Targets,
        timestamps: Option<wgpu::ComputePassTimestampWrites<'_>>,
    ) {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("reference"),
            timestamp_writes: timestamps,
        });
        pass.set_pipeline(&self.reference);
        pass.set_bind_group(0, self.reference_bind.as_ref(), &[]);
        pass.dispatch_workgroups(targets.width.div_ceil(8), targets.height.div_ceil(8), 1);
    }

    /// Adds the triangles of chunk `chunk` (an index into the renderer's chunk uniforms) to
    /// the indirect sum.
    pub fn encode_indirect(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        targets: &Targets,
        method: usize,
        chunk: u32,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        let offset = chunk * CHUNK_STRIDE as u32;
        self.fullscreen_pass(
            encoder,
            &targets.hdr.view,
            &self.indirect[method],
            self.shade_bind.as_ref(),
            &[offset],
            timestamps,
        );
    }

    /// Direct light plus the indirect sum (or the reference) into the HDR target; chunk
    /// uniform 0 says which.
    pub fn encode_compose(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        targets: &Targets,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        self.fullscreen_pass(encoder, &targets.hdr.view, &self.compose, self.shade_bind.as_ref(), &[0], timestamps);
    }

    pub fn encode_tonemap(&self, encoder: &mut wgpu::CommandEncoder, targets: &Targets) {
        self.fullscreen_pass(encoder, &targets.ldr.view, &self.tonemap, self.tonemap_bind.as_ref(), &[], None);
    }

    fn fullscreen_pass(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        view: &wgpu::TextureView,
        pipeline: &wgpu::RenderPipeline,
        bind: Option<&wgpu::BindGroup>,
        offsets: &[u32],
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("fullscreen"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(wgpu::Color::BLACK), store: wgpu::StoreOp::Store },
            })],
            timestamp_writes: timestamps,
            ..Default::default()
        });
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, bind, offsets);
        pass.draw(0..3, 0..1);
    }
}

/// A pipeline drawing the scene's vertex buffer with a depth test, from module `entry`
/// (`vs`, and `fs` when there are colour `targets`): the G-buffer and the shadow maps.
fn mesh_pipeline(
    device: &wgpu::Device,
    entry: &str,
    layout: &wgpu::BindGroupLayout,
    attributes: &[wgpu::VertexAttribute],
    targets: &[Option<wgpu::ColorTargetState>],
    bias: wgpu::DepthBiasState,
) -> Result<wgpu::RenderPipeline, String> {
    let m = module(device, entry, &[])?;
    Ok(device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(entry),
        layout: Some(&pipeline_layout(device, layout)),
        vertex: wgpu::VertexState {
            module: &m,
            entry_point: Some("vs"),
            compilation_options: Default::default(),
            buffers: &[Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<Vertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes,
            })],
        },
        fragment: (!targets.is_empty()).then(|| wgpu::FragmentState {
            module: &m,
            entry_point: Some("fs"),
            compilation_options: Default::default(),
            targets,
        }),
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Less),
            stencil: Default::default(),
            bias,
        }),
        multisample: Default::default(),
        multiview_mask: None,
        cache: None,
    }))
}

/// The compute pipeline of entry module `entry` (entry point `main`).
fn compute(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    entry: &str,
) -> Result<wgpu::ComputePipeline, String> {
    let m = module(device, entry, &[])?;
    Ok(device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some(entry),
        layout: Some(&pipeline_layout(device, layout)),
        module: &m,
        entry_point: Some("main"),
        compilation_options: Default::default(),
        cache: None,
    }))
}

fn fullscreen(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    module: &wgpu::ShaderModule,
    entry: &str,
    target: wgpu::ColorTargetState,
    label: &str,
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some(entry),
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
