//! `curvebridge predict` (not yet implemented).

/// Arguments of `curvebridge predict`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `curvebridge predict`.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`curvebridge predict` is not implemented yet")
}
