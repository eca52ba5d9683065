//! The learning stage end to end on the committed synthetic fixture
//! (`tests/fixtures/study_like_400.csv`: 400 rows, 22 features, 5 levels), its outputs,
//! determinism, the model file round trip and the error messages.

use std::path::{Path, PathBuf};

use curvebridge_bridge::FEATURE_NAMES;
use curvebridge_learn::model::{ModelFile, Predictor};
use curvebridge_learn::run::{LearnConfig, learn_dataset, run_learning};
use curvebridge_learn::{Dataset, synthetic};

fn names() -> Vec<String> {
    FEATURE_NAMES.iter().map(|s| s.to_string()).collect()
}

fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/study_like_400.csv")
}

/// The fixture is exactly what `synthetic::study_like(FEATURE_NAMES, 42)` writes (set
/// CURVEBRIDGE_WRITE_FIXTURE=1 to regenerate it).
#[test]
fn fixture_is_the_seeded_synthetic_dataset() {
    let ds = synthetic::study_like(&names(), 42);
    if std::env::var_os("CURVEBRIDGE_WRITE_FIXTURE").is_some() {
        synthetic::write_csv(&ds, &fixture()).unwrap();
    }
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("d.csv");
    synthetic::write_csv(&ds, &p).unwrap();
    assert_eq!(
        std::fs::read(&p).unwrap(),
        std::fs::read(fixture()).unwrap()
    );
    let back = Dataset::from_csv_path(&fixture(), &names()).unwrap();
    assert_eq!(back.len(), 400);
    assert_eq!(back.classes(), vec![4, 5, 6, 7, 8]);
    let count = |c: u32| back.levels.iter().filter(|&&l| l == c).count();
    // Seed Fig. 14: level 8 the most frequent, level 6 the least.
    assert!(
        (4..=7).all(|c| count(8) > count(c)),
        "{:?}",
        (4..=8).map(count).collect::<Vec<_>>()
    );
    assert!([4, 5, 7, 8].iter().all(|&c| count(6) < count(c)));
}

/// A small grid keeps the test quick; the full default grid runs in the CLI test and the
/// benchmark.
fn small_config() -> LearnConfig {
    let mut cfg = LearnConfig::new(&FEATURE_NAMES);
    cfg.cv.c_grid = vec![1.0, 10.0, 100.0];
    cfg.cv.gamma_grid = vec![0.01, 0.1];
    cfg
}

#[test]
fn learning_writes_every_output_and_the_model_round_trips() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = small_config();
    let s = run_learning(&fixture(), dir.path(), &cfg).unwrap();
    assert_eq!(s.tasks.len(), 6);
    for f in [
        "fisher.csv",
        "tasks.csv",
        "splits.csv",
        "model.json",
        "summary.json",
        "summary.md",
        "fisher.png",
        "fisher.svg",
        "accuracy.png",
        "accuracy.svg",
        "confusion.png",
        "confusion_task_1.csv",
        "confusion_task_6.csv",
    ] {
        let p = dir.path().join(f);
        assert!(
            std::fs::metadata(&p)
                .map(|m| m.len() > 100)
                .unwrap_or(false),
            "{f} missing or empty"
        );
    }
    let tasks_csv = std::fs::read_to_string(dir.path().join("tasks.csv")).unwrap();
    assert_eq!(tasks_csv.lines().count(), 1 + 6 * 22);
    // Leave-one-speed-out: 320 train / 80 test; task 6 about 80/20.
    for t in &s.tasks[..5] {
        assert_eq!((t.n_train, t.n_test), (320, 80));
    }
    assert!((75..=85).contains(&s.tasks[5].n_test));
    // The synthetic levels are learnable within the speeds seen (task 6) and at the top
    // speed's neighbour (task 1); extrapolating to the lowest speeds is hard by design.
    let majority = 100.0 * 0.40;
    for t in [&s.tasks[0], &s.tasks[5]] {
        assert!(
            t.accuracy_pct > majority + 15.0,
            "task {} only {:.1} %",
            t.task,
            t.accuracy_pct
        );
    }
    // Speed drives the synthetic level: it must rank first by mean Fisher score.
    assert_eq!(s.fisher_ranking[0].0, "speed_kmh");
    assert!(s.to_markdown().contains("| 6 | random 20 % |"));

    // save → load → predict gives the in-memory model's labels on every sample.
    let ds = Dataset::from_csv_path(&fixture(), &names()).unwrap();
    let loaded = ModelFile::load(&dir.path().join("model.json")).unwrap();
    let p = Predictor::new(&loaded);
    let idx = p.input_indices(&ds.feature_names).unwrap();
    let learned = learn_dataset(&ds, &cfg).unwrap();
    assert!(
        learned.model == loaded,
        "the loaded model differs from the learned one"
    );
    let fresh = Predictor::new(&learned.model);
    let mut agree = 0;
    for i in 0..ds.len() {
        let x: Vec<f64> = idx.iter().map(|&j| ds.x[[i, j]]).collect();
        assert_eq!(p.predict(&x), fresh.predict(&x));
        let z: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(j, v)| (v - loaded.scaler.mean[j]) / loaded.scaler.std[j])
            .collect();
        assert_eq!(p.predict(&x), loaded.svm.predict(&z));
        agree += usize::from(p.predict(&x) == ds.levels[i]);
    }
    assert!(agree > 280, "training accuracy {agree}/400");
}

/// Same results on 1 and 2 threads.
#[test]
fn results_do_not_depend_on_thread_count() {
    let ds = Dataset::from_csv_path(&fixture(), &names()).unwrap();
    let mut cfg = LearnConfig::new(&FEATURE_NAMES);
    cfg.figures = false;
    cfg.cv.c_grid = vec![1.0, 10.0];
    cfg.cv.gamma_grid = vec![0.01, 0.1];
    cfg.threads = 1;
    let a = learn_dataset(&ds, &cfg).unwrap();
    cfg.threads = 2;
    let b = learn_dataset(&ds, &cfg).unwrap();
    for (x, y) in a.tasks.iter().zip(&b.tasks) {
        for (p, q) in x.per_k.iter().zip(&y.per_k) {
            assert_eq!(p.predictions, q.predictions);
            assert_eq!(p.choice, q.choice);
        }
    }
    assert!(a.model == b.model);
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn bad_datasets_get_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(fixture()).unwrap();
    let cfg = small_config();
    let out = dir.path().join("out");

    let missing = text.replacen("radius_m", "radius_mm", 1);
    let p = write(dir.path(), "missing.csv", &missing);
    let e = run_learning(&p, &out, &cfg).unwrap_err().to_string();
    assert!(
        e.contains("missing.csv") && e.contains("missing column `radius_m`"),
        "{e}"
    );

    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let mut cells: Vec<String> = lines[3].split(',').map(String::from).collect();
    cells[5] = "NaN".into();
    lines[3] = cells.join(",");
    let p = write(dir.path(), "nan.csv", &(lines.join("\n") + "\n"));
    let e = run_learning(&p, &out, &cfg).unwrap_err().to_string();
    assert!(
        e.contains("nan.csv: row 3, column `girder_vertical_f1_hz`: not a finite number"),
        "{e}"
    );

    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    lines[7] = lines[7]
        .rsplit_once(',')
        .map(|(a, _)| format!("{a},11"))
        .unwrap();
    let p = write(dir.path(), "level.csv", &(lines.join("\n") + "\n"));
    let e = run_learning(&p, &out, &cfg).unwrap_err().to_string();
    assert!(e.contains("row 7, column `level`: level above 10"), "{e}");

    // Too few samples for 5 folds: 3 rows at one speed each → the training set of a task
    // has only a few samples.
    let few: Vec<&str> = text.lines().take(4).collect();
    let p = write(dir.path(), "few.csv", &(few.join("\n") + "\n"));
    let e = run_learning(&p, &out, &cfg).unwrap_err().to_string();
    assert!(
        e.contains("too few") || e.contains("no row has") || e.contains("class"),
        "{e}"
    );
}

#[test]
fn model_of_another_schema_version_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let ds = Dataset::from_csv_path(&fixture(), &names()).unwrap();
    let mut cfg = LearnConfig::new(&FEATURE_NAMES);
    cfg.cv.c_grid = vec![10.0];
    cfg.cv.gamma_grid = vec![0.1];
    let m = curvebridge_learn::run::train_final(&ds, &[0, 16, 7], &cfg.cv).unwrap();
    let p = dir.path().join("m.json");
    m.save(&p).unwrap();
    let text = std::fs::read_to_string(&p)
        .unwrap()
        .replace("\"schema_version\": 1", "\"schema_version\": 2");
    let p2 = write(dir.path(), "m2.json", &text);
    let e = ModelFile::load(&p2).unwrap_err().to_string();
    assert!(
        e.contains("m2.json") && e.contains("schema version 2"),
        "{e}"
    );
    let p3 = write(dir.path(), "m3.json", "{\"hello\": 1}");
    assert!(
        ModelFile::load(&p3)
            .unwrap_err()
            .to_string()
            .contains("`schema`")
    );
    assert!(ModelFile::load(&p).unwrap() == m);
}
