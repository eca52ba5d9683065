//! `curvebridge inventory | study | merge` end to end: the inventory generator, the
//! dataset schema of a quick study, resume after a time-boxed run, shards merged equal to
//! the unsharded run, and one-line errors on bad input. The machinery runs on the hidden
//! synthetic runner (closed-form pseudo-responses) so it needs no solver time; the solver
//! quick study is `quick_study_with_the_solver`.

use assert_cmd::Command;
use std::path::Path;

fn cb() -> Command {
    Command::cargo_bin("curvebridge").unwrap()
}

fn ok(args: &[&str]) -> String {
    let out = cb().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn one_line_error(args: &[&str]) -> String {
    let out = cb().args(args).output().unwrap();
    assert!(!out.status.success(), "{args:?} succeeded");
    let err = String::from_utf8_lossy(&out.stderr).trim().to_string();
    let first = err.lines().next().unwrap_or("").to_string();
    assert!(first.starts_with("error: "), "{err}");
    first
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap()
}

#[test]
fn inventory_default_seed_reproduces_the_embedded_file() {
    let csv = ok(&["inventory"]);
    let embedded =
        read(&Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/s-curve/inventory.csv"));
    assert_eq!(csv, embedded);
    let other = ok(&["inventory", "--seed", "7", "--count", "20"]);
    assert_eq!(other.lines().count(), 21);
    assert_ne!(other.lines().nth(1), csv.lines().nth(1));
}

#[test]
fn quick_study_schema_resume_and_shards() {
    let t = tempfile::tempdir().unwrap();
    let dir = |name: &str| t.path().join(name).to_str().unwrap().to_string();

    // Uninterrupted quick study (4 bridges × 40, 80 km/h).
    let whole = dir("whole");
    ok(&["study", "--quick", "--synthetic", "--out", &whole]);
    let dataset = read(&Path::new(&whole).join("dataset.csv"));
    let header = dataset.lines().next().unwrap();
    assert!(header.starts_with("bridge_id,speed_kmh,span_m,pier_height_m,radius_m,"));
    assert!(header.contains(",midspan_lateral_disp_mm,pier_top_lateral_disp_mm,midspan_lateral_acc_m_s2,midspan_vertical_acc_m_s2,ratio_midspan_lateral_disp,ratio_pier_top_lateral_disp,ratio_lateral_acc,ratio_vertical_acc,midspan_lateral_disp_max_mm,"));
    // The raw extremes and both readings are kept (relabelling), then the realisation
    // statistics and the label.
    assert!(header.ends_with(",max_ratio_max_abs,max_ratio_half_peak_to_peak,realisations,exceedance_share,ln_spread,max_ratio,level"));
    assert_eq!(dataset.lines().count(), 1 + 8);
    assert!(Path::new(&whole).join("report.md").is_file());
    assert!(Path::new(&whole).join("cases/B04@80kmh.json").is_file());

    // Time-boxed after 3 cases, then resumed: the same dataset.
    let parts = dir("parts");
    ok(&[
        "study",
        "--quick",
        "--synthetic",
        "--out",
        &parts,
        "--max-cases",
        "3",
    ]);
    assert_eq!(
        read(&Path::new(&parts).join("dataset.csv")).lines().count(),
        1 + 3
    );
    let again = one_line_error(&["study", "--quick", "--synthetic", "--out", &parts]);
    assert!(again.contains("--resume"), "{again}");
    ok(&[
        "study",
        "--quick",
        "--synthetic",
        "--out",
        &parts,
        "--resume",
        "--jobs",
        "1",
    ]);
    assert_eq!(read(&Path::new(&parts).join("dataset.csv")), dataset);

    // Three shards merged: the same dataset.
    let shards: Vec<String> = (1..=3).map(|k| dir(&format!("shard{k}"))).collect();
    for (k, s) in shards.iter().enumerate() {
        let spec = format!("{}/3", k + 1);
        ok(&[
            "study",
            "--quick",
            "--synthetic",
            "--shard",
            &spec,
            "--out",
            s,
        ]);
    }
    let merged = dir("merged");
    let mut args = vec!["merge"];
    args.extend(shards.iter().map(String::as_str));
    args.extend(["--out", &merged]);
    ok(&args);
    assert_eq!(read(&Path::new(&merged).join("dataset.csv")), dataset);
}

#[test]
fn bad_input_gives_one_line_errors() {
    let t = tempfile::tempdir().unwrap();
    let cfg = t.path().join("bad.toml");
    std::fs::write(&cfg, "speeds_kmh = [40, -1]\n").unwrap();
    let e = one_line_error(&["study", "--config", cfg.to_str().unwrap()]);
    assert!(e.contains("bad.toml") && e.contains("speeds_kmh[1]"), "{e}");

    let inv = t.path().join("inv.csv");
    std::fs::write(
        &inv,
        "id,start_chainage_m,n_spans,span_m,pier_heights_m,pier_type,girder_b2_m,pier_b2_m,delta_h_m,radius_m,hand,cant_mm,alignment\nX1,3000,2,25,10,round_ended_solid,1.8,1.8,1,400,left,105,arc\n",
    )
    .unwrap();
    std::fs::write(&cfg, format!("inventory = {:?}\n", inv.to_str().unwrap())).unwrap();
    let e = one_line_error(&["study", "--config", cfg.to_str().unwrap()]);
    assert!(
        e.contains("inv.csv: line 2") && e.contains("column span_m"),
        "{e}"
    );

    let e = one_line_error(&["study", "--shard", "4/3"]);
    assert!(e.contains("4/3"), "{e}");
    let e = one_line_error(&["merge", t.path().to_str().unwrap(), "--out", "x"]);
    assert!(e.contains("no study.json"), "{e}");
}

#[test]
fn plot_a_history_csv_as_svg_and_png() {
    let t = tempfile::tempdir().unwrap();
    let csv = t.path().join("h.csv");
    let mut text = String::from("t_s,span[0].midspan_lateral_disp_m,pier[0].top_lateral_disp_m\n");
    for i in 0..2000 {
        let t = i as f64 * 0.005;
        let y = 3e-4 * (std::f64::consts::TAU * 3.6 * t).sin();
        text.push_str(&format!("{t},{y},{}\n", 0.5 * y));
    }
    std::fs::write(&csv, text).unwrap();
    for ext in ["svg", "png"] {
        let out = t.path().join(format!("h.{ext}"));
        ok(&[
            "plot",
            "--history",
            csv.to_str().unwrap(),
            "--response",
            "pier",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(std::fs::metadata(&out).unwrap().len() > 1000);
    }
    let e = one_line_error(&[
        "plot",
        "--history",
        csv.to_str().unwrap(),
        "--response",
        "acc",
        "--out",
        "x.svg",
    ]);
    assert!(e.contains("no response \"acc\""), "{e}");
    let e = one_line_error(&["plot", "--bridge", "Z1", "--speed", "60", "--out", "x.svg"]);
    assert!(e.contains("Z1"), "{e}");
}

/// Release only (the solver is slow in debug builds): the quick study with the real solver
/// writes the exact dataset schema with physical values.
#[test]
#[cfg_attr(debug_assertions, ignore = "solver run: release builds only")]
fn quick_study_with_the_solver() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("q");
    ok(&["study", "--quick", "--out", out.to_str().unwrap()]);
    let dataset = read(&out.join("dataset.csv"));
    let mut lines = dataset.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header.len(), 46);
    assert_eq!(
        (header[0], header[1], header[44], header[45]),
        ("bridge_id", "speed_kmh", "max_ratio", "level")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').skip(1).map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 8);
    for r in &rows {
        // Every feature and response is finite; frequencies positive; level = ⌊10·max ratio⌋.
        assert!(r.iter().all(|v| v.is_finite()), "{r:?}");
        assert!(r[4..22].iter().all(|&f| f > 0.0), "{r:?}");
        let (max_ratio, level) = (r[43], r[44]);
        assert_eq!(level, (10.0 * max_ratio + 1e-9).floor().min(10.0));
    }
    let svg = t.path().join("field.svg");
    ok(&[
        "plot",
        "--bridge",
        "B02",
        "--speed",
        "60",
        "--out",
        svg.to_str().unwrap(),
    ]);
    assert!(std::fs::metadata(&svg).unwrap().len() > 1000);
}
