//! The progressive Monte Carlo reference (`wgsl/reference_accumulate.wgsl`, compute): each
//! dispatch adds samples per pixel to a running sum that the compose pass divides out; or, for
//! the SG modes' visibility, to the sums of shadowed and unshadowed light whose ratio the
//! compose pass takes. Its own group also holds the ray casts' hierarchy
//! (`wgsl/bindings/occluders.wgsl`).

use super::storage_buffer;
use crate::gpu::bind::{LazyPipeline, SetGroups, SetLayouts, Shader};
use crate::gpu::shader::ShaderSpec;
use crate::gpu::GpuError;
use crate::render::gpu_scene::GpuScene;

/// The reference pass's shader.
pub const SHADER: ShaderSpec = ShaderSpec::new("reference_accumulate");

/// The reference pass and its running sums.
#[derive(Debug)]
pub struct ReferencePass {
    shader: Shader,
    /// Built when the reference first draws.
    pipeline: LazyPipeline,
    own: wgpu::BindGroup,
    /// Per pixel: summed samples (rgb) and their count (w); then, per pixel again, the
    /// unshadowed sums of the chain's visibility ratio.
    pub sum: wgpu::Buffer,
}

impl ReferencePass {
    /// The pipeline and sums for a `width`×`height` image of `scene`.
    pub fn new(
        device: &wgpu::Device,
        sets: &SetLayouts,
        scene: &GpuScene,
        width: u32,
        height: u32,
    ) -> Result<ReferencePass, GpuError> {
        let shader = Shader::new(device, &SHADER, sets, &[])?;
        let pipeline = shader.lazy_compute_pipeline(device, "main");
        let sum = reference_sums(device, width, height);
        let own = own_group(&shader, device, &sum, scene)?;
        Ok(ReferencePass { shader, pipeline, own, sum })
    }

    /// New sums for a new image size; [`ReferencePass::rebind`] binds them.
    pub fn resize(&mut self, device: &wgpu::Device, width: u32, height: u32) {
        self.sum = reference_sums(device, width, height);
    }

    /// Binds the current sums and the scene's current hierarchy (after a resize, or after the
    /// reflectors changed).
    pub fn rebind(&mut self, device: &wgpu::Device, scene: &GpuScene) -> Result<(), GpuError> {
        self.own = own_group(&self.shader, device, &self.sum, scene)?;
        Ok(())
    }

    /// Builds the pipeline now rather than in the reference's first frame.
    pub fn prepare(&self) {
        self.pipeline.get(&self.shader);
    }

    /// Adds `frame.reference_samples` samples to every pixel.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        sets: &SetGroups<'_>,
        size: (u32, u32),
        timestamps: Option<wgpu::ComputePassTimestampWrites<'_>>,
    ) -> Result<(), GpuError> {
        let [x, y, _] = self.shader.workgroups("main", [size.0, size.1, 1])?;
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("reference"),
            timestamp_writes: timestamps,
        });
        pass.set_pipeline(self.pipeline.get(&self.shader));
        self.shader.bind(&mut pass, sets, Some(&self.own), &[]);
        pass.dispatch_workgroups(x, y, 1);
        Ok(())
    }
}

fn own_group(
    shader: &Shader,
    device: &wgpu::Device,
    sum: &wgpu::Buffer,
    scene: &GpuScene,
) -> Result<wgpu::BindGroup, GpuError> {
    shader.own()?.bind(
        device,
        &[
            ("reference_sum", sum.as_entire_binding()),
            ("occluder_nodes", scene.occluder_nodes.as_entire_binding()),
            ("occluders", scene.occluders.as_entire_binding()),
        ],
    )
}

/// Two `vec4f` per pixel: the reference's sums, then the visibility ratio's unshadowed ones.
fn reference_sums(device: &wgpu::Device, width: u32, height: u32) -> wgpu::Buffer {
    pixel_sums(device, "reference_sum", width, 2 * height)
}

/// One `vec4f` per pixel of a `width` × `height` image, cleared by `clear_buffer`.
pub(crate) fn pixel_sums(device: &wgpu::Device, label: &str, width: u32, height: u32) -> wgpu::Buffer {
    storage_buffer(device, label, width as u64 * height as u64 * 16, wgpu::BufferUsages::COPY_DST)
}
