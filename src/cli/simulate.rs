//! `curvebridge simulate` (not yet implemented).

/// Arguments of `curvebridge simulate`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `curvebridge simulate`.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`curvebridge simulate` is not implemented yet")
}
