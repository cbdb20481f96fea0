//! One compute dispatch over a batch of cases, with its results read back: the shape shared
//! by the integrator batch ([`super::batch`]) and the GPU tests of other WGSL batch entries
//! (`wgsl/*batch.wgsl`). Native only: it waits for the GPU.

use super::bind::{SetGroups, Shader};
use super::context::{read_buffer, Timer};
use super::errors::{checked, ErrorLog};
use super::tables::Tables;
use super::{Gpu, GpuError};
use std::time::{Duration, Instant};
use wgpu::util::DeviceExt;

/// What a dispatch returned, and how long it took.
#[derive(Clone, Debug)]
pub struct Dispatched {
    /// The results buffer's bytes.
    pub bytes: Vec<u8>,
    /// GPU time (timestamp queries) or, without them, wall time of submit-and-wait.
    pub elapsed: Duration,
    /// Whether `elapsed` is GPU time.
    pub timed_on_gpu: bool,
}

/// A buffer holding `contents`.
pub fn buffer(gpu: &Gpu, label: &str, contents: &[u8], usage: wgpu::BufferUsages) -> wgpu::Buffer {
    gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
}

/// Runs entry point `entry` of a batch shader over `case_count` cases and returns
/// `result_bytes` bytes per case. Every batch entry binds the tables (group 0) and, in its own
/// group, `params` (the case count), `cases`, `vertices` and `results`.
#[allow(clippy::too_many_arguments)]
pub fn run_batch(
    gpu: &Gpu,
    shader: &Shader,
    pipeline: &wgpu::ComputePipeline,
    entry: &str,
    tables: &Tables,
    case_count: usize,
    cases: &[u8],
    vertices: &[u8],
    result_bytes: u64,
) -> Result<Dispatched, GpuError> {
    let log = ErrorLog::default();
    let device = &gpu.device;
    let (bytes, wall, timer) = checked(device, &log, || {
        let count = [case_count as u32, 0, 0, 0];
        let params = buffer(gpu, "params", bytemuck::cast_slice(&count), wgpu::BufferUsages::UNIFORM);
        // Bindings may not be empty.
        let nonempty = |b: &[u8]| if b.is_empty() { vec![0u8; 16] } else { b.to_vec() };
        let cases = buffer(gpu, "cases", &nonempty(cases), wgpu::BufferUsages::STORAGE);
        let vertices = buffer(gpu, "vertices", &nonempty(vertices), wgpu::BufferUsages::STORAGE);
        let size = (case_count as u64 * result_bytes).max(4);
        let out = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("results"),
            size,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let own = shader.own()?.bind(
            device,
            &[
                ("params", params.as_entire_binding()),
                ("cases", cases.as_entire_binding()),
                ("vertices", vertices.as_entire_binding()),
                ("results", out.as_entire_binding()),
            ],
        )?;
        let [groups, _, _] = shader.workgroups(entry, [case_count as u32, 1, 1])?;
        let timer = gpu.timestamps.then(|| Timer::new(device, &gpu.queue));
        let mut encoder = device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("dispatch"),
                timestamp_writes: timer.as_ref().map(|t| t.compute_writes()),
            });
            pass.set_pipeline(pipeline);
            shader.bind(&mut pass, &SetGroups { groups: [Some(&tables.group), None, None] }, Some(&own), &[]);
            pass.dispatch_workgroups(groups, 1, 1);
        }
        if let Some(t) = &timer {
            t.resolve(&mut encoder);
        }
        encoder.copy_buffer_to_buffer(&out, 0, &readback, 0, size);
        let start = Instant::now();
        gpu.queue.submit([encoder.finish()]);
        let bytes = read_buffer(device, &readback)?;
        Ok::<_, GpuError>((bytes, start.elapsed(), timer))
    })?;
    let (elapsed, timed_on_gpu) = match &timer {
        Some(t) => (t.read(device)?, true),
        None => (wall, false),
    };
    Ok(Dispatched { bytes, elapsed, timed_on_gpu })
}
