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

/// exp(−γ d) element-wise for a symmetric n×n matrix `sq` (as [`sq_dists`] gives): one
/// exponential per pair i ≤ j, mirrored, so the same values as [`rbf`] at half the cost.
pub fn rbf_symmetric(sq: &[f64], n: usize, gamma: f64) -> Vec<f64> {
    assert_eq!(sq.len(), n * n, "n×n matrix");
    let mut k = vec![0.0; n * n];
    for i in 0..n {
        for j in i..n {
            k[i * n + j] = (-gamma * sq[i * n + j]).exp();
        }
        for j in 0..i {
            k[i * n + j] = k[j * n + i];
        }
    }
    k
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The symmetric form equals the element-wise one bit for bit on a distance matrix
    /// (exactly symmetric, as (a − b)² = (b − a)²).
    #[test]
    fn symmetric_rbf_equals_elementwise() {
        let ds = crate::synthetic::dataset(37, 4, 3, 5);
        let d = sq_dists(ds.x.view());
        for gamma in [0.001, 0.3, 10.0] {
            let (a, b) = (rbf(&d, gamma), rbf_symmetric(&d, 37, gamma));
            assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
        }
    }
}
