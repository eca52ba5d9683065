//! Gradient-boosted regression trees (least squares; Friedman 2001, "Greedy function
//! approximation: a gradient boosting machine", Ann. Statist. 29(5), algorithm 2 "LS_Boost").
//!
//! F₀ = mean(y), or with a trend feature t (e.g. the speed) the least-squares line
//! F₀ = a + b ln x_t, so that the ensemble carries that trend beyond the training range
//! where trees alone stay flat; each round fits a regression tree of fixed depth to the residuals y − F
//! (split rule: the largest reduction of the squared error, i.e. the largest
//! S_L²/n_L + S_R²/n_R, thresholds half-way between consecutive distinct values — as
//! scikit-learn's `DecisionTreeRegressor(criterion="squared_error")`), and adds the tree's
//! leaf means times the learning rate. No subsampling: the fit is deterministic (ties:
//! the first feature, then the lowest threshold).
//!
//! Trees are stored complete (2^depth − 1 split nodes, 2^depth leaves, breadth first); a
//! node that cannot split sends every sample left (threshold `f64::MAX`, which JSON keeps). Prediction walks `depth`
//! comparisons per tree: a few µs for hundreds of trees.

use ndarray::ArrayView2;
use serde::{Deserialize, Serialize};

/// Settings of a boosted ensemble.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BoostConfig {
    /// Number of trees.
    pub trees: usize,
    /// Depth of every tree (1–8).
    pub depth: usize,
    /// Shrinkage of every tree.
    pub learning_rate: f64,
    /// Fewest samples in a leaf.
    pub min_leaf: usize,
    /// Feature of the ln trend of F₀ (its values must be positive), or `None`.
    pub trend: Option<usize>,
}

impl Default for BoostConfig {
    fn default() -> Self {
        BoostConfig {
            trees: 400,
            depth: 3,
            learning_rate: 0.05,
            min_leaf: 1,
            trend: None,
        }
    }
}

/// Trees walked side by side in [`Boosted::predict_trees`].
pub const LANES: usize = 8;

/// A fitted ensemble (on raw, unscaled inputs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Boosted {
    /// F₀: the training mean, or the intercept a of the trend.
    pub base: f64,
    /// The trend (feature, slope b of F₀ = a + b ln x_feature), if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trend: Option<(u32, f64)>,
    /// Depth of every tree.
    pub depth: usize,
    /// Split feature of every node, tree after tree (2^depth − 1 per tree).
    pub feature: Vec<u32>,
    /// Split threshold of every node: x > threshold goes right (`f64::MAX`: every sample left).
    pub threshold: Vec<f64>,
    /// Leaf values, learning rate included (2^depth per tree).
    pub leaf: Vec<f64>,
}

impl Boosted {
    /// Number of trees.
    pub fn trees(&self) -> usize {
        self.leaf.len() >> self.depth
    }

    /// The prediction for one input row.
    pub fn predict(&self, x: &[f64]) -> f64 {
        self.predict_trees(x, self.trees())
    }

    /// The prediction of the first `m` trees. [`LANES`] trees are walked side by side
    /// (their loads are independent, so their latencies overlap); the sum is taken in tree
    /// order all the same.
    pub fn predict_trees(&self, x: &[f64], m: usize) -> f64 {
        let internal = (1usize << self.depth) - 1;
        let mut f = self.base;
        if let Some((j, b)) = self.trend {
            f += b * x[j as usize].ln();
        }
        let (feature, threshold) = (
            &self.feature[..m * internal],
            &self.threshold[..m * internal],
        );
        let leaf = &self.leaf[..m << self.depth];
        let mut t = 0;
        // Node k of tree t is at t · internal + k; `internal` and the slices bound every index.
        while t + LANES <= m {
            let mut n = [0usize; LANES];
            for _ in 0..self.depth {
                for (l, nl) in n.iter_mut().enumerate() {
                    let k = (t + l) * internal + *nl;
                    let go_right = x[feature[k] as usize] > threshold[k];
                    *nl = 2 * *nl + 1 + usize::from(go_right);
                }
            }
            for (l, &nl) in n.iter().enumerate() {
                f += leaf[((t + l) << self.depth) + nl - internal];
            }
            t += LANES;
        }
        for t in t..m {
            let mut node = 0usize;
            for _ in 0..self.depth {
                let k = t * internal + node;
                node = 2 * node + 1 + usize::from(x[feature[k] as usize] > threshold[k]);
            }
            f += leaf[(t << self.depth) + node - internal];
        }
        f
    }
}

/// Fit an ensemble to rows `x` and targets `y` (the first m trees of the result are the
/// ensemble of m trees: [`Boosted::predict_trees`]).
pub fn fit(x: ArrayView2<f64>, y: &[f64], cfg: &BoostConfig) -> Boosted {
    let (n, d) = x.dim();
    assert_eq!(n, y.len(), "one target per row");
    assert!(
        n > 0 && (1..=8).contains(&cfg.depth),
        "rows and a depth of 1–8"
    );
    let depth = cfg.depth;
    let internal = (1usize << depth) - 1;
    let mean_y = y.iter().sum::<f64>() / n as f64;
    let (base, trend, f0): (f64, Option<(u32, f64)>, Vec<f64>) = match cfg.trend {
        None => (mean_y, None, vec![mean_y; n]),
        Some(j) => {
            let lx: Vec<f64> = x.column(j).iter().map(|v| v.ln()).collect();
            let mx = lx.iter().sum::<f64>() / n as f64;
            let sxx: f64 = lx.iter().map(|v| (v - mx).powi(2)).sum();
            let sxy: f64 = lx.iter().zip(y).map(|(v, w)| (v - mx) * (w - mean_y)).sum();
            let b = if sxx > 0.0 { sxy / sxx } else { 0.0 };
            let a = mean_y - b * mx;
            (
                a,
                Some((j as u32, b)),
                lx.iter().map(|v| a + b * v).collect(),
            )
        }
    };
    // Sample order of every feature (stable, so equal values keep row order).
    let cols: Vec<Vec<f64>> = (0..d).map(|j| x.column(j).to_vec()).collect();
    let order: Vec<Vec<usize>> = cols
        .iter()
        .map(|c| {
            let mut o: Vec<usize> = (0..n).collect();
            o.sort_by(|&a, &b| c[a].total_cmp(&c[b]));
            o
        })
        .collect();
    let mut f = f0;
    let mut r = vec![0.0; n];
    let mut node_of = vec![0usize; n];
    let mut out = Boosted {
        base,
        trend,
        depth,
        feature: Vec::with_capacity(cfg.trees * internal),
        threshold: Vec::with_capacity(cfg.trees * internal),
        leaf: Vec::with_capacity(cfg.trees << depth),
    };
    let width = 1usize << depth;
    let (mut tot_s, mut tot_n) = (vec![0.0; width], vec![0usize; width]);
    let (mut ls, mut ln, mut last) = (vec![0.0; width], vec![0usize; width], vec![0.0; width]);
    let mut best: Vec<(f64, u32, f64)> = vec![(f64::NEG_INFINITY, 0, f64::MAX); width];
    for _ in 0..cfg.trees {
        for i in 0..n {
            r[i] = y[i] - f[i];
        }
        node_of.fill(0);
        for level in 0..depth {
            let nn = 1usize << level;
            tot_s[..nn].fill(0.0);
            tot_n[..nn].fill(0);
            for i in 0..n {
                tot_s[node_of[i]] += r[i];
                tot_n[node_of[i]] += 1;
            }
            best[..nn].fill((f64::NEG_INFINITY, 0, f64::MAX));
            for (j, o) in order.iter().enumerate() {
                let c = &cols[j];
                ls[..nn].fill(0.0);
                ln[..nn].fill(0);
                for &i in o {
                    let nd = node_of[i];
                    let v = c[i];
                    let (nl, nt) = (ln[nd], tot_n[nd]);
                    if nl >= cfg.min_leaf && nt - nl >= cfg.min_leaf && v > last[nd] {
                        let sl = ls[nd];
                        let sr = tot_s[nd] - sl;
                        let gain = sl * sl / nl as f64 + sr * sr / (nt - nl) as f64;
                        if gain > best[nd].0 {
                            let mut t = 0.5 * (last[nd] + v);
                            if t >= v {
                                t = last[nd];
                            }
                            best[nd] = (gain, j as u32, t);
                        }
                    }
                    ls[nd] += r[i];
                    ln[nd] += 1;
                    last[nd] = v;
                }
            }
            for b in &best[..nn] {
                out.feature.push(b.1);
                out.threshold.push(b.2);
            }
            for i in 0..n {
                let b = &best[node_of[i]];
                node_of[i] = 2 * node_of[i] + usize::from(x[[i, b.1 as usize]] > b.2);
            }
        }
        tot_s.fill(0.0);
        tot_n.fill(0);
        for i in 0..n {
            tot_s[node_of[i]] += r[i];
            tot_n[node_of[i]] += 1;
        }
        let start = out.leaf.len();
        for (s, &c) in tot_s.iter().zip(&tot_n) {
            out.leaf.push(if c > 0 {
                cfg.learning_rate * s / c as f64
            } else {
                0.0
            });
        }
        for i in 0..n {
            f[i] += out.leaf[start + node_of[i]];
        }
    }
    // Nodes were pushed level by level, in node order: breadth first, as `predict` reads.
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use ndarray::Array2;

    #[test]
    fn one_stump_splits_a_step_at_the_midpoint() {
        // Closed form: y = 0 for x < 2, 1 for x ≥ 2; a depth-1 tree with learning rate 1
        // puts the split half-way (x = 1.5) and predicts each side's mean.
        let x = Array2::from_shape_vec((4, 1), vec![0.0, 1.0, 2.0, 3.0]).unwrap();
        let y = [0.0, 0.0, 1.0, 1.0];
        let cfg = BoostConfig {
            trees: 1,
            depth: 1,
            learning_rate: 1.0,
            min_leaf: 1,
            trend: None,
        };
        let m = fit(x.view(), &y, &cfg);
        assert_eq!(m.threshold, vec![1.5]);
        assert_eq!(m.predict(&[0.5]), 0.0);
        assert_eq!(m.predict(&[2.5]), 1.0);
    }

    #[test]
    fn a_pure_trend_is_carried_beyond_the_training_range() {
        // y = 2 + 3 ln x exactly: F₀ is the line, the trees add nothing, and x = 100 (outside
        // 1–10) is predicted on the line.
        let xs: Vec<f64> = (1..=10).map(f64::from).collect();
        let y: Vec<f64> = xs.iter().map(|v| 2.0 + 3.0 * v.ln()).collect();
        let x = Array2::from_shape_vec((10, 1), xs).unwrap();
        let cfg = BoostConfig {
            trend: Some(0),
            ..BoostConfig::default()
        };
        let m = fit(x.view(), &y, &cfg);
        let want = 2.0 + 3.0 * 100f64.ln();
        assert!(
            (m.predict(&[100.0]) - want).abs() < 1e-9,
            "{}",
            m.predict(&[100.0])
        );
    }

    #[test]
    fn boosting_reduces_the_training_error_and_is_deterministic() {
        // y = sin(x0) + x1², 200 rows on a grid: the training error falls with the trees.
        let n = 200;
        let mut v = Vec::new();
        let mut y = Vec::new();
        for i in 0..n {
            let a = (i % 20) as f64 / 3.0;
            let b = (i / 20) as f64 / 5.0;
            v.extend([a, b]);
            y.push(a.sin() + b * b);
        }
        let x = Array2::from_shape_vec((n, 2), v).unwrap();
        let cfg = BoostConfig::default();
        let m = fit(x.view(), &y, &cfg);
        assert_eq!(m, fit(x.view(), &y, &cfg));
        let mse = |t: usize| {
            (0..n)
                .map(|i| (m.predict_trees(&[x[[i, 0]], x[[i, 1]]], t) - y[i]).powi(2))
                .sum::<f64>()
                / n as f64
        };
        assert!(mse(400) < 0.01 * mse(0), "{} against {}", mse(400), mse(0));
        assert!(mse(400) < mse(100));
    }
}
