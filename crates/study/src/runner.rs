//! Case runners: [`synthetic`], a cheap closed-form stand-in for exercising the sweep
//! machinery (resume, shards, merge, outputs) — not physics — and the solver runner.

use std::sync::{Arc, Mutex, OnceLock};

use crate::case::{Case, CaseOutput, Peak, Responses, fnv1a};
use crate::{Result, StudyError};
use curvebridge_bridge::DesignFeatures;

/// A deterministic pseudo-response of a case in microseconds: quasi-static curving offset
/// plus a speed-growing dynamic part, with a scatter from each realisation's seed. Its
/// numbers mean nothing physically; they only have the right shape and magnitudes.
pub fn synthetic(case: &Case) -> Result<CaseOutput> {
    let mut seeds = case.irregularity_seeds();
    let first = synthetic_on(case, seeds.next().expect("realisation 0"));
    Ok(CaseOutput {
        features: first.0,
        responses: first.1,
        more_responses: seeds.map(|s| synthetic_on(case, s).1).collect(),
    })
}

/// [`synthetic`] on the realisation of irregularity seed `seed`.
fn synthetic_on(case: &Case, seed: u64) -> (DesignFeatures, Responses) {
    let row = &case.row;
    let v = case.speed_kmh / 3.6;
    let radius = row.radius_m.unwrap_or(1e5);
    let cant = row.cant_mm.abs() / 1500.0;
    let unbalanced = (v * v / radius - 9.81 * cant).abs();
    let scatter = |salt: &str| {
        let h = fnv1a(&format!("{seed}{salt}"));
        0.8 + 0.4 * (h >> 11) as f64 / (1u64 << 53) as f64
    };
    let dyn_part = (v / 22.2).powi(2);
    let peak = |kind: &str, index: usize, amp: f64, offset: f64| Peak {
        name: format!("{kind}[{index}]"),
        index,
        max: offset + amp,
        min: offset - amp,
    };
    let spans = row.n_spans;
    let mut features = [0.0; 22];
    features[0] = case.speed_kmh;
    features[1] = row.span_m;
    features[2] = row.max_pier_height_m();
    features[3] = radius;
    for (i, f) in features.iter_mut().enumerate().skip(4) {
        *f = (i as f64) * 40.0 / row.span_m;
    }
    let responses = Responses {
        midspan_lateral_disp: (0..spans)
            .map(|i| {
                let amp = 1e-3 * 0.25 * row.span_m / 24.0 * dyn_part * scatter("m");
                peak("midspan_lateral", i, amp, 1e-4 * unbalanced)
            })
            .collect(),
        midspan_lateral_acc: (0..spans)
            .map(|i| peak("midspan_lateral", i, 0.5 * dyn_part * scatter("a"), 0.0))
            .collect(),
        midspan_vertical_acc: (0..spans)
            .map(|i| peak("midspan_vertical", i, 1.2 * dyn_part * scatter("v"), 0.0))
            .collect(),
        pier_top_lateral_disp: row
            .pier_heights_m
            .iter()
            .enumerate()
            .map(|(i, h)| {
                let amp = 1e-3 * (0.3 + 0.02 * h * h / 10.0) * dyn_part * scatter("p");
                peak("pier_top", i, amp, 2e-4 * unbalanced)
            })
            .collect(),
        steps: (1000.0 * (300.0 + row.length_m()) / v) as usize,
        wall_time_s: 1e-6,
    };
    (DesignFeatures(features), responses)
}

/// A bridge solved once for all its speeds: the design features (feature 0, the speed,
/// is the case's) and the modes the simulation runs on, both from one modal analysis.
///
/// Everything is built in the bridge's own stretch of line ([`crate::setup::case_window`]):
/// a window of the route with the first abutment at a chainage that does not depend on
/// where the bridge stands, so bridges of equal design on equal track get bit-identical
/// models and runs.
#[derive(Debug)]
struct SolvedBridge {
    features: DesignFeatures,
    modes: curvebridge_dynamics::BridgeModes,
    /// The bridge's window of the route, and the row placed in it.
    window: curvebridge_track::Route,
    local_row: crate::InventoryRow,
}

/// A bridge's solution, computed once by whichever worker needs it first.
type SolvedCell = OnceLock<Result<Arc<SolvedBridge>, String>>;

/// The solver runner: the coupled simulation (`curvebridge_dynamics::simulate_with`) of
/// the train over the bridge, on modes and with design features from one modal analysis
/// per bridge, shared across its speeds.
pub struct SolverRunner {
    route: curvebridge_track::Route,
    consist: curvebridge_dynamics::Consist,
    settings: curvebridge_dynamics::SolverSettings,
    /// The solved bridges of the last few bridges run (cases are bridge-major, so a
    /// bridge's five speeds share one analysis); bounded to keep memory flat.
    solved: Mutex<Vec<(String, Arc<SolvedCell>)>>,
    /// Irregularity samples shared by the speeds of one bridge.
    irregularity: Arc<curvebridge_dynamics::IrregularityCache>,
}

/// Bridges whose solution and irregularity are kept at once (a few per worker thread).
const CACHED_BRIDGES: usize = 8;

impl SolverRunner {
    /// A runner on `route` with the train `consist` (`None`: the seed's default train).
    pub fn new(
        route: curvebridge_track::Route,
        consist: Option<curvebridge_dynamics::Consist>,
    ) -> SolverRunner {
        SolverRunner {
            route,
            consist: consist.unwrap_or_else(curvebridge_dynamics::Consist::default_train),
            settings: crate::setup::solver_settings(),
            solved: Default::default(),
            irregularity: Arc::new(curvebridge_dynamics::IrregularityCache::new(CACHED_BRIDGES)),
        }
    }

    /// The runner of a study: its route, and its train file when the config names one.
    pub fn for_study(study: &crate::sweep::Study) -> Result<SolverRunner> {
        let consist = match (&study.config.train, &study.train_text) {
            (Some(path), Some(text)) => Some(
                curvebridge_dynamics::Consist::from_toml_str(
                    text,
                    &path.display().to_string(),
                    path.parent(),
                )
                .map_err(|e| StudyError::Input(e.to_string()))?,
            ),
            _ => None,
        };
        Ok(SolverRunner::new(study.route.clone(), consist))
    }

    /// The simulation case of a study case on its realisation of irregularity seed `seed`
    /// (its speed checked here, where it enters; the irregularity laid as `setup` says).
    fn simulation_case(
        &self,
        case: &Case,
        solved: &SolvedBridge,
        seed: u64,
    ) -> Result<curvebridge_dynamics::SimulationCase> {
        let speed = curvebridge_dynamics::Speed::from_kmh(case.speed_kmh)
            .map_err(|e| StudyError::Run(format!("case {}: {e}", case.key())))?;
        let local = &solved.local_row;
        let mut sim = curvebridge_dynamics::SimulationCase::new(local.to_spec(), speed);
        // The sample keeps the full route's length (one grid for every bridge); its origin
        // moves with the abutment into the window (exact: the layout's offset from the
        // abutment is a whole number of metres).
        sim.irregularity =
            crate::setup::irregularity_params(case, seed, self.route.length()).map(|mut p| {
                p.origin_m = local.start_chainage_m
                    + (case.irregularity_origin_m - case.row.start_chainage_m);
                p
            });
        Ok(sim)
    }

    /// The solver options of a case: its bridge's window of this runner's route and its
    /// modes, the train and settings at the case's time step.
    fn run_options(
        &self,
        case: &Case,
        solved: &SolvedBridge,
        history: bool,
    ) -> curvebridge_dynamics::RunOptions {
        let mut settings = self.settings.clone();
        settings.dt = case.dt_s;
        curvebridge_dynamics::RunOptions {
            route: solved.window.clone(),
            modes: Some(solved.modes.clone()),
            consist: self.consist.clone(),
            settings,
            record_history: history,
            irregularity_cache: Some(self.irregularity.clone()),
            ..Default::default()
        }
    }

    /// The case's bridge solved once: one modal analysis gives the design features and
    /// the modes `simulate` would compute, shared by the cases of one bridge.
    fn solved(&self, case: &Case) -> Result<Arc<SolvedBridge>> {
        let cell = {
            // A panic elsewhere cannot leave the list half-updated: take it as it is.
            let mut held = self.solved.lock().unwrap_or_else(|e| e.into_inner());
            match held.iter().find(|(id, _)| *id == case.row.id) {
                Some((_, c)) => c.clone(),
                None => {
                    if held.len() >= CACHED_BRIDGES {
                        held.remove(0);
                    }
                    let c = Arc::new(SolvedCell::new());
                    held.push((case.row.id.clone(), c.clone()));
                    c
                }
            }
        };
        cell.get_or_init(|| {
            let (window, local_row) =
                crate::setup::case_window(&self.route, &case.row, self.consist.length_m())
                    .map_err(|e| format!("bridge {}: {e}", case.row.id))?;
            let spec = local_row.to_spec();
            let analysis = curvebridge_bridge::analyse(&spec, &window, &self.settings.modal)
                .map_err(|e| format!("bridge {}: modal analysis: {e}", case.row.id))?;
            let features = curvebridge_bridge::features::features_of(&analysis, &spec, 0.0)
                .map_err(|e| format!("bridge {}: modal analysis: {e}", case.row.id))?;
            Ok(Arc::new(SolvedBridge {
                features,
                modes: curvebridge_dynamics::BridgeModes::Fe(analysis.basis),
                window,
                local_row,
            }))
        })
        .clone()
        .map_err(|e| StudyError::Run(format!("case {}: {e}", case.key())))
    }

    /// The 22 design features of the case's bridge at the case's speed.
    pub fn features(&self, case: &Case) -> Result<DesignFeatures> {
        Ok(self.solved(case)?.features.at_speed(case.speed_kmh))
    }

    /// Run one case on each of its realisations.
    pub fn run(&self, case: &Case) -> Result<CaseOutput> {
        let features = self.features(case)?;
        let mut runs = case.irregularity_seeds().map(|seed| {
            self.simulate_on(case, seed, false)
                .map(|out| responses_of(&out.result))
        });
        let responses = runs.next().expect("realisation 0")?;
        Ok(CaseOutput {
            features,
            responses,
            more_responses: runs.collect::<Result<_>>()?,
        })
    }

    /// Simulate one case on realisation 0, with its time histories when `history` is set.
    pub fn simulate(
        &self,
        case: &Case,
        history: bool,
    ) -> Result<curvebridge_dynamics::SimulationOutput> {
        self.simulate_on(case, case.irregularity_seed, history)
    }

    /// Simulate one case on the realisation of irregularity seed `seed`.
    fn simulate_on(
        &self,
        case: &Case,
        seed: u64,
        history: bool,
    ) -> Result<curvebridge_dynamics::SimulationOutput> {
        let solved = self.solved(case)?;
        curvebridge_dynamics::simulate_with(
            &self.simulation_case(case, &solved, seed)?,
            &self.run_options(case, &solved, history),
            &mut |_, _| {},
        )
        .map_err(|e| StudyError::Run(format!("case {}: {e}", case.key())))
    }
}

/// The checked responses of a simulation result.
pub fn responses_of(sim: &curvebridge_dynamics::SimulationResult) -> Responses {
    let peaks = |list: &[curvebridge_dynamics::MonitorPeak]| -> Vec<Peak> {
        list.iter()
            .map(|p| Peak {
                name: p.name.clone(),
                index: p.index,
                max: p.max,
                min: p.min,
            })
            .collect()
    };
    Responses {
        midspan_lateral_disp: peaks(&sim.midspan_lateral_disp),
        midspan_lateral_acc: peaks(&sim.midspan_lateral_acc),
        midspan_vertical_acc: peaks(&sim.midspan_vertical_acc),
        pier_top_lateral_disp: peaks(&sim.pier_top_lateral_disp),
        steps: sim.steps,
        wall_time_s: sim.wall_time_s,
    }
}

/// The time histories of a simulation result (needs `record_history`).
pub fn history_of(sim: &curvebridge_dynamics::SimulationOutput) -> Result<crate::history::History> {
    crate::history::History::from_channels(
        sim.time_s.clone(),
        sim.history
            .iter()
            .map(|c| (c.name.clone(), c.values.clone()))
            .collect(),
    )
}
