//! `curvebridge inventory` (not yet implemented).

/// Arguments of `curvebridge inventory`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `curvebridge inventory`.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`curvebridge inventory` is not implemented yet")
}
