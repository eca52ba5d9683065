//! `curvebridge inventory`: generate the seeded bridge inventory along a route.

use std::path::PathBuf;

use anyhow::Context;
use curvebridge_study::inventory::generate::{DEFAULT_SEED, GeneratorSettings, generate};

/// Arguments of `curvebridge inventory`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:\n  \
    curvebridge inventory                      # the embedded default (seed 2024) on stdout\n  \
    curvebridge inventory --seed 7 --out my-inventory.csv\n  \
    curvebridge inventory --route my-route.toml --count 40 --out inv.csv\n\n\
    Columns: id, start_chainage_m, n_spans, span_m, pier_heights_m (';'-separated), pier_type,\n\
    girder_b2_m, pier_b2_m, delta_h_m, radius_m (empty on a tangent), hand, cant_mm, alignment.")]
pub struct Args {
    /// Seed of the generator (terrain, spans, gaps, Δh); the embedded inventory uses 2024.
    #[arg(long, default_value_t = DEFAULT_SEED)]
    pub seed: u64,
    /// Route TOML to place the bridges on (default: the embedded S-curve).
    #[arg(long)]
    pub route: Option<PathBuf>,
    /// Number of bridges.
    #[arg(long, default_value_t = 80)]
    pub count: usize,
    /// Write the CSV here instead of standard output.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Run `curvebridge inventory`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let route = super::source::route(args.route.as_deref())?;
    let settings = GeneratorSettings {
        seed: args.seed,
        count: args.count,
        ..Default::default()
    };
    let inventory = generate(&route, &settings)?;
    let csv = inventory.to_csv_string();
    match &args.out {
        Some(path) => {
            std::fs::write(path, csv).with_context(|| format!("writing {}", path.display()))?;
            eprintln!("wrote {} bridges to {}", inventory.len(), path.display());
        }
        None => print!("{csv}"),
    }
    Ok(())
}
