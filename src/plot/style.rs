//! Shared look of all figures: colours and size-dependent metrics.

use super::font::text_height;

pub(crate) const WHITE: [u8; 3] = [255, 255, 255];
/// Text and axis colour: near-black reads as black but is softer on white.
pub(crate) const INK: [u8; 3] = [25, 25, 25];
pub(crate) const GRID: [u8; 3] = [225, 225, 225];
/// Outline of legend boxes and image frames.
pub(crate) const FRAME: [u8; 3] = [150, 150, 150];

/// Metrics derived from the figure size so text stays legible on large
/// figures without crowding small ones.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Metrics {
    /// Integer scale for tick labels, axis labels and legend text.
    pub text: u32,
    /// Integer scale for the title.
    pub title: u32,
    /// Generic spacing unit in pixels.
    pub pad: i64,
    pub tick_len: i64,
    pub line_width: f64,
    pub marker_radius: f64,
}

impl Metrics {
    pub fn for_size(width: u32, height: u32) -> Self {
        let big = width >= 560 && height >= 360;
        let text = if big { 2 } else { 1 };
        Metrics {
            text,
            title: if width >= 240 { 2 } else { 1 },
            pad: 6 * i64::from(text),
            tick_len: 4 * i64::from(text),
            line_width: if big { 3.0 } else { 2.0 },
            marker_radius: if big { 4.5 } else { 3.5 },
        }
    }

    /// Height of one line of regular text.
    pub fn line_height(&self) -> i64 {
        i64::from(text_height(self.text))
    }

    /// Dash pattern proportional to the line width so dashes stay visible.
    pub fn dash(&self) -> (f64, f64) {
        (4.0 * self.line_width, 2.5 * self.line_width)
    }
}
