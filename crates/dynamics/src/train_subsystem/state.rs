//! The FMU state of the train subsystem as plain bytes: parameters, times, the vehicle
//! states and phases, the rail inputs and wheel loads, and the loads and peaks of the
//! previous communication point (output derivatives).

use super::{Phase, TAG, TrainSubsystem, VERSION};
use crate::vehicle::{RailInput, WheelsetLoad};
use curvebridge_cosim::state::{StateReader, StateWriter};
use curvebridge_cosim::{Result, SubsystemError};

impl TrainSubsystem {
    /// The whole state as bytes (`save_state`).
    pub(super) fn write_state(&self, out: &mut Vec<u8>) {
        let mut w = StateWriter::new(out, TAG, VERSION);
        w.f64(self.speed.kmh())
            .f64(self.start_s)
            .f64(self.dyn_from)
            .f64(self.dyn_to)
            .f64(self.t0)
            .f64(self.t)
            .f64(self.h);
        w.bool(!self.vehicles.is_empty()).bool(self.equilibrated);
        let need: usize = self.vehicles.iter().map(|v| v.state.flat_len()).sum();
        let mut flat = Vec::with_capacity(need);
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
        let mut prev: Vec<f64> = self.prev_loads.iter().flatten().copied().collect();
        prev.extend_from_slice(&self.prev_peaks);
        prev.push(self.prev_h);
        w.f64s(&prev);
    }

    /// Restore a [`TrainSubsystem::write_state`] of a train initialised alike.
    pub(super) fn read_state(&mut self, bytes: &[u8]) -> Result<()> {
        let mut r = StateReader::new(bytes, TAG, VERSION)?;
        let (speed, start) = (r.f64()?, r.f64()?);
        let (dyn_from, dyn_to) = (r.f64()?, r.f64()?);
        let (t0, t, h) = (r.f64()?, r.f64()?, r.f64()?);
        let (built, eq) = (r.bool()?, r.bool()?);
        let flat = r.f64s()?;
        let phases = r.f64s()?;
        let io = r.f64s()?;
        let prev = r.f64s()?;
        r.finish()?;
        if io.len() != 13 * self.rails.len() || prev.len() != 3 * self.rails.len() + 6 {
            return Err(SubsystemError::State("state is for another consist".into()));
        }
        if built && (self.vehicles.is_empty() || speed != self.speed.kmh()) {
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
        for (p, x) in self.prev_loads.iter_mut().zip(prev.chunks_exact(3)) {
            p.copy_from_slice(x);
        }
        let n = 3 * self.prev_loads.len();
        self.prev_peaks.copy_from_slice(&prev[n..n + 5]);
        self.prev_h = prev[n + 5];
        // Vehicle-internal load caches follow from the state at the next step.
        Ok(())
    }
}
