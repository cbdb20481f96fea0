//! Raster primitives: rectangles, thick (optionally dashed) polylines and
//! round markers, all clipped to a rectangle.
//!
//! Coordinates are continuous with pixel (i, j) covering [i, i+1) x [j, j+1);
//! a pixel is lit when its centre lies inside the shape. This keeps line
//! thickness uniform (a w-px line lights about w pixels across) without
//! needing anti-aliasing.

use image::{Rgb, RgbImage};

/// Half-open pixel rectangle [x0, x1) x [y0, y1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Rect {
    pub x0: i64,
    pub y0: i64,
    pub x1: i64,
    pub y1: i64,
}

impl Rect {
    pub fn new(x: i64, y: i64, w: i64, h: i64) -> Self {
        Rect { x0: x, y0: y, x1: x + w, y1: y + h }
    }

    pub fn width(&self) -> i64 {
        self.x1 - self.x0
    }

    pub fn height(&self) -> i64 {
        self.y1 - self.y0
    }

    /// The whole image, used as the clip for unclipped drawing.
    pub fn of_image(img: &RgbImage) -> Self {
        Rect::new(0, 0, i64::from(img.width()), i64::from(img.height()))
    }

    /// Intersection with the image bounds, so loops never leave the buffer.
    fn within(&self, img: &RgbImage) -> Rect {
        let full = Rect::of_image(img);
        Rect { x0: self.x0.max(full.x0), y0: self.y0.max(full.y0), x1: self.x1.min(full.x1), y1: self.y1.min(full.y1) }
    }
}

/// How a polyline is stroked.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Pen {
    pub color: [u8; 3],
    pub width: f64,
    /// Lengths in pixels of the drawn and skipped parts of a dash pattern.
    pub dash: Option<(f64, f64)>,
}

pub(crate) fn fill_rect(img: &mut RgbImage, rect: Rect, color: [u8; 3]) {
    let r = rect.within(img);
    for y in r.y0..r.y1 {
        for x in r.x0..r.x1 {
            img.put_pixel(x as u32, y as u32, Rgb(color));
        }
    }
}

/// One-pixel vertical line at column `x` covering rows [y0, y1).
pub(crate) fn vline(img: &mut RgbImage, x: i64, y0: i64, y1: i64, color: [u8; 3]) {
    fill_rect(img, Rect { x0: x, y0, x1: x + 1, y1 }, color);
}

/// One-pixel horizontal line at row `y` covering columns [x0, x1).
pub(crate) fn hline(img: &mut RgbImage, y: i64, x0: i64, x1: i64, color: [u8; 3]) {
    fill_rect(img, Rect { x0, y0: y, x1, y1: y + 1 }, color);
}

/// One-pixel outline just inside `rect`.
pub(crate) fn stroke_rect(img: &mut RgbImage, rect: Rect, color: [u8; 3]) {
    let Rect { x0, y0, x1, y1 } = rect;
    hline(img, y0, x0, x1, color);
    hline(img, y1 - 1, x0, x1, color);
    vline(img, x0, y0, y1, color);
    vline(img, x1 - 1, y0, y1, color);
}

/// Filled disc of radius `r` centred at (cx, cy).
pub(crate) fn disc(img: &mut RgbImage, clip: Rect, cx: f64, cy: f64, r: f64, color: [u8; 3]) {
    if !(cx.is_finite() && cy.is_finite() && r > 0.0) {
        return;
    }
    let c = clip.within(img);
    let xs = ((cx - r).floor() as i64).max(c.x0)..((cx + r).ceil() as i64 + 1).min(c.x1);
    let ys = ((cy - r).floor() as i64).max(c.y0)..((cy + r).ceil() as i64 + 1).min(c.y1);
    for y in ys {
        for x in xs.clone() {
            let (dx, dy) = (x as f64 + 0.5 - cx, y as f64 + 0.5 - cy);
            if dx * dx + dy * dy < r * r {
                img.put_pixel(x as u32, y as u32, Rgb(color));
            }
        }
    }
}

/// Strokes the polyline through `points` (pixel coordinates) with `pen`,
/// drawing only inside `clip`. Dash phase carries across vertices so dashed
/// curves made of many short segments still show a regular pattern.
pub(crate) fn polyline(img: &mut RgbImage, clip: Rect, points: &[(f64, f64)], pen: Pen) {
    let r = pen.width / 2.0;
    let mut dash =
        pen.dash.map(|(on, off)| DashState { on: on.max(0.5), off: off.max(0.5), drawing: true, left: on.max(0.5) });
    if let [only] = points {
        disc(img, clip, only.0, only.1, r.max(1.0), pen.color);
        return;
    }
    for pair in points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        match dash.as_mut() {
            None => {
                segment(img, clip, a, b, r, pen.color);
                // Round joins hide notches where thick segments meet at an angle.
                disc(img, clip, b.0, b.1, r, pen.color);
            }
            Some(state) => dashed_segment(img, clip, a, b, r, pen.color, state),
        }
    }
}

/// Progress through a dash pattern.
struct DashState {
    on: f64,
    off: f64,
    drawing: bool,
    /// Length remaining in the current on/off run.
    left: f64,
}

fn dashed_segment(
    img: &mut RgbImage,
    clip: Rect,
    a: (f64, f64),
    b: (f64, f64),
    r: f64,
    color: [u8; 3],
    state: &mut DashState,
) {
    let Some((a, b)) = clip_segment(a, b, clip, r + 1.0) else {
        return;
    };
    let len = (b.0 - a.0).hypot(b.1 - a.1);
    let at = |t: f64| (a.0 + (b.0 - a.0) * t / len, a.1 + (b.1 - a.1) * t / len);
    let mut t = 0.0;
    while t < len {
        let piece = state.left.min(len - t);
        if state.drawing {
            segment(img, clip, at(t), at(t + piece), r, color);
        }
        t += piece;
        state.left -= piece;
        if state.left <= 1e-9 {
            state.drawing = !state.drawing;
            state.left = if state.drawing { state.on } else { state.off };
        }
    }
}

/// Thick segment with butt ends: for each column (or row, for steep lines)
/// lights the pixels whose centres are within `r` of the line.
fn segment(img: &mut RgbImage, clip: Rect, a: (f64, f64), b: (f64, f64), r: f64, color: [u8; 3]) {
    let Some((a, b)) = clip_segment(a, b, clip, r + 1.0) else {
        return;
    };
    let c = clip.within(img);
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    if dx == 0.0 && dy == 0.0 {
        return;
    }
    // Sweep along the major axis; `swap` maps (major, minor) back to (x, y).
    let swap = dy.abs() > dx.abs();
    let (a, b) = if swap { ((a.1, a.0), (b.1, b.0)) } else { (a, b) };
    let (a, b) = if a.0 <= b.0 { (a, b) } else { (b, a) };
    let slope = (b.1 - a.1) / (b.0 - a.0);
    let half = r * (1.0 + slope * slope).sqrt();
    let (major_lo, major_hi, minor_lo, minor_hi) =
        if swap { (c.y0, c.y1, c.x0, c.x1) } else { (c.x0, c.x1, c.y0, c.y1) };
    let first = ((a.0 - 0.5).ceil() as i64).max(major_lo);
    let last = ((b.0 - 0.5).floor() as i64).min(major_hi - 1);
    for i in first..=last {
        let centre = a.1 + slope * (i as f64 + 0.5 - a.0);
        let j0 = ((centre - half - 0.5).floor() as i64 + 1).max(minor_lo);
        let j1 = ((centre + half - 0.5).ceil() as i64 - 1).min(minor_hi - 1);
        for j in j0..=j1 {
            let (x, y) = if swap { (j, i) } else { (i, j) };
            img.put_pixel(x as u32, y as u32, Rgb(color));
        }
    }
}

/// Liang-Barsky clip of segment a-b to `clip` grown by `margin`; keeps loop
/// bounds small even when data lies far outside an explicit axis range.
fn clip_segment(a: (f64, f64), b: (f64, f64), clip: Rect, margin: f64) -> Option<((f64, f64), (f64, f64))> {
    if !(a.0.is_finite() && a.1.is_finite() && b.0.is_finite() && b.1.is_finite()) {
        return None;
    }
    let (xmin, xmax) = (clip.x0 as f64 - margin, clip.x1 as f64 + margin);
    let (ymin, ymax) = (clip.y0 as f64 - margin, clip.y1 as f64 + margin);
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0 = 0.0f64;
    let mut t1 = 1.0f64;
    for (p, q) in [(-dx, a.0 - xmin), (dx, xmax - a.0), (-dy, a.1 - ymin), (dy, ymax - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1).then_some(((a.0 + t0 * dx, a.1 + t0 * dy), (a.0 + t1 * dx, a.1 + t1 * dy)))
}

#[cfg(test)]
mod tests {
    use super::*;

    const INK: [u8; 3] = [0, 0, 0];

    fn lit(img: &RgbImage) -> usize {
        img.pixels().filter(|p| p.0 == INK).count()
    }

    fn blank(w: u32, h: u32) -> RgbImage {
        RgbImage::from_pixel(w, h, Rgb([255, 255, 255]))
    }

    #[test]
    fn two_px_lines_are_two_px_thick() {
        let mut img = blank(50, 50);
        let pen = Pen { color: INK, width: 2.0, dash: None };
        let clip = Rect::of_image(&img);
        segment(&mut img, clip, (5.0, 20.3), (45.0, 20.3), pen.width / 2.0, INK);
        for x in 5..45 {
            let column = (0..50).filter(|&y| img.get_pixel(x, y).0 == INK).count();
            assert_eq!(column, 2, "column {x}");
        }
        let mut steep = blank(50, 50);
        segment(&mut steep, clip, (10.0, 2.0), (14.0, 48.0), 1.0, INK);
        for y in 3..47 {
            let row = (0..50).filter(|&x| steep.get_pixel(x, y).0 == INK).count();
            assert_eq!(row, 2, "row {y}");
        }
    }

    #[test]
    fn drawing_respects_clip_rect() {
        let mut img = blank(40, 40);
        let clip = Rect::new(10, 10, 20, 20);
        let pen = Pen { color: INK, width: 3.0, dash: None };
        polyline(&mut img, clip, &[(-100.0, 20.0), (100.0, 20.0), (20.0, -1e12)], pen);
        disc(&mut img, clip, 10.0, 10.0, 5.0, INK);
        for (x, y, p) in img.enumerate_pixels() {
            let inside = (10..30).contains(&x) && (10..30).contains(&y);
            assert!(inside || p.0 != INK, "pixel ({x},{y}) drawn outside clip");
        }
        assert!(lit(&img) > 0);
    }

    #[test]
    fn dashes_leave_gaps() {
        let mut solid = blank(100, 10);
        let mut dashed = blank(100, 10);
        let clip = Rect::of_image(&solid);
        let pts = [(0.0, 5.0), (100.0, 5.0)];
        polyline(&mut solid, clip, &pts, Pen { color: INK, width: 2.0, dash: None });
        polyline(&mut dashed, clip, &pts, Pen { color: INK, width: 2.0, dash: Some((6.0, 4.0)) });
        let (s, d) = (lit(&solid), lit(&dashed));
        assert!(d > s / 2 && d < s, "solid {s}, dashed {d}");
    }

    #[test]
    fn non_finite_and_huge_coordinates_are_harmless() {
        let mut img = blank(20, 20);
        let clip = Rect::of_image(&img);
        let pen = Pen { color: INK, width: 2.0, dash: Some((3.0, 3.0)) };
        polyline(&mut img, clip, &[(f64::NAN, 1.0), (5.0, 5.0), (f64::INFINITY, 0.0)], pen);
        polyline(&mut img, clip, &[(-1e300, -1e300), (1e300, 1e300)], pen);
        polyline(&mut img, clip, &[], pen);
        disc(&mut img, clip, f64::NAN, 3.0, 2.0, INK);
        fill_rect(&mut img, Rect::new(-5, -5, 1000, 3), INK);
        stroke_rect(&mut img, Rect::new(i64::MIN / 2, 0, 10, 10), INK);
    }
}
