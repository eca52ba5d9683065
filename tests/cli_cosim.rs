//! `curvebridge cosim` errors that need no FMU binary: every bad input exits non-zero with
//! one `error:` line naming the file and the offending element. (Runs against FMUs are in
//! tests/python/test_cosim.py, with FMUs built there by PythonFMU.)

use assert_cmd::Command;
use std::path::Path;

fn cosim_err(system: &Path) -> String {
    let out = Command::cargo_bin("curvebridge")
        .unwrap()
        .args(["cosim", system.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    let lines: Vec<&str> = err.trim().lines().collect();
    assert_eq!(lines.len(), 1, "{err}");
    assert!(lines[0].starts_with("error: "), "{err}");
    lines[0].to_string()
}

const SSD: &str = r#"<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="s">
  <ssd:System name="s"><ssd:Elements>
    <ssd:Component name="a" source="resources/a.fmu"/>
  </ssd:Elements></ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>"#;

fn system(dir: &Path, ssd: &str) -> std::path::PathBuf {
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    std::fs::write(dir.join("SystemStructure.ssd"), ssd).unwrap();
    dir.to_path_buf()
}

#[test]
fn missing_system_file() {
    let e = cosim_err(Path::new("/nonexistent/system.ssp"));
    assert!(
        e.contains("/nonexistent/system.ssp") && e.contains("does not exist"),
        "{e}"
    );
}

#[test]
fn not_a_zip_and_bad_xml() {
    let tmp = tempfile::tempdir().unwrap();
    let p = tmp.path().join("junk.ssp");
    std::fs::write(&p, "not a zip").unwrap();
    let e = cosim_err(&p);
    assert!(
        e.contains("junk.ssp") && e.contains("not an SSP archive"),
        "{e}"
    );
    let d = system(&tmp.path().join("bad"), &SSD.replace("</ssd:System>", ""));
    let e = cosim_err(&d);
    assert!(
        e.contains("SystemStructure.ssd") && e.contains("not a valid SSP"),
        "{e}"
    );
}

#[test]
fn missing_and_broken_fmus() {
    let tmp = tempfile::tempdir().unwrap();
    let d = system(&tmp.path().join("missing"), SSD);
    let e = cosim_err(&d);
    assert!(
        e.contains("component 'a'") && e.contains("a.fmu does not exist"),
        "{e}"
    );
    let d = system(&tmp.path().join("broken"), SSD);
    std::fs::write(d.join("resources/a.fmu"), "not a zip").unwrap();
    let e = cosim_err(&d);
    assert!(
        e.contains("component 'a'") && e.contains("not a valid FMU"),
        "{e}"
    );
}

#[test]
fn unsupported_structure_is_named() {
    let tmp = tempfile::tempdir().unwrap();
    let nested = SSD.replace(
        "<ssd:Component",
        r#"<ssd:System name="inner"/><ssd:Component"#,
    );
    let d = system(&tmp.path().join("nested"), &nested);
    assert!(cosim_err(&d).contains("nested systems"));
}
