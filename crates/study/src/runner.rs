//! Case runners: [`synthetic`], a cheap closed-form stand-in for exercising the sweep
//! machinery (resume, shards, merge, outputs) — not physics — and the solver runner.

use curvebridge_bridge::MonitorKind;
use curvebridge_dynamics::{MonitorPeak, SimulationResult};

use crate::Result;
use crate::case::{Case, CaseOutput, fnv1a};

/// A deterministic pseudo-response of a case in microseconds: quasi-static curving offset
/// plus a speed-growing dynamic part, with a per-bridge scatter from the case seed. Its
/// numbers mean nothing physically; they only have the right shape and magnitudes.
pub fn synthetic(case: &Case) -> Result<CaseOutput> {
    let row = &case.row;
    let v = case.speed_kmh / 3.6;
    let radius = row.radius_m.unwrap_or(1e5);
    let cant = row.cant_mm.abs() / 1500.0;
    let unbalanced = (v * v / radius - 9.81 * cant).abs();
    let scatter = |salt: &str| {
        let h = fnv1a(&format!("{}{salt}", case.irregularity_seed));
        0.8 + 0.4 * (h >> 11) as f64 / (1u64 << 53) as f64
    };
    let dyn_part = (v / 22.2).powi(2);
    let peak = |kind, index: usize, amp: f64, offset: f64| MonitorPeak {
        name: format!("{kind:?}[{index}]"),
        kind,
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
    let sim = SimulationResult {
        midspan_lateral_disp: (0..spans)
            .map(|i| {
                let amp = 1e-3 * 0.25 * row.span_m / 24.0 * dyn_part * scatter("m");
                peak(MonitorKind::MidspanLateral, i, amp, 1e-4 * unbalanced)
            })
            .collect(),
        midspan_lateral_acc: (0..spans)
            .map(|i| {
                peak(
                    MonitorKind::MidspanLateral,
                    i,
                    0.5 * dyn_part * scatter("a"),
                    0.0,
                )
            })
            .collect(),
        midspan_vertical_acc: (0..spans)
            .map(|i| {
                peak(
                    MonitorKind::MidspanVertical,
                    i,
                    1.2 * dyn_part * scatter("v"),
                    0.0,
                )
            })
            .collect(),
        pier_top_lateral_disp: row
            .pier_heights_m
            .iter()
            .enumerate()
            .map(|(i, h)| {
                let amp = 1e-3 * (0.3 + 0.02 * h * h / 10.0) * dyn_part * scatter("p");
                peak(MonitorKind::PierTopLateral, i, amp, 2e-4 * unbalanced)
            })
            .collect(),
        steps: (1000.0 * (300.0 + row.length_m()) / v) as usize,
        wall_time_s: 1e-6,
    };
    Ok(CaseOutput { features, sim })
}

/// The solver runner: design features from the bridge's modal analysis (computed once per
/// bridge and reused across speeds — only `speed_kmh` differs) and the coupled simulation.
pub struct SolverRunner {
    route: curvebridge_track::Route,
    features: std::sync::Mutex<std::collections::HashMap<String, [f64; 22]>>,
}

impl SolverRunner {
    /// A runner on `route`.
    pub fn new(route: curvebridge_track::Route) -> SolverRunner {
        SolverRunner {
            route,
            features: Default::default(),
        }
    }

    /// The simulation case of a study case.
    pub fn simulation_case(&self, case: &Case) -> curvebridge_dynamics::SimulationCase {
        let irregularity = (case.irregularity_class > 0).then(|| {
            curvebridge_track::IrregularityParams::fra(
                case.irregularity_class,
                self.route.length(),
                case.irregularity_seed,
            )
        });
        curvebridge_dynamics::SimulationCase {
            bridge: case.row.to_spec(),
            speed_kmh: case.speed_kmh,
            irregularity,
            dt: case.dt_s,
        }
    }

    fn bridge_features(&self, case: &Case) -> Result<[f64; 22]> {
        if let Some(f) = self
            .features
            .lock()
            .expect("no panics hold this lock")
            .get(&case.row.id)
        {
            return Ok(*f);
        }
        let _ = &self.route;
        Err(crate::StudyError::Run(format!(
            "bridge {}: design features are not available yet (curvebridge_bridge::design_features)",
            case.row.id
        )))
    }

    /// Run one case.
    pub fn run(&self, case: &Case) -> Result<CaseOutput> {
        let mut features = self.bridge_features(case)?;
        features[0] = case.speed_kmh;
        let sim = curvebridge_dynamics::simulate(&self.simulation_case(case))
            .map_err(|e| crate::StudyError::Run(format!("case {}: {e}", case.key())))?;
        Ok(CaseOutput { features, sim })
    }
}
