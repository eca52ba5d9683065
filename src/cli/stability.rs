//! `curvebridge stability`: the seed-to-seed agreement of the labels of two study folders
//! run on the same cases with different study seeds, for N = 1, 2, 4, 8 realisations
//! (`curvebridge_study::stability`).

use std::path::PathBuf;

use anyhow::Context;
use curvebridge_study::results::StudyResults;
use curvebridge_study::stability;
use curvebridge_study::store::OutDir;

/// Arguments of `curvebridge stability`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Example (a 45-case shard covering every speed, 8 realisations, seeds 1 and 2):\n  \
    curvebridge study --shard 1/9 --irregularity-samples 8 --no-learn --out out/stab1\n  \
    curvebridge study --config seed2.toml --shard 1/9 --irregularity-samples 8 --no-learn --out out/stab2\n  \
    curvebridge stability out/stab1 out/stab2 --out out/stability.md"
)]
pub struct Args {
    /// The first study folder.
    pub a: PathBuf,
    /// The second study folder (same cases, another study seed).
    pub b: PathBuf,
    /// Realisation counts N to compare (each at most the realisations both folders hold).
    #[arg(long, value_delimiter = ',', default_values_t = vec![1, 2, 4, 8])]
    pub n: Vec<usize>,
    /// Also write the table (Markdown) to this file.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print JSON instead of Markdown.
    #[arg(long)]
    pub json: bool,
}

/// Run `curvebridge stability`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let load = |p: &PathBuf| -> anyhow::Result<StudyResults> {
        Ok(StudyResults::load(&OutDir::open(p)?)?)
    };
    let (a, b) = (load(&args.a)?, load(&args.b)?);
    let st = stability::compare(&a, &b, &args.n)?;
    let md = st.to_markdown();
    if let Some(p) = &args.out {
        std::fs::write(p, &md).with_context(|| format!("writing {}", p.display()))?;
    }
    if args.json {
        crate::cli::print_json(&st)
    } else {
        print!("{md}");
        Ok(())
    }
}
