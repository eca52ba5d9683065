//! Figures of the study (seed Fig. 13 and 14) — drawn with `curvebridge-plot` once it lands.

use std::path::{Path, PathBuf};

use crate::Result;
use crate::results::StudyResults;

/// Draw the study figures into `dir`; returns the files written.
pub fn study_figures(_res: &StudyResults, _dir: &Path) -> Result<Vec<PathBuf>> {
    Ok(Vec::new())
}
