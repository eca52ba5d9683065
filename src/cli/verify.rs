//! `curvebridge verify`: the built-in verification cases of the coupled solver (Frýba,
//! Yang & Yau, steady curving, straight-track symmetry, time-step convergence, the shared
//! approach).

use curvebridge_dynamics::verify::{CaseResult, run_all};

/// Arguments of `curvebridge verify`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:\n  curvebridge verify\n  curvebridge verify --json")]
pub struct Args {
    /// Print {"cases": [{"name", "computed", "reference", "rel_error", "tolerance", "pass"}]}.
    #[arg(long)]
    pub json: bool,
}

#[derive(serde::Serialize)]
struct Report<'a> {
    cases: &'a [CaseResult],
}

/// Run `curvebridge verify`; exits non-zero when a case fails.
pub fn run(args: Args) -> anyhow::Result<()> {
    let cases = run_all()?;
    if args.json {
        super::print_json(&Report { cases: &cases })?;
    } else {
        for c in &cases {
            println!(
                "{:4}  {:<95} computed {:>12.6e}  reference {:>12.6e}  rel.err {:>9.2e}  tol {:.0e}",
                if c.pass { "ok" } else { "FAIL" },
                c.name,
                c.computed,
                c.reference,
                c.rel_error,
                c.tolerance
            );
        }
    }
    let failed = cases.iter().filter(|c| !c.pass).count();
    if failed > 0 {
        anyhow::bail!("{failed} of {} verification cases failed", cases.len());
    }
    Ok(())
}
