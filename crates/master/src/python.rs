//! FMUs exported by PythonFMU run Python inside the host process: their binary leaves the
//! `Py*` functions unresolved and expects the host to have libpython loaded (as FMPy, a
//! Python program, has). A native master must load libpython with RTLD_GLOBAL before such
//! an FMU. Which one: env `CURVEBRIDGE_LIBPYTHON` (a path), else the libpython of the
//! interpreter named by env `CURVEBRIDGE_PYTHON` (default `python3` on PATH), asked through
//! `sysconfig`. The FMU's embedded interpreter then imports the Python files shipped in its
//! resources/ directory.

use crate::api::{preload_global, process_has_symbol};
use crate::error::Error;
use std::path::PathBuf;

/// Make sure libpython's symbols are visible to FMUs loaded after this call.
pub fn ensure_libpython() -> crate::Result<()> {
    if process_has_symbol("Py_IsInitialized") {
        return Ok(());
    }
    let lib = match std::env::var_os("CURVEBRIDGE_LIBPYTHON") {
        Some(p) => PathBuf::from(p),
        None => find_libpython()?,
    };
    preload_global(&lib).map_err(|e| {
        Error::Load(format!(
            "this PythonFMU FMU needs libpython loaded in the host: {e} (set CURVEBRIDGE_LIBPYTHON)"
        ))
    })
}

fn find_libpython() -> crate::Result<PathBuf> {
    let python = std::env::var("CURVEBRIDGE_PYTHON").unwrap_or_else(|_| "python3".to_string());
    // The shared library of the interpreter: LDLIBRARY (may be a static .a when Python
    // was built without --enable-shared), else INSTSONAME, in LIBDIR.
    let script = "import os, sysconfig as s\n\
                  d = s.get_config_var('LIBDIR') or ''\n\
                  c = [s.get_config_var(k) or '' for k in ('LDLIBRARY', 'INSTSONAME')]\n\
                  c = [os.path.join(d, n) for n in c if '.so' in n]\n\
                  print(next((p for p in c if os.path.isfile(p)), ''))";
    let out = std::process::Command::new(&python)
        .args(["-c", script])
        .output()
        .map_err(|e| {
            Error::Load(format!(
                "this PythonFMU FMU needs libpython; running '{python}' to find it failed: {e} \
                 (set CURVEBRIDGE_LIBPYTHON to the path of libpython3.x.so)"
            ))
        })?;
    let path = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    if !out.status.success() || !path.is_file() {
        return Err(Error::Load(format!(
            "this PythonFMU FMU needs a shared libpython, and '{python}' reports none \
             (got '{}'); set CURVEBRIDGE_LIBPYTHON to the path of libpython3.x.so",
            path.display()
        )));
    }
    Ok(path)
}
