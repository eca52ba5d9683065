//! Generalised symmetric eigenproblem K·φ = ω²·M·φ with faer 0.24: Cholesky M = L Lᵀ,
//! dense self-adjoint EVD of A = L⁻¹ K L⁻ᵀ, back-substitution φ = L⁻ᵀ y. The modes come
//! out mass-normalised (φᵀMφ = I) and sorted by frequency. See
//! `docs/references.md` §N1 for the measured solver figures.

use crate::BridgeError;
use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::{
    LltRegularization, cholesky_in_place, cholesky_in_place_scratch,
};
use faer::linalg::evd::{ComputeEigenvectors, self_adjoint_evd, self_adjoint_evd_scratch};
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Mat, Par};

/// How faer may use threads. Inside a parallel sweep (rayon) use [`Parallelism::Seq`] so
/// the machine is not oversubscribed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Parallelism {
    /// One thread (default: the model is small and callers parallelise over bridges).
    #[default]
    Seq,
    /// faer on rayon's global pool, all its threads.
    Rayon,
}

impl Parallelism {
    pub(crate) fn par(self) -> Par {
        match self {
            Parallelism::Seq => Par::Seq,
            Parallelism::Rayon => Par::rayon(0),
        }
    }
}

/// All eigenpairs: `omega2[i]` (rad²/s²) ascending, `phi` columns mass-normalised.
pub struct EigenSolution {
    pub omega2: Vec<f64>,
    pub phi: Mat<f64>,
}

/// Solve K φ = ω² M φ for all modes. `k` and `m` are symmetric; M positive definite.
pub fn solve_all(
    k: &Mat<f64>,
    m: &Mat<f64>,
    par: Parallelism,
) -> Result<EigenSolution, BridgeError> {
    let n = k.nrows();
    let par = par.par();
    // L Lᵀ = M (lower triangle of `l`).
    let mut l = m.clone();
    let mut buf = MemBuffer::new(cholesky_in_place_scratch::<f64>(n, par, Default::default()));
    cholesky_in_place(
        l.as_mut(),
        LltRegularization::default(),
        par,
        MemStack::new(&mut buf),
        Default::default(),
    )
    .map_err(|e| BridgeError::Invalid(format!("mass matrix is not positive definite: {e:?}")))?;
    for j in 0..n {
        for i in 0..j {
            l[(i, j)] = 0.0;
        }
    }
    // A = L⁻¹ K L⁻ᵀ: X = L⁻¹ K, then A = L⁻¹ Xᵀ (K symmetric).
    let mut x = k.clone();
    solve_lower_triangular_in_place(l.as_ref(), x.as_mut(), par);
    let mut a = x.transpose().to_owned();
    solve_lower_triangular_in_place(l.as_ref(), a.as_mut(), par);
    let mut s = Diag::<f64>::zeros(n);
    let mut u = Mat::<f64>::zeros(n, n);
    let mut buf = MemBuffer::new(self_adjoint_evd_scratch::<f64>(
        n,
        ComputeEigenvectors::Yes,
        par,
        Default::default(),
    ));
    self_adjoint_evd(
        a.as_ref(),
        s.as_mut(),
        Some(u.as_mut()),
        par,
        MemStack::new(&mut buf),
        Default::default(),
    )
    .map_err(|e| BridgeError::Invalid(format!("eigen solver failed: {e:?}")))?;
    // φ = L⁻ᵀ y.
    solve_upper_triangular_in_place(l.transpose(), u.as_mut(), par);
    let omega2 = (0..n).map(|i| s[i]).collect();
    Ok(EigenSolution { omega2, phi: u })
}

/// Frequency (Hz) of an eigenvalue ω² (negative round-off clamps to 0).
pub fn frequency_hz(omega2: f64) -> f64 {
    omega2.max(0.0).sqrt() / (2.0 * std::f64::consts::PI)
}
