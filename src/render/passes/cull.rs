//! The per-tile cut of the reflector hierarchy (`wgsl/cull.wgsl`, compute, one invocation per
//! 8×8-pixel tile): the lists of triangles and clusters the receiver passes then walk
//! instead of every triangle, and per tile a bound on what the clusters may be off by.

use super::storage_buffer;
use crate::gpu::bind::{SetGroups, SetLayouts, Shader};
use crate::gpu::shader::ShaderSpec;
use crate::gpu::GpuError;

/// The culling pass's shader.
pub const SHADER: ShaderSpec = ShaderSpec::new("cull");
/// Side of a culling tile in pixels (`CULL_TILE` in `wgsl/scene_types.wgsl`).
pub const CULL_TILE: u32 = 8;
/// Most entries a tile can list (`CUT_HEAP` in `wgsl/cull.wgsl`; less when the hierarchy has
/// fewer, or when the lists would pass a 128 MiB storage binding).
pub const CULL_CAPACITY: u32 = 1024;

/// `TileCut` of `wgsl/scene_types.wgsl`: what the cut left one tile.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct TileCut {
    /// Entries in its list.
    pub count: u32,
    /// Bound on the error of its clusters, per channel, at any of its pixels (3e38: none,
    /// the list was full before the budget was met).
    pub error_bound: f32,
    /// Σ of its entries' bounds (ε is relative to it).
    pub bound_total: f32,
    /// Clusters it opened.
    pub opened: u32,
}

/// The per-tile lists: written by culling, read by the receiver passes.
#[derive(Debug)]
pub struct Tiles {
    /// Tiles per row.
    pub across: u32,
    /// Tile rows.
    pub down: u32,
    /// Entries per list.
    pub capacity: u32,
    /// A [`TileCut`] per tile.
    pub cuts: wgpu::Buffer,
    /// `capacity` entries per tile (`e < N` a triangle, else cluster `e − N`).
    pub lists: wgpu::Buffer,
}

impl Tiles {
    /// Lists for a `width`×`height` image and a hierarchy of `entries` triangles and clusters.
    pub fn new(device: &wgpu::Device, width: u32, height: u32, entries: u32) -> Tiles {
        let (across, down) = (width.div_ceil(CULL_TILE), height.div_ceil(CULL_TILE));
        let fits = ((128u64 << 20) / (4 * (across * down) as u64)) as u32;
        let capacity = CULL_CAPACITY.min(entries.max(1)).min(fits);
        let n = (across * down) as u64;
        let copy = wgpu::BufferUsages::COPY_SRC;
        Tiles {
            across,
            down,
            capacity,
            cuts: storage_buffer(device, "tile_cuts", n * size_of::<TileCut>() as u64, copy),
            lists: storage_buffer(device, "tile_lists", n * capacity as u64 * 4, copy),
        }
    }

    /// Tiles in all.
    pub fn count(&self) -> u32 {
        self.across * self.down
    }
}

/// The culling pass.
#[derive(Debug)]
pub struct CullPass {
    shader: Shader,
    pipeline: wgpu::ComputePipeline,
    own: Option<wgpu::BindGroup>,
}

impl CullPass {
    /// The pipeline.
    pub fn new(device: &wgpu::Device, sets: &SetLayouts) -> Result<CullPass, GpuError> {
        let shader = Shader::new(device, &SHADER, sets, &[])?;
        let pipeline = shader.compute_pipeline(device, "main");
        Ok(CullPass { shader, pipeline, own: None })
    }

    /// Binds `tiles` as the output and the hierarchy's `clusters`.
    pub fn rebind(&mut self, device: &wgpu::Device, tiles: &Tiles, clusters: &wgpu::Buffer) -> Result<(), GpuError> {
        let own = self.shader.own()?;
        self.own = Some(own.bind(
            device,
            &[
                ("tile_cuts", tiles.cuts.as_entire_binding()),
                ("tile_lists", tiles.lists.as_entire_binding()),
                ("clusters", clusters.as_entire_binding()),
            ],
        )?);
        Ok(())
    }

    /// Cuts the hierarchy anew for every tile.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        sets: &SetGroups<'_>,
        tiles: &Tiles,
        timestamps: Option<wgpu::ComputePassTimestampWrites<'_>>,
    ) -> Result<(), GpuError> {
        let [x, _, _] = self.shader.workgroups("main", [tiles.count(), 1, 1])?;
        let mut pass = encoder
            .begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("cull"), timestamp_writes: timestamps });
        pass.set_pipeline(&self.pipeline);
        self.shader.bind(&mut pass, sets, self.own.as_ref(), &[]);
        pass.dispatch_workgroups(x, 1, 1);
        Ok(())
    }
}
