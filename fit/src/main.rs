//! `sgltc-fit fit [--out FILE] [--ggx-out FILE]` writes the SG→LTC table and the GGX LTC
//! table; `sgltc-fit report [--plots DIR] [--table FILE] [--ggx-table FILE]` prints one JSON
//! object of accuracy figures and writes the figures.

use sgltc::math::ggx_table::GgxTable;
use sgltc::math::sg_table::SgTable;
use sgltc::progress::Progress;
use sgltc_fit::{ggx, paper, report, taylor};
use std::path::PathBuf;
use std::process::ExitCode;

const DEFAULT_TABLE: &str = "assets/sg_table.json";
const DEFAULT_GGX_TABLE: &str = "assets/ggx_table.json";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("sgltc-fit: {e}");
            ExitCode::FAILURE
        }
    }
}

fn flag(args: &[String], name: &str) -> Result<Option<String>, String> {
    match args.iter().position(|a| a == name) {
        None => Ok(None),
        Some(i) => args.get(i + 1).cloned().map(Some).ok_or_else(|| format!("{name} needs a value")),
    }
}

fn run(args: &[String]) -> Result<(), String> {
    match args.first().map(String::as_str) {
        Some("fit") => {
            let out = PathBuf::from(flag(args, "--out")?.unwrap_or_else(|| DEFAULT_TABLE.into()));
            let bar = Progress::new(0, "λ samples");
            let table = sgltc_fit::fit_table(|done, total| {
                bar.set(done as u64, total as u64);
                if done == 1 {
                    bar.note(&format!("fit: {total} λ samples"));
                }
            });
            bar.finish();
            write_atomic(&out, table.to_json().as_bytes())?;
            eprintln!("fit: wrote {}", out.display());
            let ggx_out = PathBuf::from(flag(args, "--ggx-out")?.unwrap_or_else(|| DEFAULT_GGX_TABLE.into()));
            let start = std::time::Instant::now();
            let bar = Progress::new(0, "GGX roughness rows");
            let ggx_table = ggx::fit_table(|done, total| {
                bar.set(done as u64, total as u64);
                if done % 8 == 0 || done == total {
                    bar.note(&format!(
                        "fit: {done}/{total} GGX roughness rows ({:.1} s)",
                        start.elapsed().as_secs_f64()
                    ));
                }
            });
            bar.finish();
            write_atomic(&ggx_out, ggx_table.to_json().as_bytes())?;
            eprintln!("fit: wrote {} in {:.1} s", ggx_out.display(), start.elapsed().as_secs_f64());
            Ok(())
        }
        Some("report") => {
            let path = flag(args, "--table")?.unwrap_or_else(|| DEFAULT_TABLE.into());
            let text = std::fs::read_to_string(&path).map_err(|e| format!("cannot read table {path}: {e}"))?;
            let table = SgTable::from_json(&text).map_err(|e| format!("{path}: {e}"))?;
            let plots = flag(args, "--plots")?.map(PathBuf::from);
            let mut json = report_json(&table, plots.as_deref())?;
            let ggx_path = flag(args, "--ggx-table")?.unwrap_or_else(|| DEFAULT_GGX_TABLE.into());
            let text = std::fs::read_to_string(&ggx_path).map_err(|e| format!("cannot read table {ggx_path}: {e}"))?;
            let ggx_table = GgxTable::from_json(&text).map_err(|e| format!("{ggx_path}: {e}"))?;
            json["ggx"] = ggx_report(&ggx_table, plots.as_deref())?;
            let json = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?;
            use std::io::Write;
            // A closed pipe (`| head`) is not an error worth a panic.
            let _ = writeln!(std::io::stdout(), "{json}");
            Ok(())
        }
        _ => Err("usage: sgltc-fit fit [--out FILE] [--ggx-out FILE] | report [--table FILE] [--ggx-table FILE] \
                  [--plots DIR]"
            .into()),
    }
}

fn report_json(table: &SgTable, plots: Option<&std::path::Path>) -> Result<serde_json::Value, String> {
    let figures = match plots {
        Some(dir) => sgltc_fit::figures::write_all(table, dir)?.iter().map(|p| p.display().to_string()).collect(),
        None => Vec::new(),
    };
    let a10 = table.paper_a(10.0);
    let a50 = table.paper_a(50.0);
    let mut rows = Vec::new();
    let (mut worst_paper, mut worst_taylor) = (0.0f64, 0.0f64);
    let mut l = 0.5f64;
    while l <= 1e4 * 1.0001 {
        let wp = report::worst_region_error(l, report::paper_model(table.paper_a(l)));
        let p = table.taylor(l);
        let wt = report::worst_region_error(l, |z| taylor::model(&p, z));
        if l >= 2.0 {
            worst_paper = worst_paper.max(wp);
            worst_taylor = worst_taylor.max(wt);
        }
        rows.push(serde_json::json!({"lambda": l, "paper": wp, "taylor": wt}));
        l *= 2f64.powf(1.0 / 4.0);
    }
    let obj = serde_json::json!({
        "paper_mse_lambda10": paper::mse(10.0, a10),
        "paper_mse_lambda50": paper::mse(50.0, a50),
        "paper_a_lambda10": a10,
        "paper_a_lambda50": a50,
        "worst_region_error_max_lambda_2_to_1e4": {"paper": worst_paper, "taylor": worst_taylor},
        "worst_region_error_by_lambda": rows,
        "plots": figures,
    });
    Ok(obj)
}

/// The GGX LTC table's figures: `∫|D_M − p|` per cell re-estimated with random numbers
/// independent of the fit's (min / median / max and the worst cell), the mass the fitted
/// lobes leak below the horizon, and the albedo range; with `--plots`, `ggx_ltc_l1.png`.
fn ggx_report(table: &GgxTable, plots: Option<&std::path::Path>) -> Result<serde_json::Value, String> {
    let acc = ggx::accuracy(table, 48);
    let mut sorted = acc.l1.clone();
    sorted.sort_by(f64::total_cmp);
    let worst = (0..acc.l1.len()).max_by(|&a, &b| acc.l1[a].total_cmp(&acc.l1[b])).unwrap_or(0);
    let stat = |v: &[f64], f: fn(f64, f64) -> f64, init: f64| v.iter().copied().fold(init, f);
    let n1: Vec<f64> = table.cells.iter().map(|c| c.n1).collect();
    let mut plot = Vec::new();
    if let Some(dir) = plots {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let path = dir.join("ggx_ltc_l1.png");
        sgltc::plot::write_png_atomic(&path, &ggx::l1_figure(table, &acc.l1)?).map_err(|e| e.to_string())?;
        plot.push(path.display().to_string());
    }
    Ok(serde_json::json!({
        "grid": [table.alpha_count, table.view_count],
        "alpha_min": table.alpha_min,
        "l1_min": sorted[0],
        "l1_median": sorted[sorted.len() / 2],
        "l1_max": sorted[sorted.len() - 1],
        "l1_worst_cell": {"alpha": table.cells[worst].alpha, "cos_theta": table.cells[worst].cos_theta},
        "l1_fit_estimate_max": stat(&table.cells.iter().map(|c| c.l1).collect::<Vec<_>>(), f64::max, 0.0),
        "leak_below_horizon_max": stat(&acc.leak, f64::max, 0.0),
        "n1_range": [stat(&n1, f64::min, f64::INFINITY), stat(&n1, f64::max, 0.0)],
        "plots": plot,
    }))
}

fn write_atomic(path: &std::path::Path, bytes: &[u8]) -> Result<(), String> {
    sgltc::files::write_atomic(path, bytes).map_err(|e| e.to_string())
}
