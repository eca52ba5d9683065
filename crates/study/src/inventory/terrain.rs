//! A smooth seeded terrain profile along the route: the depth of the ground below the
//! formation (rail) level, which sets the pier heights of the generated inventory.
//!
//! Model: a sum of five sinusoids of wavelengths about 2.4 km, 1.2 km, 600 m, 300 m and
//! 150 m (each jittered ×0.8–1.25) with random phases and amplitudes ∝ √λ, scaled to unit
//! variance, then mapped smoothly into the height band with
//! `h = h_min + (h_max − h_min)·(1 + tanh(0.9·r))/2`. The profile is smooth (no steps
//! between neighbouring piers), always inside the band, and spreads over most of it: a
//! valley-and-ridge landscape of the kind a line on small-radius curves winds through.
//! Engineering choice [E], not a surveyed profile.

use rand::Rng;

/// Depth of ground below formation level along the route.
#[derive(Debug, Clone, PartialEq)]
pub struct Terrain {
    /// (amplitude, wavenumber 2π/λ (rad/m), phase (rad)) per component.
    components: Vec<(f64, f64, f64)>,
    min_m: f64,
    max_m: f64,
}

/// Nominal wavelengths of the components (m).
const WAVELENGTHS_M: [f64; 5] = [2400.0, 1200.0, 600.0, 300.0, 150.0];

impl Terrain {
    /// Draw a terrain whose depth stays inside `[min_m, max_m]` (m).
    pub fn random(rng: &mut impl Rng, min_m: f64, max_m: f64) -> Terrain {
        let mut components: Vec<(f64, f64, f64)> = WAVELENGTHS_M
            .iter()
            .map(|&l| {
                let lambda = l * (0.8 + 0.45 * rng.random::<f64>());
                let phase = std::f64::consts::TAU * rng.random::<f64>();
                (lambda.sqrt(), std::f64::consts::TAU / lambda, phase)
            })
            .collect();
        // Unit variance: Σ a²/2 = 1.
        let variance: f64 = components.iter().map(|c| c.0 * c.0 / 2.0).sum();
        for c in &mut components {
            c.0 /= variance.sqrt();
        }
        Terrain {
            components,
            min_m,
            max_m,
        }
    }

    /// Ground depth below formation level at chainage `s` (m), inside the band.
    pub fn depth_m(&self, s: f64) -> f64 {
        let r: f64 = self
            .components
            .iter()
            .map(|&(a, k, phi)| a * (k * s + phi).sin())
            .sum();
        self.min_m + (self.max_m - self.min_m) * 0.5 * (1.0 + (0.9 * r).tanh())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn terrain_stays_in_band_spreads_and_is_smooth() {
        // Reference: the band 5–30 m of the issue; smoothness: |dh/ds| ≤ 0.35, the analytic
        // bound 25·0.45·Σ(2π/λ)·√(λ/Σλ/2) of the five components.
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let t = Terrain::random(&mut rng, 5.0, 30.0);
        let depths: Vec<f64> = (0..6000).map(|i| t.depth_m(i as f64)).collect();
        let lo = depths.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = depths.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        assert!(lo >= 5.0 && hi <= 30.0, "{lo}..{hi}");
        assert!(hi - lo > 12.0, "spread {lo}..{hi} too narrow");
        let steepest = depths
            .windows(2)
            .map(|w| (w[1] - w[0]).abs())
            .fold(0.0, f64::max);
        assert!(steepest <= 0.35, "slope {steepest}");
    }
}
