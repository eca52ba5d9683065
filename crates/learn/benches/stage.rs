//! Benchmark (plain timing, no harness): the whole learning stage (6 tasks × 22 feature
//! counts × the 5 × 5 C–γ grid × 5 folds, then the final model) on the campaign's
//! `docs/results/dataset.csv` (400 rows, 9 levels (2–10); `LEARN_BENCH_DATASET` names another),
//! one thread per core. Run: `cargo bench -p curvebridge-learn --bench stage`. Prints the
//! best wall and CPU time of `BENCH_RUNS` runs (default 3). Target
//! (issue 13): ≤ 10 s wall on 2 cores. On a shared virtual machine one run's time varies by
//! up to 1.6×: compare two builds with `scripts/ab_bench.sh`, which alternates them.

use std::path::PathBuf;

use curvebridge_bridge::FEATURE_NAMES;
use curvebridge_learn::Dataset;
use curvebridge_learn::run::{LearnConfig, learn_dataset};

/// CPU time of this process (s): utime + stime of /proc/self/stat in 1/100 s (Linux; 0
/// elsewhere).
fn cpu_time_s() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let fields: Vec<f64> = stat
        .rsplit(')')
        .next()
        .unwrap_or("")
        .split_whitespace()
        .map(|x| x.parse().unwrap_or(0.0))
        .collect();
    fields.get(11..13).map_or(0.0, |t| (t[0] + t[1]) / 100.0)
}

fn main() {
    let path = std::env::var_os("LEARN_BENCH_DATASET")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../docs/results/dataset.csv")
        });
    let names: Vec<String> = FEATURE_NAMES.iter().map(|s| s.to_string()).collect();
    let ds = Dataset::from_csv_path(&path, &names).expect("dataset");
    let cfg = LearnConfig::new(&FEATURE_NAMES);
    let runs = std::env::var("BENCH_RUNS")
        .ok()
        .and_then(|r| r.parse::<usize>().ok())
        .unwrap_or(3)
        .max(1);
    let (mut best, mut best_cpu) = (f64::INFINITY, f64::INFINITY);
    let mut model_c = 0.0;
    for _ in 0..runs {
        let (t, c) = (std::time::Instant::now(), cpu_time_s());
        let learned = learn_dataset(&ds, &cfg).expect("learning");
        best = best.min(t.elapsed().as_secs_f64());
        best_cpu = best_cpu.min(cpu_time_s() - c);
        model_c = learned.model.svm.c;
    }
    println!(
        "learning stage on {} ({} rows, {} threads): best of {runs} = {best:.2} s wall ({best_cpu:.2} s CPU); final model C = {model_c}",
        path.display(),
        ds.len(),
        rayon::current_num_threads()
    );
}
