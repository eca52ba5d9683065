//! Test FMU: the moving-force beam of `models/beam.rs`, exported with `export_fmu!`.
#[path = "models/mod.rs"]
mod models;
curvebridge_fmi2::export_fmu!(models::build_beam);
