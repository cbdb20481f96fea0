//! `sgltc bench-accuracy`: error against `exact` and cost, per λ band and method.

use super::Failure;
use sgltc::accuracy::{band_cases, rms_max, BANDS};
use sgltc::gpu::batch::BatchIntegrator;
use sgltc::gpu::Gpu;
use sgltc::math::method::{integrate, Method};
use sgltc::math::polygon::Case;
use sgltc::math::sg::lobe_total;
use sgltc::math::sg_table::SgTable;
use std::path::Path;
use std::time::{Duration, Instant};

struct Row {
    band: (f64, f64),
    method: Method,
    rms: f64,
    max: f64,
    cpu_ns: f64,
    gpu_ns: Option<f64>,
    gpu_rms: Option<f64>,
}

pub fn run(count: usize, gpu_batch: usize, seed: u64, json: Option<&Path>, cpu_only: bool) -> Result<(), Failure> {
    if count == 0 || gpu_batch == 0 {
        return Err(Failure::Input("--count and --gpu-batch must be at least 1".into()));
    }
    let table = SgTable::embedded().map_err(|e| Failure::Runtime(e.to_string()))?;
    let gpu = if cpu_only {
        None
    } else {
        let gpu = Gpu::new_blocking().map_err(|e| Failure::Runtime(format!("{e} (or pass --cpu-only)")))?;
        let batch = BatchIntegrator::new(&gpu, &table).map_err(|e| Failure::Runtime(e.to_string()))?;
        Some((gpu, batch))
    };
    let adapter = gpu.as_ref().map(|(g, _)| g.describe()).unwrap_or_else(|| "none (--cpu-only)".into());
    println!("sgltc bench-accuracy: {count} random triangles per λ band (seed {seed}); GPU batches of {gpu_batch}");
    let timing = match &gpu {
        Some((g, _)) if g.timestamps => "GPU times from timestamp queries",
        Some(_) => "GPU times are wall time of submit + wait (no timestamp queries)",
        None => "",
    };
    println!("adapter: {adapter}; {timing}");
    println!("error = |I − I_exact| / (2π/λ (1 − e^(−2λ))), the SG's total");
    let mut rows = Vec::new();
    for (b, &band) in BANDS.iter().enumerate() {
        eprintln!("band {:?}: CPU ...", band);
        let cases = band_cases(seed.wrapping_mul(1000) + b as u64, band, count);
        let totals: Vec<f64> = cases.iter().map(|c| lobe_total(c.lambda)).collect();
        // All CPU timings first (the best of three), so that GPU worker threads of a
        // software adapter cannot steal the core they run on.
        let cpu: Vec<(Vec<f64>, Duration)> = Method::ALL.iter().map(|&m| cpu_eval(m, &cases, &table)).collect();
        // The reference is the exact method's row, computed once.
        let exact = cpu[Method::ALL.iter().position(|&m| m == Method::Exact).unwrap_or(0)].0.clone();
        for (method, (values, cpu_time)) in Method::ALL.into_iter().zip(cpu) {
            let errors: Vec<f64> =
                values.iter().zip(&exact).zip(&totals).map(|((v, e), t)| (v - e).abs() / t).collect();
            let (rms, max) = rms_max(&errors);
            let (mut gpu_ns, mut gpu_rms) = (None, None);
            if let Some((g, batch)) = &gpu {
                eprintln!("band {:?}: GPU {} ...", band, method.name());
                let run = batch.run(g, method, &cases).map_err(|e| Failure::Runtime(e.to_string()))?;
                let errs: Vec<f64> =
                    run.values.iter().zip(&exact).zip(&totals).map(|((v, e), t)| (v - e).abs() / t).collect();
                gpu_rms = Some(rms_max(&errs).0);
                gpu_ns = Some(gpu_time_per_case(g, batch, method, &cases, gpu_batch)?);
            }
            rows.push(Row {
                band,
                method,
                rms,
                max,
                cpu_ns: cpu_time.as_secs_f64() * 1e9 / cases.len() as f64,
                gpu_ns,
                gpu_rms,
            });
        }
    }
    print_rows(&rows);
    if let Some(path) = json {
        let doc = serde_json::json!({
            "adapter": adapter,
            "count_per_band": count,
            "seed": seed,
            "rows": rows.iter().map(|r| serde_json::json!({
                "band": [r.band.0, r.band.1], "method": r.method.name(), "rms": r.rms, "max": r.max,
                "cpu_ns_per_triangle": r.cpu_ns, "gpu_ns_per_triangle": r.gpu_ns, "gpu_rms": r.gpu_rms,
            })).collect::<Vec<_>>(),
        });
        let text = serde_json::to_string_pretty(&doc).map_err(|e| Failure::Runtime(e.to_string()))?;
        super::write_atomic(path, text.as_bytes())?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

fn cpu_eval(method: Method, cases: &[Case], table: &SgTable) -> (Vec<f64>, Duration) {
    let mut best = Duration::MAX;
    let mut values = Vec::new();
    for _ in 0..3 {
        let start = Instant::now();
        values = cases.iter().map(|c| integrate(method, c, table)).collect();
        best = best.min(start.elapsed());
    }
    (values, best)
}

/// Median over five runs (after a warm-up) of a batch of `n` cases (the band's, repeated).
fn gpu_time_per_case(
    gpu: &Gpu,
    batch: &BatchIntegrator,
    method: Method,
    cases: &[Case],
    n: usize,
) -> Result<f64, Failure> {
    median_time_per_case(cases, n, |big| batch.run(gpu, method, big))
}

/// Median over five runs (after a warm-up) of `run` on `n` cases (`cases`, repeated), in
/// nanoseconds per case: the GPU timing of both lobes' batches.
pub(super) fn median_time_per_case<T: Clone>(
    cases: &[T],
    n: usize,
    run: impl Fn(&[T]) -> Result<sgltc::gpu::batch::BatchRun, sgltc::gpu::GpuError>,
) -> Result<f64, Failure> {
    let big: Vec<T> = cases.iter().cycle().take(n).cloned().collect();
    let mut times = Vec::new();
    for i in 0..6 {
        let r = run(&big).map_err(|e| Failure::Runtime(e.to_string()))?;
        if i > 0 {
            times.push(r.elapsed.as_secs_f64());
        }
    }
    times.sort_by(f64::total_cmp);
    Ok(times[2] * 1e9 / n as f64)
}

fn print_rows(rows: &[Row]) {
    println!();
    println!(
        "{:<12} {:<8} {:>10} {:>10} {:>11} {:>11} {:>10}",
        "λ band", "method", "RMS err", "max err", "CPU ns/tri", "GPU ns/tri", "GPU RMS"
    );
    for r in rows {
        let opt = |v: Option<f64>, prec: usize| v.map(|x| format!("{x:.prec$}")).unwrap_or_else(|| "-".into());
        println!(
            "{:<12} {:<8} {:>10.2e} {:>10.2e} {:>11.0} {:>11} {:>10}",
            format!("{}–{}", r.band.0, r.band.1),
            r.method.name(),
            r.rms,
            r.max,
            r.cpu_ns,
            opt(r.gpu_ns, 1),
            r.gpu_rms.map(|x| format!("{x:.2e}")).unwrap_or_else(|| "-".into())
        );
    }
    println!();
    println!("cost ratios in the same run (per triangle):");
    for band in BANDS {
        let find = |m: Method| rows.iter().find(|r| r.band == band && r.method == m);
        if let (Some(l), Some(t), Some(e)) = (find(Method::Ltc), find(Method::Taylor), find(Method::Exact)) {
            let gpu = match (t.gpu_ns, l.gpu_ns, e.gpu_ns) {
                (Some(t), Some(l), Some(e)) => format!("GPU taylor/ltc {:.2}, ltc/exact {:.3}", t / l, l / e),
                _ => "GPU -".into(),
            };
            println!(
                "  {:<12} CPU taylor/ltc {:.2}, ltc/exact {:.3}; {gpu}",
                format!("{}–{}", band.0, band.1),
                t.cpu_ns / l.cpu_ns,
                l.cpu_ns / e.cpu_ns
            );
        }
    }
}
