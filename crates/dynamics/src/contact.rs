//! Wheel–rail contact under the tight-contact assumption (seed §2.1.2 (1)–(2)):
//! Hertz contact ellipse (docs/references.md §3.2), Kalker linear creep coefficients by linear
//! interpolation of his table in a/b (docs/references.md §3.1, ν = 0.30 columns), the creepages
//! with the curving corrections of seed eq. 7, creep forces of seed eq. 6/8 with
//! Shen–Hedrick–Elkins saturation at μN, gravitational stiffness from the contact-angle
//! difference, flange contact as a stiff lateral spring beyond the flangeway clearance,
//! and the resolution of normal and creep forces into track-frame forces (seed eq. 5).
//!
//! Frame (moving track frame, crate docs): x forward, y up, z right. Wheel 0 = left
//! (z = −b), wheel 1 = right (z = +b). Yaw ψ > 0 turns the nose left (−z); roll φ > 0
//! lifts the left rail. For a wheelset displaced by y to the right: r_R = r₀ + λy,
//! r_L = r₀ − λy, δ_R = δ₀ + εy/b, δ_L = δ₀ − εy/b. Creepages (÷ v):
//! ξx_R = b(ψ̇/v + ρ) − λy/r₀, ξx_L = −ξx_R; ξy = ẏ/v + ψ; spin ξsp = (ψ̇/v + ρ)cos δ ± sin δ/r₀.
//! The ±bρ and ρ cos δ terms are seed eq. 7 (signs for this frame).

use crate::vehicle::WheelProfileParams;

/// Rail/wheel steel Young's modulus (Pa), docs/references.md §3.2.
pub const STEEL_E: f64 = 2.1e11;
/// Poisson's ratio (–).
pub const STEEL_NU: f64 = 0.3;

/// Kalker's coefficients for ν = 0.30 against a/b (docs/references.md §3.1 table):
/// (a/b, C11, C22, C23, C33).
const KALKER: [(f64, f64, f64, f64, f64); 11] = [
    (0.1, 3.56, 2.52, 0.515, 6.42),
    (0.2, 3.61, 2.64, 0.637, 3.46),
    (0.4, 3.75, 2.90, 0.850, 2.02),
    (0.6, 3.92, 3.17, 1.056, 1.56),
    (0.8, 4.10, 3.46, 1.278, 1.34),
    (1.0, 4.31, 3.73, 1.500, 1.21),
    (1.25, 4.54, 4.07, 1.786, 1.10),
    (1.667, 4.96, 4.60, 2.280, 1.01),
    (2.5, 5.75, 5.63, 3.324, 0.91),
    (5.0, 7.97, 8.43, 6.854, 0.83),
    (10.0, 11.92, 13.35, 15.20, 0.80),
];

/// Kalker C11, C22, C23, C33 at `ratio` = a/b, linear interpolation, clamped to 0.1–10.
pub fn kalker_coefficients(ratio: f64) -> [f64; 4] {
    let r = ratio.clamp(KALKER[0].0, KALKER[KALKER.len() - 1].0);
    let i = KALKER
        .windows(2)
        .position(|w| r <= w[1].0)
        .unwrap_or(KALKER.len() - 2);
    let (a, b) = (KALKER[i], KALKER[i + 1]);
    let t = (r - a.0) / (b.0 - a.0);
    let l = |x: f64, y: f64| x + t * (y - x);
    [l(a.1, b.1), l(a.2, b.2), l(a.3, b.3), l(a.4, b.4)]
}

/// Complete elliptic integrals K(e), E(e) of modulus e (arithmetic–geometric mean).
pub fn elliptic_ke(e: f64) -> (f64, f64) {
    let mut a = 1.0;
    let mut b = (1.0 - e * e).sqrt();
    let mut c = e;
    let mut sum = 0.5 * c * c;
    let mut pow = 0.5;
    for _ in 0..40 {
        let an = 0.5 * (a + b);
        let bn = (a * b).sqrt();
        c = 0.5 * (a - b);
        pow *= 2.0;
        sum += pow * c * c;
        a = an;
        b = bn;
        if c.abs() < 1e-16 {
            break;
        }
    }
    let k = std::f64::consts::PI / (2.0 * a);
    (k, k * (1.0 - sum))
}

/// Hertz contact ellipse for normal load `n` (N) between a conical tread of rolling
/// radius `r_wheel` and a rail crown of transverse radius `r_rail` (m): semi-axes
/// (a along rolling, b lateral) in m. Johnson, Contact Mechanics §4.2.
pub fn hertz_ellipse(n: f64, r_wheel: f64, r_rail: f64) -> (f64, f64) {
    let ca = 0.5 / r_wheel; // relative curvature along rolling
    let cb = 0.5 / r_rail; // across
    let estar = STEEL_E / (2.0 * (1.0 - STEEL_NU * STEEL_NU));
    // Larger semi-axis along the smaller curvature.
    let (small, large) = if ca <= cb { (ca, cb) } else { (cb, ca) };
    let target = large / small;
    // B/A = [(a/b)² E − K] / [K − E], monotone in e: bisection.
    let ratio_of = |e: f64| {
        let (k, ee) = elliptic_ke(e);
        let ab2 = 1.0 / (1.0 - e * e);
        (ab2 * ee - k) / (k - ee)
    };
    let (mut lo, mut hi) = (1e-6, 1.0 - 1e-12);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if ratio_of(mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let e = 0.5 * (lo + hi);
    let (k, ee) = elliptic_ke(e);
    let major = (3.0 * n * (k - ee) / (2.0 * std::f64::consts::PI * small * estar * e * e)).cbrt();
    let minor = major * (1.0 - e * e).sqrt();
    if ca <= cb {
        (major, minor)
    } else {
        (minor, major)
    }
}

/// Kalker creep coefficients f11, f22 (N), f23 (N·m), f33 (N·m²) at normal load `n`.
pub fn creep_coefficients(n: f64, r_wheel: f64, r_rail: f64) -> [f64; 4] {
    if n <= 0.0 {
        return [0.0; 4];
    }
    let (a, b) = hertz_ellipse(n, r_wheel, r_rail);
    let g = STEEL_E / (2.0 * (1.0 + STEEL_NU));
    let c = kalker_coefficients(a / b);
    let ab = a * b;
    [
        g * ab * c[0],
        g * ab * c[1],
        g * ab.powf(1.5) * c[2],
        g * ab * ab * c[3],
    ]
}

/// sin and cos, by Taylor series for the small angles of contact and cant (|x| < 0.3 rad,
/// error < 1e-12), else the library functions.
#[inline]
pub fn sin_cos_small(x: f64) -> (f64, f64) {
    if x.abs() < 0.3 {
        let x2 = x * x;
        let s = x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0))));
        let c = 1.0
            - x2 / 2.0
                * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0 * (1.0 - x2 / 56.0 * (1.0 - x2 / 90.0))));
        (s, c)
    } else {
        x.sin_cos()
    }
}

/// Cube root for the usual load ratios 0.5–2 without a division: Newton on the inverse
/// cube root r = x^(−1/3) (r ← r (4 − x r³) / 3, quadratic convergence) from the
/// quadratic through x = ½, 1, 2 (start error < 1 %), then x^(1/3) = x r². Relative
/// error < 1e-13; outside 0.5–2 the library function.
#[inline]
pub fn cbrt_ratio(x: f64) -> f64 {
    if (0.5..=2.0).contains(&x) {
        let mut r = 1.624_3 + x * (-0.833_3 + 0.209 * x);
        let x3 = x / 3.0;
        for _ in 0..4 {
            let r2 = r * r;
            r = r * (4.0 / 3.0) - x3 * (r2 * r2);
        }
        x * r * r
    } else {
        x.cbrt()
    }
}

/// Shen–Hedrick–Elkins saturation factor for a linear resultant `f` against `mu_n` = μN:
/// ε = 1 − β/3 + β²/27 for β = f/μN ≤ 3 (the cubic law divided by β), else 1/β.
#[inline]
pub fn saturation(f: f64, mu_n: f64) -> f64 {
    if f <= 0.0 || mu_n <= 0.0 {
        return if mu_n <= 0.0 { 0.0 } else { 1.0 };
    }
    let beta = f / mu_n;
    if beta <= 3.0 {
        1.0 - beta * (1.0 / 3.0 - beta / 27.0)
    } else {
        1.0 / beta
    }
}

/// Contact constants of one vehicle type, computed once.
#[derive(Debug, Clone)]
pub struct ContactModel {
    pub profile: WheelProfileParams,
    pub r0: f64,
    /// Reference normal load N₀ (N) and the coefficients there.
    pub n0: f64,
    pub f0: [f64; 4],
    cos_delta0: f64,
    /// 1/r₀, 1/N₀, 1/b: the per-call divisions become products.
    inv_r0: f64,
    inv_n0: f64,
    inv_b: f64,
}

/// Kinematic state of a wheelset relative to the rails.
#[derive(Debug, Clone, Copy, Default)]
pub struct WheelsetKinematics {
    /// Lateral displacement relative to the rail centre (m), velocity (m/s).
    pub y: f64,
    pub vy: f64,
    /// Yaw relative to the track tangent (rad), rate (rad/s).
    pub psi: f64,
    pub vpsi: f64,
    /// Rail roll (rad).
    pub roll: f64,
    /// Track curvature (1/m).
    pub curvature: f64,
    /// Speed (m/s).
    pub speed: f64,
}

/// Forces of the rails on one wheelset, track frame.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactForces {
    /// Lateral force on the wheelset (N) and yaw moment (N·m).
    pub fz: f64,
    pub my: f64,
    /// Per wheel [left, right]: vertical (N), lateral (N), normal (N).
    pub wheel_fy: [f64; 2],
    pub wheel_fz: [f64; 2],
    pub normal: [f64; 2],
}

impl ContactModel {
    /// Constants for a wheel profile, wheel radius and static wheel load.
    pub fn new(profile: &WheelProfileParams, r0: f64, n0: f64) -> Self {
        ContactModel {
            profile: profile.clone(),
            r0,
            n0,
            f0: creep_coefficients(n0, r0, profile.rail_crown_radius_m),
            cos_delta0: profile.contact_angle_rad.cos(),
            inv_r0: 1.0 / r0,
            inv_n0: 1.0 / n0,
            inv_b: 1.0 / profile.contact_semi_spacing_m,
        }
    }

    /// Creep coefficients at normal load n (a, b ∝ N^{1/3}, fixed a/b).
    #[inline]
    pub fn coefficients(&self, n: f64) -> [f64; 4] {
        if n <= 0.0 {
            return [0.0; 4];
        }
        let s = cbrt_ratio(n * self.inv_n0); // ∝ a, b
        let s2 = s * s;
        [
            self.f0[0] * s2,
            self.f0[1] * s2,
            self.f0[2] * s2 * s,
            self.f0[3] * s2 * s2,
        ]
    }

    /// Nominal linear contact terms for the implicit integration, at the static load on
    /// straight track: ([c_zz, c_zψ, c_ψz, c_ψψ], [k_zz, k_zψ, k_ψz, k_ψψ]) such that the
    /// linear forces are F = −C q̇ − K q over q = (y, ψ).
    pub fn nominal_matrices(&self, speed: f64) -> ([f64; 4], [f64; 4]) {
        let p = &self.profile;
        let [f11, f22, _, _] = self.f0;
        let b = p.contact_semi_spacing_m;
        let w = 2.0 * self.n0 * p.contact_angle_rad.cos();
        let c = [2.0 * f22 / speed, 0.0, 0.0, 2.0 * f11 * b * b / speed];
        let k = [
            w * p.contact_angle_parameter / b,
            2.0 * f22,
            -2.0 * f11 * b * p.conicity / self.r0,
            0.0,
        ];
        (c, k)
    }

    /// Full contact forces for a wheelset with total vertical rail force `fy_total` (N,
    /// on the wheelset, up) and left-minus-right vertical difference `fy_diff` (N).
    pub fn forces(&self, k: &WheelsetKinematics, fy_total: f64, fy_diff: f64) -> ContactForces {
        let p = &self.profile;
        let b = p.contact_semi_spacing_m;
        let inv_v = 1.0 / k.speed.max(1e-3);
        let yaw_rate = k.vpsi * inv_v + k.curvature;
        let dd = p.contact_angle_parameter * k.y * self.inv_b;
        // Contact angles including the wheelset roll (seed eq. 5: δ ± θ_ws).
        let ang = [
            p.contact_angle_rad - dd + k.roll,
            p.contact_angle_rad + dd - k.roll,
        ];
        let fy = [0.5 * (fy_total + fy_diff), 0.5 * (fy_total - fy_diff)];
        let xi_x_right = b * yaw_rate - p.conicity * k.y * self.inv_r0;
        let xi_x = [-xi_x_right, xi_x_right];
        let xi_y = k.vy * inv_v + k.psi;
        let mut out = ContactForces {
            wheel_fy: fy,
            ..Default::default()
        };
        let sgn = [-1.0, 1.0];
        for j in 0..2 {
            let (s, c) = sin_cos_small(ang[j]);
            let n = (fy[j] / c).max(0.0);
            out.normal[j] = n;
            let f = self.coefficients(n);
            let xi_sp = yaw_rate * self.cos_delta0 + sgn[j] * s * self.inv_r0;
            let tx = -f[0] * xi_x[j];
            let ty = -f[1] * xi_y - f[2] * xi_sp;
            let msp = f[2] * xi_y - f[3] * xi_sp;
            let eps = saturation((tx * tx + ty * ty).sqrt(), p.friction_coefficient * n);
            let (tx, ty, msp) = (eps * tx, eps * ty, eps * msp);
            // Normal force lateral component points to the track centre (seed eq. 5).
            let mut fz = -sgn[j] * n * s + ty * c;
            // Flange contact on the wheel the wheelset moves towards.
            let gap = sgn[j] * k.y - p.flangeway_clearance_m;
            if gap > 0.0 {
                fz -= sgn[j] * p.flange_stiffness_n_per_m * gap;
            }
            out.wheel_fz[j] = fz;
            out.fz += fz;
            out.my += sgn[j] * b * tx + msp * c;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hertz_ellipse_matches_physics_md_table_2pct() {
        // docs/references.md §3.2: C62 loaded N = 100.2 kN, r = 0.42: a = 6.85 mm, b = 5.48 mm,
        // f11 = 1.38e7 N, f22 = 1.23e7 N, f23 = 3.32e4 N·m. DF4 112.8 kN, r = 0.525:
        // a = 7.95, b = 5.48 mm, f11 = 1.67e7, f22 = 1.52e7.
        let (a, b) = hertz_ellipse(100.2e3, 0.42, 0.30);
        assert!((a - 6.85e-3).abs() / 6.85e-3 < 0.02, "a = {a}");
        assert!((b - 5.48e-3).abs() / 5.48e-3 < 0.02, "b = {b}");
        let f = creep_coefficients(100.2e3, 0.42, 0.30);
        assert!((f[0] - 1.38e7).abs() / 1.38e7 < 0.02, "f11 {}", f[0]);
        assert!((f[1] - 1.23e7).abs() / 1.23e7 < 0.02, "f22 {}", f[1]);
        assert!((f[2] - 3.32e4).abs() / 3.32e4 < 0.02, "f23 {}", f[2]);
        let (a, b) = hertz_ellipse(112.8e3, 0.525, 0.30);
        assert!((a - 7.95e-3).abs() / 7.95e-3 < 0.02, "a = {a}");
        assert!((b - 5.48e-3).abs() / 5.48e-3 < 0.02, "b = {b}");
        let f = creep_coefficients(112.8e3, 0.525, 0.30);
        assert!((f[0] - 1.67e7).abs() / 1.67e7 < 0.02, "f11 {}", f[0]);
        assert!((f[1] - 1.52e7).abs() / 1.52e7 < 0.02, "f22 {}", f[1]);
    }

    #[test]
    fn elliptic_integrals_closed_forms_1e12() {
        // K(0) = E(0) = π/2; K(1/√2) = Γ(1/4)²/(4√π) = 1.8540746773013719.
        let (k, e) = elliptic_ke(0.0);
        assert!((k - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((e - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        let (k, e) = elliptic_ke(std::f64::consts::FRAC_1_SQRT_2);
        assert!((k - 1.854_074_677_301_371_9).abs() < 1e-12);
        assert!((e - 1.350_643_881_047_675_5).abs() < 1e-12);
    }

    #[test]
    fn fast_sin_cos_and_cube_root_match_library_1e12() {
        for i in -300..300 {
            let x = i as f64 * 1e-3;
            let (s, c) = sin_cos_small(x);
            assert!(
                (s - x.sin()).abs() < 1e-12 && (c - x.cos()).abs() < 1e-12,
                "{x}"
            );
        }
        for i in 1..400 {
            let x = i as f64 * 0.01;
            assert!((cbrt_ratio(x) - x.cbrt()).abs() < 1e-12 * x.cbrt(), "{x}");
        }
    }

    #[test]
    fn shen_hedrick_elkins_is_linear_small_and_caps_at_mu_n() {
        assert!((saturation(1e-6, 1.0) - 1.0).abs() < 1e-5);
        assert!((saturation(10.0, 1.0) * 10.0 - 1.0).abs() < 1e-12);
        assert!((saturation(3.0, 1.0) * 3.0 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn mirror_symmetry_left_right_curves_exact() {
        // A left curve with the wheelset displaced right mirrors a right curve displaced
        // left: forces and moments change sign, wheel loads swap.
        let p = crate::vehicle::VehicleParams::embedded("c62-loaded").unwrap();
        let c = ContactModel::new(&p.wheel, 0.42, 1e5);
        let k = WheelsetKinematics {
            y: 0.004,
            vy: 0.01,
            psi: 0.001,
            vpsi: 0.002,
            roll: 0.0005,
            curvature: 1.0 / 400.0,
            speed: 20.0,
        };
        let m = WheelsetKinematics {
            y: -k.y,
            vy: -k.vy,
            psi: -k.psi,
            vpsi: -k.vpsi,
            roll: -k.roll,
            curvature: -k.curvature,
            ..k
        };
        let a = c.forces(&k, 2e5, 1e4);
        let b = c.forces(&m, 2e5, -1e4);
        assert!((a.fz + b.fz).abs() < 1e-6 * a.fz.abs().max(1.0));
        assert!((a.my + b.my).abs() < 1e-6 * a.my.abs().max(1.0));
        assert!((a.normal[0] - b.normal[1]).abs() < 1e-6);
        // Centred, straight, level: no lateral force.
        let z = c.forces(
            &WheelsetKinematics {
                speed: 20.0,
                ..Default::default()
            },
            2e5,
            0.0,
        );
        assert_eq!(z.fz, 0.0);
        assert_eq!(z.my, 0.0);
    }
}
