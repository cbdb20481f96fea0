//! The receiver passes (`wgsl/receiver.wgsl`, compute, one invocation per pixel): the SG
//! chain summed over the reflector triangles — or each tile's culled list — into a per-pixel
//! buffer, [`CHUNK`] triangles per dispatch.
//!
//! The chunks exist because lavapipe (Mesa's llvmpipe) silently ends every loop of an
//! invocation once all its loops together have run 65535 iterations, and one triangle costs
//! up to ~150 inner iterations: an unchunked sum over thousands of triangles would lose most
//! of them (`tests/render_chain.rs` checks 4096). Short dispatches also keep browsers' GPU
//! watchdogs quiet.

use super::cull::{Tiles, CULL_CAPACITY};
use super::ranges::{range_buffer, range_offset, write_ranges, IndexRange};
use super::reference::pixel_sums;
use crate::gpu::bind::{GroupLayout, LazyPipeline, SetGroups, SetLayouts, Shader};
use crate::gpu::shader::ShaderSpec;
use crate::gpu::GpuError;
use crate::render::settings::Settings;

/// One shader per `SG_METHOD` (ltc, taylor, exact: [`crate::render::Mode::sg_method`]), each for
/// triangles, without the anisotropic lobes' paths (`ANISOTROPIC` false: though never taken in
/// an isotropic scene, they made its renders 40% slower on llvmpipe).
pub const SHADERS: [ShaderSpec; 3] = [
    ShaderSpec::with("receiver", &[("SG_METHOD", "0u"), ("MAX_POLY_VERTS", "3u"), ("ANISOTROPIC", "false")]),
    ShaderSpec::with("receiver", &[("SG_METHOD", "1u"), ("MAX_POLY_VERTS", "3u"), ("ANISOTROPIC", "false")]),
    ShaderSpec::with("receiver", &[("SG_METHOD", "2u"), ("MAX_POLY_VERTS", "3u"), ("ANISOTROPIC", "false")]),
];
/// [`SHADERS`] with the anisotropic paths, for scenes with anisotropic materials.
pub const ANISOTROPIC_SHADERS: [ShaderSpec; 3] = [
    ShaderSpec::with("receiver", &[("SG_METHOD", "0u"), ("MAX_POLY_VERTS", "3u")]),
    ShaderSpec::with("receiver", &[("SG_METHOD", "1u"), ("MAX_POLY_VERTS", "3u")]),
    ShaderSpec::with("receiver", &[("SG_METHOD", "2u"), ("MAX_POLY_VERTS", "3u")]),
];
/// Reflector triangles (or tile-list entries) per dispatch.
pub const CHUNK: u32 = 256;

/// The receiver passes and the sum they write.
#[derive(Debug)]
pub struct ReceiverPass {
    /// Whether its shaders have the anisotropic paths.
    pub anisotropic: bool,
    /// By `SG_METHOD`; their own groups are identical, so one bind group serves all three.
    /// Each pipeline is built when its mode first draws.
    shaders: Vec<(Shader, LazyPipeline)>,
    own: Option<wgpu::BindGroup>,
    /// `(first, last)` per chunk ([`ranges`]).
    chunks: wgpu::Buffer,
    /// Per pixel: the interreflection (rgb).
    pub indirect_sum: wgpu::Buffer,
}

impl ReceiverPass {
    /// The pipelines, for a `width`×`height` image, `reflectors` triangles, and a scene with
    /// or without `anisotropic` materials.
    pub fn new(
        device: &wgpu::Device,
        sets: &SetLayouts,
        width: u32,
        height: u32,
        reflectors: u32,
        anisotropic: bool,
    ) -> Result<ReceiverPass, GpuError> {
        let mut shaders = Vec::new();
        for spec in if anisotropic { &ANISOTROPIC_SHADERS } else { &SHADERS } {
            let shader = Shader::new(device, spec, sets, &["chunk"])?;
            let pipeline = shader.lazy_compute_pipeline(device, "main");
            shaders.push((shader, pipeline));
        }
        Ok(ReceiverPass {
            anisotropic,
            shaders,
            own: None,
            chunks: chunk_buffer(device, reflectors),
            indirect_sum: pixel_sums(device, "indirect_sum", width, height),
        })
    }

    fn layout(&self) -> Result<&GroupLayout, GpuError> {
        self.shaders[0].0.own()
    }

    /// New sums for a new image size (then [`ReceiverPass::rebind`]).
    pub fn resize(&mut self, device: &wgpu::Device, width: u32, height: u32) {
        self.indirect_sum = pixel_sums(device, "indirect_sum", width, height);
    }

    /// Room for the chunks of `reflectors` triangles (then [`ReceiverPass::rebind`]).
    pub fn set_reflector_count(&mut self, device: &wgpu::Device, reflectors: u32) {
        self.chunks = chunk_buffer(device, reflectors);
    }

    /// Binds `tiles`, the chunks and the sum.
    pub fn rebind(&mut self, device: &wgpu::Device, tiles: &Tiles) -> Result<(), GpuError> {
        let own = self.layout()?;
        self.own = Some(own.bind(
            device,
            &[
                ("tile_cuts", tiles.cuts.as_entire_binding()),
                ("tile_lists", tiles.lists.as_entire_binding()),
                ("indirect_sum", self.indirect_sum.as_entire_binding()),
                ("chunk", own.dynamic_window("chunk", &self.chunks)),
            ],
        )?);
        Ok(())
    }

    /// Writes the ranges of the chunks that cover `total` triangles (or tile-list entries)
    /// and returns how many there are.
    pub fn write_chunks(&self, queue: &wgpu::Queue, total: u32) -> u32 {
        let chunks = total.div_ceil(CHUNK);
        let ranges: Vec<IndexRange> =
            (0..chunks).map(|k| IndexRange { first: k * CHUNK, last: (k + 1) * CHUNK }).collect();
        write_ranges(queue, &self.chunks, &ranges);
        chunks
    }

    /// The shader and pipeline of `SG_METHOD` `method`, the pipeline built if it was not yet.
    fn pipeline(&self, method: u32) -> (&Shader, &wgpu::ComputePipeline) {
        let (shader, lazy) = &self.shaders[method as usize];
        (shader, lazy.get(shader))
    }

    /// Builds the pipeline of `settings`' mode now rather than in its first frame.
    pub fn prepare(&self, settings: &Settings) {
        if let Some(method) = settings.mode.sg_method() {
            self.pipeline(method);
        }
    }

    /// Clears the sum and adds `chunks` chunks (from [`ReceiverPass::write_chunks`]) of a
    /// `size` image in `settings`' mode and indirect scale, one dispatch each; the first
    /// dispatch takes `timestamps`.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        sets: &SetGroups<'_>,
        settings: &Settings,
        size: (u32, u32),
        chunks: u32,
        timestamps: &mut Option<wgpu::ComputePassTimestampWrites<'_>>,
    ) -> Result<(), GpuError> {
        let Some(method) = settings.mode.sg_method() else { return Ok(()) };
        let step = settings.indirect_scale.step();
        let (shader, pipeline) = self.pipeline(method);
        encoder.clear_buffer(&self.indirect_sum, 0, None);
        let [x, y, _] = shader.workgroups("main", [size.0.div_ceil(step), size.1.div_ceil(step), 1])?;
        for k in 0..chunks {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("receiver"),
                timestamp_writes: timestamps.take(),
            });
            pass.set_pipeline(pipeline);
            shader.bind(&mut pass, sets, self.own.as_ref(), &[range_offset(k)]);
            pass.dispatch_workgroups(x, y, 1);
        }
        Ok(())
    }
}

/// The chunk ranges of `reflectors` triangles, or of the longest tile list.
fn chunk_buffer(device: &wgpu::Device, reflectors: u32) -> wgpu::Buffer {
    range_buffer(device, "chunks", reflectors.max(CULL_CAPACITY).div_ceil(CHUNK))
}
