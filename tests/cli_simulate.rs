//! `curvebridge simulate` and `curvebridge verify` from the command line: JSON keys with
//! units, the history CSV header, one-line errors on bad input.

use assert_cmd::Command;

fn bin() -> Command {
    Command::cargo_bin("curvebridge").expect("binary")
}

fn small_train(dir: &std::path::Path) -> std::path::PathBuf {
    let p = dir.join("train.toml");
    std::fs::write(
        &p,
        "name = \"DF4 + 1 C62\"\n[[vehicles]]\nvehicle = \"df4\"\n[[vehicles]]\nvehicle = \"c62-loaded\"\n",
    )
    .unwrap();
    p
}

#[test]
fn simulate_json_has_peaks_in_mm_and_history_csv_has_units() {
    let dir = tempfile::tempdir().unwrap();
    let train = small_train(dir.path());
    let csv = dir.path().join("h.csv");
    let out = bin()
        .args([
            "simulate",
            "--span",
            "24",
            "--pier-height",
            "10",
            "--radius",
            "400",
            "--speed",
            "60",
            "--json",
        ])
        .arg("--train")
        .arg(&train)
        .arg("--out")
        .arg(&csv)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let span = &v["spans"][0];
    for key in [
        "midspan_lateral_disp_max_mm",
        "midspan_lateral_acc_max_abs_m_per_s2",
        "midspan_vertical_acc_max_abs_m_per_s2",
    ] {
        let x = span[key].as_f64().unwrap();
        assert!(x.is_finite(), "{key}");
    }
    // Quasi-static lateral deflection on R = 400 m at 60 km/h: tenths of a millimetre.
    let lat = span["midspan_lateral_disp_max_mm"].as_f64().unwrap();
    assert!(lat.abs() < 5.0, "{lat}");
    assert!(v["piers"][0]["top_lateral_disp_max_mm"].as_f64().is_some());
    assert!(v["steps"].as_u64().unwrap() > 1000);
    assert!(v["wall_time_s"].as_f64().unwrap() > 0.0);
    let text = std::fs::read_to_string(&csv).unwrap();
    let header = text.lines().next().unwrap();
    assert!(header.starts_with("t_s,front_wheelset_s_m,"), "{header}");
    assert!(header.contains("span[0].midspan_lateral_disp_m") && header.contains("_acc_m_per_s2"));
    assert!(text.lines().count() > 1000);
}

/// `simulate --bridge R400` is the shipped system's case (`curvebridge fmu`): the seed-case
/// bridge beside the embedded inventory at 80 km/h over FRA class 5 of seed 1, the same
/// run as with those settings given; another bridge still needs `--speed`.
#[test]
fn simulate_bridge_r400_runs_the_shipped_case() {
    let run = |args: &[&str]| {
        let out = bin().args(args).output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let mut v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v.as_object_mut().unwrap().remove("wall_time_s");
        v
    };
    let shipped = run(&["simulate", "--bridge", "R400", "--json"]);
    assert_eq!(shipped["bridge_id"], "R400");
    assert_eq!(shipped["speed_kmh"], 80.0);
    assert_eq!(shipped["irregularity_class"], 5);
    assert_eq!(shipped["seed"], 1);
    assert_eq!(shipped["spans"].as_array().unwrap().len(), 3);
    let explicit = run(&[
        "simulate",
        "--bridge",
        "R400",
        "--speed",
        "80",
        "--irregularity-class",
        "5",
        "--seed",
        "1",
        "--json",
    ]);
    assert_eq!(shipped, explicit);
    let out = bin()
        .args(["simulate", "--bridge", "B07"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--speed") && err.lines().count() == 1, "{err}");
}

#[test]
fn simulate_rejects_bad_input_with_one_line_errors() {
    let out = bin().args(["simulate", "--speed", "60"]).output().unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--bridge") && err.lines().count() == 1,
        "{err}"
    );
    let out = bin()
        .args([
            "simulate", "--span", "24", "--radius", "400", "--speed", "-5",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--speed"));
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "name = 'x'\n[[vehicles]]\nvehicle = 'tgv'\n").unwrap();
    let out = bin()
        .args([
            "simulate", "--span", "24", "--radius", "400", "--speed", "60", "--train",
        ])
        .arg(&bad)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.toml") && err.contains("tgv"), "{err}");
}

#[test]
fn verify_json_lists_passing_cases_a_to_f() {
    let out = bin().args(["verify", "--json"]).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let cases = v["cases"].as_array().unwrap();
    for prefix in ["a:", "b:", "c:", "d:", "e:", "f:"] {
        assert!(
            cases
                .iter()
                .any(|c| c["name"].as_str().unwrap().starts_with(prefix)),
            "{prefix}"
        );
    }
    for c in cases {
        assert!(c["pass"].as_bool().unwrap(), "{}", c["name"]);
        for k in ["computed", "reference", "rel_error", "tolerance"] {
            assert!(c[k].as_f64().is_some(), "{k}");
        }
    }
}
