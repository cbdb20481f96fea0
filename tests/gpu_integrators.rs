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

#[test]
fn wgsl_asg_integrators_agree_with_rust() {
    use sgltc::accuracy::{asg_band_cases, ASG_RATIO_BANDS};
    use sgltc::gpu::batch::ASG_METHODS;
    use sgltc::math::asg::Asg;
    use sgltc::math::asg_method;
    use sgltc::math::asg_table::AsgTable;
    let gpu = gpu();
    let batch = BatchIntegrator::new(&gpu, &SgTable::embedded().unwrap()).unwrap();
    let table = AsgTable::embedded().unwrap();
    let mut cases = Vec::new();
    for (i, band) in BANDS.iter().enumerate() {
        for (j, ratio) in ASG_RATIO_BANDS.iter().enumerate() {
            cases.extend(asg_band_cases(200 + 10 * i as u64 + j as u64, *band, *ratio, 300));
        }
    }
    // Beyond the table (μ/λ below its first column, λ past its last row), a polygon behind
    // the lobe, one straddling its horizon, and a pentagon.
    let z = DVec3::Z;
    let tri = vec![DVec3::new(0.1, 0.0, 1.0), DVec3::new(0.0, 0.1, 1.0), DVec3::new(-0.1, -0.1, 1.0)];
    let lobe = |l: f64, m: f64| Asg::new(DVec3::new(0.1, 0.2, 1.0), DVec3::X, l, m).unwrap();
    cases.push((lobe(300.0, 0.5), tri.clone()));
    cases.push((lobe(1e5, 2e4), tri.clone()));
    cases.push((lobe(20.0, 5.0), tri.iter().map(|v| -*v).collect()));
    cases
        .push((lobe(3.0, 1.0), vec![DVec3::new(0.0, 0.0, -1.0), DVec3::new(1.0, 0.0, 0.2), DVec3::new(0.0, 1.0, 0.3)]));
    let pentagon: Vec<DVec3> = (0..5)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 5.0;
            DVec3::new(0.3 * a.cos(), 0.3 * a.sin(), 1.0)
        })
        .collect();
    cases.push((Asg::new(z, DVec3::new(1.0, 1.0, 0.0), 40.0, 6.0).unwrap(), pentagon));
    let triangles: Vec<(Asg, Vec<DVec3>)> = cases.iter().filter(|(_, v)| v.len() == 3).cloned().collect();
    for (cases, triangle_pipeline) in [(&cases, false), (&triangles, true)] {
        for method in ASG_METHODS {
            let run = batch.run_asg(&gpu, method, cases).unwrap();
            assert_eq!(run.triangle_pipeline, triangle_pipeline);
            let mut worst = (0.0, 0);
            for (i, (a, v)) in cases.iter().enumerate() {
                assert!(run.values[i].is_finite(), "{} case {i}: GPU gave {}", method.name(), run.values[i]);
                let err = (run.values[i] - asg_method::integrate(method, a, v, &table)).abs() / a.total();
                if err > worst.0 {
                    worst = (err, i);
                }
            }
            let (err, i) = worst;
            let (a, v) = &cases[i];
            eprintln!(
                "asg {} (triangle pipeline {triangle_pipeline}): max |GPU − Rust| / total = {err:.2e} (case {i}, λ {} μ {})",
                method.name(),
                a.lambda,
                a.mu
            );
            assert!(
                err <= 1e-4,
                "asg {}: case {i} {a:?} {v:?}: GPU {} vs Rust {}",
                method.name(),
                run.values[i],
                asg_method::integrate(method, a, v, &table)
            );
        }
    }
    assert!(batch.run_asg(&gpu, Method::Exact, &triangles).is_err(), "no GPU exact ASG integrator");
}
