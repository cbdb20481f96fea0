//! Batch evaluation of SG-over-polygon integrals with the WGSL integrators
//! (`wgsl/batch.wgsl`): one compute invocation per case.

use super::bind::{SetLayouts, Shader};
use super::dispatch::run_batch;
use super::shader::ShaderSpec;
use super::tables::Tables;
use super::{Gpu, GpuError};
use crate::math::asg::Asg;
use crate::math::ggx_table::embedded_table;
use crate::math::method::Method;
use crate::math::polygon::Case;
use crate::math::sg_table::SgTable;
use bytemuck::{Pod, Zeroable};
use glam::DVec3;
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

/// The ASG methods with a GPU integrator (the exact one is CPU only).
pub const ASG_METHODS: [Method; 2] = [Method::Ltc, Method::Taylor];

/// The sharpnesses (λ and μ) the GPU ASG integrators take; beyond them f32 under- or
/// overflows in the lobe's total.
pub const ASG_SHARPNESS_RANGE: (f64, f64) = (1e-3, 1e6);

/// The λ the GPU integrators take: within it every method is finite and within 1e-4 of the
/// lobe's total of the f64 one (`tests/fuzz_integrate.rs`); beyond it f32 under- or overflows.
pub const LAMBDA_RANGE: (f64, f64) = (1e-6, 1e15);

/// `BatchCase` of `wgsl/batch.wgsl`: one SG or ASG and where its polygon's vertices are.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct GpuCase {
    /// Unit axis and λ.
    pub axis_lambda: [f32; 4],
    /// For an ASG, its unit tangent and μ (zero for an SG).
    pub tangent_mu: [f32; 4],
    /// Index of the first vertex in the vertex buffer.
    pub first_vertex: u32,
    /// Vertices of the polygon.
    pub vertex_count: u32,
    /// Up to 16 bytes.
    pub pad: [u32; 2],
}

/// A batch shader and its pipeline per method.
type Compiled = (Shader, Vec<(Method, wgpu::ComputePipeline)>);

/// Compiled pipelines for every WGSL integrator, and the uploaded tables.
///
/// Each method has two pipelines per lobe, one per shader of [`SHADERS`].
pub struct BatchIntegrator {
    /// The triangle and the polygon shader, and their SG pipelines per method.
    shaders: Vec<Compiled>,
    /// The same shaders' ASG pipelines.
    asg_shaders: Vec<Compiled>,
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

fn asg_entry_point(method: Method) -> &'static str {
    match method {
        Method::Exact => unreachable!("ASGs have no GPU exact integrator: ASG_METHODS leaves it out"),
        Method::Ltc => "integrate_asg_ltc",
        Method::Taylor => "integrate_asg_taylor",
    }
}

/// Compiles `specs` and one pipeline per method of each.
fn pipelines(
    device: &wgpu::Device,
    sets: &SetLayouts,
    specs: &[ShaderSpec],
    methods: &[Method],
    entry: fn(Method) -> &'static str,
) -> Result<Vec<Compiled>, GpuError> {
    let mut out = Vec::new();
    for spec in specs {
        let shader = Shader::new(device, spec, sets, &[])?;
        let pipelines = methods.iter().map(|&m| (m, shader.compute_pipeline(device, entry(m)))).collect();
        out.push((shader, pipelines));
    }
    Ok(out)
}

/// Oriented unit directions of one case's polygon appended to `verts` (computed in f64: the
/// shader trusts them, `POLYGON_HOST_ORIENTED`); its first index and count, none if degenerate.
fn push_polygon(i: usize, vertices: &[DVec3], verts: &mut Vec<[f32; 4]>) -> Result<(u32, u32), GpuError> {
    if vertices.len() > MAX_POLY_VERTS {
        return Err(GpuError::Unsupported(format!(
            "case {i} has {} vertices; the GPU backend takes at most {MAX_POLY_VERTS}",
            vertices.len()
        )));
    }
    let dirs = crate::math::polygon::oriented_directions(vertices);
    let first = verts.len() as u32;
    verts.extend(dirs.iter().map(|u| [u.x as f32, u.y as f32, u.z as f32, 0.0]));
    Ok((first, dirs.len() as u32))
}

impl BatchIntegrator {
    /// Compiles the batch shaders and uploads `sg_table` (and the embedded GGX table, which the
    /// tables' bind group also holds).
    pub fn new(gpu: &Gpu, sg_table: &SgTable) -> Result<BatchIntegrator, GpuError> {
        let device = &gpu.device;
        let sets = SetLayouts::new(device)?;
        let tables = Tables::new(device, &sets, sg_table, embedded_table())?;
        let shaders = pipelines(device, &sets, &SHADERS, &Method::ALL, entry_point)?;
        let asg_shaders = pipelines(device, &sets, &SHADERS, &ASG_METHODS, asg_entry_point)?;
        Ok(BatchIntegrator { shaders, asg_shaders, tables })
    }

    /// Evaluates every case with `method` on the GPU.
    ///
    /// Vertices are sent as unit directions, oriented counter-clockwise (both computed in
    /// f64): the spherical polygon depends on directions only, this keeps points at any
    /// distance within f32 range, and f32 need not decide a nearly flat polygon's winding.
    /// A λ outside [`LAMBDA_RANGE`] is an error naming the case.
    pub fn run(&self, gpu: &Gpu, method: Method, cases: &[Case]) -> Result<BatchRun, GpuError> {
        let mut gpu_cases = Vec::with_capacity(cases.len().max(1));
        let mut verts: Vec<[f32; 4]> = Vec::new();
        for (i, c) in cases.iter().enumerate() {
            let (first_vertex, vertex_count) = push_polygon(i, &c.vertices, &mut verts)?;
            let (lo, hi) = LAMBDA_RANGE;
            if !(lo..=hi).contains(&c.lambda) {
                return Err(GpuError::Unsupported(format!(
                    "case {i}: lambda {:e} is outside the GPU integrators' range [{lo:e}, {hi:e}]",
                    c.lambda
                )));
            }
            gpu_cases.push(GpuCase {
                axis_lambda: [c.axis.x as f32, c.axis.y as f32, c.axis.z as f32, c.lambda as f32],
                tangent_mu: [0.0; 4],
                first_vertex,
                vertex_count,
                pad: [0; 2],
            });
        }
        let all_triangles = cases.iter().all(|c| c.vertices.len() == 3);
        self.dispatch(gpu, &self.shaders, method, entry_point(method), &gpu_cases, &verts, all_triangles)
    }

    /// Evaluates every ASG case (`(lobe, polygon)`) with `method` (`ltc` or `best`) on the GPU:
    /// vertices as in [`BatchIntegrator::run`], each lobe's frame computed in f64.
    pub fn run_asg(&self, gpu: &Gpu, method: Method, cases: &[(Asg, Vec<DVec3>)]) -> Result<BatchRun, GpuError> {
        if !ASG_METHODS.contains(&method) {
            return Err(GpuError::Unsupported(format!(
                "ASGs have no GPU {} integrator (ltc and best do)",
                method.name()
            )));
        }
        let mut gpu_cases = Vec::with_capacity(cases.len().max(1));
        let mut verts: Vec<[f32; 4]> = Vec::new();
        let (lo, hi) = ASG_SHARPNESS_RANGE;
        for (i, (a, vertices)) in cases.iter().enumerate() {
            if !(lo..=hi).contains(&a.lambda) || !(lo..=hi).contains(&a.mu) {
                return Err(GpuError::Unsupported(format!(
                    "case {i}: lambda {:e} and mu {:e} must be in the GPU ASG integrators' range [{lo:e}, {hi:e}]",
                    a.lambda, a.mu
                )));
            }
            let (first_vertex, vertex_count) = push_polygon(i, vertices, &mut verts)?;
            gpu_cases.push(GpuCase {
                axis_lambda: [a.z.x as f32, a.z.y as f32, a.z.z as f32, a.lambda as f32],
                tangent_mu: [a.x.x as f32, a.x.y as f32, a.x.z as f32, a.mu as f32],
                first_vertex,
                vertex_count,
                pad: [0; 2],
            });
        }
        let all_triangles = cases.iter().all(|(_, v)| v.len() == 3);
        self.dispatch(gpu, &self.asg_shaders, method, asg_entry_point(method), &gpu_cases, &verts, all_triangles)
    }

    /// One dispatch of `entry` over `gpu_cases` with the triangle or the polygon pipeline.
    #[allow(clippy::too_many_arguments)]
    fn dispatch<C: Pod>(
        &self,
        gpu: &Gpu,
        shaders: &[Compiled],
        method: Method,
        entry: &str,
        gpu_cases: &[C],
        verts: &[[f32; 4]],
        all_triangles: bool,
    ) -> Result<BatchRun, GpuError> {
        let workgroup = shaders[0].0.reflection.workgroup_size(entry).map_or(1, |w| w[0]);
        let max_cases = workgroup as usize * gpu.device.limits().max_compute_workgroups_per_dimension as usize;
        if gpu_cases.len() > max_cases {
            return Err(GpuError::Unsupported(format!("{} cases in one batch (at most {max_cases})", gpu_cases.len())));
        }
        if gpu_cases.is_empty() {
            return Ok(BatchRun {
                values: Vec::new(),
                elapsed: Duration::ZERO,
                timed_on_gpu: false,
                triangle_pipeline: false,
            });
        }
        let (shader, pipelines) = &shaders[if all_triangles { 0 } else { 1 }];
        let pipeline = &pipelines.iter().find(|(m, _)| *m == method).expect("every method has a pipeline").1;
        let (cases_bytes, verts_bytes) = (bytemuck::cast_slice(gpu_cases), bytemuck::cast_slice(verts));
        let run = run_batch(gpu, shader, pipeline, entry, &self.tables, gpu_cases.len(), cases_bytes, verts_bytes, 4)?;
        let values = bytemuck::cast_slice::<u8, f32>(&run.bytes).iter().map(|&v| v as f64).collect();
        Ok(BatchRun { values, elapsed: run.elapsed, timed_on_gpu: run.timed_on_gpu, triangle_pipeline: all_triangles })
    }
}
