//! Figures of the study, drawn with `curvebridge-plot` (SVG and PNG, embedded font):
//! - seed Fig. 13: the evaluation value (max ratio, %) of every bridge, one panel per speed,
//!   with the 100 % line;
//! - seed Fig. 14: the distribution of performance levels;
//! - a time history with its amplitude spectrum (seed Fig. 9–10 style) for one response.

use std::path::{Path, PathBuf};

use curvebridge_plot::{BarChart, BarGroup, Figure, LinePlot, ReferenceLine, Series, save};

use crate::report::level_counts;
use crate::results::StudyResults;
use crate::spectrum::amplitude_spectrum;
use crate::{Result, StudyError};

fn plot_err(e: curvebridge_plot::PlotError) -> StudyError {
    StudyError::Run(format!("figure: {e}"))
}

/// Save `figure` as `<stem>.svg` and `<stem>.png` in `dir`.
fn save_both(figure: &Figure, dir: &Path, stem: &str, size: (u32, u32)) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    for ext in ["svg", "png"] {
        let path = dir.join(format!("{stem}.{ext}"));
        save(figure, &path, size).map_err(plot_err)?;
        out.push(path);
    }
    Ok(out)
}

/// Seed Fig. 13: evaluation value per bridge, one panel per speed.
pub fn fig13(res: &StudyResults) -> Figure {
    let panels = res
        .meta
        .speeds_kmh
        .iter()
        .filter_map(|&v| {
            let at: Vec<_> = res.records.iter().filter(|r| r.speed_kmh == v).collect();
            if at.is_empty() {
                return None;
            }
            let chart = BarChart::new(
                format!("{v} km/h"),
                "bridge",
                "max evaluation value (%)",
                at.iter().map(|r| r.bridge_id.clone()).collect(),
            )
            .with_group(BarGroup::new(
                "",
                at.iter().map(|r| 100.0 * r.label().max_ratio).collect(),
            ))
            .with_reference(ReferenceLine::new("limit (100 %)", 100.0));
            Some(Figure::Bar(chart))
        })
        .collect();
    Figure::Panels {
        title: "Maximum evaluation value of every bridge (cf. seed Fig. 13)".into(),
        columns: 1,
        panels,
    }
}

/// Seed Fig. 14: number of cases per performance level.
pub fn fig14(res: &StudyResults) -> Figure {
    let counts = level_counts(&res.records);
    Figure::Bar(
        BarChart::new(
            format!(
                "Distribution of performance levels, {} cases (cf. seed Fig. 14)",
                res.records.len()
            ),
            "performance level",
            "cases",
            (0..=10).map(|l| l.to_string()).collect(),
        )
        .with_group(BarGroup::new(
            "",
            counts.iter().map(|&c| c as f64).collect(),
        )),
    )
}

/// Draw Fig. 13 and Fig. 14 into `dir`; returns the files written.
pub fn study_figures(res: &StudyResults, dir: &Path) -> Result<Vec<PathBuf>> {
    let rows = res.meta.speeds_kmh.len().max(1) as u32;
    let mut files = save_both(
        &fig13(res),
        dir,
        "fig13_max_ratio_by_bridge",
        (1800, 330 * rows + 60),
    )?;
    files.extend(save_both(&fig14(res), dir, "fig14_levels", (900, 600))?);
    Ok(files)
}

/// A time history (top) and its single-sided amplitude spectrum up to `f_max_hz` (bottom).
/// `t` in s, `y` in `unit`; the spectrum is of the record minus its mean.
pub fn history_figure(
    title: &str,
    name: &str,
    unit: &str,
    t: &[f64],
    y: &[f64],
    f_max_hz: f64,
) -> Result<Figure> {
    if t.len() < 4 || t.len() != y.len() {
        return Err(StudyError::Input(format!(
            "{name}: a time history needs ≥ 4 samples (got {} times, {} values)",
            t.len(),
            y.len()
        )));
    }
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    let spectrum = amplitude_spectrum(y, dt, f_max_hz);
    let time = LinePlot::new(
        format!("{name}: time history"),
        "time (s)",
        format!("{name} ({unit})"),
    )
    .with_series(Series::from_xy("", t, y));
    let freq = LinePlot::new(
        format!("{name}: amplitude spectrum"),
        "frequency (Hz)",
        format!("amplitude ({unit})"),
    )
    .with_series(Series::new("", spectrum));
    Ok(Figure::Panels {
        title: title.into(),
        columns: 1,
        panels: vec![Figure::Line(time), Figure::Line(freq)],
    })
}

/// Save a figure to `path` (format from the extension) at a size suited to two panels.
pub fn save_history(figure: &Figure, path: &Path) -> Result<()> {
    save(figure, path, (1200, 900)).map_err(plot_err)
}
