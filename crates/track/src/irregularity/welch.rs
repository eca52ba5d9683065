//! Welch estimate of a one-sided spatial PSD (Hann window, 50 % overlap, mean removed per
//! segment) and the octave-band check of a sample against its FRA target: the tool behind
//! the validation tests and `curvebridge irregularity --check`.

use super::{Channel, FraClass, Irregularity};
use crate::TrackError;
use crate::fft::{C64, Fft};
use std::f64::consts::PI;

/// One-sided PSD in m²/(rad/m) at Ω_k = k·ΔΩ, k = 0..=m/2.
#[derive(Debug, Clone, PartialEq)]
pub struct Psd {
    /// Bin spacing ΔΩ = 2π/(m Δs) (rad/m).
    pub d_omega: f64,
    /// PSD per bin (m²/(rad/m)).
    pub values: Vec<f64>,
    /// Number of averaged segments.
    pub segments: usize,
}

impl Psd {
    /// ∫ PSD dΩ over the bins with lo ≤ Ω_k < hi (m²).
    pub fn band_power(&self, lo: f64, hi: f64) -> f64 {
        self.values
            .iter()
            .enumerate()
            .filter(|(k, _)| {
                let w = *k as f64 * self.d_omega;
                w >= lo && w < hi
            })
            .map(|(_, s)| s * self.d_omega)
            .sum()
    }
}

/// Welch PSD of `x` sampled every `ds` (m) with segments of `m` points (a power of two,
/// at most `x.len()`).
pub fn welch_psd(x: &[f64], ds: f64, m: usize) -> Result<Psd, TrackError> {
    if !m.is_power_of_two() || m < 16 || m > x.len() {
        return Err(TrackError::field(
            "welch",
            "segment",
            m,
            &format!(
                "must be a power of two from 16 to the sample size {}",
                x.len()
            ),
        ));
    }
    let fft = Fft::new(m);
    let w: Vec<f64> = (0..m)
        .map(|j| 0.5 * (1.0 - libm::cos(2.0 * PI * j as f64 / m as f64)))
        .collect();
    let w2: f64 = w.iter().map(|v| v * v).sum();
    let mut acc = vec![0.0; m / 2 + 1];
    let mut segments = 0;
    let mut buf: Vec<C64> = vec![[0.0; 2]; m];
    let mut start = 0;
    while start + m <= x.len() {
        let seg = &x[start..start + m];
        let mean = seg.iter().sum::<f64>() / m as f64;
        for ((b, v), wj) in buf.iter_mut().zip(seg).zip(&w) {
            *b = [(v - mean) * wj, 0.0];
        }
        fft.forward(&mut buf);
        for (k, a) in acc.iter_mut().enumerate() {
            // One-sided: double every bin but DC and Nyquist.
            let two = if k == 0 || k == m / 2 { 1.0 } else { 2.0 };
            *a += two * (buf[k][0] * buf[k][0] + buf[k][1] * buf[k][1]);
        }
        segments += 1;
        start += m / 2;
    }
    // |X|²Δs/Σw² is the PSD per cycle/m; per rad/m divide by 2π.
    let scale = ds / w2 / (2.0 * PI) / segments as f64;
    Ok(Psd {
        d_omega: 2.0 * PI / (m as f64 * ds),
        values: acc.iter().map(|a| a * scale).collect(),
        segments,
    })
}

/// Sample against target in one octave band of one channel.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct OctaveCheck {
    pub channel: &'static str,
    /// Wavelength range of the band (m).
    pub wavelength_min_m: f64,
    pub wavelength_max_m: f64,
    /// RMS of the target spectrum over the band (m).
    pub target_rms_m: f64,
    /// RMS of the sample's Welch PSD over the band (m).
    pub sample_rms_m: f64,
    /// Sample variance / target variance.
    pub ratio: f64,
}

/// Octave bands from the longest wavelength down, Welch PSD of `irr` over [fade, length]
/// at its grid step, against the FRA target. Segments of the largest power of two that
/// fits 16 longest wavelengths or, for short samples, half the sample.
pub fn octave_check(irr: &Irregularity) -> Result<Vec<OctaveCheck>, TrackError> {
    let (Some(p), Some(grid)) = (irr.params(), irr.grid.as_ref()) else {
        return Ok(Vec::new());
    };
    let fra = FraClass::get(p.class).expect("validated at generation");
    let ds = grid.sampling.step_m;
    let start = grid.sampling.fade_m;
    let n = ((p.length_m - start) / ds).floor().max(0.0) as usize;
    if n < 32 {
        return Err(TrackError::field(
            "irregularity",
            "length_m",
            p.length_m,
            "too short for a spectral check",
        ));
    }
    let want = (16.0 * p.band_max_m / ds).ceil() as usize;
    let m = want
        .next_power_of_two()
        .min(prev_power_of_two(n / 2).max(16));
    let (lo, hi) = (2.0 * PI / p.band_max_m, 2.0 * PI / p.band_min_m);
    let samples: Vec<_> = (0..n).map(|j| irr.at(start + j as f64 * ds)).collect();
    let mut out = Vec::new();
    for (c, ch) in Channel::ALL.into_iter().enumerate() {
        let x: Vec<f64> = samples
            .iter()
            .map(|r| [r.profile, r.alignment, r.crosslevel][c])
            .collect();
        let psd = welch_psd(&x, ds, m)?;
        let mut o_lo = lo;
        while o_lo < hi * (1.0 - 1e-12) {
            let o_hi = (2.0 * o_lo).min(hi);
            let target = fra.band_variance(ch, o_lo, o_hi);
            let est = psd.band_power(o_lo, o_hi);
            out.push(OctaveCheck {
                channel: match ch {
                    Channel::Profile => "profile",
                    Channel::Alignment => "alignment",
                    Channel::Crosslevel => "crosslevel",
                },
                wavelength_min_m: 2.0 * PI / o_hi,
                wavelength_max_m: 2.0 * PI / o_lo,
                target_rms_m: target.sqrt(),
                sample_rms_m: est.sqrt(),
                ratio: est / target,
            });
            o_lo = o_hi;
        }
    }
    Ok(out)
}

fn prev_power_of_two(n: usize) -> usize {
    if n == 0 {
        0
    } else {
        1 << (usize::BITS - 1 - n.leading_zeros())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A bin-centred sinusoid of amplitude A: the PSD integrates to A²/2 (Parseval with the
    /// Hann window, exact for harmonics k ≥ 2; tolerance 1e-12 relative), all of it within
    /// ±1 bin of Ω (the Hann main lobe).
    #[test]
    fn welch_of_sinusoid_integrates_to_half_a_squared() {
        let (m, ds, a) = (1024, 0.1, 0.003);
        let k = 37;
        let omega = 2.0 * PI * k as f64 / (m as f64 * ds);
        let x: Vec<f64> = (0..4 * m)
            .map(|j| a * (omega * j as f64 * ds + 0.4).cos())
            .collect();
        let psd = welch_psd(&x, ds, m).unwrap();
        assert_eq!(psd.segments, 7);
        let total = psd.band_power(0.0, f64::INFINITY);
        assert!((total / (0.5 * a * a) - 1.0).abs() < 1e-12, "{total}");
        let lobe = psd.band_power(omega - 1.5 * psd.d_omega, omega + 1.5 * psd.d_omega);
        assert!((lobe / total - 1.0).abs() < 1e-12);
        assert!(welch_psd(&x, ds, 1000).is_err());
    }
}
