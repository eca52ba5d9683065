//! `curvebridge predict`: the performance level, the evaluation value with its 80 %
//! interval, the probability of exceeding 100 % and the governing response of bridges from
//! the learned model, without simulating them. Inputs: a features CSV, bridges of the
//! inventory, or a design (`--span`, `--spans`, `--pier-heights`, `--radius`) whose 22
//! features come from the same modal analysis as the study's (`curvebridge_bridge::analyse`
//! and `features::features_of`), timed separately; for a design, the sensitivity of the
//! predicted value to span, pier height and radius by finite differences through that
//! modal analysis.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, bail};
use curvebridge_bridge::catalogue::GirderType;
use curvebridge_bridge::{BridgeSpec, FEATURE_NAMES, ModalSettings, design_features, features};
use curvebridge_learn::input::{FeatureRows, read_feature_csv};
use curvebridge_learn::model::{ModelFile, Predictor};
use curvebridge_learn::regress::{RESPONSE_NAMES, RegressionModel, ValuePrediction};
use curvebridge_track::Route;
use serde::Serialize;

use super::source::{BridgeSource, TestCurve};

/// Arguments of `curvebridge predict`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  curvebridge predict --model learn/model.json --features new_bridges.csv\n  \
curvebridge predict --model learn/model.json --bridge B07 --speed 70\n  \
curvebridge predict --model learn/model.json --inventory inventory.csv --speed 80 --json\n  \
curvebridge predict --model learn/model.json --span 24 --spans 3 --pier-heights 12,15 --radius 400 --speed 60\n  \
curvebridge predict --model learn/model.json --span 32 --spans 4 --pier-heights 20 --radius 500 --speeds 40,50,60,70,80"
)]
pub struct Args {
    /// Model file written by `curvebridge learn`.
    #[arg(long)]
    pub model: PathBuf,
    /// Predict every bridge of this inventory CSV (or, with --bridge, look the id up in it).
    #[arg(long, conflicts_with_all = ["features", "span"])]
    pub inventory: Option<PathBuf>,
    /// Predict one bridge of the inventory (the embedded one unless --inventory is given).
    #[arg(long, conflicts_with_all = ["features", "span"])]
    pub bridge: Option<String>,
    /// CSV with a column per model feature (and optionally bridge_id), one bridge a row.
    #[arg(long, conflicts_with = "span")]
    pub features: Option<PathBuf>,
    /// A design: span length of its catalogue girders (16, 20, 24 or 32 m).
    #[arg(long, value_name = "M")]
    pub span: Option<f64>,
    /// A design: number of equal spans (default 3).
    #[arg(long, value_name = "N", requires = "span")]
    pub spans: Option<usize>,
    /// A design: pier heights (m), comma-separated, one per pier in order, or one value for
    /// every pier (default 12).
    #[arg(long, value_name = "M,M,..", value_delimiter = ',', requires = "span")]
    pub pier_heights: Option<Vec<f64>>,
    /// A design: radius of its (left-hand, uncanted test) curve (m; default 400).
    #[arg(long, value_name = "M", requires = "span")]
    pub radius: Option<f64>,
    /// A design: corrected height Δh of the pile foundation (m; default: the inventory's,
    /// 4.0 m, 4.5 m for 32 m spans).
    #[arg(long, value_name = "M", requires = "span")]
    pub delta_h: Option<f64>,
    /// Train speed (km/h); replaces the speed_kmh column of --features.
    #[arg(long, conflicts_with = "speeds")]
    pub speed: Option<f64>,
    /// Several train speeds (km/h, comma-separated): one row per bridge and speed.
    #[arg(long, value_delimiter = ',')]
    pub speeds: Option<Vec<f64>>,
    /// Skip the sensitivity of a design (saves its six further modal analyses).
    #[arg(long)]
    pub no_sensitivity: bool,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct Prediction {
    bridge_id: String,
    speed_kmh: Option<f64>,
    /// Level by the one-vs-rest SVM.
    level: u32,
    /// Predicted evaluation value (%), if the model has a regressor.
    #[serde(skip_serializing_if = "Option::is_none")]
    value_pct: Option<f64>,
    /// Its 80 % interval (%).
    #[serde(skip_serializing_if = "Option::is_none")]
    interval_80_pct: Option<[f64; 2]>,
    /// The 80 % interval of one single-realisation run (%), if the model was trained on
    /// several realisations per case.
    #[serde(skip_serializing_if = "Option::is_none")]
    single_run_interval_80_pct: Option<[f64; 2]>,
    /// P(evaluation value > 100 %).
    #[serde(skip_serializing_if = "Option::is_none")]
    p_exceed_100: Option<f64>,
    /// The response expected to govern.
    #[serde(skip_serializing_if = "Option::is_none")]
    governing: Option<&'static str>,
}

/// Change of the predicted value per unit change of a design parameter.
#[derive(Serialize)]
struct Sensitivity {
    speed_kmh: f64,
    /// Percentage points of the evaluation value per m of span (between catalogue spans).
    per_m_span_pct: Option<f64>,
    /// Percentage points per m of every pier's height.
    per_m_pier_height_pct: Option<f64>,
    /// Percentage points per 100 m of radius.
    per_100m_radius_pct: Option<f64>,
}

#[derive(Serialize)]
struct Output {
    model: String,
    predictions: Vec<Prediction>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    sensitivity: Vec<Sensitivity>,
    /// Mean time of one prediction (µs; level, value, interval, governing), over repeated
    /// evaluations.
    time_per_prediction_us: f64,
    /// Of which the level (SVM) alone (µs).
    time_per_level_us: f64,
    /// Mean time of the modal analysis giving one bridge's features (ms), if any.
    modal_time_per_bridge_ms: Option<f64>,
}

const SPEED: &str = "speed_kmh";

/// Run `curvebridge predict`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let speeds: Option<Vec<f64>> = args
        .speeds
        .clone()
        .or(args.speed.map(|v| vec![v]))
        .map(|v| {
            if let Some(bad) = v.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
                bail!("speed {bad}: a speed must be a positive number of km/h");
            }
            Ok(v)
        })
        .transpose()?;
    let model = ModelFile::load(&args.model)?;
    let predictor = Predictor::new(&model);
    let mut reg = model.regression.as_ref();
    let names: Vec<String> = FEATURE_NAMES.iter().map(|s| s.to_string()).collect();
    let mut sensitivity = Vec::new();
    let (rows, modal_ms) = match (&args.features, &args.inventory, &args.bridge, args.span) {
        (Some(path), _, _, _) => {
            // Read every feature the level and the value need; a file with the level's
            // inputs only gets the level only.
            let mut need = predictor.features.clone();
            if let Some(r) = reg {
                for f in &r.features {
                    if !need.contains(f) {
                        need.push(f.clone());
                    }
                }
            }
            let read = |need: &[String]| -> curvebridge_learn::Result<FeatureRows> {
                let mut all = FeatureRows {
                    ids: Vec::new(),
                    values: Vec::new(),
                };
                for s in speeds
                    .clone()
                    .map_or(vec![None], |v| v.into_iter().map(Some).collect())
                {
                    let r = read_feature_csv(path, need, s.map(|v| (SPEED, v)))?;
                    all.ids.extend(r.ids);
                    all.values.extend(r.values);
                }
                Ok(all)
            };
            let rows = match read(&need) {
                Err(curvebridge_learn::LearnError::MissingColumn { column, .. })
                    if reg.is_some() && !predictor.features.contains(&column) =>
                {
                    eprintln!(
                        "note: {} has no column `{column}`: the level only (the value needs all 22 features)",
                        path.display()
                    );
                    reg = None;
                    need = predictor.features.clone();
                    read(&need)?
                }
                other => other?,
            };
            (remap(rows, &need, &names)?, None)
        }
        (None, None, None, None) => bail!(
            "give the bridges to predict: --features CSV, --bridge ID, --inventory FILE or a design (--span …)"
        ),
        (None, _, _, Some(_)) => {
            let speeds = speeds.context("--speed or --speeds is required with a design (km/h)")?;
            let (spec, route) = design(&args)?;
            let t = Instant::now();
            let analysis = curvebridge_bridge::analyse(&spec, &route, &ModalSettings::default())
                .with_context(|| format!("design {}: modal analysis", spec.id))?;
            let mut rows = FeatureRows {
                ids: Vec::new(),
                values: Vec::new(),
            };
            for &v in &speeds {
                let f = features::features_of(&analysis, &spec, v)
                    .with_context(|| format!("design {}: features", spec.id))?;
                rows.ids.push(spec.id.clone());
                rows.values.push(f.0.to_vec());
            }
            let ms = t.elapsed().as_secs_f64() * 1e3;
            if let (Some(r), false) = (reg, args.no_sensitivity) {
                sensitivity = design_sensitivity(&args, &spec, r, &speeds)?;
            }
            (rows, Some(ms))
        }
        (None, inv, id, None) => {
            let speeds = speeds
                .context("--speed or --speeds is required with --bridge / --inventory (km/h)")?;
            inventory_rows(inv.as_ref(), id.as_deref(), &speeds)?
        }
    };
    // Rows hold the 22 features in FEATURE_NAMES order (or the CSV's columns remapped so).
    let level_idx = predictor.input_indices(&names).map_err(|f| {
        anyhow::anyhow!("the model needs feature `{f}`, which is not one of the 22 design features")
    })?;
    let reg_idx = match reg {
        Some(r) => Some(index_of(&r.features, &names)?),
        None => None,
    };
    let level_in = |x: &[f64]| -> Vec<f64> { level_idx.iter().map(|&j| x[j]).collect() };
    let reg_in = |x: &[f64], idx: &[usize]| -> Vec<f64> { idx.iter().map(|&j| x[j]).collect() };
    let speed_idx = names.iter().position(|f| f == SPEED);
    let mut predictions = Vec::new();
    for (id, x) in rows.ids.iter().zip(&rows.values) {
        let level = predictor.predict(&level_in(x));
        let v = reg
            .zip(reg_idx.as_deref())
            .map(|(r, idx)| r.predict(&reg_in(x, idx)));
        predictions.push(prediction(id, speed_idx.map(|i| x[i]), level, v, reg));
    }
    let level_inputs: Vec<Vec<f64>> = rows.values.iter().map(|x| level_in(x)).collect();
    let reg_inputs: Vec<Vec<f64>> = match &reg_idx {
        Some(idx) => rows.values.iter().map(|x| reg_in(x, idx)).collect(),
        None => Vec::new(),
    };
    let (per_us, level_us) = time_predictions(&predictor, reg, &level_inputs, &reg_inputs);
    let out = Output {
        model: args.model.display().to_string(),
        predictions,
        sensitivity,
        time_per_prediction_us: per_us,
        time_per_level_us: level_us,
        modal_time_per_bridge_ms: modal_ms,
    };
    if args.json {
        return crate::cli::print_json(&out);
    }
    print_text(&out, &predictor, reg);
    Ok(())
}

fn prediction(
    id: &str,
    speed: Option<f64>,
    level: u32,
    v: Option<ValuePrediction>,
    reg: Option<&RegressionModel>,
) -> Prediction {
    let pct = |x: f64| (1000.0 * x).round() / 10.0;
    let single = reg.is_some_and(|r| r.realisation_ln_sigma > 0.0);
    Prediction {
        bridge_id: id.to_string(),
        speed_kmh: speed,
        level,
        value_pct: v.map(|v| pct(v.value)),
        interval_80_pct: v.map(|v| [pct(v.interval.0), pct(v.interval.1)]),
        single_run_interval_80_pct: v
            .filter(|_| single)
            .map(|v| [pct(v.single_run_interval.0), pct(v.single_run_interval.1)]),
        p_exceed_100: v.map(|v| (1000.0 * v.p_exceed).round() / 1000.0),
        governing: v.map(|v| RESPONSE_NAMES[v.governing]),
    }
}

fn print_text(out: &Output, predictor: &Predictor, reg: Option<&RegressionModel>) {
    if reg.is_some() {
        println!(
            "{:<14} {:>6} {:>6} {:>9} {:>17} {:>9}  governing",
            "bridge_id", "km/h", "level", "value %", "80 % interval", "P(>100%)"
        );
    } else {
        println!("{:<14} {:>6} {:>6}", "bridge_id", "km/h", "level");
    }
    for p in &out.predictions {
        let v = p
            .speed_kmh
            .map(|v| format!("{v}"))
            .unwrap_or_else(|| "-".into());
        match (p.value_pct, p.interval_80_pct, p.p_exceed_100, p.governing) {
            (Some(val), Some([lo, hi]), Some(pe), Some(g)) => println!(
                "{:<14} {:>6} {:>6} {:>9.1} {:>17} {:>9.2}  {}",
                p.bridge_id,
                v,
                p.level,
                val,
                format!("{lo:.1}–{hi:.1}"),
                pe,
                g
            ),
            _ => println!("{:<14} {:>6} {:>6}", p.bridge_id, v, p.level),
        }
    }
    if let Some(r) = reg {
        println!(
            "\nlevel: one-vs-rest SVM; value: {} on the 22 features (CV RMSE of ln r {:.3}); interval from its cross-validated residuals{}",
            r.spec.describe(),
            r.cv_rmse,
            if r.realisation_ln_sigma > 0.0 {
                format!(
                    ", for the mean of {} realisations (one run: {})",
                    r.realisations,
                    out.predictions
                        .iter()
                        .filter_map(|p| p.single_run_interval_80_pct)
                        .map(|[a, b]| format!("{a:.1}–{b:.1}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            } else {
                String::new()
            }
        );
    } else {
        println!(
            "\n(the model file has no regressor: retrain with this curvebridge for value, interval and governing response)"
        );
    }
    if !out.sensitivity.is_empty() {
        println!("\nsensitivity of the predicted value (percentage points):");
        println!(
            "{:>6} {:>16} {:>22} {:>20}",
            "km/h", "per m of span", "per m of pier height", "per 100 m of radius"
        );
        let f = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:+.1}"));
        for s in &out.sensitivity {
            println!(
                "{:>6} {:>16} {:>22} {:>20}",
                s.speed_kmh,
                f(s.per_m_span_pct),
                f(s.per_m_pier_height_pct),
                f(s.per_100m_radius_pct)
            );
        }
    }
    println!(
        "\nprediction: {:.2} µs per bridge and speed (level alone {:.2} µs; SVM on {} inputs: {})",
        out.time_per_prediction_us,
        out.time_per_level_us,
        predictor.n_features(),
        predictor.features.join(", ")
    );
    if let Some(ms) = out.modal_time_per_bridge_ms {
        println!(
            "modal analysis for the frequency features: {ms:.1} ms per bridge (not a simulation)"
        );
    }
}

/// Positions of `want` in `names`.
fn index_of(want: &[String], names: &[String]) -> anyhow::Result<Vec<usize>> {
    want.iter()
        .map(|f| {
            names.iter().position(|n| n == f).with_context(|| {
                format!("the model needs feature `{f}`, which is not one of the 22 design features")
            })
        })
        .collect()
}

/// Rows read in `order` laid out in `names` order (absent features NaN: never read).
fn remap(rows: FeatureRows, order: &[String], names: &[String]) -> anyhow::Result<FeatureRows> {
    let pos = index_of(order, names)?;
    let values = rows
        .values
        .into_iter()
        .map(|v| {
            let mut x = vec![f64::NAN; names.len()];
            for (val, &p) in v.into_iter().zip(&pos) {
                x[p] = val;
            }
            x
        })
        .collect();
    Ok(FeatureRows {
        ids: rows.ids,
        values,
    })
}

/// Mean time of one whole prediction and of the level alone (µs), repeating the batch for
/// at least 20 ms each.
fn time_predictions(
    p: &Predictor,
    reg: Option<&RegressionModel>,
    levels: &[Vec<f64>],
    values: &[Vec<f64>],
) -> (f64, f64) {
    let time = |with_value: bool| {
        let t = Instant::now();
        let mut n = 0usize;
        let mut sink = 0.0f64;
        while n == 0 || t.elapsed().as_secs_f64() < 0.02 {
            for (i, x) in levels.iter().enumerate() {
                sink += f64::from(p.predict(std::hint::black_box(x)));
                if let (true, Some(r)) = (with_value, reg) {
                    sink += r.predict(std::hint::black_box(&values[i])).value;
                }
                n += 1;
            }
        }
        std::hint::black_box(sink);
        t.elapsed().as_secs_f64() * 1e6 / n as f64
    };
    (time(true), time(false))
}

/// Features of inventory bridges by modal analysis, at every speed, with the mean time of
/// the modal analysis per bridge (ms).
fn inventory_rows(
    inventory: Option<&PathBuf>,
    id: Option<&str>,
    speeds: &[f64],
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
    let route = Route::embedded_default();
    let settings = ModalSettings::default();
    let t = Instant::now();
    let mut out = FeatureRows {
        ids: Vec::new(),
        values: Vec::new(),
    };
    for row in &rows {
        let f = design_features(&row.to_spec(), &route, &settings, 0.0)
            .with_context(|| format!("bridge {}: modal analysis", row.id))?;
        for &v in speeds {
            let mut x = f.0.to_vec();
            x[0] = v;
            out.ids.push(row.id.clone());
            out.values.push(x);
        }
    }
    let ms = t.elapsed().as_secs_f64() * 1e3 / rows.len().max(1) as f64;
    Ok((out, Some(ms)))
}

/// The design of `--span …` on its test curve (the `modal` command's rules and checks).
fn design(args: &Args) -> anyhow::Result<(BridgeSpec, Route)> {
    design_with(
        args,
        args.span.context("--span")?,
        args.pier_heights.clone(),
        args.radius,
    )
}

fn design_with(
    args: &Args,
    span: f64,
    heights: Option<Vec<f64>>,
    radius: Option<f64>,
) -> anyhow::Result<(BridgeSpec, Route)> {
    let spans = args.spans.unwrap_or(3);
    let heights = heights.unwrap_or_else(|| vec![12.0]);
    if heights.is_empty() {
        bail!("--pier-heights: give at least one height");
    }
    if spans > 1 && heights.len() != 1 && heights.len() != spans - 1 {
        bail!(
            "--pier-heights: {} heights for {spans} spans (give {} or one for every pier)",
            heights.len(),
            spans - 1
        );
    }
    let delta_h = args.delta_h.unwrap_or(if span > 28.0 { 4.5 } else { 4.0 });
    let source = BridgeSource {
        bridge: None,
        inventory: None,
        route: None,
        span: Some(span),
        spans: Some(spans),
        pier_height: Some(heights[0]),
        radius,
        b2: 1.8,
        delta_h,
    };
    let (mut spec, route) = source.resolve(&TestCurve {
        spans: 3,
        pier_height_m: 12.0,
        radius_m: Some(400.0),
        id: |spec, _, radius| format!("{}x{}m-R{radius}", spec.n_spans, spec.span_m),
    })?;
    if let Some(bad) = heights
        .iter()
        .find(|h| !(h.is_finite() && **h > 0.0 && **h <= 100.0))
    {
        bail!("--pier-heights: {bad} m is not in (0, 100]");
    }
    if spans > 1 {
        spec.pier_heights_m = if heights.len() == 1 {
            vec![heights[0]; spans - 1]
        } else {
            heights
        };
    }
    GirderType::for_span(span).with_context(|| format!("--span {span}"))?;
    Ok((spec, route))
}

/// Predicted value (%) of a design at each speed.
fn design_values(
    args: &Args,
    span: f64,
    heights: Option<Vec<f64>>,
    radius: Option<f64>,
    reg: &RegressionModel,
    speeds: &[f64],
) -> anyhow::Result<Vec<f64>> {
    let (spec, route) = design_with(args, span, heights, radius)?;
    let a = curvebridge_bridge::analyse(&spec, &route, &ModalSettings::default())
        .with_context(|| format!("design {}: modal analysis", spec.id))?;
    let names: Vec<String> = FEATURE_NAMES.iter().map(|s| s.to_string()).collect();
    let idx = index_of(&reg.features, &names)?;
    speeds
        .iter()
        .map(|&v| {
            let f = features::features_of(&a, &spec, v)?;
            let x: Vec<f64> = idx.iter().map(|&j| f.0[j]).collect();
            Ok(100.0 * reg.predict(&x).value)
        })
        .collect()
}

/// Finite differences of the predicted value through the modal analysis: span between the
/// neighbouring catalogue spans (central where both exist), every pier ±1 m, radius ±50 m.
fn design_sensitivity(
    args: &Args,
    spec: &BridgeSpec,
    reg: &RegressionModel,
    speeds: &[f64],
) -> anyhow::Result<Vec<Sensitivity>> {
    const CATALOGUE: [f64; 4] = [16.0, 20.0, 24.0, 32.0];
    let span = spec.span_m;
    let heights = spec.pier_heights_m.clone();
    let radius = args.radius.unwrap_or(400.0);
    let at = |s: f64, h: Vec<f64>, r: f64| design_values(args, s, Some(h), Some(r), reg, speeds);
    let diff = |a: &[f64], b: &[f64], step: f64| -> Vec<Option<f64>> {
        a.iter().zip(b).map(|(x, y)| Some((x - y) / step)).collect()
    };
    let none = vec![None; speeds.len()];
    // Span: the catalogue neighbours.
    let pos = CATALOGUE.iter().position(|&c| (c - span).abs() < 1e-3);
    let lower = pos.and_then(|p| p.checked_sub(1)).map(|p| CATALOGUE[p]);
    let upper = pos.and_then(|p| CATALOGUE.get(p + 1).copied());
    let d_span = match (lower, upper) {
        (None, None) => none.clone(),
        (lo, hi) => {
            let (s0, s1) = (lo.unwrap_or(span), hi.unwrap_or(span));
            let v0 = if s0 == span {
                design_values(args, span, Some(heights.clone()), Some(radius), reg, speeds)?
            } else {
                at(s0, heights.clone(), radius)?
            };
            let v1 = if s1 == span {
                design_values(args, span, Some(heights.clone()), Some(radius), reg, speeds)?
            } else {
                at(s1, heights.clone(), radius)?
            };
            diff(&v1, &v0, s1 - s0)
        }
    };
    let d_height = if heights.is_empty() {
        none.clone()
    } else {
        let up: Vec<f64> = heights.iter().map(|h| h + 1.0).collect();
        let down: Vec<f64> = heights.iter().map(|h| (h - 1.0).max(0.5)).collect();
        let step = up[0] - down[0];
        diff(&at(span, up, radius)?, &at(span, down, radius)?, step)
    };
    let r0 = (radius - 50.0).max(100.0);
    let d_radius: Vec<Option<f64>> = diff(
        &at(span, heights.clone(), radius + 50.0)?,
        &at(span, heights, r0)?,
        (radius + 50.0 - r0) / 100.0,
    );
    Ok(speeds
        .iter()
        .enumerate()
        .map(|(i, &v)| Sensitivity {
            speed_kmh: v,
            per_m_span_pct: d_span[i],
            per_m_pier_height_pct: d_height[i],
            per_100m_radius_pct: d_radius[i],
        })
        .collect())
}
