//! Generic FMI 3.0 co-simulation layer: the C types (defined once, here), the export of
//! any [`curvebridge_cosim::Subsystem`] as an FMI 3.0 FMU, its modelDescription.xml and
//! its packaging. The FMI 3.0 twin of `curvebridge-fmi2`, built from the same model
//! constructors ([`curvebridge_fmi2::Constructor`], [`curvebridge_fmi2::Model`]), so one
//! model library gives both an FMI 2.0 and an FMI 3.0 cdylib:
//!
//! ```ignore
//! curvebridge_fmi3::export_fmu3!(my_model::build);
//! ```
//!
//! [`export_fmu3!`] emits all 75 functions of FMI 3.0 (those of Model Exchange and
//! Scheduled Execution answer fmi3Error) with the
//! exact C ABI ([`types`], checked against the official headers by `tests/header.rs`);
//! each forwards to the generic code in [`export`], which runs the co-simulation state
//! machine ([`instance`]), logs through the importer's callback, maps the FMI 3.0 value
//! references onto the subsystem's ([`vars`]), saves and restores FMU states and
//! catches every panic. Float64, Int32, Boolean and String variables; no clocks, events,
//! arrays or derivatives (the capability flags say so and those functions answer
//! fmi3Error).

pub mod documentation;
pub mod export;
pub mod header;
pub mod instance;
pub mod model_description;
pub mod package;
mod state_fns;
pub mod types;
mod value_fns;
pub mod vars;

mod export_macro;
mod stub_macros;

pub use curvebridge_fmi2::{Constructor, DefaultExperiment, Model, ModelInfo};
pub use model_description::ModelDescription;
