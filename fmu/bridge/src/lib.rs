//! `bridge.fmu`'s binary: the model of `curvebridge-fmu-bridge-model` (the track–bridge
//! subsystem) exported through the generic FMI 2.0 layer. See `docs/fmu.md`.

curvebridge_fmi2::export_fmu!(curvebridge_fmu_bridge_model::build);
