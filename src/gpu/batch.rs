//! Batch evaluation of SG-over-polygon integrals with the WGSL integrators
//! (`wgsl/batch.wgsl`): one compute invocation per case.

use super::bind::{SetLayouts, Shader};
use super::dispatch::run_batch;
use super::shader::ShaderSpec;
use super::tables::Tables;
use super::{Gpu, GpuError};
use crate::math::ggx_table::embedded_table;
use crate::math::method::Method;
use crate::math::polygon::{oriented_directions, Case};
use crate::math::sg_table::SgTable;
use bytemuck::{Pod, Zeroable};
use std::time::Duration;

/// Vertices per polygon the general batch pipeline accepts (`MAX_POLY_VERTS` of
/// `wgsl/polygon.wgsl`).
pub const MAX_POLY_VERTS: usize = 16;

/// The GGX LTC batch entry (`wgsl/ggx_batch.wgsl`) as `tests/ggx_ltc.rs` runs it: for
/// triangles (the renderer's case) and for polygons of up to 8 vertices.
pub const GGX_SHADERS: [ShaderSpec; 2] = [
    ShaderSpec::with("ggx_batch", &[("MAX_POLY_VERTS", "3u")]),
    ShaderSpec::with("ggx_batch", &[("MAX_POLY_VERTS", "8u")]),
];

/// The batch shaders: for triangles (the renderer's case, whose small polygon arrays stay in
/// registers), and for polygons of up to [`MAX_POLY_VERTS`] vertices.
pub const SHADERS: [ShaderSpec; 2] = [
    ShaderSpec::with("batch", &[("MAX_POLY_VERTS", "3u"), ("POLYGON_HOST_ORIENTED", "true")]),
    ShaderSpec::with("batch", &[("POLYGON_HOST_ORIENTED", "true")]),
];

/// The λ the GPU integrators take: within it every method is finite and within 1e-4 of the
/// lobe's total of the f64 one (`tests/fuzz_integrate.rs`); beyond it f32 under- or overflows.
pub const LAMBDA_RANGE: (f64, f64) = (1e-6, 1e15);

/// `BatchCase` of `wgsl/batch.wgsl`: one SG and where its polygon's vertices are.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct GpuCase {
    /// Unit axis and λ.
    pub axis_lambda: [f32; 4],
    /// Index of the first vertex in the vertex buffer.
    pub first_vertex: u32,
    /// Vertices of the polygon.
    pub vertex_count: u32,
    /// Up to 16 bytes.
    pub pad: [u32; 2],
}

/// Compiled pipelines for every WGSL integrator, and the uploaded tables.
///
/// Each method has two pipelines, one per shader of [`SHADERS`].
pub struct BatchIntegrator {
    /// The triangle and the polygon shader, and their pipelines per method.
    shaders: Vec<(Shader, Vec<(Method, wgpu::ComputePipeline)>)>,
    tables: Tables,
}

/// Results of one batch, and how long the GPU took.
pub struct BatchRun {
    /// The integral of each case, in the order given (f32 on the GPU, widened to f64).
    pub values: Vec<f64>,
    /// GPU time of the dispatch (timestamp queries) or, without them, wall time of
    /// submit-and-wait.
    pub elapsed: Duration,
    /// Whether `elapsed` is GPU time.
    pub timed_on_gpu: bool,
    /// Whether the triangle-specialised pipeline ran (every case a triangle).
    pub triangle_pipeline: bool,
}

fn entry_point(method: Method) -> &'static str {
    match method {
        Method::Exact => "integrate_exact",
        Method::Ltc => "integrate_ltc",
        Method::Taylor => "integrate_taylor",
    }
}

impl BatchIntegrator {
    /// Compiles the batch shaders and uploads `sg_table` (and the embedded GGX table, which the
    /// tables' bind group also holds).
    pub fn new(gpu: &Gpu, sg_table: &SgTable) -> Result<BatchIntegrator, GpuError> {
        let device = &gpu.device;
        let sets = SetLayouts::new(device)?;
        let tables = Tables::new(device, &sets, sg_table, embedded_table())?;
        let mut shaders = Vec::new();
        for spec in &SHADERS {
            let shader = Shader::new(device, spec, &sets, &[])?;
            let pipelines = Method::ALL.iter().map(|&m| (m, shader.compute_pipeline(device, entry_point(m)))).collect();
            shaders.push((shader, pipelines));
        }
        Ok(BatchIntegrator { shaders, tables })
    }

    /// Evaluates every case with `method` on the GPU.
    ///
    /// Vertices are sent as unit directions, oriented counter-clockwise (both computed in
    /// f64): the spherical polygon depends on directions only, this keeps points at any
    /// distance within f32 range, and f32 need not decide a nearly flat polygon's winding.
    /// A λ outside [`LAMBDA_RANGE`] is an error naming the case.
    pub fn run(&self, gpu: &Gpu, method: Method, cases: &[Case]) -> Result<BatchRun, GpuError> {
        let workgroup = self.shaders[0].0.reflection.workgroup_size(entry_point(method)).map_or(1, |w| w[0]);
        let max_cases = workgroup as usize * gpu.device.limits().max_compute_workgroups_per_dimension as usize;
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
            let (lo, hi) = LAMBDA_RANGE;
            if !(lo..=hi).contains(&c.lambda) {
                return Err(GpuError::Unsupported(format!(
                    "case {i}: lambda {:e} is outside the GPU integrators' range [{lo:e}, {hi:e}]",
                    c.lambda
                )));
            }
            // Oriented in f64 (the shader trusts it: POLYGON_HOST_ORIENTED); none if degenerate.
            let dirs = oriented_directions(&c.vertices);
            gpu_cases.push(GpuCase {
                axis_lambda: [c.axis.x as f32, c.axis.y as f32, c.axis.z as f32, c.lambda as f32],
                first_vertex: verts.len() as u32,
                vertex_count: dirs.len() as u32,
                pad: [0; 2],
            });
            verts.extend(dirs.iter().map(|u| [u.x as f32, u.y as f32, u.z as f32, 0.0]));
        }
        if gpu_cases.is_empty() {
            return Ok(BatchRun {
                values: Vec::new(),
                elapsed: Duration::ZERO,
                timed_on_gpu: false,
                triangle_pipeline: false,
            });
        }
        let all_triangles = cases.iter().all(|c| c.vertices.len() == 3);
        let (shader, pipelines) = &self.shaders[if all_triangles { 0 } else { 1 }];
        let pipeline = &pipelines.iter().find(|(m, _)| *m == method).expect("every method has a pipeline").1;
        let entry = entry_point(method);
        let (cases_bytes, verts_bytes) = (bytemuck::cast_slice(&gpu_cases), bytemuck::cast_slice(&verts));
        let run = run_batch(gpu, shader, pipeline, entry, &self.tables, cases.len(), cases_bytes, verts_bytes, 4)?;
        let values = bytemuck::cast_slice::<u8, f32>(&run.bytes).iter().map(|&v| v as f64).collect();
        let (elapsed, timed_on_gpu) = (run.elapsed, run.timed_on_gpu);
        Ok(BatchRun { values, elapsed, timed_on_gpu, triangle_pipeline: all_triangles })
    }
}
