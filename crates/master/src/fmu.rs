//! An FMI 2.0 co-simulation FMU as a [`curvebridge_cosim::Subsystem`]: the FMI 2.0
//! [`Binding`] of the importer's version-neutral core ([`crate::instance`]), so the master
//! algorithms of `curvebridge_cosim::master` drive FMUs exactly as they drive in-process
//! subsystems.
//!
//! Loading: the `.fmu` is unzipped to a temporary directory (removed on drop; an already
//! unpacked FMU directory is used in place), modelDescription.xml is read
//! ([`ModelDescription`]), `binaries/linux64/<modelIdentifier>.so` (`win64/….dll` on
//! Windows) is opened RTLD_LOCAL
//! ([`Api`]) and instantiated with the C logger shim ([`crate::logger`]) and
//! `calloc`/`free` as memory callbacks.
//!
//! Mapping of the [`Subsystem`](curvebridge_cosim::Subsystem) calls (FMI 2.0.5 §4.2.4
//! calling sequence): `set_*` → `fmi2Set*` (parameters while instantiated, inputs later);
//! `setup` → `fmi2SetupExperiment` + `fmi2EnterInitializationMode`; `initialize` →
//! `fmi2ExitInitializationMode` (deferred to the first step); `do_step` → `fmi2DoStep`
//! (`fmi2GetRealStatus(fmi2LastSuccessfulTime)` after a discard); `save_state` →
//! `fmi2GetFMUstate` into the one FMU-owned state kept by the importer (overwritten in
//! place, FMI 2.0.5 §2.1.8, except for PythonFMU FMUs); `restore_state` →
//! `fmi2SetFMUstate`; `reset` → `fmi2Reset`. Drop frees the saved state, terminates and
//! frees the instance — except after fmi2Fatal, when the standard allows no further call.

use crate::api::{Api, status_name};
use crate::error::Error;
use crate::instance::{
    Binding, Call, FmuInstance, Outcome, StepCall, array_calls, binary_path, c_string,
    common_calls, instantiation_failed,
};
use crate::logger::{LogEnv, curvebridge_fmi2_logger};
use crate::model_description::ModelDescription;
use curvebridge_fmi2::types::*;
use std::cell::RefCell;
use std::ffi::{CString, c_char};
use std::os::raw::c_void;
use std::path::Path;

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

/// A loaded and instantiated FMI 2.0 co-simulation FMU.
pub type FmuSubsystem = FmuInstance<Fmi2>;

/// The FMI 2.0 calls on one instance: the resolved functions and the component.
pub struct Fmi2 {
    component: fmi2Component,
    /// Made by PythonFMU (its saved states are not overwritten in place, see
    /// [`Binding::overwrites_state`]).
    python_fmu: bool,
    /// The order array of the derivative calls (one order per call).
    orders: RefCell<Vec<fmi2Integer>>,
    // Drop order: the instance is freed by FmuInstance's Drop, then these go.
    _callbacks: Box<fmi2CallbackFunctions>,
    api: Api,
}

fn call(function: &'static str, s: fmi2Status) -> Call {
    let outcome = match s {
        fmi2Status::fmi2OK | fmi2Status::fmi2Warning => Outcome::Passed,
        fmi2Status::fmi2Discard => Outcome::Discard,
        fmi2Status::fmi2Fatal => Outcome::Fatal,
        fmi2Status::fmi2Error | fmi2Status::fmi2Pending => Outcome::Error,
    };
    Call {
        function,
        outcome,
        status: status_name(s),
    }
}

fn flag(b: bool) -> fmi2Boolean {
    if b { fmi2True } else { fmi2False }
}

impl FmuSubsystem {
    /// Unzip (or use the unpacked directory), read, load and instantiate an FMU.
    pub fn load(path: &Path, instance_name: &str, options: &LoadOptions) -> crate::Result<Self> {
        let md = ModelDescription::from_fmu(path)?;
        if !md.fmi_version.starts_with("2.") {
            return Err(Error::ModelDescription(format!(
                "{}: fmiVersion is '{}', only FMI 2.0 is supported",
                path.display(),
                md.fmi_version
            )));
        }
        Self::load_described(path, md, instance_name, options)
    }

    /// [`FmuSubsystem::load`] of an FMU whose model description `md` was read already.
    pub fn load_described(
        path: &Path,
        md: ModelDescription,
        instance_name: &str,
        options: &LoadOptions,
    ) -> crate::Result<Self> {
        let (unpacked, dir) = crate::archive::unpack(path, "curvebridge-fmu-")?;
        let id = &md.co_simulation.model_identifier;
        let platform = curvebridge_fmi2::package::Platform::HOST.fmi2_dir();
        let binary = binary_path(path, &dir, platform, id)?;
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
        let c_guid = c_string(path, "guid", &md.guid)?;
        let c_uri = c_string(
            &dir,
            "path",
            &curvebridge_fmi2::uri::file_uri(&dir.join("resources")),
        )?;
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
            return Err(instantiation_failed(
                path,
                "fmi2Instantiate",
                instance_name,
                &log,
            ));
        }
        let binding = Fmi2 {
            component,
            python_fmu,
            orders: Default::default(),
            _callbacks: callbacks,
            api,
        };
        Ok(Self::new(instance_name, md, binding, log, unpacked, dir))
    }
}

impl Fmi2 {
    /// `n` copies of `order` for a derivative call (kept between calls).
    fn order_array(&self, n: usize, order: u32) -> std::cell::RefMut<'_, Vec<fmi2Integer>> {
        let mut o = self.orders.borrow_mut();
        o.clear();
        o.resize(n, order as fmi2Integer);
        o
    }
}

// SAFETY (every call below): the component is alive until `free_instance`, which the core
// calls last; array arguments have the lengths the core checked.
impl Binding for Fmi2 {
    common_calls!(component, "fmi2", "FMUstate", b"FMUS");

    array_calls! { fmi2 component:
        set_real(&[f64]) => set_real, "fmi2SetReal", as_ptr;
        get_real(&mut [f64]) => get_real, "fmi2GetReal", as_mut_ptr;
        set_integer(&[i32]) => set_integer, "fmi2SetInteger", as_ptr;
        get_integer(&mut [i32]) => get_integer, "fmi2GetInteger", as_mut_ptr;
    }

    fn set_boolean(&self, vr: &[u32], v: &[bool]) -> Call {
        let b: Vec<fmi2Boolean> = v.iter().map(|&x| x as fmi2Boolean).collect();
        let f = self.api.set_boolean;
        call("fmi2SetBoolean", unsafe {
            f(self.component, vr.as_ptr(), vr.len(), b.as_ptr())
        })
    }

    fn get_boolean(&self, vr: &[u32], v: &mut [bool]) -> Call {
        let mut b = vec![0 as fmi2Boolean; vr.len()];
        let f = self.api.get_boolean;
        let c = call("fmi2GetBoolean", unsafe {
            f(self.component, vr.as_ptr(), vr.len(), b.as_mut_ptr())
        });
        for (o, x) in v.iter_mut().zip(b) {
            *o = x != 0;
        }
        c
    }

    array_calls! { fmi2 component:
        set_string(&[*const c_char]) => set_string, "fmi2SetString", as_ptr;
        get_string(&mut [*const c_char]) => get_string, "fmi2GetString", as_mut_ptr;
    }

    fn set_input_derivatives(&self, vr: &[u32], order: u32, v: &[f64]) -> Call {
        let orders = self.order_array(vr.len(), order);
        let f = self.api.set_real_input_derivatives;
        let s = unsafe {
            f(
                self.component,
                vr.as_ptr(),
                vr.len(),
                orders.as_ptr(),
                v.as_ptr(),
            )
        };
        call("fmi2SetRealInputDerivatives", s)
    }

    fn get_output_derivatives(&self, vr: &[u32], order: u32, v: &mut [f64]) -> Call {
        let orders = self.order_array(vr.len(), order);
        let f = self.api.get_real_output_derivatives;
        let s = unsafe {
            f(
                self.component,
                vr.as_ptr(),
                vr.len(),
                orders.as_ptr(),
                v.as_mut_ptr(),
            )
        };
        call("fmi2GetRealOutputDerivatives", s)
    }

    fn setup(&self, start_time: f64, stop_time: Option<f64>) -> Call {
        let f = self.api.setup_experiment;
        let stop = (flag(stop_time.is_some()), stop_time.unwrap_or(0.0));
        let c = call("fmi2SetupExperiment", unsafe {
            f(self.component, fmi2False, 0.0, start_time, stop.0, stop.1)
        });
        if c.outcome != Outcome::Passed {
            return c;
        }
        let f = self.api.enter_initialization_mode;
        call("fmi2EnterInitializationMode", unsafe { f(self.component) })
    }

    fn do_step(&self, t: f64, h: f64, no_set_prior: bool) -> StepCall {
        let f = self.api.do_step;
        let s = unsafe { f(self.component, t, h, flag(no_set_prior)) };
        let mut reached = None;
        if s == fmi2Status::fmi2Discard {
            let mut last = f64::NAN;
            let q = self.api.get_real_status;
            let kind = fmi2StatusKind::fmi2LastSuccessfulTime;
            if unsafe { q(self.component, kind, &mut last) } == fmi2Status::fmi2OK {
                reached = Some(last);
            }
        }
        StepCall {
            call: call("fmi2DoStep", s),
            reached,
            refused: None,
        }
    }

    /// FMUs overwrite a state in place (FMI 2.0.5 §2.1.8), except PythonFMU ones: PythonFMU
    /// 0.7 leaks the old state when handed a non-null one (measured: ~500 B per step), so
    /// theirs is freed and a new one taken.
    fn overwrites_state(&self) -> bool {
        !self.python_fmu
    }
}
