//! 4th-order Butterworth low-pass as two biquads (bilinear transform with pre-warping),
//! causal ([`Butterworth4::step`], for running peaks) and zero-phase forward–backward
//! ([`filtfilt`], as scipy.signal.filtfilt with odd-reflection padding) for the deck
//! accelerations before taking peaks (docs/references.md §7: 20 Hz low-pass).

/// One biquad, direct form II transposed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

/// Coefficients of a 4th-order Butterworth low-pass at `fc` (Hz) sampled at `fs` (Hz).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Butterworth4 {
    pub sections: [Biquad; 2],
}

/// Filter state of [`Butterworth4`]: two values per section.
pub type FilterState = [f64; 4];

impl Butterworth4 {
    /// Design; `fc` is clamped below the Nyquist frequency.
    pub fn new(fc: f64, fs: f64) -> Self {
        let fc = fc.min(0.49 * fs);
        let k = (std::f64::consts::PI * fc / fs).tan();
        let mut sections = [Biquad::default(); 2];
        // Pole-pair quality factors of the 4th-order Butterworth: 1/(2 cos(π/8)), 1/(2 cos(3π/8)).
        for (sec, q) in sections.iter_mut().zip([
            1.0 / (2.0 * (std::f64::consts::PI / 8.0).cos()),
            1.0 / (2.0 * (3.0 * std::f64::consts::PI / 8.0).cos()),
        ]) {
            let norm = 1.0 / (1.0 + k / q + k * k);
            let b0 = k * k * norm;
            *sec = Biquad {
                b: [b0, 2.0 * b0, b0],
                a: [2.0 * (k * k - 1.0) * norm, (1.0 - k / q + k * k) * norm],
            };
        }
        Butterworth4 { sections }
    }

    /// State for a constant input `x0` (steady state, DC gain 1).
    pub fn steady_state(&self, x0: f64) -> FilterState {
        let mut z = [0.0; 4];
        for (i, s) in self.sections.iter().enumerate() {
            let z2 = (s.b[2] - s.a[1]) * x0;
            z[2 * i] = (s.b[1] - s.a[0]) * x0 + z2;
            z[2 * i + 1] = z2;
        }
        z
    }

    /// Filter one sample.
    #[inline]
    pub fn step(&self, z: &mut FilterState, x: f64) -> f64 {
        let mut v = x;
        for (i, s) in self.sections.iter().enumerate() {
            let y = s.b[0] * v + z[2 * i];
            z[2 * i] = s.b[1] * v - s.a[0] * y + z[2 * i + 1];
            z[2 * i + 1] = s.b[2] * v - s.a[1] * y;
            v = y;
        }
        v
    }
}

/// Zero-phase low-pass of `x` sampled at `fs` (Hz) with corner `fc` (Hz).
pub fn filtfilt(x: &[f64], fc: f64, fs: f64) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return x.to_vec();
    }
    let f = Butterworth4::new(fc, fs);
    let pad = (3 * 9).min(n - 1);
    let mut ext = Vec::with_capacity(n + 2 * pad);
    for i in (1..=pad).rev() {
        ext.push(2.0 * x[0] - x[i]);
    }
    ext.extend_from_slice(x);
    for i in 1..=pad {
        ext.push(2.0 * x[n - 1] - x[n - 1 - i]);
    }
    let mut z = f.steady_state(ext[0]);
    for v in ext.iter_mut() {
        *v = f.step(&mut z, *v);
    }
    let last = ext[ext.len() - 1];
    let mut z = f.steady_state(last);
    for v in ext.iter_mut().rev() {
        *v = f.step(&mut z, *v);
    }
    ext[pad..pad + n].to_vec()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn filtfilt_gain_is_squared_butterworth_magnitude_1e3() {
        // |H|² = 1 / (1 + (tan(πf/fs)/tan(πfc/fs))⁸) for the bilinear Butterworth.
        let fs = 1000.0;
        for f in [2.0, 20.0, 40.0] {
            let x: Vec<f64> = (0..20_000)
                .map(|i| (2.0 * std::f64::consts::PI * f * i as f64 / fs).sin())
                .collect();
            let y = filtfilt(&x, 20.0, fs);
            let amp = y[5000..15000].iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let r = ((std::f64::consts::PI * f / fs).tan()
                / (std::f64::consts::PI * 20.0 / fs).tan())
            .powi(8);
            let expect = 1.0 / (1.0 + r);
            assert!((amp - expect).abs() < 1e-3, "f = {f}: {amp} vs {expect}");
        }
        // Constant in, constant out.
        let y = filtfilt(&[3.0; 100], 20.0, fs);
        assert!(y.iter().all(|v| (v - 3.0).abs() < 1e-12));
    }
}
