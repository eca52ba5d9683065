//! Small dense linear algebra for the per-vehicle systems (tens of unknowns): LU with
//! partial pivoting and an explicit inverse, row-major storage; the register-blocked
//! row panels ([`Panels`]) that apply a vehicle's Newmark operator, and the coordinate
//! list ([`Sparse`]) of its couplings to the prescribed wheelset motion. Allocation
//! happens only at set-up; the step loop works on preallocated buffers.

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

/// A dense r × c matrix stored as panels of rows, each panel column-major (the rows of a
/// panel contiguous for every column). Panel heights are 16, 8, 4 or 2 rows (greedy, the
/// last zero-padded to an even height). The product sums every row over the columns in
/// ascending order, as a dot product would, with one accumulator per panel row that the
/// compiler keeps in vector registers.
#[derive(Debug, Clone)]
pub struct Panels {
    cols: usize,
    /// (first row, height, offset into `v`) per panel.
    panels: Vec<(usize, usize, usize)>,
    rows: usize,
    v: Vec<f64>,
}

impl Panels {
    pub fn new(rows: usize, cols: usize, at: impl Fn(usize, usize) -> f64) -> Panels {
        let mut panels = Vec::new();
        let mut v = Vec::new();
        let mut r0 = 0;
        while r0 < rows {
            let left = (rows - r0).next_multiple_of(2);
            let p = [16, 8, 4, 2].into_iter().find(|&p| p <= left).unwrap_or(2);
            panels.push((r0, p, v.len()));
            for k in 0..cols {
                for i in r0..r0 + p {
                    v.push(if i < rows { at(i, k) } else { 0.0 });
                }
            }
            r0 += p;
        }
        Panels {
            cols,
            panels,
            rows,
            v,
        }
    }

    #[inline(always)]
    fn panel<const P: usize>(v: &[f64], x: &[f64]) -> [f64; P] {
        let mut acc = [0.0f64; P];
        for (col, &xk) in v.chunks_exact(P).zip(x) {
            for (a, c) in acc.iter_mut().zip(col) {
                *a += c * xk;
            }
        }
        acc
    }

    /// y = A x (`x.len() == cols`, `y.len() == rows`). On x86-64 with AVX2 the same code
    /// is compiled for 4-wide registers (plain multiplies and adds, no fused
    /// multiply-add: bit-identical to the SSE2 build).
    #[inline]
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked just above).
            unsafe { self.mul_avx2(x, y) };
            return;
        }
        self.mul_portable(x, y);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn mul_avx2(&self, x: &[f64], y: &mut [f64]) {
        self.mul_portable(x, y);
    }

    #[inline(always)]
    fn mul_portable(&self, x: &[f64], y: &mut [f64]) {
        let x = &x[..self.cols];
        for &(r0, p, off) in &self.panels {
            let v = &self.v[off..off + p * self.cols];
            let m = (self.rows - r0).min(p);
            let out = &mut y[r0..r0 + m];
            match p {
                16 => out.copy_from_slice(&Self::panel::<16>(v, x)[..m]),
                8 => out.copy_from_slice(&Self::panel::<8>(v, x)[..m]),
                4 => out.copy_from_slice(&Self::panel::<4>(v, x)[..m]),
                _ => out.copy_from_slice(&Self::panel::<2>(v, x)[..m]),
            }
        }
    }
}

/// Non-zeros of a row-major matrix, (row, column, value).
#[derive(Debug, Clone)]
pub struct Sparse(Vec<(u16, u16, f64)>);

impl Sparse {
    pub fn new(a: &[f64], cols: usize) -> Sparse {
        Sparse(
            a.iter()
                .enumerate()
                .filter(|(_, v)| **v != 0.0)
                .map(|(k, &v)| ((k / cols) as u16, (k % cols) as u16, v))
                .collect(),
        )
    }
    /// y += A x.
    #[inline]
    pub fn add_to(&self, x: &[f64], y: &mut [f64]) {
        for &(i, j, v) in &self.0 {
            y[i as usize] += v * x[j as usize];
        }
    }
    /// y −= A x.
    #[inline]
    pub fn sub_from(&self, x: &[f64], y: &mut [f64]) {
        for &(i, j, v) in &self.0 {
            y[i as usize] -= v * x[j as usize];
        }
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
