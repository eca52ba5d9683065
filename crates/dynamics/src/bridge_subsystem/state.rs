//! The state of the track–bridge subsystem: the modal state an in-process coupling
//! iteration rolls back (time, modal coordinates, monitors and their filters), the whole
//! dynamic state as numbers, and the FMU state bytes (`save_state` / `restore_state`).

use super::{BridgeSubsystem, TAG, VERSION};
use curvebridge_cosim::state::{StateReader, StateWriter};
use curvebridge_cosim::{Result, SubsystemError};

impl BridgeSubsystem {
    /// The whole dynamic state as numbers: the modal state of
    /// [`BridgeSubsystem::save_modal_state`], then the inputs and outputs, the outputs and
    /// monitors of the previous point and the step since (what `save_state` stores).
    pub fn snapshot(&self, into: &mut Vec<f64>) {
        self.save_modal_state(into);
        into.extend_from_slice(&self.inputs);
        into.extend_from_slice(&self.outputs);
        into.extend_from_slice(&self.prev_outputs);
        into.extend_from_slice(&self.prev_mon);
        into.push(self.prev_h);
    }

    /// Copy of the modal state alone (time, modal coordinates, monitors and their filters;
    /// not the inputs and outputs): what an in-process coupling iteration rolls back
    /// before it repeats a step with new inputs, `do_step` recomputing every output.
    pub fn save_modal_state(&self, into: &mut Vec<f64>) {
        into.clear();
        into.push(self.t);
        for v in [&self.q, &self.qd, &self.qdd, &self.mon, &self.mon_peak] {
            into.extend_from_slice(v);
        }
        for f in &self.mon_filter {
            into.extend_from_slice(f);
        }
    }

    /// Restore a [`BridgeSubsystem::save_modal_state`]; the number of values read.
    pub fn restore_modal_state(&mut self, from: &[f64]) -> usize {
        self.t = from[0];
        let mut pos = 1;
        for v in [
            &mut self.q,
            &mut self.qd,
            &mut self.qdd,
            &mut self.mon,
            &mut self.mon_peak,
        ] {
            let n = v.len();
            v.copy_from_slice(&from[pos..pos + n]);
            pos += n;
        }
        for f in self.mon_filter.iter_mut() {
            f.copy_from_slice(&from[pos..pos + 4]);
            pos += 4;
        }
        pos
    }

    /// Number of values [`BridgeSubsystem::snapshot`] writes.
    fn snapshot_len(&self) -> usize {
        1 + self.q.len()
            + self.qd.len()
            + self.qdd.len()
            + self.mon.len()
            + self.mon_peak.len()
            + 4 * self.mon_filter.len()
            + self.inputs.len()
            + self.outputs.len()
            + self.prev_outputs.len()
            + self.prev_mon.len()
            + 1
    }

    /// Restore a [`BridgeSubsystem::snapshot`].
    pub fn restore_snapshot(&mut self, from: &[f64]) {
        let mut pos = self.restore_modal_state(from);
        for v in [
            &mut self.inputs,
            &mut self.outputs,
            &mut self.prev_outputs,
            &mut self.prev_mon,
        ] {
            let n = v.len();
            v.copy_from_slice(&from[pos..pos + n]);
            pos += n;
        }
        self.prev_h = from[pos];
    }

    /// The whole state as bytes (`save_state`): the snapshot, then the parameters.
    pub(super) fn write_state(&self, out: &mut Vec<u8>) {
        let mut w = StateWriter::new(out, TAG, VERSION);
        w.bool(self.built.is_some());
        // The snapshot's pieces in its order, without building it.
        let filters: &[f64] = bytemuck::cast_slice(&self.mon_filter);
        w.f64s_parts(&[
            &[self.t],
            &self.q,
            &self.qd,
            &self.qdd,
            &self.mon,
            &self.mon_peak,
            filters,
            &self.inputs,
            &self.outputs,
            &self.prev_outputs,
            &self.prev_mon,
            &[self.prev_h],
        ]);
        w.f64(self.speed.kmh())
            .f64(self.modal.damping_ratio)
            .f64(self.modal.cutoff_hz)
            .f64(self.fade_start_m)
            .f64(self.fade_m);
        w.i32(self.irr_class)
            .i32(self.irr_seed)
            .i32(self.modal.min_modes as i32)
            .str(&self.bridge_id);
    }

    /// Restore a [`BridgeSubsystem::write_state`] of a subsystem with the same parameters.
    pub(super) fn read_state(&mut self, bytes: &[u8]) -> Result<()> {
        let mut r = StateReader::new(bytes, TAG, VERSION)?;
        let built = r.bool()?;
        let mut flat = std::mem::take(&mut self.restore_flat);
        let read = r.f64s_into_vec(&mut flat);
        let result = read.and_then(|()| self.read_rest(&mut r, built, &flat));
        self.restore_flat = flat;
        result
    }

    /// The rest of [`BridgeSubsystem::read_state`] once the snapshot `flat` is read.
    fn read_rest(&mut self, r: &mut StateReader, built: bool, flat: &[f64]) -> Result<()> {
        let params = (r.f64()?, r.f64()?, r.f64()?, r.f64()?, r.f64()?);
        let ints = (r.i32()?, r.i32()?, r.i32()?);
        let id = r.string()?;
        r.finish()?;
        if built && self.built.is_none() {
            return Err(SubsystemError::State(
                "restore of an initialised state into an uninitialised bridge: initialise first"
                    .into(),
            ));
        }
        if (params, ints, id.as_str())
            != (
                (
                    self.speed.kmh(),
                    self.modal.damping_ratio,
                    self.modal.cutoff_hz,
                    self.fade_start_m,
                    self.fade_m,
                ),
                (self.irr_class, self.irr_seed, self.modal.min_modes as i32),
                self.bridge_id.as_str(),
            )
        {
            return Err(SubsystemError::State(
                "state was saved with other parameters".into(),
            ));
        }
        if self.snapshot_len() != flat.len() {
            return Err(SubsystemError::State(format!(
                "state holds {} values, model has {}",
                flat.len(),
                self.snapshot_len()
            )));
        }
        self.restore_snapshot(flat);
        Ok(())
    }
}
