//! The errors of vehicle and train input, solver settings and simulation. Errors of the
//! layers below (a subsystem's call, the bridge's modal analysis, reading a file, parsing
//! TOML) are kept whole as sources, so that a caller can tell them apart.

use curvebridge_cosim::SubsystemError;

/// Errors of vehicle input and simulation.
#[derive(Debug, thiserror::Error)]
pub enum DynamicsError {
    /// A value of a vehicle, consist or solver-settings description, or of a run, is out of
    /// its range or inconsistent; the message names the file or field and the value.
    #[error("{0}")]
    Invalid(String),
    /// A subsystem refused a call or a value (the coupled run drives both subsystems
    /// through the co-simulation interface).
    #[error("{0}")]
    Subsystem(#[from] SubsystemError),
    /// The bridge's modal analysis failed.
    #[error("bridge '{id}': {source}")]
    Bridge {
        id: String,
        #[source]
        source: curvebridge_bridge::BridgeError,
    },
    /// A file could not be read.
    #[error("cannot read {path}: {source}")]
    Read {
        path: std::path::PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A TOML description does not parse into its schema (`origin` names the file).
    #[error("{origin}: {message}")]
    Toml { origin: String, message: String },
}

impl DynamicsError {
    /// A TOML parse error of `origin`, its message trimmed.
    pub(crate) fn toml(origin: &str, e: toml::de::Error) -> Self {
        DynamicsError::Toml {
            origin: origin.to_string(),
            message: e.to_string().trim().to_string(),
        }
    }
}
