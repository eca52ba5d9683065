//! The errors of the FMI 2.0 importer and the SSP master, by what failed: reading a model
//! description or a system file, loading or calling an FMU, building the coupled system,
//! recording. Each message names the file, component, variable or function and the value.

/// An error of `curvebridge-master`.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// From the FMI 2.0 layer (archives, URIs, units).
    #[error(transparent)]
    Fmi2(#[from] curvebridge_fmi2::Error),
    /// An archive (FMU or SSP) could not be opened or unzipped.
    #[error("{0}")]
    Archive(String),
    /// A modelDescription.xml that cannot be read or breaks FMI 2.0.
    #[error("{0}")]
    ModelDescription(String),
    /// An SSP file (.ssp, .ssd, .ssv) that cannot be read or written, or is inconsistent.
    #[error("{0}")]
    Ssp(String),
    /// An FMU that cannot be loaded or instantiated (binary, libpython, symbols).
    #[error("{0}")]
    Load(String),
    /// An FMI function of a loaded FMU returned fmi2Error/fmi2Fatal/fmi2Discard.
    #[error(
        "FMU '{instance}' ({model}): {function} returned {status}{}",
        said(log)
    )]
    Call {
        instance: String,
        model: String,
        function: String,
        status: &'static str,
        /// What the FMU logged meanwhile.
        log: String,
    },
    /// A system that cannot be assembled or run: connections, parameters, settings.
    #[error("{0}")]
    System(String),
    /// From a subsystem (an FMU) while the system runs.
    #[error(transparent)]
    Subsystem(#[from] curvebridge_cosim::SubsystemError),
    /// Recording: probe selection or the CSV output.
    #[error("{0}")]
    Record(String),
}

fn said(log: &str) -> String {
    if log.is_empty() {
        String::new()
    } else {
        format!("; FMU said: {log}")
    }
}

/// `Result` with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
