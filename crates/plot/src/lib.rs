//! Figures (SVG and PNG) with plotters and an embedded font, so they render on a fresh
//! machine with no system font libraries (see docs/references.md §N3).
//!
//! The figures the project draws are described as plain data and rendered by [`save`]:
//! - [`LinePlot`]: several named series of (x, y) points — time histories, spectra,
//!   accuracy against the number of features;
//! - [`BarChart`]: named categories with one or more groups of bars side by side, and
//!   horizontal reference lines — per-bridge values against a code limit, level
//!   histograms, feature scores per task;
//! - [`Heatmap`]: a labelled matrix with the value written in each cell — confusion
//!   matrices;
//! - [`Figure::Panels`]: a grid of figures sharing one canvas — one panel per speed.
//!
//! The output format follows the file extension: `.svg` or `.png`.
//!
//! Text is drawn with DejaVu Sans (Bitstream Vera licence, `assets/fonts/`), embedded in
//! the binary and registered with plotters' `ab_glyph` font table under the family
//! `"sans-serif"` on first use.

mod bar;
mod heatmap;
mod line;
mod style;

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

pub use bar::{BarChart, BarGroup, ReferenceLine};
pub use heatmap::Heatmap;
pub use line::{LinePlot, Series};
pub use style::PALETTE;

/// The embedded font (DejaVu Sans).
static FONT_BYTES: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");

/// The font family name every figure uses.
pub const FONT_FAMILY: &str = "sans-serif";

/// Errors while drawing or writing a figure.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// The path's extension names no supported format.
    #[error("{path}: unsupported figure format (use a .svg or .png file name)")]
    Format {
        /// The offending path.
        path: String,
    },
    /// The figure description cannot be drawn (empty, non-finite values, …).
    #[error("{path}: {message}")]
    Invalid {
        /// The output path.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// The backend failed while drawing or writing the file.
    #[error("{path}: drawing failed: {message}")]
    Draw {
        /// The output path.
        path: String,
        /// The backend's message.
        message: String,
    },
    /// The output directory could not be created.
    #[error("{path}: {source}")]
    Io {
        /// The output path.
        path: String,
        /// The underlying error.
        source: std::io::Error,
    },
}

/// A figure to draw.
#[derive(Debug, Clone)]
pub enum Figure {
    /// Line plot of several series.
    Line(LinePlot),
    /// Bar chart with optional reference lines.
    Bar(BarChart),
    /// Labelled matrix of values.
    Heatmap(Heatmap),
    /// A grid of figures on one canvas, filled row by row.
    Panels {
        /// Title above the grid (empty for none).
        title: String,
        /// Number of columns of the grid (at least 1).
        columns: usize,
        /// The panels.
        panels: Vec<Figure>,
    },
}

impl From<LinePlot> for Figure {
    fn from(p: LinePlot) -> Self {
        Figure::Line(p)
    }
}
impl From<BarChart> for Figure {
    fn from(p: BarChart) -> Self {
        Figure::Bar(p)
    }
}
impl From<Heatmap> for Figure {
    fn from(p: Heatmap) -> Self {
        Figure::Heatmap(p)
    }
}

/// Output format of a figure file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Scalable vector graphics.
    Svg,
    /// Portable network graphics (RGB bitmap).
    Png,
}

impl Format {
    /// The format named by a path's extension (case-insensitive), if supported.
    pub fn from_path(path: &Path) -> Option<Format> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "svg" => Some(Format::Svg),
            "png" => Some(Format::Png),
            _ => None,
        }
    }
}

/// Register the embedded font with plotters (idempotent; done by [`save`] itself).
pub fn register_embedded_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid TrueType file checked by the tests; a failure here would
        // only mean text is missing, never a crash.
        let _ = plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, FONT_BYTES);
        let _ = plotters::style::register_font(FONT_FAMILY, FontStyle::Bold, FONT_BYTES);
    });
}

/// Draw `figure` into `path` (format from the extension), `size` = (width, height) in
/// pixels. Creates the parent directory if needed.
pub fn save(figure: &Figure, path: &Path, size: (u32, u32)) -> Result<(), PlotError> {
    register_embedded_font();
    let shown = path.display().to_string();
    let format = Format::from_path(path).ok_or_else(|| PlotError::Format {
        path: shown.clone(),
    })?;
    if size.0 < 50 || size.1 < 50 {
        return Err(PlotError::Invalid {
            path: shown,
            message: format!("figure size {}×{} px is too small", size.0, size.1),
        });
    }
    figure.validate().map_err(|message| PlotError::Invalid {
        path: shown.clone(),
        message,
    })?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|source| PlotError::Io {
            path: shown.clone(),
            source,
        })?;
    }
    let to_err = |message: String| PlotError::Draw {
        path: shown.clone(),
        message,
    };
    match format {
        Format::Svg => {
            let root = SVGBackend::new(path, size).into_drawing_area();
            draw_figure(&root, figure).map_err(to_err)?;
            root.present().map_err(|e| to_err(e.to_string()))?;
        }
        Format::Png => {
            let root = BitMapBackend::new(path, size).into_drawing_area();
            draw_figure(&root, figure).map_err(to_err)?;
            root.present().map_err(|e| to_err(e.to_string()))?;
        }
    }
    Ok(())
}

impl Figure {
    /// Check the description can be drawn; the message says what is wrong.
    pub fn validate(&self) -> Result<(), String> {
        match self {
            Figure::Line(p) => p.validate(),
            Figure::Bar(p) => p.validate(),
            Figure::Heatmap(p) => p.validate(),
            Figure::Panels {
                columns, panels, ..
            } => {
                if *columns == 0 {
                    return Err("a panel grid needs at least one column".into());
                }
                if panels.is_empty() {
                    return Err("a panel grid needs at least one panel".into());
                }
                panels.iter().try_for_each(Figure::validate)
            }
        }
    }
}

/// Draw a figure on any plotters drawing area (SVG, bitmap, or a sub-area).
pub fn draw_figure<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    figure: &Figure,
) -> Result<(), String> {
    area.fill(&WHITE).map_err(|e| e.to_string())?;
    match figure {
        Figure::Line(p) => line::draw(area, p),
        Figure::Bar(p) => bar::draw(area, p),
        Figure::Heatmap(p) => heatmap::draw(area, p),
        Figure::Panels {
            title,
            columns,
            panels,
        } => {
            let inner = if title.is_empty() {
                area.clone()
            } else {
                area.titled(title, (FONT_FAMILY, 24).into_font())
                    .map_err(|e| e.to_string())?
            };
            let cols = (*columns).max(1);
            let rows = panels.len().div_ceil(cols);
            let cells = inner.split_evenly((rows, cols));
            for (cell, panel) in cells.iter().zip(panels) {
                draw_figure(cell, panel)?;
            }
            Ok(())
        }
    }
}

/// A (min, max) range of finite values padded by `pad` of its width on both sides; a
/// degenerate range is widened to ±1 (or ±10 %) around its value.
pub(crate) fn padded_range(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo <= f64::EPSILON * hi.abs().max(1.0) {
        let half = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        return (lo - half, hi + half);
    }
    let w = hi - lo;
    (lo - pad * w, hi + pad * w)
}
