//! `curvebridge fmu` (not yet implemented).

/// Arguments of `curvebridge fmu`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `curvebridge fmu`.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`curvebridge fmu` is not implemented yet")
}
