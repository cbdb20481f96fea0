//! The WGSL integrators, run on the adapter wgpu finds (lavapipe in CI), agree with the
//! Rust (f64) integrators to 1e-4 of the lobe total.
//!
//! There is no skipping: without an adapter these tests fail and say how to install one.

use glam::DVec3;
use sgltc::accuracy::{band_cases, BANDS};
use sgltc::gpu::batch::BatchIntegrator;
use sgltc::gpu::Gpu;
use sgltc::math::method::{integrate, Method};
use sgltc::math::polygon::Case;
use sgltc::math::sg::lobe_total;
use sgltc::math::sg_table::SgTable;

fn gpu() -> Gpu {
    Gpu::new_blocking().unwrap_or_else(|e| panic!("{e}"))
}

fn cases() -> Vec<Case> {
    let mut cases = Vec::new();
    for (i, band) in BANDS.iter().enumerate() {
        cases.extend(band_cases(100 + i as u64, *band, 1500));
    }
    // Degenerate but valid: the shading point in the polygon's plane, a polygon behind the
    // lobe, a sliver, a vertex on the axis and one at the antipode, a pentagon.
    let z = DVec3::Z;
    let mut extra = vec![
        Case::new(5.0, z, vec![DVec3::X, DVec3::Y, -DVec3::X]).unwrap(),
        Case::new(50.0, z, vec![DVec3::new(0.1, 0.0, -1.0), DVec3::new(0.0, 0.1, -1.0), DVec3::new(-0.1, -0.1, -1.0)])
            .unwrap(),
        Case::new(20.0, z, vec![DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.3, 0.0, 1.0), DVec3::new(0.6, 1e-7, 1.0)])
            .unwrap(),
        Case::new(300.0, z, vec![DVec3::new(0.0, 0.0, 2.0), DVec3::new(0.05, 0.0, 1.0), DVec3::new(0.0, 0.05, 1.0)])
            .unwrap(),
        Case::new(0.7, z, vec![DVec3::new(0.0, 0.0, -1.0), DVec3::new(1.0, 0.0, 0.2), DVec3::new(0.0, 1.0, 0.3)])
            .unwrap(),
    ];
    let pentagon = (0..5)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 5.0;
            DVec3::new(0.4 * a.cos(), 0.4 * a.sin(), 1.0)
        })
        .collect();
    extra.push(Case::new(8.0, DVec3::new(0.2, 0.1, 1.0), pentagon).unwrap());
    cases.extend(extra);
    cases
}

#[test]
fn wgsl_integrators_agree_with_rust() {
    let gpu = gpu();
    eprintln!("adapter: {}", gpu.describe());
    let table = SgTable::embedded().unwrap();
    let batch = BatchIntegrator::new(&gpu, &table).unwrap();
    let all = cases();
    let triangles: Vec<Case> = all.iter().filter(|c| c.vertices.len() == 3).cloned().collect();
    // The polygon pipeline (the pentagon is in the batch), then the triangle-specialised one.
    for (cases, triangle_pipeline) in [(&all, false), (&triangles, true)] {
        for method in Method::ALL {
            let run = batch.run(&gpu, method, cases).unwrap();
            assert_eq!(run.triangle_pipeline, triangle_pipeline);
            let mut worst = (0.0, 0);
            for (i, c) in cases.iter().enumerate() {
                let cpu = integrate(method, c, &table);
                let err = (run.values[i] - cpu).abs() / lobe_total(c.lambda);
                assert!(run.values[i].is_finite(), "{} case {i}: GPU gave {}", method.name(), run.values[i]);
                if err > worst.0 {
                    worst = (err, i);
                }
            }
            let (err, i) = worst;
            let which = if triangle_pipeline { "triangle pipeline" } else { "polygon pipeline" };
            eprintln!(
                "{} ({which}): max |GPU − Rust| / total = {err:.2e} (case {i}, λ = {})",
                method.name(),
                cases[i].lambda
            );
            assert!(
                err <= 1e-4,
                "{}: case {i} {:?}: GPU {} vs Rust {}",
                method.name(),
                cases[i],
                run.values[i],
                integrate(method, &cases[i], &table)
            );
        }
    }
}
