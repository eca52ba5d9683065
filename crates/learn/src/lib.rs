//! Learning the performance level from design features (seed §3.2–3.3, §4): Fisher score,
//! RBF SVM one-vs-rest with 5-fold cross-validation, the six tasks, and the predictor.
//!
//! (Skeleton: the implementation lands with the learning work.)
