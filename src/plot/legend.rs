//! Legend box listing each named series with a sample of its stroke.
//!
//! By default the box goes into whichever corner of the plot area covers the
//! least data ink, so it rarely hides curves without any manual placement.

use image::RgbImage;

use super::draw::{self, Pen, Rect};
use super::font::{draw_text, text_width};
use super::line::SeriesStyle;
use super::style::{Metrics, FRAME, GRID, INK, WHITE};

/// Where the legend is placed inside the plot area.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LegendPos {
    /// The corner that overlaps the fewest drawn data pixels.
    #[default]
    Auto,
    /// Top-left corner of the plot area.
    TopLeft,
    /// Top-right corner of the plot area.
    TopRight,
    /// Bottom-left corner of the plot area.
    BottomLeft,
    /// Bottom-right corner of the plot area.
    BottomRight,
    /// No legend.
    Hidden,
}

/// One legend row.
pub(crate) struct Entry<'a> {
    pub name: &'a str,
    pub color: [u8; 3],
    pub style: SeriesStyle,
}

/// Draws the legend for `entries` inside `plot` (call after the data so
/// automatic placement can see it). Entries with empty names are skipped.
pub(crate) fn draw_legend(img: &mut RgbImage, plot: Rect, entries: &[Entry<'_>], pos: LegendPos, m: &Metrics) {
    let entries: Vec<&Entry<'_>> = entries.iter().filter(|e| !e.name.is_empty()).collect();
    if entries.is_empty() || pos == LegendPos::Hidden {
        return;
    }
    let lh = m.line_height();
    let pad = m.pad;
    let sample = 6 * lh / 2;
    let row = lh + pad;
    let name_w = entries.iter().map(|e| i64::from(text_width(e.name, m.text))).max().unwrap_or(0);
    let w = pad + sample + pad + name_w + pad;
    let h = pad + entries.len() as i64 * row - (row - lh) + pad;
    let inset = pad;
    let corner = |p: LegendPos| {
        let x = match p {
            LegendPos::TopLeft | LegendPos::BottomLeft => plot.x0 + inset,
            _ => plot.x1 - inset - w,
        };
        let y = match p {
            LegendPos::BottomLeft | LegendPos::BottomRight => plot.y1 - inset - h,
            _ => plot.y0 + inset,
        };
        Rect::new(x, y, w, h)
    };
    let pos = match pos {
        LegendPos::Auto => [LegendPos::TopRight, LegendPos::TopLeft, LegendPos::BottomRight, LegendPos::BottomLeft]
            .into_iter()
            .min_by_key(|&p| ink_in(img, corner(p)))
            .unwrap_or(LegendPos::TopRight),
        fixed => fixed,
    };
    let bx = corner(pos);
    draw::fill_rect(img, bx, WHITE);
    draw::stroke_rect(img, bx, FRAME);
    for (i, e) in entries.iter().enumerate() {
        let top = bx.y0 + pad + i as i64 * row;
        // Centre the sample on the capital height (rows 0..7 of the glyph).
        let mid = top as f64 + 3.5 * f64::from(m.text);
        let x0 = (bx.x0 + pad) as f64;
        let clip = Rect::of_image(img);
        match e.style {
            SeriesStyle::Markers => {
                let cx = x0 + sample as f64 / 2.0;
                draw::disc(img, clip, cx, mid, m.marker_radius, e.color);
            }
            SeriesStyle::Solid | SeriesStyle::Dashed => {
                let dash = (e.style == SeriesStyle::Dashed).then(|| m.dash());
                let pen = Pen { color: e.color, width: m.line_width, dash };
                draw::polyline(img, clip, &[(x0, mid), (x0 + sample as f64, mid)], pen);
            }
        }
        draw_text(img, bx.x0 + pad + sample + pad, top, e.name, m.text, INK);
    }
}

/// Number of pixels in `r` that carry data (neither background nor grid).
fn ink_in(img: &RgbImage, r: Rect) -> usize {
    let mut count = 0;
    for y in r.y0.max(0)..r.y1.min(i64::from(img.height())) {
        for x in r.x0.max(0)..r.x1.min(i64::from(img.width())) {
            let p = img.get_pixel(x as u32, y as u32).0;
            if p != WHITE && p != GRID {
                count += 1;
            }
        }
    }
    count
}
