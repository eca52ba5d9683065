//! The RBF kernel K(x, x′) = exp(−γ ‖x − x′‖²) (seed §3.3), on standardised features,
//! computed as dense matrices that the grid search shares across classes, folds and C.

use ndarray::ArrayView2;

/// Row-major n×n matrix of squared Euclidean distances between the rows of `z`.
pub fn sq_dists(z: ArrayView2<f64>) -> Vec<f64> {
    let n = z.nrows();
    let mut d = vec![0.0; n * n];
    for i in 0..n {
        let zi = z.row(i);
        for j in (i + 1)..n {
            let s: f64 = zi
                .iter()
                .zip(z.row(j))
                .map(|(a, b)| (a - b) * (a - b))
                .sum();
            d[i * n + j] = s;
            d[j * n + i] = s;
        }
    }
    d
}

/// Row-major na×nb matrix of squared distances between the rows of `a` and of `b`.
pub fn cross_sq_dists(a: ArrayView2<f64>, b: ArrayView2<f64>) -> Vec<f64> {
    let mut d = Vec::with_capacity(a.nrows() * b.nrows());
    for ai in a.rows() {
        for bj in b.rows() {
            d.push(ai.iter().zip(bj).map(|(x, y)| (x - y) * (x - y)).sum());
        }
    }
    d
}

/// exp(−γ d) element-wise.
pub fn rbf(sq: &[f64], gamma: f64) -> Vec<f64> {
    sq.iter().map(|d| (-gamma * d).exp()).collect()
}

/// The sub-matrix of the row-major n×n matrix `k` on rows and columns `idx`.
pub fn sub_matrix(k: &[f64], n: usize, idx: &[usize]) -> Vec<f64> {
    let mut s = Vec::with_capacity(idx.len() * idx.len());
    for &i in idx {
        let row = &k[i * n..(i + 1) * n];
        s.extend(idx.iter().map(|&j| row[j]));
    }
    s
}
