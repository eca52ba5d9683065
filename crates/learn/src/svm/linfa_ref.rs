//! linfa-svm 0.8 as the reference solver of the tests (a dev-dependency only): the same
//! binary RBF C-SVC fitted by linfa's SMO, returned in this crate's form.

use ndarray::{Array1, ArrayView2};

use super::smo::BinarySolution;

/// Train one binary RBF C-SVC with linfa-svm's SMO (eps = 1/γ, tolerance `tol`, no
/// shrinking) and return it in this crate's form: signed coefficients
/// per training sample and ρ. Used as the reference implementation in tests and benches.
pub(crate) fn fit_binary_linfa(
    z: ArrayView2<f64>,
    y: &[bool],
    c: f64,
    gamma: f64,
    tol: f64,
) -> BinarySolution {
    use linfa::prelude::*;
    use linfa_svm::Svm;
    let ds = linfa::Dataset::new(z.to_owned(), Array1::from(y.to_vec()));
    let svm = Svm::<f64, bool>::params()
        .gaussian_kernel(1.0 / gamma)
        .pos_neg_weights(c, c)
        .eps(tol)
        .shrinking(false)
        .fit(&ds)
        .expect("linfa-svm fit with valid parameters");
    let thr = 100.0 * f64::EPSILON;
    BinarySolution {
        coef: svm
            .alpha
            .iter()
            .map(|a| if a.abs() > thr { *a } else { 0.0 })
            .collect(),
        rho: svm.rho,
        iterations: 0,
    }
}

/// linfa-svm's own decision value (`weighted_sum − rho`) of `x` for a model fitted like
/// [`fit_binary_linfa`]; for tests.
pub(crate) fn linfa_decision(
    z: ArrayView2<f64>,
    y: &[bool],
    c: f64,
    gamma: f64,
    tol: f64,
    x: ArrayView2<f64>,
) -> Vec<f64> {
    use linfa::prelude::*;
    use linfa_svm::Svm;
    let ds = linfa::Dataset::new(z.to_owned(), Array1::from(y.to_vec()));
    let svm = Svm::<f64, bool>::params()
        .gaussian_kernel(1.0 / gamma)
        .pos_neg_weights(c, c)
        .eps(tol)
        .shrinking(false)
        .fit(&ds)
        .expect("linfa-svm fit with valid parameters");
    x.rows()
        .into_iter()
        .map(|r| svm.weighted_sum(&r) - svm.rho)
        .collect()
}
