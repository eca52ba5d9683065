//! `curvebridge study` (not yet implemented).

/// Arguments of `curvebridge study`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `curvebridge study`.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`curvebridge study` is not implemented yet")
}
