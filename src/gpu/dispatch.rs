//! One compute dispatch over a batch of cases, with its results read back: the shape shared
//! by the integrator batch (`batch.rs`) and the GPU tests of other WGSL batch entries
//! (`wgsl/*batch.wgsl`).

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

/// Invocations per workgroup of every batch entry (`@workgroup_size(64)`).
pub const BATCH_WORKGROUP: u32 = 64;

/// The bindings every WGSL batch entry shares: 0 a table and 1 the case count (uniforms),
/// 2 the cases and 3 their vertices (read-only storage), 4 the results.
pub struct BatchKernel {
    layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
}

impl BatchKernel {
    pub fn new(device: &wgpu::Device, label: &str) -> BatchKernel {
        let buffer = |binding, ty| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: wgpu::BindingType::Buffer { ty, has_dynamic_offset: false, min_binding_size: None },
            count: None,
        };
        let storage = |read_only| wgpu::BufferBindingType::Storage { read_only };
        let uniform = wgpu::BufferBindingType::Uniform;
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some(label),
            entries: &[
                buffer(0, uniform),
                buffer(1, uniform),
                buffer(2, storage(true)),
                buffer(3, storage(true)),
                buffer(4, storage(false)),
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some(label),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        BatchKernel { layout, pipeline_layout }
    }

    /// The pipeline of entry point `entry` in `module`.
    pub fn pipeline(&self, device: &wgpu::Device, module: &wgpu::ShaderModule, entry: &str) -> wgpu::ComputePipeline {
        device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(entry),
            layout: Some(&self.pipeline_layout),
            module,
            entry_point: Some(entry),
            compilation_options: Default::default(),
            cache: None,
        })
    }

    /// Runs `pipeline` over `case_count` cases and returns `result_bytes` bytes per case.
    #[allow(clippy::too_many_arguments)]
    pub fn run(
        &self,
        gpu: &Gpu,
        pipeline: &wgpu::ComputePipeline,
        table: &wgpu::Buffer,
        case_count: usize,
        cases: &[u8],
        vertices: &[u8],
        result_bytes: u64,
    ) -> Result<Dispatched, GpuError> {
        let count = [case_count as u32, 0, 0, 0];
        let params = buffer(gpu, "params", bytemuck::cast_slice(&count), wgpu::BufferUsages::UNIFORM);
        // Bindings may not be empty.
        let nonempty = |b: &[u8]| if b.is_empty() { vec![0u8; 16] } else { b.to_vec() };
        let cases = buffer(gpu, "cases", &nonempty(cases), wgpu::BufferUsages::STORAGE);
        let vertices = buffer(gpu, "vertices", &nonempty(vertices), wgpu::BufferUsages::STORAGE);
        let inputs = [
            (0, table.as_entire_binding()),
            (1, params.as_entire_binding()),
            (2, cases.as_entire_binding()),
            (3, vertices.as_entire_binding()),
        ];
        let groups = (case_count as u32).div_ceil(BATCH_WORKGROUP);
        run(gpu, pipeline, &self.layout, &inputs, 4, case_count as u64 * result_bytes, groups)
    }
}

/// Binds `inputs` and a fresh `output_size`-byte storage buffer at `output_binding`, runs
/// `workgroups` workgroups of `pipeline`, and reads the output back.
fn run(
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
