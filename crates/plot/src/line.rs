//! Line plots of several named series on linear axes.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::style::{AXIS_PX, TICK_PX, TITLE_PX, colour};
use crate::{FONT_FAMILY, padded_range};

/// One named series of (x, y) points, drawn as a polyline.
#[derive(Debug, Clone, Default)]
pub struct Series {
    /// Legend label (empty: not in the legend).
    pub label: String,
    /// The points, in drawing order.
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A series from a label and its points.
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
        }
    }

    /// A series from separate x and y slices (the shorter length is used).
    pub fn from_xy(label: impl Into<String>, x: &[f64], y: &[f64]) -> Self {
        Series::new(label, x.iter().copied().zip(y.iter().copied()).collect())
    }
}

/// A line plot: axes, labels and several series.
#[derive(Debug, Clone, Default)]
pub struct LinePlot {
    /// Caption above the plot.
    pub title: String,
    /// x-axis description, with its unit.
    pub x_label: String,
    /// y-axis description, with its unit.
    pub y_label: String,
    /// The series, coloured in palette order.
    pub series: Vec<Series>,
    /// Fixed x range; `None` fits the data.
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range; `None` fits the data with 5 % padding.
    pub y_range: Option<(f64, f64)>,
    /// Draw a small circle at every point (for short series such as accuracy vs k).
    pub markers: bool,
}

impl LinePlot {
    /// An empty plot with a title and axis labels.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        LinePlot {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            ..LinePlot::default()
        }
    }

    /// Add a series (builder style).
    pub fn with_series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    pub(crate) fn validate(&self) -> Result<(), String> {
        if self.series.iter().all(|s| s.points.is_empty()) {
            return Err(format!("line plot \"{}\" has no points", self.title));
        }
        for (lo, hi) in self.x_range.iter().chain(self.y_range.iter()) {
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(format!(
                    "line plot \"{}\": bad axis range {lo}..{hi}",
                    self.title
                ));
            }
        }
        Ok(())
    }
}

pub(crate) fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &LinePlot,
) -> Result<(), String> {
    let all = || p.series.iter().flat_map(|s| s.points.iter());
    let (x0, x1) = p
        .x_range
        .unwrap_or_else(|| padded_range(all().map(|q| q.0), 0.0));
    let (y0, y1) = p
        .y_range
        .unwrap_or_else(|| padded_range(all().map(|q| q.1), 0.05));
    let mut chart = ChartBuilder::on(area)
        .caption(&p.title, (FONT_FAMILY, TITLE_PX))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc(&p.x_label)
        .y_desc(&p.y_label)
        .axis_desc_style((FONT_FAMILY, AXIS_PX))
        .label_style((FONT_FAMILY, TICK_PX))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|e| e.to_string())?;
    let mut any_label = false;
    for (i, s) in p.series.iter().enumerate() {
        let c = colour(i);
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|q| q.0.is_finite() && q.1.is_finite())
            .collect();
        let drawn = chart
            .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))
            .map_err(|e| e.to_string())?;
        if !s.label.is_empty() {
            any_label = true;
            drawn.label(s.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
            });
        }
        if p.markers {
            chart
                .draw_series(pts.iter().map(|&q| Circle::new(q, 3, c.filled())))
                .map_err(|e| e.to_string())?;
        }
    }
    if any_label {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .label_font((FONT_FAMILY, TICK_PX))
            .draw()
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}
