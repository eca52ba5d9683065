//! `curvebridge learn` (not yet implemented).

/// Arguments of `curvebridge learn`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `curvebridge learn`.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`curvebridge learn` is not implemented yet")
}
