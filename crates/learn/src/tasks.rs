//! The six prediction tasks of seed Table 2 and the accuracy against the number of
//! Fisher-ranked features (seed Figs. 15–16).
//!
//! Tasks 1–5 leave one speed out: train on four speeds, test on the fifth (task 1 tests
//! 80 km/h, 2 → 70, 3 → 60, 4 → 50, 5 → 40). Task 6 is a stratified, seeded random split
//! of all speeds, `test_fraction` of every class to the test set (at least one sample of a
//! class stays in training). For each task the Fisher scores are computed on its training
//! set; for k = 1…d the top-k features are standardised on the training set, C and γ chosen
//! by cross-validation ([`crate::cv`]), the model fitted on the whole training set and
//! scored on the test set. The work runs on a local rayon pool; every binary problem is
//! deterministic and results are gathered in a fixed order, so they do not depend on the
//! thread count.

use ndarray::{Array2, Axis};
use rand::SeedableRng;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;
use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;
use serde::Serialize;

use crate::cv::{self, CvChoice, CvConfig};
use crate::dataset::Dataset;
use crate::error::{LearnError, Result};
use crate::fisher;
use crate::scaler::Scaler;
use crate::svm::{kernel, ovr};

/// Test speed of tasks 1–5 (km/h), seed Table 2.
pub const LEAVE_OUT_SPEEDS_KMH: [f64; 5] = [80.0, 70.0, 60.0, 50.0, 40.0];
/// The seed's best accuracy per task (%), seed §4.
pub const SEED_BEST_ACCURACY_PCT: [f64; 6] = [76.3, 79.2, 80.6, 81.1, 75.0, 86.9];

/// One train/test split.
#[derive(Debug, Clone, Serialize)]
pub struct Task {
    /// Task number, 1–6.
    pub id: usize,
    /// Held-out speed (km/h) for tasks 1–5; `None` for the random split.
    pub test_speed_kmh: Option<f64>,
    /// Row indices of the training set.
    pub train: Vec<usize>,
    /// Row indices of the test set.
    pub test: Vec<usize>,
}

/// The six tasks on a dataset whose speed column is `speed_feature`.
pub fn seed_tasks(
    ds: &Dataset,
    speed_feature: &str,
    test_fraction: f64,
    seed: u64,
) -> Result<Vec<Task>> {
    let si = ds.feature_index(speed_feature).ok_or_else(|| {
        LearnError::Data(format!(
            "{}: the speed feature `{speed_feature}` is not among the features",
            ds.source.display()
        ))
    })?;
    let n = ds.len();
    let mut tasks = Vec::new();
    for (t, &v) in LEAVE_OUT_SPEEDS_KMH.iter().enumerate() {
        let is_test = |i: usize| (ds.x[[i, si]] - v).abs() < 1e-6;
        let test: Vec<usize> = (0..n).filter(|&i| is_test(i)).collect();
        let train: Vec<usize> = (0..n).filter(|&i| !is_test(i)).collect();
        if test.is_empty() {
            return Err(LearnError::Data(format!(
                "{}: task {} tests {v} km/h, but no row has {speed_feature} = {v}",
                ds.source.display(),
                t + 1
            )));
        }
        tasks.push(Task {
            id: t + 1,
            test_speed_kmh: Some(v),
            train,
            test,
        });
    }
    if !(test_fraction > 0.0 && test_fraction < 1.0) {
        return Err(LearnError::Config(format!(
            "test fraction {test_fraction} must be in (0, 1)"
        )));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut test = Vec::new();
    for c in ds.classes() {
        let mut idx: Vec<usize> = (0..n).filter(|&i| ds.levels[i] == c).collect();
        idx.shuffle(&mut rng);
        let k = ((test_fraction * idx.len() as f64).round() as usize).min(idx.len() - 1);
        test.extend_from_slice(&idx[..k]);
    }
    test.sort_unstable();
    let train: Vec<usize> = (0..n).filter(|i| test.binary_search(i).is_err()).collect();
    tasks.push(Task {
        id: 6,
        test_speed_kmh: None,
        train,
        test,
    });
    Ok(tasks)
}

/// The result of one task with the top-k features.
#[derive(Debug, Clone, Serialize)]
pub struct KResult {
    /// Number of features used.
    pub k: usize,
    /// Indices of the features used (best first).
    pub features: Vec<usize>,
    /// Hyper-parameters chosen by cross-validation, and their CV accuracy.
    pub choice: CvChoice,
    /// Fraction of the test set predicted correctly.
    pub test_accuracy: f64,
    /// Predicted level of each test sample (in the task's test order).
    pub predictions: Vec<u32>,
}

/// The result of one task for every k.
#[derive(Debug, Clone, Serialize)]
pub struct TaskResult {
    /// The task.
    pub task: Task,
    /// Fisher score of every feature on the training set.
    pub fisher: Vec<f64>,
    /// Feature indices by decreasing score.
    pub ranking: Vec<usize>,
    /// One entry per k = 1…d.
    pub per_k: Vec<KResult>,
}

impl TaskResult {
    /// The entry with the highest test accuracy (ties: the smallest k).
    pub fn best(&self) -> &KResult {
        let mut best = &self.per_k[0];
        for r in &self.per_k {
            if r.test_accuracy > best.test_accuracy {
                best = r;
            }
        }
        best
    }
}

impl TaskResult {
    /// The entry of the highest cross-validation accuracy on the training set (ties: the
    /// smallest k): k chosen by nested cross-validation, the test set unseen.
    pub fn nested(&self) -> &KResult {
        let mut best = &self.per_k[0];
        for r in &self.per_k {
            if r.choice.cv_accuracy > best.choice.cv_accuracy {
                best = r;
            }
        }
        best
    }

    /// Test accuracy of predicting the training set's most frequent level (ties: the lower
    /// level) for every test sample.
    pub fn majority_accuracy(&self, levels: &[u32]) -> f64 {
        let mut counts = [0usize; 11];
        for &i in &self.task.train {
            counts[levels[i].min(10) as usize] += 1;
        }
        let mut top = 0;
        for (l, &c) in counts.iter().enumerate() {
            if c > counts[top] {
                top = l;
            }
        }
        let hit = self
            .task
            .test
            .iter()
            .filter(|&&i| levels[i] as usize == top)
            .count();
        hit as f64 / self.task.test.len().max(1) as f64
    }
}

/// Select rows and columns of the feature matrix.
pub fn select(x: &Array2<f64>, rows: &[usize], cols: &[usize]) -> Array2<f64> {
    x.select(Axis(0), rows).select(Axis(1), cols)
}

/// One task prepared for learning: features in ranking order, standardised on its
/// training set (per feature, so the first k columns are the top-k standardised).
struct Prepared {
    fisher: Vec<f64>,
    ranking: Vec<usize>,
    z_train: Array2<f64>,
    z_test: Array2<f64>,
    y_train: Vec<u32>,
    classes: Vec<u32>,
    fold: Vec<usize>,
}

fn prepare(ds: &Dataset, t: &Task, cfg: &CvConfig) -> Result<Prepared> {
    let what = format!("task {} training set", t.id);
    let xtr = ds.x.select(Axis(0), &t.train);
    let y_train: Vec<u32> = t.train.iter().map(|&i| ds.levels[i]).collect();
    let fisher = fisher::fisher_scores(xtr.view(), &y_train);
    let ranking = fisher::ranking(&fisher);
    let xtr = xtr.select(Axis(1), &ranking);
    let xte = select(&ds.x, &t.test, &ranking);
    let scaler = Scaler::fit(xtr.view());
    let classes = cv::classes_of(&y_train, &what)?;
    let fold = cv::stratified_folds(&y_train, cfg.folds, cfg.seed, &what)?;
    Ok(Prepared {
        fisher,
        ranking,
        z_train: scaler.transform(xtr.view()),
        z_test: scaler.transform(xte.view()),
        y_train,
        classes,
        fold,
    })
}

/// Fit with the first k columns and the chosen hyper-parameters; score on the test set.
fn final_k(
    ds: &Dataset,
    t: &Task,
    p: &Prepared,
    k: usize,
    choice: CvChoice,
    cfg: &CvConfig,
) -> KResult {
    let ztr = p.z_train.slice(ndarray::s![.., ..k]);
    let zte = p.z_test.slice(ndarray::s![.., ..k]);
    let kmat = kernel::rbf_symmetric(&kernel::sq_dists(ztr), ztr.nrows(), choice.gamma);
    let fit = ovr::fit_on_kernel(&kmat, &p.y_train, &p.classes, choice.c, cfg.tol);
    let kx = kernel::rbf(&kernel::cross_sq_dists(zte, ztr), choice.gamma);
    let ntr = t.train.len();
    let predictions: Vec<u32> = (0..t.test.len())
        .map(|i| fit.predict_with(|j| kx[i * ntr + j]))
        .collect();
    let correct = predictions
        .iter()
        .zip(&t.test)
        .filter(|(p, i)| **p == ds.levels[**i])
        .count();
    KResult {
        k,
        features: p.ranking[..k].to_vec(),
        choice,
        test_accuracy: correct as f64 / t.test.len() as f64,
        predictions,
    }
}

/// Run every task for k = 1…d on a local pool of `threads` threads (0: one per core);
/// `progress(done, total)` is called after each (task, k) of the cross-validation.
pub fn run_tasks(
    ds: &Dataset,
    tasks: &[Task],
    cfg: &CvConfig,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<TaskResult>> {
    run_tasks_then(ds, tasks, cfg, threads, progress, |_| Ok(())).map(|(r, ())| r)
}

/// As [`run_tasks`], and `after_last` on the last task's result (`None` without tasks) as
/// soon as that task is done, on the same pool, while the other tasks go on.
///
/// Per task: the cross-validation counts of every k and grid cell ([`cv::cv_counts`]: within
/// a task the binary problems of each k run in parallel), then the final fit and test per k
/// with the chosen C, γ (in parallel over k). The tasks run in parallel, so no phase waits
/// for the slowest task.
pub fn run_tasks_then<R: Send>(
    ds: &Dataset,
    tasks: &[Task],
    cfg: &CvConfig,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
    after_last: impl FnOnce(Option<&TaskResult>) -> Result<R> + Send,
) -> Result<(Vec<TaskResult>, R)> {
    cfg.validate()?;
    let d = ds.feature_names.len();
    let ks: Vec<usize> = (1..=d).collect();
    let prepared: Vec<Prepared> = tasks
        .iter()
        .map(|t| prepare(ds, t, cfg))
        .collect::<Result<_>>()?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| LearnError::Config(format!("thread pool: {e}")))?;
    let done = AtomicUsize::new(0);
    let total = tasks.len() * d;
    let on_k = || progress(done.fetch_add(1, Ordering::Relaxed) + 1, total);
    let run_one = |ti: usize| {
        let (t, p) = (&tasks[ti], &prepared[ti]);
        let counts = cv::cv_counts(
            p.z_train.view(),
            &p.y_train,
            &p.classes,
            &p.fold,
            &ks,
            cfg,
            &on_k,
        );
        let per_k: Vec<KResult> = counts
            .par_iter()
            .zip(&ks)
            .map(|(c, &k)| final_k(ds, t, p, k, cv::choose(c, cfg, t.train.len()), cfg))
            .collect();
        TaskResult {
            task: t.clone(),
            fisher: p.fisher.clone(),
            ranking: p.ranking.clone(),
            per_k,
        }
    };
    pool.install(|| {
        let Some(last) = tasks.len().checked_sub(1) else {
            return Ok((Vec::new(), after_last(None)?));
        };
        let (mut results, (tail, extra)) = rayon::join(
            || (0..last).into_par_iter().map(run_one).collect::<Vec<_>>(),
            || {
                let r = run_one(last);
                let extra = after_last(Some(&r));
                (r, extra)
            },
        );
        results.push(tail);
        Ok((results, extra?))
    })
}

/// Confusion matrix `m[true][predicted]` over `classes` (labels outside are ignored).
pub fn confusion(classes: &[u32], truth: &[u32], predicted: &[u32]) -> Vec<Vec<usize>> {
    let pos = |c: u32| classes.iter().position(|&x| x == c);
    let mut m = vec![vec![0; classes.len()]; classes.len()];
    for (t, p) in truth.iter().zip(predicted) {
        if let (Some(a), Some(b)) = (pos(*t), pos(*p)) {
            m[a][b] += 1;
        }
    }
    m
}
