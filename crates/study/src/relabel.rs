//! Relabel a study's `dataset.csv` under another amplitude reading without re-running the
//! sweep: every row carries both readings' evaluation values (`max_ratio_max_abs`,
//! `max_ratio_half_peak_to_peak`, already the label statistic over the realisations), so
//! the label is `min(10, ⌊10·value⌋)` of the chosen one (seed Fig. 11, `assess::level_of`).

use std::path::Path;

use crate::assess::{AmplitudeRule, level_of};
use crate::{Result, StudyError};

/// The column holding the evaluation value under `rule`.
pub fn value_column(rule: AmplitudeRule) -> &'static str {
    match rule {
        AmplitudeRule::MaxAbs => "max_ratio_max_abs",
        AmplitudeRule::HalfPeakToPeak => "max_ratio_half_peak_to_peak",
    }
}

/// `text` (a dataset.csv from `origin`) with `max_ratio` and `level` taken from the
/// evaluation value under `rule`. Errors name the file, line and column.
pub fn relabel_csv(text: &str, origin: &str, rule: AmplitudeRule) -> Result<String> {
    let mut rdr = csv::Reader::from_reader(text.as_bytes());
    let headers = rdr
        .headers()
        .map_err(|e| StudyError::Input(format!("{origin}: {e}")))?
        .clone();
    let col = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| {
            StudyError::Input(format!(
                "{origin}: no column {name:?} (a dataset written before both readings were kept: re-run the study)"
            ))
        })
    };
    let (src, ratio, level) = (col(value_column(rule))?, col("max_ratio")?, col("level")?);
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(&headers).expect("in-memory write");
    for (i, rec) in rdr.records().enumerate() {
        let line = i + 2;
        let rec = rec.map_err(|e| StudyError::Input(format!("{origin}: line {line}: {e}")))?;
        let cell = rec.get(src).unwrap_or("");
        let v: f64 = cell
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| {
                StudyError::Input(format!(
                    "{origin}: line {line}, column {}: {cell:?}: not a number",
                    value_column(rule)
                ))
            })?;
        let mut row: Vec<String> = rec.iter().map(str::to_string).collect();
        row[ratio] = v.to_string();
        row[level] = level_of(v).to_string();
        w.write_record(&row).expect("in-memory write");
    }
    Ok(String::from_utf8(w.into_inner().expect("in-memory writer")).expect("UTF-8"))
}

/// Relabel the dataset file `src` under `rule` into `dst`.
pub fn relabel_file(src: &Path, dst: &Path, rule: AmplitudeRule) -> Result<()> {
    let text = std::fs::read_to_string(src).map_err(|e| StudyError::io(src, e))?;
    let out = relabel_csv(&text, &src.display().to_string(), rule)?;
    crate::store::write_atomic(dst, out.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relabels_from_the_other_reading() {
        // Definition of the level (seed Fig. 11 in 10 % bands): 0.734 → 7, 1.2 → 10.
        let text = "bridge_id,max_ratio_max_abs,max_ratio_half_peak_to_peak,max_ratio,level\n\
                    B01,1.2,0.734,1.2,10\n";
        let out = relabel_csv(text, "d.csv", AmplitudeRule::HalfPeakToPeak).unwrap();
        assert_eq!(out.lines().nth(1), Some("B01,1.2,0.734,0.734,7"));
        let back = relabel_csv(&out, "d.csv", AmplitudeRule::MaxAbs).unwrap();
        assert_eq!(back, text);
        let e = relabel_csv("bridge_id,level\nB01,3\n", "old.csv", AmplitudeRule::MaxAbs)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("old.csv") && e.contains("max_ratio_max_abs"),
            "{e}"
        );
        let e = relabel_csv(
            "max_ratio_max_abs,max_ratio,level\nx,1,10\n",
            "bad.csv",
            AmplitudeRule::MaxAbs,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("line 2") && e.contains("\"x\""), "{e}");
    }
}
