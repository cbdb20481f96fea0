//! Line plots: several (x, y) series on linear or log10 axes, with ticks,
//! grid, labels and a legend.

use image::{Rgb, RgbImage};

use super::draw::{self, Pen, Rect};
use super::font::{draw_text, draw_text_bold, draw_text_vertical, text_height, text_width, ADVANCE};
use super::format::format_tick;
use super::legend::{draw_legend, Entry, LegendPos};
use super::style::{Metrics, GRID, INK, WHITE};
use super::ticks::{auto_range, valid_range, Axis};

/// Default series colours (matplotlib's "tab10" order), used when a series
/// has no explicit colour; distinct from each other and from the grid.
pub const PALETTE: [[u8; 3]; 8] = [
    [31, 119, 180],
    [255, 127, 14],
    [44, 160, 44],
    [214, 39, 40],
    [148, 103, 189],
    [140, 86, 75],
    [227, 119, 194],
    [23, 190, 207],
];

/// How a series is drawn.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SeriesStyle {
    /// Connected solid line.
    #[default]
    Solid,
    /// Connected dashed line, e.g. for references or fits.
    Dashed,
    /// Unconnected round markers, e.g. for measurements.
    Markers,
}

/// One named data series.
#[derive(Clone, Debug, Default)]
pub struct Series {
    name: String,
    points: Vec<(f64, f64)>,
    color: Option<[u8; 3]>,
    style: SeriesStyle,
}

impl Series {
    /// A solid series in the next palette colour. Points are drawn in the
    /// given order; non-finite points (and non-positive ones on log axes)
    /// break the line instead of being drawn.
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series { name: name.into(), points, ..Series::default() }
    }

    /// Series from separate coordinate slices; extra values of the longer
    /// slice are ignored.
    pub fn from_xy(name: impl Into<String>, xs: &[f64], ys: &[f64]) -> Self {
        Series::new(name, xs.iter().copied().zip(ys.iter().copied()).collect())
    }

    /// Draws the series in `rgb` instead of its palette colour.
    pub fn color(mut self, rgb: [u8; 3]) -> Self {
        self.color = Some(rgb);
        self
    }

    /// Sets how the series is drawn.
    pub fn style(mut self, style: SeriesStyle) -> Self {
        self.style = style;
        self
    }

    /// Draws the series as a dashed line.
    pub fn dashed(self) -> Self {
        self.style(SeriesStyle::Dashed)
    }

    /// Draws the series as unconnected markers.
    pub fn markers(self) -> Self {
        self.style(SeriesStyle::Markers)
    }
}

/// Builder for a line plot; call [`LinePlot::render`] to rasterise it.
#[derive(Clone, Debug, Default)]
pub struct LinePlot {
    title: String,
    x_label: String,
    y_label: String,
    log_x: bool,
    log_y: bool,
    x_range: Option<(f64, f64)>,
    y_range: Option<(f64, f64)>,
    legend: LegendPos,
    series: Vec<Series>,
}

impl LinePlot {
    /// An empty plot: linear axes, automatic ranges, automatic legend placement.
    pub fn new() -> Self {
        LinePlot::default()
    }

    /// Title above the plot; empty (the default) draws none.
    pub fn title(mut self, title: impl Into<String>) -> Self {
        self.title = title.into();
        self
    }

    /// Label under the x axis; empty (the default) draws none.
    pub fn x_label(mut self, label: impl Into<String>) -> Self {
        self.x_label = label.into();
        self
    }

    /// Label beside the y axis; empty (the default) draws none.
    pub fn y_label(mut self, label: impl Into<String>) -> Self {
        self.y_label = label.into();
        self
    }

    /// Use a log10 x axis; points with x <= 0 are then skipped.
    pub fn log_x(mut self, on: bool) -> Self {
        self.log_x = on;
        self
    }

    /// Use a log10 y axis; points with y <= 0 are then skipped.
    pub fn log_y(mut self, on: bool) -> Self {
        self.log_y = on;
        self
    }

    /// Fixed x range. An unusable range (non-finite, empty, or not positive
    /// on a log axis) falls back to the automatic one.
    pub fn x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }

    /// Fixed y range, with the same fallback rule as [`LinePlot::x_range`].
    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }

    /// Where the legend goes; [`LegendPos::Auto`] by default.
    pub fn legend(mut self, pos: LegendPos) -> Self {
        self.legend = pos;
        self
    }

    /// Appends a series; series without an explicit colour take the palette
    /// colour for their position.
    pub fn series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// Rasterises the plot. Never panics on bad data; a figure too small for
    /// the axes gets only its background and title.
    pub fn render(&self, width: u32, height: u32) -> RgbImage {
        let mut img = RgbImage::from_pixel(width, height, Rgb(WHITE));
        let m = Metrics::for_size(width, height);
        let (x_axis, y_axis) = self.axes();
        let layout = Layout::new(self, &m, x_axis, y_axis, width, height);
        if let Some(layout) = &layout {
            self.draw_grid(&mut img, layout);
            self.draw_series(&mut img, layout, &m);
            self.draw_axes(&mut img, layout, &m);
            let entries: Vec<Entry<'_>> = self
                .series
                .iter()
                .enumerate()
                .map(|(i, s)| Entry { name: &s.name, color: self.color_of(i), style: s.style })
                .collect();
            draw_legend(&mut img, layout.plot, &entries, self.legend, &m);
        }
        self.draw_title(&mut img, layout.as_ref(), &m);
        img
    }

    fn color_of(&self, index: usize) -> [u8; 3] {
        self.series.get(index).and_then(|s| s.color).unwrap_or(PALETTE[index % PALETTE.len()])
    }

    /// Resolves both axes. Each automatic range only considers points that
    /// will actually be drawn, so e.g. y auto-scales to the visible x window.
    fn axes(&self) -> (Axis, Axis) {
        let points = || self.series.iter().flat_map(|s| s.points.iter().copied());
        let y_usable = |y: f64| y.is_finite() && (!self.log_y || y > 0.0);
        let (x_lo, x_hi) = match self.x_range {
            Some((lo, hi)) if valid_range(lo, hi, self.log_x) => (lo, hi),
            _ => auto_range(points().filter(|p| y_usable(p.1)).map(|p| p.0), self.log_x),
        };
        let x_axis = Axis { lo: x_lo, hi: x_hi, log: self.log_x };
        let x_visible = |x: f64| x_axis.unit(x).is_some_and(|u| (-1e-9..=1.0 + 1e-9).contains(&u));
        let (y_lo, y_hi) = match self.y_range {
            Some((lo, hi)) if valid_range(lo, hi, self.log_y) => (lo, hi),
            _ => auto_range(points().filter(|p| x_visible(p.0)).map(|p| p.1), self.log_y),
        };
        (x_axis, Axis { lo: y_lo, hi: y_hi, log: self.log_y })
    }

    fn draw_grid(&self, img: &mut RgbImage, l: &Layout) {
        let p = l.plot;
        for t in &l.x_ticks {
            draw::vline(img, t.pos, p.y0, p.y1, GRID);
        }
        for t in &l.y_ticks {
            draw::hline(img, t.pos, p.x0, p.x1, GRID);
        }
    }

    fn draw_series(&self, img: &mut RgbImage, l: &Layout, m: &Metrics) {
        for (i, s) in self.series.iter().enumerate() {
            let color = self.color_of(i);
            let dash = (s.style == SeriesStyle::Dashed).then(|| m.dash());
            let pen = Pen { color, width: m.line_width, dash };
            let mut run: Vec<(f64, f64)> = Vec::new();
            let flush = |run: &mut Vec<(f64, f64)>, img: &mut RgbImage| {
                if s.style == SeriesStyle::Markers {
                    for &(x, y) in run.iter() {
                        draw::disc(img, l.plot, x, y, m.marker_radius, color);
                    }
                } else {
                    draw::polyline(img, l.plot, run, pen);
                }
                run.clear();
            };
            for &(x, y) in &s.points {
                match l.to_pixel(x, y) {
                    Some(p) => run.push(p),
                    None => flush(&mut run, img),
                }
            }
            flush(&mut run, img);
        }
    }

    fn draw_axes(&self, img: &mut RgbImage, l: &Layout, m: &Metrics) {
        let p = l.plot;
        let frame = Rect { x0: p.x0 - 1, y0: p.y0 - 1, x1: p.x1 + 1, y1: p.y1 + 1 };
        draw::stroke_rect(img, frame, INK);
        let lh = m.line_height();
        let s = i64::from(m.text);
        let (below, left_of) = (frame.y1, frame.x0);
        for (ticks, len) in [(&l.x_ticks, m.tick_len), (&l.x_minor, m.tick_len / 2)] {
            for t in ticks.iter() {
                draw::vline(img, t.pos, below, below + len, INK);
            }
        }
        for (ticks, len) in [(&l.y_ticks, m.tick_len), (&l.y_minor, m.tick_len / 2)] {
            for t in ticks.iter() {
                draw::hline(img, t.pos, left_of - len, left_of, INK);
            }
        }
        let img_w = i64::from(img.width());
        for t in &l.x_ticks {
            let w = i64::from(text_width(&t.label, m.text));
            // Keep edge labels inside the figure rather than cut off.
            let x = (t.pos - w / 2).clamp(0, (img_w - w).max(0));
            draw_text(img, x, below + m.tick_len + m.pad / 2, &t.label, m.text, INK);
        }
        for t in &l.y_ticks {
            let w = i64::from(text_width(&t.label, m.text));
            let x = left_of - m.tick_len - m.pad / 2 - w;
            // Centre on the capital height (7 of the 8 glyph rows).
            draw_text(img, x, t.pos - 7 * s / 2, &t.label, m.text, INK);
        }
        if !self.x_label.is_empty() {
            let w = i64::from(text_width(&self.x_label, m.text));
            let y = below + m.tick_len + m.pad / 2 + lh + m.pad;
            draw_text(img, p.x0 + (p.width() - w) / 2, y, &self.x_label, m.text, INK);
        }
        if !self.y_label.is_empty() {
            let h = i64::from(text_width(&self.y_label, m.text));
            draw_text_vertical(img, m.pad, p.y0 + (p.height() - h) / 2, &self.y_label, m.text, INK);
        }
    }

    /// Title scale: the preferred one unless the title would not fit.
    fn title_scale(&self, m: &Metrics, width: u32) -> u32 {
        let fits = |scale| i64::from(text_width(&self.title, scale)) + 1 + 2 * m.pad <= i64::from(width);
        if fits(m.title) {
            m.title
        } else {
            1
        }
    }

    fn draw_title(&self, img: &mut RgbImage, l: Option<&Layout>, m: &Metrics) {
        if self.title.is_empty() {
            return;
        }
        let scale = self.title_scale(m, img.width());
        let w = i64::from(text_width(&self.title, scale)) + 1;
        let img_w = i64::from(img.width());
        let centre = l.map_or(img_w / 2, |l| l.plot.x0 + l.plot.width() / 2);
        let x = (centre - w / 2).clamp(m.pad, (img_w - w - m.pad).max(m.pad));
        draw_text_bold(img, x, m.pad, &self.title, scale, INK);
    }
}

/// Smallest plot-area side worth drawing, in pixels.
const MIN_SIDE: i64 = 16;

/// A tick at pixel column (x axis) or row (y axis) `pos`.
struct Tick {
    value: f64,
    pos: i64,
    label: String,
}

/// Plot-area placement and the ticks chosen for it.
struct Layout {
    plot: Rect,
    x_axis: Axis,
    y_axis: Axis,
    x_ticks: Vec<Tick>,
    y_ticks: Vec<Tick>,
    x_minor: Vec<Tick>,
    y_minor: Vec<Tick>,
}

impl Layout {
    /// Places the plot area so tick labels, axis labels and title fit
    /// around it, and picks tick counts whose labels do not overlap.
    /// Returns `None` when the figure is too small for a plot area.
    fn new(plot: &LinePlot, m: &Metrics, x_axis: Axis, y_axis: Axis, w: u32, h: u32) -> Option<Self> {
        let title_h = if plot.title.is_empty() { 0 } else { i64::from(text_height(plot.title_scale(m, w))) + m.pad };
        let (w, h) = (i64::from(w), i64::from(h));
        let lh = m.line_height();
        let top = m.pad + title_h + lh / 2;
        let x_label_h = if plot.x_label.is_empty() { 0 } else { m.pad + lh };
        let bottom = 1 + m.tick_len + m.pad / 2 + lh + x_label_h + m.pad;
        let plot_h = h - top - bottom;
        if plot_h < MIN_SIDE {
            return None;
        }
        let y_px = |u: f64| top + ((1.0 - u) * (plot_h - 1) as f64).round() as i64;
        // Vertical labels need a line height plus half a line of gap.
        let y_ticks = fit_ticks(y_axis, (plot_h / (3 * lh)).clamp(2, 10) as usize, y_px, |a, b| {
            (a.pos - b.pos).abs() >= lh + lh / 2
        });
        let y_label_w = if plot.y_label.is_empty() { 0 } else { lh + m.pad };
        let widest = y_ticks.iter().map(|t| i64::from(text_width(&t.label, m.text))).max();
        let left = m.pad + y_label_w + widest.unwrap_or(0) + m.pad / 2 + m.tick_len + 1;

        let (plot_w, x_ticks) = fit_x_ticks(x_axis, m, left, w)?;
        let plot_rect = Rect::new(left, top, plot_w, plot_h);
        let x_px = |u: f64| left + (u * (plot_w - 1) as f64).round() as i64;
        let x_minor = minor_ticks(x_axis, &x_ticks, x_px);
        let y_minor = minor_ticks(y_axis, &y_ticks, y_px);
        Some(Layout { plot: plot_rect, x_axis, y_axis, x_ticks, y_ticks, x_minor, y_minor })
    }

    /// Continuous pixel position of a data point (pixel centres at +0.5),
    /// or `None` if the point cannot be shown on these axes.
    fn to_pixel(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        let (ux, uy) = (self.x_axis.unit(x)?, self.y_axis.unit(y)?);
        let p = self.plot;
        let px = p.x0 as f64 + 0.5 + ux * (p.width() - 1) as f64;
        let py = p.y0 as f64 + 0.5 + (1.0 - uy) * (p.height() - 1) as f64;
        (px.is_finite() && py.is_finite()).then_some((px, py))
    }
}

/// Chooses the plot width and the x ticks together: the right margin must
/// hold half of the last x label, whose position depends on the plot width.
/// A few iterations settle it; after that edge labels are clamped into the
/// figure when drawn. Returns `None` if the plot would be too narrow.
fn fit_x_ticks(axis: Axis, m: &Metrics, left: i64, width: i64) -> Option<(i64, Vec<Tick>)> {
    let gap = 2 * i64::from(ADVANCE * m.text);
    let label_w = |t: &Tick| i64::from(text_width(&t.label, m.text));
    let fits = |a: &Tick, b: &Tick| (b.pos - a.pos).abs() * 2 >= label_w(a) + label_w(b) + 2 * gap;
    let mut right = 2 * m.pad;
    let mut rounds_left = 3;
    loop {
        let plot_w = width - left - right;
        if plot_w < MIN_SIDE {
            return None;
        }
        let px = |u: f64| left + (u * (plot_w - 1) as f64).round() as i64;
        let target = (plot_w / (40 * i64::from(m.text))).clamp(2, 12) as usize;
        let ticks = fit_ticks(axis, target, px, fits);
        let overhang = ticks.last().map_or(0, |t| t.pos + label_w(t) / 2 - (left + plot_w));
        let needed = overhang + m.pad;
        rounds_left -= 1;
        if needed <= right || rounds_left == 0 {
            return Some((plot_w, ticks));
        }
        right = needed;
    }
}

/// Unlabelled minor ticks matching `major` (see [`Axis::minor_ticks`]).
fn minor_ticks(axis: Axis, major: &[Tick], px: impl Fn(f64) -> i64) -> Vec<Tick> {
    let values: Vec<f64> = major.iter().map(|t| t.value).collect();
    axis.minor_ticks(&values)
        .into_iter()
        .filter_map(|v| {
            let pos = px(axis.unit(v)?);
            Some(Tick { value: v, pos, label: String::new() })
        })
        .collect()
}

/// Ticks for `axis` at the largest count up to `target` whose neighbouring
/// labels satisfy `fits`; labels that would collide are never produced.
fn fit_ticks(axis: Axis, target: usize, px: impl Fn(f64) -> i64, fits: impl Fn(&Tick, &Tick) -> bool) -> Vec<Tick> {
    let mut last = Vec::new();
    for n in (1..=target.max(1)).rev() {
        let ticks: Vec<Tick> = axis
            .ticks(n)
            .into_iter()
            .filter_map(|v| {
                let u = axis.unit(v)?;
                let inside = (-1e-9..=1.0 + 1e-9).contains(&u);
                inside.then(|| Tick { value: v, pos: px(u), label: format_tick(v) })
            })
            .collect();
        if ticks.windows(2).all(|pair| fits(&pair[0], &pair[1])) {
            return ticks;
        }
        last = ticks;
    }
    // Even one step per range collides: keep only the first label.
    last.truncate(1);
    last
}

#[cfg(test)]
mod tests {
    use super::*;

    fn non_white(img: &RgbImage) -> usize {
        img.pixels().filter(|p| p.0 != WHITE).count()
    }

    fn has_color(img: &RgbImage, c: [u8; 3]) -> bool {
        img.pixels().any(|p| p.0 == c)
    }

    #[test]
    fn empty_plot_renders_axes_only() {
        let img = LinePlot::new().title("Empty").x_label("x").y_label("y").render(400, 300);
        assert_eq!(img.dimensions(), (400, 300));
        assert!(non_white(&img) > 0);
        assert!(PALETTE.iter().all(|&c| !has_color(&img, c)));
    }

    #[test]
    fn series_are_drawn_in_their_colours() {
        let red = [200, 0, 0];
        let img = LinePlot::new()
            .series(Series::new("a", vec![(0.0, 0.0), (1.0, 1.0)]).color(red))
            .series(Series::new("b", vec![(0.0, 1.0), (1.0, 0.0)]).dashed())
            .series(Series::new("c", vec![(0.5, 0.5)]).markers())
            .render(640, 480);
        assert!(has_color(&img, red));
        assert!(has_color(&img, PALETTE[1]));
        assert!(has_color(&img, PALETTE[2]));
    }

    #[test]
    fn non_finite_and_degenerate_inputs_do_not_panic() {
        let nasty = vec![
            (f64::NAN, 1.0),
            (1.0, f64::INFINITY),
            (f64::NEG_INFINITY, f64::NAN),
            (-1.0, -2.0),
            (0.0, 0.0),
            (1e308, -1e308),
            (2.0, 2.0),
        ];
        let all_bad = vec![(f64::NAN, f64::NAN); 3];
        for (log_x, log_y) in [(false, false), (true, false), (false, true), (true, true)] {
            let plot = LinePlot::new()
                .title("nasty")
                .log_x(log_x)
                .log_y(log_y)
                .series(Series::new("n", nasty.clone()))
                .series(Series::new("bad", all_bad.clone()).markers())
                .series(Series::new("same", vec![(3.0, 3.0), (3.0, 3.0)]).dashed());
            for (w, h) in [(0, 0), (1, 1), (30, 20), (200, 150), (800, 600)] {
                let img = plot.render(w, h);
                assert_eq!(img.dimensions(), (w, h));
            }
        }
        let bad_ranges = LinePlot::new()
            .x_range(f64::NAN, 1.0)
            .y_range(5.0, -5.0)
            .log_x(true)
            .series(Series::new("s", vec![(1.0, 1.0), (10.0, 2.0)]));
        bad_ranges.render(300, 200);
        LinePlot::new().x_range(0.0, 1e-300).y_range(-1e300, 1e300).render(300, 200);
    }

    #[test]
    fn tick_labels_never_overlap() {
        for (lo, hi, log) in [(0.0, 1.0, false), (-1234.5, 98765.0, false), (1e-7, 1e9, true), (0.0013, 0.0071, false)]
        {
            let axis = Axis { lo, hi, log };
            for width in [120i64, 300, 900] {
                let px = |u: f64| (u * width as f64).round() as i64;
                let ticks = fit_ticks(axis, 12, px, |a, b| {
                    let wa = i64::from(text_width(&a.label, 2));
                    let wb = i64::from(text_width(&b.label, 2));
                    (b.pos - a.pos).abs() * 2 >= wa + wb + 4
                });
                assert!(!ticks.is_empty());
                for pair in ticks.windows(2) {
                    let wa = i64::from(text_width(&pair[0].label, 2));
                    let wb = i64::from(text_width(&pair[1].label, 2));
                    assert!((pair[1].pos - pair[0].pos) * 2 >= wa + wb + 4);
                }
            }
        }
    }

    #[test]
    fn explicit_ranges_clip_data_to_plot_area() {
        let blue = [0, 0, 230];
        let plot = LinePlot::new()
            .x_range(0.0, 1.0)
            .y_range(0.0, 1.0)
            .legend(LegendPos::Hidden)
            .series(Series::new("big", vec![(-10.0, -10.0), (10.0, 10.0)]).color(blue));
        let img = plot.render(400, 300);
        let m = Metrics::for_size(400, 300);
        let (xa, ya) = plot.axes();
        let l = Layout::new(&plot, &m, xa, ya, 400, 300).expect("layout fits");
        for (x, y, p) in img.enumerate_pixels() {
            if p.0 == blue {
                let (x, y) = (i64::from(x), i64::from(y));
                assert!(x >= l.plot.x0 && x < l.plot.x1 && y >= l.plot.y0 && y < l.plot.y1);
            }
        }
        assert!(has_color(&img, blue));
    }

    #[test]
    fn auto_y_range_follows_explicit_x_window() {
        let plot =
            LinePlot::new().x_range(0.0, 1.0).series(Series::new("s", vec![(0.0, 0.0), (1.0, 1.0), (5.0, 1000.0)]));
        let (_, y) = plot.axes();
        assert!(y.hi < 2.0, "{y:?}");
    }
}
