//! `curvebridge irregularity` (not yet implemented).

/// Arguments of `curvebridge irregularity`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `curvebridge irregularity`.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`curvebridge irregularity` is not implemented yet")
}
