//! The FMU state of the train subsystem as plain bytes: the vehicle states, then
//! parameters, times, phases, the rail inputs and wheel loads, and the loads and peaks of
//! the previous communication point (output derivatives).
//!
//! Only the vehicles inside the dynamic window change in a step, so a state is written
//! and read back by vehicle: every vehicle state carries a *stamp*, a number unique in the
//! process to that content (a new one whenever the vehicle is equilibrated, stepped or
//! rebuilt), and the state bytes hold each vehicle's stamp next to its block, with the
//! process's epoch. [`TrainSubsystem::rewrite_state`] over an earlier state rewrites only
//! the blocks whose stamp changed; [`TrainSubsystem::read_state`] skips a vehicle whose
//! stamp equals the block's (it holds that content already). A state from another process
//! (another epoch) is read whole. Either way the bytes are a complete state: serialised,
//! restored anywhere, they give the same model as a fresh `save_state`.

use std::sync::OnceLock;
use std::sync::atomic::{AtomicU64, Ordering};

use super::{Phase, TAG, TrainSubsystem, VERSION};
use crate::vehicle::{RailInput, WheelsetLoad};
use curvebridge_cosim::state::{StateReader, StateWriter, put_f64s};
use curvebridge_cosim::{Result, SubsystemError};

static NEXT_STAMP: AtomicU64 = AtomicU64::new(1);

/// A stamp no vehicle state of this process had before.
pub(super) fn fresh_stamp() -> u64 {
    NEXT_STAMP.fetch_add(1, Ordering::Relaxed)
}

/// This process's epoch: stamps are compared only between states of the same epoch.
fn epoch() -> u64 {
    static EPOCH: OnceLock<u64> = OnceLock::new();
    *EPOCH.get_or_init(|| {
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos() as u64);
        // Never 0, and different for processes started in the same nanosecond.
        (nanos ^ (u64::from(std::process::id()) << 40)).max(1)
    })
}

/// Bytes before the first vehicle block: tag, version, epoch, vehicle count.
const HEAD: usize = 8 + 8 + 8;

impl TrainSubsystem {
    /// The whole state as bytes (`save_state`).
    pub(super) fn write_state(&self, out: &mut Vec<u8>) {
        let mut w = StateWriter::new(out, TAG, VERSION);
        w.u64(epoch()).u64(self.vehicles.len() as u64);
        let mut flat = Vec::new();
        for (v, &stamp) in self.vehicles.iter().zip(&self.stamps) {
            flat.clear();
            v.state.flatten(&mut flat);
            w.u64(stamp).f64s(&flat);
        }
        self.write_tail(out);
    }

    /// Make `out` the current state, rewriting only the vehicle blocks whose stamp
    /// changed when `out` is a state of this process with the same vehicles (module doc).
    pub(super) fn rewrite_state(&self, out: &mut Vec<u8>) {
        let Some(blocks) = self.vehicle_blocks(out) else {
            out.clear();
            return self.write_state(out);
        };
        let mut flat = Vec::new();
        for ((v, &stamp), (at, held)) in self.vehicles.iter().zip(&self.stamps).zip(blocks) {
            if held != stamp {
                flat.clear();
                v.state.flatten(&mut flat);
                out[at..at + 8].copy_from_slice(&stamp.to_le_bytes());
                put_f64s(&mut out[at + 16..], &flat);
            }
        }
        let end = self.vehicles_end();
        out.truncate(end);
        self.write_tail(out);
    }

    /// Offset of every vehicle block in `bytes` and the stamp it holds, when `bytes` is a
    /// state of this process (epoch) whose blocks have this train's lengths; else `None`.
    fn vehicle_blocks(&self, bytes: &[u8]) -> Option<Vec<(usize, u64)>> {
        let mut r = StateReader::new(bytes, TAG, VERSION).ok()?;
        if r.u64().ok()? != epoch() || r.u64().ok()? != self.vehicles.len() as u64 {
            return None;
        }
        let mut out = Vec::with_capacity(self.vehicles.len());
        for v in &self.vehicles {
            let at = r.pos();
            let stamp = r.u64().ok()?;
            let n = r.u64().ok()? as usize;
            if n != v.state.flat_len() {
                return None;
            }
            r.skip(8 * n).ok()?;
            out.push((at, stamp));
        }
        Some(out)
    }

    /// `bytes`, a state of this train, with the epoch and the stamps zeroed: the physical
    /// state, for comparing states of different runs bit by bit.
    #[cfg(test)]
    pub(super) fn without_stamps(&self, bytes: &[u8]) -> Vec<u8> {
        let mut out = bytes.to_vec();
        out[8..16].fill(0);
        let mut at = HEAD;
        for v in &self.vehicles {
            out[at..at + 8].fill(0);
            at += 16 + 8 * v.state.flat_len();
        }
        out
    }

    /// Where the vehicle blocks end in a state of this train.
    fn vehicles_end(&self) -> usize {
        HEAD + self
            .vehicles
            .iter()
            .map(|v| 16 + 8 * v.state.flat_len())
            .sum::<usize>()
    }

    /// Everything after the vehicle blocks.
    fn write_tail(&self, out: &mut Vec<u8>) {
        let mut w = StateWriter::append(out);
        w.f64(self.speed.kmh())
            .f64(self.start_s)
            .f64(self.dyn_from)
            .f64(self.dyn_to)
            .f64(self.t0)
            .f64(self.t)
            .f64(self.h);
        w.bool(!self.vehicles.is_empty()).bool(self.equilibrated);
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
        let prev: &[f64] = bytemuck::cast_slice(&self.prev_loads);
        w.f64s(&io)
            .f64s_parts(&[prev, &self.prev_peaks, &[self.prev_h]]);
    }

    /// Restore a [`TrainSubsystem::write_state`] of a train initialised alike; vehicles
    /// already holding their block's content (same stamp) are not touched.
    pub(super) fn read_state(&mut self, bytes: &[u8]) -> Result<()> {
        let mut r = StateReader::new(bytes, TAG, VERSION)?;
        let same_epoch = r.u64()? == epoch();
        let n_vehicles = r.u64()? as usize;
        // Validate everything before changing anything: first the vehicle blocks' places.
        let mut blocks = std::mem::take(&mut self.restore_blocks);
        blocks.clear();
        for _ in 0..n_vehicles.min(bytes.len() / 16) {
            let stamp = r.u64()?;
            let n = r.u64()? as usize;
            let at = r.pos();
            r.skip(n.checked_mul(8).ok_or_else(|| truncated(at))?)?;
            blocks.push((stamp, at, n));
        }
        let result = self.read_tail(&mut r, bytes, &blocks, n_vehicles, same_epoch);
        self.restore_blocks = blocks;
        result
    }

    fn read_tail(
        &mut self,
        r: &mut StateReader,
        bytes: &[u8],
        blocks: &[(u64, usize, usize)],
        n_vehicles: usize,
        same_epoch: bool,
    ) -> Result<()> {
        let (speed, start) = (r.f64()?, r.f64()?);
        let (dyn_from, dyn_to) = (r.f64()?, r.f64()?);
        let (t0, t, h) = (r.f64()?, r.f64()?, r.f64()?);
        let (built, eq) = (r.bool()?, r.bool()?);
        let phases = r.f64s()?;
        let mut io = std::mem::take(&mut self.restore_io);
        let read = r.f64s_into_vec(&mut io);
        let prev = r.f64s();
        let checked = read.and_then(|()| {
            let prev = prev?;
            r.finish()?;
            self.check_state(built, speed, &io, &prev, &phases, blocks, n_vehicles)?;
            Ok(prev)
        });
        let prev = match checked {
            Ok(p) => p,
            Err(e) => {
                self.restore_io = io;
                return Err(e);
            }
        };
        if built && h != self.h {
            self.build(h)?;
        }
        self.phase = phases
            .iter()
            .map(|&x| Phase::from_code(x).expect("checked"))
            .collect();
        self.dyn_from = dyn_from;
        self.dyn_to = dyn_to;
        self.start_s = start;
        self.t0 = t0;
        self.t = t;
        self.equilibrated = eq;
        let mut flat = std::mem::take(&mut self.restore_flat);
        for ((v, stamp), &(held, at, n)) in
            self.vehicles.iter_mut().zip(&mut self.stamps).zip(blocks)
        {
            if same_epoch && held == *stamp {
                continue;
            }
            flat.clear();
            flat.extend(
                bytes[at..at + 8 * n]
                    .chunks_exact(8)
                    .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))),
            );
            v.state.unflatten(&flat);
            *stamp = if same_epoch { held } else { fresh_stamp() };
        }
        self.restore_flat = flat;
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
        self.restore_io = io;
        for (p, x) in self.prev_loads.iter_mut().zip(prev.chunks_exact(3)) {
            p.copy_from_slice(x);
        }
        let n = 3 * self.prev_loads.len();
        self.prev_peaks.copy_from_slice(&prev[n..n + 5]);
        self.prev_h = prev[n + 5];
        // Vehicle-internal load caches follow from the state at the next step.
        Ok(())
    }

    /// Refuse a state of another consist, of other parameters or with bad phases.
    #[allow(clippy::too_many_arguments)]
    fn check_state(
        &self,
        built: bool,
        speed: f64,
        io: &[f64],
        prev: &[f64],
        phases: &[f64],
        blocks: &[(u64, usize, usize)],
        n_vehicles: usize,
    ) -> Result<()> {
        if io.len() != 13 * self.rails.len() || prev.len() != 3 * self.rails.len() + 6 {
            return Err(SubsystemError::State("state is for another consist".into()));
        }
        if built && (self.vehicles.is_empty() || speed != self.speed.kmh()) {
            return Err(SubsystemError::State(
                "initialise with the same parameters before restoring".into(),
            ));
        }
        if phases.iter().any(|&x| Phase::from_code(x).is_none()) {
            return Err(SubsystemError::State("bad vehicle phase".into()));
        }
        if built
            && (n_vehicles != self.vehicles.len()
                || blocks.len() != n_vehicles
                || phases.len() != n_vehicles)
        {
            return Err(SubsystemError::State(format!(
                "state holds {n_vehicles} vehicles, model has {}",
                self.vehicles.len()
            )));
        }
        if let Some((v, &(_, _, n))) = self
            .vehicles
            .iter()
            .zip(blocks)
            .find(|(v, b)| v.state.flat_len() != b.2)
        {
            return Err(SubsystemError::State(format!(
                "state holds {n} values of a vehicle, model has {}",
                v.state.flat_len()
            )));
        }
        Ok(())
    }
}

fn truncated(at: usize) -> SubsystemError {
    SubsystemError::State(format!("state truncated at byte {at}"))
}
