//! An FMI 2.0 co-simulation FMU as a [`curvebridge_cosim::Subsystem`], so the master
//! algorithms of `curvebridge_cosim::master` drive FMUs exactly as they drive in-process
//! subsystems.
//!
//! Loading: the `.fmu` is unzipped to a temporary directory (removed on drop; an already
//! unpacked FMU directory is used in place), modelDescription.xml is read
//! ([`ModelDescription`]), `binaries/linux64/<modelIdentifier>.so` is opened RTLD_LOCAL
//! ([`Api`]) and instantiated with the C logger shim ([`crate::logger`]) and
//! `calloc`/`free` as memory callbacks.
//!
//! Mapping of the [`Subsystem`] calls (FMI 2.0.5 §4.2.4 calling sequence):
//! `set_*` → `fmi2Set*` (parameters while instantiated, inputs later); `setup` →
//! `fmi2SetupExperiment` + `fmi2EnterInitializationMode`; `initialize` →
//! `fmi2ExitInitializationMode`; `do_step` → `fmi2DoStep`; `save_state` → `fmi2GetFMUstate`
//! (after freeing the previous one) into the one FMU-owned state kept by the importer (the bytes handed to the master are a
//! ticket naming that state, since most FMUs cannot serialise: PythonFMU cannot);
//! `restore_state` → `fmi2SetFMUstate` of that state; `reset` → `fmi2Reset`. Drop frees the
//! saved state, terminates and frees the instance — except after fmi2Fatal, when the
//! standard allows no further call.

use crate::api::{Api, status_name};
use crate::error::Error;
use crate::logger::{LogEnv, curvebridge_fmi2_logger};
use crate::model_description::ModelDescription;
use curvebridge_cosim::state::{StateReader, StateWriter};
use curvebridge_cosim::{Result, Subsystem, SubsystemError, Variable, check_len};
use curvebridge_fmi2::types::*;
use std::cell::Cell;
use std::ffi::{CStr, CString};
use std::os::raw::c_void;
use std::path::{Path, PathBuf};

unsafe extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

/// Options for loading an FMU.
#[derive(Debug, Clone, Default)]
pub struct LoadOptions {
    /// Turn the FMU's debug logging on and print its informational messages.
    pub debug_logging: bool,
}

/// Where the calling sequence is (FMI 2.0.5 §4.2.4), as far as drop needs to know.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Instantiated,
    Initialization,
    StepComplete,
    Failed,
    Fatal,
}

/// A loaded and instantiated FMI 2.0 co-simulation FMU.
pub struct FmuSubsystem {
    instance_name: String,
    md: ModelDescription,
    component: fmi2Component,
    mode: Cell<Mode>,
    /// Passed to fmi2DoStep: true when no state restore will follow (non-iterative runs).
    no_set_prior: bool,
    /// `initialize` was called; `fmi2ExitInitializationMode` follows at the first step.
    exit_pending: Cell<bool>,
    saved: Cell<fmi2FMUstate>,
    generation: Cell<u64>,
    /// Made by PythonFMU (its saved states are not overwritten in place, see save_state).
    python_fmu: bool,
    /// The order array of the derivative calls (one order per call).
    orders: std::cell::RefCell<Vec<fmi2Integer>>,
    // Drop order matters: the instance is freed in Drop, then these go.
    _callbacks: Box<fmi2CallbackFunctions>,
    log: Box<LogEnv>,
    api: Api,
    _unpacked: Option<tempfile::TempDir>,
    dir: PathBuf,
}

// SAFETY: the raw pointers are owned by this value alone; FMI 2.0 allows an instance to be
// used from another thread as long as calls are not concurrent, which &mut / !Sync ensure.
unsafe impl Send for FmuSubsystem {}

impl FmuSubsystem {
    /// Unzip (or use the unpacked directory), read, load and instantiate an FMU.
    pub fn load(path: &Path, instance_name: &str, options: &LoadOptions) -> crate::Result<Self> {
        let (unpacked, dir) = crate::archive::unpack(path, "curvebridge-fmu-")?;
        let md_path = dir.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&md_path).map_err(|e| {
            Error::Load(format!(
                "{}: cannot read modelDescription.xml: {e}",
                path.display()
            ))
        })?;
        let md = ModelDescription::parse(&xml, &path.display().to_string())?;
        let id = &md.co_simulation.model_identifier;
        let binary = dir
            .join("binaries")
            .join("linux64")
            .join(format!("{id}.so"));
        if !binary.is_file() {
            return Err(Error::Load(format!(
                "{}: no binary for this platform (expected binaries/linux64/{id}.so)",
                path.display()
            )));
        }
        let python_fmu = md
            .generation_tool
            .as_deref()
            .is_some_and(|t| t.starts_with("PythonFMU"));
        if python_fmu {
            crate::python::ensure_libpython()
                .map_err(|e| Error::Load(format!("{}: {e}", path.display())))?;
        }
        let api =
            Api::load(&binary).map_err(|e| Error::Load(format!("{}: {e}", path.display())))?;
        let log = LogEnv::new(options.debug_logging);
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(curvebridge_fmi2_logger),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: &*log as *const LogEnv as *mut c_void,
        });
        let c_name = CString::new(instance_name).map_err(|_| {
            Error::Load(format!(
                "instance name '{instance_name}' contains a NUL byte"
            ))
        })?;
        let c_guid = CString::new(md.guid.clone())
            .map_err(|_| Error::Load(format!("{}: guid contains a NUL byte", path.display())))?;
        let c_uri = CString::new(curvebridge_fmi2::uri::file_uri(&dir.join("resources")))
            .map_err(|_| Error::Load(format!("{}: path contains a NUL byte", dir.display())))?;
        let flag = |b: bool| if b { fmi2True } else { fmi2False };
        // SAFETY: arguments are valid NUL-terminated strings and a callback struct that
        // outlives the instance.
        let component = unsafe {
            (api.instantiate)(
                c_name.as_ptr(),
                fmi2Type::fmi2CoSimulation,
                c_guid.as_ptr(),
                c_uri.as_ptr(),
                &*callbacks,
                fmi2False,
                flag(options.debug_logging),
            )
        };
        if component.is_null() {
            let said = log.take_messages();
            return Err(Error::Load(format!(
                "{}: fmi2Instantiate of '{instance_name}' failed{}",
                path.display(),
                if said.is_empty() {
                    String::new()
                } else {
                    format!(" (FMU said: {said})")
                }
            )));
        }
        Ok(FmuSubsystem {
            instance_name: instance_name.to_string(),
            md,
            component,
            mode: Cell::new(Mode::Instantiated),
            exit_pending: Cell::new(false),
            no_set_prior: false,
            saved: Cell::new(std::ptr::null_mut()),
            generation: Cell::new(0),
            orders: Default::default(),
            python_fmu,
            _callbacks: callbacks,
            log,
            api,
            _unpacked: unpacked,
            dir,
        })
    }

    /// The FMU's model description.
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

    /// The FMI version string the binary reports (`fmi2GetVersion`).
    pub fn binary_version(&self) -> String {
        // SAFETY: returns a static NUL-terminated string.
        let p = unsafe { (self.api.get_version)() };
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    }

    /// Promise the FMU that no earlier state will be restored (`noSetFMUStatePriorToCurrentPoint`
    /// of fmi2DoStep); set it for Jacobi / Gauss–Seidel runs.
    pub fn set_no_rollback(&mut self, promise: bool) {
        self.no_set_prior = promise;
    }

    /// `fmi2ExitInitializationMode` if `initialize` deferred it (see there).
    fn leave_initialization(&self) -> Result<()> {
        if !self.exit_pending.replace(false) {
            return Ok(());
        }
        // SAFETY: the instance is alive and in initialization mode.
        let s = unsafe { (self.api.exit_initialization_mode)(self.component) };
        if let Err(e) = self.check_ref("fmi2ExitInitializationMode", s) {
            self.mode.set(if s == fmi2Status::fmi2Fatal {
                Mode::Fatal
            } else {
                Mode::Failed
            });
            return Err(SubsystemError::Initialization(e.to_string()));
        }
        self.mode.set(Mode::StepComplete);
        Ok(())
    }

    /// Turn an FMI status into a result; warnings pass (the logger printed them).
    fn check(&mut self, function: &str, status: fmi2Status) -> crate::Result<()> {
        match status {
            fmi2Status::fmi2OK | fmi2Status::fmi2Warning => Ok(()),
            s => {
                self.mode.set(if s == fmi2Status::fmi2Fatal {
                    Mode::Fatal
                } else {
                    Mode::Failed
                });
                Err(self.failure(function, s))
            }
        }
    }

    fn check_ref(&self, function: &str, status: fmi2Status) -> crate::Result<()> {
        match status {
            fmi2Status::fmi2OK | fmi2Status::fmi2Warning => Ok(()),
            s => Err(self.failure(function, s)),
        }
    }

    fn failure(&self, function: &str, s: fmi2Status) -> Error {
        Error::Call {
            instance: self.instance_name.clone(),
            model: self.md.model_name.clone(),
            function: function.to_string(),
            status: status_name(s),
            log: self.log.take_messages(),
        }
    }

    /// `n` copies of `order` for a derivative call (kept between calls).
    fn order_array(&self, n: usize, order: u32) -> std::cell::RefMut<'_, Vec<fmi2Integer>> {
        let mut o = self.orders.borrow_mut();
        o.clear();
        o.resize(n, order as fmi2Integer);
        o
    }

    fn invalid(&self, reason: Error) -> SubsystemError {
        SubsystemError::InvalidValue {
            name: self.instance_name.clone(),
            reason: reason.to_string(),
        }
    }
}

const TICKET_TAG: [u8; 4] = *b"FMUS";

impl Subsystem for FmuSubsystem {
    fn model_name(&self) -> &str {
        &self.instance_name
    }

    fn variables(&self) -> &[Variable] {
        &self.md.variables
    }

    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        check_len("set_real", vr.len(), values.len())?;
        // SAFETY: slices of equal length; the instance is alive.
        let s =
            unsafe { (self.api.set_real)(self.component, vr.as_ptr(), vr.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s).map_err(|e| self.invalid(e))
    }

    fn get_real(&self, vr: &[u32], values: &mut [f64]) -> Result<()> {
        check_len("get_real", vr.len(), values.len())?;
        let s = unsafe {
            (self.api.get_real)(self.component, vr.as_ptr(), vr.len(), values.as_mut_ptr())
        };
        self.check_ref("fmi2GetReal", s)
            .map_err(|e| self.invalid(e))
    }

    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        check_len("set_integer", vr.len(), values.len())?;
        let s = unsafe {
            (self.api.set_integer)(self.component, vr.as_ptr(), vr.len(), values.as_ptr())
        };
        self.check("fmi2SetInteger", s).map_err(|e| self.invalid(e))
    }

    fn get_integer(&self, vr: &[u32], values: &mut [i32]) -> Result<()> {
        check_len("get_integer", vr.len(), values.len())?;
        let s = unsafe {
            (self.api.get_integer)(self.component, vr.as_ptr(), vr.len(), values.as_mut_ptr())
        };
        self.check_ref("fmi2GetInteger", s)
            .map_err(|e| self.invalid(e))
    }

    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
        check_len("set_boolean", vr.len(), values.len())?;
        let v: Vec<fmi2Boolean> = values.iter().map(|&b| b as fmi2Boolean).collect();
        let s =
            unsafe { (self.api.set_boolean)(self.component, vr.as_ptr(), vr.len(), v.as_ptr()) };
        self.check("fmi2SetBoolean", s).map_err(|e| self.invalid(e))
    }

    fn get_boolean(&self, vr: &[u32], values: &mut [bool]) -> Result<()> {
        check_len("get_boolean", vr.len(), values.len())?;
        let mut v = vec![0 as fmi2Boolean; vr.len()];
        let s = unsafe {
            (self.api.get_boolean)(self.component, vr.as_ptr(), vr.len(), v.as_mut_ptr())
        };
        self.check_ref("fmi2GetBoolean", s)
            .map_err(|e| self.invalid(e))?;
        for (o, x) in values.iter_mut().zip(v) {
            *o = x != 0;
        }
        Ok(())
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
        let ptrs: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        let s =
            unsafe { (self.api.set_string)(self.component, vr.as_ptr(), vr.len(), ptrs.as_ptr()) };
        self.check("fmi2SetString", s).map_err(|e| self.invalid(e))
    }

    fn get_string(&self, vr: &[u32], values: &mut [String]) -> Result<()> {
        check_len("get_string", vr.len(), values.len())?;
        let mut ptrs: Vec<fmi2String> = vec![std::ptr::null(); vr.len()];
        let s = unsafe {
            (self.api.get_string)(self.component, vr.as_ptr(), vr.len(), ptrs.as_mut_ptr())
        };
        self.check_ref("fmi2GetString", s)
            .map_err(|e| self.invalid(e))?;
        for (o, p) in values.iter_mut().zip(ptrs) {
            *o = if p.is_null() {
                String::new()
            } else {
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            };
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
        let orders = self.order_array(vr.len(), order);
        // SAFETY: three arrays of vr.len() elements; the instance is alive.
        let s = unsafe {
            (self.api.set_real_input_derivatives)(
                self.component,
                vr.as_ptr(),
                vr.len(),
                orders.as_ptr(),
                values.as_ptr(),
            )
        };
        drop(orders);
        self.check("fmi2SetRealInputDerivatives", s)
            .map_err(|e| self.invalid(e))
    }

    fn get_real_output_derivatives(
        &self,
        vr: &[u32],
        order: u32,
        values: &mut [f64],
    ) -> Result<()> {
        check_len("get_real_output_derivatives", vr.len(), values.len())?;
        if order > self.max_output_derivative_order() {
            return Err(SubsystemError::Unsupported(format!(
                "FMU '{}' provides output derivatives up to order {} (maxOutputDerivativeOrder), not {order}",
                self.instance_name,
                self.max_output_derivative_order()
            )));
        }
        let orders = self.order_array(vr.len(), order);
        // SAFETY: as above, `values` writable.
        let s = unsafe {
            (self.api.get_real_output_derivatives)(
                self.component,
                vr.as_ptr(),
                vr.len(),
                orders.as_ptr(),
                values.as_mut_ptr(),
            )
        };
        drop(orders);
        self.check_ref("fmi2GetRealOutputDerivatives", s)
            .map_err(|e| self.invalid(e))
    }

    fn setup(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<()> {
        let init = |e: Error| SubsystemError::Initialization(e.to_string());
        let s = unsafe {
            (self.api.setup_experiment)(
                self.component,
                fmi2False,
                0.0,
                start_time,
                if stop_time.is_some() {
                    fmi2True
                } else {
                    fmi2False
                },
                stop_time.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s).map_err(init)?;
        let s = unsafe { (self.api.enter_initialization_mode)(self.component) };
        self.check("fmi2EnterInitializationMode", s).map_err(init)?;
        self.mode.set(Mode::Initialization);
        Ok(())
    }

    /// The FMU stays in initialization mode until its first step (or state call): the
    /// master's initial exchange then reaches it while it still recomputes its outputs
    /// from the inputs it is given (FMI 2.0.5 §3.2.3, §4.2.4), so the first step of every
    /// unit starts from outputs consistent with the others' (the rails under the train's
    /// initial chainages, not under default ones).
    fn initialize(&mut self) -> Result<()> {
        if self.mode.get() == Mode::Initialization {
            self.exit_pending.set(true);
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        self.leave_initialization()?;
        let flag = if self.no_set_prior {
            fmi2True
        } else {
            fmi2False
        };
        let s = unsafe { (self.api.do_step)(self.component, t, h, flag) };
        match s {
            fmi2Status::fmi2OK | fmi2Status::fmi2Warning => Ok(()),
            fmi2Status::fmi2Discard => {
                let mut last = f64::NAN;
                let q = unsafe {
                    (self.api.get_real_status)(
                        self.component,
                        fmi2StatusKind::fmi2LastSuccessfulTime,
                        &mut last,
                    )
                };
                let reached = if q == fmi2Status::fmi2OK {
                    format!(" after reaching t = {last} s")
                } else {
                    String::new()
                };
                self.mode.set(Mode::Failed);
                Err(SubsystemError::Step {
                    t,
                    reason: format!("{}{reached} (h = {h} s)", self.failure("fmi2DoStep", s)),
                })
            }
            s => {
                let reason = format!("{} (h = {h} s)", self.failure("fmi2DoStep", s));
                self.mode.set(if s == fmi2Status::fmi2Fatal {
                    Mode::Fatal
                } else {
                    Mode::Failed
                });
                Err(SubsystemError::Step { t, reason })
            }
        }
    }

    fn save_state(&self, out: &mut Vec<u8>) -> Result<()> {
        self.leave_initialization()?;
        if !self.md.co_simulation.can_get_and_set_fmu_state {
            return Err(SubsystemError::Unsupported(format!(
                "FMU '{}' ({}) cannot save its state (canGetAndSetFMUstate is not true in its \
                 modelDescription.xml), so it cannot be stepped iteratively: use the jacobi or \
                 gauss-seidel algorithm",
                self.instance_name, self.md.model_name
            )));
        }
        // PythonFMU FMUs: free the previous state and take a new one, rather than let the
        // FMU overwrite it in place (which the standard allows): PythonFMU 0.7 leaks the
        // old state when handed a non-null one (measured: ~500 B per step).
        let mut state = self.saved.replace(std::ptr::null_mut());
        if !state.is_null() && !self.python_fmu {
            // Other FMUs overwrite the state in place (FMI 2.0.5 §2.1.8), reusing it.
            // SAFETY: `state` is a state this instance returned and nobody else holds.
            let s = unsafe { (self.api.get_fmu_state)(self.component, &mut state) };
            self.saved.set(state);
            self.check_ref("fmi2GetFMUstate", s)
                .map_err(|e| SubsystemError::State(e.to_string()))?;
            let g = self.generation.get() + 1;
            self.generation.set(g);
            StateWriter::new(out, TICKET_TAG, 1)
                .u64(self.component as usize as u64)
                .u64(g);
            return Ok(());
        }
        if !state.is_null() {
            // SAFETY: `state` is a state this instance returned and nobody else holds.
            let s = unsafe { (self.api.free_fmu_state)(self.component, &mut state) };
            self.check_ref("fmi2FreeFMUstate", s)
                .map_err(|e| SubsystemError::State(e.to_string()))?;
        }
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: a null `state` asks the FMU to allocate a new one.
        let s = unsafe { (self.api.get_fmu_state)(self.component, &mut state) };
        self.saved.set(state);
        self.check_ref("fmi2GetFMUstate", s)
            .map_err(|e| SubsystemError::State(e.to_string()))?;
        let g = self.generation.get() + 1;
        self.generation.set(g);
        StateWriter::new(out, TICKET_TAG, 1)
            .u64(self.component as usize as u64)
            .u64(g);
        Ok(())
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        self.leave_initialization()?;
        let mut r = StateReader::new(bytes, TICKET_TAG, 1)?;
        let (owner, g) = (r.u64()?, r.u64()?);
        r.finish()?;
        if owner != self.component as usize as u64 || g != self.generation.get() {
            return Err(SubsystemError::State(format!(
                "FMU '{}': this importer keeps only the latest saved state of its own instance; \
                 the ticket names another one",
                self.instance_name
            )));
        }
        let s = unsafe { (self.api.set_fmu_state)(self.component, self.saved.get()) };
        self.check("fmi2SetFMUstate", s)
            .map_err(|e| SubsystemError::State(e.to_string()))?;
        self.mode.set(Mode::StepComplete);
        Ok(())
    }

    fn reset(&mut self) -> Result<()> {
        let s = unsafe { (self.api.reset)(self.component) };
        self.check("fmi2Reset", s)
            .map_err(|e| SubsystemError::State(e.to_string()))?;
        self.mode.set(Mode::Instantiated);
        Ok(())
    }
}

impl Drop for FmuSubsystem {
    fn drop(&mut self) {
        if self.mode.get() == Mode::Fatal {
            // FMI 2.0.5 §2.1.3: after fmi2Fatal no function may be called; leak it.
            return;
        }
        unsafe {
            let mut state = self.saved.get();
            if !state.is_null() {
                (self.api.free_fmu_state)(self.component, &mut state);
            }
            if self.mode.get() == Mode::StepComplete {
                (self.api.terminate)(self.component);
            }
            (self.api.free_instance)(self.component);
        }
    }
}
