//! An FMU's shared library, opened with libloading (RTLD_LAZY | RTLD_LOCAL on unix, so two
//! FMUs exporting the same `fmi2*` names do not see each other's symbols; LoadLibrary on
//! Windows, where each DLL's exports stay its own), and the FMI 2.0
//! functions the master calls, resolved once through the project's own C types
//! (`curvebridge_fmi2::types`). All 34 common and co-simulation functions must be exported
//! (FMI 2.0.5 §2.1, §4.2); a missing one is an error that names it.

use crate::error::Error;
use curvebridge_fmi2::types::*;
use libloading::Library;
use std::os::raw::c_void;
use std::path::Path;

/// The resolved functions. The library stays loaded as long as this value lives.
pub struct Api {
    pub instantiate: fmi2InstantiateTYPE,
    pub free_instance: fmi2FreeInstanceTYPE,
    pub set_debug_logging: fmi2SetDebugLoggingTYPE,
    pub setup_experiment: fmi2SetupExperimentTYPE,
    pub enter_initialization_mode: fmi2EnterInitializationModeTYPE,
    pub exit_initialization_mode: fmi2ExitInitializationModeTYPE,
    pub terminate: fmi2TerminateTYPE,
    pub reset: fmi2ResetTYPE,
    pub get_real: fmi2GetRealTYPE,
    pub get_integer: fmi2GetIntegerTYPE,
    pub get_boolean: fmi2GetBooleanTYPE,
    pub get_string: fmi2GetStringTYPE,
    pub set_real: fmi2SetRealTYPE,
    pub set_integer: fmi2SetIntegerTYPE,
    pub set_boolean: fmi2SetBooleanTYPE,
    pub set_string: fmi2SetStringTYPE,
    pub get_fmu_state: fmi2GetFMUstateTYPE,
    pub set_fmu_state: fmi2SetFMUstateTYPE,
    pub free_fmu_state: fmi2FreeFMUstateTYPE,
    pub do_step: fmi2DoStepTYPE,
    pub set_real_input_derivatives: fmi2SetRealInputDerivativesTYPE,
    pub get_real_output_derivatives: fmi2GetRealOutputDerivativesTYPE,
    pub get_real_status: fmi2GetRealStatusTYPE,
    pub get_version: fmi2GetVersionTYPE,
    // Last field: dropped (unloaded) after everything above is gone.
    _library: Library,
}

impl Api {
    /// Open `path` and resolve the functions.
    pub fn load(path: &Path) -> crate::Result<Api> {
        // SAFETY: loading a library runs its initialisers; an FMU binary is trusted code
        // by the nature of co-simulation.
        let library = unsafe { Library::new(path) }
            .map_err(|e| Error::Load(format!("cannot load {}: {e}", path.display())))?;
        let missing: Vec<&str> = FMI2_CS_FUNCTIONS
            .iter()
            .copied()
            // SAFETY: only checks that the symbol exists.
            .filter(|name| unsafe { library.get::<*const c_void>(*name) }.is_err())
            .collect();
        if !missing.is_empty() {
            return Err(Error::Load(format!(
                "{} does not export {} of the 34 FMI 2.0 co-simulation functions: {}",
                path.display(),
                missing.len(),
                missing.join(", ")
            )));
        }
        macro_rules! f {
            ($name:literal) => {
                // SAFETY: the symbol exists (checked above) and has the FMI 2.0 signature
                // of the standard's header, which the type names.
                *unsafe { library.get($name) }
                    .map_err(|e| Error::Load(format!("{}: {e}", $name)))?
            };
        }
        Ok(Api {
            instantiate: f!("fmi2Instantiate"),
            free_instance: f!("fmi2FreeInstance"),
            set_debug_logging: f!("fmi2SetDebugLogging"),
            setup_experiment: f!("fmi2SetupExperiment"),
            enter_initialization_mode: f!("fmi2EnterInitializationMode"),
            exit_initialization_mode: f!("fmi2ExitInitializationMode"),
            terminate: f!("fmi2Terminate"),
            reset: f!("fmi2Reset"),
            get_real: f!("fmi2GetReal"),
            get_integer: f!("fmi2GetInteger"),
            get_boolean: f!("fmi2GetBoolean"),
            get_string: f!("fmi2GetString"),
            set_real: f!("fmi2SetReal"),
            set_integer: f!("fmi2SetInteger"),
            set_boolean: f!("fmi2SetBoolean"),
            set_string: f!("fmi2SetString"),
            get_fmu_state: f!("fmi2GetFMUstate"),
            set_fmu_state: f!("fmi2SetFMUstate"),
            free_fmu_state: f!("fmi2FreeFMUstate"),
            do_step: f!("fmi2DoStep"),
            set_real_input_derivatives: f!("fmi2SetRealInputDerivatives"),
            get_real_output_derivatives: f!("fmi2GetRealOutputDerivatives"),
            get_real_status: f!("fmi2GetRealStatus"),
            get_version: f!("fmi2GetVersion"),
            _library: library,
        })
    }
}

/// Load a shared library with RTLD_GLOBAL for the rest of the process, so FMUs that leave
/// symbols to the host (PythonFMU FMUs expect libpython's `Py*` functions to be there) can
/// resolve them. On Windows a DLL's imports name their library, so loading it is enough.
pub fn preload_global(path: &Path) -> crate::Result<()> {
    #[cfg(unix)]
    // SAFETY: as for an FMU binary: the user asked for this library to be loaded.
    let lib = unsafe {
        use libloading::os::unix::{Library as UnixLibrary, RTLD_GLOBAL, RTLD_NOW};
        UnixLibrary::open(Some(path), RTLD_NOW | RTLD_GLOBAL)
    };
    #[cfg(not(unix))]
    // SAFETY: as for an FMU binary: the user asked for this library to be loaded.
    let lib = unsafe { Library::new(path) };
    let lib = lib.map_err(|e| Error::Load(format!("cannot preload {}: {e}", path.display())))?;
    // Kept loaded until the process exits: FMUs may hold on to its symbols.
    std::mem::forget(lib);
    Ok(())
}

/// Whether the running process already has a symbol of this name (e.g. `Py_IsInitialized`).
pub fn process_has_symbol(name: &str) -> bool {
    #[cfg(unix)]
    let this = libloading::os::unix::Library::this();
    // The executable's own exports (a DLL loaded later is not searched).
    #[cfg(windows)]
    let Ok(this) = libloading::os::windows::Library::this() else {
        return false;
    };
    // SAFETY: only looks the symbol up.
    unsafe { this.get::<*const c_void>(name) }.is_ok()
}

/// Display name of a status.
pub fn status_name(s: fmi2Status) -> &'static str {
    match s {
        fmi2Status::fmi2OK => "fmi2OK",
        fmi2Status::fmi2Warning => "fmi2Warning",
        fmi2Status::fmi2Discard => "fmi2Discard",
        fmi2Status::fmi2Error => "fmi2Error",
        fmi2Status::fmi2Fatal => "fmi2Fatal",
        fmi2Status::fmi2Pending => "fmi2Pending",
    }
}
