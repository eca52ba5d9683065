use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

use super::*;
use crate::results::StudyResults;
use crate::runner::synthetic;
use crate::store::dataset_header;

/// A study over the first `n` embedded bridges at 40 and 80 km/h.
fn small_study(n: usize) -> Study {
    let inv = Inventory::embedded_default();
    let rows = inv.rows()[..n].to_vec();
    let inventory = Inventory::from_rows(rows, "test").unwrap();
    let config = StudyConfig {
        speeds_kmh: vec![80.0, 40.0, 60.0],
        ..StudyConfig::default()
    };
    Study::from_parts(
        config,
        inventory,
        Route::embedded_default(),
        &["route", "train"],
    )
}

fn quiet(_: Event) {}

fn run_all(study: &Study, dir: &Path, jobs: usize, resume: bool, runner: &Runner) -> RunSummary {
    let out = OutDir::create(dir).unwrap();
    let opts = RunOptions {
        jobs,
        resume,
        max_new_cases: None,
    };
    run(study, &study.cases(), &out, &opts, runner, &quiet).unwrap()
}

fn dataset_of(dir: &Path) -> String {
    let out = OutDir::open(dir).unwrap();
    StudyResults::load(&out).unwrap().dataset_csv()
}

#[test]
fn dataset_schema_is_exact_and_sorted_by_bridge_then_speed() {
    // Reference: issue 7's dataset.csv column list (the learning stage's input schema).
    let t = tempfile::tempdir().unwrap();
    let study = small_study(4);
    let s = run_all(&study, t.path(), 2, false, &synthetic);
    assert_eq!((s.ran, s.skipped, s.failed.len()), (12, 0, 0));
    let text = dataset_of(t.path());
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header, dataset_header());
    assert_eq!(header.len(), 1 + 22 + 23);
    assert_eq!(header[1], "speed_kmh");
    assert_eq!(*header.last().unwrap(), "level");
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 12);
    let order: Vec<(&str, &str)> = rows.iter().map(|r| (r[0], r[1])).collect();
    assert_eq!(
        &order[..4],
        &[("B01", "40"), ("B01", "60"), ("B01", "80"), ("B02", "40")]
    );
    for r in &rows {
        assert_eq!(r.len(), header.len());
        let level: u8 = r[header.len() - 1].parse().unwrap();
        let max_ratio: f64 = r[header.len() - 2].parse().unwrap();
        assert_eq!(level, crate::assess::level_of(max_ratio));
    }
    assert!(t.path().join("cases/B01@40kmh.json").is_file());
}

#[test]
fn interrupted_then_resumed_equals_uninterrupted() {
    let study = small_study(4);
    let whole = tempfile::tempdir().unwrap();
    run_all(&study, whole.path(), 2, false, &synthetic);

    // A runner that fails after 5 cases (a crash mid-study), then a budgeted run, then resume.
    let parts = tempfile::tempdir().unwrap();
    let calls = AtomicUsize::new(0);
    let crashing = |c: &Case| {
        if calls.fetch_add(1, Ordering::SeqCst) >= 5 {
            Err(StudyError::Run("killed".into()))
        } else {
            synthetic(c)
        }
    };
    let s1 = run_all(&study, parts.path(), 1, false, &crashing);
    assert_eq!((s1.ran, s1.failed.len()), (5, 7));
    let out = OutDir::create(parts.path()).unwrap();
    let budget = RunOptions {
        jobs: 2,
        resume: true,
        max_new_cases: Some(3),
    };
    let s2 = run(&study, &study.cases(), &out, &budget, &synthetic, &quiet).unwrap();
    assert_eq!((s2.skipped, s2.ran, s2.deferred), (5, 3, 4));
    let partial = StudyResults::load(&out).unwrap();
    assert_eq!(partial.missing.len(), 4);
    assert!(!partial.is_complete());

    let s3 = run_all(&study, parts.path(), 2, true, &synthetic);
    assert_eq!((s3.skipped, s3.ran), (8, 4));
    assert_eq!(dataset_of(parts.path()), dataset_of(whole.path()));
}

#[test]
fn existing_results_need_resume_and_other_setups_are_refused() {
    let study = small_study(2);
    let t = tempfile::tempdir().unwrap();
    run_all(&study, t.path(), 1, false, &synthetic);
    let out = OutDir::create(t.path()).unwrap();
    let e = run(
        &study,
        &study.cases(),
        &out,
        &RunOptions::default(),
        &synthetic,
        &quiet,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("--resume"), "{e}");
    let mut other = small_study(2);
    other.config.seed = 99;
    let other = Study::from_parts(
        other.config,
        other.inventory,
        other.route,
        &["route", "train"],
    );
    let e = run(
        &other,
        &other.cases(),
        &out,
        &RunOptions {
            resume: true,
            ..Default::default()
        },
        &synthetic,
        &quiet,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("another study set-up"), "{e}");
}

#[test]
fn shards_merged_equal_the_unsharded_run_and_thread_count_does_not_matter() {
    let study = small_study(5);
    let whole = tempfile::tempdir().unwrap();
    run_all(&study, whole.path(), 1, false, &synthetic);
    let two_threads = tempfile::tempdir().unwrap();
    run_all(&study, two_threads.path(), 2, false, &synthetic);
    assert_eq!(dataset_of(whole.path()), dataset_of(two_threads.path()));

    let shards: Vec<tempfile::TempDir> = (0..3).map(|_| tempfile::tempdir().unwrap()).collect();
    let mut seen = 0;
    for (i, dir) in shards.iter().enumerate() {
        let shard = Shard { k: i + 1, n: 3 };
        let cases = select(study.cases(), None, Some(shard)).unwrap();
        assert!(cases.iter().all(|c| c.index % 3 == i));
        seen += cases.len();
        let out = OutDir::create(dir.path()).unwrap();
        run(
            &study,
            &cases,
            &out,
            &RunOptions::default(),
            &synthetic,
            &quiet,
        )
        .unwrap();
    }
    assert_eq!(seen, 15);
    let merged = tempfile::tempdir().unwrap();
    let sources: Vec<_> = shards.iter().map(|d| d.path().to_path_buf()).collect();
    let (res, _) = crate::merge::merge(&sources, merged.path(), "").unwrap();
    assert!(res.is_complete());
    assert_eq!(
        std::fs::read_to_string(merged.path().join("dataset.csv")).unwrap(),
        dataset_of(whole.path())
    );
}

#[test]
fn merge_refuses_mixed_setups() {
    let a = small_study(2);
    let mut cfg = a.config.clone();
    cfg.irregularity_class = 4;
    let b = Study::from_parts(
        cfg,
        a.inventory.clone(),
        a.route.clone(),
        &["route", "train"],
    );
    let (da, db) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    run_all(&a, da.path(), 1, false, &synthetic);
    run_all(&b, db.path(), 1, false, &synthetic);
    let target = tempfile::tempdir().unwrap();
    let e = crate::merge::merge(&[da.path().into(), db.path().into()], target.path(), "")
        .unwrap_err()
        .to_string();
    assert!(e.contains("another study set-up"), "{e}");
}

#[test]
fn quick_and_shard_selection() {
    let study = small_study(6);
    let quick = QuickSubset {
        bridges: QuickBridges::First(4),
        speeds_kmh: vec![40.0, 80.0],
    };
    let q = select(study.cases(), Some(&quick), None).unwrap();
    assert_eq!(q.len(), 8);
    let ids = QuickSubset {
        bridges: QuickBridges::Ids(vec!["B03".into(), "B99".into()]),
        speeds_kmh: vec![40.0],
    };
    let e = select(study.cases(), Some(&ids), None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("B99"), "{e}");
    assert_eq!("2/5".parse::<Shard>(), Ok(Shard { k: 2, n: 5 }));
    for bad in ["0/3", "4/3", "x", "1/0", "1-3"] {
        assert!(bad.parse::<Shard>().is_err(), "{bad}");
    }
}

#[test]
fn cases_share_one_realisation_laid_from_each_abutment() {
    // Seed §2.2.2: one irregularity input for the campaign, at every speed and bridge; the
    // former layout draws one per bridge.
    let study = small_study(2);
    let cases = study.cases();
    assert_eq!(cases[0].irregularity_seed, cases[2].irregularity_seed);
    assert_eq!(cases[0].irregularity_seed, cases[3].irregularity_seed);
    for c in &cases {
        assert_eq!(
            c.row.start_chainage_m - c.irregularity_origin_m,
            crate::setup::ABUTMENT_SAMPLE_X_M
        );
    }
    assert!(cases.iter().enumerate().all(|(i, c)| c.index == i));
    let mut route = study.clone();
    route.config.irregularity_layout = crate::config::IrregularityLayout::Route;
    let cases = route.cases();
    assert_eq!(cases[0].irregularity_seed, cases[2].irregularity_seed);
    assert_ne!(cases[0].irregularity_seed, cases[3].irregularity_seed);
    assert!(cases.iter().all(|c| c.irregularity_origin_m == 0.0));
}

#[test]
fn several_realisations_label_by_their_mean_and_report_the_spread() {
    // Definition: the label is the mean of the realisations' evaluation values (or the
    // configured quantile); the exceedance share counts realisations ≥ 1.
    let t = tempfile::tempdir().unwrap();
    let mut study = small_study(1);
    study.config.irregularity_samples = 4;
    let s = run_all(&study, t.path(), 2, false, &synthetic);
    assert_eq!((s.ran, s.failed.len()), (3, 0));
    let results = StudyResults::load(&OutDir::create(t.path()).unwrap()).unwrap();
    for r in &results.records {
        let real = r.realisations.as_ref().expect("4 realisations");
        assert_eq!((real.values.len(), real.more_responses.len()), (4, 3));
        let v: Vec<f64> = real
            .values
            .iter()
            .map(|x| x.under(r.assessment.amplitude_rule))
            .collect();
        assert_eq!(
            v[0], r.assessment.max_ratio,
            "realisation 0 is the record's"
        );
        let label = r.label();
        assert!((label.max_ratio - v.iter().sum::<f64>() / 4.0).abs() < 1e-12);
        assert_eq!(label.realisations, 4);
        let over = v.iter().filter(|&&x| x >= 1.0).count() as f64 / 4.0;
        assert_eq!(label.exceedance_share, over);
        assert!(label.ln_spread > 0.0, "distinct realisations differ");
    }
    let text = results.dataset_csv();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == "realisations").unwrap();
    assert!(
        text.lines()
            .skip(1)
            .all(|l| l.split(',').nth(col) == Some("4"))
    );
}

#[test]
fn figures_are_written_as_svg_and_png() {
    let t = tempfile::tempdir().unwrap();
    let study = small_study(6);
    run_all(&study, t.path(), 2, false, &synthetic);
    let res = StudyResults::load(&OutDir::open(t.path()).unwrap()).unwrap();
    res.write_outputs(t.path(), "").unwrap();
    for f in ["fig13_max_ratio_by_bridge", "fig14_levels"] {
        for ext in ["svg", "png"] {
            let p = t.path().join(format!("figures/{f}.{ext}"));
            assert!(
                std::fs::metadata(&p).unwrap().len() > 1000,
                "{}",
                p.display()
            );
        }
    }
    let report = std::fs::read_to_string(t.path().join("report.md")).unwrap();
    assert!(report.contains("figures/fig13_max_ratio_by_bridge.svg"));
}

#[test]
fn label_stability_compares_the_first_n_realisations_of_two_seeds() {
    // Definitions (stability module): a folder against itself agrees everywhere with
    // σ = 0; against another seed, N = 1 compares realisation 0's evaluation values, and
    // N larger than the realisations held is left out.
    let (ta, tb) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let mut a = small_study(3);
    a.config.irregularity_samples = 4;
    let mut b = small_study(3);
    b.config.irregularity_samples = 4;
    b.config.seed = 2;
    run_all(&a, ta.path(), 2, false, &synthetic);
    run_all(&b, tb.path(), 2, false, &synthetic);
    let ra = StudyResults::load(&OutDir::open(ta.path()).unwrap()).unwrap();
    let rb = StudyResults::load(&OutDir::open(tb.path()).unwrap()).unwrap();
    let same = crate::stability::compare(&ra, &ra, &[1, 2, 4, 8]).unwrap();
    assert_eq!(same.rows.iter().map(|r| r.n).collect::<Vec<_>>(), [1, 2, 4]);
    assert!(
        same.rows
            .iter()
            .all(|r| r.same_level == 1.0 && r.sigma_ln_ratio == 0.0 && r.cases == 9)
    );
    let st = crate::stability::compare(&ra, &rb, &[1, 2, 4, 8]).unwrap();
    assert_eq!(st.seeds, (1, 2));
    let d: Vec<f64> = ra
        .records
        .iter()
        .zip(&rb.records)
        .map(|(x, y)| (y.assessment.max_ratio / x.assessment.max_ratio).ln())
        .collect();
    let m = d.iter().sum::<f64>() / 9.0;
    let sd = (d.iter().map(|x| (x - m).powi(2)).sum::<f64>() / 8.0).sqrt();
    assert!((st.rows[0].sigma_ln_ratio - sd).abs() < 1e-12);
    assert!(st.sigma_one_realisation > 0.0);
    assert!(st.to_markdown().contains("| 4 |"));
}
