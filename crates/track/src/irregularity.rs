//! FRA track irregularity (skeleton).

use crate::TrackError;

/// What to generate.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct IrregularityParams {
    /// FRA class 1–6.
    pub class: u8,
    /// Length of the sample (m).
    pub length_m: f64,
    /// Random seed of the phases.
    pub seed: u64,
    /// Shortest wavelength (m).
    pub band_min_m: f64,
    /// Longest wavelength (m).
    pub band_max_m: f64,
}

/// Irregularity under one point of the track (m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailIrregularity {
    pub profile: f64,
    pub alignment: f64,
    pub crosslevel: f64,
    pub left_vertical: f64,
    pub right_vertical: f64,
    pub left_lateral: f64,
    pub right_lateral: f64,
}

/// A sampled irregularity along the track.
#[derive(Debug, Clone)]
pub struct Irregularity {}

/// Sampling settings.
#[derive(Debug, Clone)]
pub struct Sampling {}

impl Irregularity {
    /// Generate a sample.
    pub fn generate(_p: &IrregularityParams) -> Result<Irregularity, TrackError> {
        Ok(Irregularity {})
    }
    /// No irregularity.
    pub fn zero() -> Irregularity {
        Irregularity {}
    }
    /// Values at chainage `s` (m).
    pub fn at(&self, _s: f64) -> RailIrregularity {
        RailIrregularity::default()
    }
    /// Derivatives d/ds at chainage `s` (m/m); multiply by the speed for velocities.
    pub fn slope_at(&self, _s: f64) -> RailIrregularity {
        RailIrregularity::default()
    }
}
