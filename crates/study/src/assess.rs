//! Code limits, evaluation ratios and the performance level (seed §3.1 and Fig. 11;
//! docs/references.md §7, the Chinese Railway Bridge Inspection Specification as quoted by the seed).
//!
//! Limits (displacements in **mm** with L, H, Δh and B2 in **m**; the only reading that is
//! dimensionally sane, docs/references.md §7):
//! - midspan lateral amplitude, concrete girder, seed eq. (11): `A ≤ L / (7·B2)`, B2 the
//!   girder centre spacing;
//! - pier-top lateral amplitude, pile-founded pier, seed eq. (12):
//!   `A ≤ (H + Δh)² / (100·B2) + 0.2`, B2 the bearing spacing on the pier;
//! - deck lateral acceleration ≤ 1.4 m/s², deck vertical acceleration ≤ 3.5 m/s² (ballasted).
//!
//! **Amplitude.** Chinese bridge inspection reads "amplitude" (振幅) as the single amplitude,
//! half the peak-to-peak of the displacement record; the seed compares "maximum lateral
//! displacement". On a curve the record carries a quasi-static offset from the unbalanced
//! centrifugal force, so the two differ. The study checks the single amplitude
//! [`AmplitudeRule::HalfPeakToPeak`] by default — the limits are inspection limits, calibrated
//! on measured amplitudes, and the record starts and ends at rest so the offset enters
//! half-weighted — and reports both; [`AmplitudeRule::MaxAbs`] (the seed's reading, more
//! severe) is one config line away. Accelerations (already 20 Hz low-passed by the solver)
//! are checked by their peak absolute value.
//!
//! **Ratios and level.** Each ratio is simulated / limit for the governing span or pier of the
//! bridge (spans share one limit; each pier has its own, from its height). The evaluation
//! value is the largest of the four ratios. The performance level is
//! `min(10, ⌊10·max ratio⌋)`: level k means the bridge used 10k–10(k+1) % of its most
//! critical limit, and level 10 means at least one limit is reached or exceeded. This is the
//! banding of seed Fig. 11 read with 10 % steps; with it the seed's five observed labels
//! (6–10, label 8 most frequent) correspond to evaluation values of 60–100+ %. A tolerance of
//! 1e-9 absorbs floating-point noise at the band edges (0.7 → 7, not 6).

use serde::{Deserialize, Serialize};

use crate::case::{Peak, Responses};
use crate::inventory::InventoryRow;
use crate::{Result, StudyError};

/// Deck lateral acceleration limit (m/s²).
pub const LATERAL_ACC_LIMIT_M_S2: f64 = 1.4;
/// Deck vertical acceleration limit, ballasted deck (m/s²).
pub const VERTICAL_ACC_LIMIT_M_S2: f64 = 3.5;

/// Midspan lateral amplitude limit L/(7·B2), seed eq. (11) (mm; `span_m`, `girder_b2_m` in m).
pub fn midspan_lateral_limit_mm(span_m: f64, girder_b2_m: f64) -> f64 {
    span_m / (7.0 * girder_b2_m)
}

/// Pier-top lateral amplitude limit (H+Δh)²/(100·B2) + 0.2, seed eq. (12) (mm; inputs in m).
pub fn pier_top_lateral_limit_mm(height_m: f64, delta_h_m: f64, pier_b2_m: f64) -> f64 {
    (height_m + delta_h_m).powi(2) / (100.0 * pier_b2_m) + 0.2
}

/// The performance level 0–10 of an evaluation value (max ratio).
pub fn level_of(max_ratio: f64) -> u8 {
    ((10.0 * max_ratio + 1e-9).floor()).clamp(0.0, 10.0) as u8
}

/// How a displacement record's amplitude is read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AmplitudeRule {
    /// Single amplitude (max − min)/2, the inspection practice. Default.
    #[default]
    HalfPeakToPeak,
    /// max |u|, the seed's "maximum lateral displacement".
    MaxAbs,
}

impl AmplitudeRule {
    /// The amplitude of a record with extremes `max` and `min`.
    pub fn amplitude(self, max: f64, min: f64) -> f64 {
        match self {
            AmplitudeRule::HalfPeakToPeak => 0.5 * (max - min),
            AmplitudeRule::MaxAbs => max.abs().max(min.abs()),
        }
    }
}

/// Which of the four checks governs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Check {
    MidspanLateralDisp,
    PierTopLateralDisp,
    LateralAcc,
    VerticalAcc,
}

impl Check {
    /// All four, in dataset column order.
    pub const ALL: [Check; 4] = [
        Check::MidspanLateralDisp,
        Check::PierTopLateralDisp,
        Check::LateralAcc,
        Check::VerticalAcc,
    ];
    /// A short human name.
    pub fn label(self) -> &'static str {
        match self {
            Check::MidspanLateralDisp => "midspan lateral displacement",
            Check::PierTopLateralDisp => "pier-top lateral displacement",
            Check::LateralAcc => "deck lateral acceleration",
            Check::VerticalAcc => "deck vertical acceleration",
        }
    }
}

/// A displacement check's both readings at the governing span or pier.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DispReading {
    /// Index of the governing span or pier.
    pub index: usize,
    /// Largest and smallest displacement of its record (mm).
    pub max_mm: f64,
    pub min_mm: f64,
    /// Half peak-to-peak (mm).
    pub half_peak_to_peak_mm: f64,
    /// max |u| (mm).
    pub max_abs_mm: f64,
    /// The amplitude checked under the rule in force (mm).
    pub checked_mm: f64,
    /// Its limit (mm).
    pub limit_mm: f64,
    /// checked / limit.
    pub ratio: f64,
}

/// A case's assessment against the code limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Assessment {
    pub amplitude_rule: AmplitudeRule,
    pub midspan_lateral_disp: DispReading,
    /// `None` for a single-span bridge (no pier); its ratio counts as 0.
    pub pier_top_lateral_disp: Option<DispReading>,
    /// Peak |midspan lateral acceleration| over the spans (m/s²).
    pub midspan_lateral_acc_m_s2: f64,
    /// Peak |midspan vertical acceleration| over the spans (m/s²).
    pub midspan_vertical_acc_m_s2: f64,
    /// The four ratios in [`Check::ALL`] order.
    pub ratios: [f64; 4],
    pub max_ratio: f64,
    pub governing: Check,
    pub level: u8,
}

/// Largest of `f(peak)` with its position.
fn governing(peaks: &[Peak], f: impl Fn(&Peak) -> f64) -> Option<(usize, f64)> {
    peaks
        .iter()
        .map(|p| (p.index, f(p)))
        .fold(None, |best, (i, v)| match best {
            Some((_, b)) if b >= v => best,
            _ => Some((i, v)),
        })
}

fn check_finite(peaks: &[Peak], bridge: &str) -> Result<()> {
    match peaks
        .iter()
        .find(|p| !(p.max.is_finite() && p.min.is_finite()))
    {
        Some(p) => Err(StudyError::Run(format!(
            "bridge {bridge}: response {} is not finite (max {}, min {})",
            p.name, p.max, p.min
        ))),
        None => Ok(()),
    }
}

/// Assess one simulated case of bridge `row`.
pub fn assess(row: &InventoryRow, sim: &Responses, rule: AmplitudeRule) -> Result<Assessment> {
    let id = row.id.as_str();
    for peaks in [
        &sim.midspan_lateral_disp,
        &sim.midspan_lateral_acc,
        &sim.midspan_vertical_acc,
        &sim.pier_top_lateral_disp,
    ] {
        check_finite(peaks, id)?;
    }
    if sim.midspan_lateral_disp.is_empty() {
        return Err(StudyError::Run(format!(
            "bridge {id}: the simulation returned no midspan lateral displacement"
        )));
    }
    let reading = |p: &Peak, limit_mm: f64| {
        let (max_mm, min_mm) = (1e3 * p.max, 1e3 * p.min);
        let checked_mm = rule.amplitude(max_mm, min_mm);
        DispReading {
            index: p.index,
            max_mm,
            min_mm,
            half_peak_to_peak_mm: AmplitudeRule::HalfPeakToPeak.amplitude(max_mm, min_mm),
            max_abs_mm: AmplitudeRule::MaxAbs.amplitude(max_mm, min_mm),
            checked_mm,
            limit_mm,
            ratio: checked_mm / limit_mm,
        }
    };
    let span_limit = midspan_lateral_limit_mm(row.span_m, row.girder_b2_m);
    let (span_idx, _) =
        governing(&sim.midspan_lateral_disp, |p| rule.amplitude(p.max, p.min)).expect("non-empty");
    let span_peak = sim
        .midspan_lateral_disp
        .iter()
        .find(|p| p.index == span_idx)
        .expect("index from the list");
    let midspan = reading(span_peak, span_limit);

    let mut pier: Option<DispReading> = None;
    for p in &sim.pier_top_lateral_disp {
        let height = *row.pier_heights_m.get(p.index).ok_or_else(|| {
            StudyError::Run(format!(
                "bridge {id}: response {} names pier {} but the bridge has {} piers",
                p.name,
                p.index,
                row.pier_heights_m.len()
            ))
        })?;
        let r = reading(
            p,
            pier_top_lateral_limit_mm(height, row.delta_h_m, row.pier_b2_m),
        );
        if pier.is_none_or(|best| r.ratio > best.ratio) {
            pier = Some(r);
        }
    }
    let acc = |peaks: &[Peak]| {
        governing(peaks, |p| p.max.abs().max(p.min.abs()))
            .map(|(_, v)| v)
            .unwrap_or(0.0)
    };
    let lateral_acc = acc(&sim.midspan_lateral_acc);
    let vertical_acc = acc(&sim.midspan_vertical_acc);
    let ratios = [
        midspan.ratio,
        pier.map(|p| p.ratio).unwrap_or(0.0),
        lateral_acc / LATERAL_ACC_LIMIT_M_S2,
        vertical_acc / VERTICAL_ACC_LIMIT_M_S2,
    ];
    let (gov, max_ratio) =
        ratios
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |(bi, bv), (i, &v)| {
                if v > bv { (i, v) } else { (bi, bv) }
            });
    Ok(Assessment {
        amplitude_rule: rule,
        midspan_lateral_disp: midspan,
        pier_top_lateral_disp: pier,
        midspan_lateral_acc_m_s2: lateral_acc,
        midspan_vertical_acc_m_s2: vertical_acc,
        ratios,
        max_ratio,
        governing: Check::ALL[gov],
        level: level_of(max_ratio),
    })
}

#[cfg(test)]
mod tests;
