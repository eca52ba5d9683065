//! Vehicles: parameter sets and consists ([`params`]), the linear multibody matrices
//! ([`model`]), and the time integration of one vehicle on moving rails ([`Vehicle`]):
//! Newmark-β average acceleration (β = ¼, γ = ½, unconditionally stable), on independent
//! blocks of coordinates (vertical–pitch and lateral–roll–yaw decouple for a symmetric
//! vehicle), each with its effective matrix inverted once at set-up. Curving forces of
//! seed eq. 9–10 on every body; contact forces of [`crate::contact`].

pub mod model;
pub mod params;

pub use params::{
    BodyParams, Consist, SuspensionParams, VehicleParams, WheelProfileParams, WheelsetParams,
};

use crate::DynamicsError;
use crate::contact::{ContactForces, ContactModel, WheelsetKinematics, sin_cos_small};
use crate::linalg::{Dense, matvec_add};
use model::{G, Layout};

/// Time constant of the low-pass on the rail acceleration that drives the wheelset
/// inertia (s): 3 ms (corner ≈ 50 Hz).
pub const RAIL_ACC_TAU_S: f64 = 0.003;

/// Rail motion and track geometry under one wheelset (moving track frame). Plain `f64`s
/// in this order (`repr(C)`): the train subsystem views its inputs as one flat array.
#[derive(Debug, Clone, Copy, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub struct RailInput {
    /// Vertical (m, up), lateral (m, right), roll (rad) of the rail centre.
    pub y: f64,
    pub z: f64,
    pub roll: f64,
    /// Their rates (m/s, rad/s), total derivative along the moving wheelset.
    pub vy: f64,
    pub vz: f64,
    pub vroll: f64,
    /// Curvature (1/m) and cant angle (rad).
    pub curvature: f64,
    pub cant: f64,
}

impl RailInput {
    /// From the eight values of the bridge subsystem's wheelset outputs, in their order
    /// (y, z, roll, vy, vz, vroll, curvature, cant: the field order).
    pub fn from_outputs(o: &[f64]) -> RailInput {
        let mut r = RailInput::default();
        bytemuck::cast_mut::<RailInput, [f64; 8]>(&mut r).copy_from_slice(&o[..8]);
        r
    }
}

/// Loads of one wheelset on the rails (moving track frame), and its safety indices.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WheelsetLoad {
    /// Force on the rails: vertical (N, up positive, ≈ −axle load), lateral (N).
    pub fy: f64,
    pub fz: f64,
    /// Roll moment on the rails about the track centreline at rail level (N·m).
    pub mx: f64,
    /// Largest derailment coefficient Q/P of its two wheels now (–).
    pub q_over_p: f64,
    /// Largest wheel unloading ratio ΔP/P₀ now (–).
    pub unloading: f64,
}

/// One independent block of coordinates with its Newmark operators.
#[derive(Debug, Clone)]
struct Block {
    idx: Vec<usize>,
    /// The n × 3n operator [S⁻¹ | −S⁻¹C | −S⁻¹K], S = M + h/2 C + h²/4 K: applied to
    /// [F; v*; u*] it gives the new accelerations. Stored as panels of rows (see
    /// [`Panels`]) so the product runs with its accumulators in registers.
    op: Panels,
}

/// A dense r × c matrix stored as panels of rows, each panel column-major (the rows of a
/// panel contiguous for every column). Panel heights are 16, 8, 4 or 2 rows (greedy, the
/// last zero-padded to an even height). The product sums every row over the columns in
/// ascending order, as a dot product would, with one accumulator per panel row that the
/// compiler keeps in vector registers.
#[derive(Debug, Clone)]
struct Panels {
    cols: usize,
    /// (first row, height, offset into `v`) per panel.
    panels: Vec<(usize, usize, usize)>,
    rows: usize,
    v: Vec<f64>,
}

impl Panels {
    fn new(rows: usize, cols: usize, at: impl Fn(usize, usize) -> f64) -> Panels {
        let mut panels = Vec::new();
        let mut v = Vec::new();
        let mut r0 = 0;
        while r0 < rows {
            let left = (rows - r0).next_multiple_of(2);
            let p = [16, 8, 4, 2].into_iter().find(|&p| p <= left).unwrap_or(2);
            panels.push((r0, p, v.len()));
            for k in 0..cols {
                for i in r0..r0 + p {
                    v.push(if i < rows { at(i, k) } else { 0.0 });
                }
            }
            r0 += p;
        }
        Panels {
            cols,
            panels,
            rows,
            v,
        }
    }

    #[inline(always)]
    fn panel<const P: usize>(v: &[f64], x: &[f64]) -> [f64; P] {
        let mut acc = [0.0f64; P];
        for (col, &xk) in v.chunks_exact(P).zip(x) {
            for (a, c) in acc.iter_mut().zip(col) {
                *a += c * xk;
            }
        }
        acc
    }

    /// y = A x (`x.len() == cols`, `y.len() == rows`). On x86-64 with AVX2 the same code
    /// is compiled for 4-wide registers (plain multiplies and adds, no fused
    /// multiply-add: bit-identical to the SSE2 build).
    #[inline]
    fn mul(&self, x: &[f64], y: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked just above).
            unsafe { self.mul_avx2(x, y) };
            return;
        }
        self.mul_portable(x, y);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn mul_avx2(&self, x: &[f64], y: &mut [f64]) {
        self.mul_portable(x, y);
    }

    #[inline(always)]
    fn mul_portable(&self, x: &[f64], y: &mut [f64]) {
        let x = &x[..self.cols];
        for &(r0, p, off) in &self.panels {
            let v = &self.v[off..off + p * self.cols];
            let m = (self.rows - r0).min(p);
            let out = &mut y[r0..r0 + m];
            match p {
                16 => out.copy_from_slice(&Self::panel::<16>(v, x)[..m]),
                8 => out.copy_from_slice(&Self::panel::<8>(v, x)[..m]),
                4 => out.copy_from_slice(&Self::panel::<4>(v, x)[..m]),
                _ => out.copy_from_slice(&Self::panel::<2>(v, x)[..m]),
            }
        }
    }
}

/// Running safety maxima of a vehicle.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct SafetyPeaks {
    /// Derailment coefficient Q/P (–).
    pub derailment_coefficient: f64,
    /// Wheel unloading ΔP/P (–).
    pub wheel_unloading: f64,
    /// Wheelset lateral force (N).
    pub wheelset_lateral_force_n: f64,
    /// Carbody lateral and vertical acceleration at the centre of gravity (m/s²).
    pub carbody_lateral_acc: f64,
    pub carbody_vertical_acc: f64,
}

impl SafetyPeaks {
    /// Element-wise maximum.
    pub fn max(self, o: SafetyPeaks) -> SafetyPeaks {
        SafetyPeaks {
            derailment_coefficient: self.derailment_coefficient.max(o.derailment_coefficient),
            wheel_unloading: self.wheel_unloading.max(o.wheel_unloading),
            wheelset_lateral_force_n: self
                .wheelset_lateral_force_n
                .max(o.wheelset_lateral_force_n),
            carbody_lateral_acc: self.carbody_lateral_acc.max(o.carbody_lateral_acc),
            carbody_vertical_acc: self.carbody_vertical_acc.max(o.carbody_vertical_acc),
        }
    }
}

/// The dynamic state of one vehicle (everything `save_state` must hold).
#[derive(Debug, PartialEq)]
pub struct VehicleState {
    pub u: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
    /// Prescribed wheelset (y, φ) displacement and rate, per wheelset.
    pub up: Vec<f64>,
    pub vp: Vec<f64>,
    /// Rail lateral displacement and rate under each wheelset at the last step.
    pub rail_z: Vec<f64>,
    pub rail_vz: Vec<f64>,
    /// Contact lateral force and yaw moment on each wheelset at the last step.
    pub fz: Vec<f64>,
    pub my: Vec<f64>,
    /// Low-passed rail vertical and roll acceleration under each wheelset (m/s², rad/s²).
    pub ap: Vec<f64>,
    pub peaks: SafetyPeaks,
}

impl Clone for VehicleState {
    fn clone(&self) -> Self {
        VehicleState {
            u: self.u.clone(),
            v: self.v.clone(),
            a: self.a.clone(),
            up: self.up.clone(),
            vp: self.vp.clone(),
            rail_z: self.rail_z.clone(),
            rail_vz: self.rail_vz.clone(),
            fz: self.fz.clone(),
            my: self.my.clone(),
            ap: self.ap.clone(),
            peaks: self.peaks,
        }
    }
    /// Copy without allocating (the coupling iteration does this every step).
    fn clone_from(&mut self, o: &Self) {
        self.u.clone_from(&o.u);
        self.v.clone_from(&o.v);
        self.a.clone_from(&o.a);
        self.up.clone_from(&o.up);
        self.vp.clone_from(&o.vp);
        self.rail_z.clone_from(&o.rail_z);
        self.rail_vz.clone_from(&o.rail_vz);
        self.fz.clone_from(&o.fz);
        self.my.clone_from(&o.my);
        self.ap.clone_from(&o.ap);
        self.peaks = o.peaks;
    }
}

impl VehicleState {
    /// All values as one flat list (for saving).
    pub fn flatten(&self, out: &mut Vec<f64>) {
        for s in [
            &self.u,
            &self.v,
            &self.a,
            &self.up,
            &self.vp,
            &self.rail_z,
            &self.rail_vz,
            &self.fz,
            &self.my,
            &self.ap,
        ] {
            out.extend_from_slice(s);
        }
        let p = &self.peaks;
        out.extend_from_slice(&[
            p.derailment_coefficient,
            p.wheel_unloading,
            p.wheelset_lateral_force_n,
            p.carbody_lateral_acc,
            p.carbody_vertical_acc,
        ]);
    }
    /// Number of values [`VehicleState::flatten`] writes.
    pub fn flat_len(&self) -> usize {
        3 * self.u.len() + 3 * self.up.len() + 4 * self.fz.len() + 5
    }
    /// Read back what [`VehicleState::flatten`] wrote.
    pub fn unflatten(&mut self, src: &[f64]) {
        let mut pos = 0;
        for s in [
            &mut self.u,
            &mut self.v,
            &mut self.a,
            &mut self.up,
            &mut self.vp,
            &mut self.rail_z,
            &mut self.rail_vz,
            &mut self.fz,
            &mut self.my,
            &mut self.ap,
        ] {
            let n = s.len();
            s.copy_from_slice(&src[pos..pos + n]);
            pos += n;
        }
        let p = &src[pos..pos + 5];
        self.peaks = SafetyPeaks {
            derailment_coefficient: p[0],
            wheel_unloading: p[1],
            wheelset_lateral_force_n: p[2],
            carbody_lateral_acc: p[3],
            carbody_vertical_acc: p[4],
        };
    }
}

/// One vehicle ready to integrate at a fixed speed and step.
#[derive(Debug, Clone)]
pub struct Vehicle {
    pub params: VehicleParams,
    nf: usize,
    nw: usize,
    speed: f64,
    h: f64,
    blocks: Vec<Block>,
    /// Coupling of the free to the prescribed coordinates, nf×np and np×nf, np×np.
    k_fp: Sparse,
    c_fp: Sparse,
    k_pf: Sparse,
    c_pf: Sparse,
    k_pp: Sparse,
    c_pp: Sparse,
    /// Free stiffness incl. nominal creep (static/steady-curving equilibrium).
    kff: Dense,
    /// Nominal creep terms per wheelset.
    c_nom: [f64; 4],
    k_nom: [f64; 4],
    contact: ContactModel,
    /// Static wheel load P₀ (N).
    p0: f64,
    pub state: VehicleState,
    /// Scratch.
    force: Vec<f64>,
    ustar: Vec<f64>,
    vstar: Vec<f64>,
    fp: Vec<f64>,
    loads: Vec<WheelsetLoad>,
    /// Vertical rail force on each wheelset and left−right difference at the last contact update (N).
    fyt: Vec<f64>,
    fyd: Vec<f64>,
}

/// Non-zeros of a row-major matrix, (row, column, value).
#[derive(Debug, Clone)]
struct Sparse(Vec<(u16, u16, f64)>);

impl Sparse {
    fn new(a: &[f64], cols: usize) -> Sparse {
        Sparse(
            a.iter()
                .enumerate()
                .filter(|(_, v)| **v != 0.0)
                .map(|(k, &v)| ((k / cols) as u16, (k % cols) as u16, v))
                .collect(),
        )
    }
    /// y −= A x.
    #[inline]
    fn sub_from(&self, x: &[f64], y: &mut [f64]) {
        for &(i, j, v) in &self.0 {
            y[i as usize] -= v * x[j as usize];
        }
    }
}

fn sub(m: &Dense, rows: &[usize], cols: &[usize]) -> Vec<f64> {
    let mut out = Vec::with_capacity(rows.len() * cols.len());
    for &i in rows {
        for &j in cols {
            out.push(m.get(i, j));
        }
    }
    out
}

/// Connected components of the non-zero pattern of a square matrix.
fn components(pattern: &Dense) -> Vec<Vec<usize>> {
    let n = pattern.n;
    let mut label = vec![usize::MAX; n];
    let mut out = Vec::new();
    for s in 0..n {
        if label[s] != usize::MAX {
            continue;
        }
        let id = out.len();
        let mut stack = vec![s];
        let mut members = Vec::new();
        label[s] = id;
        while let Some(i) = stack.pop() {
            members.push(i);
            for (j, lj) in label.iter_mut().enumerate() {
                if *lj == usize::MAX && (pattern.get(i, j) != 0.0 || pattern.get(j, i) != 0.0) {
                    *lj = id;
                    stack.push(j);
                }
            }
        }
        members.sort_unstable();
        out.push(members);
    }
    out
}

impl Vehicle {
    /// Assemble and factorise for `speed` (m/s) and step `h` (s).
    pub fn new(params: &VehicleParams, speed: f64, h: f64) -> Result<Vehicle, DynamicsError> {
        if !(speed.is_finite() && speed > 0.0) {
            return Err(DynamicsError::Invalid(format!(
                "speed must be positive, got {speed} m/s"
            )));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(DynamicsError::Invalid(format!(
                "time step must be positive, got {h} s"
            )));
        }
        let layout = Layout::new(params);
        let asm = layout.assemble(params);
        let (nf, np, nw) = (layout.nf, layout.np, layout.nw);
        let p0 = model::static_wheel_load(params);
        let n0 = p0 / params.wheel.contact_angle_rad.cos();
        let contact = ContactModel::new(&params.wheel, params.wheelset.wheel_radius_m, n0);
        let (c_nom, k_nom) = contact.nominal_matrices(speed);
        let free: Vec<usize> = (0..nf).collect();
        let presc: Vec<usize> = (nf..nf + np).collect();
        let mut m = Dense::zeros(nf);
        let mut c = Dense::zeros(nf);
        let mut k = Dense::zeros(nf);
        m.a = sub(&asm.m, &free, &free);
        c.a = sub(&asm.c, &free, &free);
        k.a = sub(&asm.k, &free, &free);
        for w in 0..nw {
            let i = Layout::wheelset_lateral(w);
            for (r, col, e) in [(0, 0, 0), (0, 1, 1), (1, 0, 2), (1, 1, 3)] {
                c.add(i + r, i + col, c_nom[e]);
                k.add(i + r, i + col, k_nom[e]);
            }
        }
        let mut pattern = Dense::zeros(nf);
        for i in 0..nf * nf {
            pattern.a[i] = m.a[i].abs() + c.a[i].abs() + k.a[i].abs();
        }
        let mut blocks = Vec::new();
        for idx in components(&pattern) {
            let n = idx.len();
            let mut s = Dense::zeros(n);
            let (mb, cb, kb) = (
                sub(&m, &idx, &idx),
                sub(&c, &idx, &idx),
                sub(&k, &idx, &idx),
            );
            for e in 0..n * n {
                s.a[e] = mb[e] + 0.5 * h * cb[e] + 0.25 * h * h * kb[e];
            }
            let sinv = s.inverse().ok_or_else(|| {
                DynamicsError::Invalid(format!("{}: singular effective matrix", params.name))
            })?;
            let mut sinv_c = vec![0.0; n * n];
            let mut sinv_k = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..n {
                    let (mut ac, mut ak) = (0.0, 0.0);
                    for l in 0..n {
                        ac += sinv.get(i, l) * cb[l * n + j];
                        ak += sinv.get(i, l) * kb[l * n + j];
                    }
                    sinv_c[i * n + j] = ac;
                    sinv_k[i * n + j] = ak;
                }
            }
            let op = Panels::new(n, 3 * n, |i, k| match k / n {
                0 => sinv.get(i, k),
                1 => -sinv_c[i * n + k - n],
                _ => -sinv_k[i * n + k - 2 * n],
            });
            blocks.push(Block { idx, op });
        }
        if k.inverse().is_none() {
            return Err(DynamicsError::Invalid(format!(
                "{}: singular stiffness matrix",
                params.name
            )));
        }
        let state = VehicleState {
            u: vec![0.0; nf],
            v: vec![0.0; nf],
            a: vec![0.0; nf],
            up: vec![0.0; np],
            vp: vec![0.0; np],
            rail_z: vec![0.0; nw],
            rail_vz: vec![0.0; nw],
            fz: vec![0.0; nw],
            my: vec![0.0; nw],
            ap: vec![0.0; np],
            peaks: SafetyPeaks::default(),
        };
        Ok(Vehicle {
            params: params.clone(),
            nf,
            nw,
            speed,
            h,
            blocks,
            k_fp: Sparse::new(&sub(&asm.k, &free, &presc), np),
            c_fp: Sparse::new(&sub(&asm.c, &free, &presc), np),
            k_pf: Sparse::new(&sub(&asm.k, &presc, &free), nf),
            c_pf: Sparse::new(&sub(&asm.c, &presc, &free), nf),
            k_pp: Sparse::new(&sub(&asm.k, &presc, &presc), np),
            c_pp: Sparse::new(&sub(&asm.c, &presc, &presc), np),
            kff: k,
            c_nom,
            k_nom,
            contact,
            p0,
            state,
            force: vec![0.0; nf],
            ustar: vec![0.0; nf],
            vstar: vec![0.0; nf],
            fp: vec![0.0; np],
            loads: vec![WheelsetLoad::default(); nw],
            fyt: vec![0.0; nw],
            fyd: vec![0.0; nw],
        })
    }

    /// Number of wheelsets.
    pub fn n_wheelsets(&self) -> usize {
        self.nw
    }

    /// Static wheel load P₀ (N).
    pub fn static_wheel_load(&self) -> f64 {
        self.p0
    }

    /// The loads of the last step or equilibrium.
    pub fn loads(&self) -> &[WheelsetLoad] {
        &self.loads
    }

    /// Curving (seed eq. 9–10) and nominal-creep right-hand side for the free coordinates,
    /// plus the coupling to the prescribed rail motion, into `self.force`.
    fn assemble_force(&mut self, rails: &[RailInput], with_velocity: bool) {
        let p = &self.params;
        let v2 = self.speed * self.speed;
        let f = &mut self.force;
        f.fill(0.0);
        let na = p.axle_positions_m.len();
        let body = |f: &mut [f64], base: usize, m: f64, rho: f64, gam: f64| {
            let (sg, cg) = sin_cos_small(gam);
            f[base] += m * (rho * v2 - G * sg);
            f[base + 1] += m * G * (1.0 - cg);
        };
        let rho_all = rails.iter().map(|r| r.curvature).sum::<f64>() / self.nw as f64;
        let gam_all = rails.iter().map(|r| r.cant).sum::<f64>() / self.nw as f64;
        body(f, 0, p.carbody.mass_kg, rho_all, gam_all);
        for b in 0..2 {
            let rs = &rails[b * na..(b + 1) * na];
            let rho = rs.iter().map(|r| r.curvature).sum::<f64>() / na as f64;
            let gam = rs.iter().map(|r| r.cant).sum::<f64>() / na as f64;
            body(f, 5 + 5 * b, p.bogie.mass_kg, rho, gam);
        }
        let st = &self.state;
        for (w, r) in rails.iter().enumerate() {
            let i = Layout::wheelset_lateral(w);
            let mw = p.wheelset.mass_kg;
            f[i] += mw * (r.curvature * v2 - G * sin_cos_small(r.cant).0);
            // Contact at the last state, shifted linearly to the new rail position.
            let dz = r.z - st.rail_z[w];
            let dvz = if with_velocity {
                r.vz - st.rail_vz[w]
            } else {
                0.0
            };
            let (q, qd) = ([st.u[i] + dz, st.u[i + 1]], [st.v[i] + dvz, st.v[i + 1]]);
            let (c, k) = (&self.c_nom, &self.k_nom);
            f[i] += st.fz[w] + k[0] * q[0] + k[1] * q[1];
            f[i + 1] += st.my[w] + k[2] * q[0] + k[3] * q[1];
            if with_velocity {
                f[i] += c[0] * qd[0] + c[1] * qd[1];
                f[i + 1] += c[2] * qd[0] + c[3] * qd[1];
            }
        }
        // Prescribed wheelset motion through the primary suspension.
        let mut up = std::mem::take(&mut self.fp);
        for (w, r) in rails.iter().enumerate() {
            up[2 * w] = r.y;
            up[2 * w + 1] = r.roll;
        }
        self.k_fp.sub_from(&up, f);
        if with_velocity {
            for (w, r) in rails.iter().enumerate() {
                up[2 * w] = r.vy;
                up[2 * w + 1] = r.vroll;
            }
            self.c_fp.sub_from(&up, f);
        }
        self.fp = up;
    }

    /// Contact forces at the current state with rail inputs `rails` and prescribed
    /// accelerations `ap` (per wheelset y, φ); updates `state.fz/my`, `loads`.
    fn update_contact(&mut self, rails: &[RailInput], ap: Option<&[f64]>) {
        let p = &self.params;
        let st = &mut self.state;
        // Dynamic suspension forces on the prescribed coordinates.
        let fp = &mut self.fp;
        fp.fill(0.0);
        self.k_pf.sub_from(&st.u, fp);
        self.k_pp.sub_from(&st.up, fp);
        self.c_pf.sub_from(&st.v, fp);
        self.c_pp.sub_from(&st.vp, fp);
        let ws = &p.wheelset;
        let b = p.wheel.contact_semi_spacing_m;
        let mut peaks = st.peaks;
        for (w, r) in rails.iter().enumerate() {
            let i = Layout::wheelset_lateral(w);
            let (ay, aroll) = ap.map_or((0.0, 0.0), |a| (a[2 * w], a[2 * w + 1]));
            let fy_total = 2.0 * self.p0 + ws.mass_kg * ay
                - ws.mass_kg * G * (1.0 - sin_cos_small(r.cant).1)
                - fp[2 * w];
            let fy_diff =
                (ws.roll_inertia_kgm2 * aroll - fp[2 * w + 1] + ws.wheel_radius_m * st.fz[w]) / b;
            let kin = WheelsetKinematics {
                y: st.u[i] - r.z,
                vy: st.v[i] - r.vz,
                psi: st.u[i + 1],
                vpsi: st.v[i + 1],
                roll: r.roll,
                curvature: r.curvature,
                speed: self.speed,
            };
            self.fyt[w] = fy_total;
            self.fyd[w] = fy_diff;
            let cf: ContactForces = self.contact.forces(&kin, fy_total, fy_diff);
            st.fz[w] = cf.fz;
            st.my[w] = cf.my;
            st.rail_z[w] = r.z;
            st.rail_vz[w] = r.vz;
            let mut qp: f64 = 0.0;
            let mut unl: f64 = 0.0;
            for j in 0..2 {
                let pj = cf.wheel_fy[j];
                qp = qp.max(cf.wheel_fz[j].abs() / pj.max(1.0));
                unl = unl.max((self.p0 - pj) / self.p0);
            }
            self.loads[w] = WheelsetLoad {
                fy: -(cf.wheel_fy[0] + cf.wheel_fy[1]),
                fz: -cf.fz,
                mx: -b * (cf.wheel_fy[0] - cf.wheel_fy[1]),
                q_over_p: qp,
                unloading: unl,
            };
            peaks.derailment_coefficient = peaks.derailment_coefficient.max(qp);
            peaks.wheel_unloading = peaks.wheel_unloading.max(unl);
            peaks.wheelset_lateral_force_n = peaks.wheelset_lateral_force_n.max(cf.fz.abs());
        }
        st.peaks = peaks;
    }

    /// Put the vehicle in static / steady-curving equilibrium on rails `rails` (rail
    /// velocities ignored): K u = F(u) by fixed-point iteration on the contact terms.
    pub fn equilibrate(&mut self, rails: &[RailInput]) -> Result<(), DynamicsError> {
        let nf = self.nf;
        {
            let st = &mut self.state;
            st.u.fill(0.0);
            st.v.fill(0.0);
            st.a.fill(0.0);
            st.fz.fill(0.0);
            st.my.fill(0.0);
            for (w, r) in rails.iter().enumerate() {
                st.up[2 * w] = r.y;
                st.up[2 * w + 1] = r.roll;
                st.vp[2 * w] = 0.0;
                st.vp[2 * w + 1] = 0.0;
                st.ap[2 * w] = 0.0;
                st.ap[2 * w + 1] = 0.0;
                st.rail_z[w] = r.z;
                st.rail_vz[w] = 0.0;
            }
        }
        let still: Vec<RailInput> = rails
            .iter()
            .map(|r| RailInput {
                vy: 0.0,
                vz: 0.0,
                vroll: 0.0,
                ..*r
            })
            .collect();
        // Newton iteration; tangent = K − (nominal creep + local contact Jacobian by
        // finite differences) on each wheelset's (y, ψ) block.
        let mut converged = false;
        let mut du = vec![0.0; nf];
        let mut resid = vec![0.0; nf];
        for it in 0..200 {
            self.update_contact(&still, None);
            self.assemble_force(&still, false);
            resid.copy_from_slice(&self.force);
            matvec_add(&self.kff.a, nf, nf, &self.state.u, &mut resid, -1.0);
            let mut kt = self.kff.clone();
            for (w, r) in still.iter().enumerate() {
                let i = Layout::wheelset_lateral(w);
                let base = WheelsetKinematics {
                    y: self.state.u[i] - r.z,
                    vy: 0.0,
                    psi: self.state.u[i + 1],
                    vpsi: 0.0,
                    roll: r.roll,
                    curvature: r.curvature,
                    speed: self.speed,
                };
                let f0 = self.contact.forces(&base, self.fyt[w], self.fyd[w]);
                for (col, d) in [(0usize, 1e-7), (1usize, 1e-8)] {
                    let mut kin = base;
                    if col == 0 {
                        kin.y += d
                    } else {
                        kin.psi += d
                    }
                    let f1 = self.contact.forces(&kin, self.fyt[w], self.fyd[w]);
                    let dfz = (f1.fz - f0.fz) / d;
                    let dmy = (f1.my - f0.my) / d;
                    kt.add(i, i + col, -(self.k_nom[col] + dfz));
                    kt.add(i + 1, i + col, -(self.k_nom[2 + col] + dmy));
                }
            }
            let kinv = kt.inverse().ok_or_else(|| {
                DynamicsError::Invalid(format!(
                    "{}: singular tangent in equilibrium",
                    self.params.name
                ))
            })?;
            du.fill(0.0);
            matvec_add(&kinv.a, nf, nf, &resid, &mut du, 1.0);
            let relax = if it < 100 { 1.0 } else { 0.5 };
            let mut diff: f64 = 0.0;
            let mut scale: f64 = 1e-3;
            for (u, d) in self.state.u.iter_mut().zip(&du) {
                *u += relax * d;
                diff = diff.max(d.abs());
                scale = scale.max(u.abs());
            }
            if diff <= 1e-12 * scale {
                converged = true;
                break;
            }
        }
        if !converged {
            return Err(DynamicsError::Invalid(format!(
                "{}: steady-curving equilibrium did not converge",
                self.params.name
            )));
        }
        self.update_contact(&still, None);
        // Consistent (zero) accelerations: K u = F at equilibrium.
        self.assemble_force(&still, false);
        let mut r = self.force.clone();
        matvec_add(&self.kff.a, nf, nf, &self.state.u, &mut r, -1.0);
        let res = r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let fscale = self.p0;
        if res > 1e-6 * fscale {
            return Err(DynamicsError::Invalid(format!(
                "{}: equilibrium residual {res} N",
                self.params.name
            )));
        }
        self.state.peaks = SafetyPeaks::default();
        Ok(())
    }

    /// After [`Vehicle::equilibrate`] on moving rails: give the wheelsets the rails' rates
    /// (prescribed vertical and roll rates, lateral velocity), so that integration started
    /// from here on irregular track does not begin with a creep or inertia kick.
    pub fn adopt_rail_velocities(&mut self, rails: &[RailInput]) {
        let st = &mut self.state;
        for (w, r) in rails.iter().enumerate() {
            st.vp[2 * w] = r.vy;
            st.vp[2 * w + 1] = r.vroll;
            st.v[Layout::wheelset_lateral(w)] = r.vz;
            st.rail_vz[w] = r.vz;
        }
    }

    /// Advance one step `h` to the rail inputs `rails` (values at the end of the step).
    pub fn step(&mut self, rails: &[RailInput]) {
        let h = self.h;
        self.assemble_force(rails, true);
        let st = &mut self.state;
        for i in 0..self.nf {
            self.vstar[i] = st.v[i] + 0.5 * h * st.a[i];
            self.ustar[i] = st.u[i] + h * st.v[i] + 0.25 * h * h * st.a[i];
        }
        let mut x = [0.0f64; 3 * 64];
        let mut acc = [0.0f64; 64];
        for b in &self.blocks {
            let n = b.idx.len();
            for (l, &g) in b.idx.iter().enumerate() {
                x[l] = self.force[g];
                x[n + l] = self.vstar[g];
                x[2 * n + l] = self.ustar[g];
            }
            let acc = &mut acc[..n];
            b.op.mul(&x[..3 * n], acc);
            for (&g, &a) in b.idx.iter().zip(acc.iter()) {
                st.a[g] = a;
            }
        }
        for i in 0..self.nf {
            st.v[i] = self.vstar[i] + 0.5 * h * st.a[i];
            st.u[i] = self.ustar[i] + 0.25 * h * h * st.a[i];
        }
        // Rail acceleration under the wheelset for its inertia force, low-passed (one pole,
        // RAIL_ACC_TAU_S): the rail's own flexibility spreads the impulse of a slope kink
        // (span ends, joints) over a few milliseconds.
        let mut ap = [0.0f64; 16];
        let alpha = h / (RAIL_ACC_TAU_S + h);
        for (w, r) in rails.iter().enumerate() {
            for (k, dv) in [
                (2 * w, r.vy - st.vp[2 * w]),
                (2 * w + 1, r.vroll - st.vp[2 * w + 1]),
            ] {
                st.ap[k] += alpha * (dv / h - st.ap[k]);
                ap[k] = st.ap[k];
            }
            st.up[2 * w] = r.y;
            st.up[2 * w + 1] = r.roll;
            st.vp[2 * w] = r.vy;
            st.vp[2 * w + 1] = r.vroll;
        }
        let (al, av) = (st.a[0].abs(), st.a[1].abs());
        st.peaks.carbody_lateral_acc = st.peaks.carbody_lateral_acc.max(al);
        st.peaks.carbody_vertical_acc = st.peaks.carbody_vertical_acc.max(av);
        self.update_contact(rails, Some(&ap[..2 * self.nw]));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn curve(nw: usize, radius: f64, cant_m: f64) -> Vec<RailInput> {
        let r = RailInput {
            curvature: 1.0 / radius,
            cant: (cant_m / 1.5).asin(),
            ..Default::default()
        };
        vec![r; nw]
    }

    #[test]
    fn steady_curving_from_rest_reaches_unbalanced_centrifugal_force_2pct() {
        // Net lateral wheel–rail force = m (v²/R − g h/s), s = 1.5 m (docs/references.md §4).
        for name in ["c62-loaded", "c62-empty", "df4"] {
            let p = VehicleParams::embedded(name).unwrap();
            for kmh in [40.0, 80.0] {
                let v = kmh / 3.6;
                let mut veh = Vehicle::new(&p, v, 1e-3).unwrap();
                let rails = curve(veh.n_wheelsets(), 400.0, 0.06);
                let expect = p.total_mass_kg() * (v * v / 400.0 - G * 0.06 / 1.5);
                let mut sum = 0.0;
                // A sudden curve excites lightly damped carbody modes: average the last
                // 10 s of a 40 s run.
                for k in 0..40_000 {
                    veh.step(&rails);
                    if k >= 30_000 {
                        sum += veh.loads().iter().map(|l| l.fz).sum::<f64>();
                    }
                }
                let got = sum / 10_000.0;
                assert!(
                    (got - expect).abs() / expect.abs() < 0.02,
                    "{name} {kmh}: {got} vs {expect}"
                );
                let mut eq = Vehicle::new(&p, v, 1e-3).unwrap();
                eq.equilibrate(&rails).unwrap();
                let s: f64 = eq.loads().iter().map(|l| l.fz).sum();
                assert!(
                    (s - expect).abs() / expect.abs() < 1e-6,
                    "{name} equilibrium {s} vs {expect}"
                );
                // The vertical loads carry the weight reduced by the cant (seed eq. 9–10 V).
                let fy: f64 = eq.loads().iter().map(|l| l.fy).sum();
                let w = p.total_mass_kg() * G * (0.06f64 / 1.5).asin().cos();
                assert!((fy + w).abs() / w < 1e-9, "{fy} vs {w}");
            }
        }
    }

    #[test]
    fn straight_level_track_gives_zero_lateral_force_exactly() {
        let p = VehicleParams::embedded("c62-loaded").unwrap();
        let mut veh = Vehicle::new(&p, 20.0, 1e-3).unwrap();
        let mut rails = vec![RailInput::default(); 4];
        for k in 0..2000 {
            let t = k as f64 * 1e-3;
            for r in rails.iter_mut() {
                r.y = 0.003 * (7.0 * t).sin();
                r.vy = 0.021 * (7.0 * t).cos();
            }
            veh.step(&rails);
            for l in veh.loads() {
                assert_eq!(l.fz, 0.0);
                assert_eq!(l.mx, 0.0);
            }
        }
    }
}
