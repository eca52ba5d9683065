//! The train subsystem: the vehicles of a consist with tight wheel–rail contact, driven by
//! the rail motion and track geometry under every wheelset (so it needs no route).
//!
//! Variables (`curvebridge_cosim::Subsystem`), j = wheelset 0-based from the front:
//! parameters `speed_kmh`, `start_chainage_m` (chainage of wheelset 0 at the start time),
//! `dynamic_from_m`, `dynamic_to_m` (the dynamic window, below);
//! inputs `wheelset[j].rail_y`, `.rail_z`, `.rail_roll`, `.rail_vy`, `.rail_vz`,
//! `.rail_vroll`, `.curvature`, `.cant` (same names as the bridge's outputs); outputs
//! `wheelset[j].s` (m), `.Fy`, `.Fz` (N), `.Mx` (N·m): loads of the wheelset on the rails
//! in the moving track frame (Fy ≈ −axle load), and the running peaks over the train
//! `train.derailment_coefficient_peak`, `train.wheel_unloading_peak`,
//! `train.wheelset_lateral_force_peak`, `train.carbody_lateral_acc_peak`,
//! `train.carbody_vertical_acc_peak`.
//!
//! The vehicles start from their static / steady-curving equilibrium on the rails present
//! at the first step. Outputs have no direct feedthrough (they change in `do_step`).
//!
//! Dynamic window: a vehicle is integrated only while its leading wheelset has reached
//! `dynamic_from_m` and its trailing wheelset has not passed `dynamic_to_m`. Before, it
//! rests in the equilibrium of the first step and reports those loads; when its leading
//! wheelset reaches `dynamic_from_m` it is put in steady-curving equilibrium on the rails
//! there, its wheelsets moving with the rails (no start-up kick), and integrated from then
//! on; after its trailing wheelset passes `dynamic_to_m` it is frozen (state, loads and
//! running peaks keep their last values). The defaults (∓1e9 m) integrate every vehicle
//! all the time. `simulate` sets the window to [bridge start − approach, bridge end], so
//! every vehicle, not only the first, runs the same approach onto the bridge and no time
//! is spent on vehicles that can no longer load it.

use crate::bridge_subsystem::{WHEELSET_INPUTS, WHEELSET_OUTPUTS};
use crate::vehicle::{Consist, RailInput, SafetyPeaks, Vehicle, VehicleState, WheelsetLoad};
use curvebridge_cosim::state::{StateReader, StateWriter};
use curvebridge_cosim::{
    Causality, Result, Start, Subsystem, SubsystemError, VarBlockExt, Variability, Variable,
    VrBlock, all_finite, check_len,
};

const TAG: [u8; 4] = *b"CBTR";
const VERSION: u32 = 2;
const PEAK_NAMES: [(&str, &str); 5] = [
    ("train.derailment_coefficient_peak", "1"),
    ("train.wheel_unloading_peak", "1"),
    ("train.wheelset_lateral_force_peak", "N"),
    ("train.carbody_lateral_acc_peak", "m/s2"),
    ("train.carbody_vertical_acc_peak", "m/s2"),
];

#[derive(Debug, Clone, Copy, PartialEq)]
enum Role {
    Speed,
    Start,
    DynamicFrom,
    DynamicTo,
    Input(usize, usize),
    Output(usize, usize),
    Peak(usize),
}

/// Where a vehicle is relative to the dynamic window (module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// Before the window: resting in the first step's equilibrium.
    Waiting,
    /// In the window: integrated.
    Dynamic,
    /// Past the window: frozen.
    Done,
}

impl Phase {
    fn code(self) -> f64 {
        match self {
            Phase::Waiting => 0.0,
            Phase::Dynamic => 1.0,
            Phase::Done => 2.0,
        }
    }
    fn from_code(x: f64) -> Option<Phase> {
        [Phase::Waiting, Phase::Dynamic, Phase::Done]
            .into_iter()
            .find(|p| p.code() == x)
    }
}

/// Default bounds of the dynamic window (m): effectively unbounded.
pub const DYNAMIC_WINDOW_DEFAULT_M: (f64, f64) = (-1.0e9, 1.0e9);

/// Train subsystem. See the module doc for its variables.
#[derive(Debug, Clone)]
pub struct TrainSubsystem {
    consist: Consist,
    vars: Vec<Variable>,
    roles: Vec<Role>,
    /// Wheelset distance behind wheelset 0 (m).
    offsets: Vec<f64>,
    /// First wheelset of each vehicle.
    first_ws: Vec<usize>,
    speed_kmh: f64,
    start_s: f64,
    dyn_from: f64,
    dyn_to: f64,
    t0: f64,
    t: f64,
    /// End time of the step in progress.
    t_end: f64,
    vehicles: Vec<Vehicle>,
    checkpoint: Vec<VehicleState>,
    phase: Vec<Phase>,
    checkpoint_phase: Vec<Phase>,
    equilibrated: bool,
    rails: Vec<RailInput>,
    loads: Vec<WheelsetLoad>,
    /// Value references of `rails` (as flat `f64`s) and of the wheelset outputs (s, Fy,
    /// Fz, Mx per wheelset).
    input_block: VrBlock,
    output_block: VrBlock,
    h: f64,
}

impl TrainSubsystem {
    /// A train of `consist`, wheelsets numbered from the front.
    pub fn new(consist: Consist) -> Self {
        let d = consist.wheelset_distances_m();
        let offsets: Vec<f64> = d.iter().map(|x| x - d[0]).collect();
        let mut first_ws = Vec::new();
        let mut k = 0;
        for v in &consist.vehicles {
            first_ws.push(k);
            k += v.n_wheelsets();
        }
        let n = offsets.len();
        let mut vars = Vec::new();
        let mut roles = Vec::new();
        let mut p = Variable::real("speed_kmh", 0, Causality::Parameter)
            .with_unit("km/h")
            .with_start(Start::Real(60.0))
            .with_description("train speed");
        p.variability = Variability::Fixed;
        vars.push(p);
        roles.push(Role::Speed);
        let p = Variable::real("start_chainage_m", 1, Causality::Parameter)
            .with_unit("m")
            .with_start(Start::Real(0.0))
            .with_description("chainage of wheelset 0 at the start time");
        vars.push(p);
        roles.push(Role::Start);
        for (name, vr, role, x, what) in [
            (
                "dynamic_from_m",
                2,
                Role::DynamicFrom,
                DYNAMIC_WINDOW_DEFAULT_M.0,
                "a vehicle is integrated once its leading wheelset has reached this chainage",
            ),
            (
                "dynamic_to_m",
                3,
                Role::DynamicTo,
                DYNAMIC_WINDOW_DEFAULT_M.1,
                "a vehicle is frozen once its trailing wheelset has passed this chainage",
            ),
        ] {
            let mut p = Variable::real(name, vr, Causality::Parameter)
                .with_unit("m")
                .with_start(Start::Real(x))
                .with_description(what);
            p.variability = Variability::Fixed;
            vars.push(p);
            roles.push(role);
        }
        let units_in = ["m", "m", "rad", "m/s", "m/s", "rad/s", "1/m", "rad"];
        let units_out = ["m", "N", "N", "N.m"];
        let mut vr = 4u32;
        for j in 0..n {
            for (k, (name, u)) in WHEELSET_OUTPUTS.iter().zip(units_in).enumerate() {
                vars.push(
                    Variable::real(format!("wheelset[{j}].{name}"), vr, Causality::Input)
                        .with_unit(u)
                        .with_description("rail under the wheelset / track geometry"),
                );
                roles.push(Role::Input(j, k));
                vr += 1;
            }
        }
        for j in 0..n {
            for (k, (name, u)) in WHEELSET_INPUTS.iter().zip(units_out).enumerate() {
                vars.push(
                    Variable::real(format!("wheelset[{j}].{name}"), vr, Causality::Output)
                        .with_unit(u)
                        .with_description(if k == 0 {
                            "chainage of the wheelset"
                        } else {
                            "load of the wheelset on the rails, moving track frame"
                        }),
                );
                roles.push(Role::Output(j, k));
                vr += 1;
            }
        }
        for (i, (name, u)) in PEAK_NAMES.iter().enumerate() {
            vars.push(
                Variable::real(*name, vr, Causality::Output)
                    .with_unit(u)
                    .with_description("running maximum over the train"),
            );
            roles.push(Role::Peak(i));
            vr += 1;
        }
        let first = |names: &[&str]| format!("wheelset[0].{}", names[0]);
        let (fi, fo) = (first(&WHEELSET_OUTPUTS), first(&WHEELSET_INPUTS));
        let input_block = vars.block_of(|v| v.name == fi, WHEELSET_OUTPUTS.len() * n);
        let output_block = vars.block_of(|v| v.name == fo, WHEELSET_INPUTS.len() * n);
        TrainSubsystem {
            consist,
            vars,
            roles,
            offsets,
            first_ws,
            speed_kmh: 60.0,
            start_s: 0.0,
            dyn_from: DYNAMIC_WINDOW_DEFAULT_M.0,
            dyn_to: DYNAMIC_WINDOW_DEFAULT_M.1,
            t0: 0.0,
            t: 0.0,
            t_end: 0.0,
            vehicles: Vec::new(),
            checkpoint: Vec::new(),
            phase: Vec::new(),
            checkpoint_phase: Vec::new(),
            equilibrated: false,
            rails: vec![RailInput::default(); n],
            loads: vec![WheelsetLoad::default(); n],
            input_block,
            output_block,
            h: 1e-3,
        }
    }

    /// Number of wheelsets.
    pub fn n_wheelsets(&self) -> usize {
        self.offsets.len()
    }

    /// The consist.
    pub fn consist(&self) -> &Consist {
        &self.consist
    }

    /// Distance of every wheelset behind wheelset 0 (m).
    pub fn wheelset_offsets(&self) -> &[f64] {
        &self.offsets
    }

    /// Chainage of wheelset j at time t (m).
    #[inline]
    pub fn chainage(&self, j: usize, t: f64) -> f64 {
        self.start_s + self.speed_kmh / 3.6 * (t - self.t0) - self.offsets[j]
    }

    /// Set the rail input of wheelset j.
    #[inline]
    pub fn set_rail(&mut self, j: usize, r: RailInput) {
        self.rails[j] = r;
    }

    /// Load of wheelset j on the rails.
    #[inline]
    pub fn load(&self, j: usize) -> &WheelsetLoad {
        &self.loads[j]
    }

    /// Static axle load of each wheelset (N).
    pub fn axle_loads(&self) -> Vec<f64> {
        let mut out = Vec::new();
        for v in &self.consist.vehicles {
            let p0 = crate::vehicle::model::static_wheel_load(v);
            out.extend(std::iter::repeat_n(2.0 * p0, v.n_wheelsets()));
        }
        out
    }

    /// Vehicle index of wheelset j.
    pub fn vehicle_of(&self, j: usize) -> usize {
        self.first_ws.partition_point(|&f| f <= j) - 1
    }

    /// Running safety peaks over the train.
    pub fn safety_peaks(&self) -> SafetyPeaks {
        self.vehicles
            .iter()
            .fold(SafetyPeaks::default(), |a, v| a.max(v.state.peaks))
    }

    fn build(&mut self, h: f64) -> Result<()> {
        let v = self.speed_kmh / 3.6;
        let mut vehicles = Vec::with_capacity(self.consist.vehicles.len());
        for (i, p) in self.consist.vehicles.iter().enumerate() {
            let mut veh = Vehicle::new(p, v, h)
                .map_err(|e| SubsystemError::Initialization(format!("vehicle {i}: {e}")))?;
            if let Some(old) = self.vehicles.get(i) {
                veh.state = old.state.clone();
            }
            vehicles.push(veh);
        }
        self.checkpoint = vehicles.iter().map(|v| v.state.clone()).collect();
        if self.phase.len() != vehicles.len() {
            self.phase = vec![Phase::Waiting; vehicles.len()];
        }
        self.checkpoint_phase = self.phase.clone();
        self.vehicles = vehicles;
        self.h = h;
        Ok(())
    }

    fn equilibrate(&mut self) -> Result<()> {
        for (i, veh) in self.vehicles.iter_mut().enumerate() {
            let f = self.first_ws[i];
            let rails = &self.rails[f..f + veh.n_wheelsets()];
            veh.equilibrate(rails)
                .map_err(|e| SubsystemError::Initialization(e.to_string()))?;
            self.loads[f..f + veh.n_wheelsets()].copy_from_slice(veh.loads());
        }
        Ok(())
    }

    /// Advance vehicle `i` to the end of the current step (time `self.t_end`), as its
    /// phase in the dynamic window says.
    fn step_vehicle(&mut self, i: usize) -> Result<()> {
        let f = self.first_ws[i];
        let n = self.vehicles[i].n_wheelsets();
        let t1 = self.t_end;
        let (lead, trail) = (self.chainage(f, t1), self.chainage(f + n - 1, t1));
        let rails = &self.rails[f..f + n];
        let veh = &mut self.vehicles[i];
        match self.phase[i] {
            Phase::Waiting if lead >= self.dyn_from => {
                veh.equilibrate(rails).map_err(|e| SubsystemError::Step {
                    t: self.t,
                    reason: format!("vehicle {i} entering the dynamic window: {e}"),
                })?;
                veh.adopt_rail_velocities(rails);
                self.phase[i] = Phase::Dynamic;
            }
            Phase::Dynamic if trail > self.dyn_to => {
                self.phase[i] = Phase::Done;
            }
            Phase::Dynamic => veh.step(rails),
            Phase::Waiting | Phase::Done => return Ok(()),
        }
        self.loads[f..f + n].copy_from_slice(self.vehicles[i].loads());
        Ok(())
    }

    /// In-process coupling iteration: restore vehicle `i` to its state at the start of the
    /// current step and step it again with the current inputs (same code as `do_step`).
    pub fn restep_vehicle(&mut self, i: usize) -> Result<()> {
        match self.checkpoint_phase[i] {
            Phase::Dynamic => self.vehicles[i].state.clone_from(&self.checkpoint[i]),
            // Entering the window re-equilibrates from scratch: nothing to restore.
            Phase::Waiting => {}
            Phase::Done => return Ok(()),
        }
        self.phase[i] = self.checkpoint_phase[i];
        self.step_vehicle(i)
    }

    /// The rail inputs as one flat array in value-reference order (8 per wheelset, the
    /// field order of [`RailInput`]).
    fn rail_values(&self) -> &[f64] {
        bytemuck::cast_slice(&self.rails)
    }

    fn rail_values_mut(&mut self) -> &mut [f64] {
        bytemuck::cast_slice_mut(&mut self.rails)
    }

    /// Output k of wheelset j: chainage, then the loads Fy, Fz, Mx.
    fn output(&self, j: usize, k: usize) -> f64 {
        let l = &self.loads[j];
        match k {
            0 => self.chainage(j, self.t),
            1 => l.fy,
            2 => l.fz,
            _ => l.mx,
        }
    }

    /// Whether vehicle `i` is integrated in the current step (inside the dynamic window).
    pub fn is_dynamic(&self, i: usize) -> bool {
        self.phase.get(i) == Some(&Phase::Dynamic)
    }

    /// Number of vehicles.
    pub fn n_vehicles(&self) -> usize {
        self.vehicles.len().max(self.consist.vehicles.len())
    }

    /// Wheelsets of vehicle i.
    pub fn vehicle_wheelsets(&self, i: usize) -> std::ops::Range<usize> {
        let f = self.first_ws[i];
        f..f + self.consist.vehicles[i].n_wheelsets()
    }
}

impl Subsystem for TrainSubsystem {
    fn model_name(&self) -> &str {
        "curvebridge_train"
    }

    fn variables(&self) -> &[Variable] {
        &self.vars
    }

    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        check_len("set_real", vr.len(), values.len())?;
        if let Some(o) = self.input_block.offset(vr)
            && all_finite(values)
        {
            self.rail_values_mut()[o..o + vr.len()].copy_from_slice(values);
            return Ok(());
        }
        for (&r, &x) in vr.iter().zip(values) {
            let role = *self
                .roles
                .get(r as usize)
                .ok_or(SubsystemError::UnknownValueReference(r))?;
            curvebridge_cosim::check_finite(&self.vars, r, x)?;
            match role {
                Role::Speed | Role::Start | Role::DynamicFrom | Role::DynamicTo
                    if !self.vehicles.is_empty() =>
                {
                    return Err(SubsystemError::NotSettable {
                        name: self.vars[r as usize].name.clone(),
                        when: "after initialisation".into(),
                    });
                }
                Role::Speed if !(x > 0.0 && x <= 400.0) => {
                    return Err(SubsystemError::InvalidValue {
                        name: "speed_kmh".into(),
                        reason: format!("{x} is not in (0, 400] km/h"),
                    });
                }
                Role::Speed => self.speed_kmh = x,
                Role::Start => self.start_s = x,
                Role::DynamicFrom => self.dyn_from = x,
                Role::DynamicTo => self.dyn_to = x,
                Role::Input(j, k) => self.rail_values_mut()[8 * j + k] = x,
                _ => {
                    return Err(SubsystemError::NotSettable {
                        name: self.vars[r as usize].name.clone(),
                        when: "(it is an output)".into(),
                    });
                }
            }
        }
        Ok(())
    }

    fn get_real(&self, vr: &[u32], values: &mut [f64]) -> Result<()> {
        check_len("get_real", vr.len(), values.len())?;
        if let Some(o) = self.output_block.offset(vr) {
            for (i, out) in (o..).zip(values.iter_mut()) {
                *out = self.output(i / 4, i % 4);
            }
            return Ok(());
        }
        if let Some(o) = self.input_block.offset(vr) {
            values.copy_from_slice(&self.rail_values()[o..o + vr.len()]);
            return Ok(());
        }
        let peaks = self.safety_peaks();
        for (&r, o) in vr.iter().zip(values.iter_mut()) {
            let role = *self
                .roles
                .get(r as usize)
                .ok_or(SubsystemError::UnknownValueReference(r))?;
            *o = match role {
                Role::Speed => self.speed_kmh,
                Role::Start => self.start_s,
                Role::DynamicFrom => self.dyn_from,
                Role::DynamicTo => self.dyn_to,
                Role::Input(j, k) => self.rail_values()[8 * j + k],
                Role::Output(j, k) => self.output(j, k),
                Role::Peak(i) => [
                    peaks.derailment_coefficient,
                    peaks.wheel_unloading,
                    peaks.wheelset_lateral_force_n,
                    peaks.carbody_lateral_acc,
                    peaks.carbody_vertical_acc,
                ][i],
            };
        }
        Ok(())
    }

    fn setup(&mut self, start_time: f64, _stop_time: Option<f64>) -> Result<()> {
        self.t0 = start_time;
        self.t = start_time;
        Ok(())
    }

    fn initialize(&mut self) -> Result<()> {
        self.phase = vec![Phase::Waiting; self.consist.vehicles.len()];
        self.build(self.h)?;
        self.equilibrate()?;
        self.equilibrated = false;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        curvebridge_cosim::check_step(!self.vehicles.is_empty(), t, h)?;
        if h != self.h {
            self.build(h)?;
        }
        if !self.equilibrated {
            self.equilibrate()?;
            self.equilibrated = true;
            // Vehicles already inside the window start from this equilibrium now.
            for i in 0..self.vehicles.len() {
                if self.phase[i] == Phase::Waiting
                    && self.chainage(self.first_ws[i], t) >= self.dyn_from
                {
                    self.phase[i] = Phase::Dynamic;
                }
            }
        }
        // Only an integrated vehicle needs its state kept for `restep_vehicle`.
        for ((c, v), p) in self
            .checkpoint
            .iter_mut()
            .zip(&self.vehicles)
            .zip(&self.phase)
        {
            if *p == Phase::Dynamic {
                c.clone_from(&v.state);
            }
        }
        self.checkpoint_phase.clone_from(&self.phase);
        self.t_end = t + h;
        for i in 0..self.vehicles.len() {
            self.step_vehicle(i)?;
        }
        self.t = t + h;
        if self
            .loads
            .iter()
            .any(|l| !(l.fy.is_finite() && l.fz.is_finite()))
        {
            return Err(SubsystemError::Step {
                t,
                reason: "wheel–rail forces are not finite".into(),
            });
        }
        Ok(())
    }

    fn save_state(&self, out: &mut Vec<u8>) -> Result<()> {
        let mut w = StateWriter::new(out, TAG, VERSION);
        w.f64(self.speed_kmh)
            .f64(self.start_s)
            .f64(self.dyn_from)
            .f64(self.dyn_to)
            .f64(self.t0)
            .f64(self.t)
            .f64(self.h);
        w.bool(!self.vehicles.is_empty()).bool(self.equilibrated);
        let mut flat = Vec::new();
        for v in &self.vehicles {
            v.state.flatten(&mut flat);
        }
        w.f64s(&flat);
        let phases: Vec<f64> = self.phase.iter().map(|p| p.code()).collect();
        w.f64s(&phases);
        let mut io = Vec::with_capacity(13 * self.rails.len());
        for (r, l) in self.rails.iter().zip(&self.loads) {
            io.extend_from_slice(&[
                r.y,
                r.z,
                r.roll,
                r.vy,
                r.vz,
                r.vroll,
                r.curvature,
                r.cant,
                l.fy,
                l.fz,
                l.mx,
                l.q_over_p,
                l.unloading,
            ]);
        }
        w.f64s(&io);
        Ok(())
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        let mut r = StateReader::new(bytes, TAG, VERSION)?;
        let (speed, start) = (r.f64()?, r.f64()?);
        let (dyn_from, dyn_to) = (r.f64()?, r.f64()?);
        let (t0, t, h) = (r.f64()?, r.f64()?, r.f64()?);
        let (built, eq) = (r.bool()?, r.bool()?);
        let flat = r.f64s()?;
        let phases = r.f64s()?;
        let io = r.f64s()?;
        r.finish()?;
        if io.len() != 13 * self.rails.len() {
            return Err(SubsystemError::State("state is for another consist".into()));
        }
        if built && (self.vehicles.is_empty() || speed != self.speed_kmh) {
            return Err(SubsystemError::State(
                "initialise with the same parameters before restoring".into(),
            ));
        }
        let need: usize = self.vehicles.iter().map(|v| v.state.flat_len()).sum();
        if built && need != flat.len() {
            return Err(SubsystemError::State(format!(
                "state holds {} values, model has {need}",
                flat.len()
            )));
        }
        let phase: Option<Vec<Phase>> = phases.iter().map(|&x| Phase::from_code(x)).collect();
        let phase = phase.ok_or_else(|| SubsystemError::State("bad vehicle phase".into()))?;
        if built && phase.len() != self.vehicles.len() {
            return Err(SubsystemError::State(format!(
                "state holds {} vehicle phases, model has {} vehicles",
                phase.len(),
                self.vehicles.len()
            )));
        }
        if built && h != self.h {
            self.build(h)?;
        }
        self.phase = phase;
        self.dyn_from = dyn_from;
        self.dyn_to = dyn_to;
        self.start_s = start;
        self.t0 = t0;
        self.t = t;
        self.equilibrated = eq;
        let mut pos = 0;
        for v in self.vehicles.iter_mut() {
            let n = v.state.flat_len();
            v.state.unflatten(&flat[pos..pos + n]);
            pos += n;
        }
        for (k, (r, l)) in self.rails.iter_mut().zip(self.loads.iter_mut()).enumerate() {
            let x = &io[13 * k..13 * k + 13];
            *r = RailInput {
                y: x[0],
                z: x[1],
                roll: x[2],
                vy: x[3],
                vz: x[4],
                vroll: x[5],
                curvature: x[6],
                cant: x[7],
            };
            *l = WheelsetLoad {
                fy: x[8],
                fz: x[9],
                mx: x[10],
                q_over_p: x[11],
                unloading: x[12],
            };
        }
        // Vehicle-internal load caches follow from the state at the next step.
        Ok(())
    }

    fn reset(&mut self) -> Result<()> {
        *self = TrainSubsystem::new(self.consist.clone());
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bridge_subsystem::{BridgeSubsystem, TrackGeometry};
    use crate::modes::{AnalyticBeam, BridgeModes};
    use crate::vehicle::VehicleParams;

    fn pair() -> (TrainSubsystem, BridgeSubsystem) {
        pair_with_window(DYNAMIC_WINDOW_DEFAULT_M)
    }

    fn pair_with_window(window: (f64, f64)) -> (TrainSubsystem, BridgeSubsystem) {
        let mut c = Consist::single(VehicleParams::embedded("c62-loaded").unwrap());
        c.vehicles
            .push(VehicleParams::embedded("c62-empty").unwrap());
        let mut t = TrainSubsystem::new(c);
        let n = t.n_wheelsets();
        let mut b = BridgeSubsystem::with_modes(
            TrackGeometry::Uniform {
                curvature: 1.0 / 400.0,
                cant: 0.05,
            },
            BridgeModes::analytic(AnalyticBeam::typical(16.0, 2, 10.0)),
            n,
        );
        t.set_real(&[1, 2, 3], &[12.0, window.0, window.1]).unwrap();
        b.set_integer(&[0, 1], &[5, 9]).unwrap();
        t.setup(0.0, None).unwrap();
        b.setup(0.0, Some(3.0)).unwrap();
        t.initialize().unwrap();
        b.initialize().unwrap();
        (t, b)
    }

    fn exchange(t: &mut TrainSubsystem, b: &mut BridgeSubsystem, h: f64, k: usize) {
        let n = t.n_wheelsets();
        for j in 0..n {
            let l = *t.load(j);
            b.set_wheelset(j, t.chainage(j, (k + 1) as f64 * h), l.fy, l.fz, l.mx);
        }
        b.do_step(k as f64 * h, h).unwrap();
        for j in 0..n {
            let o = b.wheelset_outputs(j);
            t.set_rail(j, RailInput::from_outputs(o));
        }
        t.do_step(k as f64 * h, h).unwrap();
    }

    /// Exchange and step steps `ks` (h = 1 ms); then the saved states of the train and
    /// the bridge.
    fn advance_and_save(
        t: &mut TrainSubsystem,
        b: &mut BridgeSubsystem,
        ks: std::ops::Range<usize>,
    ) -> (Vec<u8>, Vec<u8>) {
        for k in ks {
            exchange(t, b, 1e-3, k);
        }
        let (mut st, mut sb) = (Vec::new(), Vec::new());
        t.save_state(&mut st).unwrap();
        b.save_state(&mut sb).unwrap();
        (st, sb)
    }

    /// Restore both subsystems.
    fn restore(t: &mut TrainSubsystem, b: &mut BridgeSubsystem, (st, sb): &(Vec<u8>, Vec<u8>)) {
        t.restore_state(st).unwrap();
        b.restore_state(sb).unwrap();
    }

    #[test]
    fn save_restore_and_redo_is_bit_identical_for_both_subsystems() {
        let (mut t, mut b) = pair();
        let saved = advance_and_save(&mut t, &mut b, 0..1500);
        let first = advance_and_save(&mut t, &mut b, 1500..1800);
        restore(&mut t, &mut b, &saved);
        assert_eq!(first, advance_and_save(&mut t, &mut b, 1500..1800));
        // Restoring into a fresh, initialised pair works too.
        let (mut t2, mut b2) = pair();
        restore(&mut t2, &mut b2, &saved);
        assert_eq!(first, advance_and_save(&mut t2, &mut b2, 1500..1800));
    }

    #[test]
    fn dynamic_window_phases_survive_save_restore_bit_identically() {
        // Vehicle 1 enters the window and vehicle 0 leaves it within steps 1500–1800
        // (lead of vehicle 0 at 37 m at t = 1.5 s, 16.7 m/s); a restore in between redoes
        // both transitions exactly.
        let (mut t, mut b) = pair_with_window((26.0, 30.0));
        let saved = advance_and_save(&mut t, &mut b, 0..1500);
        assert!(t.is_dynamic(0) && !t.is_dynamic(1));
        let first = advance_and_save(&mut t, &mut b, 1500..1800);
        assert!(!t.is_dynamic(0) && t.is_dynamic(1));
        restore(&mut t, &mut b, &saved);
        assert_eq!(first, advance_and_save(&mut t, &mut b, 1500..1800));
        // A vehicle that entered the window starts from equilibrium: its wheel loads sum
        // to its weight reduced by the cant (seed eq. 9–10), within 2 % one step later.
        let n1 = t.vehicle_wheelsets(1);
        let p = &t.consist().vehicles[1];
        let w = p.total_mass_kg() * crate::vehicle::model::G * 0.05f64.cos();
        let fy: f64 = n1.map(|j| t.load(j).fy).sum();
        assert!((fy + w).abs() / w < 0.02, "{fy} vs {w}");
    }

    #[test]
    fn variables_are_consistent_and_bad_inputs_rejected() {
        let (mut t, mut b) = pair();
        let n = t.n_wheelsets();
        // Every train input has a bridge output of the same name and vice versa.
        for v in t
            .variables()
            .iter()
            .filter(|v| v.causality == Causality::Input)
        {
            assert!(
                b.variables()
                    .iter()
                    .any(|w| w.name == v.name && w.causality == Causality::Output),
                "{}",
                v.name
            );
        }
        for v in b
            .variables()
            .iter()
            .filter(|v| v.causality == Causality::Input)
        {
            assert!(
                t.variables()
                    .iter()
                    .any(|w| w.name == v.name && w.causality == Causality::Output),
                "{}",
                v.name
            );
        }
        assert_eq!(
            t.variables()
                .iter()
                .filter(|v| v.causality == Causality::Output)
                .count(),
            4 * n + 5
        );
        let fy = t
            .variables()
            .iter()
            .find(|v| v.name == "wheelset[0].rail_y")
            .unwrap()
            .value_reference;
        assert!(matches!(
            t.set_real(&[fy], &[f64::NAN]),
            Err(SubsystemError::InvalidValue { .. })
        ));
        let s = b
            .variables()
            .iter()
            .find(|v| v.name == "wheelset[0].Fy")
            .unwrap()
            .value_reference;
        assert!(matches!(
            b.set_real(&[s], &[f64::INFINITY]),
            Err(SubsystemError::InvalidValue { .. })
        ));
        assert!(matches!(
            t.set_real(&[0], &[50.0]),
            Err(SubsystemError::NotSettable { .. })
        ));
        assert!(b.restore_state(b"nonsense").is_err());
    }
}
