//! `train.fmu`'s binary: the model of `curvebridge-fmu-train-model` (the train subsystem)
//! exported through the generic FMI 2.0 layer. See `docs/fmu.md`.

curvebridge_fmi2::export_fmu!(curvebridge_fmu_train_model::build);
