//! `sgltc-fit fit [--out FILE] [--ggx-out FILE] [--asg-out FILE] [--only sg,ggx,asg]` writes
//! the SG→LTC, GGX LTC and ASG→LTC tables (or the ones named); `sgltc-fit report [--plots DIR] [--table FILE] [--ggx-table FILE]` prints one JSON
//! object of accuracy figures and writes the figures.

use sgltc::math::asg_table::AsgTable;
use sgltc::math::ggx_table::GgxTable;
use sgltc::math::sg_table::SgTable;
use sgltc::progress::Progress;
use sgltc_fit::{asg, asg_report, ggx, paper, report, taylor};
use std::path::PathBuf;
use std::process::ExitCode;

const DEFAULT_TABLE: &str = "assets/sg_table.json";
const DEFAULT_GGX_TABLE: &str = "assets/ggx_table.json";
const DEFAULT_ASG_TABLE: &str = "assets/asg_table.json";
const TABLES: [&str; 3] = ["sg", "ggx", "asg"];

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
            let only = flag(args, "--only")?.unwrap_or_else(|| TABLES.join(","));
            let only: Vec<&str> = only.split(',').map(str::trim).collect();
            if let Some(bad) = only.iter().find(|t| !TABLES.contains(t)) {
                return Err(format!("--only takes a list of {}, not {bad:?}", TABLES.join(", ")));
            }
            if only.contains(&"sg") {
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
            }
            if only.contains(&"ggx") {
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
            }
            if only.contains(&"asg") {
                let asg_out = PathBuf::from(flag(args, "--asg-out")?.unwrap_or_else(|| DEFAULT_ASG_TABLE.into()));
                let start = std::time::Instant::now();
                eprintln!("fit: the ASG table's first column (μ/λ = 1/20), then its rows");
                let bar = Progress::new(0, "ASG rows");
                let table = asg::fit_table(|done, total| {
                    bar.set(done as u64, total as u64);
                    if done % 8 == 0 || done == total {
                        bar.note(&format!("fit: {done}/{total} ASG rows ({:.1} s)", start.elapsed().as_secs_f64()));
                    }
                });
                bar.finish();
                write_atomic(&asg_out, table.to_json().as_bytes())?;
                eprintln!("fit: wrote {} in {:.1} s", asg_out.display(), start.elapsed().as_secs_f64());
            }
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
            let asg_path = flag(args, "--asg-table")?.unwrap_or_else(|| DEFAULT_ASG_TABLE.into());
            let text = std::fs::read_to_string(&asg_path).map_err(|e| format!("cannot read table {asg_path}: {e}"))?;
            let asg_table = AsgTable::from_json(&text).map_err(|e| format!("{asg_path}: {e}"))?;
            json["asg"] = asg_report(&asg_table, plots.as_deref())?;
            let json = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?;
            use std::io::Write;
            // A closed pipe (`| head`) is not an error worth a panic.
            let _ = writeln!(std::io::stdout(), "{json}");
            Ok(())
        }
        _ => Err("usage: sgltc-fit fit [--out FILE] [--ggx-out FILE] [--asg-out FILE] [--only sg,ggx,asg] | report [--table FILE] [--ggx-table FILE] [--asg-table FILE] \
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

/// The ASG table's figures: the worst region error of both fits at the cells and half-way
/// between them (interpolated), the worst per anisotropy band over λ in [2, 1e4], and with
/// `--plots`, `asg_worst_region_error.png` and `asg_profiles.png`.
fn asg_report(table: &AsgTable, plots: Option<&std::path::Path>) -> Result<serde_json::Value, String> {
    let cells = asg_report::error_grid(table, false);
    let half = asg_report::error_grid(table, true);
    let mut bands = Vec::new();
    for band in sgltc::accuracy::ASG_RATIO_BANDS {
        let mut row = serde_json::json!({"ratio": [band.0, band.1]});
        for (name, grid) in [("at_cells", &cells), ("between_cells", &half)] {
            let (p, p_at) = asg_report::worst_in(grid, &grid.paper, band);
            let (b, b_at) = asg_report::worst_in(grid, &grid.best, band);
            row[name] = serde_json::json!({
                "paper": p, "paper_at": [p_at.0, p_at.1], "best": b, "best_at": [b_at.0, b_at.1],
            });
        }
        bands.push(row);
    }
    let mut written = Vec::new();
    if let Some(dir) = plots {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let figures = [
            ("asg_worst_region_error.png", asg_report::error_figure(&half, "between cells (interpolated)")?),
            ("asg_profiles.png", asg_report::profile_figure(table, 40.0, 8.0)),
        ];
        for (name, img) in figures {
            let path = dir.join(name);
            sgltc::plot::write_png_atomic(&path, &img).map_err(|e| e.to_string())?;
            written.push(path.display().to_string());
        }
    }
    let per_cell: Vec<serde_json::Value> = cells
        .lobes
        .iter()
        .enumerate()
        .map(|(k, &(l, m))| serde_json::json!({"lambda": l, "mu": m, "paper": cells.paper[k], "best": cells.best[k]}))
        .collect();
    Ok(serde_json::json!({
        "grid": [table.lambda_count, table.ratio_count],
        "worst_region_error_lambda_2_to_1e4_by_anisotropy": bands,
        "worst_region_error_per_cell": per_cell,
        "plots": written,
    }))
}

fn write_atomic(path: &std::path::Path, bytes: &[u8]) -> Result<(), String> {
    sgltc::files::write_atomic(path, bytes).map_err(|e| e.to_string())
}
