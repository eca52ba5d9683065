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

/// Eigenvalues and eigenvectors of a symmetric matrix by cyclic Jacobi rotations
/// (Golub & Van Loan §8.5): (values ascending, vectors as columns of a row-major n×n).
pub fn symmetric_eigen(a: &Dense) -> (Vec<f64>, Dense) {
    let n = a.n;
    let mut m = a.clone();
    let mut v = Dense::zeros(n);
    for i in 0..n {
        v.a[i * n + i] = 1.0;
    }
    for _sweep in 0..100 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| m.get(i, j).powi(2))
            .sum();
        let diag: f64 = (0..n).map(|i| m.get(i, i).powi(2)).sum();
        if off <= 1e-30 * diag.max(1e-300) {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = m.get(p, q);
                if apq == 0.0 {
                    continue;
                }
                let theta = (m.get(q, q) - m.get(p, p)) / (2.0 * apq);
                let sgn = if theta >= 0.0 { 1.0 } else { -1.0 };
                let t = sgn / (theta.abs() + (theta * theta + 1.0).sqrt());
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let (mkp, mkq) = (m.get(k, p), m.get(k, q));
                    m.a[k * n + p] = c * mkp - s * mkq;
                    m.a[k * n + q] = s * mkp + c * mkq;
                }
                for k in 0..n {
                    let (mpk, mqk) = (m.get(p, k), m.get(q, k));
                    m.a[p * n + k] = c * mpk - s * mqk;
                    m.a[q * n + k] = s * mpk + c * mqk;
                }
                for k in 0..n {
                    let (vkp, vkq) = (v.get(k, p), v.get(k, q));
                    v.a[k * n + p] = c * vkp - s * vkq;
                    v.a[k * n + q] = s * vkp + c * vkq;
                }
            }
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| m.get(i, i).total_cmp(&m.get(j, j)));
    let vals = order.iter().map(|&i| m.get(i, i)).collect();
    let mut vecs = Dense::zeros(n);
    for (c, &i) in order.iter().enumerate() {
        for k in 0..n {
            vecs.a[k * n + c] = v.get(k, i);
        }
    }
    (vals, vecs)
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

    #[test]
    fn jacobi_eigenvalues_of_spring_chain_match_closed_form_1e12() {
        // Fixed–fixed chain of n unit masses and springs: λ_k = 4 sin²(kπ / 2(n+1)).
        let n = 6;
        let mut a = Dense::zeros(n);
        for i in 0..n {
            a.a[i * n + i] = 2.0;
            if i + 1 < n {
                a.a[i * n + i + 1] = -1.0;
                a.a[(i + 1) * n + i] = -1.0;
            }
        }
        let (vals, vecs) = symmetric_eigen(&a);
        for (k, l) in vals.iter().enumerate() {
            let x = (k + 1) as f64 * std::f64::consts::PI / (2.0 * (n + 1) as f64);
            assert!((l - 4.0 * x.sin().powi(2)).abs() < 1e-12, "{k}: {l}");
            // A v = λ v.
            for i in 0..n {
                let av: f64 = (0..n).map(|j| a.get(i, j) * vecs.get(j, k)).sum();
                assert!((av - l * vecs.get(i, k)).abs() < 1e-12);
            }
        }
    }
}
