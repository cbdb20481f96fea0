//! `sgltc bench-accuracy --lobe asg`: error against `exact` and cost, per λ band, anisotropy
//! band and method, for anisotropic SGs.

use super::Failure;
use glam::DVec3;
use sgltc::accuracy::{asg_band_cases, rms_max, ASG_RATIO_BANDS, BANDS};
use sgltc::math::asg::Asg;
use sgltc::math::asg_method::integrate;
use sgltc::math::asg_table::AsgTable;
use sgltc::math::method::Method;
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
}

pub fn run(count: usize, seed: u64, json: Option<&Path>) -> Result<(), Failure> {
    if count == 0 {
        return Err(Failure::Input("--count must be at least 1".into()));
    }
    let table = AsgTable::embedded().map_err(|e| Failure::Runtime(e.to_string()))?;
    println!(
        "sgltc bench-accuracy --lobe asg: {count} random triangles per λ band and anisotropy band (seed {seed}); \
         CPU only"
    );
    println!("error = |I − I_exact| / the ASG's total");
    let mut rows = Vec::new();
    for (b, &band) in BANDS.iter().enumerate() {
        for (r, &ratio) in ASG_RATIO_BANDS.iter().enumerate() {
            eprintln!("band {band:?}, mu/lambda {ratio:?} ...");
            let cases = asg_band_cases(seed.wrapping_mul(1000) + 10 * b as u64 + r as u64, band, ratio, count);
            let totals: Vec<f64> = cases.iter().map(|(a, _)| a.total()).collect();
            let (exact, _) = cpu_eval(Method::Exact, &cases, &table);
            for method in Method::ALL {
                let (values, time) = cpu_eval(method, &cases, &table);
                let errors: Vec<f64> =
                    values.iter().zip(&exact).zip(&totals).map(|((v, e), t)| (v - e).abs() / t).collect();
                let (rms, max) = rms_max(&errors);
                let k = (0..errors.len()).max_by(|&a, &b| errors[a].total_cmp(&errors[b])).unwrap_or(0);
                let worst = (cases[k].0.lambda, cases[k].0.mu / cases[k].0.lambda);
                let cpu_ns = time.as_secs_f64() * 1e9 / cases.len() as f64;
                rows.push(Row { band, ratio, method, rms, max, worst, cpu_ns });
            }
        }
    }
    print_rows(&rows);
    if let Some(path) = json {
        let doc = serde_json::json!({
            "lobe": "asg",
            "count_per_band": count,
            "seed": seed,
            "rows": rows.iter().map(|r| serde_json::json!({
                "band": [r.band.0, r.band.1], "ratio": [r.ratio.0, r.ratio.1], "method": r.method.name(),
                "rms": r.rms, "max": r.max, "max_at": {"lambda": r.worst.0, "ratio": r.worst.1},
                "cpu_ns_per_triangle": r.cpu_ns,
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

fn print_rows(rows: &[Row]) {
    println!();
    println!(
        "{:<12} {:<10} {:<8} {:>10} {:>10} {:>18} {:>11}",
        "λ band", "μ/λ", "method", "RMS err", "max err", "max at (λ, μ/λ)", "CPU ns/tri"
    );
    for r in rows {
        println!(
            "{:<12} {:<10} {:<8} {:>10.2e} {:>10.2e} {:>18} {:>11.0}",
            format!("{}–{}", r.band.0, r.band.1),
            format!("{}–{}", r.ratio.0, r.ratio.1),
            r.method.name(),
            r.rms,
            r.max,
            if r.max > 0.0 { format!("({:.3}, {:.3})", r.worst.0, r.worst.1) } else { "-".into() },
            r.cpu_ns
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
}
