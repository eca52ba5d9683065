//! Sequential minimal optimisation for the C-SVC dual on a precomputed kernel matrix
//! (Platt 1998; working-set selection by second-order information, Fan, Chen & Lin 2005,
//! as in libsvm and scikit-learn's `SVC`):
//!
//! min ½ αᵀQα − eᵀα,  0 ≤ α_i ≤ C,  yᵀα = 0,  Q_ij = y_i y_j K_ij,
//!
//! stopped when the maximal KKT violation m(α) − M(α) < tol (libsvm's `eps`). The decision
//! value is f(x) = Σ_i y_i α_i K(x_i, x) − ρ.
//!
//! Why not linfa-svm's SMO for training: it recomputes the kernel matrix for every fit and
//! has no way to share it, while the grid search fits 5 one-vs-rest classifiers × 5 folds ×
//! every C on the same kernel matrix. This solver is checked against linfa-svm's decision
//! values in the tests (`ovr::tests`), and `benches/learning.rs` compares their speed.

/// Kernel value clipped below this in the quadratic coefficient (libsvm's TAU).
const TAU: f64 = 1e-12;

/// Solution of one binary problem.
#[derive(Debug, Clone)]
pub struct BinarySolution {
    /// Signed dual coefficients y_i α_i, one per training sample.
    pub coef: Vec<f64>,
    /// Offset ρ of the decision function f(x) = Σ coef_i K(x_i, x) − ρ.
    pub rho: f64,
    /// SMO iterations used.
    pub iterations: usize,
}

/// Solve the C-SVC dual for labels `y` (true = positive) on the n×n row-major kernel
/// matrix `k`, with box constraint `c` and stopping tolerance `tol`.
pub fn solve(k: &[f64], y: &[bool], c: f64, tol: f64) -> BinarySolution {
    solve_from(k, y, c, tol, None)
}

/// As [`solve`], starting from the multipliers `start` (α ≥ 0, one per sample, e.g. the
/// solution of a neighbouring problem on the same samples and labels). A start that is not
/// feasible for this C (some α > C or yᵀα ≠ 0) is ignored. The optimum is the same; only
/// the number of iterations changes.
pub fn solve_from(
    k: &[f64],
    y: &[bool],
    c: f64,
    tol: f64,
    start: Option<&[f64]>,
) -> BinarySolution {
    let n = y.len();
    assert_eq!(k.len(), n * n, "kernel matrix is n×n");
    let ys: Vec<f64> = y.iter().map(|&p| if p { 1.0 } else { -1.0 }).collect();
    let feasible = |a: &[f64]| {
        a.len() == n
            && a.iter().all(|v| (0.0..=c).contains(v))
            && a.iter().zip(&ys).map(|(a, y)| a * y).sum::<f64>().abs()
                <= 1e-9 * (1.0 + c * n as f64)
    };
    let mut alpha = match start {
        Some(a) if feasible(a) => a.to_vec(),
        _ => vec![0.0; n],
    };
    // ∇ = Qα − e.
    let mut grad = vec![-1.0; n];
    for s in 0..n {
        if alpha[s] != 0.0 {
            let ks = &k[s * n..(s + 1) * n];
            let w = ys[s] * alpha[s];
            for t in 0..n {
                grad[t] += ys[t] * w * ks[t];
            }
        }
    }
    let max_iter = (100 * n).max(10_000_000);
    let mut iterations = 0;
    let up = |a: f64, yi: f64| (yi > 0.0 && a < c) || (yi < 0.0 && a > 0.0);
    let low = |a: f64, yi: f64| (yi > 0.0 && a > 0.0) || (yi < 0.0 && a < c);
    while iterations < max_iter {
        // Select i: maximal −y_t ∇_t over I_up.
        let mut gmax = f64::NEG_INFINITY;
        let mut i = usize::MAX;
        for t in 0..n {
            if up(alpha[t], ys[t]) {
                let v = -ys[t] * grad[t];
                if v >= gmax {
                    gmax = v;
                    i = t;
                }
            }
        }
        if i == usize::MAX {
            break;
        }
        // Select j in I_low by the largest decrease of the objective.
        let ki = &k[i * n..(i + 1) * n];
        let mut gmax2 = f64::NEG_INFINITY;
        let mut j = usize::MAX;
        let mut best = f64::INFINITY;
        for t in 0..n {
            if low(alpha[t], ys[t]) {
                let v = ys[t] * grad[t];
                if v >= gmax2 {
                    gmax2 = v;
                }
                let b = gmax + v;
                if b > 0.0 {
                    let mut a = ki[i] + k[t * n + t] - 2.0 * ki[t];
                    if a <= 0.0 {
                        a = TAU;
                    }
                    let obj = -(b * b) / a;
                    if obj <= best {
                        best = obj;
                        j = t;
                    }
                }
            }
        }
        if gmax + gmax2 < tol || j == usize::MAX {
            break;
        }
        iterations += 1;
        let kj = &k[j * n..(j + 1) * n];
        let (ai_old, aj_old) = (alpha[i], alpha[j]);
        let quad = (ki[i] + kj[j] - 2.0 * ki[j]).max(TAU);
        let (mut ai, mut aj);
        if ys[i] != ys[j] {
            let delta = (-grad[i] - grad[j]) / quad;
            let diff = ai_old - aj_old;
            ai = ai_old + delta;
            aj = aj_old + delta;
            if diff > 0.0 {
                if aj < 0.0 {
                    aj = 0.0;
                    ai = diff;
                }
            } else if ai < 0.0 {
                ai = 0.0;
                aj = -diff;
            }
            if diff > 0.0 {
                if ai > c {
                    ai = c;
                    aj = c - diff;
                }
            } else if aj > c {
                aj = c;
                ai = c + diff;
            }
        } else {
            let delta = (grad[i] - grad[j]) / quad;
            let sum = ai_old + aj_old;
            ai = ai_old - delta;
            aj = aj_old + delta;
            if sum > c {
                if ai > c {
                    ai = c;
                    aj = sum - c;
                }
            } else if aj < 0.0 {
                aj = 0.0;
                ai = sum;
            }
            if sum > c {
                if aj > c {
                    aj = c;
                    ai = sum - c;
                }
            } else if ai < 0.0 {
                ai = 0.0;
                aj = sum;
            }
        }
        alpha[i] = ai;
        alpha[j] = aj;
        // ∇_t += Q_ti Δα_i + Q_tj Δα_j with Q_ti = y_t y_i K_ti.
        let di = ys[i] * (ai - ai_old);
        let dj = ys[j] * (aj - aj_old);
        for t in 0..n {
            grad[t] += ys[t] * (ki[t] * di + kj[t] * dj);
        }
    }
    // ρ: mean of y∇ over free vectors, else the middle of the feasible interval.
    let (mut ub, mut lb) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut sum_free, mut n_free) = (0.0, 0usize);
    for t in 0..n {
        let yg = ys[t] * grad[t];
        if alpha[t] >= c {
            if ys[t] < 0.0 {
                ub = ub.min(yg);
            } else {
                lb = lb.max(yg);
            }
        } else if alpha[t] <= 0.0 {
            if ys[t] > 0.0 {
                ub = ub.min(yg);
            } else {
                lb = lb.max(yg);
            }
        } else {
            n_free += 1;
            sum_free += yg;
        }
    }
    let rho = if n_free > 0 {
        sum_free / n_free as f64
    } else {
        0.5 * (ub + lb)
    };
    BinarySolution {
        coef: alpha.iter().zip(&ys).map(|(a, y)| a * y).collect(),
        rho,
        iterations,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two points ±1 on a line, linear kernel, hard margin (large C): the closed-form
    /// solution is w = 1, b = 0, α = ½ each (margin 2/‖w‖ = 2).
    #[test]
    fn two_point_hard_margin_closed_form() {
        let x = [1.0, -1.0];
        let k: Vec<f64> = (0..4).map(|p| x[p / 2] * x[p % 2]).collect();
        let s = solve(&k, &[true, false], 1e6, 1e-10);
        assert!(
            (s.coef[0] - 0.5).abs() < 1e-9 && (s.coef[1] + 0.5).abs() < 1e-9,
            "{s:?}"
        );
        assert!(s.rho.abs() < 1e-9);
    }

    /// With C below ½ both multipliers sit at the bound C.
    #[test]
    fn two_point_soft_margin_bounded() {
        let x = [1.0, -1.0];
        let k: Vec<f64> = (0..4).map(|p| x[p / 2] * x[p % 2]).collect();
        let s = solve(&k, &[true, false], 0.1, 1e-10);
        assert!((s.coef[0] - 0.1).abs() < 1e-12 && (s.coef[1] + 0.1).abs() < 1e-12);
    }
}
