//! FRA (US Federal Railroad Administration) track-geometry spectra, classes 1–6
//! (docs/references.md §2.1–2.2), one-sided in the spatial angular frequency Ω (rad/m):
//!
//! - vertical profile  S_v(Ω) = k A_v Ω_c² / [Ω² (Ω² + Ω_c²)]
//! - alignment         S_a(Ω) = k A_a Ω_c² / [Ω² (Ω² + Ω_c²)]
//! - cross-level       S_c(Ω) = 4 k A_v Ω_c² / [(Ω² + Ω_c²)(Ω² + Ω_s²)]
//!   (height difference between the rails, not a roll angle)
//!
//! with k = 0.25 and A in cm²·rad/m (× 10⁻⁴ for m²). Band variances in closed form:
//! σ² = k A [F(Ω_u) − F(Ω_l)], F(Ω) = −1/Ω − atan(Ω/Ω_c)/Ω_c (docs/references.md §2.3), and for
//! cross-level the partial-fraction form of 1/[(Ω² + a²)(Ω² + b²)].

/// k of the FRA formulas.
const K: f64 = 0.25;
/// cm² → m².
const CM2: f64 = 1e-4;

/// One irregularity channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Channel {
    /// Vertical profile (mean of the two rails), positive up.
    Profile,
    /// Alignment (lateral), positive to the right.
    Alignment,
    /// Cross-level: right rail height − left rail height.
    Crosslevel,
}

impl Channel {
    /// The three channels in generation order.
    pub const ALL: [Channel; 3] = [Channel::Profile, Channel::Alignment, Channel::Crosslevel];
}

/// Constants of one FRA class (docs/references.md §2.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FraClass {
    /// Class number 1–6.
    pub class: u8,
    /// A_v (cm²·rad/m).
    pub a_v: f64,
    /// A_a (cm²·rad/m).
    pub a_a: f64,
    /// Ω_s (rad/m).
    pub omega_s: f64,
    /// Ω_c (rad/m).
    pub omega_c: f64,
}

/// The table of docs/references.md §2.2.
const TABLE: [(f64, f64, f64); 6] = [
    (1.2107, 3.3634, 0.6046),
    (1.0181, 1.2107, 0.9308),
    (0.6816, 0.4128, 0.8520),
    (0.5376, 0.3027, 1.1312),
    (0.2095, 0.0762, 0.8209),
    (0.0339, 0.0339, 0.4380),
];

impl FraClass {
    /// Constants of class 1–6; `None` otherwise.
    pub fn get(class: u8) -> Option<FraClass> {
        let (a_v, a_a, omega_s) = *TABLE.get(usize::from(class).checked_sub(1)?)?;
        Some(FraClass {
            class,
            a_v,
            a_a,
            omega_s,
            omega_c: 0.8245,
        })
    }

    /// One-sided PSD (m²/(rad/m)) at Ω > 0 (rad/m).
    pub fn psd(&self, ch: Channel, omega: f64) -> f64 {
        let (w2, c2, s2) = (
            omega * omega,
            self.omega_c * self.omega_c,
            self.omega_s * self.omega_s,
        );
        CM2 * match ch {
            Channel::Profile => K * self.a_v * c2 / (w2 * (w2 + c2)),
            Channel::Alignment => K * self.a_a * c2 / (w2 * (w2 + c2)),
            Channel::Crosslevel => 4.0 * K * self.a_v * c2 / ((w2 + c2) * (w2 + s2)),
        }
    }

    /// ∫ S dΩ over [lo, hi] (m²), 0 < lo ≤ hi.
    pub fn band_variance(&self, ch: Channel, lo: f64, hi: f64) -> f64 {
        if hi <= lo {
            return 0.0;
        }
        self.antiderivative(ch, hi) - self.antiderivative(ch, lo)
    }

    fn antiderivative(&self, ch: Channel, w: f64) -> f64 {
        let c = self.omega_c;
        let single = |a: f64| CM2 * K * a * (-1.0 / w - libm::atan(w / c) / c);
        match ch {
            Channel::Profile => single(self.a_v),
            Channel::Alignment => single(self.a_a),
            Channel::Crosslevel => {
                let (a, b) = (c, self.omega_s);
                let scale = CM2 * 4.0 * K * self.a_v * c * c;
                let f = if (b * b - a * a).abs() < 1e-9 * a * a {
                    // Equal poles: ∫ dΩ/(Ω² + a²)² = Ω/(2a²(Ω² + a²)) + atan(Ω/a)/(2a³).
                    w / (2.0 * a * a * (w * w + a * a)) + libm::atan(w / a) / (2.0 * a * a * a)
                } else {
                    (libm::atan(w / a) / a - libm::atan(w / b) / b) / (b * b - a * a)
                };
                scale * f
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Closed-form band RMS against the table of docs/references.md §2.3 (class 5 and 6, three
    /// bands; the table gives 3 digits, tolerance 0.006 mm = its rounding + 1 %-of-digit).
    #[test]
    fn band_rms_matches_physics_table_2_3() {
        let rows: [(u8, f64, f64, [f64; 3]); 6] = [
            (5, 1.0, 50.0, [5.71, 3.45, 4.03]),
            (5, 2.0, 80.0, [7.57, 4.56, 4.19]),
            (5, 0.5, 100.0, [8.59, 5.18, 4.26]),
            (6, 1.0, 50.0, [2.30, 2.30, 2.41]),
            (6, 2.0, 80.0, [3.04, 3.04, 2.56]),
            (6, 0.5, 100.0, [3.46, 3.46, 2.62]),
        ];
        for (class, lmin, lmax, want) in rows {
            let fra = FraClass::get(class).unwrap();
            for (ch, w) in Channel::ALL.iter().zip(want) {
                let rms_mm = fra
                    .band_variance(*ch, 2.0 * PI / lmax, 2.0 * PI / lmin)
                    .sqrt()
                    * 1e3;
                assert!(
                    (rms_mm - w).abs() < 0.006,
                    "class {class} {lmin}-{lmax} m {ch:?}: {rms_mm} mm vs {w}"
                );
            }
        }
    }

    /// The antiderivative is that of the PSD: Simpson over a band (2e5 panels), 1e-9 rel.
    #[test]
    fn band_variance_is_integral_of_psd_tol_1e9() {
        for class in 1..=6 {
            let fra = FraClass::get(class).unwrap();
            for ch in Channel::ALL {
                let (lo, hi) = (0.1, 6.0);
                let n = 200_000;
                let h = (hi - lo) / n as f64;
                let mut sum = 0.0;
                for k in 0..=n {
                    let w = if k == 0 || k == n {
                        1.0
                    } else if k % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    sum += w * fra.psd(ch, lo + k as f64 * h);
                }
                let simpson = sum * h / 3.0;
                let closed = fra.band_variance(ch, lo, hi);
                assert!(
                    ((simpson - closed) / closed).abs() < 1e-9,
                    "class {class} {ch:?}"
                );
            }
        }
        assert!(FraClass::get(0).is_none() && FraClass::get(7).is_none());
    }
}
