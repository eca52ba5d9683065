//! Benchmarks of the learning stage on the committed 400-row fixture:
//! - `predict_one`: one prediction with the final model (target ≤ 10 µs);
//! - `predict_value`: the regression part of one prediction (value, 80 % interval,
//!   P(> 100 %), governing response), the regressor chosen and trained on the committed
//!   campaign `docs/results/dataset.csv` (the fixture has no evaluation values);
//! - `binary_fit/{own_smo,linfa_svm}`: one binary RBF C-SVC on a 320-sample task training
//!   set, kernel included (why the grid search uses its own SMO);
//! - `learning_stage`: the whole stage (6 tasks × 22 feature counts × the 5 × 5 C–γ grid
//!   × 5 folds, plus the final model; target ≤ 30 s). Slow: run it alone with
//!   `cargo bench -p curvebridge-learn --bench learning -- learning_stage`.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use curvebridge_bridge::FEATURE_NAMES;
use curvebridge_learn::Dataset;
use curvebridge_learn::model::Predictor;
use curvebridge_learn::run::{LearnConfig, learn_dataset, train_final};
use curvebridge_learn::scaler::Scaler;
use curvebridge_learn::svm::{kernel, smo};

fn fixture() -> Dataset {
    let names: Vec<String> = FEATURE_NAMES.iter().map(|s| s.to_string()).collect();
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/study_like_400.csv");
    Dataset::from_csv_path(&p, &names).expect("fixture")
}

fn bench_predict(c: &mut Criterion) {
    let ds = fixture();
    let cfg = LearnConfig::new(&FEATURE_NAMES);
    // The final model of the default run: top-12 features by Fisher score.
    let rank = curvebridge_learn::fisher::ranking(&curvebridge_learn::fisher::fisher_scores(
        ds.x.view(),
        &ds.levels,
    ));
    let model = train_final(&ds, &rank[..12], &cfg.cv).expect("model");
    let p = Predictor::new(&model);
    let idx = p.input_indices(&ds.feature_names).expect("features");
    let xs: Vec<Vec<f64>> = (0..ds.len())
        .map(|i| idx.iter().map(|&j| ds.x[[i, j]]).collect())
        .collect();
    let mut i = 0;
    c.bench_function(
        &format!(
            "predict_one ({} SV, 12 features)",
            model.svm.support_vectors.len()
        ),
        |b| {
            b.iter(|| {
                i = (i + 1) % xs.len();
                black_box(p.predict(black_box(&xs[i])))
            })
        },
    );
}

fn bench_predict_value(c: &mut Criterion) {
    let names: Vec<String> = FEATURE_NAMES.iter().map(|s| s.to_string()).collect();
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/results/dataset.csv");
    let ds = Dataset::from_csv_path(&p, &names).expect("campaign dataset");
    let t = curvebridge_learn::regress::read_targets(&p)
        .expect("targets")
        .expect("max_ratio column");
    let (m, _) = curvebridge_learn::regress::train(
        ds.x.view(),
        &names,
        &t,
        &curvebridge_learn::regress::RegressConfig::default(),
    )
    .expect("regressor");
    let xs: Vec<Vec<f64>> = (0..ds.len()).map(|i| ds.x.row(i).to_vec()).collect();
    let mut i = 0;
    c.bench_function(&format!("predict_value ({})", m.spec.describe()), |b| {
        b.iter(|| {
            i = (i + 1) % xs.len();
            black_box(m.predict(black_box(&xs[i])))
        })
    });
}

fn bench_binary(c: &mut Criterion) {
    let ds = fixture();
    let rows: Vec<usize> = (0..320).collect();
    let x = ds.x.select(ndarray::Axis(0), &rows);
    let z = Scaler::fit(x.view()).transform(x.view());
    let y: Vec<bool> = ds.levels[..320].iter().map(|&l| l == 8).collect();
    let (cc, gamma) = (10.0, 0.1);
    let mut g = c.benchmark_group("binary_fit");
    g.sample_size(20);
    g.bench_function("own_smo", |b| {
        b.iter(|| {
            let k = kernel::rbf(&kernel::sq_dists(z.view()), gamma);
            black_box(smo::solve(&k, &y, cc, 1e-3))
        })
    });
    g.bench_function("linfa_svm", |b| {
        b.iter(|| {
            use linfa::prelude::*;
            let ds = linfa::Dataset::new(z.clone(), ndarray::Array1::from(y.clone()));
            let params = linfa_svm::Svm::<f64, bool>::params()
                .gaussian_kernel(1.0 / gamma)
                .pos_neg_weights(cc, cc)
                .eps(1e-3)
                .shrinking(false);
            black_box(params.fit(&ds).expect("linfa-svm fit"))
        })
    });
    g.finish();
}

fn bench_stage(c: &mut Criterion) {
    let ds = fixture();
    let cfg = LearnConfig::new(&FEATURE_NAMES);
    let mut g = c.benchmark_group("learning_stage");
    g.sample_size(10);
    g.measurement_time(std::time::Duration::from_secs(1));
    g.bench_function("400 samples, 6 tasks x 22 k x 5x5 grid", |b| {
        b.iter(|| black_box(learn_dataset(&ds, &cfg).expect("learning")))
    });
    g.finish();
}

criterion_group!(
    benches,
    bench_predict,
    bench_predict_value,
    bench_binary,
    bench_stage
);
criterion_main!(benches);
