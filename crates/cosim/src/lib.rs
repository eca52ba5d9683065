//! The one seam of curvebridge: a co-simulation subsystem.
//!
//! A [`Subsystem`] is a model with named scalar variables (parameters, inputs, outputs)
//! that advances in communication steps and can save and restore its whole state. The
//! physics crates implement it (the track–bridge and the train subsystems); the FMI 2.0
//! export layer wraps any implementation as an FMU without knowing what it models; the
//! FMI 2.0 importer implements it over a loaded FMU; and the [`master`] algorithms
//! (Jacobi, Gauss–Seidel, iterative with rollback) drive any set of them. So an
//! in-process run and an FMU run go through the same code on both sides of the seam.
//!
//! Nothing here knows about bridges, trains or FMI.

pub mod master;
pub mod state;
pub mod variable;

pub use master::{Algorithm, Connection, StepReport, System};
pub use variable::{Causality, Initial, Start, VarType, Variability, Variable};

/// Why a subsystem call failed. Every variant names what was wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SubsystemError {
    /// No variable of the requested type has this value reference.
    #[error("unknown value reference {0}")]
    UnknownValueReference(u32),
    /// The variable exists but cannot be set now (e.g. a fixed parameter after initialisation).
    #[error("variable '{name}' cannot be set {when}")]
    NotSettable { name: String, when: String },
    /// A value was rejected (non-finite, out of range, unknown id...).
    #[error("invalid value for '{name}': {reason}")]
    InvalidValue { name: String, reason: String },
    /// Slices of different lengths were passed.
    #[error("{what}: {refs} value references but {values} values")]
    LengthMismatch {
        what: &'static str,
        refs: usize,
        values: usize,
    },
    /// The model could not be built from its parameters.
    #[error("initialisation failed: {0}")]
    Initialization(String),
    /// A step could not be completed.
    #[error("step from t = {t} s failed: {reason}")]
    Step { t: f64, reason: String },
    /// A saved state could not be restored.
    #[error("state: {0}")]
    State(String),
    /// The operation is not supported by this subsystem.
    #[error("not supported: {0}")]
    Unsupported(String),
}

/// Result type of subsystem calls.
pub type Result<T> = std::result::Result<T, SubsystemError>;

/// A model that advances in communication steps.
///
/// Calling sequence (the FMI 2.0 co-simulation one, without its ceremony):
/// `set_*` parameters → [`Subsystem::setup`] → `set_*` inputs →
/// [`Subsystem::initialize`] → repeat { `get_*` outputs, `set_*` inputs,
/// [`Subsystem::do_step`] } . Outputs read after `do_step(t, h)` are those at `t + h`.
pub trait Subsystem: Send {
    /// A short model name (used in logs and as FMI modelName).
    fn model_name(&self) -> &str;

    /// The variable table. Value references are unique per type.
    fn variables(&self) -> &[Variable];

    /// Set Real variables by value reference.
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()>;
    /// Get Real variables by value reference.
    fn get_real(&self, vr: &[u32], values: &mut [f64]) -> Result<()>;

    /// Set Integer variables (default: this subsystem has none).
    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        check_len("set_integer", vr.len(), values.len())?;
        vr.first()
            .map_or(Ok(()), |&r| Err(SubsystemError::UnknownValueReference(r)))
    }
    /// Get Integer variables (default: this subsystem has none).
    fn get_integer(&self, vr: &[u32], values: &mut [i32]) -> Result<()> {
        check_len("get_integer", vr.len(), values.len())?;
        vr.first()
            .map_or(Ok(()), |&r| Err(SubsystemError::UnknownValueReference(r)))
    }
    /// Set Boolean variables (default: this subsystem has none).
    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
        check_len("set_boolean", vr.len(), values.len())?;
        vr.first()
            .map_or(Ok(()), |&r| Err(SubsystemError::UnknownValueReference(r)))
    }
    /// Get Boolean variables (default: this subsystem has none).
    fn get_boolean(&self, vr: &[u32], values: &mut [bool]) -> Result<()> {
        check_len("get_boolean", vr.len(), values.len())?;
        vr.first()
            .map_or(Ok(()), |&r| Err(SubsystemError::UnknownValueReference(r)))
    }
    /// Set String variables (default: this subsystem has none).
    fn set_string(&mut self, vr: &[u32], values: &[&str]) -> Result<()> {
        check_len("set_string", vr.len(), values.len())?;
        vr.first()
            .map_or(Ok(()), |&r| Err(SubsystemError::UnknownValueReference(r)))
    }
    /// Get String variables (default: this subsystem has none).
    fn get_string(&self, vr: &[u32], values: &mut [String]) -> Result<()> {
        check_len("get_string", vr.len(), values.len())?;
        vr.first()
            .map_or(Ok(()), |&r| Err(SubsystemError::UnknownValueReference(r)))
    }

    /// Fix the experiment: start time and, if known, stop time (s).
    fn setup(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<()>;

    /// Build the model from its parameters and compute the outputs at the start time.
    fn initialize(&mut self) -> Result<()>;

    /// Advance from `t` to `t + h` (s) with the inputs last set.
    fn do_step(&mut self, t: f64, h: f64) -> Result<()>;

    /// Append the complete state (time, states, inputs, parameters) to `out` as plain bytes.
    /// See [`state`] for the encoding helpers.
    fn save_state(&self, out: &mut Vec<u8>) -> Result<()>;

    /// Restore a state written by [`Subsystem::save_state`] of the same model.
    fn restore_state(&mut self, bytes: &[u8]) -> Result<()>;

    /// Return to the state right after construction (start values, no model built).
    fn reset(&mut self) -> Result<()>;
}

/// Reject a non-finite Real value for the variable `name` (NaN or ±inf inputs are an
/// error, never silently integrated).
pub fn check_finite(name: &str, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(SubsystemError::InvalidValue {
            name: name.into(),
            reason: format!("{value} is not finite"),
        })
    }
}

/// Check that value-reference and value slices have the same length.
pub fn check_len(what: &'static str, refs: usize, values: usize) -> Result<()> {
    if refs == values {
        Ok(())
    } else {
        Err(SubsystemError::LengthMismatch { what, refs, values })
    }
}
