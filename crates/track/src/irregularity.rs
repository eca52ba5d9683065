//! FRA track irregularity: space-domain samples of vertical profile, alignment and
//! cross-level by the spectral-representation method (docs/references.md §2.4), and the left and
//! right rail irregularities derived from them.
//!
//! r(x) = Σ_k a_k cos(Ω_k x + φ_k) with φ_k uniform on [0, 2π) (independent sets per
//! channel, from a ChaCha8 stream seeded with the u64 seed) and a_k = √(2 σ_k²), where
//! σ_k² = ∫ S dΩ over the frequency bin of Ω_k clipped to the band (closed form), so the
//! terms' variances add up exactly to the band variance of docs/references.md §2.3. The
//! frequencies are the harmonics Ω_k = 2πk/P of a period P = n·Δs ≥ the sample length
//! (n a power of two), so the series is evaluated at all n grid points by one inverse FFT
//! per channel, together with its exact derivative (the iΩ_k-weighted series). Between
//! grid points `at`/`slope_at` interpolate by cubic Hermite from the exact values and
//! slopes (C¹, relative error ≈ (Ω Δs)⁴/384 ≈ 3·10⁻⁵ at λ = 1 m, Δs = 0.05 m): O(1) per
//! call, never a sum over the series.
//!
//! Default band 1–50 m: the usual Chinese VBI truncation (docs/references.md §2.3); at the seed's
//! 40–80 km/h it excites 0.22–22 Hz, which covers the carbody and bogie modes, the 3.6 Hz
//! pier mode and the deck modes up to the 20 Hz low-pass of the acceleration checks,
//! without the long wavelengths that a real line's alignment survey would remove.
//!
//! A raised-cosine fade-in over the first `fade_m` metres (default 20 m) starts the
//! excitation smoothly (value and slope zero at s = 0); before s = 0 the irregularity is
//! zero. Beyond P the sample repeats (the series is P-periodic).
//!
//! **Where a sample lies on the route.** A sample has its own coordinate x; it is read at
//! x = s − `origin_m` for route chainage s (default origin 0: read at route chainage). A
//! campaign lays one realisation relative to each bridge by giving every bridge the same
//! seed and an origin a fixed distance before its first abutment
//! ([`Irregularity::with_origin`] shares the generated grid, so the shift costs nothing).
//!
//! Rails (docs/references.md §2.4, gauge irregularity neglected): left vertical = profile − c/2,
//! right vertical = profile + c/2 (c = cross-level, right minus left), both lateral =
//! alignment.
//!
//! Determinism: phases from `rand_chacha` words, FFT and amplitudes with `libm` and IEEE
//! arithmetic only, so the same parameters give bit-identical samples on every platform
//! and thread count.

mod spectrum;
mod welch;

pub use spectrum::{Channel, FraClass};
pub use welch::{OctaveCheck, Psd, octave_check, welch_psd};

use crate::TrackError;
use crate::fft::{C64, Fft};
use rand::{RngCore, SeedableRng};
use std::f64::consts::PI;
use std::sync::Arc;

/// What to generate.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct IrregularityParams {
    /// FRA class 1–6.
    pub class: u8,
    /// Length of the sample (m).
    pub length_m: f64,
    /// Random seed of the phases.
    pub seed: u64,
    /// Shortest wavelength (m).
    pub band_min_m: f64,
    /// Longest wavelength (m).
    pub band_max_m: f64,
    /// Route chainage where the sample's own coordinate is zero (m): the sample is read at
    /// x = s − origin_m. It only places the sample; the generated values do not depend on
    /// it. Default 0.
    #[serde(default)]
    pub origin_m: f64,
}

impl Default for IrregularityParams {
    /// Class 5 (the seed's), 2000 m, seed 1, band 1–50 m.
    fn default() -> Self {
        IrregularityParams {
            class: 5,
            length_m: 2000.0,
            seed: 1,
            band_min_m: 1.0,
            band_max_m: 50.0,
            origin_m: 0.0,
        }
    }
}

impl IrregularityParams {
    /// FRA `class` over `length_m` with `seed` and the default 1–50 m band.
    pub fn fra(class: u8, length_m: f64, seed: u64) -> Self {
        IrregularityParams {
            class,
            length_m,
            seed,
            ..Default::default()
        }
    }
    /// The same sample read from route chainage 0 (what is generated; `origin_m` only
    /// places it).
    pub fn at_route_origin(&self) -> IrregularityParams {
        IrregularityParams {
            origin_m: 0.0,
            ..self.clone()
        }
    }

    /// Check the parameters; the error names the field and value.
    pub fn validate(&self) -> Result<FraClass, TrackError> {
        let o = "irregularity";
        if !self.origin_m.is_finite() {
            return Err(TrackError::field(
                o,
                "origin_m",
                self.origin_m,
                "must be a finite chainage",
            ));
        }
        let fra = FraClass::get(self.class)
            .ok_or_else(|| TrackError::field(o, "class", self.class, "FRA classes are 1 to 6"))?;
        if !(self.length_m.is_finite() && self.length_m > 0.0) {
            return Err(TrackError::field(
                o,
                "length_m",
                self.length_m,
                "must be > 0",
            ));
        }
        let band = format!("{},{}", self.band_min_m, self.band_max_m);
        if !(self.band_min_m.is_finite() && self.band_min_m > 0.0) {
            return Err(TrackError::field(
                o,
                "band (m)",
                band,
                "the shortest wavelength must be > 0",
            ));
        }
        if !(self.band_max_m.is_finite() && self.band_max_m > self.band_min_m) {
            return Err(TrackError::field(
                o,
                "band (m)",
                band,
                "the longest wavelength must exceed the shortest",
            ));
        }
        Ok(fra)
    }
    /// Expected RMS of each channel over the band (m), closed form: profile, alignment,
    /// cross-level.
    pub fn target_rms(&self) -> Result<[f64; 3], TrackError> {
        let fra = self.validate()?;
        let (lo, hi) = (2.0 * PI / self.band_max_m, 2.0 * PI / self.band_min_m);
        Ok(Channel::ALL.map(|ch| fra.band_variance(ch, lo, hi).sqrt()))
    }
}

/// How a sample is discretised (numerical knobs with documented defaults).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct Sampling {
    /// Grid step Δs of the pre-sampled series (m); must be ≤ band_min / 4.
    pub step_m: f64,
    /// Length of the raised-cosine fade-in (m); 0 for none.
    pub fade_m: f64,
    /// Least number of harmonics inside the band (lengthens the period P if needed).
    pub min_terms: usize,
}

impl Default for Sampling {
    fn default() -> Self {
        Sampling {
            step_m: 0.05,
            fade_m: 20.0,
            min_terms: 1024,
        }
    }
}

/// One term a·cos(Ω x + φ) of the trigonometric series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Term {
    /// Harmonic number k: Ω = 2πk/P.
    pub harmonic: usize,
    /// Spatial angular frequency Ω (rad/m).
    pub omega: f64,
    /// Amplitude a = √(2σ²) (m).
    pub amplitude_m: f64,
    /// Phase φ (rad).
    pub phase_rad: f64,
}

/// The series behind a sample: period and terms of profile, alignment and cross-level.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Period P = n·Δs (m).
    pub period_m: f64,
    /// Terms per channel, in [`Channel::ALL`] order.
    pub channels: [Vec<Term>; 3],
}

impl Series {
    /// Terms of the harmonics of P = n·step inside the band, with phases drawn in order
    /// (channel by channel, k ascending) from ChaCha8 seeded with `p.seed`.
    fn new(p: &IrregularityParams, fra: &FraClass, n: usize, step_m: f64) -> Series {
        let (lo, hi) = (2.0 * PI / p.band_max_m, 2.0 * PI / p.band_min_m);
        let period_m = n as f64 * step_m;
        let d_omega = 2.0 * PI / period_m;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(p.seed);
        let channels = Channel::ALL.map(|ch| {
            let mut terms = Vec::new();
            for k in 1..n / 2 {
                let omega = k as f64 * d_omega;
                let b_lo = (omega - 0.5 * d_omega).max(lo);
                let b_hi = (omega + 0.5 * d_omega).min(hi);
                if b_hi <= b_lo {
                    continue;
                }
                let u = (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
                terms.push(Term {
                    harmonic: k,
                    omega,
                    amplitude_m: (2.0 * fra.band_variance(ch, b_lo, b_hi)).sqrt(),
                    phase_rad: u * 2.0 * PI,
                });
            }
            terms
        });
        Series { period_m, channels }
    }

    /// Direct sum of one channel at x (m), no fade-in: the definition, for checks.
    pub fn sum(&self, channel: usize, x: f64) -> f64 {
        self.channels[channel]
            .iter()
            .map(|t| t.amplitude_m * (t.omega * x + t.phase_rad).cos())
            .sum()
    }
}

/// Largest grid (points): 2²² × 48 bytes ≈ 200 MB.
const MAX_POINTS: usize = 1 << 22;

/// Irregularity under one point of the track (m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailIrregularity {
    /// Vertical profile, positive up.
    pub profile: f64,
    /// Alignment, positive to the right.
    pub alignment: f64,
    /// Cross-level: right rail height − left rail height.
    pub crosslevel: f64,
    /// Left rail vertical = profile − cross-level/2, positive up.
    pub left_vertical: f64,
    /// Right rail vertical = profile + cross-level/2, positive up.
    pub right_vertical: f64,
    /// Left rail lateral = alignment, positive to the right.
    pub left_lateral: f64,
    /// Right rail lateral = alignment, positive to the right.
    pub right_lateral: f64,
}

impl RailIrregularity {
    fn from_channels(p: f64, a: f64, c: f64) -> Self {
        RailIrregularity {
            profile: p,
            alignment: a,
            crosslevel: c,
            left_vertical: p - 0.5 * c,
            right_vertical: p + 0.5 * c,
            left_lateral: a,
            right_lateral: a,
        }
    }
    /// Cross-level as a roll angle on the 1.5 m rail-centre base (rad), right rail up.
    pub fn crosslevel_angle(&self) -> f64 {
        self.crosslevel / crate::RAIL_CENTRE_BASE_M
    }
}

struct Grid {
    params: IrregularityParams,
    sampling: Sampling,
    series: Series,
    /// Per node: profile, d/ds, alignment, d/ds, cross-level, d/ds (m, m/m).
    nodes: Vec<[f64; 6]>,
}

impl std::fmt::Debug for Grid {
    /// A summary: the grid itself is megabytes.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Grid")
            .field("params", &self.params)
            .field("sampling", &self.sampling)
            .field("points", &self.nodes.len())
            .field("period_m", &self.series.period_m)
            .finish()
    }
}

/// A sampled irregularity along the track. Cheap to clone (shared grid).
#[derive(Debug, Clone)]
pub struct Irregularity {
    grid: Option<Arc<Grid>>,
    /// Route chainage of the sample's x = 0 (m).
    origin_m: f64,
}

impl Irregularity {
    /// Generate a sample with the default [`Sampling`].
    pub fn generate(p: &IrregularityParams) -> Result<Irregularity, TrackError> {
        Irregularity::generate_with(p, &Sampling::default())
    }

    /// Generate a sample with explicit discretisation settings.
    pub fn generate_with(p: &IrregularityParams, s: &Sampling) -> Result<Irregularity, TrackError> {
        let fra = p.validate()?;
        let o = "irregularity";
        if !(s.step_m.is_finite() && s.step_m > 0.0 && s.step_m <= p.band_min_m / 4.0) {
            return Err(TrackError::field(
                o,
                "step_m",
                s.step_m,
                &format!(
                    "must be > 0 and ≤ a quarter of the shortest wavelength ({} m)",
                    p.band_min_m / 4.0
                ),
            ));
        }
        if !(s.fade_m.is_finite() && s.fade_m >= 0.0) {
            return Err(TrackError::field(o, "fade_m", s.fade_m, "must be ≥ 0"));
        }
        let (lo, hi) = (2.0 * PI / p.band_max_m, 2.0 * PI / p.band_min_m);
        let min_period = p
            .length_m
            .max(s.min_terms as f64 * 2.0 * PI / (hi - lo))
            .max(8.0 * p.band_max_m);
        let wanted = (min_period / s.step_m).ceil();
        if wanted > MAX_POINTS as f64 {
            let (field, value, fix) = if p.length_m >= min_period {
                ("length_m", p.length_m.to_string(), "a shorter sample")
            } else {
                (
                    "band (m)",
                    format!("{},{}", p.band_min_m, p.band_max_m),
                    "a narrower band",
                )
            };
            return Err(TrackError::field(
                o,
                field,
                value,
                &format!(
                    "needs {wanted} grid points at step {} m (period {min_period:.0} m), more than {MAX_POINTS}: use a coarser step or {fix}",
                    s.step_m
                ),
            ));
        }
        let n = (wanted as usize).next_power_of_two().max(16);
        let series = Series::new(p, &fra, n, s.step_m);
        let fft = Fft::new(n);
        let mut nodes = vec![[0.0; 6]; n];
        let mut spec = vec![[0.0; 2]; n];
        for (c, terms) in series.channels.iter().enumerate() {
            spec.iter_mut().for_each(|z| *z = [0.0, 0.0]);
            // Hermitian spectra G (value) and H = iΩG (slope), packed as G + iH so that one
            // inverse FFT returns value + i·slope: G_k = g, G_{n−k} = conj(g), H_{n−k} =
            // conj(H_k), with g = (a/2)e^{iφ}.
            for t in terms {
                let g = [
                    0.5 * t.amplitude_m * libm::cos(t.phase_rad),
                    0.5 * t.amplitude_m * libm::sin(t.phase_rad),
                ];
                let h = [-t.omega * g[1], t.omega * g[0]];
                spec[t.harmonic] = add_i(g, h);
                spec[n - t.harmonic] = add_i([g[0], -g[1]], [h[0], -h[1]]);
            }
            fft.inverse(&mut spec);
            for (node, z) in nodes.iter_mut().zip(&spec) {
                node[2 * c] = z[0];
                node[2 * c + 1] = z[1];
            }
        }
        Ok(Irregularity {
            grid: Some(Arc::new(Grid {
                params: p.at_route_origin(),
                sampling: s.clone(),
                series,
                nodes,
            })),
            origin_m: p.origin_m,
        })
    }

    /// No irregularity.
    pub fn zero() -> Irregularity {
        Irregularity {
            grid: None,
            origin_m: 0.0,
        }
    }

    /// The same sample (shared grid) read with its x = 0 at route chainage `origin_m`.
    pub fn with_origin(&self, origin_m: f64) -> Irregularity {
        Irregularity {
            grid: self.grid.clone(),
            origin_m,
        }
    }

    /// The parameters of this sample, its origin included (`None` for
    /// [`Irregularity::zero`]).
    pub fn params(&self) -> Option<IrregularityParams> {
        self.grid.as_ref().map(|g| IrregularityParams {
            origin_m: self.origin_m,
            ..g.params.clone()
        })
    }

    /// The trigonometric series behind the sample (`None` for [`Irregularity::zero`]).
    pub fn series(&self) -> Option<&Series> {
        self.grid.as_ref().map(|g| &g.series)
    }

    /// Period P of the sample (m); infinite for [`Irregularity::zero`].
    pub fn period_m(&self) -> f64 {
        self.grid
            .as_ref()
            .map_or(f64::INFINITY, |g| g.nodes.len() as f64 * g.sampling.step_m)
    }

    /// Values at chainage `s` (m).
    pub fn at(&self, s: f64) -> RailIrregularity {
        self.at_and_slope(s).0
    }

    /// Derivatives d/ds at chainage `s` (m/m); multiply by the speed for velocities.
    pub fn slope_at(&self, s: f64) -> RailIrregularity {
        self.at_and_slope(s).1
    }

    /// Values (m) and slopes d/ds (m/m) at route chainage `s` in one call (the sample's
    /// x = s − origin).
    pub fn at_and_slope(&self, s: f64) -> (RailIrregularity, RailIrregularity) {
        let Some(g) = &self.grid else {
            return Default::default();
        };
        let s = s - self.origin_m;
        if s.is_nan() || s <= 0.0 || s.is_infinite() {
            return Default::default();
        }
        let ds = g.sampling.step_m;
        let inv_ds = 1.0 / ds;
        let n = g.nodes.len();
        let u = s * inv_ds;
        let cell = u.floor();
        let t = u - cell;
        let j0 = (cell as u64 & (n as u64 - 1)) as usize; // n is a power of two
        let j1 = if j0 + 1 == n { 0 } else { j0 + 1 };
        let (a, b) = (&g.nodes[j0], &g.nodes[j1]);
        // Cubic Hermite basis and derivatives (per unit t).
        let t2 = t * t;
        let t3 = t2 * t;
        let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let h10 = t3 - 2.0 * t2 + t;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = t3 - t2;
        let d00 = 6.0 * t2 - 6.0 * t;
        let d10 = 3.0 * t2 - 4.0 * t + 1.0;
        let d01 = -d00;
        let d11 = 3.0 * t2 - 2.0 * t;
        let mut val = [0.0; 3];
        let mut der = [0.0; 3];
        for c in 0..3 {
            let (y0, m0, y1, m1) = (a[2 * c], a[2 * c + 1] * ds, b[2 * c], b[2 * c + 1] * ds);
            val[c] = h00 * y0 + h10 * m0 + h01 * y1 + h11 * m1;
            der[c] = (d00 * y0 + d10 * m0 + d01 * y1 + d11 * m1) * inv_ds;
        }
        let fade = g.sampling.fade_m;
        if s < fade {
            let x = PI * s / fade;
            let w = 0.5 * (1.0 - libm::cos(x));
            let dw = 0.5 * PI / fade * libm::sin(x);
            for c in 0..3 {
                der[c] = w * der[c] + dw * val[c];
                val[c] *= w;
            }
        }
        (
            RailIrregularity::from_channels(val[0], val[1], val[2]),
            RailIrregularity::from_channels(der[0], der[1], der[2]),
        )
    }
}

/// a + i·b for complex a, b.
fn add_i(a: C64, b: C64) -> C64 {
    [a[0] - b[1], a[1] + b[0]]
}

#[cfg(test)]
mod tests;
