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

use crate::DynamicsError;
use crate::bridge_subsystem::{BridgeSubsystem, TrackGeometry};
use crate::filter::filtfilt;
use crate::modes::BridgeModes;
use crate::settings::SolverSettings;
use crate::train_subsystem::TrainSubsystem;
use crate::vehicle::{Consist, RailInput, SafetyPeaks};
use curvebridge_bridge::{BridgeSpec, ModalSettings, MonitorKind};
use curvebridge_cosim::Subsystem;
use curvebridge_track::{IrregularityParams, Route};

/// One case to simulate (the study's contract). Everything else has defaults in
/// [`RunOptions`]: the embedded seed route, the default train, default solver settings.
#[derive(Debug, Clone)]
pub struct SimulationCase {
    pub bridge: BridgeSpec,
    pub speed_kmh: f64,
    /// `None`: no irregularity.
    pub irregularity: Option<IrregularityParams>,
    /// Time step (s); overrides `RunOptions::settings.dt`.
    pub dt: f64,
}

impl SimulationCase {
    /// A case without irregularity at the default time step.
    pub fn new(bridge: BridgeSpec, speed_kmh: f64) -> Self {
        SimulationCase {
            bridge,
            speed_kmh,
            irregularity: None,
            dt: SolverSettings::default().dt,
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

/// Peak statistics of one monitored response.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MonitorPeak {
    /// e.g. `span[0].midspan_lateral_disp`, `pier[1].top_lateral_disp`.
    pub name: String,
    pub kind: MonitorKind,
    pub index: usize,
    /// Displacement (m) or, for accelerations, acceleration (m/s²) after the 20 Hz low-pass.
    pub max: f64,
    pub min: f64,
}

impl MonitorPeak {
    /// max |value|.
    pub fn abs_max(&self) -> f64 {
        self.max.abs().max(self.min.abs())
    }
}

/// A recorded time history.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct HistoryChannel {
    /// Column name with its unit (e.g. `span[0].midspan_lateral_disp_m`).
    pub name: String,
    pub values: Vec<f64>,
}

/// What a run produced (the study's contract).
#[derive(Debug, Clone, serde::Serialize)]
pub struct SimulationResult {
    /// Per span: midspan lateral displacement (m).
    pub midspan_lateral_disp: Vec<MonitorPeak>,
    /// Per span: midspan lateral acceleration (m/s², 20 Hz low-pass).
    pub midspan_lateral_acc: Vec<MonitorPeak>,
    /// Per span: midspan vertical acceleration (m/s², 20 Hz low-pass).
    pub midspan_vertical_acc: Vec<MonitorPeak>,
    /// Per pier: pier-top lateral displacement (m).
    pub pier_top_lateral_disp: Vec<MonitorPeak>,
    pub steps: usize,
    pub wall_time_s: f64,
}

/// Everything a run produced: the study's result plus vertical displacements, the
/// running-safety indices, coupling statistics and (optionally) the time histories.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SimulationOutput {
    pub result: SimulationResult,
    /// Per span: midspan vertical displacement (m).
    pub midspan_vertical_disp: Vec<MonitorPeak>,
    /// Running-safety indices, maxima over the train and the run.
    pub safety: SafetyPeaks,
    /// Coupling passes: mean and maximum per step.
    pub mean_coupling_iterations: f64,
    pub max_coupling_iterations: usize,
    /// Steps that reached `max_iterations` above the tolerance.
    pub unconverged_steps: usize,
    /// Time column (s) and channels, when `record_history` was set.
    pub time_s: Vec<f64>,
    pub history: Vec<HistoryChannel>,
}

fn sub_err(e: curvebridge_cosim::SubsystemError) -> DynamicsError {
    DynamicsError::Invalid(e.to_string())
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
    let mut settings = opts.settings.clone();
    settings.dt = case.dt;
    settings.validate()?;
    if !(case.speed_kmh.is_finite() && case.speed_kmh > 0.0 && case.speed_kmh <= 400.0) {
        return Err(DynamicsError::Invalid(format!(
            "speed {} km/h is not in (0, 400]",
            case.speed_kmh
        )));
    }
    let h = settings.dt;
    let modes = match &opts.modes {
        Some(m) => m.clone(),
        None => {
            let ms = ModalSettings {
                cutoff_hz: settings.mode_cutoff_hz,
                min_modes: settings.min_modes,
                damping_ratio: settings.damping_ratio,
            };
            BridgeModes::Fe(
                curvebridge_bridge::modal_basis(&case.bridge, &opts.route, &ms).map_err(|e| {
                    DynamicsError::Invalid(format!("bridge '{}': {e}", case.bridge.id))
                })?,
            )
        }
    };
    let (lo, hi) = modes.range();
    let n_spans = match &modes {
        BridgeModes::Analytic { beam, .. } => beam.n_spans,
        BridgeModes::Fe(_) => case.bridge.n_spans,
    };
    let geometry = opts
        .geometry
        .clone()
        .unwrap_or_else(|| TrackGeometry::Route(opts.route.clone()));
    let mut train = TrainSubsystem::new(opts.consist.clone());
    let n_ws = train.n_wheelsets();
    let mut bridge = BridgeSubsystem::with_modes(geometry, modes, n_ws);
    let offsets = train.wheelset_offsets().to_vec();
    let last = offsets[n_ws - 1];
    let plan = settings.run_plan((lo, hi), last, case.speed_kmh);
    let (s0, t_end, steps) = (plan.start_chainage_m, plan.t_end_s, plan.steps);
    for (sub, params) in [
        (&mut train as &mut dyn Subsystem, &plan.train),
        (&mut bridge, &plan.bridge),
    ] {
        for &(name, x) in params {
            curvebridge_cosim::set_real_by_name(sub, name, x).map_err(sub_err)?;
        }
    }
    if let Some(irr) = &case.irregularity {
        bridge.set_irregularity_template(Some(irr.clone()));
        bridge.set_irregularity_cache(opts.irregularity_cache.clone());
        bridge
            .set_integer(&[0, 1], &[irr.class as i32, irr.seed as i32])
            .map_err(sub_err)?;
    }
    // Initialise: bridge outputs at t = 0 feed the train's equilibrium.
    train.setup(0.0, Some(t_end)).map_err(sub_err)?;
    for j in 0..n_ws {
        bridge.set_wheelset(j, train.chainage(j, 0.0), 0.0, 0.0, 0.0);
    }
    bridge.setup(0.0, Some(t_end)).map_err(sub_err)?;
    bridge.initialize().map_err(sub_err)?;
    let pass_rails = |bridge: &BridgeSubsystem, train: &mut TrainSubsystem, j: usize| {
        let o = bridge.wheelset_outputs(j);
        train.set_rail(j, RailInput::from_outputs(o));
    };
    for j in 0..n_ws {
        pass_rails(&bridge, &mut train, j);
    }
    train.initialize().map_err(sub_err)?;
    let axle = train.axle_loads();
    let n_veh = train.n_vehicles();
    let names = bridge.monitor_names();
    let n_mon = names.len();
    let mut hist: Vec<Vec<f64>> = vec![Vec::with_capacity(steps + 1); n_mon];
    for (k, hcol) in hist.iter_mut().enumerate() {
        hcol.push(bridge.monitor_values()[k]);
    }
    let mut time = Vec::with_capacity(if opts.record_history { steps + 1 } else { 0 });
    let mut front = Vec::new();
    if opts.record_history {
        time.push(0.0);
        front.push(s0);
    }
    let mut snap = Vec::new();
    let mut prev_f = vec![[0.0f64; 3]; n_ws];
    let mut last_loads: Vec<[f64; 3]> = (0..n_ws)
        .map(|j| {
            let l = train.load(j);
            [l.fy, l.fz, l.mx]
        })
        .collect();
    let mut on_vehicle = vec![false; n_veh];
    let (mut total_iter, mut max_iter, mut unconverged) = (0usize, 0usize, 0usize);
    for n in 0..steps {
        let t = n as f64 * h;
        let t1 = t + h;
        on_vehicle.fill(false);
        let mut any_on = false;
        for j in 0..n_ws {
            let s = train.chainage(j, t1);
            let l = *train.load(j);
            // Predictor: linear extrapolation of the loads from the last two steps.
            let q = last_loads[j];
            let f = [2.0 * l.fy - q[0], 2.0 * l.fz - q[1], 2.0 * l.mx - q[2]];
            last_loads[j] = [l.fy, l.fz, l.mx];
            if n > 0 {
                bridge.set_wheelset(j, s, f[0], f[1], f[2]);
            } else {
                bridge.set_wheelset(j, s, l.fy, l.fz, l.mx);
            }
            if bridge.on_bridge(s) || bridge.on_bridge(train.chainage(j, t)) {
                on_vehicle[train.vehicle_of(j)] = true;
                any_on = true;
            }
        }
        if any_on {
            bridge.save_modal_state(&mut snap);
        }
        let mut iters = 0;
        loop {
            iters += 1;
            bridge.do_step(t, h).map_err(sub_err)?;
            if iters == 1 {
                for j in 0..n_ws {
                    pass_rails(&bridge, &mut train, j);
                }
                train.do_step(t, h).map_err(sub_err)?;
            } else {
                for i in 0..n_veh {
                    if on_vehicle[i] {
                        for j in train.vehicle_wheelsets(i) {
                            pass_rails(&bridge, &mut train, j);
                        }
                        train.restep_vehicle(i).map_err(sub_err)?;
                    }
                }
            }
            if !any_on {
                break;
            }
            let mut res: f64 = 0.0;
            for i in 0..n_veh {
                if !on_vehicle[i] {
                    continue;
                }
                for j in train.vehicle_wheelsets(i) {
                    let l = train.load(j);
                    let f = [l.fy, l.fz, l.mx / 0.75];
                    let p = if iters == 1 {
                        [
                            bridge_input(&bridge, j, 1),
                            bridge_input(&bridge, j, 2),
                            bridge_input(&bridge, j, 3) / 0.75,
                        ]
                    } else {
                        prev_f[j]
                    };
                    for c in 0..3 {
                        res = res.max((f[c] - p[c]).abs() / axle[j]);
                    }
                    prev_f[j] = f;
                }
            }
            if res <= settings.coupling_tolerance {
                break;
            }
            if iters >= settings.max_iterations {
                unconverged += 1;
                break;
            }
            bridge.restore_modal_state(&snap);
            for i in 0..n_veh {
                if on_vehicle[i] {
                    for j in train.vehicle_wheelsets(i) {
                        let l = *train.load(j);
                        bridge.set_wheelset(j, train.chainage(j, t1), l.fy, l.fz, l.mx);
                    }
                }
            }
        }
        total_iter += iters;
        max_iter = max_iter.max(iters);
        for (k, hcol) in hist.iter_mut().enumerate() {
            hcol.push(bridge.monitor_values()[k]);
        }
        if opts.record_history {
            time.push(t1);
            front.push(train.chainage(0, t1));
        }
        if n % 1000 == 999 {
            progress(n + 1, steps);
        }
    }
    progress(steps, steps);
    // Peaks.
    let fs = 1.0 / h;
    let mut result = SimulationOutput {
        result: SimulationResult {
            midspan_lateral_disp: Vec::new(),
            midspan_lateral_acc: Vec::new(),
            midspan_vertical_acc: Vec::new(),
            pier_top_lateral_disp: Vec::new(),
            steps,
            wall_time_s: 0.0,
        },
        midspan_vertical_disp: Vec::new(),
        safety: train.safety_peaks(),
        mean_coupling_iterations: total_iter as f64 / steps.max(1) as f64,
        max_coupling_iterations: max_iter,
        unconverged_steps: unconverged,
        time_s: time,
        history: Vec::new(),
    };
    if opts.record_history {
        result.history.push(HistoryChannel {
            name: "front_wheelset_s_m".into(),
            values: front,
        });
    }
    let peak = |name: &str, kind, index, x: &[f64]| MonitorPeak {
        name: name.to_string(),
        kind,
        index,
        max: x.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        min: x.iter().cloned().fold(f64::INFINITY, f64::min),
    };
    for (k, name) in names.iter().enumerate() {
        let is_acc = name.ends_with("_acc");
        let (kind, index, target) = parse_monitor(name);
        let in_range = if name.starts_with("span") {
            index < n_spans
        } else {
            index + 1 < n_spans
        };
        if !in_range {
            continue;
        }
        let x = if is_acc {
            filtfilt(&hist[k], settings.acceleration_filter_hz, fs)
        } else {
            std::mem::take(&mut hist[k])
        };
        let p = peak(name, kind, index, &x);
        match target {
            0 => result.result.midspan_lateral_disp.push(p),
            1 => result.result.midspan_lateral_acc.push(p),
            2 => result.midspan_vertical_disp.push(p),
            3 => result.result.midspan_vertical_acc.push(p),
            4 => result.result.pier_top_lateral_disp.push(p),
            _ => {}
        }
        if opts.record_history {
            let unit = if is_acc { "m_per_s2" } else { "m" };
            result.history.push(HistoryChannel {
                name: format!("{name}_{unit}"),
                values: x,
            });
        }
    }
    result.result.wall_time_s = clock.elapsed().as_secs_f64();
    Ok(result)
}

fn bridge_input(b: &BridgeSubsystem, j: usize, k: usize) -> f64 {
    let mut o = [0.0];
    // value reference of input (j, k): 5 + 4 j + k
    let _ = b.get_real(&[(5 + 4 * j + k) as u32], &mut o);
    o[0]
}

/// (kind, index, result slot) of a monitor slot name.
fn parse_monitor(name: &str) -> (MonitorKind, usize, usize) {
    let index = name
        .split(['[', ']'])
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    if name.starts_with("pier") {
        return (
            MonitorKind::PierTopLateral,
            index,
            if name.ends_with("_disp") { 4 } else { 5 },
        );
    }
    if name.contains("lateral") {
        (
            MonitorKind::MidspanLateral,
            index,
            if name.ends_with("_disp") { 0 } else { 1 },
        )
    } else {
        (
            MonitorKind::MidspanVertical,
            index,
            if name.ends_with("_disp") { 2 } else { 3 },
        )
    }
}

/// The connections between a train and a bridge subsystem (index `train`, `bridge` in the
/// component list): every output feeds the input of the same name.
pub fn coupling_connections(
    components: &[Box<dyn Subsystem>],
) -> Vec<curvebridge_cosim::Connection> {
    curvebridge_cosim::System::connections_by_name(components)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::modes::AnalyticBeam;
    use crate::vehicle::VehicleParams;
    use curvebridge_cosim::{Algorithm, System};

    fn small(kmh: f64, class: Option<u8>) -> (SimulationCase, RunOptions) {
        let spec = BridgeSpec {
            id: "t".into(),
            start_chainage_m: 200.0,
            n_spans: 1,
            span_m: 24.0,
            pier_heights_m: vec![],
            girder_b2_m: 1.8,
            pier_b2_m: 1.8,
            delta_h_m: 0.0,
        };
        let mut c = SimulationCase::new(spec, kmh);
        c.irregularity = class.map(|k| IrregularityParams::fra(k, 1000.0, 3));
        let mut consist = Consist::single(VehicleParams::embedded("df4").unwrap());
        consist
            .vehicles
            .push(VehicleParams::embedded("c62-empty").unwrap());
        let o = RunOptions {
            geometry: Some(TrackGeometry::Uniform {
                curvature: 1.0 / 400.0,
                cant: (0.1f64 / 1.5).asin(),
            }),
            modes: Some(BridgeModes::analytic(AnalyticBeam::typical(24.0, 1, 200.0))),
            consist,
            ..RunOptions::default()
        };
        (c, o)
    }

    #[test]
    fn same_seed_same_result_bitwise_and_other_seed_differs() {
        let (c, o) = small(60.0, Some(5));
        let a = simulate_with(&c, &o, &mut |_, _| {}).unwrap();
        let b = simulate_with(&c, &o, &mut |_, _| {}).unwrap();
        assert_eq!(a.result.midspan_lateral_disp, b.result.midspan_lateral_disp);
        assert_eq!(a.result.midspan_vertical_acc, b.result.midspan_vertical_acc);
        let mut c2 = c.clone();
        c2.irregularity.as_mut().unwrap().seed = 4;
        let d = simulate_with(&c2, &o, &mut |_, _| {}).unwrap();
        assert_ne!(a.result.midspan_lateral_acc, d.result.midspan_lateral_acc);
    }

    #[test]
    fn vehicle_window_matches_integrating_every_vehicle_0p1pct() {
        // Reference: the same run with every vehicle integrated over the whole run. No
        // bridge response depends on a vehicle after it has left; 100 m of settling before
        // the bridge must leave every peak bridge response within 0.1 % (a tenth of the
        // 1 % step-halving criterion of `verify`). Default 21-vehicle train, so that most
        // vehicles enter the window during the run.
        let (mut c, mut o) = small(60.0, Some(5));
        c.irregularity = Some(IrregularityParams::fra(5, 2000.0, 3));
        o.consist = Consist::default_train();
        let window = simulate_with(&c, &o, &mut |_, _| {}).unwrap();
        o.settings.vehicle_window = false;
        let full = simulate_with(&c, &o, &mut |_, _| {}).unwrap();
        let all = |r: &SimulationOutput| -> Vec<f64> {
            let s = &r.result;
            s.midspan_lateral_disp
                .iter()
                .chain(&s.midspan_lateral_acc)
                .chain(&s.midspan_vertical_acc)
                .chain(&r.midspan_vertical_disp)
                .map(|p| p.abs_max())
                .collect()
        };
        for (a, b) in all(&window).iter().zip(all(&full)) {
            assert!((a - b).abs() <= 1e-3 * b, "{a} vs {b}");
        }
    }

    #[test]
    fn stable_at_80_kmh_class_5_with_converged_coupling() {
        // Acceptance: no instability at 80 km/h with class-5 irregularity; every step's
        // coupling converged; responses of physical size (< 10 mm lateral, < 5 m/s²).
        let (c, o) = small(80.0, Some(5));
        let r = simulate_with(&c, &o, &mut |_, _| {}).unwrap();
        assert_eq!(r.unconverged_steps, 0);
        let lat = r.result.midspan_lateral_disp[0].abs_max();
        let acc = r.result.midspan_vertical_acc[0].abs_max();
        assert!(lat.is_finite() && lat < 0.01 && lat > 0.0, "{lat}");
        assert!(acc.is_finite() && acc < 5.0, "{acc}");
        assert!(r.safety.carbody_lateral_acc < 5.0);
    }

    #[test]
    fn generic_iterative_master_matches_in_process_loop_1pct() {
        // The same two subsystems through curvebridge_cosim::System (save/restore, every
        // output connected by name): peak midspan responses agree with simulate's loop.
        let (c, o) = small(60.0, None);
        let inproc = simulate_with(&c, &o, &mut |_, _| {}).unwrap();
        let mut train = TrainSubsystem::new(o.consist.clone());
        let n = train.n_wheelsets();
        let mut bridge =
            BridgeSubsystem::with_modes(o.geometry.clone().unwrap(), o.modes.clone().unwrap(), n);
        let s0 = 200.0 - o.settings.approach_m;
        let setp = |s: &mut dyn Subsystem, name: &str, x: f64| {
            curvebridge_cosim::set_real_by_name(s, name, x).unwrap();
        };
        setp(&mut train, "speed_kmh", 60.0);
        setp(&mut train, "start_chainage_m", s0);
        setp(&mut bridge, "speed_kmh", 60.0);
        setp(&mut bridge, "irregularity_fade_start_m", s0);
        let comps: Vec<Box<dyn Subsystem>> = vec![Box::new(train), Box::new(bridge)];
        let conns = coupling_connections(&comps);
        assert_eq!(conns.len(), 12 * n);
        let mut sys = System::new(comps, conns).unwrap();
        let h = 1e-3;
        sys.initialize(0.0, Some(inproc.result.steps as f64 * h))
            .unwrap();
        let vd = sys.components[1]
            .variables()
            .iter()
            .find(|v| v.name == "span[0].midspan_vertical_disp_peak")
            .unwrap()
            .value_reference;
        let vl = sys.components[1]
            .variables()
            .iter()
            .find(|v| v.name == "span[0].midspan_lateral_disp")
            .unwrap()
            .value_reference;
        let (mut lmax, mut lmin) = (f64::MIN, f64::MAX);
        for k in 0..inproc.result.steps {
            sys.step(
                k as f64 * h,
                h,
                Algorithm::Iterative {
                    tolerance: 1e-6,
                    max_iterations: 20,
                },
            )
            .unwrap();
            let mut x = [0.0];
            sys.components[1].get_real(&[vl], &mut x).unwrap();
            lmax = lmax.max(x[0]);
            lmin = lmin.min(x[0]);
        }
        let mut peak = [0.0];
        sys.components[1].get_real(&[vd], &mut peak).unwrap();
        let want_v = inproc.midspan_vertical_disp[0].abs_max();
        assert!(
            (peak[0] - want_v).abs() / want_v < 0.01,
            "{} vs {want_v}",
            peak[0]
        );
        let want_l = &inproc.result.midspan_lateral_disp[0];
        assert!(
            (lmax - want_l.max).abs() / want_l.abs_max() < 0.01,
            "{lmax} vs {}",
            want_l.max
        );
        assert!(
            (lmin - want_l.min).abs() / want_l.abs_max() < 0.01,
            "{lmin} vs {}",
            want_l.min
        );
    }
}
