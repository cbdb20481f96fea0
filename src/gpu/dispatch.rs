//! One compute dispatch over a batch, with its results read back: the shape shared by the
//! integrator batch (`batch.rs`) and the GPU tests of other WGSL modules.

use super::context::Timer;
use super::{Gpu, GpuError};
use std::time::{Duration, Instant};
use wgpu::util::DeviceExt;

/// What a dispatch returned, and how long it took.
pub struct Dispatched {
    pub bytes: Vec<u8>,
    /// GPU time (timestamp queries) or, without them, wall time of submit-and-wait.
    pub elapsed: Duration,
    pub timed_on_gpu: bool,
}

/// A read-only storage (or other `usage`) buffer holding `contents`.
pub fn buffer(gpu: &Gpu, label: &str, contents: &[u8], usage: wgpu::BufferUsages) -> wgpu::Buffer {
    gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
}

/// Binds `inputs` and a fresh `output_size`-byte storage buffer at `output_binding`, runs
/// `workgroups` workgroups of `pipeline`, and reads the output back.
pub fn run(
    gpu: &Gpu,
    pipeline: &wgpu::ComputePipeline,
    layout: &wgpu::BindGroupLayout,
    inputs: &[(u32, wgpu::BindingResource<'_>)],
    output_binding: u32,
    output_size: u64,
    workgroups: u32,
) -> Result<Dispatched, GpuError> {
    let device = &gpu.device;
    let out = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("results"),
        size: output_size.max(4),
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: output_size.max(4),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut entries: Vec<wgpu::BindGroupEntry> = inputs
        .iter()
        .map(|(binding, resource)| wgpu::BindGroupEntry { binding: *binding, resource: resource.clone() })
        .collect();
    entries.push(wgpu::BindGroupEntry { binding: output_binding, resource: out.as_entire_binding() });
    let bind =
        device.create_bind_group(&wgpu::BindGroupDescriptor { label: Some("dispatch"), layout, entries: &entries });
    let timer = gpu.timestamps.then(|| Timer::new(gpu));
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("dispatch"),
            timestamp_writes: timer.as_ref().map(|t| t.compute_writes()),
        });
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, &bind, &[]);
        pass.dispatch_workgroups(workgroups.max(1), 1, 1);
    }
    if let Some(t) = &timer {
        t.resolve(&mut encoder);
    }
    encoder.copy_buffer_to_buffer(&out, 0, &readback, 0, output_size.max(4));
    let start = Instant::now();
    gpu.queue.submit([encoder.finish()]);
    gpu.wait()?;
    let wall = start.elapsed();
    let bytes = gpu.read_buffer(&readback)?;
    if let Some(e) = gpu.take_error() {
        return Err(GpuError::Device(e));
    }
    let (elapsed, timed_on_gpu) = match &timer {
        Some(t) => (t.read(gpu)?, true),
        None => (wall, false),
    };
    Ok(Dispatched { bytes, elapsed, timed_on_gpu })
}
