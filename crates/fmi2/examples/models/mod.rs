//! Test subsystems for the generic FMI layer, with closed-form solutions: a modal simply
//! supported beam under a moving constant force (Frýba) and a damped mass–spring. They
//! live with the examples because the FMI layer itself knows no physics.

#![allow(dead_code)]

pub mod beam;
pub mod oscillator;
pub mod params;

use curvebridge_fmi2::{DefaultExperiment, Model, ModelInfo};

/// Resource file each test FMU needs (its absence makes instantiation fail).
pub const BEAM_PROPERTIES: &str = "beam.properties";
pub const OSCILLATOR_PROPERTIES: &str = "oscillator.properties";

fn read(dir: &std::path::Path, file: &str) -> Result<String, String> {
    let p = dir.join(file);
    std::fs::read_to_string(&p).map_err(|e| format!("cannot read resource '{}': {e}", p.display()))
}

/// The beam FMU's model from `name = value` start values.
pub fn beam_from_text(text: &str) -> Result<Model, String> {
    let mut vars = beam::variables();
    params::apply_properties(text, BEAM_PROPERTIES, &mut vars)?;
    Ok(Model {
        info: ModelInfo {
            model_identifier: "beam".into(),
            description: "Simply supported modal beam under a moving constant force (test model)"
                .into(),
            default_experiment: Some(DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                step_size: 1e-3,
            }),
        },
        subsystem: Box::new(beam::Beam::new(vars)),
    })
}

/// The oscillator FMU's model from `name = value` start values.
pub fn oscillator_from_text(text: &str) -> Result<Model, String> {
    let mut vars = oscillator::variables();
    params::apply_properties(text, OSCILLATOR_PROPERTIES, &mut vars)?;
    Ok(Model {
        info: ModelInfo {
            model_identifier: "oscillator".into(),
            description: "Damped mass-spring (test model)".into(),
            default_experiment: Some(DefaultExperiment {
                start_time: 0.0,
                stop_time: 2.0,
                step_size: 1e-2,
            }),
        },
        subsystem: Box::new(oscillator::Oscillator::new(vars)),
    })
}

pub fn build_beam(dir: &std::path::Path) -> Result<Model, curvebridge_fmi2::ModelError> {
    Ok(beam_from_text(&read(dir, BEAM_PROPERTIES)?)?)
}

pub fn build_oscillator(dir: &std::path::Path) -> Result<Model, curvebridge_fmi2::ModelError> {
    Ok(oscillator_from_text(&read(dir, OSCILLATOR_PROPERTIES)?)?)
}
