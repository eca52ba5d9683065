//! Rigid-track natural frequencies of one vehicle: the undamped modes of the suspension
//! with every wheelset held on rigid, straight track (K φ = ω² M φ over the carbody,
//! bogie, bolster and side-frame coordinates), each named by the carbody motion with the
//! largest share of its kinetic energy: bounce (y), pitch (θ), yaw (ψ), and the two
//! coupled lateral–roll modes, lower sway (the lower one, mostly lateral) and upper sway
//! (roll about a point above the centre of gravity).

use super::model::Layout;
use super::params::VehicleParams;
use crate::linalg::{Dense, symmetric_eigen};

/// Named carbody modes on rigid track (Hz).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct CarbodyModes {
    pub bounce_hz: f64,
    pub pitch_hz: f64,
    pub yaw_hz: f64,
    pub lower_sway_hz: f64,
    pub upper_sway_hz: f64,
}

/// The carbody modes of `p` on rigid track.
pub fn carbody_modes(p: &VehicleParams) -> CarbodyModes {
    let mut layout = Layout::new(p);
    let asm = layout.assemble(p);
    // Keep the body coordinates (before the wheelsets); the mass there is diagonal.
    let n = layout.ws_base;
    let mut a = Dense::zeros(n);
    let inv_sqrt_m: Vec<f64> = (0..n).map(|i| 1.0 / asm.m.get(i, i).sqrt()).collect();
    for i in 0..n {
        for j in 0..n {
            a.a[i * n + j] = asm.k.get(i, j) * inv_sqrt_m[i] * inv_sqrt_m[j];
        }
    }
    let (vals, vecs) = symmetric_eigen(&a);
    // Kinetic-energy share of carbody coordinate c (0 z, 1 y, 2 φ, 3 ψ, 4 θ) in mode k:
    // with y = M^½ x the share is y_c².
    let share = |k: usize, c: usize| vecs.get(c, k).powi(2);
    let hz = |k: usize| vals[k].max(0.0).sqrt() / (2.0 * std::f64::consts::PI);
    let best = |c: &[usize]| {
        (0..n)
            .max_by(|&i, &j| {
                let si: f64 = c.iter().map(|&q| share(i, q)).sum();
                let sj: f64 = c.iter().map(|&q| share(j, q)).sum();
                si.total_cmp(&sj)
            })
            .expect("modes")
    };
    // The two lateral–roll modes: the two with the largest z + φ share.
    let mut sway: Vec<usize> = (0..n).collect();
    sway.sort_by(|&i, &j| {
        let s = |k| share(k, 0) + share(k, 2);
        s(j).total_cmp(&s(i))
    });
    let (lo, hi) = if vals[sway[0]] <= vals[sway[1]] {
        (sway[0], sway[1])
    } else {
        (sway[1], sway[0])
    };
    CarbodyModes {
        bounce_hz: hz(best(&[1])),
        pitch_hz: hz(best(&[4])),
        yaw_hz: hz(best(&[3])),
        lower_sway_hz: hz(lo),
        upper_sway_hz: hz(hi),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::BogieKind;
    use std::f64::consts::PI;

    /// Lower frequency (Hz) of a 2-DOF chain: m1 on k1 on m2 on k2 to ground.
    fn two_dof(m1: f64, k1: f64, m2: f64, k2: f64) -> f64 {
        let (a, b) = (k1 / m1, (k1 + k2) / m2);
        let det = (k1 / m1) * (k2 / m2);
        let l = 0.5 * (a + b) - (0.25 * (a + b).powi(2) - det).sqrt();
        l.sqrt() / (2.0 * PI)
    }

    #[test]
    fn bounce_and_pitch_match_two_mass_closed_form_1e6() {
        // Each bogie carries half the carbody: bounce is the lower mode of
        // (m_c/2 on k_top on m_bogie on k_bot); pitch the same with m_c/2 → I_c/l_c².
        for name in ["c62-loaded", "c62-empty", "df4"] {
            let p = VehicleParams::embedded(name).unwrap();
            let (k_top, m_b, k_bot) = match p.bogie_kind_checked() {
                BogieKind::ThreePiece(t) => (
                    t.centre_plate.stiffness_n_per_m
                        + 2.0 * t.centre_plate.side_bearer_stiffness_n_per_m,
                    t.bolster.mass_kg,
                    2.0 * t.spring_nest.vertical_stiffness_n_per_m,
                ),
                BogieKind::Frame {
                    bogie,
                    primary,
                    secondary,
                } => (
                    2.0 * secondary.vertical_stiffness_n_per_m,
                    bogie.mass_kg,
                    2.0 * p.axle_positions_m.len() as f64 * primary.vertical_stiffness_n_per_m,
                ),
            };
            let mc = p.carbody.mass_kg;
            let lc = p.bogie_semi_spacing_m;
            let m = carbody_modes(&p);
            let bounce = two_dof(0.5 * mc, k_top, m_b, k_bot);
            let pitch = two_dof(
                0.5 * p.carbody.pitch_inertia_kgm2 / (lc * lc),
                k_top,
                m_b,
                k_bot,
            );
            assert!(
                (m.bounce_hz - bounce).abs() < 1e-6 * bounce,
                "{name} {m:?} {bounce}"
            );
            assert!(
                (m.pitch_hz - pitch).abs() < 1e-6 * pitch,
                "{name} {m:?} {pitch}"
            );
            assert!(m.lower_sway_hz < m.upper_sway_hz, "{name} {m:?}");
        }
    }

    #[test]
    #[ignore = "prints the rigid-track carbody modes"]
    fn print_carbody_modes() {
        for name in ["c62-empty", "c62-loaded", "df4"] {
            let m = carbody_modes(&VehicleParams::embedded(name).unwrap());
            println!("{name}: {m:?}");
        }
    }
}
