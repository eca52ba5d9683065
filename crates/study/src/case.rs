//! One case of the study (a bridge at a speed), its deterministic seed, what a runner
//! returns for it, and the record stored per case (`OUT/cases/<bridge>@<speed>kmh.json`).

use curvebridge_bridge::FEATURE_NAMES;
use serde::{Deserialize, Serialize};

use crate::Result;
use crate::assess::{AmplitudeRule, Assessment, assess};
use crate::inventory::InventoryRow;

/// Version of the per-case JSON schema.
pub const CASE_SCHEMA: u32 = 1;

/// One case: bridge `row` at `speed_kmh`.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// Position in the full campaign (bridge-major, then speed), from 0.
    pub index: usize,
    pub row: InventoryRow,
    pub speed_kmh: f64,
    /// FRA class 1–6, or 0 for no irregularity.
    pub irregularity_class: u8,
    /// Irregularity seed: the same for every speed over one bridge (one track, many trains).
    pub irregularity_seed: u64,
    /// Time step (s).
    pub dt_s: f64,
}

impl Case {
    /// The case's file stem, e.g. `B07@60kmh`.
    pub fn key(&self) -> String {
        case_key(&self.row.id, self.speed_kmh)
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
    /// The 22 design features in [`FEATURE_NAMES`] order.
    pub features: [f64; 22],
    pub responses: Responses,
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
    /// Every monitored peak, SI units (m, m/s²), solver steps and wall time.
    pub responses: Responses,
    pub assessment: Assessment,
}

impl CaseRecord {
    /// Assess a runner's output and build the record.
    pub fn new(
        case: &Case,
        output: CaseOutput,
        rule: AmplitudeRule,
        fingerprint: &str,
    ) -> Result<CaseRecord> {
        let assessment = assess(&case.row, &output.responses, rule)?;
        if let Some((i, v)) = output
            .features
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
            features: output.features.to_vec(),
            responses: output.responses,
            assessment,
        })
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
