//! A study folder's results gathered in dataset order, and the files made from them:
//! `dataset.csv`, `report.md` and the figures. Used after a run and by `merge`.

use std::path::{Path, PathBuf};

use crate::case::{CaseRecord, case_key};
use crate::store::{OutDir, StudyMeta, dataset_csv, write_atomic};
use crate::{Result, StudyError};

/// The stored results of one study folder.
#[derive(Debug, Clone)]
pub struct StudyResults {
    pub meta: StudyMeta,
    /// Records present, sorted by bridge (inventory order) then speed.
    pub records: Vec<CaseRecord>,
    /// Keys of the campaign's cases with no record yet.
    pub missing: Vec<String>,
}

/// Paths of the files [`StudyResults::write_outputs`] wrote.
#[derive(Debug, Clone, Default)]
pub struct Outputs {
    pub dataset: PathBuf,
    pub report: PathBuf,
    pub figures: Vec<PathBuf>,
}

impl StudyResults {
    /// Gather the records of `out` for its `study.json`.
    pub fn load(out: &OutDir) -> Result<StudyResults> {
        let meta = out
            .read_meta()?
            .ok_or_else(|| StudyError::Input(format!("{}: no study.json", out.root.display())))?;
        let mut stored = out.read_all_cases(&meta.fingerprint)?;
        let mut records = Vec::new();
        let mut missing = Vec::new();
        for id in &meta.bridges {
            for &v in &meta.speeds_kmh {
                let key = case_key(id, v);
                match stored.remove(&key) {
                    Some(r) => records.push(r),
                    None => missing.push(key),
                }
            }
        }
        Ok(StudyResults {
            meta,
            records,
            missing,
        })
    }

    /// Whether every case of the campaign has a record.
    pub fn is_complete(&self) -> bool {
        self.missing.is_empty()
    }

    /// `dataset.csv` text.
    pub fn dataset_csv(&self) -> String {
        let refs: Vec<&CaseRecord> = self.records.iter().collect();
        dataset_csv(&refs)
    }

    /// Write `dataset.csv`, the figures and `report.md` into `root`. `extra` is appended to
    /// the report (timing of the run, the learning stage's task table).
    pub fn write_outputs(&self, root: &Path, extra: &str) -> Result<Outputs> {
        let dataset = root.join("dataset.csv");
        write_atomic(&dataset, self.dataset_csv().as_bytes())?;
        let figures = if self.records.is_empty() {
            Vec::new()
        } else {
            crate::figures::study_figures(self, &root.join("figures"))?
        };
        let report = root.join("report.md");
        let text = crate::report::render(self, &figures, root, extra);
        write_atomic(&report, text.as_bytes())?;
        Ok(Outputs {
            dataset,
            report,
            figures,
        })
    }
}
