//! `curvebridge predict` with a regressor in the model: a design's table over speeds (level,
//! value inside its interval, P(> 100 %), governing response, sensitivity), the design's
//! features the same as `curvebridge modal` computes, inventory bridges, and one-line
//! errors on bad design input. The model is trained here on the committed campaign with
//! small grids (the figures of a model are not what is tested).

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use curvebridge_bridge::FEATURE_NAMES;
use curvebridge_learn::Dataset;
use curvebridge_learn::regress::{self, RESPONSE_NAMES, RegressConfig};
use curvebridge_learn::run::LearnConfig;

fn model(dir: &Path) -> PathBuf {
    let names: Vec<String> = FEATURE_NAMES.iter().map(|s| s.to_string()).collect();
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/results/dataset.csv");
    let ds = Dataset::from_csv_path(&p, &names).unwrap();
    let mut cfg = LearnConfig::new(&FEATURE_NAMES);
    cfg.cv.c_grid = vec![10.0];
    cfg.cv.gamma_grid = vec![0.1];
    let mut m = curvebridge_learn::run::train_final(&ds, &[0, 16, 13, 19], &cfg.cv).unwrap();
    let t = regress::read_targets(&p).unwrap().unwrap();
    let rc = RegressConfig {
        depths: vec![3],
        trees: vec![100],
        gp_gammas: vec![],
        ..RegressConfig::default()
    };
    m.regression = Some(regress::train(ds.x.view(), &names, &t, &rc).unwrap().0);
    let path = dir.join("model.json");
    m.save(&path).unwrap();
    path
}

fn predict(model: &Path, args: &[&str]) -> std::process::Output {
    Command::cargo_bin("curvebridge")
        .unwrap()
        .arg("predict")
        .arg("--model")
        .arg(model)
        .args(args)
        .output()
        .unwrap()
}

fn json(model: &Path, args: &[&str]) -> serde_json::Value {
    let mut a = args.to_vec();
    a.push("--json");
    let out = predict(model, &a);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

const DESIGN: [&str; 8] = [
    "--span",
    "24",
    "--spans",
    "3",
    "--pier-heights",
    "12,15",
    "--radius",
    "400",
];

#[test]
fn a_design_gets_level_value_interval_probability_governing_and_sensitivity_per_speed() {
    let dir = tempfile::tempdir().unwrap();
    let m = model(dir.path());
    let mut args = DESIGN.to_vec();
    args.extend(["--speeds", "40,50,60,70,80"]);
    let v = json(&m, &args);
    let preds = v["predictions"].as_array().unwrap();
    assert_eq!(preds.len(), 5);
    for (p, speed) in preds.iter().zip([40.0, 50.0, 60.0, 70.0, 80.0]) {
        assert_eq!(p["speed_kmh"].as_f64(), Some(speed));
        let value = p["value_pct"].as_f64().unwrap();
        let [lo, hi] = [0, 1].map(|i| p["interval_80_pct"][i].as_f64().unwrap());
        assert!(lo <= value && value <= hi, "{p}");
        let pe = p["p_exceed_100"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&pe));
        // The probability follows the interval: below it certain, above it impossible.
        if lo > 100.0 {
            assert!(pe > 0.5, "{p}");
        }
        if hi < 100.0 {
            assert!(pe < 0.5, "{p}");
        }
        assert!(RESPONSE_NAMES.contains(&p["governing"].as_str().unwrap()));
        assert!(p["level"].as_u64().unwrap() <= 10);
    }
    let sens = v["sensitivity"].as_array().unwrap();
    assert_eq!(sens.len(), 5);
    for s in sens {
        for k in [
            "per_m_span_pct",
            "per_m_pier_height_pct",
            "per_100m_radius_pct",
        ] {
            assert!(s[k].as_f64().unwrap().is_finite(), "{s}");
        }
    }
    assert!(v["modal_time_per_bridge_ms"].as_f64().unwrap() > 0.0);
    // The text form prints the same table.
    let out = predict(&m, &args);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("80 % interval") && text.contains("per m of span"),
        "{text}"
    );
}

#[test]
fn a_design_is_predicted_from_the_features_modal_computes() {
    // The design's 22 features come from the same modal analysis as `curvebridge modal`
    // (same test curve, Δh 4 m as the inventory's 24 m spans): the regressor applied to
    // modal's features gives the value predict prints (to its 0.1 % rounding).
    let dir = tempfile::tempdir().unwrap();
    let m = model(dir.path());
    let out = Command::cargo_bin("curvebridge")
        .unwrap()
        .args([
            "modal",
            "--span",
            "24",
            "--spans",
            "3",
            "--pier-height",
            "12",
            "--radius",
            "400",
            "--delta-h",
            "4",
            "--speed",
            "60",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let modal: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let x: Vec<f64> = FEATURE_NAMES
        .iter()
        .map(|f| modal["features"][*f].as_f64().unwrap())
        .collect();
    let file = curvebridge_learn::ModelFile::load(&m).unwrap();
    let want = 100.0 * file.regression.unwrap().predict(&x).value;
    let v = json(
        &m,
        &[
            "--span",
            "24",
            "--pier-heights",
            "12",
            "--speed",
            "60",
            "--no-sensitivity",
        ],
    );
    let got = v["predictions"][0]["value_pct"].as_f64().unwrap();
    assert!((got - want).abs() <= 0.05 + 1e-9, "{got} against {want}");
    // One height for every pier is the same design as the list of equal heights.
    let w = json(
        &m,
        &[
            "--span",
            "24",
            "--pier-heights",
            "12,12",
            "--speed",
            "60",
            "--no-sensitivity",
        ],
    );
    assert_eq!(w["predictions"], v["predictions"]);
}

#[test]
fn inventory_bridges_get_values_and_bad_designs_one_line_errors() {
    let dir = tempfile::tempdir().unwrap();
    let m = model(dir.path());
    let v = json(&m, &["--bridge", "B07", "--speed", "70"]);
    assert!(v["predictions"][0]["value_pct"].as_f64().unwrap() > 0.0);
    for (args, want) in [
        (
            vec![
                "--span",
                "24",
                "--pier-heights",
                "12,15,18",
                "--speed",
                "60",
            ],
            "--pier-heights",
        ),
        (vec!["--span", "25", "--speed", "60"], "no standard girder"),
        (
            vec!["--span", "24", "--radius", "50", "--speed", "60"],
            "--radius 50",
        ),
        (vec!["--span", "24"], "--speed"),
    ] {
        let out = predict(&m, &args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && err.starts_with("error: ") && err.contains(want),
            "{args:?}: {err}"
        );
    }
}
