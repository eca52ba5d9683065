//! FMI 3.0 FMU packaging (FMI 3.0 §2.5): the FMI 2.0 layer's zip writer with the FMI 3.0
//! layout — `modelDescription.xml`, `binaries/x86_64-linux/<modelIdentifier>.so` and
//! `binaries/x86_64-windows/<modelIdentifier>.dll`, `resources/`,
//! `documentation/index.html`, `model.png` — and a check that this platform's binary
//! instantiates with the generated instantiation token before the FMU is written.

use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use curvebridge_fmi2::package::{Extras, Platform, PlatformBinary, Version, pack};
use curvebridge_fmi2::{Constructor, Error, Result};

use crate::types::*;

/// FMI 3.0 platform tuple of this build (`binaries/<tuple>/`).
pub const PLATFORM: &str = if cfg!(windows) {
    "x86_64-windows"
} else {
    "x86_64-linux"
};

/// A packaged FMI 3.0 FMU.
#[derive(Debug, Clone)]
pub struct Packed {
    pub path: PathBuf,
    pub model_description: crate::ModelDescription,
}

/// Build one FMI 3.0 FMU: write `resources` into a scratch directory, build the model
/// from it with the FMU's own constructor (so the XML and token are those the binary
/// computes at instantiation), generate modelDescription.xml and the documentation, check
/// that `binary_path` instantiates with them, and zip everything into
/// `out_dir/<modelIdentifier>.fmu`.
pub fn build_fmu(
    out_dir: &Path,
    construct: Constructor,
    resources: Vec<(String, Vec<u8>)>,
    binary_path: &Path,
    about_html: &str,
) -> Result<Packed> {
    let binaries = [PlatformBinary {
        platform: Platform::HOST,
        path: binary_path.to_path_buf(),
    }];
    build_fmu_with(
        out_dir,
        construct,
        resources,
        &Extras {
            binaries: &binaries,
            about_html,
            icon: None,
        },
    )
}

/// [`build_fmu`] with binaries for several platforms and an icon.
pub fn build_fmu_with(
    out_dir: &Path,
    construct: Constructor,
    resources: Vec<(String, Vec<u8>)>,
    extras: &Extras<'_>,
) -> Result<Packed> {
    let fmi3 = Version {
        scratch_prefix: "curvebridge-fmu3",
        platform_dir: Platform::fmi3_dir,
        check: check_binary,
    };
    let about_html = extras.about_html;
    let (path, model_description) = pack(&fmi3, out_dir, construct, resources, extras, |m| {
        let md = crate::model_description::generate(&m.info, m.subsystem.as_ref())?;
        let doc =
            crate::documentation::index_html(&m.info, m.subsystem.as_ref(), &md.token, about_html)?;
        Ok(((md.xml.clone(), md.token.clone(), doc), md))
    })?;
    Ok(Packed {
        path,
        model_description,
    })
}

/// A logger for Rust hosts: appends each message to the `Mutex<Vec<String>>` the
/// environment points to.
///
/// # Safety
/// `env` must be NULL or point to a live `Mutex<Vec<String>>`; the strings NULL or
/// NUL-terminated.
pub unsafe extern "C" fn collect_messages(
    env: fmi3InstanceEnvironment,
    _status: fmi3Status,
    _category: fmi3String,
    message: fmi3String,
) {
    if env.is_null() || message.is_null() {
        return;
    }
    // SAFETY: per the function contract.
    let (log, text) = unsafe {
        (
            &*(env as *const Mutex<Vec<String>>),
            CStr::from_ptr(message),
        )
    };
    if let Ok(mut l) = log.lock() {
        l.push(text.to_string_lossy().into_owned());
    }
}

/// Load a built FMI 3.0 binary and instantiate it once with `token` and `resources`:
/// catches a stale binary before it is shipped. The logged reason is returned.
pub fn check_binary(binary: &Path, token: &str, resources: &Path) -> Result<()> {
    let messages: Mutex<Vec<String>> = Mutex::new(Vec::new());
    let fail = |problem: String| Error::Binary {
        path: binary.to_path_buf(),
        problem,
    };
    // SAFETY: loading an FMU binary runs no initialisers beyond Rust's std.
    let lib = unsafe { libloading::Library::new(binary) }.map_err(|e| fail(e.to_string()))?;
    // SAFETY: the symbols have the FMI 3.0 types (checked by the header test).
    unsafe {
        let inst: libloading::Symbol<fmi3InstantiateCoSimulationTYPE> = lib
            .get(b"fmi3InstantiateCoSimulation\0")
            .map_err(|e| fail(e.to_string()))?;
        let free: libloading::Symbol<fmi3FreeInstanceTYPE> = lib
            .get(b"fmi3FreeInstance\0")
            .map_err(|e| fail(e.to_string()))?;
        let t = CString::new(token).map_err(|e| fail(e.to_string()))?;
        let dir = CString::new(resource_path(resources)).map_err(|e| fail(e.to_string()))?;
        let c = inst(
            c"check".as_ptr(),
            t.as_ptr(),
            dir.as_ptr(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            &messages as *const _ as *mut std::ffi::c_void,
            Some(collect_messages),
            None,
        );
        if c.is_null() {
            let why = messages.lock().map(|m| m.join("; ")).unwrap_or_default();
            return Err(fail(format!(
                "the built binary refuses this model description ({why}); rebuild it with \
                 `cargo build --release --workspace`"
            )));
        }
        free(c);
    }
    Ok(())
}

/// The `resourcePath` argument of FMI 3.0: an absolute path with a trailing separator
/// (§2.3.1; not a URI as in FMI 2.0).
pub fn resource_path(dir: &Path) -> String {
    let abs = std::path::absolute(dir).unwrap_or_else(|_| dir.to_path_buf());
    let mut s = abs.to_string_lossy().into_owned();
    if !s.ends_with(std::path::MAIN_SEPARATOR) {
        s.push(std::path::MAIN_SEPARATOR);
    }
    s
}
