//! CLI tests of `curvebridge route` and `curvebridge irregularity`: output shape, units in
//! the column names, reference values, and one-line errors on bad input.

use std::path::Path;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_curvebridge"))
        .args(args)
        .output()
        .expect("run curvebridge")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Fails with exit code ≠ 0 and a single `error: ...` line containing `want`.
fn assert_one_line_error(o: &Output, want: &str) {
    assert!(!o.status.success(), "expected failure: {}", stdout(o));
    let err = stderr(o);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "not one line: {err:?}");
    assert!(lines[0].starts_with("error: "), "{err}");
    assert!(lines[0].contains(want), "{err:?} lacks {want:?}");
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

/// JSON of the default route: keys with units, 11710 m long, R = 400 m left arc with
/// 105 mm cant (11.8·60²/400 = 106.2 → 105 mm, docs/references.md §4) at s = 3000 m.
#[test]
fn route_json_has_unit_keys_and_seed_values() {
    let o = run(&["route", "--step", "500", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rows: Vec<serde_json::Value> = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(rows.len(), 25); // 0, 500, ..., 11500 and 11710
    for key in [
        "s_m",
        "x_m",
        "z_m",
        "heading_rad",
        "curvature_1_per_m",
        "cant_rad",
        "cant_mm",
        "element",
    ] {
        assert!(rows[0].get(key).is_some(), "missing {key}");
    }
    let at3000 = &rows[6];
    assert_eq!(at3000["s_m"], 3000.0);
    assert_eq!(at3000["element"], "arc");
    assert!((at3000["curvature_1_per_m"].as_f64().unwrap() - 1.0 / 400.0).abs() < 1e-12);
    assert!((at3000["cant_mm"].as_f64().unwrap() - 105.0).abs() < 1e-9);
    assert_eq!(rows.last().unwrap()["s_m"], 11710.0);
}

#[test]
fn route_csv_table_and_elements() {
    let o = run(&["route", "--step", "10", "--csv"]);
    assert!(o.status.success());
    let text = stdout(&o);
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "s_m,x_m,z_m,heading_rad,curvature_1_per_m,cant_rad,cant_mm,element,element_no"
    );
    assert_eq!(lines.count(), 1172);
    let o = run(&["route"]);
    assert!(o.status.success());
    assert!(stdout(&o).contains("11710.0 m, 9 elements"));
    let o = run(&["route", "--elements", "--json"]);
    let els: Vec<serde_json::Value> = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(els.len(), 9);
    assert_eq!(els[4]["radius_m"], 500.0);
    assert_eq!(els[4]["hand"], "right");
    assert_eq!(els[4]["start_m"], 4490.0);
    assert!((els[4]["cant_start_mm"].as_f64().unwrap() + 85.0).abs() < 1e-9);
    // --toml prints a file that reads back to the same route.
    let dir = tempfile::tempdir().unwrap();
    let o = run(&["route", "--toml"]);
    let path = write(dir.path(), "copy.toml", &stdout(&o));
    let o = run(&["route", "--route", &path, "--toml"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let again = write(dir.path(), "again.toml", &stdout(&o));
    let a = run(&["route", "--route", &again, "--step", "7", "--csv"]);
    let b = run(&["route", "--step", "7", "--csv"]);
    assert_eq!(stdout(&a), stdout(&b));
    // --plot draws a figure.
    let svg = dir.path().join("route.svg");
    let o = run(&["route", "--step", "5000", "--plot", svg.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    let o = run(&["route", "--help"]);
    assert!(stdout(&o).contains("Examples:"));
}

/// Each kind of bad route file gets a one-line error naming file, element and field.
#[test]
fn route_bad_files() {
    let dir = tempfile::tempdir().unwrap();
    let tan = "[[element]]\nkind = \"tangent\"\nlength_m = 100\n";
    let tr = "[[element]]\nkind = \"transition\"\nlength_m = 50\n";
    let arc = |extra: &str| {
        format!("[[element]]\nkind = \"arc\"\nlength_m = 300\nhand = \"left\"\n{extra}\n")
    };
    let cases = [
        (
            format!("{tan}{tr}{}", arc("radius_m = -400")),
            "element 3 (arc): radius_m = -400: must be > 0",
        ),
        (
            format!("{tan}{tr}{}", arc("radius_m = 0")),
            "element 3 (arc): radius_m = 0: must be > 0",
        ),
        (
            format!("{tan}[[element]]\nkind = \"spiral\"\nlength_m = 5\n"),
            "element 2 (spiral): kind = \"spiral\": unknown element kind",
        ),
        (
            format!("{tan}{}", arc("radius_m = 400")),
            "element 2 (arc): radius_m = 400: curvature jumps from 0.000000 to 0.002500 1/m",
        ),
        (
            format!("{tan}{tr}{}", arc("radius_m = 400\ncant_mm = 175")),
            "element 3 (arc): cant_mm = 175: exceeds the maximum cant of 150 mm",
        ),
        (
            format!("{tan}{tr}{}", arc("")),
            "element 3 (arc): missing field `radius_m`",
        ),
        ("[[element]\n".to_string(), "line 1:"),
    ];
    for (i, (text, want)) in cases.iter().enumerate() {
        let path = write(dir.path(), &format!("bad{i}.toml"), text);
        let o = run(&["route", "--route", &path]);
        assert_one_line_error(&o, &format!("{path}: {want}"));
    }
    let o = run(&["route", "--route", "/nonexistent/route.toml"]);
    assert_one_line_error(&o, "/nonexistent/route.toml");
    let o = run(&["route", "--step", "0"]);
    assert_one_line_error(&o, "step_m = 0: must be > 0");
}

/// The CSV header names every column with its unit; RMS over 1–50 m of a class-5 2 km
/// sample within 10 % of docs/references.md §2.3 (5.71 / 3.45 / 4.03 mm); rails derived.
#[test]
fn irregularity_csv() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("irr.csv");
    let o = run(&[
        "irregularity",
        "--class",
        "5",
        "--length",
        "2000",
        "--seed",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("closed form 5.71"));
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "s_m,profile_m,alignment_m,crosslevel_m,left_vertical_m,right_vertical_m,left_lateral_m,right_lateral_m"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 20_001);
    assert_eq!(rows[10][0], 1.0);
    let mut ms = [0.0; 3];
    let used: Vec<&Vec<f64>> = rows.iter().filter(|r| r[0] >= 20.0).collect();
    for r in &used {
        for c in 0..3 {
            ms[c] += r[c + 1] * r[c + 1] / used.len() as f64;
        }
        assert!((r[4] - (r[1] - 0.5 * r[3])).abs() < 1e-12);
        assert!((r[5] - (r[1] + 0.5 * r[3])).abs() < 1e-12);
        assert_eq!(r[6], r[2]);
    }
    for (m, want) in ms.iter().zip([5.71e-3, 3.45e-3, 4.03e-3]) {
        assert!(
            (m.sqrt() / want - 1.0).abs() < 0.10,
            "{} vs {want}",
            m.sqrt()
        );
    }
    // Same inputs, same bytes.
    let o2 = run(&[
        "irregularity",
        "--class",
        "5",
        "--length",
        "2000",
        "--seed",
        "1",
    ]);
    assert_eq!(String::from_utf8(o2.stdout).unwrap(), text);
}

#[test]
fn irregularity_bad_input() {
    assert_one_line_error(
        &run(&["irregularity", "--class", "7"]),
        "class = 7: FRA classes are 1 to 6",
    );
    assert_one_line_error(
        &run(&["irregularity", "--class", "0"]),
        "class = 0: FRA classes are 1 to 6",
    );
    assert_one_line_error(
        &run(&["irregularity", "--band", "50,1"]),
        "band (m) = 50,1: the longest wavelength must exceed the shortest",
    );
    assert_one_line_error(
        &run(&["irregularity", "--band", "1-50"]),
        "--band \"1-50\": expected MIN,MAX in metres",
    );
    assert_one_line_error(
        &run(&["irregularity", "--band", "0,50"]),
        "the shortest wavelength must be > 0",
    );
    assert_one_line_error(
        &run(&["irregularity", "--length", "-5"]),
        "length_m = -5: must be > 0",
    );
    assert_one_line_error(
        &run(&["irregularity", "--step", "0"]),
        "--step 0: must be > 0",
    );
    assert_one_line_error(
        &run(&[
            "irregularity",
            "--out",
            "/nonexistent/dir/irr.csv",
            "--length",
            "10",
        ]),
        "writing /nonexistent/dir/irr.csv",
    );
}

/// --check prints the octave table: 6 octaves × 3 channels for the 1–50 m band.
#[test]
fn irregularity_check_table() {
    let o = run(&["irregularity", "--length", "3000", "--check", "--step", "1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("var ratio"));
    assert_eq!(err.lines().filter(|l| l.starts_with("profile ")).count(), 6);
    assert_eq!(
        err.lines().filter(|l| l.starts_with("crosslevel ")).count(),
        6
    );
}
