//! `curvebridge learn`: Fisher ranking, RBF SVM one-vs-rest with 5-fold CV on the six
//! tasks of seed Table 2, and the predictor model file (see `curvebridge_learn::run`).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use anyhow::Context;
use curvebridge_bridge::FEATURE_NAMES;
use curvebridge_learn::LearnSummary;
use curvebridge_learn::run::{LearnConfig, run_learning_with};

/// Arguments of `curvebridge learn`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Writes fisher.csv, tasks.csv, splits.csv, confusion_task_N.csv, fisher/accuracy/confusion \
figures (SVG and PNG), model.json and summary.{json,md} into --out.\n\nExample:\n  curvebridge learn --dataset study/dataset.csv --out study/learn"
)]
pub struct Args {
    /// The study's dataset.csv (bridge_id, the 22 features, ..., level).
    #[arg(long)]
    pub dataset: PathBuf,
    /// Output directory.
    #[arg(long, default_value = "learn")]
    pub out: PathBuf,
    /// Print the summary as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Candidate C values of the cross-validation grid (comma-separated).
    #[arg(long, value_delimiter = ',', default_values_t = vec![0.1, 1.0, 10.0, 100.0, 1000.0])]
    pub c_grid: Vec<f64>,
    /// Candidate RBF γ values (standardised features), comma-separated.
    #[arg(long, value_delimiter = ',', default_values_t = vec![0.001, 0.01, 0.1, 1.0, 10.0])]
    pub gamma_grid: Vec<f64>,
    /// Number of cross-validation folds.
    #[arg(long, default_value_t = 5)]
    pub folds: usize,
    /// Seed of the fold shuffling and of task 6's split.
    #[arg(long, default_value_t = 2024)]
    pub seed: u64,
    /// Worker threads (0: one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Skip the figures.
    #[arg(long)]
    pub no_figures: bool,
    /// Relabel the dataset under this amplitude reading first (max_abs or
    /// half_peak_to_peak), from the raw responses it keeps; the relabelled copy is written
    /// to --out as dataset_<reading>.csv.
    #[arg(long, value_parser = parse_rule)]
    pub amplitude: Option<curvebridge_study::assess::AmplitudeRule>,
}

fn parse_rule(text: &str) -> Result<curvebridge_study::assess::AmplitudeRule, String> {
    use curvebridge_study::assess::AmplitudeRule;
    match text {
        "max_abs" => Ok(AmplitudeRule::MaxAbs),
        "half_peak_to_peak" => Ok(AmplitudeRule::HalfPeakToPeak),
        _ => Err(format!("{text:?}: expected max_abs or half_peak_to_peak")),
    }
}

/// Run `curvebridge learn`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let mut cfg = LearnConfig::new(&FEATURE_NAMES);
    cfg.cv.c_grid = args.c_grid;
    cfg.cv.gamma_grid = args.gamma_grid;
    cfg.cv.folds = args.folds;
    cfg.cv.seed = args.seed;
    cfg.split_seed = args.seed;
    cfg.threads = args.threads;
    cfg.figures = !args.no_figures;
    let dataset = match args.amplitude {
        Some(rule) => {
            std::fs::create_dir_all(&args.out)
                .with_context(|| format!("{}", args.out.display()))?;
            let dst = args.out.join(format!(
                "dataset_{}.csv",
                curvebridge_study::relabel::value_column(rule).trim_start_matches("max_ratio_")
            ));
            curvebridge_study::relabel::relabel_file(&args.dataset, &dst, rule)?;
            dst
        }
        None => args.dataset.clone(),
    };
    let summary = run_learning_with_bar(&dataset, &args.out, &cfg).context("learn")?;
    if args.json {
        crate::cli::print_json(&summary)?;
    } else {
        print!("{}", summary.to_markdown());
        println!("\nOutputs in {}", args.out.display());
    }
    Ok(())
}

/// `run_learning` with a progress bar on stderr when it is a terminal (steps = tasks × k
/// of the cross-validation, then the final model).
pub fn run_learning_with_bar(
    dataset: &Path,
    out: &Path,
    cfg: &LearnConfig,
) -> curvebridge_learn::Result<LearnSummary> {
    let bar = std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(0);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "learning {elapsed_precise} [{bar:40}] {pos}/{len} task×k steps  ETA {eta}",
            )
            .expect("valid template")
            .progress_chars("=> "),
        );
        bar
    });
    let progress = |done: usize, total: usize| {
        if let Some(b) = &bar {
            b.set_length(total as u64);
            b.set_position(done as u64);
        }
    };
    let summary = run_learning_with(dataset, out, cfg, &progress);
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    summary
}
