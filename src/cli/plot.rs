//! `curvebridge plot` (not yet implemented).

/// Arguments of `curvebridge plot`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `curvebridge plot`.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`curvebridge plot` is not implemented yet")
}
