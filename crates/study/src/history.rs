//! Time histories for the time-history figure: read from a history CSV (the header names
//! each column with its unit, the first column is the time in s), pick one response, and
//! scale it to the unit engineers read (displacements in mm).

use std::path::Path;

use crate::{Result, StudyError};

/// A table of sampled signals.
#[derive(Debug, Clone, PartialEq)]
pub struct History {
    /// Column names (after the time column).
    pub names: Vec<String>,
    /// Time (s).
    pub t: Vec<f64>,
    /// One vector per name.
    pub columns: Vec<Vec<f64>>,
}

/// One response ready to plot.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    /// Column name without its unit suffix.
    pub name: String,
    /// Display unit, e.g. `mm`, `m/s²`.
    pub unit: String,
    pub t: Vec<f64>,
    pub y: Vec<f64>,
}

impl History {
    /// Parse CSV text (`origin` names it in errors). The first column is the time (s).
    pub fn from_csv_str(text: &str, origin: &str) -> Result<History> {
        let (mut reader, headers) = crate::csv_with_headers(text, origin)?;
        if headers.len() < 2 {
            return Err(StudyError::Input(format!(
                "{origin}: needs a time column and at least one response column"
            )));
        }
        let names: Vec<String> = headers.iter().skip(1).map(String::from).collect();
        let mut t = Vec::new();
        let mut columns = vec![Vec::new(); names.len()];
        for (row, record) in reader.records().enumerate() {
            let record = record.map_err(|e| StudyError::Input(format!("{origin}: {e}")))?;
            let line = row + 2;
            let value = |i: usize| -> Result<f64> {
                let text = record.get(i).unwrap_or("");
                text.parse::<f64>().map_err(|_| {
                    StudyError::Input(format!(
                        "{origin}: line {line}, column {}: {text:?} is not a number",
                        &headers[i]
                    ))
                })
            };
            t.push(value(0)?);
            for (i, col) in columns.iter_mut().enumerate() {
                col.push(value(i + 1)?);
            }
        }
        if t.len() < 4 {
            return Err(StudyError::Input(format!(
                "{origin}: {} samples; a time history needs at least 4",
                t.len()
            )));
        }
        Ok(History { names, t, columns })
    }

    /// From a time column and named channels (`(name with unit suffix, values)`).
    pub fn from_channels(t: Vec<f64>, channels: Vec<(String, Vec<f64>)>) -> Result<History> {
        if t.len() < 4 {
            return Err(StudyError::Input(format!(
                "{} samples; a time history needs at least 4",
                t.len()
            )));
        }
        let (names, columns): (Vec<String>, Vec<Vec<f64>>) = channels
            .into_iter()
            .filter(|(_, v)| v.len() == t.len())
            .unzip();
        Ok(History { names, t, columns })
    }

    /// Read a history CSV file.
    pub fn from_path(path: &Path) -> Result<History> {
        let text = std::fs::read_to_string(path).map_err(|e| StudyError::io(path, e))?;
        History::from_csv_str(&text, &path.display().to_string())
    }

    /// The response `name` (exact column name, or the first column containing it; default
    /// the first midspan lateral displacement), scaled for display.
    pub fn signal(&self, name: Option<&str>) -> Result<Signal> {
        let wanted = name.unwrap_or("midspan_lateral_disp");
        let i = self
            .names
            .iter()
            .position(|n| n == wanted)
            .or_else(|| self.names.iter().position(|n| n.contains(wanted)))
            .ok_or_else(|| {
                StudyError::Input(format!(
                    "no response {wanted:?} in the history; columns: {}",
                    self.names.join(", ")
                ))
            })?;
        let column = &self.names[i];
        let (scale, unit) = display_unit(column);
        let bare = ["_m_per_s2", "_m_s2", "_m_s", "_m", "_rad", "_mm"]
            .iter()
            .find_map(|suffix| column.strip_suffix(suffix))
            .unwrap_or(column);
        Ok(Signal {
            name: bare.to_string(),
            unit: unit.into(),
            t: self.t.clone(),
            y: self.columns[i].iter().map(|v| v * scale).collect(),
        })
    }
}

/// Scale and display unit of a column from its unit suffix: `_m` → mm, `_m_s2` → m/s²,
/// `_m_s` → mm/s, `_rad` → mrad; anything else unscaled.
pub fn display_unit(column: &str) -> (f64, &'static str) {
    if column.ends_with("_m_s2") || column.ends_with("_m_per_s2") {
        (1.0, "m/s²")
    } else if column.ends_with("_m_s") {
        (1e3, "mm/s")
    } else if column.ends_with("_m") {
        (1e3, "mm")
    } else if column.ends_with("_rad") {
        (1e3, "mrad")
    } else if column.ends_with("_mm") {
        (1.0, "mm")
    } else {
        (1.0, "")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CSV: &str = "t_s,span[0].midspan_lateral_disp_m,span[0].midspan_vertical_acc_m_s2\n0,0.001,0.1\n0.001,0.002,0.2\n0.002,0.0015,0.0\n0.003,0.0,-0.1\n";

    #[test]
    fn picks_and_scales_responses() {
        let h = History::from_csv_str(CSV, "h.csv").unwrap();
        let d = h.signal(None).unwrap();
        assert_eq!(
            (d.name.as_str(), d.unit.as_str()),
            ("span[0].midspan_lateral_disp", "mm")
        );
        assert_eq!(d.y, vec![1.0, 2.0, 1.5, 0.0]);
        let a = h.signal(Some("vertical_acc")).unwrap();
        assert_eq!(a.unit, "m/s²");
        let e = h.signal(Some("pier")).unwrap_err().to_string();
        assert!(e.contains("columns: span[0]"), "{e}");
    }

    #[test]
    fn bad_cells_name_line_and_column() {
        let bad = CSV.replace("0.002,0.0015", "0.002,x");
        let e = History::from_csv_str(&bad, "h.csv")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("h.csv: line 4, column span[0].midspan_lateral_disp_m"),
            "{e}"
        );
    }
}
