//! `curvebridge verify` (not yet implemented).

/// Arguments of `curvebridge verify`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `curvebridge verify`.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`curvebridge verify` is not implemented yet")
}
