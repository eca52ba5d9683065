//! One coupled time step of the in-process run: predict the wheel loads, step the bridge,
//! pass the rails, step the train; while any vehicle is on the bridge, repeat from the
//! saved modal state with the new loads (block Gauss–Seidel) until the wheel–rail forces
//! of every wheelset on the bridge change by less than `coupling_tolerance` × its static
//! axle load, re-stepping only the vehicles on the bridge.

use super::output::CouplingStats;
use crate::DynamicsError;
use crate::bridge_subsystem::{BridgeSubsystem, RAIL_SEMI_SPACING_M};
use crate::train_subsystem::TrainSubsystem;
use crate::vehicle::RailInput;
use curvebridge_cosim::Subsystem;

pub(super) fn sub_err(e: curvebridge_cosim::SubsystemError) -> DynamicsError {
    DynamicsError::Subsystem(e)
}

/// The two subsystems of a run and the coupling iteration's working state.
pub(super) struct CoupledPair {
    pub bridge: BridgeSubsystem,
    pub train: TrainSubsystem,
    /// Time step (s), coupling tolerance (–) and pass limit of the settings.
    pub h: f64,
    pub tolerance: f64,
    pub max_iterations: usize,
    /// Static axle load of every wheelset (N).
    axle: Vec<f64>,
    /// Modal state of the bridge at the start of the step.
    snap: Vec<f64>,
    /// Forces of the previous pass, per wheelset `[Fy, Fz, Mx / 0.75]`.
    prev_f: Vec<[f64; 3]>,
    /// Loads of the last step, for the predictor.
    last_loads: Vec<[f64; 3]>,
    /// Vehicles touching the bridge in this step.
    on_vehicle: Vec<bool>,
    /// Whether the bridge computes rail outputs only under the vehicles that read them
    /// (else under every wheelset, as for an FMU: the reference of the test that this
    /// moves no bit).
    pub mask_rails: bool,
    pub stats: CouplingStats,
}

impl CoupledPair {
    /// The pair, both initialised: the bridge from the wheelsets' chainages at t = 0 and
    /// no loads, the train in equilibrium on the bridge's rails.
    pub fn initialise(
        mut bridge: BridgeSubsystem,
        mut train: TrainSubsystem,
        t_end: f64,
        settings: &crate::SolverSettings,
    ) -> Result<CoupledPair, DynamicsError> {
        let n_ws = train.n_wheelsets();
        train.setup(0.0, Some(t_end)).map_err(sub_err)?;
        for j in 0..n_ws {
            bridge.set_wheelset(j, train.chainage(j, 0.0), 0.0, 0.0, 0.0);
        }
        bridge.setup(0.0, Some(t_end)).map_err(sub_err)?;
        bridge.initialize().map_err(sub_err)?;
        pass_rails(&bridge, &mut train, 0..n_ws);
        train.initialize().map_err(sub_err)?;
        let last_loads = (0..n_ws).map(|j| load_of(&train, j)).collect();
        Ok(CoupledPair {
            axle: train.axle_loads(),
            on_vehicle: vec![false; train.n_vehicles()],
            mask_rails: true,
            bridge,
            train,
            h: settings.dt,
            tolerance: settings.coupling_tolerance,
            max_iterations: settings.max_iterations,
            snap: Vec::new(),
            prev_f: vec![[0.0; 3]; n_ws],
            last_loads,
            stats: CouplingStats::default(),
        })
    }

    /// Step `n` (from t = n h to (n + 1) h), with coupling iterations while any vehicle
    /// is on the bridge.
    pub fn step(&mut self, n: usize) -> Result<(), DynamicsError> {
        let t = n as f64 * self.h;
        let any_on = self.predict_loads(n, t);
        if any_on {
            self.bridge.save_modal_state(&mut self.snap);
        }
        self.mark_rails_needed(t + self.h);
        let mut iters = 0;
        loop {
            iters += 1;
            self.pass(iters, t)?;
            if !any_on {
                break;
            }
            if self.residual(iters) <= self.tolerance {
                break;
            }
            if iters >= self.max_iterations {
                self.stats.unconverged += 1;
                break;
            }
            self.roll_back(t + self.h);
        }
        self.stats.total += iters;
        self.stats.max = self.stats.max.max(iters);
        Ok(())
    }

    /// Set every wheelset's chainage at the end of the step and its predicted loads
    /// (linear extrapolation from the last two steps; the current loads at the first
    /// step); mark the vehicles touching the bridge. Whether any does.
    fn predict_loads(&mut self, n: usize, t: f64) -> bool {
        let t1 = t + self.h;
        let (bridge, train) = (&mut self.bridge, &self.train);
        self.on_vehicle.fill(false);
        let mut any_on = false;
        for j in 0..train.n_wheelsets() {
            let s = train.chainage(j, t1);
            let l = *train.load(j);
            let q = self.last_loads[j];
            let f = [2.0 * l.fy - q[0], 2.0 * l.fz - q[1], 2.0 * l.mx - q[2]];
            self.last_loads[j] = [l.fy, l.fz, l.mx];
            if n > 0 {
                bridge.set_wheelset(j, s, f[0], f[1], f[2]);
            } else {
                bridge.set_wheelset(j, s, l.fy, l.fz, l.mx);
            }
            if bridge.on_bridge(s) || bridge.on_bridge(train.chainage(j, t)) {
                self.on_vehicle[train.vehicle_of(j)] = true;
                any_on = true;
            }
        }
        any_on
    }

    /// Tell the bridge which wheelsets' rails the train reads in the step ending at `t1`
    /// (a vehicle waiting before the dynamic window or done with it reads none).
    fn mark_rails_needed(&mut self, t1: f64) {
        if !self.mask_rails {
            return;
        }
        for i in 0..self.train.n_vehicles() {
            let need = self.train.needs_rails(i, t1);
            self.bridge
                .set_rails_needed(self.train.vehicle_wheelsets(i), need);
        }
    }

    /// One coupling pass: the bridge with the current loads, then the whole train (first
    /// pass) or only the vehicles on the bridge (later passes).
    fn pass(&mut self, iters: usize, t: f64) -> Result<(), DynamicsError> {
        self.bridge.do_step(t, self.h).map_err(sub_err)?;
        if iters == 1 {
            let all = 0..self.train.n_wheelsets();
            pass_rails(&self.bridge, &mut self.train, all);
            return self.train.do_step(t, self.h).map_err(sub_err);
        }
        for i in 0..self.on_vehicle.len() {
            if !self.on_vehicle[i] {
                continue;
            }
            let wheelsets = self.train.vehicle_wheelsets(i);
            pass_rails(&self.bridge, &mut self.train, wheelsets);
            self.train.restep_vehicle(i).map_err(sub_err)?;
        }
        Ok(())
    }

    /// Largest change of a wheel–rail force of a vehicle on the bridge since the last
    /// pass (the bridge's inputs at the first), relative to the static axle load.
    fn residual(&mut self, iters: usize) -> f64 {
        let mut res: f64 = 0.0;
        for i in 0..self.on_vehicle.len() {
            if !self.on_vehicle[i] {
                continue;
            }
            for j in self.train.vehicle_wheelsets(i) {
                let l = self.train.load(j);
                let f = [l.fy, l.fz, l.mx / RAIL_SEMI_SPACING_M];
                let p = if iters == 1 {
                    let input = self.bridge.wheelset_inputs(j);
                    [input[1], input[2], input[3] / RAIL_SEMI_SPACING_M]
                } else {
                    self.prev_f[j]
                };
                for c in 0..3 {
                    res = res.max((f[c] - p[c]).abs() / self.axle[j]);
                }
                self.prev_f[j] = f;
            }
        }
        res
    }

    /// Back to the bridge's modal state at the start of the step, with the latest loads
    /// of the vehicles on the bridge at their chainages at `t1`.
    fn roll_back(&mut self, t1: f64) {
        self.bridge.restore_modal_state(&self.snap);
        for i in 0..self.on_vehicle.len() {
            if !self.on_vehicle[i] {
                continue;
            }
            for j in self.train.vehicle_wheelsets(i) {
                let l = *self.train.load(j);
                self.bridge
                    .set_wheelset(j, self.train.chainage(j, t1), l.fy, l.fz, l.mx);
            }
        }
    }
}

/// The bridge's rail outputs of wheelsets `js` into the train's rail inputs.
fn pass_rails(bridge: &BridgeSubsystem, train: &mut TrainSubsystem, js: std::ops::Range<usize>) {
    for j in js {
        train.set_rail(j, RailInput::from_outputs(bridge.wheelset_outputs(j)));
    }
}

fn load_of(train: &TrainSubsystem, j: usize) -> [f64; 3] {
    let l = train.load(j);
    [l.fy, l.fz, l.mx]
}
