//! The FMI 3.0 C types of `types.rs` against the official headers that fmpy ships
//! (`fmpy/c-code/fmi3Functions.h`): `header::c_check()` is compiled with `cc` after the
//! official header, so an alias, enum value, callback or function type that differs from
//! the standard's is a compile error (reference: the FMI 3.0 headers; tolerance: none).

use std::path::{Path, PathBuf};
use std::process::Command;

fn python() -> String {
    if let Ok(p) = std::env::var("CURVEBRIDGE_PYTHON") {
        return p;
    }
    let venv = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../.venv/bin/python");
    if venv.exists() {
        return venv.to_string_lossy().into_owned();
    }
    "python3".into()
}

/// fmpy's directory of the official FMI headers.
fn official_headers() -> PathBuf {
    let py = python();
    let out = Command::new(&py)
        .args([
            "-c",
            "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))",
        ])
        .output()
        .unwrap_or_else(|e| {
            panic!("cannot run {py}: {e} (set CURVEBRIDGE_PYTHON to a python with fmpy)")
        });
    assert!(
        out.status.success(),
        "{py} has no fmpy (set CURVEBRIDGE_PYTHON): {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let dir = PathBuf::from(String::from_utf8(out.stdout).unwrap().trim());
    assert!(
        dir.join("fmi3Functions.h").exists(),
        "no fmi3Functions.h in {}",
        dir.display()
    );
    dir
}

/// Compile `text` after `#include "fmi3Functions.h"`; the compiler's verdict and output.
fn compile(text: &str) -> (bool, String) {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("check.c");
    std::fs::write(
        &file,
        format!("#include \"fmi3Functions.h\"\n{text}\nint main(void) {{ return 0; }}\n"),
    )
    .unwrap();
    let out = Command::new("cc")
        .args(["-std=gnu11", "-Wall", "-Werror", "-fsyntax-only", "-I"])
        .arg(official_headers())
        .arg(&file)
        .output()
        .expect("cannot run cc");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn fmi3_types_match_the_official_headers() {
    let text = curvebridge_fmi3::header::c_check().unwrap();
    assert!(text.contains("fmi3DoStep("), "{text}");
    let (ok, err) = compile(&text);
    assert!(ok, "cc rejected the FMI 3.0 types:\n{err}\n{text}");
}

#[test]
fn a_drifted_type_is_rejected_by_the_c_compiler() {
    // The check has teeth: a float instead of a double, a missing parameter, a wrong enum
    // value and a wrong alias each fail.
    let text = curvebridge_fmi3::header::c_check().unwrap();
    let drifts = [
        (
            "fmi3Status fmi3DoStep(void*, double,",
            "fmi3Status fmi3DoStep(void*, float,",
        ),
        ("size_t, double*, size_t);", "size_t, double*);"),
        ("fmi3Error == 3", "fmi3Error == 2"),
        (
            "fmi3ValueReference, uint32_t)",
            "fmi3ValueReference, int32_t)",
        ),
    ];
    for (from, to) in drifts {
        assert!(text.contains(from), "'{from}' not in the generated text");
        let (ok, _) = compile(&text.replacen(from, to, 1));
        assert!(!ok, "cc accepted the drift '{from}' → '{to}'");
    }
}
