//! `curvebridge merge`: join the output folders of sharded study runs.

use std::path::PathBuf;

/// Arguments of `curvebridge merge`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Example:\n  \
    for k in 1 2 3 4; do curvebridge study --shard $k/4 --out out/shard$k; done\n  \
    curvebridge merge out/shard1 out/shard2 out/shard3 out/shard4 --out out/study\n\n\
    The folders must come from the same study set-up (config, inventory, route, train);\n\
    a case present in two folders must agree.")]
pub struct Args {
    /// Study output folders to join.
    #[arg(required = true, value_name = "DIR")]
    pub dirs: Vec<PathBuf>,
    /// Target folder (may be one of the inputs).
    #[arg(long)]
    pub out: PathBuf,
    /// Do not run the learning stage on the merged dataset.
    #[arg(long)]
    pub no_learn: bool,
    /// Do not rerun the learning stage: the report takes the section from the
    /// OUT/learn/summary.json a previous run left (to re-render report.md after adding
    /// stability.md or comparison.md beside it).
    #[arg(long, conflicts_with = "no_learn")]
    pub reuse_learn: bool,
}

/// Run `curvebridge merge`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let (results, _) = curvebridge_study::merge::merge(&args.dirs, &args.out, "")?;
    let extra = if args.reuse_learn {
        super::study::reused_learning_stage(&args.out)
    } else {
        super::study::learning_stage(&results, &args.out, !args.no_learn)
    };
    let outputs = results.write_outputs(&args.out, &extra)?;
    println!(
        "{} of {} cases{}; dataset: {}; report: {}",
        results.records.len(),
        results.meta.total_cases,
        if results.is_complete() {
            String::new()
        } else {
            format!(
                " ({} missing, e.g. {})",
                results.missing.len(),
                results.missing[0]
            )
        },
        outputs.dataset.display(),
        outputs.report.display()
    );
    Ok(())
}
