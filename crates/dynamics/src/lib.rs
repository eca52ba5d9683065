//! Vehicles, wheel–rail contact on curves, the track–bridge and train subsystems, and the
//! coupled in-process simulation (seed §2.1).
//!
//! | module | models |
//! |---|---|
//! | [`vehicle`] | C62 / DF4 multibody vehicles, consists, Newmark integration |
//! | [`contact`] | Hertz + Kalker creep with curving corrections, flange, seed eq. 5–8 |
//! | [`modes`] | the modal interface of the bridge: FE modes or closed-form beam modes |
//! | [`bridge_subsystem`] | track–bridge [`curvebridge_cosim::Subsystem`] (modal superposition) |
//! | [`train_subsystem`] | train [`curvebridge_cosim::Subsystem`] |
//! | [`coupled`] | `simulate`: both subsystems with inter-system iteration per step |
//! | [`filter`] | 4th-order Butterworth low-pass, zero-phase |
//! | [`verify`] | the built-in verification cases |
//!
//! Frame: moving track frame of `curvebridge_track` — x forward, y up, z right; left-hand
//! curves have positive curvature, cant γ > 0 lifts the right rail.

// Index loops over several parallel arrays read more clearly than zipped iterators here.
#![allow(clippy::needless_range_loop)]

pub mod bridge_subsystem;
pub mod contact;
pub mod coupled;
pub mod error;
pub mod filter;
pub mod irregularity_cache;
pub(crate) mod linalg;
pub mod modes;
pub mod settings;
pub mod substep;
pub mod train_subsystem;
pub mod vehicle;
pub mod verify;

pub use bridge_subsystem::BridgeSubsystem;
pub use bridge_subsystem::TrackGeometry;
pub use coupled::{
    HistoryChannel, MonitorPeak, RunOptions, SimulationCase, SimulationOutput, SimulationResult,
    simulate, simulate_with,
};
pub use error::DynamicsError;
pub use irregularity_cache::IrregularityCache;
pub use modes::{AnalyticBeam, BridgeModes};
pub use settings::{RunPlan, SolverSettings, Speed};
pub use train_subsystem::TrainSubsystem;
pub use vehicle::{Consist, SafetyPeaks, VehicleParams};
