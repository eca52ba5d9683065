//! Labelled datasets: the study's `dataset.csv` (or any CSV with the same shape) read into
//! a feature matrix and integer performance levels.
//!
//! Required columns: every feature name passed by the caller, and `level` (an integer
//! 0–10). `bridge_id` is kept when present. Other columns (responses, ratios) are ignored.
//! Every cell must parse as a finite number; an error names the file, row and column.

use std::path::{Path, PathBuf};

use ndarray::Array2;

use crate::error::{LearnError, Result, io_err};

/// Name of the label column.
pub const LEVEL_COLUMN: &str = "level";
/// Name of the optional bridge identifier column.
pub const BRIDGE_ID_COLUMN: &str = "bridge_id";
/// Highest performance level (seed §3.1: levels 0–10).
pub const MAX_LEVEL: u32 = 10;

/// A labelled dataset: one row per (bridge, speed) case.
#[derive(Debug, Clone)]
pub struct Dataset {
    /// Where it was read from (for messages).
    pub source: PathBuf,
    /// Feature names, in column order of `x`.
    pub feature_names: Vec<String>,
    /// Feature matrix, one row per sample (units as in the column names).
    pub x: Array2<f64>,
    /// Performance level of each sample (0–10).
    pub levels: Vec<u32>,
    /// Bridge identifier of each sample (empty when the column is absent).
    pub bridge_ids: Vec<String>,
}

/// A CSV reader over `reader` (fields trimmed) and its header row; `source` names the file
/// in errors. Every CSV the learner reads opens through it.
pub(crate) fn csv_with_headers<R: std::io::Read>(
    reader: R,
    source: &Path,
) -> Result<(csv::Reader<R>, csv::StringRecord)> {
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(reader);
    let headers = rdr.headers().map_err(csv_error(source))?.clone();
    Ok((rdr, headers))
}

/// A CSV error of the file `source`.
pub(crate) fn csv_error(source: &Path) -> impl Fn(csv::Error) -> LearnError + Copy + '_ {
    move |e| LearnError::Csv {
        path: source.to_path_buf(),
        message: e.to_string(),
    }
}

impl Dataset {
    /// Read a dataset CSV, keeping the named feature columns in the given order.
    pub fn from_csv_path(path: &Path, feature_names: &[String]) -> Result<Dataset> {
        let file = std::fs::File::open(path).map_err(io_err(path))?;
        Dataset::from_reader(file, path, feature_names)
    }

    /// Read a dataset CSV from any reader; `source` names it in messages.
    pub fn from_reader<R: std::io::Read>(
        reader: R,
        source: &Path,
        feature_names: &[String],
    ) -> Result<Dataset> {
        let csv_err = csv_error(source);
        let (mut rdr, headers) = csv_with_headers(reader, source)?;
        let col = |name: &str| headers.iter().position(|h| h == name);
        let missing = |name: &str| LearnError::MissingColumn {
            path: source.to_path_buf(),
            column: name.to_string(),
        };
        let feat_cols: Vec<usize> = feature_names
            .iter()
            .map(|n| col(n).ok_or_else(|| missing(n)))
            .collect::<Result<_>>()?;
        let level_col = col(LEVEL_COLUMN).ok_or_else(|| missing(LEVEL_COLUMN))?;
        let id_col = col(BRIDGE_ID_COLUMN);

        let mut values = Vec::new();
        let mut levels = Vec::new();
        let mut ids = Vec::new();
        for (i, rec) in rdr.records().enumerate() {
            let row = i + 1;
            let rec = rec.map_err(csv_err)?;
            for (name, &c) in feature_names.iter().zip(&feat_cols) {
                values.push(parse_finite(source, row, name, rec.get(c).unwrap_or(""))?);
            }
            levels.push(parse_level(source, row, rec.get(level_col).unwrap_or(""))?);
            ids.push(id_col.and_then(|c| rec.get(c)).unwrap_or("").to_string());
        }
        if levels.is_empty() {
            return Err(LearnError::Data(format!(
                "{}: the dataset has no rows",
                source.display()
            )));
        }
        let x = Array2::from_shape_vec((levels.len(), feature_names.len()), values)
            .map_err(|e| LearnError::Data(e.to_string()))?;
        Ok(Dataset {
            source: source.to_path_buf(),
            feature_names: feature_names.to_vec(),
            x,
            levels,
            bridge_ids: ids,
        })
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.levels.len()
    }

    /// True if the dataset has no samples.
    pub fn is_empty(&self) -> bool {
        self.levels.is_empty()
    }

    /// Index of a feature by name.
    pub fn feature_index(&self, name: &str) -> Option<usize> {
        self.feature_names.iter().position(|n| n == name)
    }

    /// The distinct levels present, ascending.
    pub fn classes(&self) -> Vec<u32> {
        let mut c = self.levels.clone();
        c.sort_unstable();
        c.dedup();
        c
    }
}

/// Parse a finite number, or name the row and column.
pub(crate) fn parse_finite(path: &Path, row: usize, column: &str, cell: &str) -> Result<f64> {
    let bad = |problem: &str| LearnError::BadValue {
        path: path.to_path_buf(),
        row,
        column: column.to_string(),
        value: cell.to_string(),
        problem: problem.to_string(),
    };
    if cell.is_empty() {
        return Err(bad("empty cell"));
    }
    let v: f64 = cell.parse().map_err(|_| bad("not a number"))?;
    if !v.is_finite() {
        return Err(bad("not a finite number"));
    }
    Ok(v)
}

fn parse_level(path: &Path, row: usize, cell: &str) -> Result<u32> {
    let bad = |problem: String| LearnError::BadValue {
        path: path.to_path_buf(),
        row,
        column: LEVEL_COLUMN.to_string(),
        value: cell.to_string(),
        problem,
    };
    let v: u32 = cell
        .parse()
        .map_err(|_| bad("not an integer level".to_string()))?;
    if v > MAX_LEVEL {
        return Err(bad(format!("level above {MAX_LEVEL}")));
    }
    Ok(v)
}
