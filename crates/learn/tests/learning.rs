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
        .replace("\"schema_version\": 2", "\"schema_version\": 3");
    let p2 = write(dir.path(), "m2.json", &text);
    let e = ModelFile::load(&p2).unwrap_err().to_string();
    assert!(
        e.contains("m2.json") && e.contains("schema version 3"),
        "{e}"
    );
    // A version-1 file (level only, no regression) is still read.
    let v1 = std::fs::read_to_string(&p)
        .unwrap()
        .replace("\"schema_version\": 2", "\"schema_version\": 1");
    let p1 = write(dir.path(), "m1.json", &v1);
    assert!(ModelFile::load(&p1).unwrap().regression.is_none());
    let p3 = write(dir.path(), "m3.json", "{\"hello\": 1}");
    assert!(
        ModelFile::load(&p3)
            .unwrap_err()
            .to_string()
            .contains("`schema`")
    );
    assert!(ModelFile::load(&p).unwrap() == m);
}

/// A regression problem with a known noise: y = sin(x₀) + 0.5 x₁ + 0.3 ln x₂ + ε,
/// ε ~ N(0, σ²) (Box–Muller from a seeded ChaCha8), x₂ the "speed" (40–80).
fn noisy_problem(n: usize, sigma: f64, seed: u64) -> (ndarray::Array2<f64>, Vec<f64>) {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut v = Vec::with_capacity(3 * n);
    let mut y = Vec::with_capacity(n);
    for _ in 0..n {
        let (a, b): (f64, f64) = (rng.random_range(0.0..6.0), rng.random_range(-1.0..1.0));
        let speed = [40.0, 50.0, 60.0, 70.0, 80.0][rng.random_range(0..5)];
        let (u1, u2): (f64, f64) = (rng.random_range(1e-12..1.0), rng.random_range(0.0..1.0));
        let e = sigma * (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
        v.extend([speed, a, b]);
        y.push(a.sin() + 0.5 * b + 0.3 * f64::ln(speed) + e);
    }
    (ndarray::Array2::from_shape_vec((n, 3), v).unwrap(), y)
}

#[test]
fn the_80_percent_interval_covers_80_percent_of_fresh_data() {
    // Reference: with Gaussian noise σ = 0.1, an 80 % interval from out-of-fold residuals
    // must cover 80 % of new draws (binomial σ of the share over 4000 draws: 0.6 pp; the
    // regression error adds a little width): 76–84 % accepted, and its half-width near
    // z₀.₉₀ σ = 0.128 (within 35 %, the fit's own error widens it).
    use curvebridge_learn::regress::{self, RegressConfig, Targets};
    let (x, y) = noisy_problem(400, 0.1, 7);
    let names: Vec<String> = ["speed_kmh", "a", "b"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let t = Targets {
        ln_value: y.clone(),
        ln_responses: vec![
            y.clone(),
            y.iter().map(|v| v - 1.0).collect(),
            y.iter().map(|v| v - 2.0).collect(),
            y.iter().map(|v| v - 3.0).collect(),
        ],
        realisations: 1,
        realisation_ln_sigma: 0.0,
    };
    let cfg = RegressConfig {
        gp_gammas: vec![0.1, 0.3],
        gp_lambdas: vec![0.01, 0.1],
        ..RegressConfig::default()
    };
    let (m, sel) = regress::train(x.view(), &names, &t, &cfg).unwrap();
    assert!(m.check().is_ok());
    assert_eq!(sel.candidates.len(), 2 * 3 * 4 + 2 * 2);
    let (xt, yt) = noisy_problem(4000, 0.1, 8);
    let mut inside = 0;
    for (i, y) in yt.iter().enumerate() {
        let p = m.predict(xt.row(i).as_slice().unwrap());
        let v = y.exp();
        inside += usize::from(p.interval.0 <= v && v <= p.interval.1);
        assert_eq!(p.governing, 0, "response 0 is always the largest here");
    }
    let cov = inside as f64 / 4000.0;
    assert!((0.76..=0.84).contains(&cov), "coverage {cov}");
    let half = 0.5 * (m.interval_ln.1 - m.interval_ln.0);
    assert!((half / 0.128 - 1.0).abs() < 0.35, "half-width {half}");
    // Round trip through JSON: the same predictions to the bit.
    let text = serde_json::to_string(&m).unwrap();
    let back: regress::RegressionModel = serde_json::from_str(&text).unwrap();
    let row = xt.row(3).to_vec();
    assert_eq!(back.predict(&row), m.predict(&row));
}

#[test]
fn the_regression_runs_on_the_committed_campaign_and_the_model_file_keeps_it() {
    // The committed docs/results/dataset.csv has evaluation values: `learn` fits the
    // regressor, every task gets a coverage, and the saved model predicts as in memory.
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/results/dataset.csv");
    let ds = Dataset::from_csv_path(&p, &names()).unwrap();
    let mut cfg = LearnConfig::new(&FEATURE_NAMES);
    cfg.cv.c_grid = vec![10.0];
    cfg.cv.gamma_grid = vec![0.1];
    let learned = learn_dataset(&ds, &cfg).unwrap();
    let reg = learned
        .regression
        .as_ref()
        .expect("evaluation values present");
    assert_eq!(reg.tasks.len(), 6);
    assert!(
        reg.tasks
            .iter()
            .all(|t| (0.0..=1.0).contains(&t.coverage) && t.n_test == t.predictions.len())
    );
    let m = learned.model.regression.as_ref().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("model.json");
    learned.model.save(&path).unwrap();
    let back = ModelFile::load(&path).unwrap();
    let r = back.regression.as_ref().unwrap();
    for i in (0..ds.len()).step_by(7) {
        let x = ds.x.row(i).to_vec();
        assert_eq!(r.predict(&x), m.predict(&x));
    }
}
