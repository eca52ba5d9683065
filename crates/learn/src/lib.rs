//! Learning the performance level from design features (seed §3.2–3.3, §4): Fisher score,
//! RBF SVM one-vs-rest with 5-fold cross-validation, the six tasks, and the predictor.
//!
//! - [`dataset`]: reading the labelled `dataset.csv` (feature names are a parameter);
//! - [`fisher`]: Fisher score (seed eq. 13) and ranking;
//! - [`scaler`]: standardisation on a training set;
//! - [`svm`]: the RBF one-vs-rest SVM (`svm::kernel`, `svm::smo`, `svm::ovr`: own SMO on a
//!   shared kernel matrix, checked against linfa-svm in the tests);
//! - [`cv`]: stratified k-fold cross-validation over a logarithmic C–γ grid;
//! - [`tasks`]: the six tasks of seed Table 2 and accuracy against the number of features;
//! - [`regress`]: the regression of ln(evaluation value) (gradient boosting or a Gaussian
//!   process, chosen by cross-validation) with its calibrated 80 % interval, P(> 100 %)
//!   and the governing response;
//! - [`model`]: the model file and the fast predictor;
//! - [`run`]: `run_learning` and the summary; `outputs` writes the CSVs, figures and model.

pub mod cv;
pub mod dataset;
pub mod error;
pub mod fisher;
pub mod input;
pub mod model;
mod outputs;
pub mod regress;
pub mod run;
pub mod scaler;
pub mod svm;
pub mod synthetic;
pub mod tasks;

pub use dataset::Dataset;
pub use error::{LearnError, Result};
pub use model::{ModelFile, Predictor};
pub use run::{LearnConfig, LearnSummary, run_learning};
