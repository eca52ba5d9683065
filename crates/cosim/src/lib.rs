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
pub mod table;
pub mod variable;

pub use master::{Algorithm, Connection, StepReport, System};
pub use table::VarTable;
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

    /// Whether the model uses time derivatives of its Real inputs
    /// ([`Subsystem::set_real_input_derivatives`]; FMI `canInterpolateInputs`).
    fn can_interpolate_inputs(&self) -> bool {
        false
    }
    /// Highest order of [`Subsystem::get_real_output_derivatives`] (FMI
    /// `maxOutputDerivativeOrder`; 0 = none).
    fn max_output_derivative_order(&self) -> u32 {
        0
    }
    /// Set the `order`-th time derivative (order 1 or 2) of Real inputs at the current
    /// communication point `t`, for the next step only: `do_step(t, h)` then uses
    /// u(τ) = u(t) + (τ − t)·u′ + (τ − t)²/2·u″ (FMI 2.0.5 §4.2.1) and forgets them;
    /// derivatives not set are zero. Default: not supported.
    fn set_real_input_derivatives(&mut self, vr: &[u32], order: u32, values: &[f64]) -> Result<()> {
        check_len("set_real_input_derivatives", vr.len(), values.len())?;
        let _ = order;
        Err(SubsystemError::Unsupported(format!(
            "'{}' does not interpolate its inputs",
            self.model_name()
        )))
    }
    /// The `order`-th time derivative of Real outputs at the current communication point.
    /// Default: not supported.
    fn get_real_output_derivatives(
        &self,
        vr: &[u32],
        order: u32,
        values: &mut [f64],
    ) -> Result<()> {
        check_len("get_real_output_derivatives", vr.len(), values.len())?;
        let _ = order;
        Err(SubsystemError::Unsupported(format!(
            "'{}' provides no output derivatives",
            self.model_name()
        )))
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

    /// Make `out` — empty, or holding a state this subsystem (or another instance of its
    /// model) wrote earlier — the complete current state: the bytes
    /// [`Subsystem::save_state`] appends to an empty buffer. A model may rewrite only the
    /// parts that changed since `out` was written (an iterating master saves a state every
    /// step into the same buffer). Default: clear and save.
    fn update_state(&self, out: &mut Vec<u8>) -> Result<()> {
        out.clear();
        self.save_state(out)
    }

    /// Restore a state written by [`Subsystem::save_state`] of the same model.
    fn restore_state(&mut self, bytes: &[u8]) -> Result<()>;

    /// Return to the state right after construction (start values, no model built).
    fn reset(&mut self) -> Result<()>;
}

/// Reject a non-finite value `value` for the Real variable `vr` of `vars` (NaN or ±inf
/// inputs are an error naming the variable, never silently integrated).
pub fn check_finite(vars: &[Variable], vr: u32, value: f64) -> Result<()> {
    if value.is_finite() {
        return Ok(());
    }
    // The name is looked up only on failure: the success path touches no variable.
    let name = vars
        .iter()
        .find(|v| v.value_reference == vr && v.var_type == VarType::Real)
        .map_or_else(|| format!("vr {vr}"), |v| v.name.clone());
    Err(SubsystemError::InvalidValue {
        name,
        reason: format!("{value} is not finite"),
    })
}

/// If `vr` is a run of consecutive value references `first, first + 1, …`, its first
/// one (a master that sorts its connections sends such runs; a model can then copy a
/// block instead of dispatching on every reference).
#[inline]
pub fn consecutive_run(vr: &[u32]) -> Option<u32> {
    let first = *vr.first()?;
    let ok = vr
        .iter()
        .zip(0u32..)
        .fold(true, |a, (&r, i)| a & (r == first.wrapping_add(i)));
    (ok && first.checked_add(vr.len() as u32 - 1).is_some()).then_some(first)
}

/// A block of consecutive Real value references `first .. first + len` that a model keeps
/// one to one in a flat array: requests for a consecutive run inside it are copies.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct VrBlock {
    pub first: u32,
    pub len: usize,
}

impl VrBlock {
    /// Offset into the model's array of the request `vr`, when `vr` is one consecutive run
    /// (see [`consecutive_run`]) lying inside this block.
    #[inline]
    pub fn offset(&self, vr: &[u32]) -> Option<usize> {
        let first = consecutive_run(vr)?;
        let off = first.checked_sub(self.first)? as usize;
        (off + vr.len() <= self.len).then_some(off)
    }
}

/// Find the [`VrBlock`] of `len` consecutive value references starting at a variable.
pub trait VarBlockExt {
    /// The block of `len` references from the first Real variable matching `start`
    /// (empty when none matches). Debug builds check that the references are consecutive.
    fn block_of(&self, start: impl Fn(&Variable) -> bool, len: usize) -> VrBlock;
}

impl VarBlockExt for [Variable] {
    fn block_of(&self, start: impl Fn(&Variable) -> bool, len: usize) -> VrBlock {
        let Some(i) = self
            .iter()
            .position(|v| v.var_type == VarType::Real && start(v))
        else {
            return VrBlock::default();
        };
        let first = self[i].value_reference;
        debug_assert!(
            self[i..i + len]
                .iter()
                .zip(first..)
                .all(|(v, r)| v.value_reference == r && v.var_type == VarType::Real)
        );
        VrBlock { first, len }
    }
}

/// Set the Real variable called `name` of `s` to `x` (parameters of a run set up in code).
pub fn set_real_by_name(s: &mut dyn Subsystem, name: &str, x: f64) -> Result<()> {
    let vr = s
        .variables()
        .iter()
        .find(|v| v.var_type == VarType::Real && v.name == name)
        .map(|v| v.value_reference)
        .ok_or_else(|| SubsystemError::InvalidValue {
            name: name.into(),
            reason: format!("'{}' has no Real variable of that name", s.model_name()),
        })?;
    s.set_real(&[vr], &[x])
}

/// The preconditions of `do_step` every subsystem shares: initialised, and a finite
/// positive step size.
pub fn check_step(initialised: bool, t: f64, h: f64) -> Result<()> {
    if !initialised {
        return Err(SubsystemError::Step {
            t,
            reason: "not initialised".into(),
        });
    }
    if !(h.is_finite() && h > 0.0) {
        return Err(SubsystemError::Step {
            t,
            reason: format!("step size {h}"),
        });
    }
    Ok(())
}

/// Whether every value is finite (one branch-free pass).
#[inline]
pub fn all_finite(values: &[f64]) -> bool {
    values.iter().fold(true, |a, x| a & x.is_finite())
}

/// Check that value-reference and value slices have the same length.
pub fn check_len(what: &'static str, refs: usize, values: usize) -> Result<()> {
    if refs == values {
        Ok(())
    } else {
        Err(SubsystemError::LengthMismatch { what, refs, values })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn consecutive_runs_and_blocks() {
        assert_eq!(consecutive_run(&[7, 8, 9]), Some(7));
        assert_eq!(consecutive_run(&[7]), Some(7));
        assert_eq!(consecutive_run(&[]), None);
        assert_eq!(consecutive_run(&[7, 9]), None);
        assert_eq!(consecutive_run(&[8, 7]), None);
        assert_eq!(
            consecutive_run(&[u32::MAX - 1, u32::MAX]),
            Some(u32::MAX - 1)
        );
        assert_eq!(consecutive_run(&[u32::MAX, 0]), None);
        let b = VrBlock { first: 10, len: 4 };
        assert_eq!(b.offset(&[10, 11, 12, 13]), Some(0));
        assert_eq!(b.offset(&[12, 13]), Some(2));
        assert_eq!(b.offset(&[12, 13, 14]), None); // runs past the block
        assert_eq!(b.offset(&[9, 10]), None); // starts before it
        assert_eq!(b.offset(&[11, 13]), None); // not consecutive
    }

    #[test]
    fn check_finite_names_the_variable_only_when_it_fails() {
        let vars = [Variable::real("u", 3, Causality::Input)];
        assert!(check_finite(&vars, 3, 1.0).is_ok());
        match check_finite(&vars, 3, f64::NAN) {
            Err(SubsystemError::InvalidValue { name, .. }) => assert_eq!(name, "u"),
            other => panic!("{other:?}"),
        }
        assert!(all_finite(&[0.0, 1.0]) && !all_finite(&[0.0, f64::INFINITY]));
        assert!(check_step(true, 0.0, 1e-3).is_ok());
        assert!(check_step(false, 0.0, 1e-3).is_err() && check_step(true, 0.0, 0.0).is_err());
    }
}
