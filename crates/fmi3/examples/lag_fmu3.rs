//! Test FMU: the first-order lag of `models/lag.rs`, exported with `export_fmu3!`.
#[path = "models/lag.rs"]
mod lag;
curvebridge_fmi3::export_fmu3!(lag::build);
