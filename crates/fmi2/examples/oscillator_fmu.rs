//! Test FMU: the mass–spring of `models/oscillator.rs`, exported with `export_fmu!`.
#[path = "models/mod.rs"]
mod models;
curvebridge_fmi2::export_fmu!(models::build_oscillator);
