//! The train subsystem: the vehicles of a consist with tight wheel–rail contact, driven by
//! the rail motion and track geometry under every wheelset (so it needs no route).
//!
//! Variables (`curvebridge_cosim::Subsystem`), j = wheelset 0-based from the front:
//! parameters `speed_kmh`, `start_chainage_m` (chainage of wheelset 0 at the start time);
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

use crate::bridge_subsystem::{WHEELSET_INPUTS, WHEELSET_OUTPUTS};
use crate::vehicle::{Consist, RailInput, SafetyPeaks, Vehicle, VehicleState, WheelsetLoad};
use curvebridge_cosim::state::{StateReader, StateWriter};
use curvebridge_cosim::{
    Causality, Result, Start, Subsystem, SubsystemError, Variability, Variable, check_len,
};

const TAG: [u8; 4] = *b"CBTR";
const VERSION: u32 = 1;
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
    Input(usize, usize),
    Output(usize, usize),
    Peak(usize),
}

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
    t0: f64,
    t: f64,
    vehicles: Vec<Vehicle>,
    checkpoint: Vec<VehicleState>,
    equilibrated: bool,
    rails: Vec<RailInput>,
    loads: Vec<WheelsetLoad>,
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
        let units_in = ["m", "m", "rad", "m/s", "m/s", "rad/s", "1/m", "rad"];
        let units_out = ["m", "N", "N", "N.m"];
        let mut vr = 2u32;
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
        TrainSubsystem {
            consist,
            vars,
            roles,
            offsets,
            first_ws,
            speed_kmh: 60.0,
            start_s: 0.0,
            t0: 0.0,
            t: 0.0,
            vehicles: Vec::new(),
            checkpoint: Vec::new(),
            equilibrated: false,
            rails: vec![RailInput::default(); n],
            loads: vec![WheelsetLoad::default(); n],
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

    fn step_vehicle(&mut self, i: usize) {
        let f = self.first_ws[i];
        let veh = &mut self.vehicles[i];
        let n = veh.n_wheelsets();
        veh.step(&self.rails[f..f + n]);
        self.loads[f..f + n].copy_from_slice(veh.loads());
    }

    /// In-process coupling iteration: restore vehicle `i` to its state at the start of the
    /// current step and step it again with the current inputs (same code as `do_step`).
    pub fn restep_vehicle(&mut self, i: usize) {
        self.vehicles[i].state.clone_from(&self.checkpoint[i]);
        self.step_vehicle(i);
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
        for (&r, &x) in vr.iter().zip(values) {
            let role = *self
                .roles
                .get(r as usize)
                .ok_or(SubsystemError::UnknownValueReference(r))?;
            curvebridge_cosim::check_finite(&self.vars[r as usize].name, x)?;
            match role {
                Role::Speed | Role::Start if !self.vehicles.is_empty() => {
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
                Role::Input(j, k) => {
                    let r = &mut self.rails[j];
                    match k {
                        0 => r.y = x,
                        1 => r.z = x,
                        2 => r.roll = x,
                        3 => r.vy = x,
                        4 => r.vz = x,
                        5 => r.vroll = x,
                        6 => r.curvature = x,
                        _ => r.cant = x,
                    }
                }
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
        let peaks = self.safety_peaks();
        for (&r, o) in vr.iter().zip(values.iter_mut()) {
            let role = *self
                .roles
                .get(r as usize)
                .ok_or(SubsystemError::UnknownValueReference(r))?;
            *o = match role {
                Role::Speed => self.speed_kmh,
                Role::Start => self.start_s,
                Role::Input(j, k) => {
                    let r = &self.rails[j];
                    [r.y, r.z, r.roll, r.vy, r.vz, r.vroll, r.curvature, r.cant][k]
                }
                Role::Output(j, 0) => self.chainage(j, self.t),
                Role::Output(j, k) => {
                    let l = &self.loads[j];
                    [0.0, l.fy, l.fz, l.mx][k]
                }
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
        self.build(self.h)?;
        self.equilibrate()?;
        self.equilibrated = false;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        if self.vehicles.is_empty() {
            return Err(SubsystemError::Step {
                t,
                reason: "not initialised".into(),
            });
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(SubsystemError::Step {
                t,
                reason: format!("step size {h}"),
            });
        }
        if h != self.h {
            self.build(h)?;
        }
        if !self.equilibrated {
            self.equilibrate()?;
            self.equilibrated = true;
        }
        for (c, v) in self.checkpoint.iter_mut().zip(&self.vehicles) {
            c.clone_from(&v.state);
        }
        for i in 0..self.vehicles.len() {
            self.step_vehicle(i);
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
            .f64(self.t0)
            .f64(self.t)
            .f64(self.h);
        w.bool(!self.vehicles.is_empty()).bool(self.equilibrated);
        let mut flat = Vec::new();
        for v in &self.vehicles {
            v.state.flatten(&mut flat);
        }
        w.f64s(&flat);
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
        let (speed, start, t0, t, h) = (r.f64()?, r.f64()?, r.f64()?, r.f64()?, r.f64()?);
        let (built, eq) = (r.bool()?, r.bool()?);
        let flat = r.f64s()?;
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
        if built && h != self.h {
            self.build(h)?;
        }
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
        t.set_real(&[1], &[12.0]).unwrap();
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
            t.set_rail(
                j,
                RailInput {
                    y: o[0],
                    z: o[1],
                    roll: o[2],
                    vy: o[3],
                    vz: o[4],
                    vroll: o[5],
                    curvature: o[6],
                    cant: o[7],
                },
            );
        }
        t.do_step(k as f64 * h, h).unwrap();
    }

    #[test]
    fn save_restore_and_redo_is_bit_identical_for_both_subsystems() {
        let (mut t, mut b) = pair();
        let h = 1e-3;
        for k in 0..1500 {
            exchange(&mut t, &mut b, h, k);
        }
        let (mut st, mut sb) = (Vec::new(), Vec::new());
        t.save_state(&mut st).unwrap();
        b.save_state(&mut sb).unwrap();
        let mut first = Vec::new();
        for k in 1500..1800 {
            exchange(&mut t, &mut b, h, k);
        }
        t.save_state(&mut first).unwrap();
        b.save_state(&mut first).unwrap();
        t.restore_state(&st).unwrap();
        b.restore_state(&sb).unwrap();
        for k in 1500..1800 {
            exchange(&mut t, &mut b, h, k);
        }
        let mut second = Vec::new();
        t.save_state(&mut second).unwrap();
        b.save_state(&mut second).unwrap();
        assert_eq!(first, second);
        // Restoring into a fresh, initialised pair works too.
        let (mut t2, mut b2) = pair();
        t2.restore_state(&st).unwrap();
        b2.restore_state(&sb).unwrap();
        for k in 1500..1800 {
            exchange(&mut t2, &mut b2, h, k);
        }
        let mut third = Vec::new();
        t2.save_state(&mut third).unwrap();
        b2.save_state(&mut third).unwrap();
        assert_eq!(first, third);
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
