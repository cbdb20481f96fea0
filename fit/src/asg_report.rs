//! The ASG table's report (`sgltc-fit report`, key `asg`) and figures: the worst region
//! error `½ ∫ |e| dω` of both fits, on nodes three times as dense as the fit's, at every
//! cell and half-way between cells (where the table is interpolated, which is what renders
//! see), with a heat map of each and the profiles of one lobe along and across its tangent.

use crate::asg::{l1_half, lobe, Nodes, REPORT_DENSITY};
use sgltc::math::asg_table::AsgTable;
use sgltc::math::ltc::{lobe_series_aniso, AnisoLine};
use sgltc::plot::{side_by_side, Colormap, Heatmap, LegendPos, LinePlot, Series};

/// Worst region errors of both fits on a grid of lobes.
pub struct ErrorGrid {
    /// Rows (λ) and columns (μ/λ) of the grid.
    pub rows: usize,
    pub cols: usize,
    /// `(λ, μ)` of each point, row-major.
    pub lobes: Vec<(f64, f64)>,
    /// The paper form's and best's errors at each point.
    pub paper: Vec<f64>,
    pub best: Vec<f64>,
}

/// The errors at `(λ, μ)` through the table's interpolation.
pub fn errors_at(table: &AsgTable, lambda: f64, mu: f64) -> (f64, f64) {
    let asg = lobe(lambda, mu);
    let total = asg.total();
    let nodes = Nodes::for_lobe(lambda, mu, REPORT_DENSITY);
    let p = table.paper(lambda, mu);
    let paper_line = AnisoLine::at(1.0 / (p.ax * p.ax), 1.0 / (p.ay * p.ay));
    let paper = l1_half(&asg, total, |v| lobe_series_aniso::<1>(v, &paper_line)[0], &nodes);
    let t = table.taylor(lambda, mu);
    let best = l1_half(&asg, total, |v| t.density(v), &nodes);
    (paper, best)
}

/// The grid at the cells (`half = false`) or half-way between them in both directions.
pub fn error_grid(table: &AsgTable, half: bool) -> ErrorGrid {
    let shift = if half { 0.5 } else { 0.0 };
    let rows = table.lambda_count - usize::from(half);
    let cols = table.ratio_count - usize::from(half);
    let mut grid = ErrorGrid { rows, cols, lobes: Vec::new(), paper: Vec::new(), best: Vec::new() };
    for i in 0..rows {
        let lambda = (table.log2_lambda_min + (i as f64 + shift) / table.lambda_per_octave as f64).exp2();
        for j in 0..cols {
            let last = (table.ratio_count - 1) as f64;
            let ratio = (table.log2_ratio_min * (1.0 - (j as f64 + shift) / last)).exp2();
            let (paper, best) = errors_at(table, lambda, lambda * ratio);
            grid.lobes.push((lambda, lambda * ratio));
            grid.paper.push(paper);
            grid.best.push(best);
        }
    }
    grid
}

/// The largest error of `values` over λ in [2, 1e4] with μ/λ in `[lo, hi]`, and where.
pub fn worst_in(grid: &ErrorGrid, values: &[f64], (lo, hi): (f64, f64)) -> (f64, (f64, f64)) {
    let mut worst = (0.0, (0.0, 0.0));
    for (k, &(l, m)) in grid.lobes.iter().enumerate() {
        let r = m / l;
        if (2.0..=1e4 * 1.0001).contains(&l) && r >= lo * 0.9999 && r <= hi * 1.0001 && values[k] > worst.0 {
            worst = (values[k], (l, r));
        }
    }
    worst
}

/// `log10` of both fits' errors, one above the other: λ across (0.5 at the left), μ/λ down
/// (1/20 at the top, isotropic at the bottom).
pub fn error_figure(grid: &ErrorGrid, what: &str) -> Result<image::RgbImage, String> {
    let transposed = |v: &[f64]| -> Vec<f64> {
        let mut out = Vec::with_capacity(v.len());
        for j in 0..grid.cols {
            for i in 0..grid.rows {
                out.push(v[i * grid.cols + j].max(1e-7).log10());
            }
        }
        out
    };
    let map = |data: &[f64], title: String| {
        Heatmap::new(data, grid.rows, grid.cols)
            .map(|h| h.colormap(Colormap::Viridis).range(-6.0, -0.5).title(title).upscale(20).render())
            .map_err(|e| e.to_string())
    };
    let paper = map(&transposed(&grid.paper), format!("paper LTC, log10 worst region error {what}"))?;
    let best = map(&transposed(&grid.best), "sgltc best, same scale".to_string())?;
    let caption = "lambda 0.5 .. 16384 across; mu/lambda 1/20 (top) .. 1 down";
    Ok(stacked(&[&paper, &best], caption))
}

/// Images one above the other on white, with a caption line at the bottom.
fn stacked(images: &[&image::RgbImage], caption: &str) -> image::RgbImage {
    let gap = 12;
    let width = images.iter().map(|i| i.width()).max().unwrap_or(1);
    let text_h = sgltc::plot::text_height(2) + gap;
    let height: u32 = images.iter().map(|i| i.height() + gap).sum::<u32>() + text_h;
    let mut out = image::RgbImage::from_pixel(width, height, image::Rgb([255, 255, 255]));
    let mut y = 0;
    for img in images {
        image::imageops::replace(&mut out, *img, 0, y as i64);
        y += img.height() + gap;
    }
    sgltc::plot::draw_text(&mut out, 8, y as i64, caption, 2, [20, 20, 20]);
    out
}

/// The lobe `(λ, μ)` along its tangent and across it (peak-1 ASG), against both fits times
/// the total: where a single LTC of the paper's form misses.
pub fn profile_figure(table: &AsgTable, lambda: f64, mu: f64) -> image::RgbImage {
    let asg = lobe(lambda, mu);
    let total = asg.total();
    let p = table.paper(lambda, mu);
    let paper_line = AnisoLine::at(1.0 / (p.ax * p.ax), 1.0 / (p.ay * p.ay));
    let t = table.taylor(lambda, mu);
    let cut = |along_x: bool, sharpness: f64| {
        let theta_max = (4.0 / sharpness.sqrt()).min(std::f64::consts::FRAC_PI_2);
        let thetas: Vec<f64> = (0..=300).map(|i| theta_max * i as f64 / 300.0).collect();
        let dir = |th: f64| {
            let (s, c) = th.sin_cos();
            if along_x {
                glam::DVec3::new(s, 0.0, c)
            } else {
                glam::DVec3::new(0.0, s, c)
            }
        };
        let curve = |f: &dyn Fn(glam::DVec3) -> f64| thetas.iter().map(|&th| (th, f(dir(th)))).collect::<Vec<_>>();
        let axis = if along_x { "along x" } else { "along y" };
        LinePlot::new()
            .title(format!("lambda {lambda}, mu {mu}: {axis}"))
            .x_label("angle from the axis (rad)")
            .y_label("value (peak-1 ASG)")
            .legend(LegendPos::TopRight)
            .series(Series::new("ASG", curve(&|v| asg.eval(v))).color([0, 0, 0]))
            .series(
                Series::new("paper LTC", curve(&|v| total * lobe_series_aniso::<1>(v, &paper_line)[0]))
                    .color([220, 60, 40]),
            )
            .series(Series::new("sgltc best", curve(&|v| total * t.density(v))).color([30, 110, 220]).dashed())
            .render(560, 380)
    };
    let (x, y) = (cut(true, lambda), cut(false, mu));
    let caption = format!("paper LTC a = ({:.3}, {:.3}); both times the ASG's total", p.ax, p.ay);
    side_by_side(&[(caption.as_str(), &x), ("", &y)], 16)
}
