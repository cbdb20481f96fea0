//! The WGSL GGX LTC evaluation (`wgsl/ggx_ltc.wgsl`, run through the test entry
//! `wgsl/ggx_batch.wgsl` on the adapter wgpu finds: lavapipe in CI) agrees with the f64 Rust
//! mirror (`sgltc::math::ggx_ltc`) to 1e-4 of the directional albedo n1.
//!
//! There is no skipping: without an adapter the test fails and says how to install one.

use bytemuck::{Pod, Zeroable};
use glam::DVec3;
use sgltc::accuracy::Rng;
use sgltc::gpu::batch::GGX_SHADERS;
use sgltc::gpu::bind::{SetLayouts, Shader};
use sgltc::gpu::tables::Tables;
use sgltc::gpu::{dispatch, Gpu};
use sgltc::math::ggx_ltc::polygon_integral_with;
use sgltc::math::ggx_table::GgxTable;
use sgltc::math::sg_table::SgTable;

const MAX_POLY_VERTS: usize = 8;

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct GpuCase {
    o_alpha: [f32; 4],
    f0: [f32; 4],
    first_vertex: u32,
    vertex_count: u32,
    pad: [u32; 2],
}

/// One case, with every input already rounded to f32 (so that both sides see the same).
struct Case {
    vertices: Vec<DVec3>,
    o: DVec3,
    alpha: f64,
    f0: DVec3,
}

fn f32_vec(v: DVec3) -> DVec3 {
    DVec3::new(v.x as f32 as f64, v.y as f32 as f64, v.z as f32 as f64)
}

fn cases() -> Vec<Case> {
    let mut rng = Rng::new(2024);
    let mut out = Vec::new();
    for k in 0..400 {
        // Convex polygons of 3 to 5 vertices around a random centre (mostly above the
        // horizon, some straddling it, a few below), at a random distance.
        let n = if k % 5 == 4 { 3 + (k / 5) % 3 } else { 3 };
        let mut centre = rng.unit_vector();
        centre.z = centre.z.abs() * 1.2 - 0.2;
        let centre = centre.normalize();
        let (t, b) = sgltc::math::frame::basis(centre);
        let size = 0.05 + 1.2 * rng.uniform();
        let dist = 0.1 + 5.0 * rng.uniform();
        let turn = std::f64::consts::TAU * rng.uniform();
        let vertices = (0..n)
            .map(|i| {
                let a = turn + std::f64::consts::TAU * (i as f64 + 0.25 * rng.uniform()) / n as f64;
                f32_vec(dist * (centre + size * (a.cos() * t + a.sin() * b)))
            })
            .collect();
        let mut o = rng.unit_vector();
        o.z = o.z.abs().max(0.02);
        let alpha = (0.01 + 1.1 * rng.uniform()).powi(2).min(1.2);
        let f0 = if k % 3 == 0 { DVec3::ONE } else { DVec3::new(rng.uniform(), rng.uniform(), rng.uniform()) * 0.3 };
        out.push(Case { vertices, o: f32_vec(o.normalize()), alpha: alpha as f32 as f64, f0: f32_vec(f0) });
    }
    // Edge cases: o along the normal, o below the horizon, a polygon seen edge-on, one
    // entirely below the horizon, one holding the normal, grazing view.
    let tri = vec![DVec3::new(0.3, -0.2, 1.0), DVec3::new(0.1, 0.6, 0.9), DVec3::new(-0.5, 0.1, 1.2)];
    let f0 = DVec3::splat(0.04);
    out.push(Case { vertices: tri.clone(), o: DVec3::Z, alpha: 0.3, f0 });
    out.push(Case { vertices: tri.clone(), o: f32_vec(DVec3::new(0.6, 0.0, -0.8)), alpha: 0.3, f0 });
    out.push(Case { vertices: vec![DVec3::X, DVec3::Y, -DVec3::X], o: DVec3::Z, alpha: 0.5, f0 });
    let below = vec![DVec3::new(0.1, 0.0, -1.0), DVec3::new(0.0, 0.1, -1.0), DVec3::new(-0.1, -0.1, -1.0)];
    out.push(Case { vertices: below, o: DVec3::Z, alpha: 0.5, f0 });
    out.push(Case { vertices: tri.clone(), o: f32_vec(DVec3::new(0.999, 0.0, 0.0447).normalize()), alpha: 0.1, f0 });
    out
}

fn gpu() -> Gpu {
    Gpu::new_blocking().unwrap_or_else(|e| panic!("{e}"))
}

/// Runs `ggx_ltc_batch` on every case; returns RGB per case.
/// `max_verts` specialises `MAX_POLY_VERTS` (3: the renderer's triangles).
fn run_gpu(gpu: &Gpu, table: &GgxTable, cases: &[Case], max_verts: usize) -> Vec<[f32; 4]> {
    let device = &gpu.device;
    let spec = match max_verts {
        3 => GGX_SHADERS[0],
        _ => GGX_SHADERS[1],
    };
    assert!(spec.constants[0].1 == format!("{max_verts}u"));
    let sets = SetLayouts::new(device).unwrap_or_else(|e| panic!("{e}"));
    let shader = Shader::new(device, &spec, &sets, &[]).unwrap_or_else(|e| panic!("{e}"));
    let pipeline = shader.compute_pipeline(device, "ggx_ltc_batch");
    let mut gpu_cases = Vec::new();
    let mut verts: Vec<[f32; 4]> = Vec::new();
    for c in cases {
        assert!(c.vertices.len() <= max_verts);
        gpu_cases.push(GpuCase {
            o_alpha: [c.o.x as f32, c.o.y as f32, c.o.z as f32, c.alpha as f32],
            f0: [c.f0.x as f32, c.f0.y as f32, c.f0.z as f32, 0.0],
            first_vertex: verts.len() as u32,
            vertex_count: c.vertices.len() as u32,
            pad: [0; 2],
        });
        verts.extend(c.vertices.iter().map(|v| [v.x as f32, v.y as f32, v.z as f32, 0.0]));
    }
    let sg = SgTable::embedded().unwrap();
    let tables = Tables::new(device, &sets, &sg, table).unwrap_or_else(|e| panic!("{e}"));
    let (c, v) = (bytemuck::cast_slice(&gpu_cases), bytemuck::cast_slice(&verts));
    let run = dispatch::run_batch(gpu, &shader, &pipeline, "ggx_ltc_batch", &tables, cases.len(), c, v, 16)
        .unwrap_or_else(|e| panic!("{e}"));
    bytemuck::cast_slice::<u8, [f32; 4]>(&run.bytes).to_vec()
}

/// Largest `|GPU − Rust| / n1` and its case index; the number of cases that see the lobe.
fn compare(table: &GgxTable, cases: &[Case], results: &[[f32; 4]]) -> ((f64, usize), usize) {
    let mut worst = (0.0f64, 0usize);
    let mut nonzero = 0;
    for (i, c) in cases.iter().enumerate() {
        let cpu = polygon_integral_with(table, &c.vertices, c.o, c.alpha, c.f0);
        let g = DVec3::new(results[i][0] as f64, results[i][1] as f64, results[i][2] as f64);
        assert!(g.is_finite(), "case {i}: GPU gave {g}");
        let n1 = table.lookup(c.alpha, c.o.z.max(0.0)).n1;
        let err = (g - cpu).abs().max_element() / n1;
        if cpu.max_element() > 1e-3 * n1 {
            nonzero += 1;
        }
        if err > worst.0 {
            worst = (err, i);
        }
    }
    (worst, nonzero)
}

#[test]
fn wgsl_ggx_ltc_agrees_with_rust() {
    let gpu = gpu();
    eprintln!("adapter: {}", gpu.describe());
    let table = GgxTable::embedded().unwrap();
    let cases = cases();
    let results = run_gpu(&gpu, &table, &cases, MAX_POLY_VERTS);
    let ((err, i), nonzero) = compare(&table, &cases, &results);
    let c = &cases[i];
    eprintln!(
        "max |GPU − Rust| / n1 = {err:.2e} over {} cases ({nonzero} with a visible share of the lobe); worst: case {i}, \
         alpha {}, cos_o {}",
        cases.len(),
        c.alpha,
        c.o.z
    );
    assert!(nonzero > 100, "too few cases see the lobe ({nonzero})");
    assert!(
        err <= 1e-4,
        "case {i}: GPU {:?} vs Rust {}",
        results[i],
        polygon_integral_with(&table, &c.vertices, c.o, c.alpha, c.f0)
    );
    // The edge cases: o below the horizon, the edge-on and the hidden polygon give zero.
    let n = cases.len();
    for k in [n - 4, n - 3, n - 2] {
        assert_eq!(results[k], [0.0; 4], "edge case {k}");
    }
    // The same for triangles with the shader specialised to MAX_POLY_VERTS = 3 (its clipped
    // polygons hold 6 vertices; two clips of a triangle need 5).
    let triangles: Vec<Case> = cases.into_iter().filter(|c| c.vertices.len() == 3).collect();
    let results = run_gpu(&gpu, &table, &triangles, 3);
    let ((err3, i3), _) = compare(&table, &triangles, &results);
    eprintln!("triangles, MAX_POLY_VERTS = 3: max |GPU − Rust| / n1 = {err3:.2e} over {}", triangles.len());
    assert!(err3 <= 1e-4, "triangle case {i3}: GPU {:?}", results[i3]);
}
