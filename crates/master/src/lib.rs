//! FMI 2.0 and FMI 3.0 co-simulation import and the SSP-driven master: loads any FMI 2.0
//! or FMI 3.0 CS FMU with libloading through the project's own C types
//! (`curvebridge_fmi2::types`, `curvebridge_fmi3::types`), reads modelDescription.xml and
//! SSP 1.0 system files, and runs them with the `curvebridge_cosim::master` algorithms, on
//! Linux and Windows.
//!
//! * [`fmu::FmuSubsystem`] — one FMU instance as a `curvebridge_cosim::Subsystem`.
//! * [`model_description`] — modelDescription.xml → variable table and capabilities.
//! * [`run`] — load an SSP system's FMUs, check and connect them, step and record.
//! * [`ssp`] — SSP 1.0 system structure: read (.ssp zip or directory, .ssd, .ssv) and write.
//! * [`cross_check`] — FMI Cross-Check test cases of a coupled pair.

pub mod api;
pub mod archive;
pub mod cross_check;
pub mod error;
pub mod fmu;
pub mod fmu3;
pub mod instance;
pub mod loaded;
pub mod logger;
pub mod model_description;
pub mod model_description3;
pub mod params;
pub mod python;
pub mod record;
pub mod run;
pub mod ssp;

pub use error::{Error, Result};
pub use fmu::{FmuSubsystem, LoadOptions};
pub use model_description::ModelDescription;
pub use record::{Column, CsvStream, Extremes, Recording, RowSink, RunningExtremes};
pub use run::{CoSimulation, Settings, Summary, default_extrapolation};
