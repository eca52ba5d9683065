//! An FMI 3.0 co-simulation FMU as a [`curvebridge_cosim::Subsystem`], the FMI 3.0 twin of
//! [`crate::fmu::FmuSubsystem`]: the same master algorithms drive FMI 2.0 and FMI 3.0
//! units, alone or mixed in one system.
//!
//! Loading: the unpacked FMU's `binaries/x86_64-linux/<modelIdentifier>.so` is opened
//! RTLD_LOCAL and the functions are resolved through the project's own FMI 3.0 C types
//! (`curvebridge_fmi3::types`, checked against the official headers); every function the
//! importer calls must be exported. Instantiated with `fmi3InstantiateCoSimulation`
//! (no event mode, no early return, no intermediate updates) and a Rust logger.
//!
//! Mapping of the [`Subsystem`] calls (FMI 3.0 §4.3.1): `set_*`/`get_*` →
//! `fmi3Set/GetFloat64`, `Int32`, `Boolean`, `String`; `setup` →
//! `fmi3EnterInitializationMode` with the start and stop time (FMI 3.0 has no
//! `SetupExperiment`); `initialize` → `fmi3ExitInitializationMode`; `do_step` →
//! `fmi3DoStep` (an FMU that asks for event handling or to terminate is an error);
//! `save_state`/`restore_state` → `fmi3GetFMUState`/`fmi3SetFMUState` of the one state the
//! importer keeps (the bytes handed to the master are a ticket naming it); `reset` →
//! `fmi3Reset`. Drop frees the state, terminates and frees the instance, except after
//! fmi3Fatal.

use std::cell::Cell;
use std::ffi::{CStr, CString, c_void};
use std::path::{Path, PathBuf};

use curvebridge_cosim::state::{StateReader, StateWriter};
use curvebridge_cosim::{Result, Subsystem, SubsystemError, Variable, check_len};
use curvebridge_fmi3::types::*;
use libloading::Library;

use crate::Error;
use crate::fmu::LoadOptions;
use crate::logger::LogEnv;
use crate::model_description::ModelDescription;

/// The resolved FMI 3.0 functions; the library stays loaded as long as this value lives.
pub struct Api3 {
    pub instantiate: fmi3InstantiateCoSimulationTYPE,
    pub free_instance: fmi3FreeInstanceTYPE,
    pub enter_initialization_mode: fmi3EnterInitializationModeTYPE,
    pub exit_initialization_mode: fmi3ExitInitializationModeTYPE,
    pub terminate: fmi3TerminateTYPE,
    pub reset: fmi3ResetTYPE,
    pub get_float64: fmi3GetFloat64TYPE,
    pub set_float64: fmi3SetFloat64TYPE,
    pub get_int32: fmi3GetInt32TYPE,
    pub set_int32: fmi3SetInt32TYPE,
    pub get_boolean: fmi3GetBooleanTYPE,
    pub set_boolean: fmi3SetBooleanTYPE,
    pub get_string: fmi3GetStringTYPE,
    pub set_string: fmi3SetStringTYPE,
    pub get_fmu_state: fmi3GetFMUStateTYPE,
    pub set_fmu_state: fmi3SetFMUStateTYPE,
    pub free_fmu_state: fmi3FreeFMUStateTYPE,
    pub do_step: fmi3DoStepTYPE,
    pub get_version: fmi3GetVersionTYPE,
    // Last field: unloaded after everything above is gone.
    _library: Library,
}

impl Api3 {
    /// Open `path` and resolve the functions; a missing one is an error naming it.
    pub fn load(path: &Path) -> std::result::Result<Api3, String> {
        // SAFETY: loading a library runs its initialisers; an FMU binary is trusted code
        // by the nature of co-simulation.
        let library = unsafe { Library::new(path) }
            .map_err(|e| format!("cannot load {}: {e}", path.display()))?;
        macro_rules! f {
            ($name:literal) => {
                // SAFETY: the symbol has the FMI 3.0 signature of the standard's header,
                // which the type names.
                *unsafe { library.get($name) }.map_err(|e| {
                    format!(
                        "{} does not export the FMI 3.0 function {}: {e}",
                        path.display(),
                        $name
                    )
                })?
            };
        }
        Ok(Api3 {
            instantiate: f!("fmi3InstantiateCoSimulation"),
            free_instance: f!("fmi3FreeInstance"),
            enter_initialization_mode: f!("fmi3EnterInitializationMode"),
            exit_initialization_mode: f!("fmi3ExitInitializationMode"),
            terminate: f!("fmi3Terminate"),
            reset: f!("fmi3Reset"),
            get_float64: f!("fmi3GetFloat64"),
            set_float64: f!("fmi3SetFloat64"),
            get_int32: f!("fmi3GetInt32"),
            set_int32: f!("fmi3SetInt32"),
            get_boolean: f!("fmi3GetBoolean"),
            set_boolean: f!("fmi3SetBoolean"),
            get_string: f!("fmi3GetString"),
            set_string: f!("fmi3SetString"),
            get_fmu_state: f!("fmi3GetFMUState"),
            set_fmu_state: f!("fmi3SetFMUState"),
            free_fmu_state: f!("fmi3FreeFMUState"),
            do_step: f!("fmi3DoStep"),
            get_version: f!("fmi3GetVersion"),
            _library: library,
        })
    }
}

/// Display name of a status.
pub fn status_name(s: fmi3Status) -> &'static str {
    match s {
        fmi3Status::fmi3OK => "fmi3OK",
        fmi3Status::fmi3Warning => "fmi3Warning",
        fmi3Status::fmi3Discard => "fmi3Discard",
        fmi3Status::fmi3Error => "fmi3Error",
        fmi3Status::fmi3Fatal => "fmi3Fatal",
    }
}

/// The FMI 3.0 logger (not variadic, unlike FMI 2.0's): into the instance's [`LogEnv`].
unsafe extern "C" fn log_message(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            return;
        }
        let text = |p: fmi3String| {
            if p.is_null() {
                String::new()
            } else {
                // SAFETY: the FMU passes NUL-terminated strings.
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        // SAFETY: the environment is the `LogEnv` this importer passed at instantiation.
        let env = unsafe { &*(env as *const LogEnv) };
        env.record(
            "",
            status_name(status),
            status as i32 >= 1,
            &text(category),
            &text(message),
        );
    });
}

/// Where the calling sequence is, as far as drop needs to know.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Instantiated,
    Initialization,
    Stepping,
    Failed,
    Fatal,
}

/// A loaded and instantiated FMI 3.0 co-simulation FMU.
pub struct Fmu3Subsystem {
    instance_name: String,
    md: ModelDescription,
    instance: fmi3Instance,
    mode: Cell<Mode>,
    no_set_prior: bool,
    /// `initialize` was called; `fmi3ExitInitializationMode` follows at the first step
    /// or state call (as in `FmuSubsystem`).
    exit_pending: Cell<bool>,
    saved: Cell<fmi3FMUState>,
    generation: Cell<u64>,
    // Drop order: the instance is freed in Drop, then these go.
    log: Box<LogEnv>,
    api: Api3,
    _unpacked: Option<tempfile::TempDir>,
    dir: PathBuf,
}

// SAFETY: the raw pointers are owned by this value alone; FMI 3.0 allows an instance to be
// used from another thread as long as calls are not concurrent, which &mut / !Sync ensure.
unsafe impl Send for Fmu3Subsystem {}

impl Fmu3Subsystem {
    /// Load and instantiate the FMU unpacked in `dir` (kept alive by `unpacked`, if it is
    /// a temporary directory), whose FMI 3.0 model description is `md`; `origin` names it
    /// in errors.
    pub fn open(
        origin: &Path,
        dir: PathBuf,
        unpacked: Option<tempfile::TempDir>,
        md: ModelDescription,
        instance_name: &str,
        options: &LoadOptions,
    ) -> crate::Result<Self> {
        let id = &md.co_simulation.model_identifier;
        let platform = curvebridge_fmi3::package::PLATFORM;
        let binary = dir.join("binaries").join(platform).join(format!("{id}.so"));
        if !binary.is_file() {
            return Err(Error::Load(format!(
                "{}: no binary for this platform (expected binaries/{platform}/{id}.so)",
                origin.display()
            )));
        }
        let api =
            Api3::load(&binary).map_err(|e| Error::Load(format!("{}: {e}", origin.display())))?;
        let log = LogEnv::new(options.debug_logging);
        let nul =
            |what: &str| Error::Load(format!("{}: {what} contains a NUL byte", origin.display()));
        let c_name = CString::new(instance_name).map_err(|_| nul("the instance name"))?;
        let c_token = CString::new(md.guid.clone()).map_err(|_| nul("instantiationToken"))?;
        let res = curvebridge_fmi3::package::resource_path(&dir.join("resources"));
        let c_res = CString::new(res).map_err(|_| nul("the path"))?;
        // SAFETY: valid NUL-terminated strings; the environment outlives the instance.
        let instance = unsafe {
            (api.instantiate)(
                c_name.as_ptr(),
                c_token.as_ptr(),
                c_res.as_ptr(),
                false,
                options.debug_logging,
                false,
                false,
                std::ptr::null(),
                0,
                &*log as *const LogEnv as *mut c_void,
                Some(log_message),
                None,
            )
        };
        if instance.is_null() {
            let said = log.take_messages();
            return Err(Error::Load(format!(
                "{}: fmi3InstantiateCoSimulation of '{instance_name}' failed{}",
                origin.display(),
                if said.is_empty() {
                    String::new()
                } else {
                    format!(" (FMU said: {said})")
                }
            )));
        }
        Ok(Fmu3Subsystem {
            instance_name: instance_name.to_string(),
            md,
            instance,
            mode: Cell::new(Mode::Instantiated),
            exit_pending: Cell::new(false),
            no_set_prior: false,
            saved: Cell::new(std::ptr::null_mut()),
            generation: Cell::new(0),
            log,
            api,
            _unpacked: unpacked,
            dir,
        })
    }

    /// The FMU's model description (FMI 3.0, read into the common form).
    pub fn model_description(&self) -> &ModelDescription {
        &self.md
    }

    /// Directory the FMU is unpacked in.
    pub fn directory(&self) -> &Path {
        &self.dir
    }

    /// The FMI version string the binary reports (`fmi3GetVersion`).
    pub fn binary_version(&self) -> String {
        // SAFETY: returns a static NUL-terminated string.
        let p = unsafe { (self.api.get_version)() };
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: non-null, NUL-terminated.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    }

    /// Promise that no earlier state will be restored (`noSetFMUStatePriorToCurrentPoint`).
    pub fn set_no_rollback(&mut self, promise: bool) {
        self.no_set_prior = promise;
    }

    fn failure(&self, function: &str, s: fmi3Status) -> Error {
        Error::Call {
            instance: self.instance_name.clone(),
            model: self.md.model_name.clone(),
            function: function.to_string(),
            status: status_name(s),
            log: self.log.take_messages(),
        }
    }

    /// A status as a result (warnings pass: the logger printed them); an error moves the
    /// mode to failed or fatal.
    fn check(&self, function: &str, s: fmi3Status) -> crate::Result<()> {
        self.check_ref(function, s).inspect_err(|_| {
            self.mode.set(if s == fmi3Status::fmi3Fatal {
                Mode::Fatal
            } else {
                Mode::Failed
            });
        })
    }

    /// `fmi3ExitInitializationMode` if `initialize` deferred it (see there).
    fn leave_initialization(&self) -> Result<()> {
        if !self.exit_pending.replace(false) {
            return Ok(());
        }
        // SAFETY: the instance is alive and in initialization mode.
        let s = unsafe { (self.api.exit_initialization_mode)(self.instance) };
        self.check("fmi3ExitInitializationMode", s)
            .map_err(|e| SubsystemError::Initialization(e.to_string()))?;
        self.mode.set(Mode::Stepping);
        Ok(())
    }

    fn check_ref(&self, function: &str, s: fmi3Status) -> crate::Result<()> {
        match s {
            fmi3Status::fmi3OK | fmi3Status::fmi3Warning => Ok(()),
            s => Err(self.failure(function, s)),
        }
    }

    fn invalid(&self, reason: Error) -> SubsystemError {
        SubsystemError::InvalidValue {
            name: self.instance_name.clone(),
            reason: reason.to_string(),
        }
    }
}

const TICKET_TAG: [u8; 4] = *b"FMU3";

impl Subsystem for Fmu3Subsystem {
    fn model_name(&self) -> &str {
        &self.instance_name
    }

    fn variables(&self) -> &[Variable] {
        &self.md.variables
    }

    fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<()> {
        check_len("set_real", vr.len(), v.len())?;
        let n = vr.len();
        // SAFETY: slices of equal length; the instance is alive.
        let s = unsafe { (self.api.set_float64)(self.instance, vr.as_ptr(), n, v.as_ptr(), n) };
        self.check("fmi3SetFloat64", s).map_err(|e| self.invalid(e))
    }

    fn get_real(&self, vr: &[u32], v: &mut [f64]) -> Result<()> {
        check_len("get_real", vr.len(), v.len())?;
        let n = vr.len();
        // SAFETY: as above.
        let s = unsafe { (self.api.get_float64)(self.instance, vr.as_ptr(), n, v.as_mut_ptr(), n) };
        self.check_ref("fmi3GetFloat64", s)
            .map_err(|e| self.invalid(e))
    }

    fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Result<()> {
        check_len("set_integer", vr.len(), v.len())?;
        let n = vr.len();
        // SAFETY: as above.
        let s = unsafe { (self.api.set_int32)(self.instance, vr.as_ptr(), n, v.as_ptr(), n) };
        self.check("fmi3SetInt32", s).map_err(|e| self.invalid(e))
    }

    fn get_integer(&self, vr: &[u32], v: &mut [i32]) -> Result<()> {
        check_len("get_integer", vr.len(), v.len())?;
        let n = vr.len();
        // SAFETY: as above.
        let s = unsafe { (self.api.get_int32)(self.instance, vr.as_ptr(), n, v.as_mut_ptr(), n) };
        self.check_ref("fmi3GetInt32", s)
            .map_err(|e| self.invalid(e))
    }

    fn set_boolean(&mut self, vr: &[u32], v: &[bool]) -> Result<()> {
        check_len("set_boolean", vr.len(), v.len())?;
        let n = vr.len();
        // SAFETY: as above; fmi3Boolean is C `bool`, Rust's `bool`.
        let s = unsafe { (self.api.set_boolean)(self.instance, vr.as_ptr(), n, v.as_ptr(), n) };
        self.check("fmi3SetBoolean", s).map_err(|e| self.invalid(e))
    }

    fn get_boolean(&self, vr: &[u32], v: &mut [bool]) -> Result<()> {
        check_len("get_boolean", vr.len(), v.len())?;
        let n = vr.len();
        // SAFETY: as above.
        let s = unsafe { (self.api.get_boolean)(self.instance, vr.as_ptr(), n, v.as_mut_ptr(), n) };
        self.check_ref("fmi3GetBoolean", s)
            .map_err(|e| self.invalid(e))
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
        let ptrs: Vec<fmi3String> = owned.iter().map(|c| c.as_ptr()).collect();
        let n = vr.len();
        // SAFETY: as above; the strings outlive the call.
        let s = unsafe { (self.api.set_string)(self.instance, vr.as_ptr(), n, ptrs.as_ptr(), n) };
        self.check("fmi3SetString", s).map_err(|e| self.invalid(e))
    }

    fn get_string(&self, vr: &[u32], values: &mut [String]) -> Result<()> {
        check_len("get_string", vr.len(), values.len())?;
        let mut ptrs: Vec<fmi3String> = vec![std::ptr::null(); vr.len()];
        let n = vr.len();
        // SAFETY: as above.
        let s =
            unsafe { (self.api.get_string)(self.instance, vr.as_ptr(), n, ptrs.as_mut_ptr(), n) };
        self.check_ref("fmi3GetString", s)
            .map_err(|e| self.invalid(e))?;
        for (o, p) in values.iter_mut().zip(ptrs) {
            *o = if p.is_null() {
                String::new()
            } else {
                // SAFETY: the FMU returns NUL-terminated strings valid until its next call.
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            };
        }
        Ok(())
    }

    fn setup(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<()> {
        // SAFETY: the instance is alive.
        let s = unsafe {
            (self.api.enter_initialization_mode)(
                self.instance,
                false,
                0.0,
                start_time,
                stop_time.is_some(),
                stop_time.unwrap_or(0.0),
            )
        };
        self.check("fmi3EnterInitializationMode", s)
            .map_err(|e| SubsystemError::Initialization(e.to_string()))?;
        self.mode.set(Mode::Initialization);
        Ok(())
    }

    /// The FMU stays in initialization mode until its first step (or state call), as
    /// `FmuSubsystem` does: the master's initial exchange then reaches it while it still
    /// recomputes its outputs from its inputs.
    fn initialize(&mut self) -> Result<()> {
        if self.mode.get() == Mode::Initialization {
            self.exit_pending.set(true);
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        self.leave_initialization()?;
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, f64::NAN);
        // SAFETY: the instance is alive; the output arguments are writable.
        let s = unsafe {
            (self.api.do_step)(
                self.instance,
                t,
                h,
                self.no_set_prior,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        let step_error = |this: &mut Self, reason: String| {
            this.mode.set(if s == fmi3Status::fmi3Fatal {
                Mode::Fatal
            } else {
                Mode::Failed
            });
            Err(SubsystemError::Step { t, reason })
        };
        match s {
            fmi3Status::fmi3OK | fmi3Status::fmi3Warning => {}
            _ => {
                let reached = if s == fmi3Status::fmi3Discard && last.is_finite() {
                    format!(" after reaching t = {last} s")
                } else {
                    String::new()
                };
                let reason = format!("{}{reached} (h = {h} s)", self.failure("fmi3DoStep", s));
                return step_error(self, reason);
            }
        }
        if event || terminate || early {
            let what = format!(
                "FMU '{}': fmi3DoStep asked for event handling ({event}), termination \
                 ({terminate}) or returned early ({early}), which this master does not support",
                self.instance_name
            );
            return step_error(self, what);
        }
        Ok(())
    }

    fn save_state(&self, out: &mut Vec<u8>) -> Result<()> {
        self.leave_initialization()?;
        if !self.md.co_simulation.can_get_and_set_fmu_state {
            return Err(SubsystemError::Unsupported(format!(
                "FMU '{}' ({}) cannot save its state (canGetAndSetFMUState is not true), so it \
                 cannot be stepped iteratively: use the jacobi or gauss-seidel algorithm",
                self.instance_name, self.md.model_name
            )));
        }
        let mut state = self.saved.replace(std::ptr::null_mut());
        if !state.is_null() {
            // SAFETY: a state this instance returned, held by nobody else.
            let s = unsafe { (self.api.free_fmu_state)(self.instance, &mut state) };
            self.check_ref("fmi3FreeFMUState", s)
                .map_err(|e| SubsystemError::State(e.to_string()))?;
        }
        let mut state: fmi3FMUState = std::ptr::null_mut();
        // SAFETY: a null state asks the FMU for a new one.
        let s = unsafe { (self.api.get_fmu_state)(self.instance, &mut state) };
        self.saved.set(state);
        self.check_ref("fmi3GetFMUState", s)
            .map_err(|e| SubsystemError::State(e.to_string()))?;
        let g = self.generation.get() + 1;
        self.generation.set(g);
        StateWriter::new(out, TICKET_TAG, 1)
            .u64(self.instance as usize as u64)
            .u64(g);
        Ok(())
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        self.leave_initialization()?;
        let mut r = StateReader::new(bytes, TICKET_TAG, 1)?;
        let (owner, g) = (r.u64()?, r.u64()?);
        r.finish()?;
        if owner != self.instance as usize as u64 || g != self.generation.get() {
            return Err(SubsystemError::State(format!(
                "FMU '{}': this importer keeps only the latest saved state of its own instance; \
                 the ticket names another one",
                self.instance_name
            )));
        }
        // SAFETY: the saved state is live and belongs to this instance.
        let s = unsafe { (self.api.set_fmu_state)(self.instance, self.saved.get()) };
        self.check("fmi3SetFMUState", s)
            .map_err(|e| SubsystemError::State(e.to_string()))?;
        self.mode.set(Mode::Stepping);
        Ok(())
    }

    fn reset(&mut self) -> Result<()> {
        self.exit_pending.set(false);
        // SAFETY: the instance is alive.
        let s = unsafe { (self.api.reset)(self.instance) };
        self.check("fmi3Reset", s)
            .map_err(|e| SubsystemError::State(e.to_string()))?;
        self.mode.set(Mode::Instantiated);
        Ok(())
    }
}

impl Drop for Fmu3Subsystem {
    fn drop(&mut self) {
        if self.mode.get() == Mode::Fatal {
            // FMI 3.0 §2.2.3: after fmi3Fatal no function may be called; leak it.
            return;
        }
        // SAFETY: the instance and its saved state are alive until here.
        unsafe {
            let mut state = self.saved.get();
            if !state.is_null() {
                (self.api.free_fmu_state)(self.instance, &mut state);
            }
            if self.mode.get() == Mode::Stepping {
                (self.api.terminate)(self.instance);
            }
            (self.api.free_instance)(self.instance);
        }
    }
}
