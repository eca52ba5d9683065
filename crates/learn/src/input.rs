//! Reading feature rows to predict from a CSV file (`curvebridge predict --features`).
//!
//! The file needs a column for every model input feature (others are ignored);
//! `bridge_id` is kept when present. A fixed value can replace (or supply) one feature
//! column, e.g. the speed given on the command line.

use std::path::Path;

use crate::dataset::{BRIDGE_ID_COLUMN, parse_finite};
use crate::error::{LearnError, Result, io_err};

/// Rows read from a features CSV: an identifier and the model inputs, in model order.
#[derive(Debug, Clone, PartialEq)]
pub struct FeatureRows {
    /// `bridge_id` of each row (or `row N` when the column is absent).
    pub ids: Vec<String>,
    /// Input values of each row, in the order of the requested features.
    pub values: Vec<Vec<f64>>,
}

/// Read the columns `features` of every row; `fixed = Some((name, value))` sets that
/// feature to `value` on every row (the column may then be absent).
pub fn read_feature_csv(
    path: &Path,
    features: &[String],
    fixed: Option<(&str, f64)>,
) -> Result<FeatureRows> {
    let file = std::fs::File::open(path).map_err(io_err(path))?;
    let csv_err = crate::dataset::csv_error(path);
    let (mut rdr, headers) = crate::dataset::csv_with_headers(file, path)?;
    let col = |n: &str| headers.iter().position(|h| h == n);
    let mut cols = Vec::with_capacity(features.len());
    for f in features {
        let is_fixed = fixed.is_some_and(|(n, _)| n == f);
        match (col(f), is_fixed) {
            (_, true) => cols.push(None),
            (Some(c), false) => cols.push(Some(c)),
            (None, false) => {
                return Err(LearnError::MissingColumn {
                    path: path.to_path_buf(),
                    column: f.clone(),
                });
            }
        }
    }
    let id_col = col(BRIDGE_ID_COLUMN);
    let mut out = FeatureRows {
        ids: Vec::new(),
        values: Vec::new(),
    };
    for (i, rec) in rdr.records().enumerate() {
        let row = i + 1;
        let rec = rec.map_err(csv_err)?;
        let mut v = Vec::with_capacity(features.len());
        for (f, c) in features.iter().zip(&cols) {
            v.push(match (c, fixed) {
                (Some(c), _) => parse_finite(path, row, f, rec.get(*c).unwrap_or(""))?,
                (None, Some((_, value))) => value,
                (None, None) => unreachable!("a column is missing only for the fixed feature"),
            });
        }
        out.ids.push(match id_col.and_then(|c| rec.get(c)) {
            Some(id) if !id.is_empty() => id.to_string(),
            _ => format!("row {row}"),
        });
        out.values.push(v);
    }
    if out.values.is_empty() {
        return Err(LearnError::Data(format!(
            "{}: no rows to predict",
            path.display()
        )));
    }
    Ok(out)
}
