//! Heatmaps of scalar grids with a title and a labelled colour scale bar.

use image::{Rgb, RgbImage};

use super::colormap::{colormap, Colormap};
use super::draw::{self, Rect};
use super::error::PlotError;
use super::font::{draw_text, draw_text_bold, text_height, text_width};
use super::format::format_compact;
use super::style::{FRAME, INK, WHITE};

/// Builder for a heatmap of a row-major grid (row 0 drawn at the top).
#[derive(Clone, Debug)]
pub struct Heatmap<'a> {
    data: &'a [f64],
    width: usize,
    height: usize,
    colormap: Colormap,
    range: Option<(f64, f64)>,
    title: String,
    upscale: u32,
}

impl<'a> Heatmap<'a> {
    /// Wraps `data`, which must hold exactly `width * height` values.
    pub fn new(data: &'a [f64], width: usize, height: usize) -> Result<Self, PlotError> {
        if width.checked_mul(height) != Some(data.len()) {
            return Err(PlotError::InvalidInput(format!(
                "heatmap grid is {width}x{height} but {} values were given",
                data.len()
            )));
        }
        Ok(Heatmap {
            data,
            width,
            height,
            colormap: Colormap::default(),
            range: None,
            title: String::new(),
            upscale: 1,
        })
    }

    /// The colormap; [`Colormap::Viridis`] by default.
    pub fn colormap(mut self, cm: Colormap) -> Self {
        self.colormap = cm;
        self
    }

    /// Fixed value range mapped to the ends of the colormap; values outside
    /// are clamped. An unusable range (non-finite or lo >= hi) falls back
    /// to the automatic one.
    pub fn range(mut self, lo: f64, hi: f64) -> Self {
        self.range = Some((lo, hi));
        self
    }

    /// Title above the grid; empty (the default) draws none.
    pub fn title(mut self, title: impl Into<String>) -> Self {
        self.title = title.into();
        self
    }

    /// Integer nearest-neighbour magnification, so small grids stay visible
    /// with every cell sharp; 0 is treated as 1.
    pub fn upscale(mut self, factor: u32) -> Self {
        self.upscale = factor.max(1);
        self
    }

    /// The value range in use: the explicit one if valid, else min..max of
    /// the finite values, or -m..m with m = max |v| for diverging maps so
    /// zero sits at the neutral centre colour.
    pub fn value_range(&self) -> (f64, f64) {
        if let Some((lo, hi)) = self.range {
            if lo.is_finite() && hi.is_finite() && lo < hi {
                return (lo, hi);
            }
        }
        let finite = self.data.iter().copied().filter(|v| v.is_finite());
        if self.colormap.is_diverging() {
            let m = finite.fold(0.0f64, |m, v| m.max(v.abs()));
            return if m > 0.0 { (-m, m) } else { (-1.0, 1.0) };
        }
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
        if lo > hi {
            (0.0, 1.0)
        } else if lo == hi {
            let pad = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
            (lo - pad, hi + pad)
        } else {
            (lo, hi)
        }
    }

    /// Renders the title, the upscaled grid and, to its right, a scale bar
    /// with 3-5 labelled ticks running from the range minimum (bottom) to
    /// the maximum (top). NaN cells are magenta.
    pub fn render(&self) -> RgbImage {
        let up = self.upscale.max(1);
        let grid_w = dim(self.width, up);
        let grid_h = dim(self.height, up);
        let scale = if grid_h >= 128 { 2 } else { 1 };
        let pad = 8 * i64::from(scale);
        let bar = ScaleBar::new(self.colormap, self.value_range(), grid_h, scale);

        let title_scale = if grid_w >= 128 { 2 } else { 1 };
        let title_w = i64::from(text_width(&self.title, title_scale)) + 1;
        let title_h = if self.title.is_empty() { 0 } else { i64::from(text_height(title_scale)) + pad };
        let content_w = (grid_w + 2 * pad + bar.width()).max(title_w);
        // Half a text line above and below the bar for its end labels.
        let half_line = i64::from(text_height(scale)) / 2;
        let body_top = pad + title_h + half_line;
        let width = pad + content_w + pad;
        let height = body_top + bar.height + half_line + pad;
        let mut img = RgbImage::from_pixel(to_u32(width), to_u32(height), Rgb(WHITE));

        let grid_y = body_top + (bar.height - grid_h) / 2;
        self.draw_grid(&mut img, pad, grid_y, up, bar.range);
        if grid_w > 0 && grid_h > 0 {
            let frame = Rect::new(pad - 1, grid_y - 1, grid_w + 2, grid_h + 2);
            draw::stroke_rect(&mut img, frame, FRAME);
        }
        bar.draw(&mut img, pad + grid_w + 2 * pad, body_top);
        if !self.title.is_empty() {
            let x = (pad + content_w / 2 - title_w / 2).max(pad);
            draw_text_bold(&mut img, x, pad, &self.title, title_scale, INK);
        }
        img
    }

    fn draw_grid(&self, img: &mut RgbImage, x0: i64, y0: i64, up: u32, (lo, hi): (f64, f64)) {
        let up_i = i64::from(up);
        for (i, &v) in self.data.iter().enumerate() {
            let (col, row) = ((i % self.width) as i64, (i / self.width) as i64);
            let c = colormap(self.colormap, (v - lo) / (hi - lo));
            draw::fill_rect(img, Rect::new(x0 + col * up_i, y0 + row * up_i, up_i, up_i), c);
        }
    }
}

/// Vertical colour ramp with evenly spaced value labels on its right.
struct ScaleBar {
    colormap: Colormap,
    range: (f64, f64),
    labels: Vec<String>,
    scale: u32,
    height: i64,
}

impl ScaleBar {
    /// A bar as tall as the grid, or taller when the grid is too short for
    /// the labels. Five ticks where they fit, else three.
    fn new(colormap: Colormap, range: (f64, f64), grid_h: i64, scale: u32) -> Self {
        let lh = i64::from(text_height(scale));
        let ticks: usize = if grid_h >= 10 * lh { 5 } else { 3 };
        let (lo, hi) = range;
        let labels = (0..ticks).map(|i| format_compact(lo + (hi - lo) * i as f64 / (ticks - 1) as f64)).collect();
        let height = grid_h.max(2 * lh * ticks as i64);
        ScaleBar { colormap, range, labels, scale, height }
    }

    fn ramp_width(&self) -> i64 {
        12 * i64::from(self.scale)
    }

    fn tick_len(&self) -> i64 {
        3 * i64::from(self.scale)
    }

    /// Total width: ramp, tick marks, gap and the widest label.
    fn width(&self) -> i64 {
        let label_w = self.labels.iter().map(|l| i64::from(text_width(l, self.scale))).max();
        self.ramp_width() + 1 + self.tick_len() + self.label_gap() + label_w.unwrap_or(0)
    }

    fn label_gap(&self) -> i64 {
        4 * i64::from(self.scale)
    }

    /// Draws the bar with its ramp's top-left corner at (x, y).
    fn draw(&self, img: &mut RgbImage, x: i64, y: i64) {
        let (w, h) = (self.ramp_width(), self.height);
        for row in 0..h {
            let t = 1.0 - row as f64 / (h - 1).max(1) as f64;
            draw::hline(img, y + row, x, x + w, colormap(self.colormap, t));
        }
        draw::stroke_rect(img, Rect::new(x - 1, y - 1, w + 2, h + 2), FRAME);
        let n = self.labels.len();
        let s = i64::from(self.scale);
        for (i, label) in self.labels.iter().enumerate() {
            let frac = i as f64 / (n - 1).max(1) as f64;
            let ty = y + ((1.0 - frac) * (h - 1) as f64).round() as i64;
            let tick_x = x + w + 1;
            draw::hline(img, ty, tick_x, tick_x + self.tick_len(), INK);
            let text_x = tick_x + self.tick_len() + self.label_gap();
            // Centre on the capital height (7 of the 8 glyph rows).
            draw_text(img, text_x, ty - 7 * s / 2, label, self.scale, INK);
        }
    }
}

/// Pixel extent of `cells` cells magnified by `up`, saturating.
fn dim(cells: usize, up: u32) -> i64 {
    i64::try_from(cells).unwrap_or(i64::MAX).saturating_mul(i64::from(up))
}

fn to_u32(v: i64) -> u32 {
    u32::try_from(v.max(1)).unwrap_or(u32::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(w: usize, h: usize) -> Vec<f64> {
        (0..w * h).map(|i| i as f64 / (w * h - 1) as f64).collect()
    }

    #[test]
    fn rejects_mismatched_grid() {
        let data = vec![0.0; 5];
        let err = Heatmap::new(&data, 2, 3).expect_err("5 != 6");
        assert!(err.to_string().contains("2x3"), "{err}");
        assert!(Heatmap::new(&data, usize::MAX, 2).is_err());
    }

    #[test]
    fn image_includes_grid_and_scale_bar() {
        let data = grid(16, 8);
        let img = Heatmap::new(&data, 16, 8).expect("valid").upscale(4).title("t").render();
        // Grid is 64x32; the bar and its labels must add width to the right.
        assert!(img.width() > 64 + 12 + 20, "width {}", img.width());
        assert!(img.height() >= 32);
        // Leftmost grid cell (value 0) shows the colormap's start colour.
        let first = colormap(Colormap::Viridis, 0.0);
        assert!(img.pixels().any(|p| p.0 == first));
        let last = colormap(Colormap::Viridis, 1.0);
        assert!(img.pixels().any(|p| p.0 == last));
    }

    #[test]
    fn auto_ranges() {
        let data = [-2.0, 1.0, f64::NAN, 0.5];
        let h = Heatmap::new(&data, 2, 2).expect("valid");
        assert_eq!(h.value_range(), (-2.0, 1.0));
        assert_eq!(h.clone().colormap(Colormap::Diverging).value_range(), (-2.0, 2.0));
        assert_eq!(h.clone().range(0.0, 10.0).value_range(), (0.0, 10.0));
        assert_eq!(h.range(3.0, 3.0).value_range(), (-2.0, 1.0));
        let zeros = [0.0; 4];
        let z = Heatmap::new(&zeros, 2, 2).expect("valid").colormap(Colormap::Diverging);
        assert_eq!(z.value_range(), (-1.0, 1.0));
    }

    #[test]
    fn nan_cells_are_magenta_and_nothing_panics() {
        let data = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1.0];
        let img = Heatmap::new(&data, 2, 2).expect("valid").upscale(0).render();
        assert!(img.pixels().any(|p| p.0 == super::super::colormap::NAN_COLOR));
        let all_nan = [f64::NAN; 6];
        Heatmap::new(&all_nan, 3, 2).expect("valid").colormap(Colormap::Diverging).render();
        let empty: [f64; 0] = [];
        let img = Heatmap::new(&empty, 0, 0).expect("valid").title("empty").render();
        assert!(img.width() > 0 && img.height() > 0);
    }
}
