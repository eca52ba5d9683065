//! Beam finite-element model of simply supported railway bridges on curves, modal
//! analysis, and the 22 design features of seed §3.2.
//!
//! (Skeleton: the implementation lands with the bridge work. The public items below are
//! the contract the coupled solver and the study code against.)

pub mod assembly;
pub mod eigen;
pub mod element;
pub mod features;

pub use features::{DesignFeatures, FEATURE_NAMES};

use curvebridge_track::Route;

/// Errors of bridge input and analysis.
#[derive(Debug, thiserror::Error)]
pub enum BridgeError {
    #[error("{0}")]
    Invalid(String),
}

/// A bridge as designed: what the inventory holds for one row.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BridgeSpec {
    pub id: String,
    /// Chainage of the first abutment's bearing line (m).
    pub start_chainage_m: f64,
    pub n_spans: usize,
    /// Span length, one of 16, 20, 24, 32 m.
    pub span_m: f64,
    /// Heights of the `n_spans - 1` piers (m).
    pub pier_heights_m: Vec<f64>,
    /// Girder centre spacing B2 (m).
    pub girder_b2_m: f64,
    /// Pier transverse B2 for the pier-top limit (m).
    pub pier_b2_m: f64,
    /// Corrected height Δh of seed eq. (12) (m).
    pub delta_h_m: f64,
}

/// Modal-analysis settings.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ModalSettings {
    /// Keep all modes below this frequency (Hz).
    pub cutoff_hz: f64,
    /// ... but at least this many.
    pub min_modes: usize,
    /// Modal damping ratio (–).
    pub damping_ratio: f64,
}

impl Default for ModalSettings {
    fn default() -> Self {
        ModalSettings {
            cutoff_hz: 30.0,
            min_modes: 20,
            damping_ratio: 0.02,
        }
    }
}

/// What a monitored response point measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum MonitorKind {
    MidspanLateral,
    MidspanVertical,
    PierTopLateral,
}

/// A monitored response point: per-mode coefficients of its displacement (m per unit
/// modal coordinate).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Monitor {
    pub name: String,
    pub kind: MonitorKind,
    /// Span index (midspan monitors) or pier index (pier monitors), from 0.
    pub index: usize,
    pub shape: Vec<f64>,
}

/// One mode.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Mode {
    pub frequency_hz: f64,
    pub damping_ratio: f64,
}

/// Mass-normalised modes with everything the coupled solver needs.
#[derive(Debug, Clone)]
pub struct ModalBasis {
    pub modes: Vec<Mode>,
    pub monitors: Vec<Monitor>,
    /// Chainage range carried by the bridge (m).
    pub start_chainage_m: f64,
    pub end_chainage_m: f64,
}

impl ModalBasis {
    /// Mode-shape values at rail-head level on the track centreline at chainage `s`, in
    /// the moving track frame: `[vertical (y, up), lateral (z, right), roll (about x)]`
    /// per mode, written into `out` (length = number of modes). Zero off the bridge.
    pub fn track_shapes(&self, _s: f64, out: &mut [[f64; 3]]) {
        out.fill([0.0; 3]);
    }
}

/// Build the FE model of `spec` on `route` and solve its modes.
pub fn modal_basis(
    _spec: &BridgeSpec,
    _route: &Route,
    _settings: &ModalSettings,
) -> Result<ModalBasis, BridgeError> {
    Err(BridgeError::Invalid(
        "bridge model not implemented yet".into(),
    ))
}
