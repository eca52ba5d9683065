//! Small dense linear algebra for the per-vehicle systems (tens of unknowns): LU with
//! partial pivoting and an explicit inverse, row-major storage. Allocation happens only at
//! set-up; the step loop uses [`matvec_add`] on preallocated buffers.

/// A dense square matrix, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct Dense {
    pub n: usize,
    pub a: Vec<f64>,
}

impl Dense {
    /// The n×n zero matrix.
    pub fn zeros(n: usize) -> Self {
        Dense {
            n,
            a: vec![0.0; n * n],
        }
    }
    /// Element (i, j).
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.a[i * self.n + j]
    }
    /// Add `v` to element (i, j).
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        self.a[i * self.n + j] += v;
    }

    /// The inverse by LU with partial pivoting; `None` if singular to working precision.
    pub fn inverse(&self) -> Option<Dense> {
        let n = self.n;
        let mut lu = self.a.clone();
        let mut inv = Dense::zeros(n);
        for i in 0..n {
            inv.a[i * n + i] = 1.0;
        }
        let scale = lu.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if scale == 0.0 {
            return None;
        }
        for k in 0..n {
            let (p, pv) = (k..n)
                .map(|i| (i, lu[i * n + k].abs()))
                .fold((k, -1.0), |b, c| if c.1 > b.1 { c } else { b });
            if pv <= scale * 1e-15 {
                return None;
            }
            if p != k {
                for j in 0..n {
                    lu.swap(k * n + j, p * n + j);
                    inv.a.swap(k * n + j, p * n + j);
                }
            }
            let d = lu[k * n + k];
            for j in 0..n {
                lu[k * n + j] /= d;
                inv.a[k * n + j] /= d;
            }
            for i in 0..n {
                if i == k {
                    continue;
                }
                let f = lu[i * n + k];
                if f == 0.0 {
                    continue;
                }
                for j in 0..n {
                    lu[i * n + j] -= f * lu[k * n + j];
                    inv.a[i * n + j] -= f * inv.a[k * n + j];
                }
            }
        }
        Some(inv)
    }
}

/// `y += s · A x` for a row-major `rows × cols` matrix `a`.
#[inline]
pub fn matvec_add(a: &[f64], rows: usize, cols: usize, x: &[f64], y: &mut [f64], s: f64) {
    debug_assert_eq!(a.len(), rows * cols);
    for (row, yi) in a.chunks_exact(cols).zip(y.iter_mut()).take(rows) {
        let mut acc = 0.0;
        for (aij, xj) in row.iter().zip(x) {
            acc += aij * xj;
        }
        *yi += s * acc;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_times_matrix_is_identity_to_1e12() {
        let mut m = Dense::zeros(4);
        let vals = [
            4.0, 1.0, 0.5, 0.0, 1.0, 3.0, 0.0, 2.0, 0.0, 2.0, 5.0, 1.0, 1.0, 0.0, 1.0, 6.0,
        ];
        m.a.copy_from_slice(&vals);
        let inv = m.inverse().unwrap();
        for i in 0..4 {
            for j in 0..4 {
                let s: f64 = (0..4).map(|k| m.get(i, k) * inv.get(k, j)).sum();
                let e = if i == j { 1.0 } else { 0.0 };
                assert!((s - e).abs() < 1e-12);
            }
        }
        assert!(Dense::zeros(3).inverse().is_none());
    }
}
