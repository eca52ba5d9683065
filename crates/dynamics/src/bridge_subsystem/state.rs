//! The state of the track–bridge subsystem: the modal state an in-process coupling
//! iteration rolls back (time, modal coordinates, monitors and their filters), and the
//! FMU state bytes (`save_state` / `restore_state`): that modal state, then the inputs
//! and outputs, the outputs and monitors of the previous point and the step since.

use super::{BridgeSubsystem, TAG, VERSION};
use curvebridge_cosim::state::{StateReader, StateWriter, get_f64s};
use curvebridge_cosim::{Result, SubsystemError};

impl BridgeSubsystem {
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

    /// Number of values of the dynamic state as saved (`write_state`).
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

    /// Restore the dynamic state from its saved values (`write_state`'s block, its
    /// length checked), part by part straight from the bytes.
    fn restore_values(&mut self, bytes: &[u8]) {
        self.t = f64::from_le_bytes(bytes[..8].try_into().expect("8 bytes"));
        let mut at = 8;
        for v in [
            &mut self.q[..],
            &mut self.qd,
            &mut self.qdd,
            &mut self.mon,
            &mut self.mon_peak,
            bytemuck::cast_slice_mut(&mut self.mon_filter),
            &mut self.inputs,
            &mut self.outputs,
            &mut self.prev_outputs,
            &mut self.prev_mon,
        ] {
            get_f64s(&bytes[at..], v);
            at += 8 * v.len();
        }
        self.prev_h = f64::from_le_bytes(bytes[at..at + 8].try_into().expect("8 bytes"));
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
            .u64(self.irr_seed)
            .i32(self.modal.min_modes as i32)
            .str(&self.bridge_id);
    }

    /// Restore a [`BridgeSubsystem::write_state`] of a subsystem with the same parameters.
    pub(super) fn read_state(&mut self, bytes: &[u8]) -> Result<()> {
        let mut r = StateReader::new(bytes, TAG, VERSION)?;
        let built = r.bool()?;
        let (at, n) = r.f64s_place()?;
        self.read_rest(&mut r, built, n)?;
        self.restore_values(&bytes[at..at + 8 * n]);
        Ok(())
    }

    /// Check the rest of [`BridgeSubsystem::read_state`] once the place of the `n` saved
    /// values is known.
    fn read_rest(&mut self, r: &mut StateReader, built: bool, n: usize) -> Result<()> {
        let params = (r.f64()?, r.f64()?, r.f64()?, r.f64()?, r.f64()?);
        let ints = (r.i32()?, r.u64()?, r.i32()?);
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
        if self.snapshot_len() != n {
            return Err(SubsystemError::State(format!(
                "state holds {n} values, model has {}",
                self.snapshot_len()
            )));
        }
        Ok(())
    }
}
