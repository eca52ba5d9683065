//! The regression of ln(evaluation value) on the design features, with its calibrated
//! prediction interval, the probability of exceeding 100 % and the governing response.
//!
//! Two families compete on the same seeded 5-fold cross-validation (shuffled folds): least-
//! squares gradient boosting ([`boost`]; depth × number of trees on a grid, learning rate
//! 0.05) and the RBF Gaussian-process mean ([`gp`]; γ × noise ratio on a grid). The
//! candidate of the lowest cross-validated RMSE of ln r wins (ties: the first listed,
//! boosting before the GP). Boosting candidates come plain and on a least-squares trend in
//! ln(speed) (trees alone cannot follow the speed beyond the trained speeds). The winner's
//! out-of-fold residuals e = ln r − ln r̂ give the interval: ln r̂ + [q₀.₁₀(e), q₀.₉₀(e)]
//! (empirical quantiles, linear interpolation), and P(r > 1) = share of residuals with
//! ln r̂ + e > 0. The residuals' spread depends on the speed (it is largest at 80 km/h), so
//! they are grouped by training speed when every speed has at least
//! [`MIN_GROUP`] of them, and a prediction uses the group of the nearest training speed. The interval is calibrated on data the
//! model did not see (the residuals are out of fold); its coverage is checked on each
//! task's held-out test set, with the whole selection redone on the task's training set.
//!
//! Where the dataset's cases ran on several irregularity realisations (column
//! `realisations` > 1), the label is their mean and `ln_spread` their spread: σ_r, the root
//! mean square of `ln_spread`, widens the interval to one of a single run:
//! h₁ = √(h² + (z₀.₉₀ σ_r)² (1 − 1/N)) for each half-width h.
//!
//! The governing response is the largest of four boosted predictions, one per checked
//! ratio (`ratio_midspan_lateral_disp`, `ratio_pier_top_lateral_disp`, `ratio_lateral_acc`,
//! `ratio_vertical_acc`, realisation 0), with the best boosting candidate's settings (at
//! most [`GOVERNING_TREES`] trees).

pub mod boost;
pub mod gp;

use std::path::Path;

use ndarray::{Array2, ArrayView2, Axis};
use rand::SeedableRng;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::dataset::{Dataset, parse_finite};
use crate::error::{LearnError, Result, io_err};
use crate::tasks::Task;

/// The evaluation-value column regressed.
pub const VALUE_COLUMN: &str = "max_ratio";
/// The checked ratios of the governing response, in the study's order.
pub const RESPONSE_COLUMNS: [&str; 4] = [
    "ratio_midspan_lateral_disp",
    "ratio_pier_top_lateral_disp",
    "ratio_lateral_acc",
    "ratio_vertical_acc",
];
/// Readable names of [`RESPONSE_COLUMNS`].
pub const RESPONSE_NAMES: [&str; 4] = [
    "midspan lateral displacement",
    "pier-top lateral displacement",
    "deck lateral acceleration",
    "deck vertical acceleration",
];
/// Most trees of a governing-response regressor.
pub const GOVERNING_TREES: usize = 100;
/// Fewest residuals of a speed group (else the residuals are pooled).
pub const MIN_GROUP: usize = 20;
/// Standard normal 90 % quantile (the 80 % central interval's half-width in σ).
pub const Z90: f64 = 1.281_551_565_544_600_5;

/// Settings of the regression stage.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RegressConfig {
    /// Cross-validation folds.
    pub folds: usize,
    /// Seed of the fold shuffling.
    pub seed: u64,
    /// Boosting: tree depths tried.
    pub depths: Vec<usize>,
    /// Boosting: numbers of trees tried (the ensembles are nested: one fit per depth).
    pub trees: Vec<usize>,
    /// Boosting: learning rate.
    pub learning_rate: f64,
    /// Boosting: the feature of the ln trend candidates (the speed), if among the features.
    pub trend_feature: Option<String>,
    /// GP: RBF γ tried (standardised inputs).
    pub gp_gammas: Vec<f64>,
    /// GP: noise ratios λ tried.
    pub gp_lambdas: Vec<f64>,
    /// Central probability of the interval.
    pub coverage: f64,
}

impl Default for RegressConfig {
    fn default() -> Self {
        RegressConfig {
            folds: 5,
            seed: 2024,
            depths: vec![2, 3, 4],
            trees: vec![100, 200, 400, 800],
            learning_rate: 0.05,
            trend_feature: Some("speed_kmh".into()),
            gp_gammas: vec![0.003, 0.01, 0.03, 0.1],
            gp_lambdas: vec![0.003, 0.01, 0.03, 0.1],
            coverage: 0.8,
        }
    }
}

/// One candidate regressor.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "family", rename_all = "snake_case")]
pub enum Spec {
    /// Gradient boosting.
    Boosting {
        depth: usize,
        trees: usize,
        learning_rate: f64,
        /// Feature index of the ln trend of F₀, if any.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        trend: Option<usize>,
    },
    /// Gaussian-process mean.
    Gp { gamma: f64, lambda: f64 },
}

impl Spec {
    /// A short description.
    pub fn describe(&self) -> String {
        match *self {
            Spec::Boosting {
                depth,
                trees,
                learning_rate,
                trend,
            } => format!(
                "gradient boosting{}, {trees} trees of depth {depth}, learning rate {learning_rate}",
                if trend.is_some() {
                    " on a ln-speed trend"
                } else {
                    ""
                }
            ),
            Spec::Gp { gamma, lambda } => {
                format!("Gaussian process (RBF), γ = {gamma}, noise ratio λ = {lambda}")
            }
        }
    }
}

/// A fitted regressor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "family", rename_all = "snake_case")]
pub enum Regressor {
    Boosting(boost::Boosted),
    Gp(gp::GpModel),
}

impl Regressor {
    /// The prediction for one raw input row.
    pub fn predict(&self, x: &[f64]) -> f64 {
        match self {
            Regressor::Boosting(b) => b.predict(x),
            Regressor::Gp(g) => g.predict(x),
        }
    }
}

/// Fit `spec` on rows `x`, targets `y`.
pub fn fit_spec(x: ArrayView2<f64>, y: &[f64], spec: &Spec) -> Result<Regressor> {
    Ok(match *spec {
        Spec::Boosting {
            depth,
            trees,
            learning_rate,
            trend,
        } => Regressor::Boosting(boost::fit(
            x,
            y,
            &boost::BoostConfig {
                trees,
                depth,
                learning_rate,
                min_leaf: 1,
                trend,
            },
        )),
        Spec::Gp { gamma, lambda } => {
            Regressor::Gp(gp::fit(x, y, gamma, lambda).ok_or_else(|| {
                LearnError::Data(format!(
                    "GP γ = {gamma}, λ = {lambda}: kernel matrix not positive definite"
                ))
            })?)
        }
    })
}

/// Cross-validated RMSE of one candidate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CandidateScore {
    pub spec: Spec,
    /// RMSE of ln r over the out-of-fold predictions.
    pub cv_rmse: f64,
}

/// The outcome of the cross-validated choice on one training set.
#[derive(Debug, Clone, PartialEq)]
pub struct Selection {
    /// Every candidate with its score, in grid order.
    pub candidates: Vec<CandidateScore>,
    /// Index of the winner in `candidates`.
    pub best: usize,
    /// Index of the best boosting candidate.
    pub best_boosting: usize,
    /// Out-of-fold residuals ln r − ln r̂ of the winner, in row order.
    pub residuals: Vec<f64>,
}

impl Selection {
    /// The winning candidate.
    pub fn spec(&self) -> Spec {
        self.candidates[self.best].spec
    }
}

/// Fold of every row: rows shuffled (seeded ChaCha8) and dealt round-robin.
pub fn folds_of(n: usize, folds: usize, seed: u64) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..n).collect();
    idx.shuffle(&mut ChaCha8Rng::seed_from_u64(seed));
    let mut f = vec![0; n];
    for (p, &i) in idx.iter().enumerate() {
        f[i] = p % folds;
    }
    f
}

/// Cross-validate every candidate of `cfg` on rows `x`, targets `y` and choose.
pub fn select(
    x: ArrayView2<f64>,
    names: &[String],
    y: &[f64],
    cfg: &RegressConfig,
) -> Result<Selection> {
    let n = y.len();
    if n < 2 * cfg.folds || cfg.folds < 2 {
        return Err(LearnError::Data(format!(
            "regression: {n} samples are too few for {}-fold cross-validation",
            cfg.folds
        )));
    }
    let trend = cfg
        .trend_feature
        .as_ref()
        .and_then(|t| names.iter().position(|n| n == t))
        .filter(|&j| x.column(j).iter().all(|v| *v > 0.0));
    let trends: Vec<Option<usize>> = std::iter::once(None).chain(trend.map(Some)).collect();
    let mut candidates: Vec<Spec> = Vec::new();
    for &tr in &trends {
        for &depth in &cfg.depths {
            for &trees in &cfg.trees {
                candidates.push(Spec::Boosting {
                    depth,
                    trees,
                    learning_rate: cfg.learning_rate,
                    trend: tr,
                });
            }
        }
    }
    for &gamma in &cfg.gp_gammas {
        for &lambda in &cfg.gp_lambdas {
            candidates.push(Spec::Gp { gamma, lambda });
        }
    }
    let max_trees = cfg.trees.iter().copied().max().unwrap_or(0);
    let fold = folds_of(n, cfg.folds, cfg.seed);
    // One job per fold and depth (boosting) or fold and γ (GP); each gives the out-of-fold
    // predictions of its candidates.
    enum Job {
        Depth(usize, Option<usize>),
        Gamma(f64),
    }
    let mut jobs = Vec::new();
    for f in 0..cfg.folds {
        for &tr in &trends {
            for &d in &cfg.depths {
                jobs.push((f, Job::Depth(d, tr)));
            }
        }
        for &g in &cfg.gp_gammas {
            jobs.push((f, Job::Gamma(g)));
        }
    }
    // (fold, [(candidate, its predictions of the fold's validation rows)]) per job.
    type FoldPredictions = (usize, Vec<(Spec, Vec<f64>)>);
    let results: Vec<FoldPredictions> = jobs
        .par_iter()
        .map(|(f, job)| {
            let tr: Vec<usize> = (0..n).filter(|&i| fold[i] != *f).collect();
            let va: Vec<usize> = (0..n).filter(|&i| fold[i] == *f).collect();
            let xtr = x.select(Axis(0), &tr);
            let ytr: Vec<f64> = tr.iter().map(|&i| y[i]).collect();
            let rows: Vec<Vec<f64>> = va.iter().map(|&i| x.row(i).to_vec()).collect();
            let out = match *job {
                Job::Depth(depth, trend) => {
                    let m = boost::fit(
                        xtr.view(),
                        &ytr,
                        &boost::BoostConfig {
                            trees: max_trees,
                            depth,
                            learning_rate: cfg.learning_rate,
                            min_leaf: 1,
                            trend,
                        },
                    );
                    cfg.trees
                        .iter()
                        .map(|&t| {
                            (
                                Spec::Boosting {
                                    depth,
                                    trees: t,
                                    learning_rate: cfg.learning_rate,
                                    trend,
                                },
                                rows.iter().map(|r| m.predict_trees(r, t)).collect(),
                            )
                        })
                        .collect()
                }
                Job::Gamma(gamma) => cfg
                    .gp_lambdas
                    .iter()
                    .map(|&lambda| {
                        let p = match gp::fit(xtr.view(), &ytr, gamma, lambda) {
                            Some(m) => rows.iter().map(|r| m.predict(r)).collect(),
                            None => vec![f64::NAN; rows.len()],
                        };
                        (Spec::Gp { gamma, lambda }, p)
                    })
                    .collect(),
            };
            (*f, out)
        })
        .collect();
    let mut oof = vec![vec![f64::NAN; n]; candidates.len()];
    for (f, outs) in &results {
        let va: Vec<usize> = (0..n).filter(|&i| fold[i] == *f).collect();
        for (spec, p) in outs {
            let c = candidates
                .iter()
                .position(|s| s == spec)
                .expect("every job's candidate is listed");
            for (&i, &v) in va.iter().zip(p) {
                oof[c][i] = v;
            }
        }
    }
    let scores: Vec<CandidateScore> = candidates
        .iter()
        .zip(&oof)
        .map(|(&spec, p)| CandidateScore {
            spec,
            cv_rmse: rmse(p, y),
        })
        .collect();
    let argmin = |keep: &dyn Fn(&Spec) -> bool| {
        let mut best: Option<usize> = None;
        for (i, s) in scores.iter().enumerate() {
            if keep(&s.spec)
                && s.cv_rmse.is_finite()
                && best.is_none_or(|b| s.cv_rmse < scores[b].cv_rmse)
            {
                best = Some(i);
            }
        }
        best
    };
    let best = argmin(&|_| true)
        .ok_or_else(|| LearnError::Data("regression: no candidate could be fitted".into()))?;
    let best_boosting = argmin(&|s| matches!(s, Spec::Boosting { .. })).unwrap_or(best);
    let residuals = y.iter().zip(&oof[best]).map(|(a, b)| a - b).collect();
    Ok(Selection {
        candidates: scores,
        best,
        best_boosting,
        residuals,
    })
}

fn rmse(p: &[f64], y: &[f64]) -> f64 {
    (p.iter().zip(y).map(|(a, b)| (a - b).powi(2)).sum::<f64>() / y.len() as f64).sqrt()
}

/// Empirical quantile with linear interpolation between order statistics (NumPy's
/// default) of the ascending `sorted`.
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * q;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(sorted.len() - 1);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// The regression part of the model file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RegressionModel {
    /// Input features, in input order (all the dataset's features).
    pub features: Vec<String>,
    /// The regressor of ln(evaluation value).
    pub value: Regressor,
    /// What it is.
    pub spec: Spec,
    /// Its cross-validated RMSE of ln r.
    pub cv_rmse: f64,
    /// Out-of-fold residuals of ln r, ascending.
    pub residuals: Vec<f64>,
    /// Central probability of the interval (0.8).
    pub coverage: f64,
    /// Lower and upper residual quantiles: ln r ∈ ln r̂ + [lo, hi] (all residuals).
    pub interval_ln: (f64, f64),
    /// Feature of the residual groups (the speed), when grouped.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub group_feature: Option<usize>,
    /// Residuals grouped by training speed (used instead of the pooled ones when present).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub groups: Vec<ResidualGroup>,
    /// Realisations per case of the training data.
    pub realisations: usize,
    /// σ_r: root mean square of the cases' ln spread over realisations (0 for one).
    pub realisation_ln_sigma: f64,
    /// One regressor of ln(ratio) per checked response ([`RESPONSE_NAMES`] order).
    pub responses: Vec<Regressor>,
}

/// The out-of-fold residuals of one training speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResidualGroup {
    /// The speed feature's value.
    pub at: f64,
    /// Residuals of ln r, ascending.
    pub residuals: Vec<f64>,
    /// Their interval quantiles.
    pub interval_ln: (f64, f64),
}

/// One prediction of the regression.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ValuePrediction {
    /// Predicted evaluation value (fraction of the limit; 1 = 100 %).
    pub value: f64,
    /// The interval (fractions).
    pub interval: (f64, f64),
    /// The interval for one single-realisation run (as `interval` when σ_r = 0).
    pub single_run_interval: (f64, f64),
    /// Probability that the value exceeds 1.
    pub p_exceed: f64,
    /// Index of the governing response in [`RESPONSE_NAMES`].
    pub governing: usize,
}

impl RegressionModel {
    /// Check dimensions and finiteness.
    pub fn check(&self) -> std::result::Result<(), String> {
        let d = self.features.len();
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        let reg_ok = |r: &Regressor| match r {
            Regressor::Boosting(b) => {
                let internal = (1usize << b.depth.min(8)) - 1;
                (1..=8).contains(&b.depth)
                    && b.feature.len() == b.trees() * internal
                    && b.threshold.len() == b.feature.len()
                    && b.leaf.len() == b.trees() << b.depth
                    && b.feature.iter().all(|&f| (f as usize) < d)
                    && b.base.is_finite()
                    && finite(&b.leaf)
                    && finite(&b.threshold)
                    && b.trend
                        .is_none_or(|(j, s)| (j as usize) < d && s.is_finite())
            }
            Regressor::Gp(g) => {
                g.scaler.mean.len() == d
                    && g.scaler.std.len() == d
                    && g.z.len() == g.alpha.len() * d
                    && finite(&g.z)
                    && finite(&g.alpha)
                    && g.gamma.is_finite()
                    && g.gamma > 0.0
            }
        };
        if d == 0 || d > 64 {
            return Err(format!("regression: {d} features (1–64 supported)"));
        }
        if !reg_ok(&self.value) || self.responses.len() != 4 || !self.responses.iter().all(reg_ok) {
            return Err("regression: a regressor's arrays do not match its features".into());
        }
        let residuals_ok = !self.residuals.is_empty()
            && finite(&self.residuals)
            && self.residuals.is_sorted()
            && self.interval_ln.0.is_finite()
            && self.interval_ln.1.is_finite()
            && self.realisation_ln_sigma.is_finite()
            && self.realisation_ln_sigma >= 0.0;
        if !residuals_ok {
            return Err("regression: residuals must be finite and ascending".into());
        }
        if self.group_feature.is_some_and(|j| j >= d)
            || self.groups.iter().any(|g| {
                g.residuals.is_empty() || !finite(&g.residuals) || !g.residuals.is_sorted()
            })
        {
            return Err("regression: a residual group is empty, unsorted or not finite".into());
        }
        Ok(())
    }

    /// Predict from one raw input row (features in `self.features` order).
    pub fn predict(&self, x: &[f64]) -> ValuePrediction {
        let l = self.value.predict(x);
        let (residuals, (lo, hi)) = match self.group_feature {
            Some(j) if !self.groups.is_empty() => {
                let g = self
                    .groups
                    .iter()
                    .min_by(|a, b| (a.at - x[j]).abs().total_cmp(&(b.at - x[j]).abs()))
                    .expect("groups are not empty");
                (&g.residuals, g.interval_ln)
            }
            _ => (&self.residuals, self.interval_ln),
        };
        let widen = |h: f64| {
            let n = self.realisations.max(1) as f64;
            (h * h + (Z90 * self.realisation_ln_sigma).powi(2) * (1.0 - 1.0 / n)).sqrt()
        };
        // Residuals e with l + e > 0, i.e. e > −l.
        let above = residuals.len() - residuals.partition_point(|&e| e <= -l);
        let mut governing = 0;
        let mut top = f64::NEG_INFINITY;
        for (i, r) in self.responses.iter().enumerate() {
            let v = r.predict(x);
            if v > top {
                top = v;
                governing = i;
            }
        }
        ValuePrediction {
            value: l.exp(),
            interval: ((l + lo).exp(), (l + hi).exp()),
            single_run_interval: ((l - widen(-lo)).exp(), (l + widen(hi)).exp()),
            p_exceed: above as f64 / residuals.len().max(1) as f64,
            governing,
        }
    }
}

/// The regression targets of a dataset file: ln(evaluation value), ln of each checked
/// ratio, and the realisation count and spread; `None` if the file has no `max_ratio`.
#[derive(Debug, Clone)]
pub struct Targets {
    pub ln_value: Vec<f64>,
    /// ln of each checked ratio, per response then row.
    pub ln_responses: Vec<Vec<f64>>,
    pub realisations: usize,
    pub realisation_ln_sigma: f64,
}

/// Read the targets from the dataset CSV at `path` (the same rows as its [`Dataset`]).
pub fn read_targets(path: &Path) -> Result<Option<Targets>> {
    let file = std::fs::File::open(path).map_err(io_err(path))?;
    let csv_err = crate::dataset::csv_error(path);
    let (mut rdr, headers) = crate::dataset::csv_with_headers(file, path)?;
    let col = |n: &str| headers.iter().position(|h| h == n);
    let Some(vc) = col(VALUE_COLUMN) else {
        return Ok(None);
    };
    let rc: Vec<usize> = RESPONSE_COLUMNS
        .iter()
        .map(|c| {
            col(c).ok_or_else(|| LearnError::MissingColumn {
                path: path.to_path_buf(),
                column: c.to_string(),
            })
        })
        .collect::<Result<_>>()?;
    let (nc, sc) = (col("realisations"), col("ln_spread"));
    let mut t = Targets {
        ln_value: Vec::new(),
        ln_responses: vec![Vec::new(); 4],
        realisations: 1,
        realisation_ln_sigma: 0.0,
    };
    let mut spread2 = 0.0;
    for (i, rec) in rdr.records().enumerate() {
        let row = i + 1;
        let rec = rec.map_err(csv_err)?;
        let positive = |name: &str, c: usize| -> Result<f64> {
            let cell = rec.get(c).unwrap_or("");
            let v = parse_finite(path, row, name, cell)?;
            if v <= 0.0 {
                return Err(LearnError::BadValue {
                    path: path.to_path_buf(),
                    row,
                    column: name.to_string(),
                    value: cell.to_string(),
                    problem: "an evaluation value must be positive".into(),
                });
            }
            Ok(v.ln())
        };
        t.ln_value.push(positive(VALUE_COLUMN, vc)?);
        for (k, &c) in rc.iter().enumerate() {
            t.ln_responses[k].push(positive(RESPONSE_COLUMNS[k], c)?);
        }
        if let Some(c) = nc {
            let v = parse_finite(path, row, "realisations", rec.get(c).unwrap_or(""))?;
            t.realisations = t.realisations.max(v as usize);
        }
        if let Some(c) = sc {
            spread2 += parse_finite(path, row, "ln_spread", rec.get(c).unwrap_or(""))?.powi(2);
        }
    }
    if !t.ln_value.is_empty() {
        t.realisation_ln_sigma = (spread2 / t.ln_value.len() as f64).sqrt();
    }
    Ok(Some(t))
}

/// Fit the regression part of the model on rows `x` (every feature of `names`).
pub fn train(
    x: ArrayView2<f64>,
    names: &[String],
    t: &Targets,
    cfg: &RegressConfig,
) -> Result<(RegressionModel, Selection)> {
    let sel = select(x, names, &t.ln_value, cfg)?;
    let spec = sel.spec();
    let value = fit_spec(x, &t.ln_value, &spec)?;
    // The governing response needs only the largest of four: the best boosting settings
    // with at most GOVERNING_TREES trees keep the prediction fast.
    let gov_spec = match sel.candidates[sel.best_boosting].spec {
        Spec::Boosting {
            depth,
            trees,
            learning_rate,
            trend,
        } => Spec::Boosting {
            depth,
            trees: trees.min(GOVERNING_TREES),
            learning_rate,
            trend,
        },
        other => other,
    };
    let responses = t
        .ln_responses
        .par_iter()
        .map(|y| fit_spec(x, y, &gov_spec))
        .collect::<Result<Vec<_>>>()?;
    let a = 0.5 * (1.0 - cfg.coverage);
    let sorted = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        let q = (quantile(&v, a), quantile(&v, 1.0 - a));
        (v, q)
    };
    let (residuals, interval_ln) = sorted(sel.residuals.clone());
    let group_feature = cfg
        .trend_feature
        .as_ref()
        .and_then(|t| names.iter().position(|n| n == t));
    let mut groups = Vec::new();
    if let Some(j) = group_feature {
        let mut at: Vec<f64> = x.column(j).to_vec();
        at.sort_by(f64::total_cmp);
        at.dedup();
        for v in at {
            let e: Vec<f64> = (0..x.nrows())
                .filter(|&i| x[[i, j]] == v)
                .map(|i| sel.residuals[i])
                .collect();
            let (residuals, interval_ln) = sorted(e);
            groups.push(ResidualGroup {
                at: v,
                residuals,
                interval_ln,
            });
        }
        if groups.iter().any(|g| g.residuals.len() < MIN_GROUP) {
            groups.clear();
        }
    }
    let group_feature = group_feature.filter(|_| !groups.is_empty());
    Ok((
        RegressionModel {
            features: names.to_vec(),
            value,
            spec,
            cv_rmse: sel.candidates[sel.best].cv_rmse,
            residuals,
            coverage: cfg.coverage,
            interval_ln,
            group_feature,
            groups,
            realisations: t.realisations,
            realisation_ln_sigma: if t.realisations > 1 {
                t.realisation_ln_sigma
            } else {
                0.0
            },
            responses,
        },
        sel,
    ))
}

/// The regression on one task: selection and fit on its training set, scored on its test.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TaskRegression {
    /// Task number 1–6.
    pub task: usize,
    /// The chosen regressor.
    pub spec: Spec,
    /// Its cross-validated RMSE of ln r on the training set.
    pub cv_rmse: f64,
    /// RMSE of ln r on the test set.
    pub test_rmse: f64,
    /// Share of test values inside the 80 % interval.
    pub coverage: f64,
    /// Share of test samples whose governing response is predicted right.
    pub governing_accuracy: f64,
    /// Share of test samples whose level is the band of the predicted value.
    pub banded_level_accuracy: f64,
    /// Test samples.
    pub n_test: usize,
    /// Per test sample: row, predicted ln r, interval of ln r.
    #[serde(skip)]
    pub predictions: Vec<(usize, f64, f64, f64)>,
}

/// The level of an evaluation value (10 % bands, 10 from 100 %), as the study labels
/// (`curvebridge_study::assess::level_of`).
pub fn level_of_value(v: f64) -> u32 {
    (10.0 * v + 1e-9).floor().clamp(0.0, 10.0) as u32
}

/// Select, fit and score the regression on every task.
pub fn evaluate_tasks(
    ds: &Dataset,
    t: &Targets,
    tasks: &[Task],
    cfg: &RegressConfig,
) -> Result<Vec<TaskRegression>> {
    tasks
        .par_iter()
        .map(|task| {
            let pick = |v: &[f64], rows: &[usize]| rows.iter().map(|&i| v[i]).collect::<Vec<_>>();
            let sub = Targets {
                ln_value: pick(&t.ln_value, &task.train),
                ln_responses: t
                    .ln_responses
                    .iter()
                    .map(|v| pick(v, &task.train))
                    .collect(),
                realisations: t.realisations,
                realisation_ln_sigma: t.realisation_ln_sigma,
            };
            let xtr: Array2<f64> = ds.x.select(Axis(0), &task.train);
            let (m, sel) = train(xtr.view(), &ds.feature_names, &sub, cfg)?;
            let mut se = 0.0;
            let (mut inside, mut gov, mut band) = (0usize, 0usize, 0usize);
            let mut predictions = Vec::with_capacity(task.test.len());
            for &i in &task.test {
                let p = m.predict(ds.x.row(i).as_slice().expect("row-major rows"));
                predictions.push((i, p.value.ln(), p.interval.0.ln(), p.interval.1.ln()));
                let l = t.ln_value[i];
                se += (p.value.ln() - l).powi(2);
                let v = l.exp();
                inside += usize::from(p.interval.0 <= v && v <= p.interval.1);
                let truth = (0..4)
                    .max_by(|&a, &b| t.ln_responses[a][i].total_cmp(&t.ln_responses[b][i]))
                    .unwrap_or(0);
                gov += usize::from(p.governing == truth);
                band += usize::from(level_of_value(p.value) == ds.levels[i]);
            }
            let nt = task.test.len().max(1) as f64;
            Ok(TaskRegression {
                task: task.id,
                spec: m.spec,
                cv_rmse: sel.candidates[sel.best].cv_rmse,
                test_rmse: (se / nt).sqrt(),
                coverage: inside as f64 / nt,
                governing_accuracy: gov as f64 / nt,
                banded_level_accuracy: band as f64 / nt,
                n_test: task.test.len(),
                predictions,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_interpolate_as_numpy() {
        // numpy.quantile([1, 2, 3, 4], [0.1, 0.9]) = [1.3, 3.7].
        let s = [1.0, 2.0, 3.0, 4.0];
        assert!((quantile(&s, 0.1) - 1.3).abs() < 1e-12);
        assert!((quantile(&s, 0.9) - 3.7).abs() < 1e-12);
    }

    #[test]
    fn levels_of_values_band_by_tenths() {
        assert_eq!(level_of_value(0.05), 0);
        assert_eq!(level_of_value(0.85), 8);
        assert_eq!(level_of_value(1.0), 10);
        assert_eq!(level_of_value(6.5), 10);
    }
}
