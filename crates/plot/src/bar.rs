//! Bar charts: named categories, one or more groups of bars side by side, and horizontal
//! reference lines (e.g. a code limit or the seed's published value).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::FONT_FAMILY;
use crate::style::{AXIS_PX, TICK_PX, TITLE_PX, colour};

/// One group of bars: one value per category, in the chart's category order.
#[derive(Debug, Clone, Default)]
pub struct BarGroup {
    /// Legend label (empty: not in the legend).
    pub label: String,
    /// One value per category (NaN: no bar).
    pub values: Vec<f64>,
}

impl BarGroup {
    /// A group from a label and its values.
    pub fn new(label: impl Into<String>, values: Vec<f64>) -> Self {
        BarGroup {
            label: label.into(),
            values,
        }
    }
}

/// A horizontal dashed line across the chart at `value`, with a legend label.
#[derive(Debug, Clone, Default)]
pub struct ReferenceLine {
    /// Legend label (e.g. "limit (ratio = 1)").
    pub label: String,
    /// The y value, in the chart's y unit.
    pub value: f64,
}

impl ReferenceLine {
    /// A reference line from a label and its value.
    pub fn new(label: impl Into<String>, value: f64) -> Self {
        ReferenceLine {
            label: label.into(),
            value,
        }
    }
}

/// A bar chart.
#[derive(Debug, Clone, Default)]
pub struct BarChart {
    /// Caption above the chart.
    pub title: String,
    /// x-axis description.
    pub x_label: String,
    /// y-axis description, with its unit.
    pub y_label: String,
    /// Category names along x (bridge ids, levels, feature names, …).
    pub categories: Vec<String>,
    /// Groups drawn side by side within each category, coloured in palette order.
    pub groups: Vec<BarGroup>,
    /// Horizontal reference lines.
    pub reference_lines: Vec<ReferenceLine>,
    /// Fixed y range; `None` spans 0, the values and the reference lines.
    pub y_range: Option<(f64, f64)>,
}

impl BarChart {
    /// An empty chart with a title, axis labels and categories.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        categories: Vec<String>,
    ) -> Self {
        BarChart {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            categories,
            ..BarChart::default()
        }
    }

    /// Add a group of bars (builder style).
    pub fn with_group(mut self, group: BarGroup) -> Self {
        self.groups.push(group);
        self
    }

    /// Add a reference line (builder style).
    pub fn with_reference(mut self, line: ReferenceLine) -> Self {
        self.reference_lines.push(line);
        self
    }

    pub(crate) fn validate(&self) -> Result<(), String> {
        if self.categories.is_empty() {
            return Err(format!("bar chart \"{}\" has no categories", self.title));
        }
        if self.groups.is_empty() {
            return Err(format!("bar chart \"{}\" has no bar groups", self.title));
        }
        for g in &self.groups {
            if g.values.len() != self.categories.len() {
                return Err(format!(
                    "bar chart \"{}\": group \"{}\" has {} values for {} categories",
                    self.title,
                    g.label,
                    g.values.len(),
                    self.categories.len()
                ));
            }
        }
        if let Some((lo, hi)) = self.y_range
            && !(lo.is_finite() && hi.is_finite() && lo < hi)
        {
            return Err(format!(
                "bar chart \"{}\": bad y range {lo}..{hi}",
                self.title
            ));
        }
        Ok(())
    }
}

pub(crate) fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &BarChart,
) -> Result<(), String> {
    let n = p.categories.len();
    let values = p
        .groups
        .iter()
        .flat_map(|g| g.values.iter().copied())
        .chain(p.reference_lines.iter().map(|r| r.value))
        .chain(std::iter::once(0.0));
    let (y0, y1) = p.y_range.unwrap_or_else(|| {
        // Bars rise from zero: pad away from zero only.
        let (mut lo, mut hi) = (0.0f64, 0.0f64);
        for v in values.filter(|v| v.is_finite()) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
        if hi - lo <= 0.0 {
            hi = 1.0;
        }
        let w = hi - lo;
        (
            if lo < 0.0 { lo - 0.05 * w } else { 0.0 },
            if hi > 0.0 { hi + 0.05 * w } else { 0.0 },
        )
    });

    // Label every category, or every `stride`-th one when there are many.
    let stride = n.div_ceil(50).max(1);
    let longest = p
        .categories
        .iter()
        .map(|c| c.chars().count())
        .max()
        .unwrap_or(1);
    let rotate = n > 8 && longest > 3;
    let x_area = if rotate {
        (longest as u32 * 7 + 30).min(220)
    } else {
        42
    };

    let mut chart = ChartBuilder::on(area)
        .caption(&p.title, (FONT_FAMILY, TITLE_PX))
        .margin(12)
        .x_label_area_size(x_area)
        .y_label_area_size(64)
        .build_cartesian_2d(-0.5..n as f64 - 0.5, y0..y1)
        .map_err(|e| e.to_string())?;
    let cats = &p.categories;
    let fmt = |x: &f64| {
        let i = x.round();
        if (x - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < cats.len() {
            cats[i as usize].clone()
        } else {
            String::new()
        }
    };
    // plotters anchors mesh labels at their centre, which puts rotated labels across the
    // axis: rotated labels are drawn below the axis here instead.
    let blank = |_: &f64| String::new();
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_desc(&p.x_label)
        .y_desc(&p.y_label)
        .x_labels(if rotate { 0 } else { n.div_ceil(stride) })
        .x_label_formatter(if rotate { &blank } else { &fmt })
        .label_style((FONT_FAMILY, TICK_PX))
        .axis_desc_style((FONT_FAMILY, AXIS_PX))
        .light_line_style(RGBColor(235, 235, 235))
        .y_max_light_lines(2)
        .draw()
        .map_err(|e| e.to_string())?;
    if rotate {
        let style = (FONT_FAMILY, TICK_PX)
            .into_font()
            .transform(FontTransform::Rotate90)
            .into_text_style(area)
            .pos(Pos::new(HPos::Left, VPos::Center));
        let (bx, by) = area.get_base_pixel();
        for i in (0..n).step_by(stride) {
            let (x, y) = chart.backend_coord(&(i as f64, y0));
            area.draw_text(&p.categories[i], &style, (x - bx, y - by + 6))
                .map_err(|e| e.to_string())?;
        }
    }

    let k = p.groups.len() as f64;
    let slot = 0.8 / k;
    let base = 0.0f64.clamp(y0, y1);
    for (gi, g) in p.groups.iter().enumerate() {
        let c = colour(gi);
        let bars = g
            .values
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(i, &v)| {
                let left = i as f64 - 0.4 + gi as f64 * slot;
                Rectangle::new(
                    [(left, base), (left + slot * 0.92, v.clamp(y0, y1))],
                    c.filled(),
                )
            });
        let drawn = chart.draw_series(bars).map_err(|e| e.to_string())?;
        if !g.label.is_empty() && (p.groups.len() > 1 || !p.reference_lines.is_empty()) {
            drawn
                .label(g.label.clone())
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], c.filled()));
        }
    }
    for (ri, r) in p.reference_lines.iter().enumerate() {
        if !r.value.is_finite() {
            continue;
        }
        let c = if ri == 0 {
            BLACK
        } else {
            colour(p.groups.len() + ri)
        };
        let pts = vec![(-0.5, r.value), (n as f64 - 0.5, r.value)];
        let drawn = chart
            .draw_series(DashedLineSeries::new(pts, 8, 5, c.stroke_width(2)))
            .map_err(|e| e.to_string())?;
        if !r.label.is_empty() {
            drawn.label(r.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
            });
        }
    }
    let legend = p.reference_lines.iter().any(|r| !r.label.is_empty())
        || (p.groups.len() > 1 && p.groups.iter().any(|g| !g.label.is_empty()));
    if legend {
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
