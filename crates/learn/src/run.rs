//! The learning stage end to end: `run_learning` reads a dataset, runs the six tasks,
//! trains the final model on all samples and writes every output:
//!
//! | file | content |
//! |---|---|
//! | `fisher.csv` | Fisher score of every feature per task, their mean and its rank (seed Fig. 15) |
//! | `tasks.csv` | per task and k: features, chosen C and γ, CV and test accuracy (seed Fig. 16) |
//! | `splits.csv` | train/test membership of every row per task (to reproduce elsewhere) |
//! | `confusion_task_N.csv` | confusion matrix of each task's best model |
//! | `fisher.{svg,png}`, `accuracy.{svg,png}`, `confusion.{svg,png}` | the figures |
//! | `model.json` | the predictor trained on all samples |
//! | `regression.csv`, `regression_tasks.csv` | the regressor candidates' CV error; per task the interval's coverage |
//! | `summary.json`, `summary.md` | [`LearnSummary`] |
//!
//! The final model uses the k of task 6's best accuracy (the random split covers all
//! speeds, like the predictor's use), the top-k features by Fisher score on all samples,
//! and C, γ chosen by cross-validation on all samples.

use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

use ndarray::Axis;
use serde::{Deserialize, Serialize};

use crate::cv::{self, CvConfig};
use crate::dataset::Dataset;
use crate::error::{LearnError, Result, io_err};
use crate::fisher;
use crate::model::{MODEL_SCHEMA, MODEL_SCHEMA_VERSION, ModelFile, TrainingInfo};
use crate::regress::{self, RegressConfig, TaskRegression};
use crate::scaler::Scaler;
use crate::svm::{kernel, ovr};
use crate::tasks::{self, SEED_BEST_ACCURACY_PCT, TaskResult};

/// Settings of the learning stage.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LearnConfig {
    /// Feature column names (the CLI passes `curvebridge_bridge::FEATURE_NAMES`).
    pub feature_names: Vec<String>,
    /// The feature holding the train speed in km/h (tasks 1–5 split on it).
    pub speed_feature: String,
    /// Cross-validation grid and folds.
    pub cv: CvConfig,
    /// Test share of task 6's random split.
    pub test_fraction: f64,
    /// Seed of task 6's split.
    pub split_seed: u64,
    /// Worker threads (0: one per core).
    pub threads: usize,
    /// Draw the figures.
    pub figures: bool,
    /// The regression of ln(evaluation value) (run when the dataset has `max_ratio`).
    pub regress: RegressConfig,
}

impl LearnConfig {
    /// Defaults for the given feature names (speed feature `speed_kmh`, 5-fold CV on the
    /// default grid, 20 % test share, seed 2024).
    pub fn new<S: AsRef<str>>(feature_names: &[S]) -> LearnConfig {
        LearnConfig {
            feature_names: feature_names
                .iter()
                .map(|s| s.as_ref().to_string())
                .collect(),
            speed_feature: "speed_kmh".into(),
            cv: CvConfig::default(),
            test_fraction: 0.2,
            split_seed: 2024,
            threads: 0,
            figures: true,
            regress: RegressConfig::default(),
        }
    }
}

/// Everything learned from a dataset (before writing files).
#[derive(Debug, Clone)]
pub struct Learned {
    /// The six tasks' results.
    pub tasks: Vec<TaskResult>,
    /// Fisher scores on all samples.
    pub fisher_all: Vec<f64>,
    /// The final model.
    pub model: ModelFile,
    /// The regression's evaluation, when the dataset has evaluation values.
    pub regression: Option<RegressionOutcome>,
}

/// The regression's cross-validated choice on all samples and its evaluation per task.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RegressionOutcome {
    /// Every candidate's CV RMSE of ln r on all samples.
    pub candidates: Vec<regress::CandidateScore>,
    /// The winner.
    pub chosen: regress::Spec,
    /// The best candidate of the other family (for the record).
    pub runner_up_family: Option<regress::CandidateScore>,
    /// Per task: selection on the training set, scores on the test set.
    pub tasks: Vec<TaskRegression>,
}

/// Run the six tasks and train the final model on `ds`.
pub fn learn_dataset(ds: &Dataset, cfg: &LearnConfig) -> Result<Learned> {
    learn_dataset_with(ds, cfg, &|_, _| {})
}

/// As [`learn_dataset`], reporting `progress(done, total)`: one step per task and k of the
/// cross-validation, and the final model as the last step.
pub fn learn_dataset_with(
    ds: &Dataset,
    cfg: &LearnConfig,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Learned> {
    let task_list = tasks::seed_tasks(ds, &cfg.speed_feature, cfg.test_fraction, cfg.split_seed)?;
    let steps = task_list.len() * ds.feature_names.len() + 1;
    let on_step = |done: usize, _: usize| progress(done, steps);
    let fisher_all = fisher::fisher_scores(ds.x.view(), &ds.levels);
    let ranking = fisher::ranking(&fisher_all);
    let d = ds.feature_names.len();
    // The final model needs only the last task (its best k): it trains while the other
    // tasks finish.
    let (results, mut model) =
        tasks::run_tasks_then(ds, &task_list, &cfg.cv, cfg.threads, &on_step, |last| {
            train_final(ds, &ranking[..last.map_or(d, |r| r.best().k)], &cfg.cv)
        })?;
    let regression = match regress::read_targets(&ds.source)? {
        Some(t) if t.ln_value.len() == ds.len() => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(cfg.threads)
                .build()
                .map_err(|e| LearnError::Config(format!("thread pool: {e}")))?;
            let (m, sel, per_task) = pool.install(|| -> Result<_> {
                let (m, sel) = regress::train(ds.x.view(), &ds.feature_names, &t, &cfg.regress)?;
                let per_task = regress::evaluate_tasks(ds, &t, &task_list, &cfg.regress)?;
                Ok((m, sel, per_task))
            })?;
            let chosen = sel.spec();
            let is_boost = |s: &regress::Spec| matches!(s, regress::Spec::Boosting { .. });
            let runner_up_family = sel
                .candidates
                .iter()
                .filter(|c| is_boost(&c.spec) != is_boost(&chosen) && c.cv_rmse.is_finite())
                .min_by(|a, b| a.cv_rmse.total_cmp(&b.cv_rmse))
                .copied();
            model.regression = Some(m);
            Some(RegressionOutcome {
                candidates: sel.candidates,
                chosen,
                runner_up_family,
                tasks: per_task,
            })
        }
        _ => None,
    };
    progress(steps, steps);
    Ok(Learned {
        tasks: results,
        fisher_all,
        model,
        regression,
    })
}

/// Train the model file on all samples with the given feature indices.
pub fn train_final(ds: &Dataset, features: &[usize], cv_cfg: &CvConfig) -> Result<ModelFile> {
    let x = ds.x.select(Axis(1), features);
    let scaler = Scaler::fit(x.view());
    let z = scaler.transform(x.view());
    let what = format!("{} (all samples)", ds.source.display());
    let choice = cv::grid_search(z.view(), &ds.levels, cv_cfg, &what)?;
    let classes = cv::classes_of(&ds.levels, &what)?;
    let kmat = kernel::rbf_symmetric(&kernel::sq_dists(z.view()), z.nrows(), choice.gamma);
    let fit = ovr::fit_on_kernel(&kmat, &ds.levels, &classes, choice.c, cv_cfg.tol);
    Ok(ModelFile {
        schema: MODEL_SCHEMA.into(),
        schema_version: MODEL_SCHEMA_VERSION,
        features: features
            .iter()
            .map(|&i| ds.feature_names[i].clone())
            .collect(),
        scaler,
        kernel: "rbf".into(),
        svm: fit.to_model(z.view(), choice.gamma, choice.c),
        training: TrainingInfo {
            dataset: ds.source.display().to_string(),
            samples: ds.len(),
            k: features.len(),
            cv_accuracy: choice.cv_accuracy,
            folds: cv_cfg.folds,
            c_grid: cv_cfg.c_grid.clone(),
            gamma_grid: cv_cfg.gamma_grid.clone(),
        },
        regression: None,
    })
}

/// One task's line of the summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TaskSummary {
    /// Task number 1–6.
    pub task: usize,
    /// Held-out speed (km/h) for tasks 1–5.
    pub test_speed_kmh: Option<f64>,
    /// Training samples.
    pub n_train: usize,
    /// Test samples.
    pub n_test: usize,
    /// Number of features of the best test accuracy.
    pub best_k: usize,
    /// Best test accuracy (%).
    pub accuracy_pct: f64,
    /// The seed's best accuracy (%).
    pub seed_accuracy_pct: f64,
    /// C chosen by cross-validation at the best k.
    pub c: f64,
    /// γ chosen by cross-validation at the best k.
    pub gamma: f64,
    /// Test accuracy with all features (%).
    pub all_features_accuracy_pct: f64,
    /// The k of the highest cross-validation accuracy on the training set (nested: the
    /// test set plays no part in the choice of k, C or γ).
    pub nested_k: usize,
    /// Test accuracy at that k (%).
    pub nested_accuracy_pct: f64,
    /// Test accuracy of always predicting the training set's most frequent level (%).
    pub majority_accuracy_pct: f64,
    /// The regression on this task, when the dataset has evaluation values.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub regression: Option<TaskRegression>,
}

/// The final model's line of the summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelSummary {
    /// The model file.
    pub path: String,
    /// Its input features.
    pub features: Vec<String>,
    /// Chosen C.
    pub c: f64,
    /// Chosen γ.
    pub gamma: f64,
    /// Cross-validated accuracy on all samples (%).
    pub cv_accuracy_pct: f64,
    /// Number of support vectors (union over classes).
    pub support_vectors: usize,
    /// The regressor of ln(evaluation value), if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub regression: Option<RegressionSummary>,
}

/// The final model's regressor in the summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RegressionSummary {
    /// What was chosen.
    pub chosen: String,
    /// Its cross-validated RMSE of ln r on all samples.
    pub cv_rmse: f64,
    /// The best of the other family, and its CV RMSE.
    pub runner_up: Option<(String, f64)>,
    /// The 80 % interval of ln r about the prediction.
    pub interval_ln: (f64, f64),
    /// σ_r of the realisations (0 for one).
    pub realisation_ln_sigma: f64,
    /// Realisations per case.
    pub realisations: usize,
}

/// The summary of a learning run (for the study report).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LearnSummary {
    /// The dataset file.
    pub dataset: String,
    /// Number of samples.
    pub samples: usize,
    /// Number of samples per level, ascending level.
    pub level_counts: Vec<(u32, usize)>,
    /// Per task.
    pub tasks: Vec<TaskSummary>,
    /// Features by decreasing mean Fisher score over the six tasks, with that mean.
    pub fisher_ranking: Vec<(String, f64)>,
    /// The final model.
    pub model: ModelSummary,
    /// Wall time of the learning (s), without file output.
    pub learning_time_s: f64,
    /// Files written.
    pub files: Vec<String>,
}

impl LearnSummary {
    /// The task table as Markdown: the seed-style best over k beside the k chosen by nested
    /// cross-validation, the majority-class baseline and the seed's accuracy.
    pub fn task_table_markdown(&self) -> String {
        let mut s = String::new();
        s.push_str("| task | test set | train / test | best over k: k | accuracy (%) | nested: k | accuracy (%) | majority class (%) | seed (%) | all 22 features (%) | C | γ (best k) |\n");
        s.push_str("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for t in &self.tasks {
            let _ = writeln!(
                s,
                "| {} | {} | {} / {} | {} | {:.1} | {} | {:.1} | {:.1} | {:.1} | {:.1} | {} | {} |",
                t.task,
                test_set(t),
                t.n_train,
                t.n_test,
                t.best_k,
                t.accuracy_pct,
                t.nested_k,
                t.nested_accuracy_pct,
                t.majority_accuracy_pct,
                t.seed_accuracy_pct,
                t.all_features_accuracy_pct,
                t.c,
                t.gamma
            );
        }
        s
    }

    /// The regression's per-task table as Markdown (empty without evaluation values).
    pub fn regression_table_markdown(&self) -> String {
        let mut s = String::new();
        if self.tasks.iter().all(|t| t.regression.is_none()) {
            return s;
        }
        s.push_str("| task | test set | regressor (chosen on the training set) | CV RMSE of ln r | test RMSE of ln r | 80 % interval coverage (%) | level of the predicted value (%) | governing response (%) |\n");
        s.push_str("|---|---|---|---|---|---|---|---|\n");
        for t in &self.tasks {
            if let Some(r) = &t.regression {
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {:.3} | {:.3} | {:.1} | {:.1} | {:.1} |",
                    t.task,
                    test_set(t),
                    r.spec.describe(),
                    r.cv_rmse,
                    r.test_rmse,
                    100.0 * r.coverage,
                    100.0 * r.banded_level_accuracy,
                    100.0 * r.governing_accuracy
                );
            }
        }
        s
    }

    /// The whole summary as Markdown.
    pub fn to_markdown(&self) -> String {
        let mut s = format!(
            "## Learned predictor\n\nDataset `{}`: {} samples; levels ",
            self.dataset, self.samples
        );
        let counts: Vec<String> = self
            .level_counts
            .iter()
            .map(|(l, n)| format!("{l}: {n}"))
            .collect();
        s.push_str(&counts.join(", "));
        s.push_str(".\n\n");
        s.push_str(&self.task_table_markdown());
        s.push_str("\nBest over k: the k of the highest test accuracy (the seed's reading of its Fig. 16, optimistic). Nested: k, C and γ chosen by the 5-fold cross-validation accuracy on the training set alone. Majority class: always the training set's most frequent level.\n");
        let reg = self.regression_table_markdown();
        if !reg.is_empty() {
            s.push_str("\n### Evaluation value: regression of ln r with its 80 % interval\n\n");
            s.push_str(&reg);
            s.push_str("\nPer task the regressor, its hyper-parameters and its interval (quantiles of its out-of-fold residuals) are chosen on the training set only; coverage is the share of test values inside the interval.\n");
        }
        let top: Vec<String> = self
            .fisher_ranking
            .iter()
            .take(5)
            .map(|(n, v)| format!("`{n}` ({v:.3})"))
            .collect();
        let _ = writeln!(
            s,
            "\nTop five features by mean Fisher score: {}.",
            top.join(", ")
        );
        let _ = writeln!(
            s,
            "\nFinal model (`{}`): {} features, C = {}, γ = {}, {} support vectors, 5-fold CV accuracy {:.1} %. Learning took {:.1} s.",
            self.model.path,
            self.model.features.len(),
            self.model.c,
            self.model.gamma,
            self.model.support_vectors,
            self.model.cv_accuracy_pct,
            self.learning_time_s
        );
        if let Some(r) = &self.model.regression {
            let _ = write!(
                s,
                "\nRegressor of ln(evaluation value) in the model: {} (5-fold CV RMSE of ln r {:.3}",
                r.chosen, r.cv_rmse
            );
            if let Some((other, e)) = &r.runner_up {
                let _ = write!(s, "; best of the other family: {other}, {e:.3}");
            }
            let _ = writeln!(
                s,
                "); 80 % interval of ln r: [{:+.3}, {:+.3}] about the prediction ({:.0} % to {:.0} % of the predicted value){}.",
                r.interval_ln.0,
                r.interval_ln.1,
                100.0 * r.interval_ln.0.exp(),
                100.0 * r.interval_ln.1.exp(),
                if r.realisations > 1 {
                    format!(
                        "; labels are means of {} realisations, whose spread σ(ln r) = {:.3} widens the interval of a single run",
                        r.realisations, r.realisation_ln_sigma
                    )
                } else {
                    String::new()
                }
            );
        }
        s
    }
}

fn test_set(t: &TaskSummary) -> String {
    match t.test_speed_kmh {
        Some(v) => format!("{v} km/h"),
        None => "random 20 %".into(),
    }
}

/// Read `dataset_path`, learn, and write every output into `out_dir`.
pub fn run_learning(
    dataset_path: &Path,
    out_dir: &Path,
    cfg: &LearnConfig,
) -> Result<LearnSummary> {
    run_learning_with(dataset_path, out_dir, cfg, &|_, _| {})
}

/// As [`run_learning`], reporting progress as [`learn_dataset_with`] does.
pub fn run_learning_with(
    dataset_path: &Path,
    out_dir: &Path,
    cfg: &LearnConfig,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<LearnSummary> {
    let ds = Dataset::from_csv_path(dataset_path, &cfg.feature_names)?;
    std::fs::create_dir_all(out_dir).map_err(io_err(out_dir))?;
    let t0 = Instant::now();
    let learned = learn_dataset_with(&ds, cfg, progress)?;
    let learning_time_s = t0.elapsed().as_secs_f64();
    let mut files = Vec::new();
    crate::outputs::write_outputs(&ds, &learned, out_dir, cfg, &mut files)?;
    let summary = summarise(
        &ds,
        &learned,
        &out_dir.join("model.json"),
        learning_time_s,
        files,
    );
    let sj = out_dir.join("summary.json");
    let text =
        serde_json::to_string_pretty(&summary).map_err(|e| LearnError::Data(e.to_string()))?;
    std::fs::write(&sj, text).map_err(io_err(&sj))?;
    let sm = out_dir.join("summary.md");
    std::fs::write(&sm, summary.to_markdown()).map_err(io_err(&sm))?;
    let mut summary = summary;
    summary.files.push(sj.display().to_string());
    summary.files.push(sm.display().to_string());
    Ok(summary)
}

pub(crate) fn mean_fisher(learned: &Learned) -> Vec<f64> {
    let d = learned.fisher_all.len();
    let nt = learned.tasks.len().max(1) as f64;
    (0..d)
        .map(|j| learned.tasks.iter().map(|t| t.fisher[j]).sum::<f64>() / nt)
        .collect()
}

fn summarise(
    ds: &Dataset,
    learned: &Learned,
    model_path: &Path,
    learning_time_s: f64,
    files: Vec<String>,
) -> LearnSummary {
    let level_counts = ds
        .classes()
        .into_iter()
        .map(|c| (c, ds.levels.iter().filter(|&&l| l == c).count()))
        .collect();
    let tasks = learned
        .tasks
        .iter()
        .map(|t| {
            let b = t.best();
            let nk = t.nested();
            TaskSummary {
                task: t.task.id,
                test_speed_kmh: t.task.test_speed_kmh,
                n_train: t.task.train.len(),
                n_test: t.task.test.len(),
                best_k: b.k,
                accuracy_pct: 100.0 * b.test_accuracy,
                seed_accuracy_pct: SEED_BEST_ACCURACY_PCT
                    .get(t.task.id - 1)
                    .copied()
                    .unwrap_or(f64::NAN),
                c: b.choice.c,
                gamma: b.choice.gamma,
                all_features_accuracy_pct: 100.0
                    * t.per_k.last().map(|r| r.test_accuracy).unwrap_or(f64::NAN),
                nested_k: nk.k,
                nested_accuracy_pct: 100.0 * nk.test_accuracy,
                majority_accuracy_pct: 100.0 * t.majority_accuracy(&ds.levels),
                regression: learned
                    .regression
                    .as_ref()
                    .and_then(|r| r.tasks.iter().find(|x| x.task == t.task.id).cloned()),
            }
        })
        .collect();
    let mean = mean_fisher(learned);
    let fisher_ranking = fisher::ranking(&mean)
        .into_iter()
        .map(|j| (ds.feature_names[j].clone(), mean[j]))
        .collect();
    let m = &learned.model;
    LearnSummary {
        dataset: ds.source.display().to_string(),
        samples: ds.len(),
        level_counts,
        tasks,
        fisher_ranking,
        model: ModelSummary {
            path: model_path.display().to_string(),
            features: m.features.clone(),
            c: m.svm.c,
            gamma: m.svm.gamma,
            cv_accuracy_pct: 100.0 * m.training.cv_accuracy,
            support_vectors: m.svm.support_vectors.len(),
            regression: m.regression.as_ref().map(|r| RegressionSummary {
                chosen: r.spec.describe(),
                cv_rmse: r.cv_rmse,
                runner_up: learned
                    .regression
                    .as_ref()
                    .and_then(|o| o.runner_up_family)
                    .map(|c| (c.spec.describe(), c.cv_rmse)),
                interval_ln: r.interval_ln,
                realisation_ln_sigma: r.realisation_ln_sigma,
                realisations: r.realisations,
            }),
        },
        learning_time_s,
        files,
    }
}

/// Several campaigns' learning summaries side by side, with the seed's accuracies (§4):
/// per task the best-over-k, nested and majority-class accuracies and the 80 % interval's
/// coverage, then each campaign's top Fisher features and regressor.
pub fn comparison_markdown(campaigns: &[(String, LearnSummary)]) -> String {
    let mut s = String::new();
    s.push_str("Accuracy (%) per task: best over k / nested k / majority class; 80 % interval coverage of the evaluation value (%).\n\n| task | test set | seed (best over k) |");
    for (name, _) in campaigns {
        let _ = write!(s, " {name}: accuracy | {name}: coverage |");
    }
    s.push_str("\n|---|---|---|");
    for _ in campaigns {
        s.push_str("---|---|");
    }
    s.push('\n');
    let n_tasks = campaigns
        .iter()
        .map(|(_, c)| c.tasks.len())
        .max()
        .unwrap_or(0);
    for i in 0..n_tasks {
        let first = campaigns.iter().find_map(|(_, c)| c.tasks.get(i));
        let Some(t0) = first else { continue };
        let _ = write!(
            s,
            "| {} | {} | {:.1} |",
            t0.task,
            test_set(t0),
            t0.seed_accuracy_pct
        );
        for (_, c) in campaigns {
            match c.tasks.get(i) {
                Some(t) => {
                    let cov = t
                        .regression
                        .as_ref()
                        .map_or("–".to_string(), |r| format!("{:.1}", 100.0 * r.coverage));
                    let _ = write!(
                        s,
                        " {:.1} / {:.1} / {:.1} | {cov} |",
                        t.accuracy_pct, t.nested_accuracy_pct, t.majority_accuracy_pct
                    );
                }
                None => s.push_str(" – | – |"),
            }
        }
        s.push('\n');
    }
    s.push_str("\nTop eight features by mean Fisher score over the six tasks:\n\n| rank |");
    for (name, _) in campaigns {
        let _ = write!(s, " {name} |");
    }
    s.push_str("\n|---|");
    for _ in campaigns {
        s.push_str("---|");
    }
    s.push('\n');
    for r in 0..8 {
        let _ = write!(s, "| {} |", r + 1);
        for (_, c) in campaigns {
            match c.fisher_ranking.get(r) {
                Some((f, v)) => {
                    let _ = write!(s, " `{f}` ({v:.3}) |");
                }
                None => s.push_str(" – |"),
            }
        }
        s.push('\n');
    }
    s.push_str("\nLevels and regressor:\n\n");
    for (name, c) in campaigns {
        let counts: Vec<String> = c
            .level_counts
            .iter()
            .map(|(l, n)| format!("{l}: {n}"))
            .collect();
        let _ = write!(
            s,
            "- {name} (`{}`, {} samples): levels {}; final model {} features, CV accuracy {:.1} %",
            c.dataset,
            c.samples,
            counts.join(", "),
            c.model.features.len(),
            c.model.cv_accuracy_pct
        );
        if let Some(r) = &c.model.regression {
            let _ = write!(
                s,
                "; regressor: {}, CV RMSE of ln r {:.3}, 80 % interval of ln r [{:+.3}, {:+.3}]",
                r.chosen, r.cv_rmse, r.interval_ln.0, r.interval_ln.1
            );
            if r.realisations > 1 {
                let _ = write!(
                    s,
                    ", {} realisations per case (σ of ln r of one: {:.3})",
                    r.realisations, r.realisation_ln_sigma
                );
            }
        }
        s.push_str(".\n");
    }
    s
}
