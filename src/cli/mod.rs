//! Command-line layer. Each subcommand lives in its own file with an `Args` struct (clap)
//! and a `run` function; `main.rs` only parses and dispatches.

use clap::{Parser, Subcommand};

pub mod compare;
pub mod cosim;
pub mod fmu;
pub mod fmu_cross;
pub mod fmu_icon;
pub mod inventory;
pub mod irregularity;
pub mod learn;
pub mod merge;
pub mod modal;
pub mod plot;
pub mod predict;
pub mod route;
pub mod simulate;
pub mod source;
pub mod stability;
pub mod study;
pub mod verify;

/// Railway train–bridge dynamics on small-radius reverse curves.
#[derive(Parser, Debug)]
#[command(
    name = "curvebridge",
    version,
    about = "Train–curved-bridge coupled vibration, FMI 2.0 and FMI 3.0 co-simulation units and a learned performance predictor",
    long_about = None,
    after_help = "Examples:\n  curvebridge route --step 10 --csv\n  curvebridge modal --span 24 --pier-height 12 --radius 400 --json\n  curvebridge simulate --span 32 --pier-height 20 --radius 400 --speed 60 --json\n  curvebridge study\n  curvebridge fmu --out build/fmu"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Print the route alignment (chainage, plan position, heading, curvature, cant).
    Route(route::Args),
    /// Generate an FRA track-irregularity sample and write it as CSV.
    Irregularity(irregularity::Args),
    /// Modal analysis of a bridge: frequencies, mode classes and the 22 design features.
    Modal(modal::Args),
    /// Run the coupled train–bridge simulation of one case.
    Simulate(simulate::Args),
    /// Run the built-in verification cases against closed-form and published references.
    Verify(verify::Args),
    /// Build bridge.fmu, train.fmu and system.ssp (FMI 2.0 or FMI 3.0 co-simulation, Linux
    /// and Windows binaries).
    Fmu(fmu::Args),
    /// Run FMI 2.0 and FMI 3.0 co-simulation FMUs from an SSP system description.
    Cosim(cosim::Args),
    /// Generate the seeded 80-bridge inventory along the route.
    Inventory(inventory::Args),
    /// Run the study: bridges × speeds → responses → code-limit ratios → levels.
    Study(study::Args),
    /// Merge the outputs of sharded study runs.
    Merge(merge::Args),
    /// Plot a case's time history and amplitude spectrum.
    Plot(plot::Args),
    /// Train the performance-level predictor (Fisher ranking, RBF SVM, six tasks).
    Learn(learn::Args),
    /// Predict the level, evaluation value with its interval, P(> 100 %) and governing
    /// response of bridges or designs without simulating them.
    Predict(predict::Args),
    /// Several campaigns' learning summaries side by side with the seed's accuracies.
    Compare(compare::Args),
    /// Seed-to-seed agreement of the labels of two study folders for N realisations.
    Stability(stability::Args),
}

/// Dispatch one parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Route(a) => route::run(a),
        Command::Irregularity(a) => irregularity::run(a),
        Command::Modal(a) => modal::run(a),
        Command::Simulate(a) => simulate::run(a),
        Command::Verify(a) => verify::run(a),
        Command::Fmu(a) => fmu::run(a),
        Command::Cosim(a) => cosim::run(a),
        Command::Inventory(a) => inventory::run(a),
        Command::Study(a) => study::run(a),
        Command::Merge(a) => merge::run(a),
        Command::Plot(a) => plot::run(a),
        Command::Learn(a) => learn::run(a),
        Command::Predict(a) => predict::run(a),
        Command::Stability(a) => stability::run(a),
        Command::Compare(a) => compare::run(a),
    }
}

/// Render an error chain on one line: "doing X: because Y: because Z".
pub fn one_line(err: &anyhow::Error) -> String {
    let mut parts: Vec<String> = Vec::new();
    for cause in err.chain() {
        let text = cause.to_string().replace('\n', " ");
        if !parts.iter().any(|p| p.contains(&text)) {
            parts.push(text);
        }
    }
    parts.join(": ")
}

/// Print a serialisable value as pretty JSON on stdout. A closed pipe (`| head`) ends
/// the output quietly instead of panicking.
pub fn print_json<T: serde::Serialize>(value: &T) -> anyhow::Result<()> {
    use std::io::Write;
    let text = serde_json::to_string_pretty(value)?;
    let mut out = std::io::stdout().lock();
    match writeln!(out, "{text}").and_then(|_| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}
