//! `curvebridge route` (not yet implemented).

/// Arguments of `curvebridge route`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `curvebridge route`.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`curvebridge route` is not implemented yet")
}
