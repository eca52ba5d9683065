//! Run the whole learning stage on the committed fixture and print the task table and the
//! time (development aid; `cargo run --release -p curvebridge-learn --example learn_fixture`).
use curvebridge_bridge::FEATURE_NAMES;
use curvebridge_learn::{Dataset, run::LearnConfig, run::learn_dataset};
use std::time::Instant;

fn main() {
    let names: Vec<String> = FEATURE_NAMES.iter().map(|s| s.to_string()).collect();
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/study_like_400.csv");
    let ds = Dataset::from_csv_path(&path, &names).unwrap();
    let mut cfg = LearnConfig::new(&FEATURE_NAMES);
    let grid = |v: &str| -> Option<Vec<f64>> {
        std::env::var(v)
            .ok()
            .map(|s| s.split(',').map(|x| x.parse().unwrap()).collect())
    };
    if let Some(g) = grid("CB_C") {
        cfg.cv.c_grid = g;
    }
    if let Some(g) = grid("CB_G") {
        cfg.cv.gamma_grid = g;
    }
    if let Ok(t) = std::env::var("CB_THREADS") {
        cfg.threads = t.parse().unwrap();
    }
    let t = Instant::now();
    let l = learn_dataset(&ds, &cfg).unwrap();
    println!("learning: {:.2} s", t.elapsed().as_secs_f64());
    for r in &l.tasks {
        let acc: Vec<String> = r
            .per_k
            .iter()
            .map(|k| format!("{:.0}", 100.0 * k.test_accuracy))
            .collect();
        let b = r.best();
        println!(
            "task {}: best k={} {:.1}% C={} γ={} | {}",
            r.task.id,
            b.k,
            100.0 * b.test_accuracy,
            b.choice.c,
            b.choice.gamma,
            acc.join(" ")
        );
    }
    println!(
        "model: k={} C={} γ={} sv={}",
        l.model.features.len(),
        l.model.svm.c,
        l.model.svm.gamma,
        l.model.svm.support_vectors.len()
    );
}
