//! The model file (JSON) and the fast predictor.
//!
//! The file holds everything needed to predict without the training data: the selected
//! features (in input order), the scaler fitted with them, the RBF γ and C, the classes and
//! the support vectors with their dual coefficients and ρ per class, plus a `schema` name
//! and `schema_version`. Version 2 adds `regression` (the regressor of ln(evaluation value),
//! its interval, the governing-response regressors: [`crate::regress`]); a version-1 file
//! (level only) is still read. A file of another schema or version is refused with a clear
//! error.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{LearnError, Result, io_err};
use crate::regress::RegressionModel;
use crate::scaler::Scaler;
use crate::svm::ovr::{SvmModel, argmax_class};

/// Schema name written in every model file.
pub const MODEL_SCHEMA: &str = "curvebridge-learn-model";
/// Current schema version.
pub const MODEL_SCHEMA_VERSION: u32 = 2;

/// How the model was trained (for the record; not used to predict).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainingInfo {
    /// The dataset file.
    pub dataset: String,
    /// Number of training samples.
    pub samples: usize,
    /// Number of features selected (top-k by Fisher score on all samples).
    pub k: usize,
    /// Cross-validated accuracy of the chosen C, γ (fraction).
    pub cv_accuracy: f64,
    /// Folds of the cross-validation.
    pub folds: usize,
    /// The C grid searched.
    pub c_grid: Vec<f64>,
    /// The γ grid searched.
    pub gamma_grid: Vec<f64>,
}

/// The model file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelFile {
    /// Always [`MODEL_SCHEMA`].
    pub schema: String,
    /// Always [`MODEL_SCHEMA_VERSION`] when written by this version.
    pub schema_version: u32,
    /// Names of the input features, in input order (units in the names).
    pub features: Vec<String>,
    /// Standardisation of the inputs, fitted on the training samples.
    pub scaler: Scaler,
    /// Kernel name; always "rbf".
    pub kernel: String,
    /// The fitted one-vs-rest SVM (on standardised inputs).
    pub svm: SvmModel,
    /// Training record.
    pub training: TrainingInfo,
    /// The regression of ln(evaluation value) (absent in version 1, or when the dataset has
    /// no `max_ratio` column).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub regression: Option<RegressionModel>,
}

#[derive(Deserialize)]
struct Header {
    schema: Option<String>,
    schema_version: Option<u32>,
}

impl ModelFile {
    /// Write as pretty JSON.
    pub fn save(&self, path: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(self).map_err(|e| LearnError::Model {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        std::fs::write(path, text).map_err(io_err(path))
    }

    /// Read and check a model file.
    pub fn load(path: &Path) -> Result<ModelFile> {
        let text = std::fs::read_to_string(path).map_err(io_err(path))?;
        let bad = |message: String| LearnError::Model {
            path: path.to_path_buf(),
            message,
        };
        let head: Header =
            serde_json::from_str(&text).map_err(|e| bad(format!("not a model file: {e}")))?;
        match (head.schema.as_deref(), head.schema_version) {
            (Some(MODEL_SCHEMA), Some(1 | MODEL_SCHEMA_VERSION)) => {}
            (Some(MODEL_SCHEMA), Some(v)) => {
                return Err(bad(format!(
                    "model schema version {v}, but this curvebridge reads versions 1 and {MODEL_SCHEMA_VERSION}: retrain with `curvebridge learn`"
                )));
            }
            (s, _) => {
                return Err(bad(format!(
                    "field `schema` is {:?}, expected \"{MODEL_SCHEMA}\" with `schema_version` {MODEL_SCHEMA_VERSION}",
                    s.unwrap_or("missing")
                )));
            }
        }
        let m: ModelFile = serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?;
        m.check().map_err(bad)?;
        Ok(m)
    }

    /// Check internal consistency (dimensions, finiteness).
    pub fn check(&self) -> std::result::Result<(), String> {
        let k = self.features.len();
        if k == 0 {
            return Err("the model has no features".into());
        }
        if self.kernel != "rbf" {
            return Err(format!(
                "kernel `{}`: only \"rbf\" is supported",
                self.kernel
            ));
        }
        if self.scaler.mean.len() != k || self.scaler.std.len() != k {
            return Err(format!(
                "scaler has {} means / {} stds for {k} features",
                self.scaler.mean.len(),
                self.scaler.std.len()
            ));
        }
        let s = &self.svm;
        if s.classes.is_empty()
            || s.dual_coef.len() != s.classes.len()
            || s.rho.len() != s.classes.len()
        {
            return Err("svm: classes, dual_coef and rho differ in length".into());
        }
        if let Some(i) = s.support_vectors.iter().position(|v| v.len() != k) {
            return Err(format!(
                "svm: support vector {i} has {} values for {k} features",
                s.support_vectors[i].len()
            ));
        }
        if s.dual_coef
            .iter()
            .any(|c| c.len() != s.support_vectors.len())
        {
            return Err("svm: a dual_coef row does not match the number of support vectors".into());
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        let ok = s.gamma.is_finite()
            && s.gamma > 0.0
            && finite(&s.rho)
            && s.dual_coef.iter().all(|c| finite(c))
            && s.support_vectors.iter().all(|c| finite(c))
            && finite(&self.scaler.mean)
            && self.scaler.std.iter().all(|v| v.is_finite() && *v > 0.0);
        if !ok {
            return Err("svm: non-finite or non-positive parameters".into());
        }
        if let Some(r) = &self.regression {
            r.check()?;
        }
        Ok(())
    }
}

/// The model laid out for fast prediction: flat arrays, inverse standard deviations.
#[derive(Debug, Clone)]
pub struct Predictor {
    /// Input feature names, in input order.
    pub features: Vec<String>,
    /// Class (level) of each decision value.
    pub classes: Vec<u32>,
    mean: Vec<f64>,
    inv_std: Vec<f64>,
    gamma: f64,
    /// n_sv × k support vectors.
    sv: Vec<f64>,
    /// n_sv × n_classes dual coefficients.
    coef: Vec<f64>,
    rho: Vec<f64>,
}

impl Predictor {
    /// Lay out a checked model file.
    pub fn new(m: &ModelFile) -> Predictor {
        let nc = m.svm.classes.len();
        let nsv = m.svm.support_vectors.len();
        let mut coef = vec![0.0; nsv * nc];
        for (c, row) in m.svm.dual_coef.iter().enumerate() {
            for (s, v) in row.iter().enumerate() {
                coef[s * nc + c] = *v;
            }
        }
        Predictor {
            features: m.features.clone(),
            classes: m.svm.classes.clone(),
            mean: m.scaler.mean.clone(),
            inv_std: m.scaler.std.iter().map(|s| 1.0 / s).collect(),
            gamma: m.svm.gamma,
            sv: m.svm.support_vectors.concat(),
            coef,
            rho: m.svm.rho.clone(),
        }
    }

    /// Number of input features.
    pub fn n_features(&self) -> usize {
        self.features.len()
    }

    /// Decision value of every class for one raw input (features in model order, in their
    /// units); `out` gets one value per class.
    pub fn decision_values_into(&self, x: &[f64], out: &mut Vec<f64>) {
        let k = self.features.len();
        let nc = self.classes.len();
        let mut z = [0.0f64; 64];
        let zbuf: Vec<f64>;
        let z: &[f64] = if k <= 64 {
            for j in 0..k {
                z[j] = (x[j] - self.mean[j]) * self.inv_std[j];
            }
            &z[..k]
        } else {
            zbuf = (0..k)
                .map(|j| (x[j] - self.mean[j]) * self.inv_std[j])
                .collect();
            &zbuf
        };
        out.clear();
        out.extend(self.rho.iter().map(|r| -r));
        for (sv, coef) in self.sv.chunks_exact(k).zip(self.coef.chunks_exact(nc)) {
            let d: f64 = sv.iter().zip(z).map(|(a, b)| (a - b) * (a - b)).sum();
            let kv = (-self.gamma * d).exp();
            for (o, c) in out.iter_mut().zip(coef) {
                *o += c * kv;
            }
        }
    }

    /// Predicted level of one raw input (features in model order).
    pub fn predict(&self, x: &[f64]) -> u32 {
        let mut f = Vec::with_capacity(self.classes.len());
        self.decision_values_into(x, &mut f);
        argmax_class(&self.classes, &f)
    }

    /// Positions in `columns` of the model's input features, or the first one missing.
    pub fn input_indices(&self, columns: &[String]) -> std::result::Result<Vec<usize>, String> {
        self.features
            .iter()
            .map(|f| columns.iter().position(|c| c == f).ok_or_else(|| f.clone()))
            .collect()
    }
}
