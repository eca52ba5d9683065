//! The vehicles of the train through the dynamic window (module doc of the train
//! subsystem): built at the step size, put in static / steady-curving equilibrium on the
//! rails, then waiting, integrated or frozen as their wheelsets' chainages say.
//!
//! A master that iterates a step through restored FMU states re-steps the whole train;
//! once a state has been restored, each integrated vehicle remembers its last step (start
//! state, rails, result), and a vehicle asked to make the same step from the same state
//! on the same rails (up to round-off, `same_rails`) — every vehicle off the bridge, on
//! rigid track — takes that result instead of integrating again (what `simulate`'s
//! partial re-step does). "The same state" is the same state stamp (`state` module doc):
//! every change of a vehicle's state gives it a new stamp, and a restore the saved one.

use super::state::fresh_stamp;
use super::{MAX_CONTACT_LOSSES, Memo, Phase, TrainSubsystem};
use crate::vehicle::{ContactLoss, Vehicle};
use curvebridge_cosim::{Result, SubsystemError};

impl TrainSubsystem {
    pub(super) fn build(&mut self, h: f64) -> Result<()> {
        let v = self.speed.m_s();
        let mut vehicles: Vec<Vehicle> = Vec::with_capacity(self.consist.vehicles.len());
        for (i, p) in self.consist.vehicles.iter().enumerate() {
            // Equal vehicles share one model (matrices and operators): one copy in cache.
            let twin = self.consist.vehicles[..i].iter().position(|q| q == p);
            let mut veh = match twin {
                Some(k) => vehicles[k].fresh(),
                None => Vehicle::new(p, v, h)
                    .map_err(|e| SubsystemError::Initialization(format!("vehicle {i}: {e}")))?,
            };
            if let Some(old) = self.vehicles.get(i) {
                veh.state = old.state.clone();
            }
            vehicles.push(veh);
        }
        self.checkpoint = vehicles.iter().map(|v| v.state.clone()).collect();
        self.stamps = vehicles.iter().map(|_| fresh_stamp()).collect();
        self.checkpoint_stamps.clone_from(&self.stamps);
        if self.phase.len() != vehicles.len() {
            self.phase = vec![Phase::Waiting; vehicles.len()];
        }
        self.checkpoint_phase = self.phase.clone();
        self.vehicles = vehicles;
        self.h = h;
        Ok(())
    }

    pub(super) fn equilibrate(&mut self) -> Result<()> {
        for (i, veh) in self.vehicles.iter_mut().enumerate() {
            let f = self.first_ws[i];
            let rails = &self.rails[f..f + veh.n_wheelsets()];
            veh.equilibrate(rails)
                .map_err(|e| SubsystemError::Initialization(e.to_string()))?;
            self.loads[f..f + veh.n_wheelsets()].copy_from_slice(veh.loads());
            self.stamps[i] = fresh_stamp();
        }
        Ok(())
    }

    /// Advance vehicle `i` to the end of the current step (time `self.t_end`), as its
    /// phase in the dynamic window says.
    pub(super) fn step_vehicle(&mut self, i: usize) -> Result<()> {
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
                self.stamps[i] = fresh_stamp();
            }
            Phase::Dynamic if trail > self.dyn_to => {
                self.phase[i] = Phase::Done;
            }
            Phase::Dynamic if self.memo_on => {
                let memo = &mut self.memo[i];
                if let Some(m) = memo.as_ref()
                    && m.t_end == t1
                    && same_rails(&m.rails, rails)
                    && m.before == self.stamps[i]
                {
                    // The same step from the same state with the same rails: its result.
                    veh.state.clone_from(&m.after);
                    self.stamps[i] = m.after_stamp;
                    self.loads[f..f + n].copy_from_slice(&m.loads);
                    return Ok(());
                }
                let before = self.stamps[i];
                veh.step(rails);
                self.stamps[i] = fresh_stamp();
                let m = memo.get_or_insert_with(|| Memo {
                    t_end: t1,
                    rails: rails.to_vec(),
                    before,
                    after: veh.state.clone(),
                    after_stamp: self.stamps[i],
                    loads: veh.loads().to_vec(),
                });
                m.t_end = t1;
                m.rails.copy_from_slice(rails);
                m.before = before;
                m.after.clone_from(&veh.state);
                m.after_stamp = self.stamps[i];
                m.loads.copy_from_slice(veh.loads());
                self.record_contact_losses(i);
            }
            Phase::Dynamic => {
                veh.step(rails);
                self.stamps[i] = fresh_stamp();
                self.record_contact_losses(i);
            }
            Phase::Waiting | Phase::Done => return Ok(()),
        }
        self.loads[f..f + n].copy_from_slice(self.vehicles[i].loads());
        Ok(())
    }

    /// Whether vehicle `i` reads its rails in the step ending at `t1`: integrated, or
    /// entering the dynamic window then (what `step_vehicle` does), or before the train's
    /// first equilibrium.
    pub fn needs_rails(&self, i: usize, t1: f64) -> bool {
        !self.equilibrated
            || match self.phase[i] {
                Phase::Dynamic => true,
                Phase::Waiting => self.chainage(self.first_ws[i], t1) >= self.dyn_from,
                Phase::Done => false,
            }
    }

    /// Note the wheels of vehicle `i` that lost contact in its last step for the first
    /// time. (A coupling iterate later replaced may note one: it is then within the
    /// coupling tolerance of the accepted step.)
    fn record_contact_losses(&mut self, i: usize) {
        let f = self.first_ws[i];
        for (w, &bits) in self.vehicles[i].contact_lost().iter().enumerate() {
            for (bit, side) in [(1u8, "left"), (2u8, "right")] {
                let known = |l: &ContactLoss| l.wheelset == f + w && l.side == side;
                if bits & bit != 0
                    && self.contact_losses.len() < MAX_CONTACT_LOSSES
                    && !self.contact_losses.iter().any(known)
                {
                    self.contact_losses.push(ContactLoss {
                        t_s: self.t_end,
                        wheelset: f + w,
                        side,
                    });
                }
            }
        }
    }

    /// In-process coupling iteration: restore vehicle `i` to its state at the start of the
    /// current step and step it again with the current inputs (same code as `do_step`).
    /// Not after `restore_state` (a master iterating through saved states keeps no
    /// checkpoints).
    pub fn restep_vehicle(&mut self, i: usize) -> Result<()> {
        if self.memo_on {
            return Err(SubsystemError::Step {
                t: self.t,
                reason: "restep_vehicle after restore_state: repeat the step from a saved state"
                    .into(),
            });
        }
        match self.checkpoint_phase[i] {
            Phase::Dynamic => {
                self.vehicles[i].state.clone_from(&self.checkpoint[i]);
                self.stamps[i] = self.checkpoint_stamps[i];
            }
            // Entering the window re-equilibrates from scratch: nothing to restore.
            Phase::Waiting => {}
            Phase::Done => return Ok(()),
        }
        self.phase[i] = self.checkpoint_phase[i];
        self.step_vehicle(i)
    }
}

/// Whether two rail inputs are the same up to round-off (1e-12 relative, 1e-15 absolute):
/// the rails a master hands back in a repeated pass differ from the first pass's only in
/// the last bits of the chainage they were evaluated at (extrapolated s + h v against the
/// train's own s(t + h)).
fn same_rails(a: &[crate::vehicle::RailInput], b: &[crate::vehicle::RailInput]) -> bool {
    let (a, b): (&[f64], &[f64]) = (bytemuck::cast_slice(a), bytemuck::cast_slice(b));
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= 1e-12 * x.abs().max(y.abs()) + 1e-15)
}
