//! Writing the learning stage's files (the table in [`crate::run`]): one function per
//! output, each a CSV or a figure of [`Learned`].

use std::path::{Path, PathBuf};

use curvebridge_plot::{BarChart, BarGroup, Figure, Heatmap, LinePlot, Series};

use crate::dataset::Dataset;
use crate::error::{LearnError, Result, io_err};
use crate::fisher;
use crate::run::{LearnConfig, Learned, mean_fisher};
use crate::tasks::{self, TaskResult};

struct Out<'a> {
    dir: &'a Path,
    files: &'a mut Vec<String>,
}

impl Out<'_> {
    fn csv(&mut self, name: &str, header: &[String], rows: &[Vec<String>]) -> Result<()> {
        let path = self.dir.join(name);
        let err = |e: csv::Error| LearnError::Csv {
            path: path.clone(),
            message: e.to_string(),
        };
        let mut w = csv::Writer::from_path(&path).map_err(err)?;
        w.write_record(header).map_err(err)?;
        for r in rows {
            w.write_record(r).map_err(err)?;
        }
        w.flush().map_err(io_err(&path))?;
        self.files.push(path.display().to_string());
        Ok(())
    }

    fn figure(&mut self, stem: &str, fig: &Figure, size: (u32, u32)) -> Result<()> {
        for ext in ["svg", "png"] {
            let path: PathBuf = self.dir.join(format!("{stem}.{ext}"));
            curvebridge_plot::save(fig, &path, size)?;
            self.files.push(path.display().to_string());
        }
        Ok(())
    }
}

fn strings<T: ToString>(v: impl IntoIterator<Item = T>) -> Vec<String> {
    v.into_iter().map(|x| x.to_string()).collect()
}

/// Write every CSV, the model and (if configured) the figures into `dir`; the paths go
/// to `files`.
pub(crate) fn write_outputs(
    ds: &Dataset,
    learned: &Learned,
    dir: &Path,
    cfg: &LearnConfig,
    files: &mut Vec<String>,
) -> Result<()> {
    let mut out = Out { dir, files };
    let tasks = &learned.tasks;
    let mean = mean_fisher(learned);
    fisher_csv(&mut out, ds, learned, &mean)?;
    tasks_csv(&mut out, ds, tasks)?;
    splits_csv(&mut out, ds, tasks)?;
    let heatmaps = confusion_csvs(&mut out, ds, tasks)?;
    if let Some(reg) = &learned.regression {
        regression_csvs(&mut out, reg)?;
    }
    let model_path = dir.join("model.json");
    learned.model.save(&model_path)?;
    out.files.push(model_path.display().to_string());
    if cfg.figures {
        figures(&mut out, &ds.feature_names, tasks, &mean, heatmaps)?;
    }
    Ok(())
}

/// `fisher.csv`: the score of every feature per task, their mean, its rank, all samples.
fn fisher_csv(out: &mut Out, ds: &Dataset, learned: &Learned, mean: &[f64]) -> Result<()> {
    let names = &ds.feature_names;
    let tasks = &learned.tasks;
    let rank = fisher::ranking(mean);
    let mut header = strings(["feature_number", "feature"]);
    header.extend(tasks.iter().map(|t| format!("task_{}", t.task.id)));
    header.extend(strings(["mean", "rank_of_mean", "all_samples"]));
    let rows: Vec<Vec<String>> = (0..names.len())
        .map(|j| {
            let mut r = vec![(j + 1).to_string(), names[j].clone()];
            r.extend(tasks.iter().map(|t| t.fisher[j].to_string()));
            r.push(mean[j].to_string());
            r.push((rank.iter().position(|&x| x == j).unwrap_or(0) + 1).to_string());
            r.push(learned.fisher_all[j].to_string());
            r
        })
        .collect();
    out.csv("fisher.csv", &header, &rows)
}

/// `tasks.csv`: one row per task and k.
fn tasks_csv(out: &mut Out, ds: &Dataset, tasks: &[TaskResult]) -> Result<()> {
    let names = &ds.feature_names;
    let header = strings([
        "task",
        "test_speed_kmh",
        "k",
        "features",
        "c",
        "gamma",
        "cv_accuracy",
        "test_accuracy",
        "n_train",
        "n_test",
        "best_for_task",
    ]);
    let mut rows = Vec::new();
    for t in tasks {
        let best_k = t.best().k;
        for r in &t.per_k {
            rows.push(vec![
                t.task.id.to_string(),
                t.task
                    .test_speed_kmh
                    .map(|v| v.to_string())
                    .unwrap_or_default(),
                r.k.to_string(),
                r.features
                    .iter()
                    .map(|&j| names[j].as_str())
                    .collect::<Vec<_>>()
                    .join(";"),
                r.choice.c.to_string(),
                r.choice.gamma.to_string(),
                format!("{:.6}", r.choice.cv_accuracy),
                format!("{:.6}", r.test_accuracy),
                t.task.train.len().to_string(),
                t.task.test.len().to_string(),
                (r.k == best_k).to_string(),
            ]);
        }
    }
    out.csv("tasks.csv", &header, &rows)
}

/// `regression.csv` (every candidate's CV RMSE of ln r on all samples, `chosen`),
/// `regression_tasks.csv` (per task: chosen regressor, CV and test RMSE, 80 % coverage) and
/// `regression_predictions.csv` (per task and test row — 1-based, as in `splits.csv` —
/// the predicted ln r and its interval).
fn regression_csvs(out: &mut Out, reg: &crate::run::RegressionOutcome) -> Result<()> {
    use crate::regress::Spec;
    let params = |s: &Spec| match *s {
        Spec::Boosting {
            depth,
            trees,
            learning_rate,
            trend,
        } => (
            if trend.is_some() {
                "boosting_ln_speed_trend"
            } else {
                "boosting"
            },
            format!("depth={depth};trees={trees};learning_rate={learning_rate}"),
        ),
        Spec::Gp { gamma, lambda } => ("gp", format!("gamma={gamma};lambda={lambda}")),
    };
    let header = strings(["family", "parameters", "cv_rmse_ln", "chosen"]);
    let rows: Vec<Vec<String>> = reg
        .candidates
        .iter()
        .map(|c| {
            let (f, p) = params(&c.spec);
            vec![
                f.to_string(),
                p,
                format!("{:.6}", c.cv_rmse),
                (c.spec == reg.chosen).to_string(),
            ]
        })
        .collect();
    out.csv("regression.csv", &header, &rows)?;
    let header = strings([
        "task",
        "family",
        "parameters",
        "cv_rmse_ln",
        "test_rmse_ln",
        "coverage_80",
        "banded_level_accuracy",
        "governing_accuracy",
        "n_test",
    ]);
    let rows: Vec<Vec<String>> = reg
        .tasks
        .iter()
        .map(|t| {
            let (f, p) = params(&t.spec);
            vec![
                t.task.to_string(),
                f.to_string(),
                p,
                format!("{:.6}", t.cv_rmse),
                format!("{:.6}", t.test_rmse),
                format!("{:.6}", t.coverage),
                format!("{:.6}", t.banded_level_accuracy),
                format!("{:.6}", t.governing_accuracy),
                t.n_test.to_string(),
            ]
        })
        .collect();
    out.csv("regression_tasks.csv", &header, &rows)?;
    let header = strings(["task", "row", "ln_predicted", "ln_lower_80", "ln_upper_80"]);
    let mut rows = Vec::new();
    for t in &reg.tasks {
        for &(i, p, lo, hi) in &t.predictions {
            rows.push(vec![
                t.task.to_string(),
                (i + 1).to_string(),
                format!("{p:.6}"),
                format!("{lo:.6}"),
                format!("{hi:.6}"),
            ]);
        }
    }
    out.csv("regression_predictions.csv", &header, &rows)
}

/// `splits.csv`: train/test membership of every row per task.
fn splits_csv(out: &mut Out, ds: &Dataset, tasks: &[TaskResult]) -> Result<()> {
    let mut header = strings(["row", "bridge_id", "level"]);
    header.extend(tasks.iter().map(|t| format!("task_{}", t.task.id)));
    let rows: Vec<Vec<String>> = (0..ds.len())
        .map(|i| {
            let mut r = vec![
                (i + 1).to_string(),
                ds.bridge_ids[i].clone(),
                ds.levels[i].to_string(),
            ];
            r.extend(tasks.iter().map(|t| {
                if t.task.test.binary_search(&i).is_ok() {
                    "test"
                } else {
                    "train"
                }
                .to_string()
            }));
            r
        })
        .collect();
    out.csv("splits.csv", &header, &rows)
}

/// `confusion_task_N.csv` for each task's best model; returns their heat maps.
fn confusion_csvs(out: &mut Out, ds: &Dataset, tasks: &[TaskResult]) -> Result<Vec<Figure>> {
    let classes = ds.classes();
    let mut heatmaps = Vec::new();
    for t in tasks {
        let b = t.best();
        let truth: Vec<u32> = t.task.test.iter().map(|&i| ds.levels[i]).collect();
        let m = tasks::confusion(&classes, &truth, &b.predictions);
        let mut header = vec!["true_level".to_string()];
        header.extend(classes.iter().map(|c| format!("predicted_{c}")));
        let rows: Vec<Vec<String>> = classes
            .iter()
            .zip(&m)
            .map(|(c, row)| {
                let mut r = vec![c.to_string()];
                r.extend(strings(row));
                r
            })
            .collect();
        out.csv(&format!("confusion_task_{}.csv", t.task.id), &header, &rows)?;
        heatmaps.push(Figure::Heatmap(Heatmap {
            title: format!(
                "Task {} (k = {}, {:.1} %)",
                t.task.id,
                b.k,
                100.0 * b.test_accuracy
            ),
            x_label: "predicted level".into(),
            y_label: "true level".into(),
            columns: strings(&classes),
            rows: strings(&classes),
            values: m
                .iter()
                .map(|r| r.iter().map(|&v| v as f64).collect())
                .collect(),
            decimals: 0,
        }));
    }
    Ok(heatmaps)
}

/// `fisher`, `accuracy` and `confusion` figures (SVG and PNG).
fn figures(
    out: &mut Out,
    names: &[String],
    tasks: &[TaskResult],
    mean: &[f64],
    heatmaps: Vec<Figure>,
) -> Result<()> {
    let mut chart = BarChart::new(
        "Fisher score per feature (seed Fig. 15)",
        "feature",
        "Fisher score (-)",
        names.to_vec(),
    );
    for t in tasks {
        chart = chart.with_group(BarGroup::new(
            format!("task {}", t.task.id),
            t.fisher.clone(),
        ));
    }
    chart = chart.with_group(BarGroup::new("mean", mean.to_vec()));
    out.figure("fisher", &chart.into(), (1400, 700))?;

    let mut plot = LinePlot::new(
        "Test accuracy against the number of Fisher-ranked features (seed Fig. 16)",
        "number of features k",
        "test accuracy (%)",
    );
    plot.markers = true;
    plot.x_range = Some((0.5, names.len() as f64 + 0.5));
    for t in tasks {
        let pts = t
            .per_k
            .iter()
            .map(|r| (r.k as f64, 100.0 * r.test_accuracy))
            .collect();
        plot = plot.with_series(Series::new(format!("task {}", t.task.id), pts));
    }
    out.figure("accuracy", &plot.into(), (1000, 650))?;

    let panels = Figure::Panels {
        title: "Confusion matrices of each task's best model".into(),
        columns: 3,
        panels: heatmaps,
    };
    out.figure("confusion", &panels, (1350, 850))
}
