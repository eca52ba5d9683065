//! `curvebridge cosim` (not yet implemented).

/// Arguments of `curvebridge cosim`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `curvebridge cosim`.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`curvebridge cosim` is not implemented yet")
}
