//! FMI 2.0 co-simulation import and the SSP-driven master: loads any FMI 2.0 CS FMU with
//! libloading through the project's own FMI 2.0 C types (`curvebridge_fmi2::types`),
//! reads modelDescription.xml and SSP 1.0 system files, and runs them with the
//! `curvebridge_cosim::master` algorithms.
//!
//! (Skeleton: the implementation lands with the co-simulation master work.)
