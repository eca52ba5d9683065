//! `train.fmu`'s FMI 3.0 binary: the model of `curvebridge-fmu-train-model` (the train
//! subsystem) exported through the generic FMI 3.0 layer — the same model as the FMI 2.0
//! binary of `fmu/train`. See `docs/fmu.md`.

curvebridge_fmi3::export_fmu3!(curvebridge_fmu_train_model::build);
