//! The study configuration (`study.toml`): what the campaign runs. The defaults are the
//! seed's campaign (§4): every bridge of the embedded inventory × 40, 50, 60, 70, 80 km/h,
//! the default train (DF4 + 10 loaded + 10 empty C62), FRA class 5 irregularity.
//!
//! ```toml
//! speeds_kmh = [40, 50, 60, 70, 80]
//! irregularity_class = 5        # FRA class 1–6; 0 = no irregularity
//! seed = 1                      # study seed; each bridge's irregularity seed derives from it
//! dt_s = 0.001                  # time step (s)
//! jobs = 0                      # worker threads; 0 = all cores
//! amplitude = "half_peak_to_peak"   # or "max_abs" (see assess)
//! # inventory = "my-inventory.csv"  # default: the embedded 80 bridges
//! # route = "my-route.toml"         # default: the embedded S-curve
//! # train = "my-train.toml"         # default: the seed's 21-vehicle freight train
//! [quick]                       # the --quick subset
//! bridges = 4                   # the first N bridges... or a list of ids: ["B01", "B40"]
//! speeds_kmh = [40, 80]
//! ```
//!
//! Relative paths are taken relative to the config file's folder. Unknown keys are errors.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::assess::AmplitudeRule;
use crate::{Result, StudyError};

/// The embedded default config (`examples/s-curve/study.toml`).
pub const EMBEDDED_STUDY_TOML: &str = include_str!("../../../examples/s-curve/study.toml");

/// Which bridges the quick subset takes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum QuickBridges {
    /// The first N bridges of the inventory.
    First(usize),
    /// These bridge ids.
    Ids(Vec<String>),
}

/// The `--quick` subset: a few bridges × a few speeds, to check a set-up in seconds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuickSubset {
    pub bridges: QuickBridges,
    pub speeds_kmh: Vec<f64>,
}

impl Default for QuickSubset {
    fn default() -> Self {
        QuickSubset {
            bridges: QuickBridges::First(4),
            speeds_kmh: vec![40.0, 80.0],
        }
    }
}

/// A study campaign.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyConfig {
    /// Train speeds (km/h).
    #[serde(default = "default_speeds")]
    pub speeds_kmh: Vec<f64>,
    /// FRA irregularity class 1–6; 0 runs without irregularity.
    #[serde(default = "default_class")]
    pub irregularity_class: u8,
    /// Study seed.
    #[serde(default = "default_seed")]
    pub seed: u64,
    /// Time step (s).
    #[serde(default = "default_dt")]
    pub dt_s: f64,
    /// Worker threads; 0 = all cores.
    #[serde(default)]
    pub jobs: usize,
    /// How displacement amplitudes are read for the limits.
    #[serde(default)]
    pub amplitude: AmplitudeRule,
    /// Inventory CSV (default: embedded).
    #[serde(default)]
    pub inventory: Option<PathBuf>,
    /// Route TOML (default: embedded).
    #[serde(default)]
    pub route: Option<PathBuf>,
    /// Train consist file (default: the seed's train).
    #[serde(default)]
    pub train: Option<PathBuf>,
    /// The `--quick` subset.
    #[serde(default)]
    pub quick: QuickSubset,
}

fn default_speeds() -> Vec<f64> {
    vec![40.0, 50.0, 60.0, 70.0, 80.0]
}
fn default_class() -> u8 {
    5
}
fn default_seed() -> u64 {
    1
}
fn default_dt() -> f64 {
    1e-3
}

impl Default for StudyConfig {
    fn default() -> Self {
        StudyConfig::from_toml_str(EMBEDDED_STUDY_TOML, "embedded study.toml", None)
            .expect("the embedded study.toml is valid (tested)")
    }
}

impl StudyConfig {
    /// Parse a config; relative paths are resolved against `base_dir` when given.
    pub fn from_toml_str(text: &str, origin: &str, base_dir: Option<&Path>) -> Result<StudyConfig> {
        let mut c: StudyConfig = toml::from_str(text)
            .map_err(|e| StudyError::Input(format!("{origin}: {}", e.to_string().trim_end())))?;
        c.validate(origin)?;
        if let Some(base) = base_dir {
            for p in [&mut c.inventory, &mut c.route, &mut c.train]
                .into_iter()
                .flatten()
            {
                if p.is_relative() {
                    *p = base.join(&*p);
                }
            }
        }
        Ok(c)
    }

    /// Read a config file.
    pub fn from_path(path: &Path) -> Result<StudyConfig> {
        let text = std::fs::read_to_string(path).map_err(|e| StudyError::io(path, e))?;
        StudyConfig::from_toml_str(&text, &path.display().to_string(), path.parent())
    }

    fn validate(&self, origin: &str) -> Result<()> {
        let bad =
            |field: &str, msg: String| Err(StudyError::Input(format!("{origin}: {field}: {msg}")));
        let check_speeds = |field: &str, speeds: &[f64]| -> Result<()> {
            if speeds.is_empty() {
                return bad(field, "needs at least one speed".into());
            }
            for (i, &v) in speeds.iter().enumerate() {
                if !(v.is_finite() && v > 0.0 && v <= 200.0) {
                    return bad(&format!("{field}[{i}]"), format!("{v}: must be 0–200 km/h"));
                }
                if speeds[..i].contains(&v) {
                    return bad(&format!("{field}[{i}]"), format!("{v} km/h appears twice"));
                }
            }
            Ok(())
        };
        check_speeds("speeds_kmh", &self.speeds_kmh)?;
        check_speeds("quick.speeds_kmh", &self.quick.speeds_kmh)?;
        if self.irregularity_class > 6 {
            return bad(
                "irregularity_class",
                format!(
                    "{}: must be an FRA class 1–6, or 0 for none",
                    self.irregularity_class
                ),
            );
        }
        if !(self.dt_s.is_finite() && self.dt_s > 0.0 && self.dt_s <= 0.01) {
            return bad("dt_s", format!("{}: must be in (0, 0.01] s", self.dt_s));
        }
        if self.jobs > 1024 {
            return bad("jobs", format!("{}: at most 1024", self.jobs));
        }
        match &self.quick.bridges {
            QuickBridges::First(0) => bad("quick.bridges", "0: take at least one bridge".into()),
            QuickBridges::Ids(ids) if ids.is_empty() => bad(
                "quick.bridges",
                "an empty list: name at least one bridge".into(),
            ),
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_default_is_the_seed_campaign() {
        // Reference: seed §4 — 40–80 km/h in 10 km/h steps, FRA class 5.
        let c = StudyConfig::default();
        assert_eq!(c.speeds_kmh, vec![40.0, 50.0, 60.0, 70.0, 80.0]);
        assert_eq!(c.irregularity_class, 5);
        assert_eq!(c.amplitude, AmplitudeRule::HalfPeakToPeak);
        assert_eq!(c.dt_s, 1e-3);
        assert!(c.inventory.is_none() && c.route.is_none() && c.train.is_none());
    }

    #[test]
    fn partial_config_takes_defaults_and_resolves_paths() {
        let c = StudyConfig::from_toml_str(
            "speeds_kmh = [60]\ninventory = \"inv.csv\"\n[quick]\nbridges = [\"B02\"]\nspeeds_kmh = [60]\n",
            "s.toml",
            Some(Path::new("/data/run")),
        )
        .unwrap();
        assert_eq!(c.speeds_kmh, vec![60.0]);
        assert_eq!(c.irregularity_class, 5);
        assert_eq!(c.inventory, Some(PathBuf::from("/data/run/inv.csv")));
        assert_eq!(c.quick.bridges, QuickBridges::Ids(vec!["B02".into()]));
    }

    #[test]
    fn bad_fields_are_named() {
        let cases = [
            ("speeds_kmh = [40, -5]", "speeds_kmh[1]"),
            ("speeds_kmh = [40, 40]", "appears twice"),
            ("irregularity_class = 9", "irregularity_class"),
            ("dt_s = 0.5", "dt_s"),
            ("spead_kmh = [40]", "spead_kmh"),
            ("seed = \"one\"", "seed"),
            ("[quick]\nbridges = 0\nspeeds_kmh = [40]", "quick.bridges"),
        ];
        for (text, needle) in cases {
            let e = StudyConfig::from_toml_str(text, "bad.toml", None)
                .unwrap_err()
                .to_string();
            assert!(
                e.starts_with("bad.toml: ") && e.contains(needle),
                "{text} → {e}"
            );
        }
    }
}
