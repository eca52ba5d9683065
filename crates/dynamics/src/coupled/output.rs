//! What a coupled run produces: the monitored time series while it runs ([`Recorder`]),
//! and after it the peak statistics, deck accelerations low-pass filtered first
//! (4th-order Butterworth, zero phase, `acceleration_filter_hz`), and the optional
//! time histories.

use crate::filter::filtfilt;
use crate::vehicle::{ContactLoss, SafetyPeaks};
use curvebridge_bridge::MonitorKind;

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
    /// First loss of contact of each wheel that lost it (empty on good track).
    pub contact_losses: Vec<ContactLoss>,
    /// Running-safety indices of each vehicle, front first.
    pub vehicle_safety: Vec<SafetyPeaks>,
    /// Coupling passes: mean and maximum per step.
    pub mean_coupling_iterations: f64,
    pub max_coupling_iterations: usize,
    /// Steps that reached `max_iterations` above the tolerance.
    pub unconverged_steps: usize,
    /// Time column (s) and channels, when `record_history` was set.
    pub time_s: Vec<f64>,
    pub history: Vec<HistoryChannel>,
}

/// Coupling passes over a run.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct CouplingStats {
    pub total: usize,
    pub max: usize,
    pub unconverged: usize,
}

/// The monitor time series of a run (always: the peaks need them), and the time and
/// front-wheelset chainage columns when the histories are kept.
pub(crate) struct Recorder {
    names: Vec<String>,
    series: Vec<Vec<f64>>,
    keep_history: bool,
    time: Vec<f64>,
    front: Vec<f64>,
}

impl Recorder {
    /// A recorder of the monitors `names` over `steps` steps.
    pub fn new(names: Vec<String>, steps: usize, keep_history: bool) -> Recorder {
        let cap = if keep_history { steps + 1 } else { 0 };
        Recorder {
            series: vec![Vec::with_capacity(steps + 1); names.len()],
            names,
            keep_history,
            time: Vec::with_capacity(cap),
            front: Vec::new(),
        }
    }

    /// Record the monitor values at time `t` with the leading wheelset at `front_s`.
    pub fn push(&mut self, t: f64, front_s: f64, monitors: &[f64]) {
        for (k, col) in self.series.iter_mut().enumerate() {
            col.push(monitors[k]);
        }
        if self.keep_history {
            self.time.push(t);
            self.front.push(front_s);
        }
    }

    /// The peaks of every monitor of the `n_spans` spans and their piers (accelerations
    /// low-pass filtered at `filter_hz`, sampled at `1/h`), with the histories if kept.
    pub fn finish(
        mut self,
        n_spans: usize,
        filter_hz: f64,
        h: f64,
        steps: usize,
        safety: SafetyPeaks,
        stats: CouplingStats,
    ) -> SimulationOutput {
        let fs = 1.0 / h;
        let mut out = SimulationOutput {
            result: SimulationResult {
                midspan_lateral_disp: Vec::new(),
                midspan_lateral_acc: Vec::new(),
                midspan_vertical_acc: Vec::new(),
                pier_top_lateral_disp: Vec::new(),
                steps,
                wall_time_s: 0.0,
            },
            midspan_vertical_disp: Vec::new(),
            safety,
            contact_losses: Vec::new(),
            vehicle_safety: Vec::new(),
            mean_coupling_iterations: stats.total as f64 / steps.max(1) as f64,
            max_coupling_iterations: stats.max,
            unconverged_steps: stats.unconverged,
            time_s: std::mem::take(&mut self.time),
            history: Vec::new(),
        };
        if self.keep_history {
            out.history.push(HistoryChannel {
                name: "front_wheelset_s_m".into(),
                values: std::mem::take(&mut self.front),
            });
        }
        for (k, name) in self.names.iter().enumerate() {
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
                filtfilt(&self.series[k], filter_hz, fs)
            } else {
                std::mem::take(&mut self.series[k])
            };
            let p = peak(name, kind, index, &x);
            match target {
                Slot::MidspanLateralDisp => out.result.midspan_lateral_disp.push(p),
                Slot::MidspanLateralAcc => out.result.midspan_lateral_acc.push(p),
                Slot::MidspanVerticalDisp => out.midspan_vertical_disp.push(p),
                Slot::MidspanVerticalAcc => out.result.midspan_vertical_acc.push(p),
                Slot::PierTopLateralDisp => out.result.pier_top_lateral_disp.push(p),
                Slot::PierTopLateralAcc => {}
            }
            if self.keep_history {
                let unit = if is_acc { "m_per_s2" } else { "m" };
                out.history.push(HistoryChannel {
                    name: format!("{name}_{unit}"),
                    values: x,
                });
            }
        }
        out
    }
}

fn peak(name: &str, kind: MonitorKind, index: usize, x: &[f64]) -> MonitorPeak {
    MonitorPeak {
        name: name.to_string(),
        kind,
        index,
        max: x.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        min: x.iter().cloned().fold(f64::INFINITY, f64::min),
    }
}

/// Where a monitor's peak goes in the output.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Slot {
    MidspanLateralDisp,
    MidspanLateralAcc,
    MidspanVerticalDisp,
    MidspanVerticalAcc,
    PierTopLateralDisp,
    PierTopLateralAcc,
}

/// (kind, index, output slot) of a monitor slot name.
fn parse_monitor(name: &str) -> (MonitorKind, usize, Slot) {
    let index = name
        .split(['[', ']'])
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let disp = name.ends_with("_disp");
    if name.starts_with("pier") {
        let slot = if disp {
            Slot::PierTopLateralDisp
        } else {
            Slot::PierTopLateralAcc
        };
        return (MonitorKind::PierTopLateral, index, slot);
    }
    if name.contains("lateral") {
        let slot = if disp {
            Slot::MidspanLateralDisp
        } else {
            Slot::MidspanLateralAcc
        };
        (MonitorKind::MidspanLateral, index, slot)
    } else {
        let slot = if disp {
            Slot::MidspanVerticalDisp
        } else {
            Slot::MidspanVerticalAcc
        };
        (MonitorKind::MidspanVertical, index, slot)
    }
}
