//! Linear multibody model of one vehicle (seed §2.1.2, eq. 4 vehicle part): carbody and
//! bogies with lateral z, vertical y, roll φ, yaw ψ and pitch θ; wheelsets with lateral z
//! and yaw ψ free, vertical y and roll φ prescribed by the rail (tight contact).
//!
//! Suspension forces are computed as on straight track (seed §2.1.2 (3)): small rotations,
//! point displacement u_p = u + ω × p of each spring end, diagonal spring/damper units.
//! The matrices M, C, K of the free coordinates are assembled once; the nominal (static
//! load) linear creep stiffness and damping of every wheelset is added to C and K so the
//! stiff creep terms are integrated implicitly; what the contact model adds beyond them
//! (load-dependent coefficients, saturation, flange, curving terms) is a right-hand side.
//!
//! Free-coordinate order: carbody [z y φ ψ θ], bogie b [z y φ ψ θ], wheelset k [z ψ].
//! Prescribed: wheelset k [y φ].

use super::params::VehicleParams;
use crate::linalg::Dense;

/// Gravitational acceleration (m/s²).
pub const G: f64 = 9.81;

/// Where a body coordinate lives.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Slot {
    Free(usize),
    Prescribed(usize),
    Fixed,
}

/// Coordinates x y z φ ψ θ of one body.
type BodySlots = [Slot; 6];

/// Row of the point Jacobian: displacement component `axis` of a point `p` (relative to
/// the body reference) per unit body coordinate (x, y, z, φ, ψ, θ).
fn jacobian_row(axis: usize, p: [f64; 3]) -> [f64; 6] {
    let [px, py, pz] = p;
    match axis {
        0 => [1.0, 0.0, 0.0, 0.0, pz, -py],
        1 => [0.0, 1.0, 0.0, -pz, 0.0, px],
        _ => [0.0, 0.0, 1.0, py, -px, 0.0],
    }
}

/// Matrices over all coordinates (free then prescribed), before splitting.
pub(crate) struct Assembled {
    pub nf: usize,
    /// (nf+np)², row-major.
    pub m: Dense,
    pub c: Dense,
    pub k: Dense,
}

impl Assembled {
    fn idx(&self, s: Slot) -> Option<usize> {
        match s {
            Slot::Free(i) => Some(i),
            Slot::Prescribed(i) => Some(self.nf + i),
            Slot::Fixed => None,
        }
    }

    /// Add a diagonal spring–damper unit between point `pa` of body A and `pb` of body B.
    fn add_unit(
        &mut self,
        a: &BodySlots,
        pa: [f64; 3],
        b: &BodySlots,
        pb: [f64; 3],
        k: [f64; 3],
        c: [f64; 3],
    ) {
        for axis in 0..3 {
            let ja = jacobian_row(axis, pa);
            let jb = jacobian_row(axis, pb);
            // Relative displacement d = J_a q_a − J_b q_b.
            let mut terms: Vec<(usize, f64)> = Vec::with_capacity(12);
            for i in 0..6 {
                if let Some(g) = self.idx(a[i])
                    && ja[i] != 0.0
                {
                    terms.push((g, ja[i]));
                }
                if let Some(g) = self.idx(b[i])
                    && jb[i] != 0.0
                {
                    terms.push((g, -jb[i]));
                }
            }
            for &(i, wi) in &terms {
                for &(j, wj) in &terms {
                    self.k.add(i, j, k[axis] * wi * wj);
                    self.c.add(i, j, c[axis] * wi * wj);
                }
            }
        }
    }
}

/// Geometry and assembly of one vehicle.
pub(crate) struct Layout {
    pub nf: usize,
    pub np: usize,
    pub nw: usize,
    carbody: BodySlots,
    bogies: Vec<BodySlots>,
    wheelsets: Vec<BodySlots>,
}

impl Layout {
    pub fn new(p: &VehicleParams) -> Layout {
        use Slot::*;
        let nw = p.n_wheelsets();
        let body = |base: usize| -> BodySlots {
            // x fixed; z y φ ψ θ free.
            [
                Fixed,
                Free(base + 1),
                Free(base),
                Free(base + 2),
                Free(base + 3),
                Free(base + 4),
            ]
        };
        let carbody = body(0);
        let bogies = vec![body(5), body(10)];
        let wheelsets = (0..nw)
            .map(|k| {
                [
                    Fixed,
                    Prescribed(2 * k),
                    Free(15 + 2 * k),
                    Prescribed(2 * k + 1),
                    Free(16 + 2 * k),
                    Fixed,
                ]
            })
            .collect();
        Layout {
            nf: 15 + 2 * nw,
            np: 2 * nw,
            nw,
            carbody,
            bogies,
            wheelsets,
        }
    }

    /// Free index of wheelset k's lateral coordinate (its yaw is the next one).
    pub fn wheelset_lateral(k: usize) -> usize {
        15 + 2 * k
    }

    /// Assemble M, C, K of the suspension (no contact terms).
    pub fn assemble(&self, p: &VehicleParams) -> Assembled {
        let n = self.nf + self.np;
        let mut a = Assembled {
            nf: self.nf,
            m: Dense::zeros(n),
            c: Dense::zeros(n),
            k: Dense::zeros(n),
        };
        // Mass: bodies referenced at their centres of gravity.
        let add_mass = |s: &BodySlots, m: f64, ix: f64, iy: f64, iz: f64, a: &mut Assembled| {
            // iy: yaw (about y), iz: pitch (about z)
            for (slot, val) in [(s[1], m), (s[2], m), (s[3], ix), (s[4], iy), (s[5], iz)] {
                if let Some(i) = a.idx(slot) {
                    a.m.add(i, i, val);
                }
            }
        };
        let cb = &p.carbody;
        add_mass(
            &self.carbody,
            cb.mass_kg,
            cb.roll_inertia_kgm2,
            cb.yaw_inertia_kgm2,
            cb.pitch_inertia_kgm2,
            &mut a,
        );
        let bg = &p.bogie;
        for s in &self.bogies {
            add_mass(
                s,
                bg.mass_kg,
                bg.roll_inertia_kgm2,
                bg.yaw_inertia_kgm2,
                bg.pitch_inertia_kgm2,
                &mut a,
            );
        }
        let ws = &p.wheelset;
        for s in &self.wheelsets {
            add_mass(
                s,
                ws.mass_kg,
                ws.roll_inertia_kgm2,
                ws.yaw_inertia_kgm2,
                0.0,
                &mut a,
            );
        }
        // Secondary: carbody ↔ bogie, one unit per side.
        let sec = &p.secondary;
        let ks = [
            sec.longitudinal_stiffness_n_per_m,
            sec.vertical_stiffness_n_per_m,
            sec.lateral_stiffness_n_per_m,
        ];
        let cs = [
            sec.longitudinal_damping_ns_per_m,
            sec.vertical_damping_ns_per_m,
            sec.lateral_damping_ns_per_m,
        ];
        let pri = &p.primary;
        let kp = [
            pri.longitudinal_stiffness_n_per_m,
            pri.vertical_stiffness_n_per_m,
            pri.lateral_stiffness_n_per_m,
        ];
        let cp = [
            pri.longitudinal_damping_ns_per_m,
            pri.vertical_damping_ns_per_m,
            pri.lateral_damping_ns_per_m,
        ];
        let na = p.axle_positions_m.len();
        for (bi, bs) in self.bogies.iter().enumerate() {
            let xb = if bi == 0 {
                p.bogie_semi_spacing_m
            } else {
                -p.bogie_semi_spacing_m
            };
            for side in [-1.0, 1.0] {
                let z = side * sec.lateral_semi_spacing_m;
                a.add_unit(
                    &self.carbody,
                    [xb, sec.height_m - cb.cg_height_m, z],
                    bs,
                    [0.0, sec.height_m - bg.cg_height_m, z],
                    ks,
                    cs,
                );
            }
            for (ai, &xa) in p.axle_positions_m.iter().enumerate() {
                let ws_slots = &self.wheelsets[bi * na + ai];
                for side in [-1.0, 1.0] {
                    let z = side * pri.lateral_semi_spacing_m;
                    a.add_unit(
                        bs,
                        [xa, pri.height_m - bg.cg_height_m, z],
                        ws_slots,
                        [0.0, pri.height_m - ws.wheel_radius_m, z],
                        kp,
                        cp,
                    );
                }
            }
        }
        a
    }
}

/// Static vertical load of each wheel on level track (N), per wheelset (equal shares:
/// the vehicles are symmetric).
pub fn static_wheel_load(p: &VehicleParams) -> f64 {
    0.5 * p.total_mass_kg() * G / p.n_wheelsets() as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suspension_matrices_symmetric_and_vertical_lateral_decoupled() {
        // Linear springs give symmetric K and C (Maxwell–Betti); a left–right symmetric
        // vehicle has no vertical–lateral coupling (exact zeros).
        let p = VehicleParams::embedded("c62-loaded").unwrap();
        let l = Layout::new(&p);
        let a = l.assemble(&p);
        let n = a.nf + l.np;
        for i in 0..n {
            for j in 0..n {
                assert!(
                    (a.k.get(i, j) - a.k.get(j, i)).abs() <= 1e-9 * a.k.get(i, i).abs().max(1.0)
                );
            }
        }
        // carbody y (1) vs carbody z (0) and roll (2)
        assert_eq!(a.k.get(1, 0), 0.0);
        assert_eq!(a.k.get(1, 2), 0.0);
        // Rigid-body vertical translation of the whole vehicle (all y = 1, incl. the
        // prescribed wheelset y) produces no spring force.
        let mut q = vec![0.0; n];
        for i in [1, 6, 11] {
            q[i] = 1.0;
        }
        for k in 0..l.nw {
            q[a.nf + 2 * k] = 1.0;
        }
        for i in 0..n {
            let f: f64 = (0..n).map(|j| a.k.get(i, j) * q[j]).sum();
            assert!(f.abs() < 1e-6, "row {i}: {f}");
        }
    }

    #[test]
    fn static_wheel_load_loaded_c62_is_physics_md_100kn() {
        // docs/references.md §3.2: C62 loaded N = 100.2 kN (82.3 t gross / 8 wheels), 1 %.
        let p = VehicleParams::embedded("c62-loaded").unwrap();
        let n = static_wheel_load(&p);
        assert!((n - 100.2e3).abs() / 100.2e3 < 0.01, "{n}");
    }
}
