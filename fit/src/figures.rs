//! The figures of `sgltc-fit report --plots DIR`, after the paper's Fig. 4–6: SG and LTC
//! profiles at λ = 10 and 50, images of the lobes seen from above with their error images,
//! and the worst-region error of both fits over λ.

use crate::report;
use crate::taylor;
use sgltc::math::ltc;
use sgltc::math::sg::lobe_total;
use sgltc::math::sg_table::SgTable;
use sgltc::plot::{side_by_side, write_png_atomic, Colormap, Heatmap, LegendPos, LinePlot, Series};
use std::path::{Path, PathBuf};

/// Writes every figure into `dir` and returns their paths.
pub fn write_all(table: &SgTable, dir: &Path) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let mut written = Vec::new();
    let mut save = |name: &str, img: &image::RgbImage| -> Result<(), String> {
        let path = dir.join(name);
        write_png_atomic(&path, img).map_err(|e| e.to_string())?;
        written.push(path);
        Ok(())
    };
    let profiles: Vec<image::RgbImage> = [10.0, 50.0].iter().map(|&l| profile_plot(table, l)).collect();
    save("fig4_profiles.png", &side_by_side(&[("lambda = 10", &profiles[0]), ("lambda = 50", &profiles[1])], 16))?;
    save("fig5_lobes_lambda10.png", &lobe_images(table, 10.0))?;
    save("fig6_lobes_lambda50.png", &lobe_images(table, 50.0))?;
    save("worst_region_error.png", &error_plot(table))?;
    Ok(written)
}

/// Radial profiles, peak-1 SG against each fit times the SG's total (the paper's Fig. 4).
fn profile_plot(table: &SgTable, lambda: f64) -> image::RgbImage {
    let total = lobe_total(lambda);
    let a = table.paper_a(lambda);
    let p = table.taylor(lambda);
    let theta_max = (5.0 / lambda.sqrt()).min(std::f64::consts::FRAC_PI_2);
    let thetas: Vec<f64> = (0..=400).map(|i| theta_max * i as f64 / 400.0).collect();
    let curve = |f: &dyn Fn(f64) -> f64| thetas.iter().map(|&t| (t, f(t.cos()))).collect::<Vec<_>>();
    LinePlot::new()
        .title(format!("SG and its LTC fits, lambda = {lambda}"))
        .x_label("theta (rad)")
        .y_label("value (peak-1 SG)")
        .series(Series::new("SG exp(lambda(cos t - 1))", curve(&|z| (lambda * (z - 1.0)).exp())).color([0, 0, 0]))
        .series(Series::new(format!("paper LTC, a = {a:.4}"), curve(&|z| total * ltc::lobe(z, a))).color([220, 60, 40]))
        .series(Series::new("sgltc taylor", curve(&|z| total * taylor::model(&p, z))).color([30, 110, 220]).dashed())
        .render(640, 420)
}

/// The lobe seen from above (orthographic, out to 4/√λ), each fit, and their errors.
fn lobe_images(table: &SgTable, lambda: f64) -> image::RgbImage {
    let n = 160;
    let total = lobe_total(lambda);
    let a = table.paper_a(lambda);
    let p = table.taylor(lambda);
    let reach = (4.0 / lambda.sqrt()).min(1.0);
    let grid = |f: &dyn Fn(f64) -> f64| -> Vec<f64> {
        let mut v = Vec::with_capacity(n * n);
        for j in 0..n {
            for i in 0..n {
                let x = reach * (2.0 * (i as f64 + 0.5) / n as f64 - 1.0);
                let y = reach * (2.0 * (j as f64 + 0.5) / n as f64 - 1.0);
                let r2 = x * x + y * y;
                v.push(if r2 < 1.0 { f((1.0 - r2).sqrt()) } else { 0.0 });
            }
        }
        v
    };
    let sg = grid(&|z| (lambda * (z - 1.0)).exp());
    let paper = grid(&|z| total * ltc::lobe(z, a));
    let best = grid(&|z| total * taylor::model(&p, z));
    let diff = |m: &[f64]| sg.iter().zip(m).map(|(s, v)| v - s).collect::<Vec<f64>>();
    let (paper_err, best_err) = (diff(&paper), diff(&best));
    let peak = paper.iter().chain(&sg).fold(0.0f64, |m, v| m.max(*v));
    let err_range = paper_err.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let img = |data: &[f64], cm, lo: f64, hi: f64, title: &str| {
        Heatmap::new(data, n, n).map(|h| h.colormap(cm).range(lo, hi).title(title).upscale(2).render())
    };
    let panels = [
        img(&sg, Colormap::Viridis, 0.0, peak, "SG"),
        img(&paper, Colormap::Viridis, 0.0, peak, "paper LTC"),
        img(&paper_err, Colormap::Diverging, -err_range, err_range, "paper LTC - SG"),
        img(&best_err, Colormap::Diverging, -err_range, err_range, "taylor - SG (same scale)"),
    ];
    let panels: Vec<image::RgbImage> = panels.into_iter().filter_map(Result::ok).collect();
    let captions = [
        format!("lambda = {lambda}, seen from above out to {reach:.2} rad"),
        format!("a = {a:.4}"),
        format!("max |err| {err_range:.3}"),
        format!("max |err| {:.4}", best_err.iter().fold(0.0f64, |m, v| m.max(v.abs()))),
    ];
    let refs: Vec<(&str, &image::RgbImage)> = captions.iter().map(String::as_str).zip(panels.iter()).collect();
    side_by_side(&refs, 12)
}

/// Worst error over any region, in units of the SG's total, for both fits.
fn error_plot(table: &SgTable) -> image::RgbImage {
    let lambdas: Vec<f64> = (0..=64).map(|i| 0.5 * 2f64.powf(i as f64 * 14.3 / 64.0)).collect();
    let paper: Vec<(f64, f64)> =
        lambdas.iter().map(|&l| (l, report::worst_region_error(l, report::paper_model(table.paper_a(l))))).collect();
    let best: Vec<(f64, f64)> = lambdas
        .iter()
        .map(|&l| {
            let p = table.taylor(l);
            (l, report::worst_region_error(l, |z| taylor::model(&p, z)))
        })
        .collect();
    LinePlot::new()
        .title("Worst error over any region / SG total")
        .x_label("lambda")
        .y_label("error")
        .log_x(true)
        .log_y(true)
        .y_range(1e-6, 1.0)
        .legend(LegendPos::BottomRight)
        .series(Series::new("paper: 1 LTC, MSE fit", paper).color([220, 60, 40]))
        .series(Series::new("taylor: L1 fit", best).color([30, 110, 220]))
        .render(720, 440)
}
