//! Standardisation of features on a training set: z = (x − mean) / std, with the
//! population standard deviation (as scikit-learn's `StandardScaler`); a constant feature
//! keeps std = 1.

use ndarray::{Array2, ArrayView2};
use serde::{Deserialize, Serialize};

/// Per-feature mean and standard deviation fitted on a training set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Scaler {
    /// Mean of each feature (feature units).
    pub mean: Vec<f64>,
    /// Population standard deviation of each feature (feature units; 1 if constant).
    pub std: Vec<f64>,
}

impl Scaler {
    /// Fit on the rows of `x`.
    pub fn fit(x: ArrayView2<f64>) -> Scaler {
        let n = x.nrows().max(1) as f64;
        let mut mean = Vec::with_capacity(x.ncols());
        let mut std = Vec::with_capacity(x.ncols());
        for col in x.columns() {
            let m = col.sum() / n;
            let var = col.iter().map(|v| (v - m).powi(2)).sum::<f64>() / n;
            let s = var.sqrt();
            mean.push(m);
            std.push(if s > 1e-12 * m.abs().max(1.0) { s } else { 1.0 });
        }
        Scaler { mean, std }
    }

    /// Standardise the rows of `x`.
    pub fn transform(&self, x: ArrayView2<f64>) -> Array2<f64> {
        let mut z = x.to_owned();
        for (j, mut col) in z.columns_mut().into_iter().enumerate() {
            col.mapv_inplace(|v| (v - self.mean[j]) / self.std[j]);
        }
        z
    }
}
