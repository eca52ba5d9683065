//! A small radix-2 complex FFT with twiddles from `libm` (a pure-Rust libm), so that the
//! irregularity samples built with it are bit-identical on every platform: only IEEE
//! +, −, × and platform-independent sin/cos enter.
//!
//! Convention: forward X_k = Σ_j x_j e^{−2πi jk/n}; inverse without the 1/n factor,
//! x_j = Σ_k X_k e^{+2πi jk/n}.

/// Complex number as (re, im).
pub type C64 = [f64; 2];

/// A plan for transforms of one power-of-two length.
#[derive(Debug, Clone)]
pub struct Fft {
    n: usize,
    /// e^{−2πi k/n}, k < n/2.
    twiddles: Vec<C64>,
}

impl Fft {
    /// Plan for length `n` (a power of two ≥ 1).
    pub fn new(n: usize) -> Fft {
        assert!(n.is_power_of_two(), "FFT length {n} is not a power of two");
        let twiddles = (0..n / 2)
            .map(|k| {
                let a = -2.0 * std::f64::consts::PI * k as f64 / n as f64;
                [libm::cos(a), libm::sin(a)]
            })
            .collect();
        Fft { n, twiddles }
    }

    /// Length of the plan.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether the plan is of length 0 (never: lengths are ≥ 1).
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// In-place forward transform.
    pub fn forward(&self, data: &mut [C64]) {
        self.run(data, false);
    }

    /// In-place inverse transform (no 1/n).
    pub fn inverse(&self, data: &mut [C64]) {
        self.run(data, true);
    }

    fn run(&self, data: &mut [C64], inverse: bool) {
        let n = self.n;
        assert_eq!(data.len(), n, "FFT data length");
        if n < 2 {
            return;
        }
        // Bit reversal.
        let bits = n.trailing_zeros();
        for i in 0..n {
            let j = i.reverse_bits() >> (usize::BITS - bits);
            if j > i {
                data.swap(i, j);
            }
        }
        let sign = if inverse { -1.0 } else { 1.0 };
        let mut len = 2;
        while len <= n {
            let half = len / 2;
            let stride = n / len;
            for start in (0..n).step_by(len) {
                for k in 0..half {
                    let w = self.twiddles[k * stride];
                    let (wr, wi) = (w[0], sign * w[1]);
                    let a = data[start + k];
                    let b = data[start + k + half];
                    let t = [b[0] * wr - b[1] * wi, b[0] * wi + b[1] * wr];
                    data[start + k] = [a[0] + t[0], a[1] + t[1]];
                    data[start + k + half] = [a[0] - t[0], a[1] - t[1]];
                }
            }
            len *= 2;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against a direct DFT of length 64 (tolerance 1e-12 relative to max |X|), and
    /// inverse ∘ forward = n·I.
    #[test]
    fn matches_direct_dft_tol_1e12() {
        let n = 64;
        let x: Vec<C64> = (0..n)
            .map(|j| {
                let t = j as f64;
                [(0.3 * t).sin() + 0.1 * t, (0.7 * t).cos() - 0.02 * t * t]
            })
            .collect();
        let mut y = x.clone();
        let plan = Fft::new(n);
        plan.forward(&mut y);
        let scale = y.iter().map(|c| c[0].hypot(c[1])).fold(0.0, f64::max);
        for (k, yk) in y.iter().enumerate() {
            let (mut re, mut im) = (0.0, 0.0);
            for (j, xj) in x.iter().enumerate() {
                let a = -2.0 * std::f64::consts::PI * (j * k) as f64 / n as f64;
                re += xj[0] * a.cos() - xj[1] * a.sin();
                im += xj[0] * a.sin() + xj[1] * a.cos();
            }
            assert!((yk[0] - re).abs() < 1e-12 * scale && (yk[1] - im).abs() < 1e-12 * scale);
        }
        plan.inverse(&mut y);
        for (a, b) in y.iter().zip(&x) {
            assert!((a[0] / n as f64 - b[0]).abs() < 1e-12);
            assert!((a[1] / n as f64 - b[1]).abs() < 1e-12);
        }
    }
}
