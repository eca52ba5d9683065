//! The study's output folder and its files:
//!
//! ```text
//! OUT/study.json          the set-up: config, fingerprint, bridges, speeds, case count
//! OUT/inventory.csv       the inventory the study ran on (a copy, for merge and provenance)
//! OUT/cases/<key>.json    one record per finished case (written atomically)
//! OUT/dataset.csv         one row per case, sorted by bridge (inventory order) then speed
//! OUT/report.md           headline figures beside the seed's
//! OUT/figures/            Fig. 13 and Fig. 14 (SVG and PNG)
//! ```
//!
//! Atomicity: every file is written to a temporary name in the same folder and renamed,
//! so an interrupted run leaves either a whole record or none, and shards of a job array
//! may share one folder.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use curvebridge_bridge::FEATURE_NAMES;
use serde::{Deserialize, Serialize};

use crate::case::{CASE_SCHEMA, CaseRecord, fnv1a};
use crate::config::StudyConfig;
use crate::{Result, StudyError};

/// Version of `study.json`.
pub const META_SCHEMA: u32 = 1;

/// The response and assessment columns of `dataset.csv`, after `bridge_id` and the features:
/// the checked responses and ratios (under the study's amplitude reading, realisation 0),
/// the raw extremes of the governing span and pier, both readings' displacement ratios and
/// evaluation values (so a dataset can be relabelled under the other reading without a
/// re-run, [`crate::relabel`]), the realisations' spread, and the label.
pub const RESPONSE_COLUMNS: [&str; 23] = [
    "midspan_lateral_disp_mm",
    "pier_top_lateral_disp_mm",
    "midspan_lateral_acc_m_s2",
    "midspan_vertical_acc_m_s2",
    "ratio_midspan_lateral_disp",
    "ratio_pier_top_lateral_disp",
    "ratio_lateral_acc",
    "ratio_vertical_acc",
    "midspan_lateral_disp_max_mm",
    "midspan_lateral_disp_min_mm",
    "pier_top_lateral_disp_max_mm",
    "pier_top_lateral_disp_min_mm",
    "ratio_midspan_lateral_disp_max_abs",
    "ratio_midspan_lateral_disp_half_peak_to_peak",
    "ratio_pier_top_lateral_disp_max_abs",
    "ratio_pier_top_lateral_disp_half_peak_to_peak",
    "max_ratio_max_abs",
    "max_ratio_half_peak_to_peak",
    "realisations",
    "exceedance_share",
    "ln_spread",
    "max_ratio",
    "level",
];

/// The full `dataset.csv` header: `bridge_id`, the 22 features, the response columns.
pub fn dataset_header() -> Vec<&'static str> {
    let mut h = vec!["bridge_id"];
    h.extend(FEATURE_NAMES);
    h.extend(RESPONSE_COLUMNS);
    h
}

/// `OUT/study.json`: what the folder's cases were computed with.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyMeta {
    pub schema: u32,
    /// Hash of everything that shapes a case result (see [`fingerprint`]).
    pub fingerprint: String,
    pub config: StudyConfig,
    /// Bridge ids in inventory order.
    pub bridges: Vec<String>,
    pub speeds_kmh: Vec<f64>,
    /// Cases of the full campaign (bridges × speeds).
    pub total_cases: usize,
}

/// Fingerprint of a study set-up: FNV-1a over the program version, the result-shaping
/// config fields and the full text of the inventory, route and train inputs. Cases of
/// different fingerprints are never mixed (resume, merge).
pub fn fingerprint(config: &StudyConfig, inputs: &[&str]) -> String {
    let mut text = format!(
        "curvebridge-study {} schema {CASE_SCHEMA}\nclass {}\nseed {}\ndt {}\namplitude {:?}\nlayout {:?}\nsamples {}\nlabel {:?}\nsetup {}\n",
        env!("CARGO_PKG_VERSION"),
        config.irregularity_class,
        config.seed,
        config.dt_s,
        config.amplitude,
        config.irregularity_layout,
        config.irregularity_samples,
        config.label,
        crate::setup::SETUP_VERSION
    );
    for input in inputs {
        text.push_str(&format!("{:016x}\n", fnv1a(input)));
    }
    format!("{:016x}", fnv1a(&text))
}

/// Write `bytes` to `path` atomically (temporary file in the same folder, then rename).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let dir = path.parent().unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = dir.join(format!(
        ".{name}.tmp-{}-{}",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    let result = (|| {
        use std::io::Write;
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    result.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        StudyError::io(path, e)
    })
}

/// The output folder of a study.
#[derive(Debug, Clone)]
pub struct OutDir {
    pub root: PathBuf,
}

impl OutDir {
    /// Open (and create) the folder and its `cases/` subfolder.
    pub fn create(root: &Path) -> Result<OutDir> {
        let cases = root.join("cases");
        std::fs::create_dir_all(&cases).map_err(|e| StudyError::io(&cases, e))?;
        Ok(OutDir {
            root: root.to_path_buf(),
        })
    }
    /// Open an existing folder (for merge), without creating anything.
    pub fn open(root: &Path) -> Result<OutDir> {
        if !root.join("study.json").is_file() {
            return Err(StudyError::Input(format!(
                "{}: not a study output folder (no study.json)",
                root.display()
            )));
        }
        Ok(OutDir {
            root: root.to_path_buf(),
        })
    }
    pub fn cases_dir(&self) -> PathBuf {
        self.root.join("cases")
    }
    pub fn case_path(&self, key: &str) -> PathBuf {
        self.cases_dir().join(format!("{key}.json"))
    }
    pub fn meta_path(&self) -> PathBuf {
        self.root.join("study.json")
    }

    /// Read `study.json` if present.
    pub fn read_meta(&self) -> Result<Option<StudyMeta>> {
        let path = self.meta_path();
        if !path.exists() {
            return Ok(None);
        }
        let text = std::fs::read_to_string(&path).map_err(|e| StudyError::io(&path, e))?;
        let meta: StudyMeta = serde_json::from_str(&text)
            .map_err(|e| StudyError::Input(format!("{}: {e}", path.display())))?;
        if meta.schema != META_SCHEMA {
            return Err(StudyError::Input(format!(
                "{}: schema {} (this program reads {META_SCHEMA})",
                path.display(),
                meta.schema
            )));
        }
        Ok(Some(meta))
    }

    /// Write `study.json`.
    pub fn write_meta(&self, meta: &StudyMeta) -> Result<()> {
        let text = serde_json::to_string_pretty(meta).expect("plain data serialises");
        write_atomic(&self.meta_path(), text.as_bytes())
    }

    /// Store one case record.
    pub fn write_case(&self, record: &CaseRecord) -> Result<()> {
        let text = serde_json::to_string_pretty(record).expect("plain data serialises");
        write_atomic(&self.case_path(&record.key()), text.as_bytes())
    }

    /// Read one case record; `None` if it is absent, unreadable, of another schema or of
    /// another fingerprint (such a case counts as not done).
    pub fn read_case(&self, key: &str, fingerprint: &str) -> Option<CaseRecord> {
        let text = std::fs::read_to_string(self.case_path(key)).ok()?;
        let record: CaseRecord = serde_json::from_str(&text).ok()?;
        (record.schema == CASE_SCHEMA && record.fingerprint == fingerprint && record.key() == key)
            .then_some(record)
    }

    /// Every valid record of this fingerprint in `cases/`, by key.
    pub fn read_all_cases(&self, fingerprint: &str) -> Result<BTreeMap<String, CaseRecord>> {
        let dir = self.cases_dir();
        let mut out = BTreeMap::new();
        let entries = std::fs::read_dir(&dir).map_err(|e| StudyError::io(&dir, e))?;
        for entry in entries {
            let entry = entry.map_err(|e| StudyError::io(&dir, e))?;
            let name = entry.file_name().to_string_lossy().into_owned();
            if let Some(key) = name.strip_suffix(".json")
                && !name.starts_with('.')
                && let Some(r) = self.read_case(key, fingerprint)
            {
                out.insert(key.to_string(), r);
            }
        }
        Ok(out)
    }
}

/// `dataset.csv` text of `records` (already in dataset order).
pub fn dataset_csv(records: &[&CaseRecord]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(dataset_header()).expect("in-memory write");
    use crate::assess::AmplitudeRule::{HalfPeakToPeak, MaxAbs};
    for r in records {
        let a = &r.assessment;
        let pier = a.pier_top_lateral_disp;
        let (mx, hp) = (r.reading(MaxAbs), r.reading(HalfPeakToPeak));
        let label = r.label();
        let mut row: Vec<String> = vec![r.bridge_id.clone()];
        row.extend(r.features.iter().map(|v| v.to_string()));
        for v in [
            a.midspan_lateral_disp.checked_mm,
            pier.map_or(0.0, |p| p.checked_mm),
            a.midspan_lateral_acc_m_s2,
            a.midspan_vertical_acc_m_s2,
            a.ratios[0],
            a.ratios[1],
            a.ratios[2],
            a.ratios[3],
            a.midspan_lateral_disp.max_mm,
            a.midspan_lateral_disp.min_mm,
            pier.map_or(0.0, |p| p.max_mm),
            pier.map_or(0.0, |p| p.min_mm),
            mx.ratios[0],
            hp.ratios[0],
            mx.ratios[1],
            hp.ratios[1],
            r.label_under(MaxAbs).max_ratio,
            r.label_under(HalfPeakToPeak).max_ratio,
            label.realisations as f64,
            label.exceedance_share,
            label.ln_spread,
            label.max_ratio,
        ] {
            row.push(v.to_string());
        }
        row.push(label.level.to_string());
        w.write_record(&row).expect("in-memory write");
    }
    String::from_utf8(w.into_inner().expect("in-memory writer")).expect("UTF-8")
}
