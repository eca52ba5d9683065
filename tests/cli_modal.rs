//! `curvebridge modal`: JSON schema (22 features by name in schema order, classified modes),
//! the mode-shape CSV, inventory bridges, and one-line errors on bad input.

use assert_cmd::Command;
use curvebridge_bridge::FEATURE_NAMES;

fn modal(args: &[&str]) -> std::process::Output {
    Command::cargo_bin("curvebridge")
        .unwrap()
        .arg("modal")
        .args(args)
        .output()
        .unwrap()
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = modal(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn json_has_every_feature_in_schema_order_and_classified_modes_below_the_cutoff() {
    let v = json(&[
        "--span",
        "24",
        "--pier-height",
        "12",
        "--radius",
        "400",
        "--json",
    ]);
    let feats = v["features"].as_object().unwrap();
    let keys: Vec<&str> = feats.keys().map(String::as_str).collect();
    let mut sorted_names = FEATURE_NAMES.to_vec();
    sorted_names.sort_unstable();
    let mut sorted_keys = keys.clone();
    sorted_keys.sort_unstable();
    assert_eq!(sorted_keys, sorted_names);
    // The raw text keeps schema order (serde_json's Map may sort, so check the text).
    let out = modal(&[
        "--span",
        "24",
        "--pier-height",
        "12",
        "--radius",
        "400",
        "--json",
    ]);
    let all = String::from_utf8_lossy(&out.stdout);
    let text = &all[all.find("\"features\"").unwrap()..];
    let pos: Vec<usize> = FEATURE_NAMES
        .iter()
        .map(|n| text.find(&format!("\"{n}\"")).unwrap())
        .collect();
    assert!(pos.windows(2).all(|w| w[0] < w[1]));
    assert_eq!(feats["span_m"], 24.0);
    assert_eq!(feats["pier_height_m"], 12.0);
    assert!((feats["radius_m"].as_f64().unwrap() - 400.0).abs() < 1e-6);
    let modes = v["modes"].as_array().unwrap();
    assert!(modes.len() >= 20);
    let below = modes
        .iter()
        .filter(|m| m["frequency_hz"].as_f64().unwrap() < 30.0)
        .count();
    assert!(below == modes.len() || modes.len() == 20);
    assert!(
        modes
            .iter()
            .all(|m| m["class"].as_str().unwrap() != "unclassified")
    );
    assert_eq!(v["monitors"].as_array().unwrap().len(), 3 * 2 + 2);
}

#[test]
fn modes_out_writes_one_row_per_node_and_six_columns_per_mode() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("modes.csv");
    let v = json(&[
        "--span",
        "20",
        "--spans",
        "2",
        "--pier-height",
        "10",
        "--radius",
        "500",
        "--json",
        "--modes-out",
        path.to_str().unwrap(),
    ]);
    let n_modes = v["modes"].as_array().unwrap().len();
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(&header[..4], &["node", "x_m", "y_m", "z_m"]);
    assert_eq!(header.len(), 4 + 6 * n_modes + 1);
    assert_eq!(header[4], "mode1_ux_m");
    assert_eq!(header[header.len() - 1], "part");
    let rows: Vec<&str> = lines.collect();
    // 2 spans × 11 girder nodes + 1 pier × 7 nodes.
    assert_eq!(rows.len(), 2 * 11 + 7);
    assert!(rows.iter().all(|r| r.split(',').count() == header.len()));
}

#[test]
fn inventory_bridge_by_id() {
    let v = json(&["--bridge", "B01", "--json"]);
    assert_eq!(v["bridge"]["id"], "B01");
    assert!(v["features"]["pier_lateral_f1_hz"].as_f64().unwrap() > 0.5);
}

#[test]
fn bad_input_is_one_error_line() {
    for (args, want) in [
        (vec!["--span", "18"], "span_m = 18"),
        (vec!["--span", "24", "--radius=-5"], "--radius -5"),
        (vec!["--bridge", "NOPE"], "NOPE"),
        (vec!["--span", "24", "--speed=-3"], "speed_kmh = -3"),
    ] {
        let out = modal(&args);
        assert!(!out.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        let lines: Vec<&str> = err.trim().lines().collect();
        assert_eq!(lines.len(), 1, "{err}");
        assert!(
            lines[0].starts_with("error: ") && lines[0].contains(want),
            "{err}"
        );
    }
}

#[test]
fn every_inventory_bridge_has_22_finite_positive_features_and_pier_lateral_in_the_field_range() {
    // Seed §2.2.1: the measured first lateral pier frequency was 3.6 Hz on a tall pier;
    // the inventory's piers (5–30 m) give 1–100 Hz: a 5.6 m round-ended pier under two
    // 32 m spans sways alone at ≈ 55 Hz (closed form: k = 3EI/(H+Δh)³ + bearings
    // 1.5×10¹⁰ N/m against cap + ¼ shaft ≈ 127 t), its girders swaying on their bearings.
    use curvebridge::bridge::{ModalSettings, design_features};
    let inventory = curvebridge::study::inventory::Inventory::embedded_default();
    let route = curvebridge::track::Route::embedded_default();
    for row in inventory.rows() {
        let spec = row.to_spec();
        let f = design_features(&spec, &route, &ModalSettings::default(), 60.0)
            .unwrap_or_else(|e| panic!("{}: {e}", spec.id));
        for (name, v) in f.named() {
            // A one-span bridge has no pier: its pier height is 0 (documented).
            let ok = v > 0.0 || (name == "pier_height_m" && spec.n_spans == 1 && v == 0.0);
            assert!(v.is_finite() && ok, "{}: {name} = {v}", spec.id);
        }
        if spec.n_spans > 1 {
            let p = f.get("pier_lateral_f1_hz").unwrap();
            assert!(
                (1.0..100.0).contains(&p),
                "{}: pier lateral f1 {p} Hz",
                spec.id
            );
        }
    }
}
