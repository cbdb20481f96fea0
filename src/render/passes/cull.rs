//! Per-tile culling of reflector triangles (`wgsl/cull.wgsl`, compute, one invocation per
//! 16×16-pixel tile): the lists the receiver passes then walk instead of every triangle.

use super::storage_buffer;
use crate::gpu::bind::{SetGroups, SetLayouts, Shader};
use crate::gpu::shader::ShaderSpec;
use crate::gpu::GpuError;

/// The culling pass's shader.
pub const SHADER: ShaderSpec = ShaderSpec::new("cull");
/// Side of a culling tile in pixels (`CULL_TILE` in `wgsl/scene_types.wgsl`).
pub const CULL_TILE: u32 = 16;
/// Most triangles a tile can list (less when there are fewer reflectors, or when the lists
/// would pass a 128 MiB storage binding).
pub const CULL_CAPACITY: u32 = 8192;

/// The per-tile lists: written by culling, read by the receiver passes.
#[derive(Debug)]
pub struct Tiles {
    /// Tiles per row.
    pub across: u32,
    /// Tile rows.
    pub down: u32,
    /// Entries per list.
    pub capacity: u32,
    /// Entries used, per tile.
    pub counts: wgpu::Buffer,
    /// `capacity` triangle indices per tile.
    pub lists: wgpu::Buffer,
}

impl Tiles {
    /// Lists for a `width`×`height` image and `reflectors` triangles.
    pub fn new(device: &wgpu::Device, width: u32, height: u32, reflectors: u32) -> Tiles {
        let (across, down) = (width.div_ceil(CULL_TILE), height.div_ceil(CULL_TILE));
        let fits = ((128u64 << 20) / (4 * (across * down) as u64)) as u32;
        let capacity = CULL_CAPACITY.min(reflectors.max(1)).min(fits);
        let n = (across * down) as u64;
        let copy = wgpu::BufferUsages::COPY_SRC;
        Tiles {
            across,
            down,
            capacity,
            counts: storage_buffer(device, "tile_counts", n * 4, copy),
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

    /// Binds `tiles` as the output.
    pub fn rebind(&mut self, device: &wgpu::Device, tiles: &Tiles) -> Result<(), GpuError> {
        let own = self.shader.own()?;
        self.own = Some(own.bind(
            device,
            &[("tile_counts", tiles.counts.as_entire_binding()), ("tile_lists", tiles.lists.as_entire_binding())],
        )?);
        Ok(())
    }

    /// Rebuilds every tile's list.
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
