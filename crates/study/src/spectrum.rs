//! Single-sided amplitude spectrum of a sampled record (seed Fig. 7 and 10 show the
//! "frequency domain" of displacement records this way): `A(f_k) = (2/N)·|Σ y_n e^{−2πi k n/N}|`
//! for the bins f_k = k/(N·dt) up to `f_max`, of the record minus its mean, so a sine of
//! amplitude a on a bin reads a. Evaluated directly, bin by bin, with a rotating phasor —
//! O(N·bins); only the low band (≤ 30 Hz) of a 1 kHz record is needed, where this beats
//! padding to a power of two for an FFT and keeps the exact bin frequencies.

/// (frequency (Hz), amplitude (unit of `y`)) for bins 0 < f_k ≤ `f_max_hz`.
pub fn amplitude_spectrum(y: &[f64], dt: f64, f_max_hz: f64) -> Vec<(f64, f64)> {
    let n = y.len();
    if n < 2 || dt.is_nan() || dt <= 0.0 {
        return Vec::new();
    }
    let mean = y.iter().sum::<f64>() / n as f64;
    let df = 1.0 / (n as f64 * dt);
    let last = ((f_max_hz / df).floor() as usize).min(n / 2);
    (1..=last)
        .map(|k| {
            let w = -std::f64::consts::TAU * k as f64 / n as f64;
            let (step_im, step_re) = w.sin_cos();
            let (mut re, mut im) = (1.0f64, 0.0f64);
            let (mut acc_re, mut acc_im) = (0.0, 0.0);
            for (i, &v) in y.iter().enumerate() {
                let d = v - mean;
                acc_re += d * re;
                acc_im += d * im;
                let nr = re * step_re - im * step_im;
                im = re * step_im + im * step_re;
                re = nr;
                // Re-anchor the phasor now and then against rounding drift.
                if i % 4096 == 4095 {
                    let (s, c) = (w * (i + 1) as f64).sin_cos();
                    re = c;
                    im = s;
                }
            }
            (k as f64 * df, 2.0 / n as f64 * acc_re.hypot(acc_im))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sines_on_bins_read_their_amplitudes() {
        // Reference: DFT of a·sin(2π f t) on bin f = k/T has single-sided amplitude a
        // (to 1e-9); an offset does not leak (mean removed).
        let dt = 1e-3;
        let n = 20_000; // T = 20 s, df = 0.05 Hz
        let y: Vec<f64> = (0..n)
            .map(|i| {
                let t = i as f64 * dt;
                5.0 + 0.7 * (std::f64::consts::TAU * 3.6 * t).sin()
                    + 0.2 * (std::f64::consts::TAU * 8.45 * t + 1.0).cos()
            })
            .collect();
        let s = amplitude_spectrum(&y, dt, 30.0);
        assert_eq!(s.len(), 600);
        let at = |f: f64| s.iter().find(|p| (p.0 - f).abs() < 1e-9).unwrap().1;
        assert!((at(3.6) - 0.7).abs() < 1e-9, "{}", at(3.6));
        assert!((at(8.45) - 0.2).abs() < 1e-9);
        assert!(at(5.0) < 1e-9);
        let peak = s
            .iter()
            .cloned()
            .fold((0.0, 0.0), |b, p| if p.1 > b.1 { p } else { b });
        assert!((peak.0 - 3.6).abs() < 1e-9);
    }
}
