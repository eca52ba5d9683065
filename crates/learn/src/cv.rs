//! Choosing C and γ by stratified k-fold cross-validation on a training set (seed §4:
//! "a 5-fold cross-validation technique is utilized to determine the optimal
//! hyperparameters").
//!
//! Folds: the samples of each class (ascending level) are shuffled with a seeded ChaCha8
//! generator and dealt round-robin to the folds, the dealing continuing from class to
//! class, so every fold gets a near-equal share of every class. A class with fewer samples
//! than folds appears in fewer validation folds; a fold whose training part lacks a class
//! simply cannot predict it. Only a training set with fewer samples than folds, or with a
//! single class, is an error.
//!
//! The grid is logarithmic (default C ∈ {0.1, 1, 10, 100, 1000}, γ ∈ {0.001, 0.01, 0.1, 1,
//! 10} on standardised features); the pair with the most correct out-of-fold predictions
//! wins, ties going to the smaller C, then the smaller γ. Features are standardised once on
//! the whole training set (not per fold), so that one kernel matrix per γ serves every
//! fold, class and C.

use ndarray::ArrayView2;
use rand::SeedableRng;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{LearnError, Result};
use rayon::prelude::*;

use crate::svm::smo::BinarySolution;
use crate::svm::{kernel, ovr, smo};

/// Cross-validation settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CvConfig {
    /// Candidate box constraints C (ascending).
    pub c_grid: Vec<f64>,
    /// Candidate RBF coefficients γ (ascending), for standardised features.
    pub gamma_grid: Vec<f64>,
    /// Number of folds.
    pub folds: usize,
    /// SMO stopping tolerance (scikit-learn's `tol`).
    pub tol: f64,
    /// Seed of the fold shuffling.
    pub seed: u64,
}

impl Default for CvConfig {
    fn default() -> Self {
        CvConfig {
            c_grid: vec![0.1, 1.0, 10.0, 100.0, 1000.0],
            gamma_grid: vec![0.001, 0.01, 0.1, 1.0, 10.0],
            folds: 5,
            tol: 1e-3,
            seed: 2024,
        }
    }
}

impl CvConfig {
    /// Check the grid and fold count.
    pub fn validate(&self) -> Result<()> {
        let ok = |g: &[f64]| !g.is_empty() && g.iter().all(|v| v.is_finite() && *v > 0.0);
        if !ok(&self.c_grid) || !ok(&self.gamma_grid) {
            return Err(LearnError::Config(
                "C and γ grids must be non-empty and positive".into(),
            ));
        }
        if self.folds < 2 {
            return Err(LearnError::Config(format!(
                "{} folds: at least 2 are needed",
                self.folds
            )));
        }
        if self.tol.is_nan() || self.tol <= 0.0 {
            return Err(LearnError::Config(format!(
                "SMO tolerance {} must be positive",
                self.tol
            )));
        }
        Ok(())
    }
}

/// The chosen hyper-parameters and their cross-validated accuracy.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CvChoice {
    /// Chosen C.
    pub c: f64,
    /// Chosen γ.
    pub gamma: f64,
    /// Fraction of correct out-of-fold predictions with them.
    pub cv_accuracy: f64,
}

/// The sorted distinct labels; an error if fewer than two.
pub fn classes_of(labels: &[u32], what: &str) -> Result<Vec<u32>> {
    let mut c = labels.to_vec();
    c.sort_unstable();
    c.dedup();
    if c.len() < 2 {
        return Err(LearnError::Data(format!(
            "{what}: only {} class(es) {:?} — a classifier needs at least two",
            c.len(),
            c
        )));
    }
    Ok(c)
}

/// Fold number of every sample (see the module doc for the rule).
pub fn stratified_folds(labels: &[u32], folds: usize, seed: u64, what: &str) -> Result<Vec<usize>> {
    if labels.len() < folds {
        return Err(LearnError::Data(format!(
            "{what}: {} samples are too few for {folds}-fold cross-validation",
            labels.len()
        )));
    }
    let classes = classes_of(labels, what)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut fold = vec![0; labels.len()];
    let mut next = 0;
    for c in classes {
        let mut idx: Vec<usize> = (0..labels.len()).filter(|&i| labels[i] == c).collect();
        idx.shuffle(&mut rng);
        for i in idx {
            fold[i] = next % folds;
            next += 1;
        }
    }
    Ok(fold)
}

/// Correct out-of-fold predictions summed over the folds, for each k in `ks` (ascending)
/// using the first k columns of `z`, as `counts[k index][C index][γ index]`; `on_k` is
/// called after each k (progress).
///
/// One squared-distance matrix of all the samples grows column by column; per k and γ one
/// kernel matrix serves every fold (its training block and validation rows), class and C.
/// Each SMO starts from the solution of the same fold, class, C and γ at the previous k
/// (or, at the first k, at the previous C): the problems differ little, so this saves most
/// iterations without changing the optimum. The binary problems of a k run in parallel
/// (rayon); each is deterministic and the counts are gathered in a fixed order, so the
/// result does not depend on the thread count.
#[allow(clippy::too_many_arguments)]
pub fn cv_counts(
    z: ArrayView2<f64>,
    labels: &[u32],
    classes: &[u32],
    fold: &[usize],
    ks: &[usize],
    cfg: &CvConfig,
    on_k: &(dyn Fn() + Sync),
) -> Vec<Vec<Vec<usize>>> {
    let n = labels.len();
    let (ng, nc) = (cfg.gamma_grid.len(), cfg.c_grid.len());
    let parts: Vec<(Vec<usize>, Vec<usize>)> = (0..cfg.folds)
        .map(|f| {
            let tr = (0..n).filter(|&i| fold[i] != f).collect();
            let va = (0..n).filter(|&i| fold[i] == f).collect();
            (tr, va)
        })
        .collect();
    // Labels of each fold's training part per class.
    let ys: Vec<Vec<Vec<bool>>> = parts
        .iter()
        .map(|(tr, _)| {
            classes
                .iter()
                .map(|&c| tr.iter().map(|&i| labels[i] == c).collect())
                .collect()
        })
        .collect();
    let mut d = vec![0.0; n * n];
    let mut cols_done = 0;
    // state[γ index * folds + fold][class][C index] = α of the previous k.
    let mut state: Vec<Vec<Vec<Option<Vec<f64>>>>> =
        vec![vec![vec![None; nc]; classes.len()]; ng * cfg.folds];
    let mut out = Vec::with_capacity(ks.len());
    for &k in ks {
        for col in cols_done..k {
            let zc = z.column(col);
            for i in 0..n {
                let zi = zc[i];
                for (dij, zj) in d[i * n..(i + 1) * n].iter_mut().zip(zc.iter()) {
                    let t = zi - zj;
                    *dij += t * t;
                }
            }
        }
        cols_done = k;
        let kmats: Vec<Vec<f64>> = cfg
            .gamma_grid
            .par_iter()
            .map(|&g| kernel::rbf_symmetric(&d, n, g))
            .collect();
        // counts[γ index * folds + fold][C index]
        let cell_counts: Vec<Vec<usize>> = state
            .par_iter_mut()
            .enumerate()
            .map(|(job, st)| {
                let (gi, f) = (job / cfg.folds, job % cfg.folds);
                let (tr, va) = &parts[f];
                let kfull = &kmats[gi];
                let k_tr = kernel::sub_matrix(kfull, n, tr);
                let fits: Vec<Vec<Option<BinarySolution>>> = st
                    .par_iter_mut()
                    .zip(&ys[f])
                    .map(|(prev, y)| {
                        if !y.iter().any(|&p| p) {
                            return vec![None; nc];
                        }
                        let mut sols: Vec<Option<BinarySolution>> = Vec::with_capacity(nc);
                        for (ci, &c) in cfg.c_grid.iter().enumerate() {
                            let own = prev[ci].take();
                            let start = match (&own, ci) {
                                (Some(a), _) => Some(a.as_slice()),
                                (None, 0) => None,
                                (None, _) => prev[ci - 1].as_deref(),
                            };
                            let sol = smo::solve_from(&k_tr, y, c, cfg.tol, start);
                            prev[ci] = Some(sol.coef.iter().map(|a| a.abs()).collect());
                            sols.push(Some(sol));
                        }
                        sols
                    })
                    .collect();
                // Kernel values of the validation samples (columns) against the training
                // part (rows).
                let kt: Vec<f64> = tr
                    .iter()
                    .flat_map(|&b| va.iter().map(move |&v| kfull[v * n + b]))
                    .collect();
                let mut fits = fits;
                (0..nc)
                    .map(|ci| {
                        let fit = ovr::OvrFit {
                            classes: classes.to_vec(),
                            binaries: fits.iter_mut().map(|b| b[ci].take()).collect(),
                        };
                        let predicted = fit.predict_block(&kt, va.len());
                        predicted
                            .iter()
                            .zip(va)
                            .filter(|&(p, &v)| *p == labels[v])
                            .count()
                    })
                    .collect()
            })
            .collect();
        let mut counts = vec![vec![0usize; ng]; nc];
        for (job, cc) in cell_counts.iter().enumerate() {
            for (ci, &cnt) in cc.iter().enumerate() {
                counts[ci][job / cfg.folds] += cnt;
            }
        }
        out.push(counts);
        on_k();
    }
    out
}

/// The best (C, γ) from summed fold counts `counts[ci][gi]` over `n` samples: most correct,
/// ties to the smaller C, then the smaller γ.
pub fn choose(counts: &[Vec<usize>], cfg: &CvConfig, n: usize) -> CvChoice {
    let mut best = (0usize, 0usize, 0usize);
    let mut first = true;
    for (ci, row) in counts.iter().enumerate() {
        for (gi, &cnt) in row.iter().enumerate() {
            if first || cnt > best.2 {
                best = (ci, gi, cnt);
                first = false;
            }
        }
    }
    CvChoice {
        c: cfg.c_grid[best.0],
        gamma: cfg.gamma_grid[best.1],
        cv_accuracy: best.2 as f64 / n as f64,
    }
}

/// Grid search by cross-validation on the standardised training features `z` (all its
/// columns).
pub fn grid_search(
    z: ArrayView2<f64>,
    labels: &[u32],
    cfg: &CvConfig,
    what: &str,
) -> Result<CvChoice> {
    let classes = classes_of(labels, what)?;
    let fold = stratified_folds(labels, cfg.folds, cfg.seed, what)?;
    let total = cv_counts(z, labels, &classes, &fold, &[z.ncols()], cfg, &|| {});
    Ok(choose(&total[0], cfg, labels.len()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folds_are_stratified_and_seeded() {
        let labels: Vec<u32> = (0..53)
            .map(|i| {
                if i < 40 {
                    1
                } else if i < 50 {
                    2
                } else {
                    3
                }
            })
            .collect();
        let f = stratified_folds(&labels, 5, 1, "t").unwrap();
        assert_eq!(f, stratified_folds(&labels, 5, 1, "t").unwrap());
        for fold in 0..5 {
            let of = |c: u32| (0..53).filter(|&i| f[i] == fold && labels[i] == c).count();
            assert_eq!(of(1), 8);
            assert_eq!(of(2), 2);
        }
        // The rare class (3 samples) lands in 3 distinct folds.
        let mut rare: Vec<usize> = (50..53).map(|i| f[i]).collect();
        rare.sort();
        rare.dedup();
        assert_eq!(rare.len(), 3);
    }

    #[test]
    fn too_few_samples_or_classes_are_errors() {
        assert!(
            stratified_folds(&[1, 2, 1], 5, 0, "t")
                .unwrap_err()
                .to_string()
                .contains("too few")
        );
        assert!(
            classes_of(&[3; 9], "task 9")
                .unwrap_err()
                .to_string()
                .contains("task 9")
        );
    }
}
