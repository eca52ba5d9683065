//! `curvebridge study`: the campaign of seed §4 — bridges × speeds → responses →
//! code-limit ratios → levels — in parallel, resumable and shardable.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use curvebridge_study::case::Case;
use curvebridge_study::config::StudyConfig;
use curvebridge_study::results::StudyResults;
use curvebridge_study::runner::{SolverRunner, synthetic};
use curvebridge_study::store::OutDir;
use curvebridge_study::sweep::{self, Event, RunOptions, Shard, Study};

/// Arguments of `curvebridge study`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:\n  \
    curvebridge study                              # the seed's 400 cases into out/study\n  \
    curvebridge study --quick --out out/quick      # 4 bridges × 2 speeds, to check a set-up\n  \
    curvebridge study --resume                     # finish an interrupted run\n  \
    curvebridge study --shard 3/8 --out out/s3     # one task of an 8-way job array\n  \
    curvebridge merge out/s1 out/s2 ... --out out/study\n\n\
    Outputs in OUT: dataset.csv (one row per case), cases/*.json (one record per case,\n\
    written atomically as each finishes), report.md, figures/, study.json, inventory.csv.")]
pub struct Args {
    /// Study config (TOML; see examples/s-curve/study.toml). Default: the seed's campaign.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Inventory CSV (overrides the config's `inventory`).
    #[arg(long)]
    pub inventory: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "out/study")]
    pub out: PathBuf,
    /// Worker threads (default: the config's `jobs`; 0 = all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Run only the cases without a stored result.
    #[arg(long)]
    pub resume: bool,
    /// Run the config's quick subset (default: 4 bridges × 40 and 80 km/h).
    #[arg(long)]
    pub quick: bool,
    /// Run only shard K of N (every N-th case, starting at the K-th); join with `merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<Shard>,
    /// Stop after this many new cases (a time-boxed run; continue with --resume).
    #[arg(long, value_name = "N")]
    pub max_cases: Option<usize>,
    /// Run every case on N independent irregularity realisations (overrides the config's
    /// `irregularity_samples`; the seed: 1) and label by the config's `label` statistic.
    #[arg(long, value_name = "N")]
    pub irregularity_samples: Option<usize>,
    /// Do not run the learning stage on the finished dataset.
    #[arg(long)]
    pub no_learn: bool,
    /// Use the synthetic closed-form runner instead of the solver (pipeline tests only:
    /// its numbers are not physics).
    #[arg(long, hide = true)]
    pub synthetic: bool,
}

/// Run `curvebridge study`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let mut config = match &args.config {
        Some(p) => StudyConfig::from_path(p)?,
        None => StudyConfig::default(),
    };
    if let Some(p) = &args.inventory {
        config.inventory = Some(p.clone());
    }
    if let Some(n) = args.irregularity_samples {
        if !(1..=1000).contains(&n) {
            anyhow::bail!("--irregularity-samples {n}: must be 1–1000");
        }
        config.irregularity_samples = n;
    }
    let jobs = args.jobs.unwrap_or(config.jobs);
    let quick = args.quick.then(|| config.quick.clone());
    let study = Study::new(config)?.with_runner_tag(if args.synthetic {
        "synthetic"
    } else {
        "solver"
    });
    let cases = sweep::select(study.cases(), quick.as_ref(), args.shard)?;
    let out = OutDir::create(&args.out)?;
    let opts = RunOptions {
        jobs,
        resume: args.resume,
        max_new_cases: args.max_cases,
    };
    let solver = SolverRunner::for_study(&study)?;
    let solver_run = |c: &Case| solver.run(c);
    let runner: &sweep::Runner = if args.synthetic {
        &synthetic
    } else {
        &solver_run
    };

    let bar = std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(0);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{elapsed_precise} [{bar:40}] {pos}/{len} cases  {per_sec}  ETA {eta}  {msg}",
            )
            .expect("valid template")
            .progress_chars("=> "),
        );
        bar
    });
    let on_event = |e: Event| match e {
        Event::Planned { to_run, done, .. } => {
            if let Some(b) = &bar {
                b.set_length(to_run as u64);
                if done > 0 {
                    b.set_message(format!("({done} already stored)"));
                }
            }
        }
        Event::Finished(r) => {
            if let Some(b) = &bar {
                b.set_message(format!("{} → level {}", r.key(), r.label().level));
                b.inc(1);
            }
        }
        Event::Failed { key, error } => match &bar {
            Some(b) => b.println(format!("case {key} failed: {error}")),
            None => eprintln!("case {key} failed: {error}"),
        },
    };
    let summary = sweep::run(&study, &cases, &out, &opts, runner, &on_event)?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }

    let results = StudyResults::load(&out)?;
    let mut extra = format!(
        "\n## This run\n\n{} cases selected{}{}: {} run now, {} already stored, {} failed, {} deferred; wall time {:.1} s{}.\n",
        summary.selected,
        if quick.is_some() {
            " (quick subset)"
        } else {
            ""
        },
        args.shard
            .map(|s| format!(" (shard {}/{})", s.k, s.n))
            .unwrap_or_default(),
        summary.ran,
        summary.skipped,
        summary.failed.len(),
        summary.deferred,
        summary.wall_s,
        if summary.ran > 0 {
            format!(
                " on {} threads ({:.3} s per case run)",
                if jobs == 0 { rayon_threads() } else { jobs },
                summary.wall_s / summary.ran as f64
            )
        } else {
            String::new()
        }
    );
    extra.push_str(&learning_stage(&results, &args.out, !args.no_learn));
    let outputs = results.write_outputs(&args.out, &extra)?;
    println!(
        "{} of {} cases stored ({} run now in {:.1} s); dataset: {}; report: {}",
        results.records.len(),
        results.meta.total_cases,
        summary.ran,
        summary.wall_s,
        outputs.dataset.display(),
        outputs.report.display()
    );
    if let Some((key, error)) = summary.failed.first() {
        anyhow::bail!(
            "{} case(s) failed, first {key}: {error} (rerun with --resume to retry them)",
            summary.failed.len()
        );
    }
    Ok(())
}

fn rayon_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// The report's section of a learning summary.
pub fn learned_section(summary: &curvebridge_learn::LearnSummary) -> String {
    format!(
        "\n{}\nSeed (Fig. 16): best accuracies 76.3, 79.2, 80.6, 81.1, 75.0 and 86.9 % for tasks 1–6. Outputs in `learn/`.\n",
        summary.to_markdown()
    )
}

/// The report's section from the summary a previous learning stage left in `OUT/learn/`
/// (`merge --reuse-learn`), or a note that there is none.
pub fn reused_learning_stage(out: &Path) -> String {
    let path = out.join("learn").join("summary.json");
    let summary = std::fs::read_to_string(&path)
        .ok()
        .and_then(|t| serde_json::from_str::<curvebridge_learn::LearnSummary>(&t).ok());
    match summary {
        Some(s) => learned_section(&s),
        None => format!(
            "\n## Learning stage\n\nNot run: no readable {} to reuse.\n",
            path.display()
        ),
    }
}

/// The learning stage (`curvebridge_learn::run_learning`) on a complete campaign's
/// `dataset.csv`, into `OUT/learn/`; returns the report's section. A partial campaign (or
/// `--no-learn`) skips it with a note.
pub fn learning_stage(results: &StudyResults, out: &Path, enabled: bool) -> String {
    if !enabled {
        return String::new();
    }
    if !results.is_complete() {
        return format!(
            "\n## Learning stage\n\nNot run: {} of {} cases are missing (the learning stage needs the whole campaign).\n",
            results.missing.len(),
            results.meta.total_cases
        );
    }
    let dataset = out.join("dataset.csv");
    let written = std::fs::write(&dataset, results.dataset_csv());
    let learn_dir = out.join("learn");
    let cfg = curvebridge_learn::LearnConfig::new(&curvebridge_bridge::FEATURE_NAMES);
    match written.map_err(|e| e.to_string()).and_then(|_| {
        crate::cli::learn::run_learning_with_bar(&dataset, &learn_dir, &cfg)
            .map_err(|e| e.to_string())
    }) {
        Ok(summary) => learned_section(&summary),
        Err(e) => {
            eprintln!("learning stage failed: {e}");
            format!("\n## Learning stage\n\nFailed: {e}\n")
        }
    }
}
