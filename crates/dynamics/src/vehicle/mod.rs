//! Vehicles: parameter sets and consists ([`params`], [`three_piece`]), the linear
//! multibody matrices ([`model`]), the wedge and centre-plate friction ([`friction`]), the
//! state ([`state`]), the static / steady-curving equilibrium ([`equilibrium`]), and the
//! time integration of one vehicle on moving rails ([`Vehicle`]): Newmark-β average
//! acceleration (β = ¼, γ = ½, unconditionally stable), on independent blocks of
//! coordinates (vertical–pitch and lateral–roll–yaw decouple for a symmetric vehicle),
//! each with its effective matrix inverted once at set-up. Curving forces of seed
//! eq. 9–10 on every body; contact forces of [`crate::contact`]; friction and the
//! nonlinear contact terms explicit from the state at the start of the step.

pub mod equilibrium;
pub mod friction;
pub mod model;
pub mod modes;
pub mod params;
pub mod stability;
pub mod state;
pub mod three_piece;

pub use params::{
    BodyParams, BogieKind, Consist, SuspensionParams, VehicleParams, WheelProfileParams,
    WheelsetParams,
};
pub use state::{ContactLoss, SafetyPeaks, VehicleState, WheelsetLoad};
pub use three_piece::ThreePieceParams;

use crate::DynamicsError;
use crate::contact::{ContactForces, ContactModel, WheelsetKinematics, sin_cos_small};
use crate::linalg::{Dense, Panels, Sparse};
use model::{BodyLoad, FrictionUnit, G, Layout};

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

/// One independent block of coordinates with its Newmark operators.
#[derive(Debug, Clone)]
struct Block {
    idx: Vec<usize>,
    /// The n × 3n operator [S⁻¹ | −S⁻¹C | −S⁻¹K], S = M + h/2 C + h²/4 K: applied to
    /// [F; v*; u*] it gives the new accelerations. Stored as panels of rows (see
    /// [`Panels`]) so the product runs with its accumulators in registers.
    op: Panels,
}

/// What a vehicle's integration needs and never changes: its matrices, Newmark operators,
/// contact constants and friction elements, for one speed and step. Vehicles of equal
/// parameters share one (`Vehicle::fresh`, `Vehicle::clone`), so a train of many equal
/// wagons keeps one copy of these in the cache.
#[derive(Debug)]
struct Model {
    nf: usize,
    np: usize,
    nw: usize,
    /// Free index of wheelset 0's lateral coordinate.
    ws_base: usize,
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
    /// Mass on the prescribed coordinates (wheelsets' heave and roll, side frames).
    m_pp: Sparse,
    /// Free stiffness incl. nominal creep (static/steady-curving equilibrium).
    kff: Dense,
    /// Nominal creep terms per wheelset.
    c_nom: [f64; 4],
    k_nom: [f64; 4],
    contact: ContactModel,
    /// Bodies for the curving forces and the friction elements.
    bodies: Vec<BodyLoad>,
    friction: Vec<FrictionUnit>,
    /// Static wheel load P₀ (N).
    p0: f64,
}

/// One vehicle ready to integrate at a fixed speed and step: its shared [`Model`], its
/// state and its scratch. A clone shares the model and copies the state.
#[derive(Debug, Clone)]
pub struct Vehicle {
    pub params: VehicleParams,
    m: std::sync::Arc<Model>,
    friction_scratch: friction::Gathered,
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
    /// Wheels of each wheelset without contact at the last update (bit 0 left, 1 right).
    lost: Vec<u8>,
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

/// The Newmark operator of one block: [S⁻¹ | −S⁻¹C | −S⁻¹K] with S = M + h/2 C + h²/4 K.
fn block_operator(m: &[f64], c: &[f64], k: &[f64], n: usize, h: f64) -> Option<Panels> {
    let mut s = Dense::zeros(n);
    for e in 0..n * n {
        s.a[e] = m[e] + 0.5 * h * c[e] + 0.25 * h * h * k[e];
    }
    let sinv = s.inverse()?;
    let mut sinv_c = vec![0.0; n * n];
    let mut sinv_k = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            let (mut ac, mut ak) = (0.0, 0.0);
            for l in 0..n {
                ac += sinv.get(i, l) * c[l * n + j];
                ak += sinv.get(i, l) * k[l * n + j];
            }
            sinv_c[i * n + j] = ac;
            sinv_k[i * n + j] = ak;
        }
    }
    Some(Panels::new(n, 3 * n, |i, col| match col / n {
        0 => sinv.get(i, col),
        1 => -sinv_c[i * n + col - n],
        _ => -sinv_k[i * n + col - 2 * n],
    }))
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
        let mut layout = Layout::new(params);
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
            let i = layout.wheelset_lateral(w);
            for (r, col, e) in [(0, 0, 0), (0, 1, 1), (1, 0, 2), (1, 1, 3)] {
                c.add(i + r, i + col, c_nom[e]);
                k.add(i + r, i + col, k_nom[e]);
            }
        }
        Self::check_friction_step(params, &layout.friction, &m, h)?;
        let mut pattern = Dense::zeros(nf);
        for i in 0..nf * nf {
            pattern.a[i] = m.a[i].abs() + c.a[i].abs() + k.a[i].abs();
        }
        let mut blocks = Vec::new();
        for idx in components(&pattern) {
            let n = idx.len();
            let op = block_operator(
                &sub(&m, &idx, &idx),
                &sub(&c, &idx, &idx),
                &sub(&k, &idx, &idx),
                n,
                h,
            )
            .ok_or_else(|| {
                DynamicsError::Invalid(format!("{}: singular effective matrix", params.name))
            })?;
            blocks.push(Block { idx, op });
        }
        if k.inverse().is_none() {
            return Err(DynamicsError::Invalid(format!(
                "{}: singular stiffness matrix",
                params.name
            )));
        }
        let model = Model {
            nf,
            np,
            nw,
            ws_base: layout.ws_base,
            speed,
            h,
            blocks,
            k_fp: Sparse::new(&sub(&asm.k, &free, &presc), np),
            c_fp: Sparse::new(&sub(&asm.c, &free, &presc), np),
            k_pf: Sparse::new(&sub(&asm.k, &presc, &free), nf),
            c_pf: Sparse::new(&sub(&asm.c, &presc, &free), nf),
            k_pp: Sparse::new(&sub(&asm.k, &presc, &presc), np),
            c_pp: Sparse::new(&sub(&asm.c, &presc, &presc), np),
            m_pp: Sparse::new(&sub(&asm.m, &presc, &presc), np),
            kff: k,
            c_nom,
            k_nom,
            contact,
            bodies: layout.bodies,
            friction: layout.friction,
            p0,
        };
        Ok(Vehicle::from_model(
            params.clone(),
            std::sync::Arc::new(model),
        ))
    }

    /// The explicit friction law is stable while its steepest rate c = μ_r N₀/v_ε obeys
    /// c h < 2 m for the mass m it acts on (a damper evaluated at the start of a Newmark
    /// step: v' = (1 − r) v − r v₋₁, r = c h / 2m, needs r < 1). Required here with a
    /// margin of 2: c h ≤ m of the lightest free coordinate it drives.
    fn check_friction_step(
        p: &VehicleParams,
        units: &[FrictionUnit],
        m: &Dense,
        h: f64,
    ) -> Result<(), DynamicsError> {
        for u in units {
            let rate = u.ratio * u.load0 / u.v_eps;
            let lightest = u
                .slide
                .iter()
                .filter(|&&(g, _)| g < m.n)
                .map(|&(g, w)| m.get(g, g) / (w * w))
                .fold(f64::INFINITY, f64::min);
            if rate * h > lightest {
                return Err(DynamicsError::Invalid(format!(
                    "{}: friction smoothing too sharp for the step {h} s (rate {rate:.3e} \
                     against a mass or inertia of {lightest:.3e}): raise the smoothing \
                     velocity or lower dt",
                    p.name
                )));
            }
        }
        Ok(())
    }

    /// A vehicle of the same model (shared, not rebuilt) at rest: what `Vehicle::new`
    /// with the same parameters, speed and step gives.
    pub fn fresh(&self) -> Vehicle {
        Vehicle::from_model(self.params.clone(), self.m.clone())
    }

    /// A vehicle of `model` at rest, with its scratch.
    fn from_model(params: VehicleParams, m: std::sync::Arc<Model>) -> Vehicle {
        let (nf, np, nw) = (m.nf, m.np, m.nw);
        Vehicle {
            params,
            m,
            friction_scratch: friction::Gathered::default(),
            state: VehicleState::at_rest(nf, np, nw),
            force: vec![0.0; nf],
            ustar: vec![0.0; nf],
            vstar: vec![0.0; nf],
            fp: vec![0.0; np],
            loads: vec![WheelsetLoad::default(); nw],
            fyt: vec![0.0; nw],
            fyd: vec![0.0; nw],
            lost: vec![0; nw],
        }
    }

    /// Number of wheelsets.
    pub fn n_wheelsets(&self) -> usize {
        self.m.nw
    }

    /// Static wheel load P₀ (N).
    pub fn static_wheel_load(&self) -> f64 {
        self.m.p0
    }

    /// Wheels whose tight contact would have needed tension (vertical load < 0) at the
    /// last step, per wheelset: bit 0 the left wheel, bit 1 the right one. Such a wheel
    /// would lift: a loss of contact.
    pub fn contact_lost(&self) -> &[u8] {
        &self.lost
    }

    /// The loads of the last step or equilibrium.
    pub fn loads(&self) -> &[WheelsetLoad] {
        &self.loads
    }

    /// Free index of wheelset k's lateral coordinate (its yaw is the next one).
    pub(crate) fn wheelset_lateral(&self, k: usize) -> usize {
        self.m.ws_base + 2 * k
    }

    /// Mean curvature and cant angle over `n` wheelsets from `first`.
    fn mean_geometry(rails: &[RailInput], first: usize, n: usize) -> (f64, f64) {
        let rs = &rails[first..first + n];
        let inv = 1.0 / n as f64;
        (
            rs.iter().map(|r| r.curvature).sum::<f64>() * inv,
            rs.iter().map(|r| r.cant).sum::<f64>() * inv,
        )
    }

    /// Curving (seed eq. 9–10), friction and nominal-creep right-hand side for the free
    /// coordinates, plus the coupling to the prescribed rail motion, into `self.force`.
    fn assemble_force(&mut self, rails: &[RailInput], with_velocity: bool) {
        let v2 = self.m.speed * self.m.speed;
        let nf = self.m.nf;
        let f = &mut self.force;
        f.fill(0.0);
        for b in &self.m.bodies {
            let (rho, gam) = Self::mean_geometry(rails, b.first_wheelset, b.n_wheelsets);
            let (sg, cg) = sin_cos_small(gam);
            let lat = b.mass * (rho * v2 - G * sg);
            let vert = b.mass * G * (1.0 - cg);
            for &(g, w) in &b.lateral {
                if g < nf {
                    f[g] += w * lat;
                }
            }
            for &(g, w) in &b.vertical {
                if g < nf {
                    f[g] += w * vert;
                }
            }
        }
        let st = &self.state;
        if with_velocity {
            // The prescribed part of the friction forces goes to the wheel loads (in
            // `prescribed_loads`); here only the free part.
            friction::add_at_state(
                &self.m.friction,
                nf,
                st,
                &mut self.friction_scratch,
                Some(f),
                None,
            );
        }
        for (w, r) in rails.iter().enumerate() {
            let i = self.m.ws_base + 2 * w;
            // Contact at the last state, shifted linearly to the new rail position.
            let dz = r.z - st.rail_z[w];
            let (c, k) = (&self.m.c_nom, &self.m.k_nom);
            let q = [st.u[i] + dz, st.u[i + 1]];
            f[i] += st.fz[w] + k[0] * q[0] + k[1] * q[1];
            f[i + 1] += st.my[w] + k[2] * q[0] + k[3] * q[1];
            if with_velocity {
                let qd = [st.v[i] + r.vz - st.rail_vz[w], st.v[i + 1]];
                f[i] += c[0] * qd[0] + c[1] * qd[1];
                f[i + 1] += c[2] * qd[0] + c[3] * qd[1];
            }
        }
        // Prescribed wheelset motion through the suspension.
        let mut up = std::mem::take(&mut self.fp);
        for (w, r) in rails.iter().enumerate() {
            up[2 * w] = r.y;
            up[2 * w + 1] = r.roll;
        }
        self.m.k_fp.sub_from(&up, f);
        if with_velocity {
            for (w, r) in rails.iter().enumerate() {
                up[2 * w] = r.vy;
                up[2 * w + 1] = r.vroll;
            }
            self.m.c_fp.sub_from(&up, f);
        }
        self.fp = up;
    }

    /// Generalised forces of the suspension, friction, prescribed inertia and cant on the
    /// prescribed coordinates, as loads the rails must carry, into `self.fp`:
    /// fp = M_pp a_p − (suspension + friction + cant forces on the prescribed bodies).
    fn prescribed_loads(&mut self, rails: &[RailInput], ap: Option<&[f64]>) {
        let st = &self.state;
        let nf = self.m.nf;
        let fp = &mut self.fp;
        fp.fill(0.0);
        friction::add_at_state(
            &self.m.friction,
            nf,
            st,
            &mut self.friction_scratch,
            None,
            Some(fp),
        );
        for b in &self.m.bodies {
            if b.vertical.iter().all(|&(g, _)| g < nf) {
                continue;
            }
            let (_, gam) = Self::mean_geometry(rails, b.first_wheelset, b.n_wheelsets);
            let vert = b.mass * G * (1.0 - sin_cos_small(gam).1);
            for &(g, w) in &b.vertical {
                if g >= nf {
                    fp[g - nf] += w * vert;
                }
            }
        }
        self.m.k_pf.sub_from(&st.u, fp);
        self.m.k_pp.sub_from(&st.up, fp);
        self.m.c_pf.sub_from(&st.v, fp);
        self.m.c_pp.sub_from(&st.vp, fp);
        // fp holds the forces on the prescribed bodies; the rails carry M_pp a_p − fp.
        for x in fp.iter_mut() {
            *x = -*x;
        }
        if let Some(a) = ap {
            self.m.m_pp.add_to(a, fp);
        }
    }

    /// Contact forces at the current state with rail inputs `rails` and prescribed
    /// accelerations `ap` (per wheelset y, φ); updates `state.fz/my`, `loads`, peaks.
    fn update_contact(&mut self, rails: &[RailInput], ap: Option<&[f64]>) {
        self.prescribed_loads(rails, ap);
        let p = &self.params;
        let st = &mut self.state;
        let fp = &self.fp;
        let r0 = p.wheelset.wheel_radius_m;
        let b = p.wheel.contact_semi_spacing_m;
        let mut peaks = st.peaks;
        for (w, r) in rails.iter().enumerate() {
            let i = self.m.ws_base + 2 * w;
            let fy_total = 2.0 * self.m.p0 + fp[2 * w];
            let fy_diff = (fp[2 * w + 1] + r0 * st.fz[w]) / b;
            let kin = WheelsetKinematics {
                y: st.u[i] - r.z,
                vy: st.v[i] - r.vz,
                psi: st.u[i + 1],
                vpsi: st.v[i + 1],
                roll: r.roll,
                curvature: r.curvature,
                speed: self.m.speed,
            };
            self.fyt[w] = fy_total;
            self.fyd[w] = fy_diff;
            let cf: ContactForces = self.m.contact.forces(&kin, fy_total, fy_diff);
            st.fz[w] = cf.fz;
            st.my[w] = cf.my;
            st.rail_z[w] = r.z;
            st.rail_vz[w] = r.vz;
            let mut qp: f64 = 0.0;
            let mut unl: f64 = 0.0;
            let mut lost = 0u8;
            for j in 0..2 {
                // Physical loads: a wheel cannot pull on the rail. Where tight contact
                // would need tension the wheel lifts (a loss of contact, reported); its
                // unloading is then 1 and its Q/P undefined (not counted).
                let pj = cf.wheel_fy[j];
                if pj > 0.0 {
                    qp = qp.max(cf.wheel_fz[j].abs() / pj);
                } else {
                    lost |= 1 << j;
                }
                unl = unl.max((self.m.p0 - pj.max(0.0)) / self.m.p0);
            }
            self.loads[w] = WheelsetLoad {
                fy: -(cf.wheel_fy[0] + cf.wheel_fy[1]),
                fz: -cf.fz,
                mx: -b * (cf.wheel_fy[0] - cf.wheel_fy[1]),
                q_over_p: qp,
                unloading: unl,
            };
            self.lost[w] = lost;
            peaks.derailment_coefficient = peaks.derailment_coefficient.max(qp);
            peaks.wheel_unloading = peaks.wheel_unloading.max(unl);
            peaks.wheelset_lateral_force_n = peaks.wheelset_lateral_force_n.max(cf.fz.abs());
            peaks.contact_loss_steps += lost.count_ones() as f64;
        }
        st.peaks = peaks;
    }

    /// After [`Vehicle::equilibrate`] on moving rails: give the wheelsets the rails' rates
    /// (prescribed vertical and roll rates, lateral velocity), so that integration started
    /// from here on irregular track does not begin with a creep or inertia kick.
    pub fn adopt_rail_velocities(&mut self, rails: &[RailInput]) {
        let base = self.m.ws_base;
        let st = &mut self.state;
        for (w, r) in rails.iter().enumerate() {
            st.vp[2 * w] = r.vy;
            st.vp[2 * w + 1] = r.vroll;
            st.v[base + 2 * w] = r.vz;
            st.rail_vz[w] = r.vz;
        }
    }

    /// Advance one step `h` to the rail inputs `rails` (values at the end of the step).
    pub fn step(&mut self, rails: &[RailInput]) {
        let h = self.m.h;
        self.assemble_force(rails, true);
        let st = &mut self.state;
        for i in 0..self.m.nf {
            self.vstar[i] = st.v[i] + 0.5 * h * st.a[i];
            self.ustar[i] = st.u[i] + h * st.v[i] + 0.25 * h * h * st.a[i];
        }
        let mut x = [0.0f64; 3 * 64];
        let mut acc = [0.0f64; 64];
        for b in &self.m.blocks {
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
        for i in 0..self.m.nf {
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
        self.update_contact(rails, Some(&ap[..2 * self.m.nw]));
    }
}

#[cfg(test)]
mod tests;
