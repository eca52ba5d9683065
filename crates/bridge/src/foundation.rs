//! Pile-group foundations of the piers by the **m method**, the subgrade-reaction method
//! of the Chinese bridge foundation codes for laterally loaded piles (TB 10093-2017 *Code
//! for design on subsoil and foundation of railway bridge and culvert*, annex on the
//! "m method"; JTG 3363-2019, annex L), with the equivalent fixity depth of Davisson &
//! Robinson (1965) tying it to the corrected height Δh of seed eq. (12).
//!
//! **Soil.** The horizontal subgrade modulus grows linearly with depth z below the pile
//! cap base: k_h(z) = m·z. The m method tables give m (MN/m⁴) by soil: 3–5 flow-plastic
//! clay and mud, 5–10 soft-plastic to plastic clay and silty sand, 10–20 hard-plastic
//! clay and fine/medium sand, 20–30 hard clay and coarse sand, 30–80 gravels.
//!
//! **One pile** (bored, concrete E = 3.0×10¹⁰ Pa, diameter d, length h): calculation
//! width b₀ = k_f·k·(d + 1) (d ≥ 1 m, k_f = 0.9 for round piles, k the row-interaction
//! factor of the code), deformation coefficient α = (m·b₀/EI)^{1/5} (the inverse of the
//! relative stiffness factor T of Matlock & Reese). For a long pile (αh ≥ 4) the head
//! flexibilities at the ground are x₀ = H·A_x/(α³EI) + M·B_x/(α²EI),
//! ψ₀ = H·A_φ/(α²EI) + M·B_φ/(αEI) with A_x = 2.441, B_x = A_φ = 1.621, B_φ = 1.751 (the
//! code's table for αh ≥ 4; Matlock & Reese 1960 give 2.435, 1.623, 1.750). Their inverse
//! is the head stiffness: ρ₂ (force per unit translation, rotation held), ρ₃ (coupling),
//! ρ₄ (moment per unit rotation, translation held). Axial: ρ₁ = 1/(ξh/(EA) + 1/(C₀A₀)),
//! friction pile ξ = ½, tip modulus C₀ = m₀h with m₀ = m, tip bearing area A₀ = π(d/2 +
//! h·tan(φ̄/4))² limited to πs²/4 by the pile spacing s (φ̄ = 20°).
//!
//! **Group under a rigid cap** (low cap: its base at the ground, no passive resistance of
//! the cap sides counted, pile mass neglected): horizontal n·ρ₂, coupling n·ρ₃, rocking
//! n·ρ₄ + ρ₁·Σxᵢ², vertical n·ρ₁, torsion Σ(ρ₂,long·yᵢ² + ρ₂,trans·xᵢ²). In the FE model the
//! 2 × 2 sway–rocking block of each horizontal direction is exact as a horizontal spring
//! n·ρ₂ at e = ρ₃/ρ₂ below the cap base plus a rocking spring n(ρ₄ − ρ₃²/ρ₂) + ρ₁Σxᵢ².
//!
//! **Δh.** A pile clamped at depth L_f below the ground with its head fixed against
//! rotation has the head translation of the elastic pile for L_f ≈ 1.8 T in soil of
//! linearly growing modulus (Davisson & Robinson 1965, "depth to fixity"). We read the
//! corrected height Δh of seed eq. (12) — "accounts for soil characteristics", for piers
//! with pile foundations — as this fixity depth of the group's piles in the transverse
//! direction (the one eq. 12 checks): Δh = 1.8/α_trans, so m = EI/(b₀·(Δh/1.8)⁵). Δh = 0
//! means no soil correction: a rigid foundation (spread footing on rock), the pier
//! clamped at its base.

use crate::assembly::{Link, Part};
use crate::catalogue::PierType;
use crate::element::Section;
use std::f64::consts::PI;

/// Pile concrete E (Pa), C30 bored piles.
pub const PILE_E_PA: f64 = 3.0e10;
/// Flexibility coefficients of a long pile head (αh ≥ 4), m method table.
pub const A_X: f64 = 2.441;
/// Coupling flexibility coefficient B_x = A_φ.
pub const B_X: f64 = 1.621;
/// Rotation flexibility coefficient B_φ.
pub const B_PHI: f64 = 1.751;
/// Smallest αh for which the long-pile coefficients hold (the code's table: αh ≥ 4).
pub const MIN_ALPHA_H: f64 = 4.0;
/// Fixity-depth factor L_f = 1.8 T (Davisson & Robinson 1965).
pub const FIXITY_FACTOR: f64 = 1.8;
/// Mean friction angle of the soil along the pile for the tip area spread (deg).
pub const FRICTION_ANGLE_DEG: f64 = 20.0;
/// Shape factor k_f of round piles in b₀.
const K_F: f64 = 0.9;

/// A standard group of bored piles under a rectangular cap.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PileGroup {
    /// Pile diameter d (m).
    pub diameter_m: f64,
    /// Pile length h below the cap base (m).
    pub length_m: f64,
    /// Piles per row along the track (rows are across it).
    pub along: usize,
    /// Piles per row across the track.
    pub across: usize,
    /// Centre spacing s of the piles, both ways (m).
    pub spacing_m: f64,
    /// Cap thickness (m).
    pub cap_thickness_m: f64,
}

/// Stiffness of a pile group at its cap base, in the pier's axes.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct CapStiffness {
    /// Soil m (N/m⁴).
    pub m_n_per_m4: f64,
    /// Horizontal n·ρ₂ along / across the track (N/m).
    pub horizontal_n_per_m: [f64; 2],
    /// Sway–rocking coupling n·ρ₃ along / across (N).
    pub coupling_n: [f64; 2],
    /// Rocking n·ρ₄ + ρ₁Σx² of longitudinal / transverse sway (N·m/rad).
    pub rocking_n_m_per_rad: [f64; 2],
    /// Vertical n·ρ₁ (N/m).
    pub vertical_n_per_m: f64,
    /// Torsion about the vertical (N·m/rad).
    pub torsion_n_m_per_rad: f64,
    /// Deformation coefficient α along / across (1/m).
    pub alpha_per_m: [f64; 2],
}

impl CapStiffness {
    /// The two ground links that carry this stiffness at the cap-base node `node` at
    /// `base` (global position, m), `axes` = [along, up, across] of the pier: per
    /// direction a horizontal spring at e below the base and a rocking spring (the
    /// second link also holds the vertical and torsional springs).
    pub fn links(&self, node: usize, base: [f64; 3], axes: [[f64; 3]; 3], part: Part) -> [Link; 2] {
        let (e_l, r_l) = self.equivalent_springs(0);
        let (e_t, r_t) = self.equivalent_springs(1);
        let link = |e: f64, k: [f64; 6]| Link {
            a: node,
            b: None,
            point: [base[0], base[1] - e, base[2]],
            axes,
            k,
            part,
        };
        [
            link(e_l, [self.horizontal_n_per_m[0], 0.0, 0.0, 0.0, 0.0, r_l]),
            link(
                e_t,
                [
                    0.0,
                    self.vertical_n_per_m,
                    self.horizontal_n_per_m[1],
                    r_t,
                    self.torsion_n_m_per_rad,
                    0.0,
                ],
            ),
        ]
    }

    /// Depth below the cap base of the equivalent horizontal spring, e = ρ₃/ρ₂ (m), and
    /// the remaining rocking spring K_r − c²/k_h (N·m/rad), per direction.
    pub fn equivalent_springs(&self, dir: usize) -> (f64, f64) {
        let (k, c, r) = (
            self.horizontal_n_per_m[dir],
            self.coupling_n[dir],
            self.rocking_n_m_per_rad[dir],
        );
        (c / k, r - c * c / k)
    }
}

impl PileGroup {
    /// The group under a pier of type `pier`: 2 × 3 bored piles of 1.25 m (2 × 4 of 1.5 m
    /// under the 32 m-span piers), 2.5 d apart, 40 m long, cap 2.0 m (2.5 m) thick —
    /// usual railway practice for these loads (an engineering estimate, docs/references.md tag [E]).
    pub fn for_pier(pier: &PierType) -> PileGroup {
        if pier.top_transverse_m > 5.5 {
            PileGroup {
                diameter_m: 1.5,
                length_m: 40.0,
                along: 2,
                across: 4,
                spacing_m: 3.75,
                cap_thickness_m: 2.5,
            }
        } else {
            PileGroup {
                diameter_m: 1.25,
                length_m: 40.0,
                along: 2,
                across: 3,
                spacing_m: 3.125,
                cap_thickness_m: 2.0,
            }
        }
    }

    /// Number of piles.
    pub fn count(&self) -> usize {
        self.along * self.across
    }

    /// Bending stiffness EI of one pile (N·m²).
    pub fn pile_ei(&self) -> f64 {
        PILE_E_PA * PI * self.diameter_m.powi(4) / 64.0
    }

    /// Cap plan (transverse, longitudinal) (m): the pile field plus one diameter each side.
    pub fn cap_plan_m(&self) -> (f64, f64) {
        let side = |n: usize| (n - 1) as f64 * self.spacing_m + 2.0 * self.diameter_m;
        (side(self.across), side(self.along))
    }

    /// Beam section of the cap as a stubby frame element (local x up, y along the track).
    pub fn cap_section(&self) -> Section {
        let (b, d) = self.cap_plan_m();
        let rho = crate::catalogue::PIER_DENSITY;
        let (iz, iy) = (b * d.powi(3) / 12.0, d * b.powi(3) / 12.0);
        let (long, short) = (b.max(d), b.min(d));
        let j = long * short.powi(3) * (1.0 / 3.0 - 0.21 * short / long);
        let e = crate::catalogue::PIER_E_PA;
        Section {
            e_pa: e,
            g_pa: crate::catalogue::G_OVER_E * e,
            area_m2: b * d,
            iz_m4: iz,
            iy_m4: iy,
            j_m4: j,
            mass_kg_per_m: rho * b * d,
            torsional_inertia_kg_m: rho * (iz + iy),
            rotary_z_kg_m: rho * iz,
            rotary_y_kg_m: rho * iy,
        }
    }

    /// Calculation width b₀ = k_f·k·(d + 1) (d ≥ 1 m; 1.5 d + 0.5 for thinner piles) for
    /// loading along (`dir` 0) or across (1) the track, k the code's interaction factor of
    /// piles in a row parallel to the load.
    pub fn calculation_width_m(&self, dir: usize) -> f64 {
        let d = self.diameter_m;
        let in_line = if dir == 0 { self.along } else { self.across };
        let b2 = match in_line {
            1 => 1.0,
            2 => 0.6,
            3 => 0.5,
            _ => 0.45,
        };
        let clear = self.spacing_m - d;
        let h1 = 3.0 * (d + 1.0); // depth over which row interaction acts
        let k = if in_line == 1 || clear >= 0.6 * h1 {
            1.0
        } else {
            b2 + (1.0 - b2) / 0.6 * clear / h1
        };
        // The code's width: d + 1 for d ≥ 1 m, 1.5 d + 0.5 below.
        K_F * k * if d >= 1.0 { d + 1.0 } else { 1.5 * d + 0.5 }
    }

    /// Soil m (N/m⁴) whose transverse fixity depth 1.8/α is `delta_h_m` (> 0).
    pub fn soil_m_for_fixity_depth(&self, delta_h_m: f64) -> f64 {
        let t = delta_h_m / FIXITY_FACTOR;
        self.pile_ei() / (self.calculation_width_m(1) * t.powi(5))
    }

    /// Transverse fixity depth 1.8/α (m) in soil `m_n_per_m4`: the Δh of this group.
    pub fn fixity_depth_m(&self, m_n_per_m4: f64) -> f64 {
        FIXITY_FACTOR / self.alpha(m_n_per_m4, 1)
    }

    /// Largest Δh the long-pile m method covers for this group: the soil at which the
    /// softer direction reaches αh = 4 (m).
    pub fn max_fixity_depth_m(&self) -> f64 {
        // α scales as m^{1/5} in both directions; find m with min α·h = 4, then 1.8/α_trans.
        let m1 = 1e6;
        let a = self.alpha(m1, 0).min(self.alpha(m1, 1));
        let m = m1 * (MIN_ALPHA_H / (a * self.length_m)).powi(5);
        self.fixity_depth_m(m)
    }

    fn alpha(&self, m: f64, dir: usize) -> f64 {
        (m * self.calculation_width_m(dir) / self.pile_ei()).powf(0.2)
    }

    /// Axial head stiffness ρ₁ of one friction pile (N/m).
    pub fn axial_n_per_m(&self, m_n_per_m4: f64) -> f64 {
        let (d, h) = (self.diameter_m, self.length_m);
        let ea = PILE_E_PA * PI * d * d / 4.0;
        let spread = d / 2.0 + h * (FRICTION_ANGLE_DEG.to_radians() / 4.0).tan();
        let a0 = (PI * spread * spread).min(PI * self.spacing_m.powi(2) / 4.0);
        let c0 = m_n_per_m4 * h.max(10.0);
        1.0 / (0.5 * h / ea + 1.0 / (c0 * a0))
    }

    /// Cap-base stiffness in soil `m_n_per_m4` (N/m⁴).
    pub fn stiffness(&self, m_n_per_m4: f64) -> CapStiffness {
        let n = self.count() as f64;
        let ei = self.pile_ei();
        let det = A_X * B_PHI - B_X * B_X;
        let head = |dir: usize| {
            let a = self.alpha(m_n_per_m4, dir);
            (
                a,
                a.powi(3) * ei * B_PHI / det,
                a * a * ei * B_X / det,
                a * ei * A_X / det,
            )
        };
        let rho1 = self.axial_n_per_m(m_n_per_m4);
        // Σx² of the pile coordinates about the cap centre, rows of `k` piles at spacing s.
        let sum_sq = |k: usize, others: usize| {
            let c = 0.5 * (k as f64 - 1.0);
            others as f64
                * (0..k)
                    .map(|i| ((i as f64 - c) * self.spacing_m).powi(2))
                    .sum::<f64>()
        };
        // Longitudinal sway rocks about the transverse axis: lever = longitudinal coordinate.
        let x2 = [
            sum_sq(self.along, self.across),
            sum_sq(self.across, self.along),
        ];
        let (hl, ht) = (head(0), head(1));
        CapStiffness {
            m_n_per_m4,
            horizontal_n_per_m: [n * hl.1, n * ht.1],
            coupling_n: [n * hl.2, n * ht.2],
            rocking_n_m_per_rad: [n * hl.3 + rho1 * x2[0], n * ht.3 + rho1 * x2[1]],
            vertical_n_per_m: n * rho1,
            torsion_n_m_per_rad: hl.1 * x2[1] + ht.1 * x2[0],
            alpha_per_m: [hl.0, ht.0],
        }
    }
}
