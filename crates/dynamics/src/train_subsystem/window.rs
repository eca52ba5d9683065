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
//!
//! The memo keeps the step's start state, not its end state: the vehicle itself holds
//! the end state. Restoring a vehicle to its memo's start state is therefore deferred
//! (`lazy`): its stamp becomes the start state's and its values stay those of the end
//! state. If it then makes the memo's step, nothing is copied at all; anything else first
//! copies the start state back (`materialize`), and readers of the state between see the
//! start state (`state_of`). An off-bridge vehicle in a repeated pass so costs no copy,
//! where a restore from bytes and a copy of the end state would cost two.

use super::approach::Template;
use super::state::fresh_stamp;
use super::{MAX_CONTACT_LOSSES, Memo, Phase, TrainSubsystem};
use crate::vehicle::{ContactLoss, Vehicle};
use curvebridge_cosim::{Result, SubsystemError};

impl TrainSubsystem {
    pub(super) fn build(&mut self, h: f64) -> Result<()> {
        for i in 0..self.vehicles.len() {
            self.materialize(i);
        }
        let v = self.speed.m_s();
        let mut vehicles: Vec<Vehicle> = Vec::with_capacity(self.consist.vehicles.len());
        for (i, p) in self.consist.vehicles.iter().enumerate() {
            // Equal vehicles share one model (matrices and operators): one copy in cache.
            let mut veh = match self.twins[i] {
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
        self.lazy = vec![false; vehicles.len()];
        if self.templates.is_empty() {
            // One per kind, shaped as its first vehicle's state.
            self.templates = (0..vehicles.len())
                .filter(|&i| self.twins[i].is_none() && self.kind[i].is_some())
                .map(|i| Template::empty(&vehicles[i].state))
                .collect();
        }
        self.vehicles = vehicles;
        self.h = h;
        Ok(())
    }

    /// One step of `h` from `t` at the current rails: the train's first equilibrium if
    /// not yet made, then every vehicle through the dynamic window (`do_step` takes a
    /// communication step as one or several of these, `crate::substep`).
    pub(super) fn step_once(&mut self, t: f64, h: f64) -> Result<()> {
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
        // Only an integrated vehicle needs its state kept for `restep_vehicle`; a master
        // that restores saved states (`memo_on`) repeats steps through those instead.
        for (i, ((c, v), p)) in self
            .checkpoint
            .iter_mut()
            .zip(&self.vehicles)
            .zip(&self.phase)
            .enumerate()
        {
            if *p == Phase::Dynamic && !self.memo_on {
                c.clone_from(&v.state);
                self.checkpoint_stamps[i] = self.stamps[i];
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

    pub(super) fn equilibrate(&mut self) -> Result<()> {
        self.lazy.fill(false);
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
        if self.lazy[i]
            && self.phase[i] == Phase::Dynamic
            && let Some(m) = &self.memo[i]
            && m.t_end == t1
            && m.before == self.stamps[i]
            && same_rails(&m.rails, &self.rails[f..f + n])
        {
            // The memo's step from its start state on the same rails: the vehicle holds
            // its end state already.
            self.lazy[i] = false;
            self.stamps[i] = m.after_stamp;
            self.loads[f..f + n].copy_from_slice(&m.loads);
            self.record_template(i);
            return Ok(());
        }
        self.materialize(i);
        let (lead, trail) = (self.chainage(f, t1), self.chainage(f + n - 1, t1));
        let enters_at = self.enters_at(i);
        if self.phase[i] == Phase::Waiting
            && lead >= enters_at
            && let Some(l) = self.leader_of(i)
            && self.take_template(i, l)
        {
            // A follower at the end of the shared approach, in its leader's state there (a
            // new state): from here it steps as every vehicle in the window, this step too.
            self.phase[i] = Phase::Dynamic;
            self.stamps[i] = fresh_stamp();
        }
        let rails = &self.rails[f..f + n];
        let veh = &mut self.vehicles[i];
        match self.phase[i] {
            Phase::Waiting if lead >= enters_at => {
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
                let before = self.stamps[i];
                let m = self.memo[i].get_or_insert_with(|| Memo {
                    t_end: f64::NAN,
                    rails: rails.to_vec(),
                    before,
                    before_state: veh.state.clone(),
                    after_stamp: 0,
                    loads: veh.loads().to_vec(),
                });
                if m.before != before {
                    m.before_state.clone_from(&veh.state);
                    m.before = before;
                }
                veh.step(rails);
                self.stamps[i] = fresh_stamp();
                m.t_end = t1;
                m.rails.copy_from_slice(rails);
                m.after_stamp = self.stamps[i];
                m.loads.copy_from_slice(veh.loads());
                self.record_contact_losses(i);
                self.record_template(i);
            }
            Phase::Dynamic => {
                veh.step(rails);
                self.stamps[i] = fresh_stamp();
                self.record_contact_losses(i);
                self.record_template(i);
            }
            Phase::Waiting | Phase::Done => return Ok(()),
        }
        self.loads[f..f + n].copy_from_slice(self.vehicles[i].loads());
        Ok(())
    }

    /// Restoring vehicle `i` to the state of stamp `held`: defer it when that is its
    /// memo's start state and the vehicle holds the memo's end state (module doc). Whether
    /// it was deferred.
    pub(super) fn defer_restore(&mut self, i: usize, held: u64) -> bool {
        let Some(Some(m)) = self.memo.get(i) else {
            return false;
        };
        let holds_end = self.lazy[i] || self.stamps[i] == m.after_stamp;
        if m.before != held || !holds_end {
            return false;
        }
        self.lazy[i] = true;
        self.stamps[i] = held;
        true
    }

    /// Carry out a deferred restore of vehicle `i` (module doc).
    fn materialize(&mut self, i: usize) {
        if self.lazy[i] {
            self.lazy[i] = false;
            let m = self.memo[i]
                .as_ref()
                .expect("a deferred restore has a memo");
            self.vehicles[i].state.clone_from(&m.before_state);
        }
    }

    /// Vehicle `i`'s state, a deferred restore included (module doc).
    pub(super) fn state_of(&self, i: usize) -> &crate::vehicle::VehicleState {
        match &self.memo.get(i) {
            Some(Some(m)) if self.lazy[i] => &m.before_state,
            _ => &self.vehicles[i].state,
        }
    }

    /// Whether vehicle `i` reads its rails in the step ending at `t1`: integrated, or
    /// entering the dynamic window then (what `step_vehicle` does), or before the train's
    /// first equilibrium.
    pub fn needs_rails(&self, i: usize, t1: f64) -> bool {
        !self.equilibrated
            || match self.phase[i] {
                Phase::Dynamic => true,
                Phase::Waiting => self.chainage(self.first_ws[i], t1) >= self.enters_at(i),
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
        if self.substeps > 1 {
            return Err(SubsystemError::Step {
                t: self.t,
                reason: format!(
                    "restep_vehicle after a step taken in {} internal steps: only a single step can be repeated",
                    self.substeps
                ),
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
