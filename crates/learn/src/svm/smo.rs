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
//! How it is fast without changing a bit of the result (`smo_reference` holds the plain
//! form; the tests require equal iterations, coefficients and ρ):
//! - it keeps G = y∇ (y = ±1, so every product by y is an exact sign change);
//! - the active variables are packed in a contiguous working set (ascending index, the plain
//!   form's order) with their own copy of the kernel block, rebuilt only when shrinking
//!   changes the set, so the per-iteration loops run over contiguous slices;
//! - the two scans of the pair selection and the gradient update run four lanes wide on
//!   AVX2 CPUs ([`super::select`]) with the plain form's exact comparisons and tie rule
//!   (the last maximiser in index order): j maximises b²/q, b = m(α) + G_t, as libsvm's
//!   `−obj_diff`; the gradient update also finds the next first index in the same pass, and
//!   the rest of the solver is compiled for AVX2 too (plain adds and multiplies, no fused
//!   multiply-add: the same bits as the portable build).
//!
//! Why not linfa-svm's SMO for training: it recomputes the kernel matrix for every fit and
//! has no way to share it, while the grid search fits one-vs-rest classifiers × folds ×
//! every C on the same kernel matrix. This solver is checked against linfa-svm's decision
//! values in the tests (`ovr::tests`), and `benches/learning.rs` compares their speed.

use super::select;

/// Kernel value clipped below this in the quadratic coefficient (libsvm's TAU).
pub(super) const TAU: f64 = 1e-12;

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

/// ±1 labels.
pub(super) fn signs(y: &[bool]) -> Vec<f64> {
    y.iter().map(|&p| if p { 1.0 } else { -1.0 }).collect()
}

/// The starting multipliers: `start` if it is feasible for this C (0 ≤ α ≤ C, yᵀα = 0),
/// else zero.
pub(super) fn start_alpha(start: Option<&[f64]>, ys: &[f64], c: f64) -> Vec<f64> {
    let n = ys.len();
    let feasible = |a: &[f64]| {
        a.len() == n
            && a.iter().all(|v| (0.0..=c).contains(v))
            && a.iter().zip(ys).map(|(a, y)| a * y).sum::<f64>().abs()
                <= 1e-9 * (1.0 + c * n as f64)
    };
    match start {
        Some(a) if feasible(a) => a.to_vec(),
        _ => vec![0.0; n],
    }
}

/// ρ from the final y∇: mean of y∇ over free vectors, else the middle of the feasible
/// interval (libsvm's `calculate_rho`).
pub(super) fn rho_of(alpha: &[f64], yg: impl Fn(usize) -> f64, ys: &[f64], c: f64) -> f64 {
    let (mut ub, mut lb) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut sum_free, mut n_free) = (0.0, 0usize);
    for t in 0..ys.len() {
        let v = yg(t);
        if alpha[t] >= c {
            if ys[t] < 0.0 {
                ub = ub.min(v);
            } else {
                lb = lb.max(v);
            }
        } else if alpha[t] <= 0.0 {
            if ys[t] > 0.0 {
                ub = ub.min(v);
            } else {
                lb = lb.max(v);
            }
        } else {
            n_free += 1;
            sum_free += v;
        }
    }
    if n_free > 0 {
        sum_free / n_free as f64
    } else {
        0.5 * (ub + lb)
    }
}

/// Whether variable t is in I_up (it may move up along y) and in I_low.
fn up_low(a: f64, y: f64, c: f64) -> (bool, bool) {
    (
        (y > 0.0 && a < c) || (y < 0.0 && a > 0.0),
        (y > 0.0 && a > 0.0) || (y < 0.0 && a < c),
    )
}

/// The state of one solve: full-index arrays and the packed working set. `AVX`: the scans'
/// four-lane forms (only built by [`solve_avx2`], after the CPU check).
struct Solver<'a, const AVX: bool> {
    k: &'a [f64],
    n: usize,
    c: f64,
    ys: Vec<f64>,
    /// α, full index.
    alpha: Vec<f64>,
    /// G = y∇, full index (up to date on the active set only between [`Solver::sync`]s).
    yg: Vec<f64>,
    /// y Ḡ with Ḡ_t = Σ_{s: α_s = C} C Q_ts (to rebuild shrunk gradients).
    ygbar: Vec<f64>,
    /// Active variables, ascending.
    active: Vec<usize>,
    /// Packed working set: G, α, y, K_tt, I_up, I_low per active position.
    w_yg: Vec<f64>,
    w_alpha: Vec<f64>,
    w_ys: Vec<f64>,
    w_diag: Vec<f64>,
    w_up: Vec<u64>,
    w_low: Vec<u64>,
    /// Kernel block of the active set (empty when every variable is active: `k` serves).
    w_k: Vec<f64>,
    /// Scratch of the second-index scan.
    w_score: Vec<f64>,
    /// The next first index (position, m(α)) found by the last step's fused scan; `None`
    /// when the working set changed since.
    next_first: Option<Option<(usize, f64)>>,
}

impl<'a, const AVX: bool> Solver<'a, AVX> {
    #[inline(always)]
    fn new(k: &'a [f64], y: &[bool], c: f64, start: Option<&[f64]>) -> Solver<'a, AVX> {
        let n = y.len();
        let ys = signs(y);
        let alpha = start_alpha(start, &ys, c);
        // G = y(Qα − e): −y, plus Σ_s y_s α_s K_s· (Q_ts = y_t y_s K_ts).
        let mut yg: Vec<f64> = ys.iter().map(|y| -y).collect();
        let mut ygbar = vec![0.0; n];
        for s in 0..n {
            let ks = &k[s * n..(s + 1) * n];
            if alpha[s] != 0.0 {
                let w = ys[s] * alpha[s];
                for (g, kv) in yg.iter_mut().zip(ks) {
                    *g += w * kv;
                }
            }
        }
        for s in 0..n {
            if alpha[s] >= c {
                let ks = &k[s * n..(s + 1) * n];
                let w = ys[s] * c;
                for (g, kv) in ygbar.iter_mut().zip(ks) {
                    *g += w * kv;
                }
            }
        }
        let mut s = Solver {
            k,
            n,
            c,
            ys,
            alpha,
            yg,
            ygbar,
            active: (0..n).collect(),
            w_yg: Vec::with_capacity(n),
            w_alpha: Vec::with_capacity(n),
            w_ys: Vec::with_capacity(n),
            w_diag: Vec::with_capacity(n),
            w_up: Vec::with_capacity(n),
            w_low: Vec::with_capacity(n),
            w_k: Vec::new(),
            w_score: Vec::with_capacity(n),
            next_first: None,
        };
        s.pack();
        s
    }

    /// Copy the active variables into the working set, their kernel block gathered from
    /// the full matrix.
    #[inline(always)]
    fn pack(&mut self) {
        self.pack_vars();
        self.w_k.clear();
        if self.active.len() < self.n {
            self.gather_k();
        }
    }

    /// Copy the active variables' α, G, y, K_tt and set memberships into the working set.
    #[inline(always)]
    fn pack_vars(&mut self) {
        let (n, c) = (self.n, self.c);
        self.w_yg.clear();
        self.w_alpha.clear();
        self.w_ys.clear();
        self.w_diag.clear();
        self.w_up.clear();
        self.w_low.clear();
        for &t in &self.active {
            let (a, y) = (self.alpha[t], self.ys[t]);
            self.w_yg.push(self.yg[t]);
            self.w_alpha.push(a);
            self.w_ys.push(y);
            self.w_diag.push(self.k[t * n + t]);
            let (u, l) = up_low(a, y, c);
            self.w_up.push(select::mask(u));
            self.w_low.push(select::mask(l));
        }
        self.next_first = None;
    }

    /// The kernel block of the active set, gathered from the full matrix into `w_k`.
    #[inline(always)]
    fn gather_k(&mut self) {
        let n = self.n;
        for &s in &self.active {
            let row = &self.k[s * n..(s + 1) * n];
            self.w_k.extend(self.active.iter().map(|&t| row[t]));
        }
    }

    /// The kernel block after the working set of `before` positions kept those in `kept`
    /// (ascending): gathered from the full matrix if the set was full, else the old block
    /// compacted in place (the same values, read from the smaller, cache-resident block;
    /// every element moves to an index no larger than its own, in increasing order).
    #[inline(always)]
    fn shrink_k(&mut self, kept: &[usize], before: usize) {
        if before == self.n {
            self.w_k.clear();
            self.gather_k();
            return;
        }
        let a = kept.len();
        let w = &mut self.w_k[..before * before];
        for (r, &pr) in kept.iter().enumerate() {
            let (src, dst) = (pr * before, r * a);
            for (c, &pc) in kept.iter().enumerate() {
                w[dst + c] = w[src + pc];
            }
        }
        self.w_k.truncate(a * a);
    }

    /// Write the working set's α and G back to the full arrays.
    #[inline(always)]
    fn sync(&mut self) {
        for (p, &t) in self.active.iter().enumerate() {
            self.alpha[t] = self.w_alpha[p];
            self.yg[t] = self.w_yg[p];
        }
    }

    /// Kernel row of active position p over the active positions.
    #[inline(always)]
    fn w_row(&self, p: usize) -> &[f64] {
        let a = self.active.len();
        if a == self.n {
            &self.k[p * a..(p + 1) * a]
        } else {
            &self.w_k[p * a..(p + 1) * a]
        }
    }

    /// (max over I_up of −G, max over I_low of G) on the working set.
    #[inline(always)]
    fn max_violations(&self) -> (f64, f64) {
        let (mut g1, mut g2) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
        for p in 0..self.w_yg.len() {
            let v = self.w_yg[p];
            if self.w_up[p] != 0 {
                g1 = g1.max(-v);
            }
            if self.w_low[p] != 0 {
                g2 = g2.max(v);
            }
        }
        (g1, g2)
    }

    /// Rebuild G of the variables outside the active set (all at a bound):
    /// yḠ − y + Σ_{free s} y_s α_s K_s·. Needs [`Solver::sync`] first.
    #[inline(always)]
    fn reconstruct_gradient(&mut self) {
        let n = self.n;
        if self.active.len() == n {
            return;
        }
        let mut is_active = vec![false; n];
        for &t in &self.active {
            is_active[t] = true;
        }
        let inactive: Vec<usize> = (0..n).filter(|&t| !is_active[t]).collect();
        for &t in &inactive {
            self.yg[t] = self.ygbar[t] - self.ys[t];
        }
        for &s in &self.active {
            if self.alpha[s] > 0.0 && self.alpha[s] < self.c {
                let ks = &self.k[s * n..(s + 1) * n];
                let w = self.ys[s] * self.alpha[s];
                for &t in &inactive {
                    self.yg[t] += w * ks[t];
                }
            }
        }
    }

    /// Make every variable active again (rebuilding the shrunk gradients).
    #[inline(always)]
    fn unshrink(&mut self) {
        self.sync();
        self.reconstruct_gradient();
        self.active = (0..self.n).collect();
        self.pack();
    }

    /// The shrinking step: unshrink once near the optimum, then drop the variables that
    /// cannot enter the next working set.
    #[inline(always)]
    fn shrink(&mut self, unshrunk: &mut bool, tol: f64) {
        let (g1, g2) = self.max_violations();
        if !*unshrunk && g1 + g2 <= 10.0 * tol {
            *unshrunk = true;
            self.unshrink();
        }
        let before = self.active.len();
        let keep: Vec<bool> = (0..before)
            .map(|p| {
                let g = self.w_ys[p] * self.w_yg[p];
                !shrinkable(self.w_alpha[p], self.w_ys[p], g, g1, g2, self.c)
            })
            .collect();
        if keep.iter().all(|&k| k) {
            return;
        }
        self.sync();
        let kept: Vec<usize> = (0..before).filter(|&p| keep[p]).collect();
        self.active = kept.iter().map(|&p| self.active[p]).collect();
        self.pack_vars();
        self.shrink_k(&kept, before);
    }

    /// Working-set selection (Fan et al. 2005, WSS 2) on the working set: positions (i, j),
    /// `None` when the maximal violation m(α) − M(α) is below `tol`.
    #[inline(always)]
    fn select_pair(&mut self, tol: f64) -> Option<(usize, usize)> {
        let first = match self.next_first.take() {
            Some(f) => f,
            // SAFETY: AVX only after the CPU check (see the struct).
            None => unsafe { select::first_index::<AVX>(&self.w_yg, &self.w_up) },
        };
        let (i, gmax) = first?;
        let a = self.active.len();
        let ki = if a == self.n {
            &self.k[i * a..(i + 1) * a]
        } else {
            &self.w_k[i * a..(i + 1) * a]
        };
        // SAFETY: AVX only after the CPU check (see the struct).
        let (j, gmax2) = unsafe {
            select::second_index::<AVX>(
                &self.w_yg,
                &self.w_low,
                &self.w_diag,
                ki,
                ki[i],
                gmax,
                &mut self.w_score,
            )
        };
        if gmax + gmax2 < tol {
            return None;
        }
        Some((i, j?))
    }

    /// The analytic step on the pair at positions (i, j) and the gradient update.
    #[inline(always)]
    fn step(&mut self, i: usize, j: usize) {
        let (c, n) = (self.c, self.n);
        let a = self.w_yg.len();
        let (yi, yj) = (self.w_ys[i], self.w_ys[j]);
        let (ai_old, aj_old) = (self.w_alpha[i], self.w_alpha[j]);
        let (ai, aj) = {
            let (ki, kj) = (self.w_row(i), self.w_row(j));
            pair_update(
                ai_old,
                aj_old,
                yi != yj,
                yi * self.w_yg[i],
                yj * self.w_yg[j],
                ki[i] + kj[j] - 2.0 * ki[j],
                c,
            )
        };
        self.w_alpha[i] = ai;
        self.w_alpha[j] = aj;
        for (p, alpha) in [(i, ai), (j, aj)] {
            let (u, l) = up_low(alpha, self.w_ys[p], c);
            self.w_up[p] = select::mask(u);
            self.w_low[p] = select::mask(l);
        }
        // G_t += K_ti y_i Δα_i + K_tj y_j Δα_j on the working set.
        let di = yi * (ai - ai_old);
        let dj = yj * (aj - aj_old);
        {
            let full = a == n;
            let (ki, kj) = if full {
                (&self.k[i * a..(i + 1) * a], &self.k[j * a..(j + 1) * a])
            } else {
                (&self.w_k[i * a..(i + 1) * a], &self.w_k[j * a..(j + 1) * a])
            };
            // SAFETY: AVX only after the CPU check (see the struct).
            self.next_first = Some(unsafe {
                select::update_then_first_index::<AVX>(&mut self.w_yg, &self.w_up, ki, kj, di, dj)
            });
        }
        // Ḡ follows the changes of upper-bound membership (full rows).
        for (p, old, new) in [(i, ai_old, ai), (j, aj_old, aj)] {
            let (was, is) = (old >= c, new >= c);
            if was != is {
                let t = self.active[p];
                let w = if is { c } else { -c } * self.ys[t];
                let row = &self.k[t * n..(t + 1) * n];
                for (g, kv) in self.ygbar.iter_mut().zip(row) {
                    *g += w * kv;
                }
            }
        }
    }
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
    #[cfg(target_arch = "x86_64")]
    if select::avx2() {
        // SAFETY: the CPU supports AVX2 (checked just above).
        return unsafe { solve_avx2(k, y, c, tol, start) };
    }
    solve_impl::<false>(k, y, c, tol, start)
}

/// [`solve_impl`] compiled for AVX2, with the scans' four-lane forms inlined: the loops run
/// four lanes wide, with the same plain adds and multiplies (no fused multiply-add), so the
/// same bits.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn solve_avx2(
    k: &[f64],
    y: &[bool],
    c: f64,
    tol: f64,
    start: Option<&[f64]>,
) -> BinarySolution {
    solve_impl::<true>(k, y, c, tol, start)
}

/// The solve; `AVX` only where the CPU has AVX2.
#[inline(always)]
fn solve_impl<const AVX: bool>(
    k: &[f64],
    y: &[bool],
    c: f64,
    tol: f64,
    start: Option<&[f64]>,
) -> BinarySolution {
    let n = y.len();
    assert_eq!(k.len(), n * n, "kernel matrix is n×n");
    let mut s = Solver::<AVX>::new(k, y, c, start);
    let max_iter = (100 * n).max(10_000_000);
    let mut iterations = 0;
    let mut unshrunk = false;
    let mut counter = n.min(1000) + 1;
    while iterations < max_iter {
        counter -= 1;
        if counter == 0 {
            counter = n.min(1000);
            s.shrink(&mut unshrunk, tol);
        }
        let (i, j) = match s.select_pair(tol) {
            Some(p) => p,
            None if s.active.len() < n => {
                // Optimal on the active set: check on all variables.
                s.unshrink();
                match s.select_pair(tol) {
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
        s.step(i, j);
    }
    s.sync();
    if s.active.len() < n {
        s.reconstruct_gradient();
    }
    let rho = rho_of(&s.alpha, |t| s.yg[t], &s.ys, c);
    BinarySolution {
        coef: s.alpha.iter().zip(&s.ys).map(|(a, y)| a * y).collect(),
        rho,
        iterations,
    }
}

/// The new (α_i, α_j) of the analytic two-variable step (libsvm's update, clipped to the
/// box); `opposite` when y_i ≠ y_j, `quad` = K_ii + K_jj − 2K_ij.
pub(super) fn pair_update(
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

/// libsvm's `be_shrunk`: a bounded variable that cannot enter the next working set.
pub(super) fn shrinkable(a: f64, y: f64, g: f64, g1: f64, g2: f64, c: f64) -> bool {
    if a >= c {
        if y > 0.0 { -g > g1 } else { -g > g2 }
    } else if a <= 0.0 {
        if y > 0.0 { g > g2 } else { g > g1 }
    } else {
        false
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

    /// The packed solver against the plain form (`smo_reference`), bit for bit: equal
    /// iterations, coefficients and ρ, cold and warm-started, over C from 0.1 to 1000 (the
    /// large C shrink, unshrink and re-check the full set many times).
    #[test]
    fn packed_solver_equals_plain_form_bit_for_bit() {
        use crate::svm::{kernel, smo_reference};
        let ds = crate::synthetic::dataset(150, 5, 4, 11);
        let z = crate::scaler::Scaler::fit(ds.x.view()).transform(ds.x.view());
        let d2 = kernel::sq_dists(z.view());
        let mut shrunk_runs = 0;
        for gamma in [0.01, 0.3, 3.0] {
            let k = kernel::rbf(&d2, gamma);
            for cl in 0..4u32 {
                let y: Vec<bool> = ds.levels.iter().map(|&l| l == cl).collect();
                let mut prev: Option<Vec<f64>> = None;
                for c in [0.1, 1.0, 10.0, 100.0, 1000.0] {
                    let start = prev.as_deref();
                    let fast = solve_from(&k, &y, c, 1e-3, start);
                    let plain = smo_reference::solve_from(&k, &y, c, 1e-3, start);
                    assert_eq!(
                        fast.iterations, plain.iterations,
                        "γ={gamma} C={c} class {cl}"
                    );
                    assert_eq!(fast.rho.to_bits(), plain.rho.to_bits(), "γ={gamma} C={c}");
                    assert!(
                        fast.coef
                            .iter()
                            .zip(&plain.coef)
                            .all(|(a, b)| a.to_bits() == b.to_bits()),
                        "γ={gamma} C={c} class {cl}: coefficients differ"
                    );
                    shrunk_runs += usize::from(fast.iterations > 150);
                    prev = Some(fast.coef.iter().map(|a| a.abs()).collect());
                }
            }
        }
        assert!(
            shrunk_runs > 5,
            "only {shrunk_runs} runs long enough to shrink"
        );
    }
}
