//! Batch evaluation of SG-over-polygon integrals with the WGSL integrators
//! (`wgsl/batch.wgsl`): one compute invocation per case.

use super::dispatch::{BatchKernel, BATCH_WORKGROUP};
use super::{sg_table, shader, Gpu, GpuError};
use crate::math::method::Method;
use crate::math::polygon::Case;
use crate::math::sg_table::SgTable;
use bytemuck::{Pod, Zeroable};
use std::time::Duration;

/// Vertices per polygon the WGSL batch entry accepts (`MAX_POLY_VERTS`).
pub const MAX_POLY_VERTS: usize = 16;

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct GpuCase {
    axis_lambda: [f32; 4],
    first_vertex: u32,
    vertex_count: u32,
    pad: [u32; 2],
}

/// Compiled pipelines for every WGSL integrator, and the uploaded table.
///
/// Each method has two pipelines: one specialised for triangles (`MAX_POLY_VERTS = 3`,
/// the renderer's case, whose small polygon arrays stay in registers) and one for general
/// polygons of up to [`MAX_POLY_VERTS`] vertices.
pub struct BatchIntegrator {
    kernel: BatchKernel,
    triangles: Vec<(Method, wgpu::ComputePipeline)>,
    polygons: Vec<(Method, wgpu::ComputePipeline)>,
    table: wgpu::Buffer,
}

/// Results of one batch, and how long the GPU took.
pub struct BatchRun {
    pub values: Vec<f64>,
    /// GPU time of the dispatch (timestamp queries) or, without them, wall time of
    /// submit-and-wait.
    pub elapsed: Duration,
    pub timed_on_gpu: bool,
}

fn entry_point(method: Method) -> &'static str {
    match method {
        Method::Exact => "integrate_exact",
        Method::Ltc => "integrate_ltc",
        Method::Taylor => "integrate_taylor",
    }
}

impl BatchIntegrator {
    pub fn new(gpu: &Gpu, sg_table: &SgTable) -> Result<BatchIntegrator, GpuError> {
        let device = &gpu.device;
        let kernel = BatchKernel::new(device, "batch");
        let pipelines = |max_verts: usize| -> Result<Vec<(Method, wgpu::ComputePipeline)>, GpuError> {
            let max = format!("{max_verts}u");
            let module = shader::create_module(device, "batch", &[("MAX_POLY_VERTS", &max)])
                .map_err(|e| GpuError::Device(e.to_string()))?;
            Ok(Method::ALL.iter().map(|&m| (m, kernel.pipeline(device, &module, entry_point(m)))).collect())
        };
        let table = sg_table::create_buffer(device, sg_table).map_err(GpuError::Unsupported)?;
        let (triangles, polygons) = (pipelines(3)?, pipelines(MAX_POLY_VERTS)?);
        Ok(BatchIntegrator { kernel, triangles, polygons, table })
    }

    /// Evaluates every case with `method` on the GPU.
    ///
    /// Vertices are sent as unit directions (computed in f64): the spherical polygon depends
    /// on directions only, and this keeps points at any distance within f32 range.
    pub fn run(&self, gpu: &Gpu, method: Method, cases: &[Case]) -> Result<BatchRun, GpuError> {
        let max_cases = BATCH_WORKGROUP as usize * gpu.device.limits().max_compute_workgroups_per_dimension as usize;
        if cases.len() > max_cases {
            return Err(GpuError::Unsupported(format!("{} cases in one batch (at most {max_cases})", cases.len())));
        }
        let mut gpu_cases = Vec::with_capacity(cases.len().max(1));
        let mut verts: Vec<[f32; 4]> = Vec::new();
        for (i, c) in cases.iter().enumerate() {
            if c.vertices.len() > MAX_POLY_VERTS {
                return Err(GpuError::Unsupported(format!(
                    "case {i} has {} vertices; the GPU backend takes at most {MAX_POLY_VERTS}",
                    c.vertices.len()
                )));
            }
            gpu_cases.push(GpuCase {
                axis_lambda: [c.axis.x as f32, c.axis.y as f32, c.axis.z as f32, c.lambda as f32],
                first_vertex: verts.len() as u32,
                vertex_count: c.vertices.len() as u32,
                pad: [0; 2],
            });
            for v in &c.vertices {
                let u = (*v / v.abs().max_element()).normalize();
                verts.push([u.x as f32, u.y as f32, u.z as f32, 0.0]);
            }
        }
        if gpu_cases.is_empty() {
            return Ok(BatchRun { values: Vec::new(), elapsed: Duration::ZERO, timed_on_gpu: false });
        }
        let all_triangles = cases.iter().all(|c| c.vertices.len() == 3);
        let set = if all_triangles { &self.triangles } else { &self.polygons };
        let pipeline = &set.iter().find(|(m, _)| *m == method).expect("every method has a pipeline").1;
        let cases_bytes = bytemuck::cast_slice(&gpu_cases);
        let run =
            self.kernel.run(gpu, pipeline, &self.table, cases.len(), cases_bytes, bytemuck::cast_slice(&verts), 4)?;
        let values = bytemuck::cast_slice::<u8, f32>(&run.bytes).iter().map(|&v| v as f64).collect();
        let (elapsed, timed_on_gpu) = (run.elapsed, run.timed_on_gpu);
        Ok(BatchRun { values, elapsed, timed_on_gpu })
    }
}
