//! `sgltc bench-accuracy --lobe asg`: error against `exact` and cost, per λ band, anisotropy
//! band and method, for anisotropic SGs.

use super::bench_accuracy::median_time_per_case;
use super::Failure;
use glam::DVec3;
use sgltc::accuracy::{asg_band_cases, band_cases, rms_max, ASG_RATIO_BANDS, BANDS};
use sgltc::gpu::batch::{BatchIntegrator, ASG_METHODS};
use sgltc::gpu::Gpu;
use sgltc::math::asg::Asg;
use sgltc::math::asg_method::integrate;
use sgltc::math::asg_table::AsgTable;
use sgltc::math::method::Method;
use sgltc::math::sg_table::SgTable;
use std::path::Path;
use std::time::{Duration, Instant};

struct Row {
    band: (f64, f64),
    ratio: (f64, f64),
    method: Method,
    rms: f64,
    max: f64,
    /// λ and μ/λ of the case with the largest error.
    worst: (f64, f64),
    cpu_ns: f64,
    /// GPU time per case and the GPU values' RMS error (ltc and best only).
    gpu_ns: Option<f64>,
    gpu_rms: Option<f64>,
}

/// The SG `best` on SG triangles of a λ band, timed in the same run: the cost baseline.
struct SgBaseline {
    band: (f64, f64),
    gpu_ns: f64,
}

pub fn run(count: usize, gpu_batch: usize, seed: u64, json: Option<&Path>, cpu_only: bool) -> Result<(), Failure> {
    if count == 0 || gpu_batch == 0 {
        return Err(Failure::Input("--count and --gpu-batch must be at least 1".into()));
    }
    let table = AsgTable::embedded().map_err(|e| Failure::Runtime(e.to_string()))?;
    let gpu = if cpu_only {
        None
    } else {
        let gpu = Gpu::new_blocking().map_err(|e| Failure::Runtime(format!("{e} (or pass --cpu-only)")))?;
        let sg = SgTable::embedded().map_err(|e| Failure::Runtime(e.to_string()))?;
        let batch = BatchIntegrator::new(&gpu, &sg).map_err(|e| Failure::Runtime(e.to_string()))?;
        Some((gpu, batch))
    };
    let adapter = gpu.as_ref().map(|(g, _)| g.describe()).unwrap_or_else(|| "none (--cpu-only)".into());
    println!(
        "sgltc bench-accuracy --lobe asg: {count} random triangles per λ band and anisotropy band (seed {seed}); \
         GPU batches of {gpu_batch}"
    );
    println!("adapter: {adapter}");
    println!("error = |I − I_exact| / the ASG's total");
    let mut rows = Vec::new();
    let mut baselines = Vec::new();
    for (b, &band) in BANDS.iter().enumerate() {
        for (r, &ratio) in ASG_RATIO_BANDS.iter().enumerate() {
            eprintln!("band {band:?}, mu/lambda {ratio:?} ...");
            let cases = asg_band_cases(seed.wrapping_mul(1000) + 10 * b as u64 + r as u64, band, ratio, count);
            let totals: Vec<f64> = cases.iter().map(|(a, _)| a.total()).collect();
            // CPU timings first, so that a software adapter's worker threads cannot steal
            // the core they run on.
            let cpu: Vec<(Vec<f64>, Duration)> = Method::ALL.iter().map(|&m| cpu_eval(m, &cases, &table)).collect();
            // The reference is the exact method's row, computed once.
            let exact = cpu[Method::ALL.iter().position(|&m| m == Method::Exact).unwrap_or(0)].0.clone();
            let error = |values: &[f64]| -> Vec<f64> {
                values.iter().zip(&exact).zip(&totals).map(|((v, e), t)| (v - e).abs() / t).collect()
            };
            for (method, (values, time)) in Method::ALL.into_iter().zip(cpu) {
                let errors = error(&values);
                let (rms, max) = rms_max(&errors);
                let k = (0..errors.len()).max_by(|&a, &b| errors[a].total_cmp(&errors[b])).unwrap_or(0);
                let worst = (cases[k].0.lambda, cases[k].0.mu / cases[k].0.lambda);
                let cpu_ns = time.as_secs_f64() * 1e9 / cases.len() as f64;
                let (mut gpu_ns, mut gpu_rms) = (None, None);
                if let (Some((g, batch)), true) = (&gpu, ASG_METHODS.contains(&method)) {
                    let run = batch.run_asg(g, method, &cases).map_err(|e| Failure::Runtime(e.to_string()))?;
                    gpu_rms = Some(rms_max(&error(&run.values)).0);
                    gpu_ns = Some(median_time_per_case(&cases, gpu_batch, |big| batch.run_asg(g, method, big))?);
                }
                rows.push(Row { band, ratio, method, rms, max, worst, cpu_ns, gpu_ns, gpu_rms });
            }
        }
        if let Some((g, batch)) = &gpu {
            let sg_cases = band_cases(seed.wrapping_mul(1000) + b as u64, band, count);
            let gpu_ns = median_time_per_case(&sg_cases, gpu_batch, |big| batch.run(g, Method::Taylor, big))?;
            baselines.push(SgBaseline { band, gpu_ns });
        }
    }
    print_rows(&rows, &baselines);
    if let Some(path) = json {
        let doc = serde_json::json!({
            "lobe": "asg",
            "adapter": adapter,
            "count_per_band": count,
            "seed": seed,
            "rows": rows.iter().map(|r| serde_json::json!({
                "band": [r.band.0, r.band.1], "ratio": [r.ratio.0, r.ratio.1], "method": r.method.name(),
                "rms": r.rms, "max": r.max, "max_at": {"lambda": r.worst.0, "ratio": r.worst.1},
                "cpu_ns_per_triangle": r.cpu_ns, "gpu_ns_per_triangle": r.gpu_ns, "gpu_rms": r.gpu_rms,
            })).collect::<Vec<_>>(),
            "sg_best_gpu_ns_per_triangle": baselines.iter().map(|b| serde_json::json!({
                "band": [b.band.0, b.band.1], "gpu_ns_per_triangle": b.gpu_ns,
            })).collect::<Vec<_>>(),
        });
        let text = serde_json::to_string_pretty(&doc).map_err(|e| Failure::Runtime(e.to_string()))?;
        super::write_atomic(path, text.as_bytes())?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

/// The best of three timed passes (the exact method, slow, is timed once).
fn cpu_eval(method: Method, cases: &[(Asg, Vec<DVec3>)], table: &AsgTable) -> (Vec<f64>, Duration) {
    let mut best = Duration::MAX;
    let mut values = Vec::new();
    let passes = if method == Method::Exact { 1 } else { 3 };
    for _ in 0..passes {
        let start = Instant::now();
        values = cases.iter().map(|(a, v)| integrate(method, a, v, table)).collect();
        best = best.min(start.elapsed());
    }
    (values, best)
}

fn print_rows(rows: &[Row], baselines: &[SgBaseline]) {
    let opt = |v: Option<f64>, f: &dyn Fn(f64) -> String| v.map(f).unwrap_or_else(|| "-".into());
    println!();
    println!(
        "{:<12} {:<10} {:<8} {:>10} {:>10} {:>18} {:>11} {:>11} {:>10}",
        "λ band", "μ/λ", "method", "RMS err", "max err", "max at (λ, μ/λ)", "CPU ns/tri", "GPU ns/tri", "GPU RMS"
    );
    for r in rows {
        println!(
            "{:<12} {:<10} {:<8} {:>10.2e} {:>10.2e} {:>18} {:>11.0} {:>11} {:>10}",
            format!("{}–{}", r.band.0, r.band.1),
            format!("{}–{}", r.ratio.0, r.ratio.1),
            r.method.name(),
            r.rms,
            r.max,
            if r.max > 0.0 { format!("({:.3}, {:.3})", r.worst.0, r.worst.1) } else { "-".into() },
            r.cpu_ns,
            opt(r.gpu_ns, &|x| format!("{x:.1}")),
            opt(r.gpu_rms, &|x| format!("{x:.2e}")),
        );
    }
    println!();
    let worst = |m: Method| {
        rows.iter()
            .filter(|r| r.method == m && r.band.0 >= 2.0)
            .fold((0.0f64, 0.0f64), |(a, b), r| (a.max(r.rms), b.max(r.max)))
    };
    for m in [Method::Ltc, Method::Taylor] {
        let (rms, max) = worst(m);
        println!("{} over λ in [2, 1e4], every anisotropy band: worst RMS {rms:.2e}, worst max {max:.2e}", m.name());
    }
    if !baselines.is_empty() {
        println!();
        println!("GPU cost of ASG best against SG best (SG triangles of the same λ band), same run:");
        for b in baselines {
            let asg: Vec<f64> = rows
                .iter()
                .filter(|r| r.band == b.band && r.method == Method::Taylor)
                .filter_map(|r| r.gpu_ns)
                .collect();
            let ratios: Vec<String> = asg.iter().map(|a| format!("{:.2}", a / b.gpu_ns)).collect();
            println!(
                "  {:<12} SG best {:.1} ns/tri; ASG best / SG best per anisotropy band: {}",
                format!("{}–{}", b.band.0, b.band.1),
                b.gpu_ns,
                ratios.join(", ")
            );
        }
    }
}
