//! `curvebridge merge` (not yet implemented).

/// Arguments of `curvebridge merge`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `curvebridge merge`.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`curvebridge merge` is not implemented yet")
}
