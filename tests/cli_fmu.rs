//! `curvebridge fmu` end to end: writes bridge.fmu and train.fmu whose model descriptions
//! are the kept `modelDescription/*.xml`, deflate-only archives with the spec's layout,
//! binaries exporting exactly the 34 FMI 2.0 CS functions and linking only libc, libm,
//! libgcc_s; bad input ends with a one-line error.

use std::path::Path;
use std::process::Command;

use assert_cmd::cargo::CommandCargoExt;

fn curvebridge() -> Command {
    Command::cargo_bin("curvebridge").unwrap()
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn fmu_writes_both_fmus_matching_the_kept_model_descriptions() {
    let out = tempfile::tempdir().unwrap();
    let run = curvebridge()
        .args(["fmu", "--json", "--out"])
        .arg(out.path())
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let summary: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    assert_eq!(summary.as_array().unwrap().len(), 2);
    for id in ["bridge", "train"] {
        let fmu = out.path().join(format!("{id}.fmu"));
        let xml = curvebridge::fmi2::package::read_entry(&fmu, "modelDescription.xml").unwrap();
        let kept =
            std::fs::read_to_string(root().join(format!("modelDescription/{id}.xml"))).unwrap();
        assert!(
            String::from_utf8(xml).unwrap() == kept,
            "{id}.fmu differs from modelDescription/{id}.xml"
        );
        let entries = curvebridge::fmi2::package::list_entries(&fmu).unwrap();
        assert!(
            entries.iter().all(|(_, m)| *m == 8),
            "deflate only: {entries:?}"
        );
        let names: Vec<&str> = entries.iter().map(|(n, _)| n.as_str()).collect();
        for want in [
            "modelDescription.xml",
            "documentation/index.html",
            "model.png",
        ] {
            assert!(names.contains(&want), "{id}: no {want}");
        }
        let png = curvebridge::fmi2::package::read_entry(&fmu, "model.png").unwrap();
        assert!(
            png.starts_with(b"\x89PNG\r\n\x1a\n"),
            "{id}: model.png is no PNG"
        );
        // Windows binaries, unless the command said it had no toolchain for them.
        let linux_only = String::from_utf8_lossy(&run.stderr).contains("packaging linux64 only");
        if !linux_only {
            let dll =
                curvebridge::fmi2::package::read_entry(&fmu, &format!("binaries/win64/{id}.dll"))
                    .unwrap();
            assert!(dll.starts_with(b"MZ"), "{id}.dll is no Windows binary");
        }
        assert!(names.iter().any(|n| n.starts_with("resources/")));
        let so_name = format!("binaries/linux64/{id}.so");
        let so = out.path().join(format!("{id}.so"));
        std::fs::write(
            &so,
            curvebridge::fmi2::package::read_entry(&fmu, &so_name).unwrap(),
        )
        .unwrap();
        let nm = Command::new("nm")
            .args(["-D", "--defined-only"])
            .arg(&so)
            .output()
            .unwrap();
        let mut syms: Vec<String> = String::from_utf8_lossy(&nm.stdout)
            .lines()
            .filter_map(|l| l.split_whitespace().last().map(String::from))
            .collect();
        syms.sort();
        let mut want: Vec<String> = curvebridge::fmi2::types::FMI2_CS_FUNCTIONS
            .iter()
            .map(|s| s.to_string())
            .collect();
        want.sort();
        assert_eq!(syms, want, "{id}: exported symbols");
        let ldd = Command::new("ldd").arg(&so).output().unwrap();
        for line in String::from_utf8_lossy(&ldd.stdout).lines() {
            let lib = line.split_whitespace().next().unwrap_or("");
            assert!(
                [
                    "linux-vdso",
                    "libc.so",
                    "libm.so",
                    "libgcc_s.so",
                    "ld-linux"
                ]
                .iter()
                .any(|a| lib.contains(a)),
                "{id}.so links {lib}"
            );
        }
    }
}

#[test]
fn fmu_rejects_unknown_bridge_and_missing_train_with_one_line() {
    let out = tempfile::tempdir().unwrap();
    for args in [
        vec!["fmu", "--bridge", "NOPE"],
        vec!["fmu", "--train", "/nonexistent/train.toml"],
    ] {
        let run = curvebridge()
            .args(&args)
            .arg("--out")
            .arg(out.path())
            .output()
            .unwrap();
        assert!(!run.status.success());
        let err = String::from_utf8_lossy(&run.stderr);
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.starts_with("error: "), "{err}");
    }
}
