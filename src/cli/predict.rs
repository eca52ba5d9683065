//! `curvebridge predict`: the performance level of bridges from the learned model, without
//! simulating them. Inputs: a features CSV, or bridges of the inventory (whose frequency
//! features come from a modal analysis, timed separately).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, bail};
use curvebridge_bridge::{FEATURE_NAMES, ModalSettings, design_features};
use curvebridge_learn::input::{FeatureRows, read_feature_csv};
use curvebridge_learn::model::{ModelFile, Predictor};
use curvebridge_track::Route;
use serde::Serialize;

/// Arguments of `curvebridge predict`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  curvebridge predict --model learn/model.json --features new_bridges.csv\n  \
curvebridge predict --model learn/model.json --bridge B07 --speed 70\n  \
curvebridge predict --model learn/model.json --inventory inventory.csv --speed 80 --json"
)]
pub struct Args {
    /// Model file written by `curvebridge learn`.
    #[arg(long)]
    pub model: PathBuf,
    /// Predict every bridge of this inventory CSV (or, with --bridge, look the id up in it).
    #[arg(long, conflicts_with = "features")]
    pub inventory: Option<PathBuf>,
    /// Predict one bridge of the inventory (the embedded one unless --inventory is given).
    #[arg(long, conflicts_with = "features")]
    pub bridge: Option<String>,
    /// CSV with a column per model feature (and optionally bridge_id), one bridge a row.
    #[arg(long)]
    pub features: Option<PathBuf>,
    /// Train speed (km/h); replaces the speed_kmh column of --features.
    #[arg(long)]
    pub speed: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct Prediction {
    bridge_id: String,
    speed_kmh: Option<f64>,
    level: u32,
}

#[derive(Serialize)]
struct Output {
    model: String,
    predictions: Vec<Prediction>,
    /// Mean time of one prediction (µs), over repeated evaluations.
    time_per_prediction_us: f64,
    /// Mean time of the modal analysis giving one bridge's features (ms), if any.
    modal_time_per_bridge_ms: Option<f64>,
}

const SPEED: &str = "speed_kmh";

/// Run `curvebridge predict`.
pub fn run(args: Args) -> anyhow::Result<()> {
    if let Some(v) = args.speed
        && !(v.is_finite() && v > 0.0)
    {
        bail!("--speed {v}: the speed must be a positive number of km/h");
    }
    let model = ModelFile::load(&args.model)?;
    let predictor = Predictor::new(&model);
    let (rows, modal_ms) = match (&args.features, &args.inventory, &args.bridge) {
        (Some(path), _, _) => {
            let fixed = args.speed.map(|v| (SPEED, v));
            (read_feature_csv(path, &predictor.features, fixed)?, None)
        }
        (None, None, None) => {
            bail!("give the bridges to predict: --features CSV, --bridge ID or --inventory FILE")
        }
        (None, inv, id) => {
            let Some(speed) = args.speed else {
                bail!("--speed is required with --bridge / --inventory (km/h)");
            };
            inventory_rows(&predictor, inv.as_ref(), id.as_deref(), speed)?
        }
    };
    let speed_idx = predictor.features.iter().position(|f| f == SPEED);
    let levels: Vec<u32> = rows.values.iter().map(|x| predictor.predict(x)).collect();
    let per_us = time_predictions(&predictor, &rows.values);
    let out = Output {
        model: args.model.display().to_string(),
        predictions: rows
            .ids
            .iter()
            .zip(&rows.values)
            .zip(&levels)
            .map(|((id, x), &level)| Prediction {
                bridge_id: id.clone(),
                speed_kmh: speed_idx.map(|i| x[i]).or(args.speed),
                level,
            })
            .collect(),
        time_per_prediction_us: per_us,
        modal_time_per_bridge_ms: modal_ms,
    };
    if args.json {
        return crate::cli::print_json(&out);
    }
    println!("{:<12} {:>10} {:>6}", "bridge_id", "speed_kmh", "level");
    for p in &out.predictions {
        let v = p
            .speed_kmh
            .map(|v| format!("{v}"))
            .unwrap_or_else(|| "-".into());
        println!("{:<12} {:>10} {:>6}", p.bridge_id, v, p.level);
    }
    println!(
        "\nprediction: {per_us:.2} µs per bridge ({} inputs: {})",
        predictor.n_features(),
        predictor.features.join(", ")
    );
    if let Some(ms) = modal_ms {
        println!(
            "modal analysis for the frequency features: {ms:.1} ms per bridge (not a simulation)"
        );
    }
    Ok(())
}

/// Mean time of one prediction, repeating the whole batch for at least 20 ms.
fn time_predictions(p: &Predictor, xs: &[Vec<f64>]) -> f64 {
    let t = Instant::now();
    let mut n = 0usize;
    let mut sink = 0u32;
    while n == 0 || t.elapsed().as_secs_f64() < 0.02 {
        for x in xs {
            sink = sink.wrapping_add(p.predict(std::hint::black_box(x)));
            n += 1;
        }
    }
    std::hint::black_box(sink);
    t.elapsed().as_secs_f64() * 1e6 / n as f64
}

/// Features of inventory bridges by modal analysis, with its mean time per bridge (ms).
fn inventory_rows(
    p: &Predictor,
    inventory: Option<&PathBuf>,
    id: Option<&str>,
    speed: f64,
) -> anyhow::Result<(FeatureRows, Option<f64>)> {
    let inv = super::source::inventory(inventory.map(|p| p.as_path()))?;
    let where_ = inventory
        .map(|p| p.display().to_string())
        .unwrap_or_else(|| "the embedded inventory".into());
    let rows: Vec<_> = match id {
        Some(id) => vec![
            inv.find(id)
                .with_context(|| format!("bridge `{id}` is not in {where_}"))?,
        ],
        None => inv.rows().iter().collect(),
    };
    let names: Vec<String> = FEATURE_NAMES.iter().map(|s| s.to_string()).collect();
    let idx = p.input_indices(&names).map_err(|f| {
        anyhow::anyhow!("the model needs feature `{f}`, which a modal analysis does not give")
    })?;
    let route = Route::embedded_default();
    let settings = ModalSettings::default();
    let t = Instant::now();
    let mut out = FeatureRows {
        ids: Vec::new(),
        values: Vec::new(),
    };
    for row in &rows {
        let f = design_features(&row.to_spec(), &route, &settings, speed)
            .with_context(|| format!("bridge {}: modal analysis", row.id))?;
        out.ids.push(row.id.clone());
        out.values.push(idx.iter().map(|&j| f.0[j]).collect());
    }
    let ms = t.elapsed().as_secs_f64() * 1e3 / rows.len().max(1) as f64;
    Ok((out, Some(ms)))
}
