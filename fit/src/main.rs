//! `sgltc-fit fit [--out FILE]` writes the SG→LTC table; `sgltc-fit report [--plots DIR]
//! [--table FILE]` prints one JSON object of accuracy figures and writes the figures.

use sgltc::math::table::SgLtcTable;
use sgltc_fit::{paper, report, taylor};
use std::path::PathBuf;
use std::process::ExitCode;

const DEFAULT_TABLE: &str = "assets/sg_ltc_table.json";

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
            let table = sgltc_fit::fit_table(|done, total| {
                if done % 16 == 0 || done == total {
                    eprintln!("fit: {done}/{total} λ samples");
                }
            });
            write_atomic(&out, table.to_json().as_bytes())?;
            eprintln!("fit: wrote {}", out.display());
            Ok(())
        }
        Some("report") => {
            let path = flag(args, "--table")?.unwrap_or_else(|| DEFAULT_TABLE.into());
            let text = std::fs::read_to_string(&path).map_err(|e| format!("cannot read table {path}: {e}"))?;
            let table = SgLtcTable::from_json(&text).map_err(|e| format!("{path}: {e}"))?;
            let plots = flag(args, "--plots")?.map(PathBuf::from);
            let json = report_json(&table, plots.as_deref())?;
            use std::io::Write;
            // A closed pipe (`| head`) is not an error worth a panic.
            let _ = writeln!(std::io::stdout(), "{json}");
            Ok(())
        }
        _ => Err("usage: sgltc-fit fit [--out FILE] | report [--table FILE] [--plots DIR]".into()),
    }
}

fn report_json(table: &SgLtcTable, plots: Option<&std::path::Path>) -> Result<String, String> {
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
    serde_json::to_string_pretty(&obj).map_err(|e| e.to_string())
}

fn write_atomic(path: &std::path::Path, bytes: &[u8]) -> Result<(), String> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, bytes).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("cannot rename to {}: {e}", path.display()))
}
