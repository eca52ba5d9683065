//! Vehicles, wheel–rail contact on curves, the track–bridge and train subsystems, and the
//! coupled in-process simulation (seed §2.1).
//!
//! (Skeleton: the implementation lands with the coupled-solver work. `simulate` and its
//! result types below are the contract the study codes against.)

use curvebridge_bridge::BridgeSpec;
use curvebridge_track::IrregularityParams;

/// Errors of vehicle input and simulation.
#[derive(Debug, thiserror::Error)]
pub enum DynamicsError {
    #[error("{0}")]
    Invalid(String),
}

/// One case to simulate.
#[derive(Debug, Clone)]
pub struct SimulationCase {
    pub bridge: BridgeSpec,
    pub speed_kmh: f64,
    /// `None`: no irregularity.
    pub irregularity: Option<IrregularityParams>,
    /// Time step (s).
    pub dt: f64,
}

/// Peak statistics of one monitored response.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MonitorPeak {
    /// e.g. `span[0].midspan_lateral_disp`, `pier[1].top_lateral_disp`.
    pub name: String,
    pub kind: curvebridge_bridge::MonitorKind,
    pub index: usize,
    /// Displacement (m) or, for accelerations, acceleration (m/s²) after the 20 Hz low-pass.
    pub max: f64,
    pub min: f64,
}

/// What a run produced.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SimulationResult {
    /// Per span: midspan lateral displacement (m).
    pub midspan_lateral_disp: Vec<MonitorPeak>,
    /// Per span: midspan lateral acceleration (m/s², 20 Hz low-pass).
    pub midspan_lateral_acc: Vec<MonitorPeak>,
    /// Per span: midspan vertical acceleration (m/s², 20 Hz low-pass).
    pub midspan_vertical_acc: Vec<MonitorPeak>,
    /// Per pier: pier-top lateral displacement (m).
    pub pier_top_lateral_disp: Vec<MonitorPeak>,
    pub steps: usize,
    pub wall_time_s: f64,
}

/// Run one case in process.
pub fn simulate(_case: &SimulationCase) -> Result<SimulationResult, DynamicsError> {
    Err(DynamicsError::Invalid(
        "simulate not implemented yet".into(),
    ))
}
