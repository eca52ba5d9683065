//! The study configuration (`study.toml`): what the campaign runs. The defaults are the
//! seed's campaign (§4): every bridge of the embedded inventory × 40, 50, 60, 70, 80 km/h,
//! the default train (DF4 + 10 loaded + 10 empty C62), FRA class 5 irregularity.
//!
//! ```toml
//! speeds_kmh = [40, 50, 60, 70, 80]
//! irregularity_class = 5        # FRA class 1–6; 0 = no irregularity
//! seed = 1                      # study seed; the campaign's realisation derives from it
//! irregularity_layout = "abutment"  # one realisation laid from each bridge's first abutment; or "route"
//! irregularity_samples = 1      # realisations per case (the seed: one)
//! label = "mean"                # label statistic over the realisations, or a quantile, e.g. 0.9
//! dt_s = 0.001                  # time step (s)
//! jobs = 0                      # worker threads; 0 = all cores
//! amplitude = "max_abs"         # the seed's A_max; or "half_peak_to_peak" (see assess)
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

/// Where the irregularity realisation lies under each bridge.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IrregularityLayout {
    /// The seed's set-up (§2.2.2, §4: "the track irregularity", one FRA class-5 input for
    /// the campaign): one realisation from the study seed, laid so that every bridge sees
    /// the same sequence relative to its first abutment, at every speed. Default.
    #[default]
    Abutment,
    /// The former set-up: a draw per bridge (seed from the study seed and the bridge id),
    /// read at route chainage. Kept to show what per-bridge draws do to the labels.
    Route,
}

/// How a case's label is taken from its realisations' evaluation values: `"mean"` or a
/// quantile (a number in (0, 1)) in the config.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum LabelStatistic {
    /// The mean evaluation value. Default.
    #[default]
    Mean,
    /// A characteristic value: this quantile (0–1) of the evaluation values.
    Quantile(f64),
}

/// The config's spelling of a [`LabelStatistic`].
#[derive(Serialize, Deserialize)]
#[serde(untagged)]
enum LabelText {
    Quantile(f64),
    Name(String),
}

impl Serialize for LabelStatistic {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        match self {
            LabelStatistic::Mean => LabelText::Name("mean".into()),
            LabelStatistic::Quantile(q) => LabelText::Quantile(*q),
        }
        .serialize(s)
    }
}

impl<'de> Deserialize<'de> for LabelStatistic {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        match LabelText::deserialize(d)? {
            LabelText::Quantile(q) => Ok(LabelStatistic::Quantile(q)),
            LabelText::Name(n) if n == "mean" => Ok(LabelStatistic::Mean),
            LabelText::Name(n) => Err(serde::de::Error::custom(format!(
                "{n:?}: expected \"mean\" or a quantile in (0, 1), e.g. 0.9"
            ))),
        }
    }
}

impl LabelStatistic {
    /// The statistic of `values` (non-empty): the mean, or the quantile by linear
    /// interpolation between order statistics (Hyndman & Fan 1996, type 7).
    pub fn of(self, values: &[f64]) -> f64 {
        match self {
            LabelStatistic::Mean => values.iter().sum::<f64>() / values.len() as f64,
            LabelStatistic::Quantile(q) => {
                let mut v = values.to_vec();
                v.sort_by(f64::total_cmp);
                let h = q * (v.len() - 1) as f64;
                let (lo, frac) = (h.floor() as usize, h - h.floor());
                let hi = (lo + 1).min(v.len() - 1);
                v[lo] + frac * (v[hi] - v[lo])
            }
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
    /// Where the irregularity realisation lies under each bridge.
    #[serde(default)]
    pub irregularity_layout: IrregularityLayout,
    /// Independent irregularity realisations per case (1: the seed's single input).
    #[serde(default = "default_samples")]
    pub irregularity_samples: usize,
    /// The label statistic over the realisations (with `irregularity_samples` > 1).
    #[serde(default)]
    pub label: LabelStatistic,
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
fn default_samples() -> usize {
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
        if !(1..=1000).contains(&self.irregularity_samples) {
            return bad(
                "irregularity_samples",
                format!("{}: must be 1–1000", self.irregularity_samples),
            );
        }
        if let LabelStatistic::Quantile(q) = self.label
            && !(q.is_finite() && q > 0.0 && q < 1.0)
        {
            return bad(
                "label",
                format!("{q}: a quantile must lie in (0, 1), or write \"mean\""),
            );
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
        // Seed eqs. (11)-(12) bound A_max, "the maximum lateral displacement"; one
        // irregularity input (§2.2.2) laid alike under every bridge.
        assert_eq!(c.amplitude, AmplitudeRule::MaxAbs);
        assert_eq!(c.irregularity_layout, IrregularityLayout::Abutment);
        assert_eq!(c.irregularity_samples, 1);
        assert_eq!(c.label, LabelStatistic::Mean);
        assert_eq!(c.dt_s, 1e-3);
        assert!(c.inventory.is_none() && c.route.is_none() && c.train.is_none());
    }

    #[test]
    fn label_statistics() {
        // Reference: type-7 quantile of 1, 2, 3, 4 at 0.5 is 2.5, at 0.9 is 3.7 (R's default).
        let v = [4.0, 1.0, 3.0, 2.0];
        assert_eq!(LabelStatistic::Mean.of(&v), 2.5);
        assert!((LabelStatistic::Quantile(0.5).of(&v) - 2.5).abs() < 1e-12);
        assert!((LabelStatistic::Quantile(0.9).of(&v) - 3.7).abs() < 1e-12);
        let c = StudyConfig::from_toml_str("label = 0.9\nirregularity_samples = 8", "s.toml", None)
            .unwrap();
        assert_eq!(c.label, LabelStatistic::Quantile(0.9));
        let m = StudyConfig::from_toml_str("label = \"mean\"", "s.toml", None).unwrap();
        assert_eq!(m.label, LabelStatistic::Mean);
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
            ("irregularity_samples = 0", "irregularity_samples"),
            ("label = 1.5", "label"),
            ("label = \"median\"", "label"),
            ("irregularity_layout = \"bridge\"", "irregularity_layout"),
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
