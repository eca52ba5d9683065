//! Heatmaps: a labelled matrix with its value written in each cell (confusion matrices).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::FONT_FAMILY;
use crate::style::{AXIS_PX, TICK_PX, TITLE_PX};

/// A matrix drawn as coloured cells: white at the minimum, dark blue at the maximum.
/// Row 0 is drawn at the top.
#[derive(Debug, Clone, Default)]
pub struct Heatmap {
    /// Caption above the matrix.
    pub title: String,
    /// x-axis (column) description, e.g. "predicted level".
    pub x_label: String,
    /// y-axis (row) description, e.g. "true level".
    pub y_label: String,
    /// Column names.
    pub columns: Vec<String>,
    /// Row names.
    pub rows: Vec<String>,
    /// `values[row][column]`.
    pub values: Vec<Vec<f64>>,
    /// Decimal places of the number written in each cell.
    pub decimals: usize,
}

impl Heatmap {
    pub(crate) fn validate(&self) -> Result<(), String> {
        if self.rows.is_empty() || self.columns.is_empty() {
            return Err(format!("heatmap \"{}\" is empty", self.title));
        }
        if self.values.len() != self.rows.len()
            || self.values.iter().any(|r| r.len() != self.columns.len())
        {
            return Err(format!(
                "heatmap \"{}\": values are not {}×{}",
                self.title,
                self.rows.len(),
                self.columns.len()
            ));
        }
        Ok(())
    }
}

pub(crate) fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &Heatmap,
) -> Result<(), String> {
    let (nr, nc) = (p.rows.len(), p.columns.len());
    let finite = || p.values.iter().flatten().copied().filter(|v| v.is_finite());
    let lo = finite().fold(f64::INFINITY, f64::min);
    let hi = finite().fold(f64::NEG_INFINITY, f64::max);
    let span = if hi > lo { hi - lo } else { 1.0 };
    let mut chart = ChartBuilder::on(area)
        .caption(&p.title, (FONT_FAMILY, TITLE_PX))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(64)
        .build_cartesian_2d(-0.5..nc as f64 - 0.5, -0.5..nr as f64 - 0.5)
        .map_err(|e| e.to_string())?;
    // Row 0 at the top: y coordinate of row r is nr-1-r.
    let cols = &p.columns;
    let rows = &p.rows;
    let on_cell = |v: f64| (v - v.round()).abs() < 1e-6 && v.round() >= 0.0;
    let xf = |x: &f64| {
        if !on_cell(*x) {
            return String::new();
        }
        cols.get(x.round() as usize).cloned().unwrap_or_default()
    };
    let yf = |y: &f64| {
        let r = nr as f64 - 1.0 - y.round();
        if !on_cell(*y) || r < 0.0 {
            return String::new();
        }
        rows.get(r as usize).cloned().unwrap_or_default()
    };
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(&p.x_label)
        .y_desc(&p.y_label)
        .x_labels(nc)
        .y_labels(nr)
        .x_label_formatter(&xf)
        .y_label_formatter(&yf)
        .label_style((FONT_FAMILY, TICK_PX))
        .axis_desc_style((FONT_FAMILY, AXIS_PX))
        .draw()
        .map_err(|e| e.to_string())?;
    let mut cells = Vec::new();
    let mut texts = Vec::new();
    for (r, row) in p.values.iter().enumerate() {
        let y = (nr - 1 - r) as f64;
        for (c, &v) in row.iter().enumerate() {
            let x = c as f64;
            let t = if v.is_finite() { (v - lo) / span } else { 0.0 };
            let shade = |a: f64, b: f64| (a + (b - a) * t).round() as u8;
            let fill = RGBColor(shade(255.0, 8.0), shade(255.0, 48.0), shade(255.0, 107.0));
            cells.push(Rectangle::new(
                [(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)],
                fill.filled(),
            ));
            let ink = if t > 0.55 { WHITE } else { BLACK };
            let label = if v.is_finite() {
                format!("{:.*}", p.decimals, v)
            } else {
                "–".into()
            };
            texts.push(Text::new(
                label,
                (x, y),
                (FONT_FAMILY, TICK_PX + 2)
                    .into_font()
                    .color(&ink)
                    .pos(Pos::new(HPos::Center, VPos::Center)),
            ));
        }
    }
    chart.draw_series(cells).map_err(|e| e.to_string())?;
    chart.draw_series(texts).map_err(|e| e.to_string())?;
    Ok(())
}
