//! Joining the output folders of sharded runs (`curvebridge merge DIR... --out DIR`): the
//! folders must come from the same study set-up (same fingerprint); their case records are
//! copied into the target (a case present in two folders must agree), then the dataset,
//! figures and report are made over the union.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::case::CaseRecord;
use crate::results::{Outputs, StudyResults};
use crate::store::{OutDir, write_atomic};
use crate::{Result, StudyError};

/// Merge `sources` into `target`; returns the merged results and the files written.
pub fn merge(
    sources: &[PathBuf],
    target: &Path,
    report_extra: &str,
) -> Result<(StudyResults, Outputs)> {
    let first = sources
        .first()
        .ok_or_else(|| StudyError::Input("merge: name at least one study folder".into()))?;
    let first_dir = OutDir::open(first)?;
    let meta = first_dir.read_meta()?.expect("open() checked study.json");
    let mut taken: BTreeMap<String, (CaseRecord, &Path)> = BTreeMap::new();
    for src in sources {
        let dir = OutDir::open(src)?;
        let m = dir.read_meta()?.expect("open() checked study.json");
        if m.fingerprint != meta.fingerprint {
            return Err(StudyError::Input(format!(
                "{}: from another study set-up than {} (fingerprint {} ≠ {})",
                src.display(),
                first.display(),
                m.fingerprint,
                meta.fingerprint
            )));
        }
        for (key, record) in dir.read_all_cases(&meta.fingerprint)? {
            match taken.get(&key) {
                Some((earlier, from)) if !earlier.same_result(&record) => {
                    return Err(StudyError::Input(format!(
                        "case {key} differs between {} and {}",
                        from.display(),
                        src.display()
                    )));
                }
                Some(_) => {}
                None => {
                    taken.insert(key, (record, src.as_path()));
                }
            }
        }
    }
    let out = OutDir::create(target)?;
    if let Some(existing) = out.read_meta()?
        && existing.fingerprint != meta.fingerprint
    {
        return Err(StudyError::Input(format!(
            "{}: holds results of another study set-up (fingerprint {} ≠ {})",
            target.display(),
            existing.fingerprint,
            meta.fingerprint
        )));
    }
    out.write_meta(&meta)?;
    let inventory = first.join("inventory.csv");
    let text = std::fs::read(&inventory).map_err(|e| StudyError::io(&inventory, e))?;
    write_atomic(&target.join("inventory.csv"), &text)?;
    for (record, _) in taken.values() {
        out.write_case(record)?;
    }
    let results = StudyResults::load(&out)?;
    let outputs = results.write_outputs(target, report_extra)?;
    Ok((results, outputs))
}
