//! The clusters' records (`wgsl/cluster_radiance.wgsl`, compute): after the radiance pass,
//! each cluster of the reflector hierarchy ([`crate::render::hierarchy`]) merges its
//! children's radiance and the moments of their light, and places its representative by
//! them, one dispatch per level, deepest first.

use super::ranges::{range_buffer, range_offset, write_ranges, IndexRange};
use crate::gpu::bind::{SetGroups, SetLayouts, Shader};
use crate::gpu::shader::ShaderSpec;
use crate::gpu::GpuError;
use crate::render::gpu_scene::GpuScene;

/// The cluster pass's shader.
pub const SHADER: ShaderSpec = ShaderSpec::new("cluster_radiance");

/// The cluster pass.
#[derive(Debug)]
pub struct ClusterPass {
    shader: Shader,
    pipeline: wgpu::ComputePipeline,
    own: Option<wgpu::BindGroup>,
    /// One range per level, deepest first.
    levels: wgpu::Buffer,
    /// The reflector triangles' count (`counts.x`).
    counts: wgpu::Buffer,
}

impl ClusterPass {
    /// The pipeline.
    pub fn new(device: &wgpu::Device, sets: &SetLayouts) -> Result<ClusterPass, GpuError> {
        let shader = Shader::new(device, &SHADER, sets, &["level"])?;
        let pipeline = shader.compute_pipeline(device, "main");
        let counts = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("cluster counts"),
            size: 16,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Ok(ClusterPass { shader, pipeline, own: None, levels: range_buffer(device, "levels", 1), counts })
    }

    /// Writes the scene's levels and binds its buffers (after the reflectors changed).
    pub fn rebind(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, scene: &GpuScene) -> Result<(), GpuError> {
        let levels: Vec<IndexRange> =
            scene.levels.iter().rev().map(|&(first, last)| IndexRange { first, last }).collect();
        self.levels = range_buffer(device, "levels", levels.len() as u32);
        write_ranges(queue, &self.levels, &levels);
        queue.write_buffer(&self.counts, 0, bytemuck::cast_slice(&[scene.reflector_count, 0, 0, 0]));
        let own = self.shader.own()?;
        self.own = Some(own.bind(
            device,
            &[
                ("radiance", scene.radiance.as_entire_binding()),
                ("clusters", scene.clusters.as_entire_binding()),
                ("shapes", scene.cluster_shapes.as_entire_binding()),
                ("moments", scene.cluster_moments.as_entire_binding()),
                ("reflectors", scene.reflectors.as_entire_binding()),
                ("level", own.dynamic_window("level", &self.levels)),
                ("counts", self.counts.as_entire_binding()),
            ],
        )?);
        Ok(())
    }

    /// One dispatch per level, deepest first.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        sets: &SetGroups<'_>,
        scene: &GpuScene,
    ) -> Result<(), GpuError> {
        for (k, &(first, last)) in scene.levels.iter().rev().enumerate() {
            let [x, _, _] = self.shader.workgroups("main", [last - first, 1, 1])?;
            let mut pass = encoder
                .begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("clusters"), timestamp_writes: None });
            pass.set_pipeline(&self.pipeline);
            self.shader.bind(&mut pass, sets, self.own.as_ref(), &[range_offset(k as u32)]);
            pass.dispatch_workgroups(x, 1, 1);
        }
        Ok(())
    }
}
