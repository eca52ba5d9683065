//! Fisher score of each feature (seed eq. 13, after Gu, Li & Han 2011):
//!
//! FS(f_i) = S_b(f_i) / Σ_k S_t^(k)(f_i),
//! S_b(f_i) = Σ_k n_k (μ_i^(k) − μ_i)²,  S_t^(k)(f_i) = Σ_j (x_ij^(k) − μ_i^(k))².
//!
//! A feature with no within-class spread scores +∞ if its class means differ and 0 if the
//! feature is constant.

use ndarray::ArrayView2;

/// Fisher score of every column of `x` for the labels `y` (one per row).
pub fn fisher_scores(x: ArrayView2<f64>, y: &[u32]) -> Vec<f64> {
    assert_eq!(x.nrows(), y.len(), "one label per row");
    let mut classes: Vec<u32> = y.to_vec();
    classes.sort_unstable();
    classes.dedup();
    let n = y.len() as f64;
    (0..x.ncols())
        .map(|i| {
            let col = x.column(i);
            let mu = col.sum() / n;
            let (mut sb, mut sw) = (0.0, 0.0);
            for &c in &classes {
                let vals: Vec<f64> = col
                    .iter()
                    .zip(y)
                    .filter(|(_, l)| **l == c)
                    .map(|(v, _)| *v)
                    .collect();
                let nk = vals.len() as f64;
                let mk = vals.iter().sum::<f64>() / nk;
                sb += nk * (mk - mu).powi(2);
                sw += vals.iter().map(|v| (v - mk).powi(2)).sum::<f64>();
            }
            if sw > 0.0 {
                sb / sw
            } else if sb > 0.0 {
                f64::INFINITY
            } else {
                0.0
            }
        })
        .collect()
}

/// Feature indices sorted by decreasing score (ties: lower index first).
pub fn ranking(scores: &[f64]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..scores.len()).collect();
    idx.sort_by(|&a, &b| scores[b].total_cmp(&scores[a]).then(a.cmp(&b)));
    idx
}

#[cfg(test)]
mod tests {
    use super::*;
    use ndarray::array;

    /// Hand-computed example (seed eq. 13). Feature 0: classes {1,3} and {5,7}:
    /// μ = 4, μ₁ = 2, μ₂ = 6, S_b = 2·4 + 2·4 = 16, S_w = 2 + 2 = 4 → FS = 4.
    /// Feature 1: values 1,2,1,2 → μ₁ = μ₂ = 1.5 → S_b = 0 → FS = 0.
    /// Feature 2: three classes {0,2} {4} {10}: μ = 4, S_b = 2·9 + 0 + 36 = 54, S_w = 2 → 27.
    #[test]
    fn fisher_score_matches_hand_computation() {
        let x = array![
            [1.0, 1.0, 0.0],
            [3.0, 2.0, 2.0],
            [5.0, 1.0, 4.0],
            [7.0, 2.0, 10.0]
        ];
        let s = fisher_scores(x.view(), &[0, 0, 1, 1]);
        assert!((s[0] - 4.0).abs() < 1e-12, "{s:?}");
        assert!(s[1].abs() < 1e-12);
        let s3 = fisher_scores(x.view(), &[0, 0, 1, 2]);
        assert!((s3[2] - 27.0).abs() < 1e-12, "{s3:?}");
        assert_eq!(ranking(&[0.5, 2.0, 0.5, f64::INFINITY]), vec![3, 1, 0, 2]);
    }

    #[test]
    fn fisher_score_degenerate_features() {
        let x = array![[1.0, 3.0], [1.0, 3.0], [1.0, 4.0]];
        let s = fisher_scores(x.view(), &[1, 1, 2]);
        assert_eq!(s[0], 0.0);
        assert_eq!(s[1], f64::INFINITY);
    }
}
