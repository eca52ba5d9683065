//! One case of the study (a bridge at a speed), its deterministic seed, what a runner
//! returns for it, and the record stored per case (`OUT/cases/<bridge>@<speed>kmh.json`).

use curvebridge_bridge::{DesignFeatures, FEATURE_NAMES};
use serde::{Deserialize, Serialize};

use crate::Result;
use crate::assess::{AmplitudeRule, Assessment, assess, level_of};
use crate::config::LabelStatistic;
use crate::inventory::InventoryRow;

/// Version of the per-case JSON schema.
pub const CASE_SCHEMA: u32 = 2;

/// One case: bridge `row` at `speed_kmh`.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// Position in the full campaign (bridge-major, then speed), from 0.
    pub index: usize,
    pub row: InventoryRow,
    pub speed_kmh: f64,
    /// FRA class 1–6, or 0 for no irregularity.
    pub irregularity_class: u8,
    /// Irregularity seed of realisation 0: the same for every speed over one bridge (one
    /// track, many trains) and, in the default layout, for every bridge (`setup`).
    pub irregularity_seed: u64,
    /// Seeds of realisations 1.. (`irregularity_samples` − 1 of them).
    pub more_irregularity_seeds: Vec<u64>,
    /// Route chainage of the irregularity sample's x = 0 (m), see `setup`.
    pub irregularity_origin_m: f64,
    /// Time step (s).
    pub dt_s: f64,
}

impl Case {
    /// The case's file stem, e.g. `B07@60kmh`.
    pub fn key(&self) -> String {
        case_key(&self.row.id, self.speed_kmh)
    }

    /// The seeds of every realisation, realisation 0 first.
    pub fn irregularity_seeds(&self) -> impl Iterator<Item = u64> + '_ {
        std::iter::once(self.irregularity_seed).chain(self.more_irregularity_seeds.iter().copied())
    }
}

/// The file stem of a case.
pub fn case_key(bridge_id: &str, speed_kmh: f64) -> String {
    format!("{bridge_id}@{speed_kmh}kmh")
}

/// SplitMix64 finaliser (Steele et al. 2014): a well-mixed 64-bit hash step.
fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// FNV-1a 64-bit hash of a string (stable across platforms and Rust versions).
pub fn fnv1a(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The irregularity seed of a bridge: derived from the study seed and the bridge id only,
/// so it does not depend on thread count, case order, sharding or the speed.
pub fn bridge_seed(study_seed: u64, bridge_id: &str) -> u64 {
    splitmix64(study_seed ^ splitmix64(fnv1a(bridge_id)))
}

/// Extremes of one monitored response over a run (SI: m, or m/s² after the solver's 20 Hz
/// low-pass).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Peak {
    /// e.g. `span[0].midspan_lateral_disp`, `pier[1].top_lateral_disp`.
    pub name: String,
    /// Span index (midspan responses) or pier index (pier-top responses), from 0.
    pub index: usize,
    pub max: f64,
    pub min: f64,
}

/// The peak responses of a case that the code limits check.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Responses {
    /// Per span: midspan lateral displacement (m).
    pub midspan_lateral_disp: Vec<Peak>,
    /// Per span: midspan lateral acceleration (m/s²).
    pub midspan_lateral_acc: Vec<Peak>,
    /// Per span: midspan vertical acceleration (m/s²).
    pub midspan_vertical_acc: Vec<Peak>,
    /// Per pier: pier-top lateral displacement (m).
    pub pier_top_lateral_disp: Vec<Peak>,
    /// Solver time steps.
    pub steps: usize,
    /// Solver wall time (s).
    pub wall_time_s: f64,
}

/// What a case runner returns.
#[derive(Debug, Clone)]
pub struct CaseOutput {
    /// The 22 design features.
    pub features: DesignFeatures,
    /// Responses on realisation 0.
    pub responses: Responses,
    /// Responses on realisations 1.. (empty with one realisation).
    pub more_responses: Vec<Responses>,
}

/// Evaluation value (max ratio) of one realisation under both amplitude readings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RealisationValue {
    pub max_abs: f64,
    pub half_peak_to_peak: f64,
}

impl RealisationValue {
    /// The value under `rule`.
    pub fn under(&self, rule: AmplitudeRule) -> f64 {
        match rule {
            AmplitudeRule::MaxAbs => self.max_abs,
            AmplitudeRule::HalfPeakToPeak => self.half_peak_to_peak,
        }
    }
}

/// A case run on several irregularity realisations: its label is a statistic of their
/// evaluation values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Realisations {
    /// Seeds of realisations 1.. (realisation 0's is the record's `irregularity_seed`).
    pub more_seeds: Vec<u64>,
    /// Responses of realisations 1.. (realisation 0's are the record's `responses`).
    pub more_responses: Vec<Responses>,
    /// Evaluation value of every realisation, 0 first.
    pub values: Vec<RealisationValue>,
    /// The label statistic.
    pub statistic: LabelStatistic,
}

/// The label of a case under one amplitude reading, with its spread over realisations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Label {
    /// The evaluation value labelled (the statistic over the realisations).
    pub max_ratio: f64,
    pub level: u8,
    /// Realisations run.
    pub realisations: usize,
    /// Share of realisations whose evaluation value is ≥ 1 (a limit reached).
    pub exceedance_share: f64,
    /// Sample standard deviation of ln(evaluation value) over the realisations (0 for one).
    pub ln_spread: f64,
    /// Smallest and largest level of a single realisation.
    pub level_range: (u8, u8),
}

impl Label {
    /// The label of evaluation values `values` (non-empty) under `statistic`.
    pub fn of(values: &[f64], statistic: LabelStatistic) -> Label {
        let n = values.len();
        let max_ratio = if n == 1 {
            values[0]
        } else {
            statistic.of(values)
        };
        let logs: Vec<f64> = values.iter().map(|v| v.max(1e-12).ln()).collect();
        let mean = logs.iter().sum::<f64>() / n as f64;
        let ln_spread = if n > 1 {
            (logs.iter().map(|l| (l - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        let levels = values.iter().map(|&v| level_of(v));
        Label {
            max_ratio,
            level: level_of(max_ratio),
            realisations: n,
            exceedance_share: values.iter().filter(|&&v| v >= 1.0).count() as f64 / n as f64,
            ln_spread,
            level_range: (levels.clone().min().unwrap_or(0), levels.max().unwrap_or(0)),
        }
    }
}

/// The stored result of one case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseRecord {
    pub schema: u32,
    /// Fingerprint of the study set-up that produced it (see `store`).
    pub fingerprint: String,
    pub bridge_id: String,
    pub speed_kmh: f64,
    pub irregularity_class: u8,
    pub irregularity_seed: u64,
    pub dt_s: f64,
    /// Feature values in [`FEATURE_NAMES`] order (names in `feature_names`).
    pub feature_names: Vec<String>,
    pub features: Vec<f64>,
    /// Every monitored peak of realisation 0, SI units (m, m/s²), solver steps and wall
    /// time.
    pub responses: Responses,
    /// Realisation 0 under the study's amplitude reading.
    pub assessment: Assessment,
    /// Realisation 0 under the other amplitude reading (for relabelling without a re-run).
    pub other_reading: Assessment,
    /// The further realisations, when the case ran on more than one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub realisations: Option<Realisations>,
}

impl CaseRecord {
    /// Assess a runner's output and build the record: the label over the realisations is
    /// `statistic` of their evaluation values.
    pub fn new(
        case: &Case,
        output: CaseOutput,
        rule: AmplitudeRule,
        statistic: LabelStatistic,
        fingerprint: &str,
    ) -> Result<CaseRecord> {
        let other = match rule {
            AmplitudeRule::MaxAbs => AmplitudeRule::HalfPeakToPeak,
            AmplitudeRule::HalfPeakToPeak => AmplitudeRule::MaxAbs,
        };
        let assessment = assess(&case.row, &output.responses, rule)?;
        let other_reading = assess(&case.row, &output.responses, other)?;
        let realisations = if output.more_responses.is_empty() {
            None
        } else {
            let mut values = Vec::with_capacity(1 + output.more_responses.len());
            for r in std::iter::once(&output.responses).chain(&output.more_responses) {
                values.push(RealisationValue {
                    max_abs: assess(&case.row, r, AmplitudeRule::MaxAbs)?.max_ratio,
                    half_peak_to_peak: assess(&case.row, r, AmplitudeRule::HalfPeakToPeak)?
                        .max_ratio,
                });
            }
            Some(Realisations {
                more_seeds: case.more_irregularity_seeds.clone(),
                more_responses: output.more_responses.clone(),
                values,
                statistic,
            })
        };
        if let Some((i, v)) = output
            .features
            .0
            .iter()
            .enumerate()
            .find(|(_, v)| !v.is_finite())
        {
            return Err(crate::StudyError::Run(format!(
                "case {}: feature {} is not finite ({v})",
                case.key(),
                FEATURE_NAMES[i]
            )));
        }
        Ok(CaseRecord {
            schema: CASE_SCHEMA,
            fingerprint: fingerprint.to_string(),
            bridge_id: case.row.id.clone(),
            speed_kmh: case.speed_kmh,
            irregularity_class: case.irregularity_class,
            irregularity_seed: case.irregularity_seed,
            dt_s: case.dt_s,
            feature_names: FEATURE_NAMES.iter().map(|s| s.to_string()).collect(),
            features: output.features.0.to_vec(),
            responses: output.responses,
            assessment,
            other_reading,
            realisations,
        })
    }

    /// The assessment of realisation 0 under `rule`.
    pub fn reading(&self, rule: AmplitudeRule) -> &Assessment {
        if self.assessment.amplitude_rule == rule {
            &self.assessment
        } else {
            &self.other_reading
        }
    }

    /// The case's label under `rule`: the statistic over its realisations (realisation
    /// 0's evaluation value with one).
    pub fn label_under(&self, rule: AmplitudeRule) -> Label {
        match &self.realisations {
            Some(r) => {
                let v: Vec<f64> = r.values.iter().map(|x| x.under(rule)).collect();
                Label::of(&v, r.statistic)
            }
            None => Label::of(&[self.reading(rule).max_ratio], LabelStatistic::Mean),
        }
    }

    /// The case's label under the study's amplitude reading.
    pub fn label(&self) -> Label {
        self.label_under(self.assessment.amplitude_rule)
    }

    /// The file stem of this record.
    pub fn key(&self) -> String {
        case_key(&self.bridge_id, self.speed_kmh)
    }

    /// Equal in every simulated value (ignores wall time, which varies run to run).
    pub fn same_result(&self, other: &CaseRecord) -> bool {
        let mut a = self.clone();
        a.responses.wall_time_s = other.responses.wall_time_s;
        &a == other
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_are_stable_and_distinct() {
        // Reference: FNV-1a test vector fnv1a("a") = 0xaf63dc4c8601ec8c (Fowler–Noll–Vo).
        assert_eq!(fnv1a("a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(bridge_seed(1, "B01"), bridge_seed(1, "B01"));
        assert_ne!(bridge_seed(1, "B01"), bridge_seed(1, "B02"));
        assert_ne!(bridge_seed(1, "B01"), bridge_seed(2, "B01"));
    }

    #[test]
    fn case_keys() {
        assert_eq!(case_key("B07", 60.0), "B07@60kmh");
        assert_eq!(case_key("B07", 62.5), "B07@62.5kmh");
    }
}
