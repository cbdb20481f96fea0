//! Dependency-light figure rendering to PNG (only the `image` crate).
//!
//! Used for validation and tuning figures (error curves, error maps) that
//! must be produced headless and reproducibly, without system fonts or a
//! plotting stack. Everything is drawn with integer-scaled bitmap text and
//! simple raster primitives.
//!
//! ```no_run
//! use sgltc::plot::{write_png_atomic, LinePlot, Series};
//! let plot = LinePlot::new()
//!     .title("Error vs roughness")
//!     .x_label("roughness")
//!     .y_label("RMSE")
//!     .log_x(true)
//!     .series(Series::new("SG", vec![(0.01, 0.2), (0.1, 0.05), (1.0, 0.01)]));
//! write_png_atomic(std::path::Path::new("error.png"), &plot.render(800, 500))?;
//! # Ok::<(), sgltc::plot::PlotError>(())
//! ```

mod colormap;
mod compose;
mod draw;
mod error;
mod font;
mod format;
mod heatmap;
mod legend;
mod line;
mod png;
mod style;
mod ticks;

pub use colormap::{colormap, Colormap, NAN_COLOR};
pub use compose::side_by_side;
pub use error::PlotError;
pub use font::{draw_text, draw_text_bold, draw_text_vertical, text_height, text_width};
pub use format::{format_compact, format_tick};
pub use heatmap::Heatmap;
pub use legend::LegendPos;
pub use line::{LinePlot, Series, SeriesStyle, PALETTE};
pub use png::write_png_atomic;
pub use ticks::{linear_ticks, log_ticks, nice_step};
