//! `curvebridge modal` (not yet implemented).

/// Arguments of `curvebridge modal`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `curvebridge modal`.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`curvebridge modal` is not implemented yet")
}
