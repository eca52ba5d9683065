//! `curvebridge modal`: modal analysis of one bridge — every kept mode's frequency and
//! class, and the 22 design features of seed §3.2 — for a catalogue bridge on a test
//! curve (`--span/--pier-height/--radius/--spans`) or an inventory bridge (`--bridge`).

use super::source::{BridgeSource, TestCurve};
use anyhow::Context;
use curvebridge_bridge::report::{ModalReport, write_mode_shapes_csv};
use curvebridge_bridge::{Analysis, ModalSettings, ModelOptions, Parallelism, features};
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `curvebridge modal`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:\n  \
    curvebridge modal --span 24 --pier-height 12 --radius 400 --json\n  \
    curvebridge modal --span 32 --spans 5 --pier-height 20 --radius 400 --modes-out modes.csv\n  \
    curvebridge modal --bridge B07 --speed 80\n  \
    curvebridge modal --bridge B07 --inventory my-inventory.csv --route my-route.toml")]
pub struct Args {
    /// The bridge: `--bridge ID` of the inventory or `--span …` on a test curve.
    #[command(flatten)]
    pub source: BridgeSource,
    /// Train speed for feature (1) (km/h).
    #[arg(long, value_name = "KMH", default_value_t = 60.0)]
    pub speed: f64,
    /// Keep every mode below this frequency (Hz).
    #[arg(long, value_name = "HZ", default_value_t = ModalSettings::default().cutoff_hz)]
    pub cutoff_hz: f64,
    /// ... but at least this many modes.
    #[arg(long, value_name = "N", default_value_t = ModalSettings::default().min_modes)]
    pub min_modes: usize,
    /// Modal damping ratio of every mode (–).
    #[arg(long, value_name = "ZETA", default_value_t = ModalSettings::default().damping_ratio)]
    pub damping: f64,
    /// Let the eigen solver use all cores (default: one thread).
    #[arg(long)]
    pub parallel: bool,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// Write the mode shapes (CSV: node, x_m, y_m, z_m, per-mode DOFs, part) to FILE.
    #[arg(long, value_name = "FILE")]
    pub modes_out: Option<PathBuf>,
}

/// Run `curvebridge modal`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let (spec, route) = args.source.resolve(&TestCurve {
        spans: 3,
        pier_height_m: 12.0,
        radius_m: Some(400.0),
        id: |spec, _, radius| format!("{}x{}m-R{radius}", spec.n_spans, spec.span_m),
    })?;
    let settings = ModalSettings {
        cutoff_hz: args.cutoff_hz,
        min_modes: args.min_modes,
        damping_ratio: args.damping,
    };
    let options = ModelOptions {
        parallelism: if args.parallel {
            Parallelism::Rayon
        } else {
            Parallelism::Seq
        },
        ..ModelOptions::default()
    };
    curvebridge_bridge::model::validate(&spec, route.length())?;
    let analysis = Analysis::new(&spec, &route, &settings, &options)?;
    let feats = features::features_of(&analysis, &spec, args.speed)?;
    if let Some(path) = &args.modes_out {
        let file =
            std::fs::File::create(path).with_context(|| format!("writing {}", path.display()))?;
        let mut w = std::io::BufWriter::new(file);
        write_mode_shapes_csv(&analysis, &mut w)
            .with_context(|| format!("writing {}", path.display()))?;
    }
    let report = ModalReport::new(&analysis, &spec, &settings, feats, args.speed);
    // Write through a locked handle so a closed pipe (`| head`) is an error, not a panic.
    let mut out = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer_pretty(&mut out, &report)?;
        writeln!(out)?;
    } else {
        write!(out, "{}", report.to_text())?;
    }
    Ok(())
}
