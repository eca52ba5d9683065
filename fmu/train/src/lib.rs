//! The train FMU (`train.fmu`): the train subsystem of `curvebridge-dynamics`, exported
//! through the generic FMI 2.0 layer. See [`model`] for its resources and `docs/fmu.md`
//! for its interface.

pub mod model;

curvebridge_fmi2::export_fmu!(model::build);
