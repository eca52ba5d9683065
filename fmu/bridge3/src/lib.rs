//! `bridge.fmu`'s FMI 3.0 binary: the model of `curvebridge-fmu-bridge-model` (the
//! track–bridge subsystem) exported through the generic FMI 3.0 layer — the same model
//! as the FMI 2.0 binary of `fmu/bridge`. See `docs/fmu.md`.

curvebridge_fmi3::export_fmu3!(curvebridge_fmu_bridge_model::build);
