//! Standard girder and pier catalogue for the freight line of the seed paper: prestressed
//! concrete T-beam spans of 16, 20, 24 and 32 m (two T-beams per span, one track), and
//! round-ended solid piers whose section grows downwards with a batter.
//!
//! Sources (tags as in `docs/references.md`):
//! - E = 34.5 GPa for C50 girder concrete (GB 50010) [K], G = 0.43 E (railway practice) [K];
//!   ρ = 2600 kg/m³ for prestressed concrete [K].
//! - Girder area, depth, B₂ and the second-moment ranges: docs/references.md §5.2 [E].
//! - Ballasted track (ballast, sleepers, rails, walkways): 3.8 t/m, inside the 3.5–4.5 t/m
//!   of docs/references.md §5.2 [E].
//! - 20 m and 24 m: I_v and I_lat calibrated so that the FE model of one span on its
//!   bearings gives the first vertical / lateral frequencies of seed Table 1 (simulation
//!   column: 6.16 / 12.06 Hz and 5.12 / 8.45 Hz) [P]. Starting point: the closed form of
//!   docs/references.md §5.1; the FE values are lower by the bearing flexibility and rotary
//!   inertia, and I was raised accordingly (test `catalogue_calibration_*`).
//! - 16 m and 32 m: no published frequencies; I_v and I_lat are the middle of the
//!   docs/references.md §5.2 ranges [E].
//! - Torsion constant J (whole deck, effective: a two-girder deck twists mostly by
//!   differential bending): 0.30 m⁴ (0.25 m⁴ for 16 m), the top of docs/references.md §5.2's
//!   0.08–0.3 m⁴ [E]. With smaller J the first torsional mode of the 20 m span falls on
//!   its lateral mode (≈ 12 Hz) and the two mix through the eccentric bearings.
//! - Calibration result (`cargo run --release -p curvebridge-bridge --example
//!   calibrate`): 20 m I_v = 0.7494, I_lat = 3.812 m⁴; 24 m I_v = 1.151, I_lat = 3.514
//!   m⁴. The FE vertical frequency is ≈ 4.5 % below the closed form because the fixed
//!   bearing sits 1.2–1.4 m below the centroid (end rotation drags the whole girder
//!   longitudinally); I_lat is an effective value including bearing flexibility, above
//!   the 1.5–4.5 m⁴ estimate of docs/references.md §5.2 for the same reason.
//! - Bearings: vertical 5×10⁹ N/m and horizontal 1×10⁹ N/m per bearing, inside the
//!   ranges of docs/references.md §5.2 (bearings) [E/K]; fixed at the start of each span, movable
//!   (longitudinally free) at its end.
//! - Piers: C30, E = 3.0×10¹⁰ Pa, ρ = 2500 kg/m³; top 5.0 × 2.0 m (16–24 m spans) or
//!   6.0 × 2.4 m (32 m); batter 1:40 on each face; cap 1.2 m deep, 1.0 m wider and 0.6 m
//!   longer than the top. All inside docs/references.md §5.2 (piers) [E].

use crate::BridgeError;
use crate::element::Section;

/// Concrete of the girders: E (Pa).
pub const GIRDER_E_PA: f64 = 34.5e9;
/// Shear-to-Young ratio G/E used for all concrete.
pub const G_OVER_E: f64 = 0.43;
/// Density of prestressed concrete (kg/m³).
pub const GIRDER_DENSITY: f64 = 2600.0;
/// Ballasted track mass per length (kg/m).
pub const TRACK_MASS_KG_PER_M: f64 = 3800.0;
/// Width over which the ballast mass is spread, for its roll inertia (m).
pub const BALLAST_WIDTH_M: f64 = 4.0;
/// Depth of ballast + sleeper + rail above the girder top (m).
pub const TRACK_DEPTH_M: f64 = 0.75;
/// Bearing height between girder soffit and pier cap (m).
pub const BEARING_HEIGHT_M: f64 = 0.1;

/// One standard span.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GirderType {
    /// Nominal (calculated) span (m).
    pub span_m: f64,
    /// Girder depth (m).
    pub depth_m: f64,
    /// Cross-section area of one T-beam (m²).
    pub area_per_beam_m2: f64,
    /// Vertical second moment of the two-beam deck (m⁴).
    pub i_vertical_m4: f64,
    /// Lateral second moment of the two-beam deck (effective, m⁴).
    pub i_lateral_m4: f64,
    /// St Venant torsion constant of the deck (effective, m⁴).
    pub j_m4: f64,
    /// Vertical stiffness of one bearing (N/m).
    pub bearing_vertical_n_per_m: f64,
    /// Horizontal stiffness of one bearing in its restrained directions (N/m).
    pub bearing_horizontal_n_per_m: f64,
}

/// The girder catalogue (16, 20, 24, 32 m).
pub const GIRDERS: [GirderType; 4] = [
    GirderType {
        span_m: 16.0,
        depth_m: 1.5,
        area_per_beam_m2: 1.0,
        i_vertical_m4: 0.50,
        i_lateral_m4: 2.5,
        j_m4: 0.25,
        bearing_vertical_n_per_m: 5e9,
        bearing_horizontal_n_per_m: 1e9,
    },
    GirderType {
        span_m: 20.0,
        depth_m: 1.8,
        area_per_beam_m2: 1.1,
        i_vertical_m4: 0.7494,
        i_lateral_m4: 3.812,
        j_m4: 0.30,
        bearing_vertical_n_per_m: 5e9,
        bearing_horizontal_n_per_m: 1e9,
    },
    GirderType {
        span_m: 24.0,
        depth_m: 2.1,
        area_per_beam_m2: 1.25,
        i_vertical_m4: 1.151,
        i_lateral_m4: 3.514,
        j_m4: 0.30,
        bearing_vertical_n_per_m: 5e9,
        bearing_horizontal_n_per_m: 1e9,
    },
    GirderType {
        span_m: 32.0,
        depth_m: 2.5,
        area_per_beam_m2: 1.5,
        i_vertical_m4: 2.1,
        i_lateral_m4: 4.5,
        j_m4: 0.30,
        bearing_vertical_n_per_m: 5e9,
        bearing_horizontal_n_per_m: 1e9,
    },
];

impl GirderType {
    /// The catalogue entry of a span (must be 16, 20, 24 or 32 m within 1 mm).
    pub fn for_span(span_m: f64) -> Result<GirderType, BridgeError> {
        GIRDERS
            .iter()
            .find(|g| (g.span_m - span_m).abs() < 1e-3)
            .copied()
            .ok_or_else(|| {
                BridgeError::Invalid(format!(
                    "span_m = {span_m}: no standard girder; the catalogue has 16, 20, 24 and 32 m"
                ))
            })
    }

    /// Mass per length of the deck: two T-beams plus ballasted track (kg/m).
    pub fn mass_kg_per_m(&self) -> f64 {
        2.0 * self.area_per_beam_m2 * GIRDER_DENSITY + TRACK_MASS_KG_PER_M
    }

    /// Height of the girder centroid above the bearing (m): centroid at 0.6 of the depth
    /// above the soffit (T-section with the flange on top), plus the bearing.
    pub fn centroid_above_bearing_m(&self) -> f64 {
        0.6 * self.depth_m + BEARING_HEIGHT_M
    }

    /// Height of the rail head above the girder centroid (m).
    pub fn rail_above_centroid_m(&self) -> f64 {
        0.4 * self.depth_m + TRACK_DEPTH_M
    }

    /// Beam section of the deck as one spine along the girder centroid, local y vertical
    /// (I_z = vertical bending), local z lateral, for beam centre spacing `b2_m`.
    pub fn section(&self, b2_m: f64) -> Section {
        let beams = 2.0 * self.area_per_beam_m2 * GIRDER_DENSITY;
        // Roll inertia: two beams at ±B₂/2 plus ballast spread over its width.
        let roll = beams * (b2_m / 2.0).powi(2)
            + beams * self.depth_m.powi(2) / 12.0
            + TRACK_MASS_KG_PER_M * BALLAST_WIDTH_M.powi(2) / 12.0;
        Section {
            e_pa: GIRDER_E_PA,
            g_pa: G_OVER_E * GIRDER_E_PA,
            area_m2: 2.0 * self.area_per_beam_m2,
            iz_m4: self.i_vertical_m4,
            iy_m4: self.i_lateral_m4,
            j_m4: self.j_m4,
            mass_kg_per_m: self.mass_kg_per_m(),
            torsional_inertia_kg_m: roll,
            rotary_z_kg_m: GIRDER_DENSITY * self.i_vertical_m4,
            rotary_y_kg_m: GIRDER_DENSITY * self.i_lateral_m4,
        }
    }
}

/// Pier concrete E (Pa), C30.
pub const PIER_E_PA: f64 = 3.0e10;
/// Pier concrete density (kg/m³).
pub const PIER_DENSITY: f64 = 2500.0;
/// Batter of each pier face: 1 horizontal in `PIER_BATTER` vertical.
pub const PIER_BATTER: f64 = 40.0;
/// Pier cap depth (m).
pub const CAP_DEPTH_M: f64 = 1.2;

/// A round-ended solid pier type.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PierType {
    /// Transverse width at the top (m), across the track.
    pub top_transverse_m: f64,
    /// Longitudinal thickness at the top (m), along the track (= end diameter).
    pub top_longitudinal_m: f64,
}

/// Section properties of a round-ended solid section: a rectangle (b − d) × d with two
/// half-discs of diameter d at its ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoundEnded {
    pub area_m2: f64,
    /// Second moment for bending in the longitudinal direction (m⁴).
    pub i_longitudinal_m4: f64,
    /// Second moment for bending in the transverse direction (m⁴).
    pub i_transverse_m4: f64,
    /// St Venant torsion constant (m⁴), Roark's rectangle formula on the equivalent
    /// rectangle of the same area and thickness d.
    pub j_m4: f64,
}

/// Properties of a round-ended section of width `b` (transverse) and thickness `d`.
pub fn round_ended(b: f64, d: f64) -> RoundEnded {
    use std::f64::consts::PI;
    let r = d / 2.0;
    let flat = (b - d).max(0.0);
    let disc = PI * r * r;
    let area = flat * d + disc;
    let i_long = flat * d.powi(3) / 12.0 + PI * d.powi(4) / 64.0;
    // Half discs with their flat edge at ±flat/2: I = πr⁴/8 + A a² + 2 A a ȳ, ȳ = 4r/3π.
    let a = flat / 2.0;
    let half = disc / 2.0;
    let ybar = 4.0 * r / (3.0 * PI);
    let i_half = PI * r.powi(4) / 8.0 + half * a * a + 2.0 * half * a * ybar;
    let i_trans = d * flat.powi(3) / 12.0 + 2.0 * i_half;
    let be = area / d;
    let j =
        be * d.powi(3) * (1.0 / 3.0 - 0.21 * (d / be) * (1.0 - d.powi(4) / (12.0 * be.powi(4))));
    RoundEnded {
        area_m2: area,
        i_longitudinal_m4: i_long,
        i_transverse_m4: i_trans,
        j_m4: j,
    }
}

impl PierType {
    /// The pier type used under spans of `span_m`.
    pub fn for_span(span_m: f64) -> PierType {
        if span_m > 28.0 {
            PierType {
                top_transverse_m: 6.0,
                top_longitudinal_m: 2.4,
            }
        } else {
            PierType {
                top_transverse_m: 5.0,
                top_longitudinal_m: 2.0,
            }
        }
    }

    /// Outer dimensions (transverse, longitudinal) at `depth_m` below the top (m).
    pub fn dims_at(&self, depth_m: f64) -> (f64, f64) {
        let grow = 2.0 * depth_m.max(0.0) / PIER_BATTER;
        (self.top_transverse_m + grow, self.top_longitudinal_m + grow)
    }

    /// Beam section at `depth_m` below the top, local y along the track (longitudinal)
    /// and local z across it, local x the pier axis.
    pub fn section_at(&self, depth_m: f64) -> Section {
        let (b, d) = self.dims_at(depth_m);
        let p = round_ended(b, d);
        Section {
            e_pa: PIER_E_PA,
            g_pa: G_OVER_E * PIER_E_PA,
            area_m2: p.area_m2,
            // Bending in the x–y plane (displacement along the track) uses the
            // longitudinal second moment; x–z (across the track) the transverse one.
            iz_m4: p.i_longitudinal_m4,
            iy_m4: p.i_transverse_m4,
            j_m4: p.j_m4,
            mass_kg_per_m: PIER_DENSITY * p.area_m2,
            torsional_inertia_kg_m: PIER_DENSITY * (p.i_longitudinal_m4 + p.i_transverse_m4),
            rotary_z_kg_m: PIER_DENSITY * p.i_longitudinal_m4,
            rotary_y_kg_m: PIER_DENSITY * p.i_transverse_m4,
        }
    }

    /// Cap mass (kg) and its rotary inertias about its own (longitudinal, vertical,
    /// transverse) axes (kg·m²): a block 1.0 m wider and 0.6 m longer than the top.
    pub fn cap(&self) -> (f64, [f64; 3]) {
        let (b, d, t) = (
            self.top_transverse_m + 1.0,
            self.top_longitudinal_m + 0.6,
            CAP_DEPTH_M,
        );
        let m = PIER_DENSITY * b * d * t;
        let box_i = |p: f64, q: f64| m * (p * p + q * q) / 12.0;
        (m, [box_i(b, t), box_i(b, d), box_i(d, t)])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_ended_section_reduces_to_a_disc_and_matches_rectangle_plus_disc_area_tol_1e_12() {
        // b = d: a disc of diameter d.
        let p = round_ended(2.0, 2.0);
        let disc_i = std::f64::consts::PI * 16.0 / 64.0;
        assert!((p.area_m2 - std::f64::consts::PI).abs() < 1e-12);
        assert!((p.i_longitudinal_m4 - disc_i).abs() < 1e-12);
        assert!((p.i_transverse_m4 - disc_i).abs() < 1e-12);
        // Transverse I of a 5 × 2 section by parallel axes on the two half discs, done
        // independently: rectangle 2·3³/12 = 4.5; each half disc πr⁴/8 + A(a + ȳ)² − Aȳ².
        let p = round_ended(5.0, 2.0);
        let (r, a) = (1.0_f64, 1.5_f64);
        let ah = std::f64::consts::PI * r * r / 2.0;
        let yb = 4.0 * r / (3.0 * std::f64::consts::PI);
        let ic = std::f64::consts::PI * r.powi(4) / 8.0 - ah * yb * yb;
        let want = 4.5 + 2.0 * (ic + ah * (a + yb).powi(2));
        assert!(
            (p.i_transverse_m4 - want).abs() < 1e-12,
            "{} vs {want}",
            p.i_transverse_m4
        );
    }

    #[test]
    fn unknown_span_is_a_clear_error() {
        let e = GirderType::for_span(18.0).unwrap_err().to_string();
        assert!(
            e.contains("span_m = 18") && e.contains("16, 20, 24 and 32"),
            "{e}"
        );
    }
}
