//! Gaussian-process regression with an RBF kernel, posterior mean only (Rasmussen &
//! Williams 2006, "Gaussian Processes for Machine Learning", eq. 2.25 and algorithm 2.1):
//! on standardised inputs z, f(z) = ȳ + Σᵢ αᵢ exp(−γ‖zᵢ − z‖²) with
//! α = (K + λI)⁻¹ (y − ȳ), by a Cholesky factorisation. γ and the noise ratio λ are
//! chosen by cross-validation (not by the marginal likelihood) so that the comparison with
//! boosting is on the same footing.

use ndarray::ArrayView2;
use serde::{Deserialize, Serialize};

use crate::scaler::Scaler;
use crate::svm::kernel;

/// A fitted GP mean.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GpModel {
    /// Standardisation of the inputs.
    pub scaler: Scaler,
    /// RBF coefficient on standardised inputs.
    pub gamma: f64,
    /// Noise variance over signal variance.
    pub lambda: f64,
    /// Training mean of the target.
    pub mean: f64,
    /// Standardised training inputs, row after row.
    pub z: Vec<f64>,
    /// Weights α of the training inputs.
    pub alpha: Vec<f64>,
}

/// In-place Cholesky factorisation of the symmetric positive definite n × n matrix `a`
/// (row-major; the lower triangle becomes L, A = LLᵀ). `None` if not positive definite.
pub fn cholesky(a: &mut [f64], n: usize) -> Option<()> {
    for j in 0..n {
        let mut d = a[j * n + j];
        for k in 0..j {
            d -= a[j * n + k] * a[j * n + k];
        }
        if d.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        let d = d.sqrt();
        a[j * n + j] = d;
        for i in j + 1..n {
            let mut s = a[i * n + j];
            for k in 0..j {
                s -= a[i * n + k] * a[j * n + k];
            }
            a[i * n + j] = s / d;
        }
    }
    Some(())
}

/// Solve LLᵀx = b with the factor of [`cholesky`].
pub fn cholesky_solve(l: &[f64], n: usize, b: &mut [f64]) {
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i * n + k] * b[k];
        }
        b[i] = s / l[i * n + i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= l[k * n + i] * b[k];
        }
        b[i] = s / l[i * n + i];
    }
}

/// Fit on raw rows `x` and targets `y`; `None` if K + λI is not positive definite.
pub fn fit(x: ArrayView2<f64>, y: &[f64], gamma: f64, lambda: f64) -> Option<GpModel> {
    let scaler = Scaler::fit(x);
    let z = scaler.transform(x);
    let n = z.nrows();
    let mut k = kernel::rbf_symmetric(&kernel::sq_dists(z.view()), n, gamma);
    for i in 0..n {
        k[i * n + i] += lambda;
    }
    cholesky(&mut k, n)?;
    let mean = y.iter().sum::<f64>() / n as f64;
    let mut alpha: Vec<f64> = y.iter().map(|v| v - mean).collect();
    cholesky_solve(&k, n, &mut alpha);
    Some(GpModel {
        scaler,
        gamma,
        lambda,
        mean,
        z: z.iter().copied().collect(),
        alpha,
    })
}

impl GpModel {
    /// The posterior mean at one raw input row.
    pub fn predict(&self, x: &[f64]) -> f64 {
        let d = x.len();
        let mut zq = [0.0f64; 64];
        for j in 0..d.min(64) {
            zq[j] = (x[j] - self.scaler.mean[j]) / self.scaler.std[j];
        }
        let zq = &zq[..d.min(64)];
        let mut f = self.mean;
        for (zi, a) in self.z.chunks_exact(d).zip(&self.alpha) {
            let s: f64 = zi.iter().zip(zq).map(|(p, q)| (p - q) * (p - q)).sum();
            f += a * (-self.gamma * s).exp();
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ndarray::Array2;

    #[test]
    fn cholesky_solves_a_known_system() {
        // A = [[4, 2], [2, 3]], b = [2, 1] → x = [0.5, 0] (hand-computed).
        let mut a = vec![4.0, 2.0, 2.0, 3.0];
        cholesky(&mut a, 2).unwrap();
        let mut b = vec![2.0, 1.0];
        cholesky_solve(&a, 2, &mut b);
        assert!((b[0] - 0.5).abs() < 1e-14 && b[1].abs() < 1e-14, "{b:?}");
        assert!(cholesky(&mut [0.0, 1.0, 1.0, 0.0], 2).is_none());
    }

    #[test]
    fn with_little_noise_the_mean_interpolates_its_training_points() {
        // Reference: with λ → 0 the GP mean passes through the data (R&W eq. 2.25).
        let x = Array2::from_shape_vec((5, 1), vec![0.0, 1.0, 2.0, 3.0, 4.0]).unwrap();
        let y = [1.0, 3.0, 2.0, 5.0, 4.0];
        let m = fit(x.view(), &y, 1.0, 1e-10).unwrap();
        for i in 0..5 {
            assert!((m.predict(&[x[[i, 0]]]) - y[i]).abs() < 1e-6);
        }
    }
}
