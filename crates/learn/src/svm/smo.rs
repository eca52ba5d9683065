//! Sequential minimal optimisation for the C-SVC dual on a precomputed kernel matrix
//! (Platt 1998; working-set selection by second-order information, Fan, Chen & Lin 2005,
//! as in libsvm and scikit-learn's `SVC`):
//!
//! min ½ αᵀQα − eᵀα,  0 ≤ α_i ≤ C,  yᵀα = 0,  Q_ij = y_i y_j K_ij,
//!
//! stopped when the maximal KKT violation m(α) − M(α) < tol (libsvm's `eps`). The decision
//! value is f(x) = Σ_i y_i α_i K(x_i, x) − ρ. Bounded variables that cannot re-enter a
//! working set are shrunk from the active set every min(n, 1000) iterations, and the full
//! gradient is rebuilt before the final optimality check (libsvm's shrinking heuristic,
//! Joachims 1999; it changes the path, not the optimum).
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
    // Ḡ_t = Σ_{s: α_s = C} C Q_ts, to rebuild the gradient of shrunk variables.
    let mut gbar = vec![0.0; n];
    for s in 0..n {
        if alpha[s] >= c {
            let ks = &k[s * n..(s + 1) * n];
            for t in 0..n {
                gbar[t] += ys[t] * ys[s] * c * ks[t];
            }
        }
    }
    let max_iter = (100 * n).max(10_000_000);
    let diag: Vec<f64> = (0..n).map(|t| k[t * n + t]).collect();
    let mut iterations = 0;
    let mut active: Vec<usize> = (0..n).collect();
    let mut unshrunk = false;
    let mut counter = n.min(1000) + 1;
    while iterations < max_iter {
        counter -= 1;
        if counter == 0 {
            counter = n.min(1000);
            let (g1, g2) = max_violations(&active, &alpha, &grad, &ys, c);
            if !unshrunk && g1 + g2 <= 10.0 * tol {
                unshrunk = true;
                reconstruct_gradient(k, &ys, &alpha, &gbar, &mut grad, &active, c);
                active = (0..n).collect();
            }
            active.retain(|&t| !shrinkable(alpha[t], ys[t], grad[t], g1, g2, c));
        }
        let (i, j) = match select_pair(k, &diag, &active, &alpha, &grad, &ys, c, tol) {
            Some(p) => p,
            None if active.len() < n => {
                // Optimal on the active set: check on all variables.
                reconstruct_gradient(k, &ys, &alpha, &gbar, &mut grad, &active, c);
                active = (0..n).collect();
                match select_pair(k, &diag, &active, &alpha, &grad, &ys, c, tol) {
                    Some(p) => {
                        counter = 1;
                        p
                    }
                    None => break,
                }
            }
            None => break,
        };
        iterations += 1;
        let ki = &k[i * n..(i + 1) * n];
        let kj = &k[j * n..(j + 1) * n];
        let (ai_old, aj_old) = (alpha[i], alpha[j]);
        let (ai, aj) = pair_update(
            ai_old,
            aj_old,
            ys[i] != ys[j],
            grad[i],
            grad[j],
            ki[i] + kj[j] - 2.0 * ki[j],
            c,
        );
        alpha[i] = ai;
        alpha[j] = aj;
        // ∇_t += Q_ti Δα_i + Q_tj Δα_j with Q_ti = y_t y_i K_ti, on the active set.
        let di = ys[i] * (ai - ai_old);
        let dj = ys[j] * (aj - aj_old);
        for &t in &active {
            grad[t] += ys[t] * (ki[t] * di + kj[t] * dj);
        }
        // Ḡ follows the changes of upper-bound membership.
        for (idx, old, new, row) in [(i, ai_old, ai, ki), (j, aj_old, aj, kj)] {
            let (was, is) = (old >= c, new >= c);
            if was != is {
                let w = if is { c } else { -c } * ys[idx];
                for t in 0..n {
                    gbar[t] += ys[t] * w * row[t];
                }
            }
        }
    }
    if active.len() < n {
        reconstruct_gradient(k, &ys, &alpha, &gbar, &mut grad, &active, c);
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

/// The new (α_i, α_j) of the analytic two-variable step (libsvm's update, clipped to the
/// box); `opposite` when y_i ≠ y_j, `quad` = K_ii + K_jj − 2K_ij.
fn pair_update(
    ai_old: f64,
    aj_old: f64,
    opposite: bool,
    gi: f64,
    gj: f64,
    quad: f64,
    c: f64,
) -> (f64, f64) {
    let quad = quad.max(TAU);
    let (mut ai, mut aj);
    if opposite {
        let delta = (-gi - gj) / quad;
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
        let delta = (gi - gj) / quad;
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
    (ai, aj)
}

/// (max over I_up of −y∇, max over I_low of y∇) on the active set.
fn max_violations(active: &[usize], alpha: &[f64], grad: &[f64], ys: &[f64], c: f64) -> (f64, f64) {
    let (mut g1, mut g2) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
    for &t in active {
        let v = ys[t] * grad[t];
        if (ys[t] > 0.0 && alpha[t] < c) || (ys[t] < 0.0 && alpha[t] > 0.0) {
            g1 = g1.max(-v);
        }
        if (ys[t] > 0.0 && alpha[t] > 0.0) || (ys[t] < 0.0 && alpha[t] < c) {
            g2 = g2.max(v);
        }
    }
    (g1, g2)
}

/// libsvm's `be_shrunk`: a bounded variable that cannot enter the next working set.
fn shrinkable(a: f64, y: f64, g: f64, g1: f64, g2: f64, c: f64) -> bool {
    if a >= c {
        if y > 0.0 { -g > g1 } else { -g > g2 }
    } else if a <= 0.0 {
        if y > 0.0 { g > g2 } else { g > g1 }
    } else {
        false
    }
}

/// Rebuild ∇ of the variables outside `active` (all at a bound): Ḡ − 1 + Σ_free α_s Q_s·.
fn reconstruct_gradient(
    k: &[f64],
    ys: &[f64],
    alpha: &[f64],
    gbar: &[f64],
    grad: &mut [f64],
    active: &[usize],
    c: f64,
) {
    let n = ys.len();
    if active.len() == n {
        return;
    }
    let mut is_active = vec![false; n];
    for &t in active {
        is_active[t] = true;
    }
    let inactive: Vec<usize> = (0..n).filter(|&t| !is_active[t]).collect();
    for &t in &inactive {
        grad[t] = gbar[t] - 1.0;
    }
    for &s in active {
        if alpha[s] > 0.0 && alpha[s] < c {
            let ks = &k[s * n..(s + 1) * n];
            let w = ys[s] * alpha[s];
            for &t in &inactive {
                grad[t] += ys[t] * w * ks[t];
            }
        }
    }
}

/// Working-set selection (Fan et al. 2005, WSS 2) on the active set; `None` when the
/// maximal violation is below `tol`.
#[allow(clippy::too_many_arguments)]
fn select_pair(
    k: &[f64],
    diag: &[f64],
    active: &[usize],
    alpha: &[f64],
    grad: &[f64],
    ys: &[f64],
    c: f64,
    tol: f64,
) -> Option<(usize, usize)> {
    let mut gmax = f64::NEG_INFINITY;
    let mut i = usize::MAX;
    for &t in active {
        if (ys[t] > 0.0 && alpha[t] < c) || (ys[t] < 0.0 && alpha[t] > 0.0) {
            let v = -ys[t] * grad[t];
            if v >= gmax {
                gmax = v;
                i = t;
            }
        }
    }
    if i == usize::MAX {
        return None;
    }
    let n = diag.len();
    let ki = &k[i * n..(i + 1) * n];
    let mut gmax2 = f64::NEG_INFINITY;
    let mut j = usize::MAX;
    // Maximise b²/a (the objective decrease) without dividing: b²·a_best ≥ b_best²·a.
    let (mut bb_best, mut a_best) = (0.0f64, 1.0f64);
    for &t in active {
        if (ys[t] > 0.0 && alpha[t] > 0.0) || (ys[t] < 0.0 && alpha[t] < c) {
            let v = ys[t] * grad[t];
            if v >= gmax2 {
                gmax2 = v;
            }
            let b = gmax + v;
            if b > 0.0 {
                let mut a = ki[i] + diag[t] - 2.0 * ki[t];
                if a <= 0.0 {
                    a = TAU;
                }
                let bb = b * b;
                if bb * a_best >= bb_best * a {
                    bb_best = bb;
                    a_best = a;
                    j = t;
                }
            }
        }
    }
    if gmax + gmax2 < tol || j == usize::MAX {
        return None;
    }
    Some((i, j))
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
