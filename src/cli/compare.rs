//! `curvebridge compare`: the learning summaries of several campaigns side by side with the
//! seed's accuracies (`curvebridge_learn::run::comparison_markdown`): per task the
//! best-over-k, nested and majority-class accuracies and the interval's coverage, the top
//! Fisher features, the levels and the regressor.

use std::path::PathBuf;

use anyhow::{Context, bail};
use curvebridge_learn::LearnSummary;

/// Arguments of `curvebridge compare`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Example:\n  \
    curvebridge compare --campaign 'default (1 realisation)=docs/results' \\\n    \
    --campaign 'design level (4 realisations)=docs/results/design' --out docs/results/design/comparison.md\n\n\
    Each DIR is a study folder with learn/summary.json (or a learn --out folder with summary.json).")]
pub struct Args {
    /// NAME=DIR of one campaign (repeat; at least one).
    #[arg(long, required = true, value_name = "NAME=DIR")]
    pub campaign: Vec<String>,
    /// Also write the Markdown to this file.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Run `curvebridge compare`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let mut campaigns = Vec::new();
    for c in &args.campaign {
        let Some((name, dir)) = c.split_once('=') else {
            bail!("--campaign {c:?}: expected NAME=DIR");
        };
        let dir = PathBuf::from(dir);
        let path = [
            dir.join("learn").join("summary.json"),
            dir.join("summary.json"),
        ]
        .into_iter()
        .find(|p| p.exists())
        .with_context(|| {
            format!(
                "--campaign {c:?}: no learn/summary.json in {}",
                dir.display()
            )
        })?;
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("reading {}", path.display()))?;
        let summary: LearnSummary = serde_json::from_str(&text).with_context(|| {
            format!(
                "{}: not a learning summary of this curvebridge (rerun `curvebridge learn`)",
                path.display()
            )
        })?;
        campaigns.push((name.to_string(), summary));
    }
    let md = curvebridge_learn::run::comparison_markdown(&campaigns);
    if let Some(p) = &args.out {
        std::fs::write(p, &md).with_context(|| format!("writing {}", p.display()))?;
    }
    print!("{md}");
    Ok(())
}
