//! The coupled in-process simulation: the track–bridge and train subsystems stepped
//! together with Newmark-β (average acceleration) inside each, and inter-system
//! iteration within every step (block Gauss–Seidel: bridge with the latest wheel loads,
//! then train with the new rail motion) until the wheel–rail forces of every wheelset on
//! the bridge change by less than `coupling_tolerance` × its static axle load. Wheelsets
//! off the bridge sit on rigid track, so only the vehicles touching the bridge are
//! re-stepped in later passes (same per-vehicle code as `TrainSubsystem::do_step`).
//!
//! The run: the leading wheelset starts `approach_m` before the bridge with every vehicle
//! in static / steady-curving equilibrium, the irregularity fades in over
//! `irregularity_fade_m` from there, and the run lasts until the last axle has left the
//! bridge plus `free_vibration_s`. With `vehicle_window` (default) each vehicle is
//! integrated only from `vehicle_settle_m` before the bridge until its last axle has left
//! it (the train subsystem's dynamic window; peaks within 0.01 % of integrating every
//! vehicle throughout, see `examples/window_check.rs`). Deck accelerations are low-pass
//! filtered (4th-order Butterworth, zero phase, `acceleration_filter_hz`) before their
//! peaks are taken.

mod output;
mod step;

pub use output::{HistoryChannel, MonitorPeak, SimulationOutput, SimulationResult};

use crate::DynamicsError;
use crate::bridge_subsystem::{BridgeSubsystem, TrackGeometry};
use crate::modes::BridgeModes;
use crate::settings::{RunPlan, SolverSettings, Speed};
use crate::train_subsystem::TrainSubsystem;
use crate::vehicle::Consist;
use curvebridge_bridge::BridgeSpec;
use curvebridge_cosim::Subsystem;
use curvebridge_track::{IrregularityParams, Route};
use output::Recorder;
use step::{CoupledPair, sub_err};

/// One case to simulate (the study's contract). Everything else has defaults in
/// [`RunOptions`]: the embedded seed route, the default train, default solver settings.
#[derive(Debug, Clone)]
pub struct SimulationCase {
    pub bridge: BridgeSpec,
    /// Train speed (checked where it entered).
    pub speed: Speed,
    /// `None`: no irregularity.
    pub irregularity: Option<IrregularityParams>,
}

impl SimulationCase {
    /// A case without irregularity (the time step is `RunOptions::settings.dt`).
    pub fn new(bridge: BridgeSpec, speed: Speed) -> Self {
        SimulationCase {
            bridge,
            speed,
            irregularity: None,
        }
    }
}

/// What else defines a run (defaults: the seed's route and train, default settings).
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// The route the bridge sits on (default: the embedded seed S-curve).
    pub route: Route,
    /// Track geometry for the run; `None` = the route's.
    pub geometry: Option<TrackGeometry>,
    /// Bridge modes; `None` = FE modes of the case's bridge on `route`.
    pub modes: Option<BridgeModes>,
    /// The train (default: DF4 + 10 loaded + 10 empty C62).
    pub consist: Consist,
    pub settings: SolverSettings,
    /// Keep the time histories in the output.
    pub record_history: bool,
    /// Share generated irregularity samples with other runs (a study's speeds of one
    /// bridge); `None`: each run generates its own. Same results either way.
    pub irregularity_cache: Option<std::sync::Arc<crate::IrregularityCache>>,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            route: Route::embedded_default(),
            geometry: None,
            modes: None,
            consist: Consist::default_train(),
            settings: SolverSettings::default(),
            record_history: false,
            irregularity_cache: None,
        }
    }
}

/// Run one case in process with the default [`RunOptions`].
pub fn simulate(case: &SimulationCase) -> Result<SimulationResult, DynamicsError> {
    simulate_with(case, &RunOptions::default(), &mut |_, _| {}).map(|o| o.result)
}

/// Run one case with explicit options, calling `progress(step, total_steps)` every 1000
/// steps.
pub fn simulate_with(
    case: &SimulationCase,
    opts: &RunOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<SimulationOutput, DynamicsError> {
    let clock = std::time::Instant::now();
    let settings = &opts.settings;
    settings.validate()?;
    let modes = modes_of(case, opts)?;
    let n_spans = match &modes {
        BridgeModes::Analytic { beam, .. } => beam.n_spans,
        BridgeModes::Fe(_) => case.bridge.n_spans,
    };
    let (bridge, train, plan) = subsystems(case, opts, modes)?;
    let mut pair = CoupledPair::initialise(bridge, train, plan.t_end_s, settings)?;
    let mut rec = Recorder::new(pair.bridge.monitor_names(), plan.steps, opts.record_history);
    rec.push(0.0, plan.start_chainage_m, pair.bridge.monitor_values());
    let h = settings.dt;
    for n in 0..plan.steps {
        pair.step(n)?;
        let t1 = n as f64 * h + h;
        rec.push(t1, pair.train.chainage(0, t1), pair.bridge.monitor_values());
        if n % 1000 == 999 {
            progress(n + 1, plan.steps);
        }
    }
    progress(plan.steps, plan.steps);
    let mut out = rec.finish(
        n_spans,
        settings.acceleration_filter_hz,
        h,
        plan.steps,
        pair.train.safety_peaks(),
        pair.stats,
    );
    out.contact_losses = pair.train.contact_losses().to_vec();
    out.vehicle_safety = pair.train.vehicle_safety_peaks();
    out.result.wall_time_s = clock.elapsed().as_secs_f64();
    Ok(out)
}

/// The bridge modes of a run: the given ones, or the FE modes of the case's bridge.
fn modes_of(case: &SimulationCase, opts: &RunOptions) -> Result<BridgeModes, DynamicsError> {
    if let Some(m) = &opts.modes {
        return Ok(m.clone());
    }
    curvebridge_bridge::modal_basis(&case.bridge, &opts.route, &opts.settings.modal)
        .map(BridgeModes::Fe)
        .map_err(|e| DynamicsError::Invalid(format!("bridge '{}': {e}", case.bridge.id)))
}

/// The two subsystems of a run over `modes`, their parameters set from the run plan
/// (start, speed, dynamic window, irregularity fade-in) and the case's irregularity.
fn subsystems(
    case: &SimulationCase,
    opts: &RunOptions,
    modes: BridgeModes,
) -> Result<(BridgeSubsystem, TrainSubsystem, RunPlan), DynamicsError> {
    let geometry = opts
        .geometry
        .clone()
        .unwrap_or_else(|| TrackGeometry::Route(opts.route.clone()));
    let range = modes.range();
    let mut train = TrainSubsystem::new(opts.consist.clone());
    let n_ws = train.n_wheelsets();
    let mut bridge = BridgeSubsystem::with_modes(geometry, modes, n_ws);
    let last = train.wheelset_offsets()[n_ws - 1];
    let plan = opts.settings.run_plan(range, last, case.speed);
    for (sub, params) in [
        (&mut train as &mut dyn Subsystem, &plan.train),
        (&mut bridge, &plan.bridge),
    ] {
        for &(name, x) in params {
            curvebridge_cosim::set_real_by_name(sub, name, x).map_err(sub_err)?;
        }
    }
    if let Some(irr) = &case.irregularity {
        bridge.set_irregularity(irr.clone());
        bridge.set_irregularity_cache(opts.irregularity_cache.clone());
    }
    Ok((bridge, train, plan))
}

/// The connections between a train and a bridge subsystem (index `train`, `bridge` in the
/// component list): every output feeds the input of the same name.
pub fn coupling_connections(
    components: &[Box<dyn Subsystem>],
) -> Vec<curvebridge_cosim::Connection> {
    curvebridge_cosim::System::connections_by_name(components)
}

#[cfg(test)]
mod tests;
