//! Linear multibody model of one vehicle (seed §2.1.2, eq. 4 vehicle part).
//!
//! Bodies and their coordinates (x forward, y up, z right; φ roll, ψ yaw, θ pitch):
//! * carbody: z y φ ψ θ;
//! * a bogie frame (`BogieKind::Frame`, the DF4): z y φ ψ θ, on primary springs over its
//!   wheelsets and secondary springs under the carbody;
//! * a three-piece bogie (`BogieKind::ThreePiece`, the C62's Zhuan 8A; see
//!   [`super::three_piece`]): a bolster (z y φ ψ) and two side frames whose lateral z and
//!   yaw ψ are free and whose heave y and pitch θ are those of their two journals (no
//!   primary spring: the side frame rests on the axle boxes), so they are prescribed
//!   through the wheelsets;
//! * wheelsets: lateral z and yaw ψ free, vertical y and roll φ prescribed by the rail
//!   (tight contact).
//!
//! A body coordinate is a linear combination of global coordinates ([`Coord`]: free ones
//! first, then prescribed), so a side frame's heave is the mean of its journals'. Springs
//! are computed as on straight track (seed §2.1.2 (3)): small rotations, point
//! displacement u_p = u + ω × p of each spring end, diagonal spring/damper units and
//! rotational units. M, C, K over all coordinates are assembled once.

use super::params::{BogieKind, VehicleParams};
use crate::linalg::Dense;

/// Gravitational acceleration (m/s²).
pub const G: f64 = 9.81;

/// A body coordinate as a combination of global coordinates (index, weight); global
/// index i < nf is free coordinate i, nf + j is prescribed coordinate j. Empty: fixed.
pub(crate) type Coord = Vec<(usize, f64)>;

/// Coordinates x y z φ ψ θ of one body.
pub(crate) type BodyCoords = [Coord; 6];

/// Row of the point Jacobian: displacement component `axis` of a point `p` (relative to
/// the body reference) per unit body coordinate (x, y, z, φ, ψ, θ). Longitudinal
/// translations are no coordinates (the train's longitudinal dynamics is not modelled):
/// the part −p_y θ of a point's longitudinal displacement that pitch causes would be
/// relieved by the body's own longitudinal motion, so it is left out (else a spring below
/// the centre of gravity would restrain pitch that the real body accommodates freely).
fn jacobian_row(axis: usize, p: [f64; 3]) -> [f64; 6] {
    let [px, py, pz] = p;
    match axis {
        0 => [1.0, 0.0, 0.0, 0.0, pz, 0.0],
        1 => [0.0, 1.0, 0.0, -pz, 0.0, px],
        _ => [0.0, 0.0, 1.0, py, -px, 0.0],
    }
}

/// Global terms of component `axis` of the displacement of point `p` of body `b`.
pub(crate) fn point_terms(b: &BodyCoords, p: [f64; 3], axis: usize, s: f64) -> Coord {
    let j = jacobian_row(axis, p);
    let mut out = Vec::new();
    for (k, c) in b.iter().enumerate() {
        if j[k] != 0.0 {
            out.extend(c.iter().map(|&(g, w)| (g, s * j[k] * w)));
        }
    }
    out
}

/// Matrices over all coordinates (free then prescribed).
pub(crate) struct Assembled {
    /// (nf+np)², row-major.
    pub m: Dense,
    pub c: Dense,
    pub k: Dense,
}

impl Assembled {
    /// Add k dᵀd and c dᵀd for a relative displacement d given by `terms`.
    fn add_terms(&mut self, terms: &[(usize, f64)], k: f64, c: f64) {
        for &(i, wi) in terms {
            for &(j, wj) in terms {
                self.k.add(i, j, k * wi * wj);
                self.c.add(i, j, c * wi * wj);
            }
        }
    }

    /// A diagonal spring–damper unit between point `pa` of body A and `pb` of body B.
    #[allow(clippy::too_many_arguments)]
    fn add_unit(
        &mut self,
        a: &BodyCoords,
        pa: [f64; 3],
        b: &BodyCoords,
        pb: [f64; 3],
        k: [f64; 3],
        c: [f64; 3],
    ) {
        for axis in 0..3 {
            let mut t = point_terms(a, pa, axis, 1.0);
            t.extend(point_terms(b, pb, axis, -1.0));
            self.add_terms(&t, k[axis], c[axis]);
        }
    }

    /// A rotational spring–damper on the relative rotation `rot` (3 φ, 4 ψ, 5 θ).
    fn add_rotational(&mut self, a: &BodyCoords, b: &BodyCoords, rot: usize, k: f64, c: f64) {
        let mut t = a[rot].clone();
        t.extend(b[rot].iter().map(|&(g, w)| (g, -w)));
        self.add_terms(&t, k, c);
    }

    /// Mass `m` on body coordinate `c`.
    fn add_mass(&mut self, c: &Coord, m: f64) {
        for &(i, wi) in c {
            for &(j, wj) in c {
                self.m.add(i, j, m * wi * wj);
            }
        }
    }
}

/// A body's translational mass and where it sits, for the curving forces of seed
/// eq. 9–10: its lateral and vertical coordinates and the wheelsets whose mean curvature
/// and cant it takes.
#[derive(Debug, Clone)]
pub(crate) struct BodyLoad {
    pub mass: f64,
    pub lateral: Coord,
    pub vertical: Coord,
    pub first_wheelset: usize,
    pub n_wheelsets: usize,
}

/// A friction element integrated explicitly (smoothed Coulomb, see `super::friction`):
/// sliding coordinate `slide` (relative displacement or rotation, global terms), the
/// load that presses it: `load0` + `load_rate` × (relative nest compression `load`), and
/// the friction force per newton of load `ratio` with smoothing velocity `v_eps`.
#[derive(Debug, Clone)]
pub(crate) struct FrictionUnit {
    pub slide: Coord,
    pub load: Coord,
    pub load0: f64,
    pub load_rate: f64,
    pub ratio: f64,
    pub v_eps: f64,
}

/// Geometry and assembly of one vehicle.
pub(crate) struct Layout {
    pub nf: usize,
    pub np: usize,
    pub nw: usize,
    /// Free index of wheelset 0's lateral coordinate.
    pub ws_base: usize,
    pub bodies: Vec<BodyLoad>,
    pub friction: Vec<FrictionUnit>,
    carbody: BodyCoords,
    /// Rigid bogie frames, or bolsters of three-piece bogies.
    bogies: Vec<BodyCoords>,
    /// Side frames [bogie 0 left, bogie 0 right, bogie 1 left, bogie 1 right].
    side_frames: Vec<BodyCoords>,
    wheelsets: Vec<BodyCoords>,
}

fn one(i: usize) -> Coord {
    vec![(i, 1.0)]
}

/// The side of a lateral offset: left (−1) or right (+1), the frame's z sign.
const SIDES: [f64; 2] = [-1.0, 1.0];

impl Layout {
    pub fn new(p: &VehicleParams) -> Layout {
        let nw = p.n_wheelsets();
        let na = p.axle_positions_m.len();
        // x fixed; z y φ ψ θ free from `base`.
        let body5 = |base: usize| -> BodyCoords {
            [
                vec![],
                one(base + 1),
                one(base),
                one(base + 2),
                one(base + 3),
                one(base + 4),
            ]
        };
        let carbody = body5(0);
        let (bogies, side_frames, ws_base, nf);
        match p.bogie_kind_checked() {
            BogieKind::Frame { .. } => {
                bogies = vec![body5(5), body5(10)];
                side_frames = Vec::new();
                ws_base = 15;
                nf = ws_base + 2 * nw;
            }
            BogieKind::ThreePiece(t) => {
                // Bolster b: z y φ ψ at 5 + 4b; side frames: z ψ at 13 + 2(2b + s).
                bogies = (0..2)
                    .map(|b| {
                        let o = 5 + 4 * b;
                        [vec![], one(o + 1), one(o), one(o + 2), one(o + 3), vec![]]
                    })
                    .collect();
                ws_base = 21;
                nf = ws_base + 2 * nw;
                let d = t.spring_nest.lateral_semi_spacing_m;
                let (x0, x1) = (p.axle_positions_m[0], p.axle_positions_m[1]);
                let mut sf = Vec::new();
                for b in 0..2 {
                    for (s, side) in SIDES.iter().enumerate() {
                        let o = 13 + 2 * (2 * b + s);
                        // Journal heave of wheelset w at side z: y_w − z φ_w (prescribed).
                        let journal = |w: usize, scale: f64| -> Coord {
                            vec![(nf + 2 * w, scale), (nf + 2 * w + 1, -side * d * scale)]
                        };
                        let (w0, w1) = (b * na, b * na + 1);
                        // Heave at the side-frame centre (x = 0) and pitch of the line
                        // through the two journals.
                        let mut heave = journal(w0, -x1 / (x0 - x1));
                        heave.extend(journal(w1, x0 / (x0 - x1)));
                        let mut pitch = journal(w0, 1.0 / (x0 - x1));
                        pitch.extend(journal(w1, -1.0 / (x0 - x1)));
                        // Longitudinally the side frame moves with the bolster end it
                        // holds through the wedges: x = z ψ_bolster.
                        let x = vec![(5 + 4 * b + 3, side * d)];
                        sf.push([x, heave, one(o), vec![], one(o + 1), pitch]);
                    }
                }
                side_frames = sf;
            }
        }
        let wheelsets: Vec<BodyCoords> = (0..nw)
            .map(|k| {
                [
                    vec![],
                    one(nf + 2 * k),
                    one(ws_base + 2 * k),
                    one(nf + 2 * k + 1),
                    one(ws_base + 2 * k + 1),
                    vec![],
                ]
            })
            .collect();
        let mut l = Layout {
            nf,
            np: 2 * nw,
            nw,
            ws_base,
            bodies: Vec::new(),
            friction: Vec::new(),
            carbody,
            bogies,
            side_frames,
            wheelsets,
        };
        l.bodies = l.body_loads(p);
        l
    }

    fn body_loads(&self, p: &VehicleParams) -> Vec<BodyLoad> {
        let na = p.axle_positions_m.len();
        let load = |b: &BodyCoords, mass: f64, first: usize, n: usize| BodyLoad {
            mass,
            lateral: b[2].clone(),
            vertical: b[1].clone(),
            first_wheelset: first,
            n_wheelsets: n,
        };
        let mut out = vec![load(&self.carbody, p.carbody.mass_kg, 0, self.nw)];
        let (bogie_mass, sf_mass) = match p.bogie_kind_checked() {
            BogieKind::Frame { bogie, .. } => (bogie.mass_kg, 0.0),
            BogieKind::ThreePiece(t) => (t.bolster.mass_kg, t.side_frame.mass_kg),
        };
        for (b, bs) in self.bogies.iter().enumerate() {
            out.push(load(bs, bogie_mass, b * na, na));
        }
        for (i, sf) in self.side_frames.iter().enumerate() {
            out.push(load(sf, sf_mass, (i / 2) * na, na));
        }
        for (k, ws) in self.wheelsets.iter().enumerate() {
            out.push(load(ws, p.wheelset.mass_kg, k, 1));
        }
        out
    }

    /// Free index of wheelset k's lateral coordinate (its yaw is the next one).
    pub fn wheelset_lateral(&self, k: usize) -> usize {
        self.ws_base + 2 * k
    }

    /// Assemble M, C, K of the suspension (no contact terms); fills `self.friction`.
    pub fn assemble(&mut self, p: &VehicleParams) -> Assembled {
        let n = self.nf + self.np;
        let mut a = Assembled {
            m: Dense::zeros(n),
            c: Dense::zeros(n),
            k: Dense::zeros(n),
        };
        // Mass: bodies referenced at their centres of gravity; (m, Ix roll, Iy yaw, Iz pitch).
        let add_body = |a: &mut Assembled, s: &BodyCoords, m: [f64; 4]| {
            a.add_mass(&s[1], m[0]);
            a.add_mass(&s[2], m[0]);
            a.add_mass(&s[3], m[1]);
            a.add_mass(&s[4], m[2]);
            a.add_mass(&s[5], m[3]);
        };
        let cb = &p.carbody;
        let cb_m = [
            cb.mass_kg,
            cb.roll_inertia_kgm2,
            cb.yaw_inertia_kgm2,
            cb.pitch_inertia_kgm2,
        ];
        add_body(&mut a, &self.carbody, cb_m);
        let ws = &p.wheelset;
        for s in &self.wheelsets {
            add_body(
                &mut a,
                s,
                [ws.mass_kg, ws.roll_inertia_kgm2, ws.yaw_inertia_kgm2, 0.0],
            );
        }
        let xb = |bi: usize| {
            if bi == 0 {
                p.bogie_semi_spacing_m
            } else {
                -p.bogie_semi_spacing_m
            }
        };
        let na = p.axle_positions_m.len();
        match p.bogie_kind_checked() {
            BogieKind::Frame {
                bogie: bg,
                primary: pri,
                secondary: sec,
            } => {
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
                for (bi, bs) in self.bogies.iter().enumerate() {
                    let bm = [
                        bg.mass_kg,
                        bg.roll_inertia_kgm2,
                        bg.yaw_inertia_kgm2,
                        bg.pitch_inertia_kgm2,
                    ];
                    add_body(&mut a, bs, bm);
                    for side in SIDES {
                        let z = side * sec.lateral_semi_spacing_m;
                        a.add_unit(
                            &self.carbody,
                            [xb(bi), sec.height_m - cb.cg_height_m, z],
                            bs,
                            [0.0, sec.height_m - bg.cg_height_m, z],
                            ks,
                            cs,
                        );
                    }
                    for (ai, &xa) in p.axle_positions_m.iter().enumerate() {
                        let w = &self.wheelsets[bi * na + ai];
                        for side in SIDES {
                            let z = side * pri.lateral_semi_spacing_m;
                            a.add_unit(
                                bs,
                                [xa, pri.height_m - bg.cg_height_m, z],
                                w,
                                [0.0, pri.height_m - ws.wheel_radius_m, z],
                                kp,
                                cp,
                            );
                        }
                    }
                }
            }
            BogieKind::ThreePiece(t) => self.assemble_three_piece(&mut a, p, t, &add_body),
        }
        a
    }

    fn assemble_three_piece(
        &mut self,
        a: &mut Assembled,
        p: &VehicleParams,
        t: &super::three_piece::ThreePieceParams,
        add_body: &dyn Fn(&mut Assembled, &BodyCoords, [f64; 4]),
    ) {
        let cb = &p.carbody;
        let (bo, sf, ns, ad, cp) = (
            &t.bolster,
            &t.side_frame,
            &t.spring_nest,
            &t.adapter,
            &t.centre_plate,
        );
        let na = p.axle_positions_m.len();
        let d = ns.lateral_semi_spacing_m;
        // Static loads: each nest carries a quarter of carbody + both bolsters; each centre
        // plate half the carbody.
        let nest0 = 0.25 * (cb.mass_kg + 2.0 * bo.mass_kg) * G;
        let plate0 = 0.5 * cb.mass_kg * G;
        for bi in 0..2 {
            let xb = if bi == 0 {
                p.bogie_semi_spacing_m
            } else {
                -p.bogie_semi_spacing_m
            };
            let bs = self.bogies[bi].clone();
            add_body(
                a,
                &bs,
                [bo.mass_kg, bo.roll_inertia_kgm2, bo.yaw_inertia_kgm2, 0.0],
            );
            // Centre plate: a stiff pivot; yaw friction; side bearers in roll.
            let hc = cp.height_m;
            let kc = cp.stiffness_n_per_m;
            let cc = cp.damping_ns_per_m;
            let pc = [xb, hc - cb.cg_height_m, 0.0];
            let pbo = [0.0, hc - bo.cg_height_m, 0.0];
            a.add_unit(&self.carbody, pc, &bs, pbo, [kc; 3], [cc; 3]);
            a.add_rotational(&self.carbody, &bs, 4, cp.yaw_stiffness_nm_per_rad, 0.0);
            for side in SIDES {
                let z = side * cp.side_bearer_semi_spacing_m;
                a.add_unit(
                    &self.carbody,
                    [xb, hc - cb.cg_height_m, z],
                    &bs,
                    [0.0, hc - bo.cg_height_m, z],
                    [0.0, cp.side_bearer_stiffness_n_per_m, 0.0],
                    [0.0; 3],
                );
            }
            let mut yaw = self.carbody[4].clone();
            yaw.extend(bs[4].iter().map(|&(g, w)| (g, -w)));
            let mut plate_load = point_terms(&self.carbody, pc, 1, -1.0);
            plate_load.extend(point_terms(&bs, pbo, 1, 1.0));
            self.friction.push(FrictionUnit {
                slide: yaw,
                load: plate_load,
                load0: plate0,
                load_rate: kc,
                ratio: cp.yaw_friction_arm_m,
                v_eps: cp.yaw_smoothing_rate_rad_per_s,
            });
            for (si, side) in SIDES.iter().enumerate() {
                let s = self.side_frames[2 * bi + si].clone();
                add_body(
                    a,
                    &s,
                    [sf.mass_kg, 0.0, sf.yaw_inertia_kgm2, sf.pitch_inertia_kgm2],
                );
                a.add_mass(&s[0], sf.mass_kg);
                // Adapters: lateral and longitudinal, no vertical spring.
                for (ai, &xa) in p.axle_positions_m.iter().enumerate() {
                    let w = &self.wheelsets[bi * na + ai];
                    let h = p.wheelset.wheel_radius_m;
                    a.add_unit(
                        &s,
                        [xa, h - sf.cg_height_m, 0.0],
                        w,
                        [0.0, 0.0, side * d],
                        [
                            ad.longitudinal_stiffness_n_per_m,
                            0.0,
                            ad.lateral_stiffness_n_per_m,
                        ],
                        [
                            ad.longitudinal_damping_ns_per_m,
                            0.0,
                            ad.lateral_damping_ns_per_m,
                        ],
                    );
                }
                // Spring nest between the bolster end and the side frame.
                let pb = [0.0, ns.height_m - bo.cg_height_m, side * d];
                let ps = [0.0, ns.height_m - sf.cg_height_m, 0.0];
                a.add_unit(
                    &bs,
                    pb,
                    &s,
                    ps,
                    [
                        0.0,
                        ns.vertical_stiffness_n_per_m,
                        ns.lateral_stiffness_n_per_m,
                    ],
                    [
                        0.0,
                        ns.vertical_damping_ns_per_m,
                        ns.lateral_damping_ns_per_m,
                    ],
                );
                a.add_rotational(
                    &s,
                    &bs,
                    4,
                    ns.warp_stiffness_nm_per_rad,
                    ns.warp_damping_nms_per_rad,
                );
                // Wedges: friction in vertical and lateral sliding, pressed by the nest
                // load (compression = side frame above bolster end).
                let mut compression = point_terms(&s, ps, 1, 1.0);
                compression.extend(point_terms(&bs, pb, 1, -1.0));
                for (axis, ratio) in [
                    (1, ns.wedge_vertical_friction_ratio),
                    (2, ns.wedge_lateral_friction_ratio),
                ] {
                    let mut slide = point_terms(&bs, pb, axis, 1.0);
                    slide.extend(point_terms(&s, ps, axis, -1.0));
                    self.friction.push(FrictionUnit {
                        slide,
                        load: compression.clone(),
                        load0: nest0,
                        load_rate: ns.vertical_stiffness_n_per_m,
                        ratio,
                        v_eps: ns.wedge_smoothing_velocity_m_per_s,
                    });
                }
            }
        }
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
        // vehicle has no vertical–lateral coupling (exact zeros). Both bogie kinds.
        for name in ["c62-loaded", "df4"] {
            let p = VehicleParams::embedded(name).unwrap();
            let mut l = Layout::new(&p);
            let a = l.assemble(&p);
            let n = l.nf + l.np;
            for i in 0..n {
                for j in 0..n {
                    let s = a.k.get(i, i).abs().max(1.0);
                    assert!((a.k.get(i, j) - a.k.get(j, i)).abs() <= 1e-9 * s);
                    assert!((a.m.get(i, j) - a.m.get(j, i)).abs() <= 1e-9 * s);
                }
            }
            // carbody y (1) vs carbody z (0) and roll (2)
            assert_eq!(a.k.get(1, 0), 0.0);
            assert_eq!(a.k.get(1, 2), 0.0);
            // Rigid-body vertical translation of the whole vehicle (every body y = 1, the
            // prescribed wheelset y too) produces no spring force.
            let mut q = vec![0.0; n];
            for b in &l.bodies {
                for &(g, w) in &b.vertical {
                    if g < l.nf {
                        q[g] = w;
                    }
                }
            }
            for k in 0..l.nw {
                q[l.nf + 2 * k] = 1.0;
            }
            for i in 0..n {
                let f: f64 = (0..n).map(|j| a.k.get(i, j) * q[j]).sum();
                assert!(f.abs() < 1e-6, "{name} row {i}: {f}");
            }
        }
    }

    #[test]
    fn side_frame_follows_its_journals_mean_and_slope_exactly() {
        // Three-piece bogie: side-frame heave = mean of its two journals, pitch = their
        // difference over the wheelbase (rigid adapters, Iwnicki et al. 2015 §3).
        let p = VehicleParams::embedded("c62-empty").unwrap();
        let l = Layout::new(&p);
        let d = p
            .three_piece
            .as_ref()
            .unwrap()
            .spring_nest
            .lateral_semi_spacing_m;
        let lt = p.axle_positions_m[0] - p.axle_positions_m[1];
        // wheelset 0: y = 1 mm, φ = 1 mrad; wheelset 1: y = 3 mm.
        let mut up = vec![0.0; l.np];
        up[0] = 1e-3;
        up[1] = 1e-3;
        up[2] = 3e-3;
        let eval = |c: &Coord| c.iter().map(|&(g, w)| w * up[g - l.nf]).sum::<f64>();
        let left = &l.side_frames[0];
        let j0 = 1e-3 + d * 1e-3; // left journal of wheelset 0 (z = −d): y − zφ
        let j1 = 3e-3;
        assert!((eval(&left[1]) - 0.5 * (j0 + j1)).abs() < 1e-15);
        assert!((eval(&left[5]) - (j0 - j1) / lt).abs() < 1e-15);
    }

    #[test]
    fn static_wheel_load_loaded_c62_is_physics_md_100kn() {
        // docs/references.md §3.2: C62 loaded N = 100.2 kN (82.3 t gross / 8 wheels), 1 %.
        let p = VehicleParams::embedded("c62-loaded").unwrap();
        let n = static_wheel_load(&p);
        assert!((n - 100.2e3).abs() / 100.2e3 < 0.01, "{n}");
    }
}
