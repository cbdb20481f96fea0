//! The SG `exp(λ(cos θ − 1))` and the LTC fits that stand in for it, for one λ: the paper's
//! single LTC lobe (scaled to the SG's total) and the `taylor` method's radial profile.
//! The curves are what the shaders integrate, so a poor fit shows up here first.

use crate::math::ltc::lobe;
use crate::math::sg::lobe_total;
use crate::math::sg_table::SgTable;

/// The three curves at `n` angles over θ ∈ [0, θ_max]: `(θ in degrees, value)`.
pub struct LobeCurves {
    /// The SG `exp(λ(cos θ − 1))`, 1 on the axis.
    pub sg: Vec<[f64; 2]>,
    /// The paper's single LTC lobe, scaled to the SG's total.
    pub paper: Vec<[f64; 2]>,
    /// The `taylor` method's radial profile, in the same units.
    pub taylor: Vec<[f64; 2]>,
}

/// The lobe's width is about `1/√λ`: the plot spans six widths (at most a hemisphere and a
/// bit, to show the `taylor` terms below the equator).
pub fn theta_max(lambda: f64) -> f64 {
    (6.0 / lambda.max(1e-6).sqrt()).min(std::f64::consts::PI * 0.75)
}

/// The curves for `lambda` from `table`, at `n` evenly spaced angles from 0 to [`theta_max`].
pub fn curves(table: &SgTable, lambda: f64, n: usize) -> LobeCurves {
    let total = lobe_total(lambda);
    let a = table.paper_a(lambda);
    let taylor = table.taylor(lambda);
    let top = theta_max(lambda);
    let mut c = LobeCurves { sg: Vec::with_capacity(n), paper: Vec::with_capacity(n), taylor: Vec::with_capacity(n) };
    for i in 0..n {
        let theta = top * i as f64 / (n.max(2) - 1) as f64;
        let z = theta.cos();
        let deg = theta.to_degrees();
        c.sg.push([deg, (lambda * (z - 1.0)).exp()]);
        c.paper.push([deg, total * lobe(z, a)]);
        c.taylor.push([deg, total * taylor.density(z)]);
    }
    c
}

/// Shows the plot and a λ slider.
pub fn show(ui: &mut egui::Ui, table: &SgTable, lambda: &mut f64) {
    ui.add(egui::Slider::new(lambda, 0.5..=10000.0).logarithmic(true).text("λ"));
    let c = curves(table, *lambda, 256);
    egui_plot::Plot::new("lobe_plot")
        .height(180.0)
        .legend(egui_plot::Legend::default())
        .x_axis_label("θ (degrees)")
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .show(ui, |p| {
            // The SG wide underneath, so that a fit lying on it stays visible.
            p.line(egui_plot::Line::new("SG", c.sg).width(4.0).color(egui::Color32::from_rgb(230, 90, 80)));
            p.line(egui_plot::Line::new("paper LTC", c.paper).width(1.5).color(egui::Color32::from_rgb(90, 150, 240)));
            p.line(
                egui_plot::Line::new("taylor", c.taylor)
                    .width(1.5)
                    .style(egui_plot::LineStyle::dashed_dense())
                    .color(egui::Color32::from_rgb(120, 220, 120)),
            );
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fits_start_near_the_sg_peak() {
        let table = SgTable::embedded().unwrap();
        for lambda in [2.0, 10.0, 50.0, 1000.0] {
            let c = curves(&table, lambda, 64);
            assert_eq!(c.sg[0][1], 1.0);
            // Both fits hold the total; at the peak they are within tens of percent.
            assert!((c.taylor[0][1] - 1.0).abs() < 0.3, "λ {lambda}: taylor {}", c.taylor[0][1]);
            assert!((c.paper[0][1] - 1.0).abs() < 0.6, "λ {lambda}: paper {}", c.paper[0][1]);
        }
    }
}
