//! `curvebridge simulate`: one coupled train–bridge run. The bridge comes from the
//! inventory (`--bridge ID [--inventory FILE] [--route FILE]`) or is
//! described on a single left-hand curve (`--span --pier-height --radius [--spans]`).
//! Prints the peak responses (mm and m/s² at this edge, units in the key names), the
//! running-safety indices, wall time and steps; `--out` writes the time histories.

use super::source::{BridgeSource, TestCurve};
use anyhow::Context;
use curvebridge_dynamics::{
    Consist, MonitorPeak, RunOptions, SafetyPeaks, SimulationCase, SimulationOutput, Speed,
};
use curvebridge_track::IrregularityParams;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;

/// Arguments of `curvebridge simulate`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  curvebridge simulate --span 32 --pier-height 20 --radius 400 --speed 60 --json\n  curvebridge simulate --bridge B07 --speed 80 --irregularity-class 5 --seed 3 --out history.csv\n  curvebridge simulate --bridge R400 --json   # the shipped system's case (80 km/h, class 5, seed 1)\n  curvebridge simulate --span 24 --pier-height 12 --radius 500 --spans 3 --speed 40 --train my-train.toml"
)]
pub struct Args {
    /// The bridge: `--bridge ID` of the inventory or `--span …` on a test curve.
    #[command(flatten)]
    pub source: BridgeSource,
    /// Train speed (km/h) [default for the shipped bridge R400: the shipped case's
    /// 80 km/h; required otherwise].
    #[arg(long, allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Consist TOML (default: DF4 + 10 loaded + 10 empty C62).
    #[arg(long)]
    pub train: Option<PathBuf>,
    /// FRA irregularity class 1–6, 0 for none.
    #[arg(long, default_value_t = 5)]
    pub irregularity_class: u8,
    /// Seed of the irregularity.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Time step (s).
    #[arg(long, default_value_t = 0.001)]
    pub dt: f64,
    /// Write the time histories as CSV (header with units).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Integrate every vehicle over the whole run instead of only from 100 m before the
    /// bridge until it has left it (same bridge responses within 0.01 %, slower; the
    /// running-safety peaks then cover the whole run).
    #[arg(long)]
    pub whole_train: bool,
    /// Every vehicle runs its own approach, instead of each one equal to a vehicle ahead
    /// of it starting 5 m before the bridge from that one's recorded state (peaks within
    /// 0.1 %, about 30 % slower).
    #[arg(long)]
    pub own_approach: bool,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(serde::Serialize)]
struct SpanOut {
    index: usize,
    midspan_lateral_disp_max_mm: f64,
    midspan_lateral_disp_min_mm: f64,
    midspan_lateral_amplitude_mm: f64,
    midspan_lateral_acc_max_abs_m_per_s2: f64,
    midspan_vertical_acc_max_abs_m_per_s2: f64,
    midspan_vertical_disp_max_abs_mm: f64,
}

#[derive(serde::Serialize)]
struct PierOut {
    index: usize,
    top_lateral_disp_max_mm: f64,
    top_lateral_disp_min_mm: f64,
    top_lateral_amplitude_mm: f64,
}

#[derive(serde::Serialize)]
struct SafetyOut {
    #[serde(flatten)]
    peaks: SafetyCore,
    /// Wheel-steps where tight contact would have needed tension (0 on good track).
    contact_loss_wheel_steps: f64,
    /// The first loss of contact of each wheel that lost it.
    contact_losses: Vec<ContactLossOut>,
    /// The same maxima per vehicle type (in the order the train first has them).
    by_vehicle: Vec<VehicleSafetyOut>,
}

/// Running-safety maxima (physical wheel loads).
#[derive(serde::Serialize)]
struct SafetyCore {
    derailment_coefficient: f64,
    wheel_unloading_ratio: f64,
    wheelset_lateral_force_kn: f64,
    carbody_lateral_acc_m_per_s2: f64,
    carbody_vertical_acc_m_per_s2: f64,
}

impl SafetyCore {
    fn of(s: &SafetyPeaks) -> SafetyCore {
        SafetyCore {
            derailment_coefficient: s.derailment_coefficient,
            wheel_unloading_ratio: s.wheel_unloading,
            wheelset_lateral_force_kn: 1e-3 * s.wheelset_lateral_force_n,
            carbody_lateral_acc_m_per_s2: s.carbody_lateral_acc,
            carbody_vertical_acc_m_per_s2: s.carbody_vertical_acc,
        }
    }
}

#[derive(serde::Serialize)]
struct VehicleSafetyOut {
    vehicle: String,
    #[serde(flatten)]
    peaks: SafetyCore,
}

/// Per-vehicle maxima grouped by vehicle name, first appearance first.
fn by_vehicle(consist: &Consist, per: &[SafetyPeaks]) -> Vec<VehicleSafetyOut> {
    let mut groups: Vec<(String, SafetyPeaks)> = Vec::new();
    for (v, p) in consist.vehicles.iter().zip(per) {
        match groups.iter_mut().find(|(n, _)| *n == v.name) {
            Some((_, g)) => *g = g.max(*p),
            None => groups.push((v.name.clone(), *p)),
        }
    }
    groups
        .into_iter()
        .map(|(vehicle, p)| VehicleSafetyOut {
            vehicle,
            peaks: SafetyCore::of(&p),
        })
        .collect()
}

#[derive(serde::Serialize)]
struct ContactLossOut {
    t_s: f64,
    wheelset: usize,
    side: &'static str,
}

#[derive(serde::Serialize)]
struct Report {
    bridge_id: String,
    speed_kmh: f64,
    irregularity_class: u8,
    seed: u64,
    dt_s: f64,
    train: String,
    spans: Vec<SpanOut>,
    piers: Vec<PierOut>,
    safety: SafetyOut,
    steps: usize,
    wall_time_s: f64,
    mean_coupling_iterations: f64,
    max_coupling_iterations: usize,
    unconverged_steps: usize,
}

fn find(list: &[MonitorPeak], i: usize) -> Option<&MonitorPeak> {
    list.iter().find(|p| p.index == i)
}

fn report(args: &Args, id: &str, consist: &Consist, o: &SimulationOutput) -> Report {
    let r = &o.result;
    let spans = r
        .midspan_lateral_disp
        .iter()
        .map(|d| SpanOut {
            index: d.index,
            midspan_lateral_disp_max_mm: 1e3 * d.max,
            midspan_lateral_disp_min_mm: 1e3 * d.min,
            midspan_lateral_amplitude_mm: 0.5e3 * (d.max - d.min),
            midspan_lateral_acc_max_abs_m_per_s2: find(&r.midspan_lateral_acc, d.index)
                .map_or(0.0, |p| p.abs_max()),
            midspan_vertical_acc_max_abs_m_per_s2: find(&r.midspan_vertical_acc, d.index)
                .map_or(0.0, |p| p.abs_max()),
            midspan_vertical_disp_max_abs_mm: 1e3
                * find(&o.midspan_vertical_disp, d.index).map_or(0.0, |p| p.abs_max()),
        })
        .collect();
    let piers = r
        .pier_top_lateral_disp
        .iter()
        .map(|p| PierOut {
            index: p.index,
            top_lateral_disp_max_mm: 1e3 * p.max,
            top_lateral_disp_min_mm: 1e3 * p.min,
            top_lateral_amplitude_mm: 0.5e3 * (p.max - p.min),
        })
        .collect();
    let s = &o.safety;
    Report {
        bridge_id: id.to_string(),
        speed_kmh: args.speed.unwrap_or(f64::NAN),
        irregularity_class: args.irregularity_class,
        seed: args.seed,
        dt_s: args.dt,
        train: consist.name.clone(),
        spans,
        piers,
        safety: SafetyOut {
            peaks: SafetyCore::of(s),
            contact_loss_wheel_steps: s.contact_loss_steps,
            contact_losses: o
                .contact_losses
                .iter()
                .map(|l| ContactLossOut {
                    t_s: l.t_s,
                    wheelset: l.wheelset,
                    side: l.side,
                })
                .collect(),
            by_vehicle: by_vehicle(consist, &o.vehicle_safety),
        },
        steps: r.steps,
        wall_time_s: r.wall_time_s,
        mean_coupling_iterations: o.mean_coupling_iterations,
        max_coupling_iterations: o.max_coupling_iterations,
        unconverged_steps: o.unconverged_steps,
    }
}

fn write_history(path: &PathBuf, o: &SimulationOutput) -> anyhow::Result<()> {
    let file =
        std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut w = std::io::BufWriter::new(file);
    write!(w, "t_s")?;
    for c in &o.history {
        write!(w, ",{}", c.name)?;
    }
    writeln!(w)?;
    for (k, t) in o.time_s.iter().enumerate() {
        write!(w, "{t:.6}")?;
        for c in &o.history {
            write!(w, ",{:.6e}", c.values[k])?;
        }
        writeln!(w)?;
    }
    w.flush()
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// Run `curvebridge simulate`.
pub fn run(mut args: Args) -> anyhow::Result<()> {
    let shipped = curvebridge_fmu_bridge_model::SHIPPED_CASE;
    let speed_kmh = match args.speed {
        Some(v) => v,
        None if args.source.is_shipped_bridge() => shipped.speed_kmh,
        None => anyhow::bail!("--speed KMH is required (the shipped bridge R400 defaults to 80)"),
    };
    args.speed = Some(speed_kmh);
    let speed = Speed::from_kmh(speed_kmh).map_err(|e| anyhow::anyhow!("--speed: {e}"))?;
    if args.irregularity_class > 6 {
        anyhow::bail!(
            "--irregularity-class {} is not 0 (none) or an FRA class 1–6",
            args.irregularity_class
        );
    }
    let mut opts = RunOptions::default();
    opts.settings.vehicle_window = !args.whole_train;
    opts.settings.share_approach = !args.own_approach;
    let (spec, route) = args.source.resolve(&TestCurve {
        spans: 2,
        pier_height_m: 20.0,
        radius_m: None,
        id: |spec, pier_height, radius| format!("L{}-H{pier_height}-R{radius}", spec.span_m),
    })?;
    opts.route = route;
    if let Some(p) = &args.train {
        opts.consist = Consist::from_file(p)?;
    }
    opts.record_history = args.out.is_some();
    opts.settings.dt = args.dt;
    let mut case = SimulationCase::new(spec.clone(), speed);
    if args.irregularity_class > 0 {
        // The whole route, as the study and the bridge FMU generate it (the bridge
        // subsystem extends the sample if the run reaches beyond).
        let length = opts.route.length();
        case.irregularity = Some(IrregularityParams::fra(
            args.irregularity_class,
            length,
            args.seed,
        ));
    }
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new(1);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} simulate [{bar:40}] {pos}/{len} steps ({eta})",
            )
            .expect("valid template")
            .progress_chars("=> "),
        );
        b
    });
    let out = curvebridge_dynamics::simulate_with(&case, &opts, &mut |done, total| {
        if let Some(b) = &bar {
            b.set_length(total as u64);
            b.set_position(done as u64);
        }
    })?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    if let Some(p) = &args.out {
        write_history(p, &out)?;
    }
    let rep = report(&args, &spec.id, &opts.consist, &out);
    if args.json {
        super::print_json(&rep)?;
    } else {
        println!(
            "bridge {} at {} km/h, {} ({} steps, {:.2} s wall)",
            rep.bridge_id, rep.speed_kmh, rep.train, rep.steps, rep.wall_time_s
        );
        for s in &rep.spans {
            println!(
                "  span {}: midspan lateral {:+.3} / {:+.3} mm, lateral acc {:.3} m/s², vertical acc {:.3} m/s², vertical disp {:.3} mm",
                s.index,
                s.midspan_lateral_disp_min_mm,
                s.midspan_lateral_disp_max_mm,
                s.midspan_lateral_acc_max_abs_m_per_s2,
                s.midspan_vertical_acc_max_abs_m_per_s2,
                s.midspan_vertical_disp_max_abs_mm
            );
        }
        for p in &rep.piers {
            println!(
                "  pier {}: top lateral {:+.3} / {:+.3} mm",
                p.index, p.top_lateral_disp_min_mm, p.top_lateral_disp_max_mm
            );
        }
        let s = &rep.safety.peaks;
        println!(
            "  train: Q/P {:.3}, ΔP/P {:.3}, wheelset lateral force {:.1} kN, carbody acc lateral {:.3} / vertical {:.3} m/s²",
            s.derailment_coefficient,
            s.wheel_unloading_ratio,
            s.wheelset_lateral_force_kn,
            s.carbody_lateral_acc_m_per_s2,
            s.carbody_vertical_acc_m_per_s2
        );
        let s = &rep.safety;
        if let Some(l) = s.contact_losses.first() {
            println!(
                "  loss of contact: {} wheel-steps; first at t = {:.3} s, wheelset {}, {} wheel",
                s.contact_loss_wheel_steps, l.t_s, l.wheelset, l.side
            );
        }
        if let Some(p) = &args.out {
            println!("  time histories: {}", p.display());
        }
    }
    Ok(())
}
