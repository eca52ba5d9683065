//! The C header of the exports (generated from `types.rs`) is up to date and compiles with
//! `cc` together with the official FMI 2.0 headers that fmpy ships, so any drift between
//! the Rust signatures and the standard fails here. Set CURVEBRIDGE_BLESS=1 to rewrite
//! `include/curvebridge_fmi2.h` after a deliberate change.

use std::path::{Path, PathBuf};
use std::process::Command;

fn python() -> String {
    if let Ok(p) = std::env::var("CURVEBRIDGE_PYTHON") {
        return p;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let venv = root.join(".venv/bin/python");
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
        dir.join("fmi2Functions.h").exists(),
        "no fmi2Functions.h in {}",
        dir.display()
    );
    dir
}

#[test]
fn header_matches_types_and_official_headers() {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    let file = here.join("include/curvebridge_fmi2.h");
    let text = curvebridge_fmi2::header::c_header().unwrap();
    if std::env::var_os("CURVEBRIDGE_BLESS").is_some() {
        std::fs::write(&file, &text).unwrap();
    }
    let kept = std::fs::read_to_string(&file).unwrap_or_default();
    assert_eq!(
        kept,
        text,
        "{} is stale: rerun with CURVEBRIDGE_BLESS=1",
        file.display()
    );
    let out = Command::new("cc")
        .args(["-std=c11", "-Wall", "-Werror", "-fsyntax-only", "-I"])
        .arg(official_headers())
        .arg("-I")
        .arg(here.join("include"))
        .arg(here.join("tests/c/check_header.c"))
        .output()
        .expect("cannot run cc");
    assert!(
        out.status.success(),
        "cc rejected the header:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_drifted_signature_is_rejected_by_the_c_compiler() {
    // The check has teeth: a prototype with float instead of double must fail.
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().unwrap();
    let bad = curvebridge_fmi2::header::c_header().unwrap().replace(
        "fmi2Status fmi2DoStep(void*, double, double, int);",
        "fmi2Status fmi2DoStep(void*, float, double, int);",
    );
    std::fs::write(dir.path().join("curvebridge_fmi2.h"), bad).unwrap();
    let out = Command::new("cc")
        .args(["-std=c11", "-fsyntax-only", "-I"])
        .arg(official_headers())
        .arg("-I")
        .arg(dir.path())
        .arg(here.join("tests/c/check_header.c"))
        .output()
        .expect("cannot run cc");
    assert!(!out.status.success(), "cc accepted a float/double mismatch");
}
