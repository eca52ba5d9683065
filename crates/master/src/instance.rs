//! The importer's version-neutral core: one loaded, instantiated co-simulation FMU as a
//! [`curvebridge_cosim::Subsystem`], whatever its FMI version. [`FmuInstance`] keeps the
//! calling-sequence mode, the deferred exit from initialization mode, the one FMU-owned
//! state and the tickets that name it ([`SavedState`]), the error reports and the order of
//! teardown; a [`Binding`] (`crate::fmu::Fmi2`, `crate::fmu3::Fmi3`) makes the calls of
//! its FMI version and says what each status means.
//!
//! Calling sequence: FMI 2.0.5 §4.2.4 and FMI 3.0 §4.3.1 — instantiated → (setup)
//! initialization mode → (first step or state call) stepping → terminate + free; after a
//! fatal status no function may be called (FMI 2.0.5 §2.1.3, FMI 3.0 §2.2.3).
//! FMU states: FMI 2.0.5 §2.1.8, FMI 3.0 §2.2.6.1 (`GetFMUState` may overwrite a state it
//! returned before, or allocate a new one when handed null).

use std::cell::Cell;
use std::ffi::{CStr, CString, c_char, c_void};
use std::path::{Path, PathBuf};

use curvebridge_cosim::state::{StateReader, StateWriter};
use curvebridge_cosim::{Result, Subsystem, SubsystemError, Variable, check_len};

use crate::error::Error;
use crate::logger::LogEnv;
use crate::model_description::ModelDescription;

/// What a status means to the importer, whatever its FMI version's spelling.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// OK or Warning (the logger printed the warning).
    Passed,
    /// Discard: the call did not complete; the instance may still be used.
    Discard,
    /// Error (or FMI 2.0's Pending, which a master that never asks for it cannot handle).
    Error,
    /// Fatal: no further call is allowed.
    Fatal,
}

/// The result of one FMI call: the function's name (for messages) and its status.
#[derive(Debug, Clone, Copy)]
pub struct Call {
    pub function: &'static str,
    pub outcome: Outcome,
    /// The status as the version spells it (`fmi2Discard`, `fmi3Error`, …).
    pub status: &'static str,
}

impl Call {
    fn passed(&self) -> bool {
        self.outcome == Outcome::Passed
    }
}

/// What a communication step did, beyond its status.
#[derive(Debug, Clone)]
pub struct StepCall {
    pub call: Call,
    /// The time the FMU reached before it discarded the step, if it says.
    pub reached: Option<f64>,
    /// A request the master does not support (events, early return), as a sentence.
    pub refused: Option<String>,
}

/// The calls of one FMI version on one instance (which the binding owns with its library).
/// Value arrays have equal lengths (checked by the caller); string arrays are NUL-terminated
/// C strings valid for the call.
pub trait Binding {
    /// The state ticket's tag, different per version so a ticket is never mistaken.
    const TICKET_TAG: [u8; 4];
    /// The model-description attribute that allows FMU states, as the version spells it.
    const CAN_GET_AND_SET: &'static str;

    /// The instance pointer, named in the state tickets.
    fn handle(&self) -> *mut c_void;
    fn set_real(&self, vr: &[u32], v: &[f64]) -> Call;
    fn get_real(&self, vr: &[u32], v: &mut [f64]) -> Call;
    fn set_integer(&self, vr: &[u32], v: &[i32]) -> Call;
    fn get_integer(&self, vr: &[u32], v: &mut [i32]) -> Call;
    fn set_boolean(&self, vr: &[u32], v: &[bool]) -> Call;
    fn get_boolean(&self, vr: &[u32], v: &mut [bool]) -> Call;
    fn set_string(&self, vr: &[u32], v: &[*const c_char]) -> Call;
    fn get_string(&self, vr: &[u32], v: &mut [*const c_char]) -> Call;
    /// Input derivatives of one order; reached only if the model description allows them.
    fn set_input_derivatives(&self, vr: &[u32], order: u32, v: &[f64]) -> Call;
    /// Output derivatives of one order; reached only if the model description allows them.
    fn get_output_derivatives(&self, vr: &[u32], order: u32, v: &mut [f64]) -> Call;
    /// Enter initialization mode for this experiment: the first call that did not pass, or
    /// the last call.
    fn setup(&self, start_time: f64, stop_time: Option<f64>) -> Call;
    fn exit_initialization(&self) -> Call;
    fn do_step(&self, t: f64, h: f64, no_set_prior: bool) -> StepCall;
    /// Save into `state` (null: a new one; else overwrite the one this instance returned).
    ///
    /// # Safety
    /// `*state` is null or a state this instance returned, held by nobody else.
    unsafe fn get_state(&self, state: &mut *mut c_void) -> Call;
    /// # Safety
    /// `state` is a live state this instance returned.
    unsafe fn set_state(&self, state: *mut c_void) -> Call;
    /// # Safety
    /// `*state` is null or a state this instance returned, held by nobody else.
    unsafe fn free_state(&self, state: &mut *mut c_void) -> Call;
    /// Whether a saved state may be overwritten in place (see `save_state`).
    fn overwrites_state(&self) -> bool;
    fn reset(&self) -> Call;
    fn terminate(&self);
    fn free_instance(&self);
    /// The static version string the binary reports.
    fn version(&self) -> *const c_char;
}

/// The [`Binding`] methods that are the same call in both versions (lifecycle, FMU
/// states, version): for a binding with the fields `api` (whose function fields are named
/// alike in both versions' API structs) and `$handle` (the instance pointer), and a
/// module function `call(name, status) -> Call`; `$v` is the version's prefix (`fmi2`),
/// `$state` its spelling of FMU state (`FMUstate`, naming the functions and the
/// capability flag), `$tag` the state tickets' tag.
macro_rules! common_calls {
    ($handle:ident, $v:literal, $state:literal, $tag:literal) => {
        const TICKET_TAG: [u8; 4] = *$tag;
        const CAN_GET_AND_SET: &'static str = concat!("canGetAndSet", $state);

        fn handle(&self) -> *mut c_void {
            self.$handle
        }

        fn exit_initialization(&self) -> Call {
            call(concat!($v, "ExitInitializationMode"), unsafe {
                (self.api.exit_initialization_mode)(self.$handle)
            })
        }

        unsafe fn get_state(&self, state: &mut *mut c_void) -> Call {
            call(concat!($v, "Get", $state), unsafe {
                (self.api.get_fmu_state)(self.$handle, state)
            })
        }

        unsafe fn set_state(&self, state: *mut c_void) -> Call {
            call(concat!($v, "Set", $state), unsafe {
                (self.api.set_fmu_state)(self.$handle, state)
            })
        }

        unsafe fn free_state(&self, state: &mut *mut c_void) -> Call {
            call(concat!($v, "Free", $state), unsafe {
                (self.api.free_fmu_state)(self.$handle, state)
            })
        }

        fn reset(&self) -> Call {
            call(concat!($v, "Reset"), unsafe {
                (self.api.reset)(self.$handle)
            })
        }

        fn terminate(&self) {
            unsafe { (self.api.terminate)(self.$handle) };
        }

        fn free_instance(&self) {
            unsafe { (self.api.free_instance)(self.$handle) };
        }

        /// SAFETY: returns a static NUL-terminated string.
        fn version(&self) -> *const c_char {
            unsafe { (self.api.get_version)() }
        }
    };
}
pub(crate) use common_calls;

/// Binding methods that hand an array to the version's function in the binding's `api`:
/// FMI 2.0 `fmi2SetReal(c, vr, nvr, value)`, FMI 3.0 `fmi3SetFloat64(instance, vr, nvr,
/// values, nValues)` (scalars only, so `nValues = nvr`).
macro_rules! array_calls {
    ($v:ident $handle:ident: $($method:ident($t:ty) => $field:ident, $name:literal, $ptr:ident;)*) => {$(
        fn $method(&self, vr: &[u32], v: $t) -> Call {
            let (f, n) = (self.api.$field, vr.len());
            call($name, array_calls!(@$v f(self.$handle, vr.as_ptr(), n, v.$ptr())))
        }
    )*};
    (@fmi2 $f:ident($h:expr, $vr:expr, $n:ident, $values:expr)) => {
        unsafe { $f($h, $vr, $n, $values) }
    };
    (@fmi3 $f:ident($h:expr, $vr:expr, $n:ident, $values:expr)) => {
        unsafe { $f($h, $vr, $n, $values, $n) }
    };
}
pub(crate) use array_calls;

/// Where the calling sequence is, as far as the importer and drop need to know.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Instantiated,
    Initialization,
    Stepping,
    Failed,
    Fatal,
}

/// The one FMU-owned state the importer keeps and the generation of the latest ticket: the
/// bytes handed to the master name the state (most FMUs cannot serialise theirs: PythonFMU
/// cannot), so only the latest ticket of this instance can be redeemed.
pub struct SavedState {
    state: Cell<*mut c_void>,
    generation: Cell<u64>,
}

impl SavedState {
    fn new() -> Self {
        SavedState {
            state: Cell::new(std::ptr::null_mut()),
            generation: Cell::new(0),
        }
    }

    /// Take the kept state out (null if none), to hand to `GetFMUState` or to free.
    fn take(&self) -> *mut c_void {
        self.state.replace(std::ptr::null_mut())
    }

    /// Keep `state` and write the ticket naming it (and the instance `owner`) to `out`.
    fn keep(&self, state: *mut c_void, tag: [u8; 4], owner: *mut c_void, out: &mut Vec<u8>) {
        self.state.set(state);
        let g = self.generation.get() + 1;
        self.generation.set(g);
        StateWriter::new(out, tag, 1)
            .u64(owner as usize as u64)
            .u64(g);
    }

    /// The kept state the ticket `bytes` names, if it is the latest one of `owner`.
    fn redeem(
        &self,
        bytes: &[u8],
        tag: [u8; 4],
        owner: *mut c_void,
        instance: &str,
    ) -> Result<*mut c_void> {
        let mut r = StateReader::new(bytes, tag, 1)?;
        let (who, g) = (r.u64()?, r.u64()?);
        r.finish()?;
        if who != owner as usize as u64 || g != self.generation.get() || self.state.get().is_null()
        {
            return Err(SubsystemError::State(format!(
                "FMU '{instance}': this importer keeps only the latest saved state of its own \
                 instance; the ticket names another one"
            )));
        }
        Ok(self.state.get())
    }
}

/// A loaded and instantiated co-simulation FMU of the FMI version `B` binds.
pub struct FmuInstance<B: Binding> {
    instance_name: String,
    md: ModelDescription,
    mode: Cell<Mode>,
    /// Passed to DoStep: true when no state restore will follow (non-iterative runs).
    no_set_prior: bool,
    /// `initialize` was called; ExitInitializationMode follows at the first step or state
    /// call.
    exit_pending: Cell<bool>,
    saved: SavedState,
    // Drop order: the instance is freed in Drop, then the binding (and its library), then
    // the logger environment, then the unpacked directory.
    binding: B,
    log: Box<LogEnv>,
    _unpacked: Option<tempfile::TempDir>,
    dir: PathBuf,
}

// SAFETY: the raw pointers are owned by this value alone; FMI 2.0 and 3.0 allow an instance
// to be used from another thread as long as calls are not concurrent, which &mut / !Sync
// ensure.
unsafe impl<B: Binding> Send for FmuInstance<B> {}

/// Where an FMU's unpacked directory holds its binary for this platform, checked to exist.
/// `platform` is the directory under `binaries/` (`linux64`, `win64`, `x86_64-linux`, …),
/// the library `<id>.so` on Linux, `<id>.dll` on Windows.
pub fn binary_path(origin: &Path, dir: &Path, platform: &str, id: &str) -> crate::Result<PathBuf> {
    let ext = curvebridge_fmi2::package::Platform::HOST.extension();
    let binary = dir
        .join("binaries")
        .join(platform)
        .join(format!("{id}.{ext}"));
    if !binary.is_file() {
        return Err(Error::Load(format!(
            "{}: no binary for this platform (expected binaries/{platform}/{id}.{ext})",
            origin.display()
        )));
    }
    Ok(binary)
}

/// The error of an instantiation that returned null, quoting what the FMU logged.
pub fn instantiation_failed(origin: &Path, function: &str, name: &str, log: &LogEnv) -> Error {
    let said = log.take_messages();
    Error::Load(format!(
        "{}: {function} of '{name}' failed{}",
        origin.display(),
        if said.is_empty() {
            String::new()
        } else {
            format!(" (FMU said: {said})")
        }
    ))
}

/// A Rust string as a C string; a NUL byte inside is an error naming `what`.
pub fn c_string(origin: &Path, what: &str, s: &str) -> crate::Result<CString> {
    CString::new(s)
        .map_err(|_| Error::Load(format!("{}: {what} contains a NUL byte", origin.display())))
}

/// A C string from an FMU (null: empty).
fn from_c(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU returns NUL-terminated strings valid until its next call.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

impl<B: Binding> FmuInstance<B> {
    /// Wrap a freshly instantiated instance (`binding`), its model description, logger
    /// environment and unpacked directory (kept alive by `unpacked` if temporary).
    pub fn new(
        instance_name: &str,
        md: ModelDescription,
        binding: B,
        log: Box<LogEnv>,
        unpacked: Option<tempfile::TempDir>,
        dir: PathBuf,
    ) -> Self {
        FmuInstance {
            instance_name: instance_name.to_string(),
            md,
            mode: Cell::new(Mode::Instantiated),
            no_set_prior: false,
            exit_pending: Cell::new(false),
            saved: SavedState::new(),
            binding,
            log,
            _unpacked: unpacked,
            dir,
        }
    }

    /// The FMU's model description (FMI 3.0 ones read into the common form).
    pub fn model_description(&self) -> &ModelDescription {
        &self.md
    }

    /// The instance name given at load.
    pub fn instance_name(&self) -> &str {
        &self.instance_name
    }

    /// Directory the FMU is unpacked in.
    pub fn directory(&self) -> &Path {
        &self.dir
    }

    /// The FMI version string the binary reports (`fmi2GetVersion`, `fmi3GetVersion`).
    pub fn binary_version(&self) -> String {
        from_c(self.binding.version())
    }

    /// Promise the FMU that no earlier state will be restored
    /// (`noSetFMUStatePriorToCurrentPoint` of DoStep); set it for Jacobi / Gauss–Seidel runs.
    pub fn set_no_rollback(&mut self, promise: bool) {
        self.no_set_prior = promise;
    }

    fn failure(&self, call: Call) -> Error {
        Error::Call {
            instance: self.instance_name.clone(),
            model: self.md.model_name.clone(),
            function: call.function.to_string(),
            status: call.status,
            log: self.log.take_messages(),
        }
    }

    /// Move to failed or fatal after a call that did not pass.
    fn fail(&self, call: Call) {
        self.mode.set(if call.outcome == Outcome::Fatal {
            Mode::Fatal
        } else {
            Mode::Failed
        });
    }

    /// A call's status as a result, leaving the mode alone (queries).
    fn check_ref(&self, call: Call) -> crate::Result<()> {
        if call.passed() {
            Ok(())
        } else {
            Err(self.failure(call))
        }
    }

    /// A call's status as a result; one that did not pass moves the mode to failed or fatal.
    fn check(&self, call: Call) -> crate::Result<()> {
        self.check_ref(call).inspect_err(|_| self.fail(call))
    }

    fn invalid(&self, reason: Error) -> SubsystemError {
        SubsystemError::InvalidValue {
            name: self.instance_name.clone(),
            reason: reason.to_string(),
        }
    }

    fn state_error(e: Error) -> SubsystemError {
        SubsystemError::State(e.to_string())
    }

    /// ExitInitializationMode if `initialize` deferred it (see there).
    fn leave_initialization(&self) -> Result<()> {
        if !self.exit_pending.replace(false) {
            return Ok(());
        }
        self.check(self.binding.exit_initialization())
            .map_err(|e| SubsystemError::Initialization(e.to_string()))?;
        self.mode.set(Mode::Stepping);
        Ok(())
    }
}

/// The numeric set/get methods of [`Subsystem`] over the binding's methods of the same
/// names: lengths checked, a failed set moves the mode (a get does not), errors name the
/// instance.
macro_rules! value_methods {
    ($($set:ident, $get:ident: $t:ty;)*) => {$(
        fn $set(&mut self, vr: &[u32], values: &[$t]) -> Result<()> {
            check_len(stringify!($set), vr.len(), values.len())?;
            self.check(self.binding.$set(vr, values))
                .map_err(|e| self.invalid(e))
        }

        fn $get(&self, vr: &[u32], values: &mut [$t]) -> Result<()> {
            check_len(stringify!($get), vr.len(), values.len())?;
            self.check_ref(self.binding.$get(vr, values))
                .map_err(|e| self.invalid(e))
        }
    )*};
}

impl<B: Binding> Subsystem for FmuInstance<B> {
    fn model_name(&self) -> &str {
        &self.instance_name
    }

    fn variables(&self) -> &[Variable] {
        &self.md.variables
    }

    value_methods! {
        set_real, get_real: f64;
        set_integer, get_integer: i32;
        set_boolean, get_boolean: bool;
    }

    fn set_string(&mut self, vr: &[u32], values: &[&str]) -> Result<()> {
        check_len("set_string", vr.len(), values.len())?;
        let owned: Vec<CString> = values
            .iter()
            .map(|s| {
                CString::new(*s).map_err(|_| SubsystemError::InvalidValue {
                    name: self.instance_name.clone(),
                    reason: format!("string '{s}' contains a NUL byte"),
                })
            })
            .collect::<Result<_>>()?;
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        self.check(self.binding.set_string(vr, &ptrs))
            .map_err(|e| self.invalid(e))
    }

    fn get_string(&self, vr: &[u32], values: &mut [String]) -> Result<()> {
        check_len("get_string", vr.len(), values.len())?;
        let mut ptrs: Vec<*const c_char> = vec![std::ptr::null(); vr.len()];
        self.check_ref(self.binding.get_string(vr, &mut ptrs))
            .map_err(|e| self.invalid(e))?;
        for (o, p) in values.iter_mut().zip(ptrs) {
            *o = from_c(p);
        }
        Ok(())
    }

    fn can_interpolate_inputs(&self) -> bool {
        self.md.co_simulation.can_interpolate_inputs
    }

    fn max_output_derivative_order(&self) -> u32 {
        self.md.co_simulation.max_output_derivative_order
    }

    fn set_real_input_derivatives(&mut self, vr: &[u32], order: u32, values: &[f64]) -> Result<()> {
        check_len("set_real_input_derivatives", vr.len(), values.len())?;
        if !self.can_interpolate_inputs() {
            return Err(SubsystemError::Unsupported(format!(
                "FMU '{}' does not interpolate its inputs (canInterpolateInputs is not true)",
                self.instance_name
            )));
        }
        self.check(self.binding.set_input_derivatives(vr, order, values))
            .map_err(|e| self.invalid(e))
    }

    fn get_real_output_derivatives(&self, vr: &[u32], order: u32, v: &mut [f64]) -> Result<()> {
        check_len("get_real_output_derivatives", vr.len(), v.len())?;
        if order > self.max_output_derivative_order() {
            return Err(SubsystemError::Unsupported(format!(
                "FMU '{}' provides output derivatives up to order {} (maxOutputDerivativeOrder), not {order}",
                self.instance_name,
                self.max_output_derivative_order()
            )));
        }
        // Not allowed in initialization mode (FMI 2.0.5 Table 2; FMI 3.0 has none): a
        // master asks for them once the initial exchange is done.
        self.leave_initialization()?;
        self.check_ref(self.binding.get_output_derivatives(vr, order, v))
            .map_err(|e| self.invalid(e))
    }

    fn setup(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<()> {
        self.check(self.binding.setup(start_time, stop_time))
            .map_err(|e| SubsystemError::Initialization(e.to_string()))?;
        self.mode.set(Mode::Initialization);
        Ok(())
    }

    /// The FMU stays in initialization mode until its first step (or state call): the
    /// master's initial exchange then reaches it while it still recomputes its outputs
    /// from the inputs it is given (FMI 2.0.5 §3.2.3, §4.2.4; FMI 3.0 §4.3.1), so the first
    /// step of every unit starts from outputs consistent with the others' (the rails under
    /// the train's initial chainages, not under default ones).
    fn initialize(&mut self) -> Result<()> {
        if self.mode.get() == Mode::Initialization {
            self.exit_pending.set(true);
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        self.leave_initialization()?;
        let step = self.binding.do_step(t, h, self.no_set_prior);
        if !step.call.passed() {
            let reached = match (step.call.outcome, step.reached) {
                (Outcome::Discard, Some(last)) => format!(" after reaching t = {last} s"),
                _ => String::new(),
            };
            let reason = format!("{}{reached} (h = {h} s)", self.failure(step.call));
            self.fail(step.call);
            return Err(SubsystemError::Step { t, reason });
        }
        if let Some(what) = step.refused {
            self.fail(step.call);
            return Err(SubsystemError::Step {
                t,
                reason: format!("FMU '{}': {what}", self.instance_name),
            });
        }
        Ok(())
    }

    fn save_state(&self, out: &mut Vec<u8>) -> Result<()> {
        self.leave_initialization()?;
        if !self.md.co_simulation.can_get_and_set_fmu_state {
            return Err(SubsystemError::Unsupported(format!(
                "FMU '{}' ({}) cannot save its state ({} is not true in its \
                 modelDescription.xml), so it cannot be stepped iteratively: use the jacobi or \
                 gauss-seidel algorithm",
                self.instance_name,
                self.md.model_name,
                B::CAN_GET_AND_SET
            )));
        }
        let mut state = self.saved.take();
        if !state.is_null() && !self.binding.overwrites_state() {
            // SAFETY: a state this instance returned, held by nobody else.
            let freed = unsafe { self.binding.free_state(&mut state) };
            self.check_ref(freed).map_err(Self::state_error)?;
            state = std::ptr::null_mut();
        }
        // A null `state` asks the FMU to allocate a new one; else it is overwritten in place.
        // SAFETY: null, or the kept state this instance returned.
        let got = unsafe { self.binding.get_state(&mut state) };
        let owner = self.binding.handle();
        if got.passed() {
            self.saved.keep(state, B::TICKET_TAG, owner, out);
            Ok(())
        } else {
            self.saved.state.set(state);
            Err(Self::state_error(self.failure(got)))
        }
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        self.leave_initialization()?;
        let (tag, owner) = (B::TICKET_TAG, self.binding.handle());
        let state = self.saved.redeem(bytes, tag, owner, &self.instance_name)?;
        // SAFETY: the kept state, live and of this instance (the ticket named it).
        self.check(unsafe { self.binding.set_state(state) })
            .map_err(Self::state_error)?;
        self.mode.set(Mode::Stepping);
        Ok(())
    }

    fn reset(&mut self) -> Result<()> {
        self.exit_pending.set(false);
        self.check(self.binding.reset())
            .map_err(Self::state_error)?;
        self.mode.set(Mode::Instantiated);
        Ok(())
    }
}

impl<B: Binding> Drop for FmuInstance<B> {
    fn drop(&mut self) {
        if self.mode.get() == Mode::Fatal {
            // After a fatal status no function may be called; leak the instance.
            return;
        }
        let mut state = self.saved.take();
        if !state.is_null() {
            // SAFETY: the kept state, of this instance, freed once.
            unsafe { self.binding.free_state(&mut state) };
        }
        if self.mode.get() == Mode::Stepping {
            self.binding.terminate();
        }
        self.binding.free_instance();
    }
}
