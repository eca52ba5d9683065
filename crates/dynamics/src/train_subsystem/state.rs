//! The FMU state of the train subsystem as plain bytes: the vehicle states, the
//! shared-approach templates (`approach`), then parameters, times, phases, the rail inputs and wheel loads, and the loads and peaks of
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

use super::approach::Template;
use super::{Phase, TAG, TrainSubsystem, VERSION};
use crate::vehicle::VehicleState;
use curvebridge_cosim::state::{StateReader, StateWriter, get_f64s, put_f64s};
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

/// Write a vehicle state's values at the start of `out` (its block's values, after the
/// length prefix), part by part: no flattened copy first.
fn put_vehicle(out: &mut [u8], v: &VehicleState) {
    let mut at = 0;
    for part in v.parts() {
        put_f64s(&mut out[at..], part);
        at += 8 * part.len();
    }
    put_f64s(&mut out[at..], &v.peak_values());
}

/// Read a vehicle state from its block's values (what [`put_vehicle`] wrote).
fn get_vehicle(bytes: &[u8], v: &mut VehicleState) {
    let mut at = 0;
    for part in v.parts_mut() {
        get_f64s(&bytes[at..], part);
        at += 8 * part.len();
    }
    let mut peaks = [0.0; 6];
    get_f64s(&bytes[at..], &mut peaks);
    v.set_peak_values(&peaks);
}

/// Write a template's values (sample chainages, then its sample states as
/// [`put_vehicle`]) at the start of `out`.
fn put_template(out: &mut [u8], t: &Template) {
    put_f64s(out, &t.at);
    let mut at = 8 * t.at.len();
    for s in &t.states {
        put_vehicle(&mut out[at..], s);
        at += 8 * s.flat_len();
    }
}

/// Read a template from its block's values (what [`put_template`] wrote).
fn get_template(bytes: &[u8], t: &mut Template) {
    get_f64s(bytes, &mut t.at);
    let mut at = 8 * t.at.len();
    for s in &mut t.states {
        get_vehicle(&bytes[at..], s);
        at += 8 * s.flat_len();
    }
}

/// Values of a template's block.
fn template_len(t: &Template) -> usize {
    t.at.len() + t.states.iter().map(VehicleState::flat_len).sum::<usize>()
}

/// Append a stamped block: the stamp, the count `n` of its values, then the values `put`
/// writes (the same bytes as `StateWriter::u64(stamp).f64s(values)`).
fn push_block(out: &mut Vec<u8>, stamp: u64, n: usize, put: impl FnOnce(&mut [u8])) {
    StateWriter::append(out).u64(stamp).u64(n as u64);
    let at = out.len();
    out.resize(at + 8 * n, 0);
    put(&mut out[at..]);
}

/// Rewrite the stamped block of `n` values at `at` with `put` when its stamp is not
/// `stamp` (module doc); the offset after it.
fn rewrite_block(
    out: &mut [u8],
    at: usize,
    stamp: u64,
    n: usize,
    put: impl FnOnce(&mut [u8]),
) -> usize {
    if out[at..at + 8] != stamp.to_le_bytes() {
        out[at..at + 8].copy_from_slice(&stamp.to_le_bytes());
        put(&mut out[at + 16..]);
    }
    at + 16 + 8 * n
}

impl TrainSubsystem {
    /// The whole state as bytes (`save_state`).
    pub(super) fn write_state(&self, out: &mut Vec<u8>) {
        StateWriter::new(out, TAG, VERSION)
            .u64(epoch())
            .u64(self.vehicles.len() as u64);
        for (i, &stamp) in self.stamps.iter().enumerate() {
            let v = self.state_of(i);
            push_block(out, stamp, v.flat_len(), |b| put_vehicle(b, v));
        }
        StateWriter::append(out).u64(self.templates.len() as u64);
        for t in &self.templates {
            push_block(out, t.stamp, template_len(t), |b| put_template(b, t));
        }
        self.write_tail(out);
    }

    /// Make `out` the current state, rewriting only the vehicle blocks whose stamp
    /// changed when `out` is a state of this process with the same vehicles (module doc).
    pub(super) fn rewrite_state(&self, out: &mut Vec<u8>) {
        if !self.same_layout(out) {
            out.clear();
            return self.write_state(out);
        }
        let mut at = HEAD;
        for (i, &stamp) in self.stamps.iter().enumerate() {
            let v = self.state_of(i);
            at = rewrite_block(out, at, stamp, v.flat_len(), |b| put_vehicle(b, v));
        }
        at += 8;
        for t in &self.templates {
            at = rewrite_block(out, at, t.stamp, template_len(t), |b| put_template(b, t));
        }
        out.truncate(at);
        self.write_tail(out);
    }

    /// Whether `bytes` is a state of this process (epoch) whose vehicle blocks have this
    /// train's lengths.
    fn same_layout(&self, bytes: &[u8]) -> bool {
        let check = || -> Result<bool> {
            let mut r = StateReader::new(bytes, TAG, VERSION)?;
            if r.u64()? != epoch() || r.u64()? != self.vehicles.len() as u64 {
                return Ok(false);
            }
            for v in &self.vehicles {
                r.u64()?;
                if r.f64s_place()?.1 != v.state.flat_len() {
                    return Ok(false);
                }
            }
            if r.u64()? != self.templates.len() as u64 {
                return Ok(false);
            }
            for t in &self.templates {
                r.u64()?;
                if r.f64s_place()?.1 != template_len(t) {
                    return Ok(false);
                }
            }
            Ok(true)
        };
        check().unwrap_or(false)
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
        at += 8;
        for t in &self.templates {
            out[at..at + 8].fill(0);
            at += 16 + 8 * template_len(t);
        }
        out
    }

    /// Everything after the vehicle blocks.
    fn write_tail(&self, out: &mut Vec<u8>) {
        let mut w = StateWriter::append(out);
        w.f64(self.speed.kmh())
            .f64(self.start_s)
            .f64(self.dyn_from)
            .f64(self.dyn_to)
            .f64(self.shared_to)
            .f64(self.t0)
            .f64(self.t)
            .f64(self.h);
        w.bool(!self.vehicles.is_empty()).bool(self.equilibrated);
        w.u64(self.phase.len() as u64);
        for p in &self.phase {
            w.f64(p.code());
        }
        w.f64s(self.rail_values());
        w.f64s(bytemuck::cast_slice(&self.loads));
        let prev: &[f64] = bytemuck::cast_slice(&self.prev_loads);
        w.f64s_parts(&[prev, &self.prev_peaks, &[self.prev_h]]);
    }

    /// Restore a [`TrainSubsystem::write_state`] of a train initialised alike; vehicles
    /// already holding their block's content (same stamp) are not touched. Everything is
    /// checked before anything changes.
    pub(super) fn read_state(&mut self, bytes: &[u8]) -> Result<()> {
        let mut r = StateReader::new(bytes, TAG, VERSION)?;
        let same_epoch = r.u64()? == epoch();
        let n_vehicles = r.u64()? as usize;
        let mut blocks = std::mem::take(&mut self.restore_blocks);
        blocks.clear();
        let mut places = || -> Result<Places> {
            for _ in 0..n_vehicles.min(bytes.len() / 16) {
                let stamp = r.u64()?;
                let (at, n) = r.f64s_place()?;
                blocks.push((stamp, at, n));
            }
            let n_templates = r.u64()? as usize;
            for _ in 0..n_templates.min(bytes.len() / 16) {
                let stamp = r.u64()?;
                let (at, n) = r.f64s_place()?;
                blocks.push((stamp, at, n));
            }
            let scalars = [
                r.f64()?,
                r.f64()?,
                r.f64()?,
                r.f64()?,
                r.f64()?,
                r.f64()?,
                r.f64()?,
            ];
            let h = r.f64()?;
            let (built, eq) = (r.bool()?, r.bool()?);
            let p = Places {
                scalars,
                h,
                built,
                eq,
                phases: r.f64s_place()?,
                rails: r.f64s_place()?,
                loads: r.f64s_place()?,
                prev: r.f64s_place()?,
            };
            r.finish()?;
            Ok(p)
        };
        let result = places().and_then(|p| {
            self.check_state(bytes, &p, &blocks, n_vehicles)?;
            self.apply_state(bytes, &p, &blocks, same_epoch)
        });
        self.restore_blocks = blocks;
        result
    }

    /// Refuse a state of another consist, of other parameters or with bad phases.
    fn check_state(
        &self,
        bytes: &[u8],
        p: &Places,
        blocks: &[(u64, usize, usize)],
        n_vehicles: usize,
    ) -> Result<()> {
        let n = self.rails.len();
        if p.rails.1 != 8 * n || p.loads.1 != 5 * n || p.prev.1 != 3 * n + 6 {
            return Err(SubsystemError::State("state is for another consist".into()));
        }
        if p.built && (self.vehicles.is_empty() || p.scalars[0] != self.speed.kmh()) {
            return Err(SubsystemError::State(
                "initialise with the same parameters before restoring".into(),
            ));
        }
        let phases = &bytes[p.phases.0..p.phases.0 + 8 * p.phases.1];
        if phases
            .chunks_exact(8)
            .any(|c| Phase::from_code(f64::from_le_bytes(c.try_into().expect("8 bytes"))).is_none())
        {
            return Err(SubsystemError::State("bad vehicle phase".into()));
        }
        if p.built
            && (n_vehicles != self.vehicles.len()
                || blocks.len() != n_vehicles + self.templates.len()
                || p.phases.1 != n_vehicles)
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
        let held = blocks.get(n_vehicles..).unwrap_or_default();
        if held
            .iter()
            .zip(&self.templates)
            .any(|(b, t)| b.2 != template_len(t))
        {
            return Err(SubsystemError::State(
                "state holds shared-approach samples of another shape".into(),
            ));
        }
        Ok(())
    }

    /// Put a checked state in place.
    fn apply_state(
        &mut self,
        bytes: &[u8],
        p: &Places,
        blocks: &[(u64, usize, usize)],
        same_epoch: bool,
    ) -> Result<()> {
        if p.built && p.h != self.h {
            self.build(p.h)?;
        }
        let f = |(at, _): (usize, usize), k: usize| {
            f64::from_le_bytes(bytes[at + 8 * k..at + 8 * k + 8].try_into().expect("8"))
        };
        self.phase = (0..p.phases.1)
            .map(|k| Phase::from_code(f(p.phases, k)).expect("checked"))
            .collect();
        let [_, start, dyn_from, dyn_to, shared_to, t0, t] = p.scalars;
        (self.start_s, self.dyn_from, self.dyn_to) = (start, dyn_from, dyn_to);
        (self.shared_to, self.t0, self.t, self.equilibrated) = (shared_to, t0, t, p.eq);
        self.find_leaders();
        self.lazy.resize(self.vehicles.len(), false);
        let (vehicles, templates) = blocks.split_at(self.vehicles.len().min(blocks.len()));
        for (t, &(held, at, n)) in self.templates.iter_mut().zip(templates) {
            if !(same_epoch && held == t.stamp) {
                get_template(&bytes[at..at + 8 * n], t);
                t.stamp = if same_epoch { held } else { fresh_stamp() };
            }
        }
        for (i, &(held, at, n)) in vehicles.iter().enumerate() {
            if same_epoch && held == self.stamps[i] {
                continue;
            }
            if same_epoch && self.defer_restore(i, held) {
                continue;
            }
            self.lazy[i] = false;
            get_vehicle(&bytes[at..at + 8 * n], &mut self.vehicles[i].state);
            self.stamps[i] = if same_epoch { held } else { fresh_stamp() };
        }
        get_f64s(&bytes[p.rails.0..], self.rail_values_mut());
        get_f64s(
            &bytes[p.loads.0..],
            bytemuck::cast_slice_mut(&mut self.loads),
        );
        let n = 3 * self.prev_loads.len();
        get_f64s(
            &bytes[p.prev.0..],
            bytemuck::cast_slice_mut(&mut self.prev_loads),
        );
        get_f64s(&bytes[p.prev.0 + 8 * n..], &mut self.prev_peaks);
        self.prev_h = f(p.prev, n + 5);
        // Vehicle-internal load caches follow from the state at the next step.
        Ok(())
    }
}

/// Where the parts of a state after the vehicle blocks are (`(offset, count)` of each
/// f64 block) and its scalars: speed, start, window, end of the shared approach, t0, t;
/// the step; built, equilibrated.
struct Places {
    scalars: [f64; 7],
    h: f64,
    built: bool,
    eq: bool,
    phases: (usize, usize),
    rails: (usize, usize),
    loads: (usize, usize),
    prev: (usize, usize),
}
