//! `curvebridge cosim`: run FMI 2.0 co-simulation FMUs described by an SSP 1.0 system
//! (`.ssp`, an unpacked SSP directory or a `.ssd`) with a fixed-step master
//! (`curvebridge_master::CoSimulation`).

use anyhow::Context;
use curvebridge_cosim::Algorithm;
use curvebridge_master::Extremes;
use curvebridge_master::{CoSimulation, CsvStream, LoadOptions, Settings};
use std::io::IsTerminal;
use std::path::PathBuf;

/// Coupling algorithm.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum AlgorithmArg {
    /// Every FMU steps with the inputs of the last communication point.
    Jacobi,
    /// FMUs step in system order, each with its predecessors' new outputs.
    GaussSeidel,
    /// Repeat each step from saved FMU states until the exchanged values converge.
    Iterative,
}

/// Arguments of `curvebridge cosim`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:\n  \
    curvebridge cosim build/fmu/system.ssp --stop 2 --out results.csv\n  \
    curvebridge cosim system.ssp --algorithm iterative --tolerance 1e-8 --json\n  \
    curvebridge cosim system.ssp --algorithm jacobi --extrapolation 1\n  \
    curvebridge cosim sys/ --step 0.01 --stop 10 --output-interval 0.1 --outputs a.x,b.y\n  \
    curvebridge cosim system.ssp --set bridge.speed_kmh=60 --set train.speed_kmh=60\n\n\
    FMUs made with PythonFMU need libpython: it is found through `python3` (or env \
    CURVEBRIDGE_PYTHON), or give its path in env CURVEBRIDGE_LIBPYTHON.")]
pub struct Args {
    /// The system: an .ssp archive, an unpacked SSP directory or a SystemStructure.ssd.
    pub system: PathBuf,
    /// Communication step (s).
    #[arg(long, default_value_t = 0.001)]
    pub step: f64,
    /// Start time (s) [default: the SSD's DefaultExperiment, else 0].
    #[arg(long)]
    pub start: Option<f64>,
    /// Stop time (s) [default: the SSD's DefaultExperiment].
    #[arg(long)]
    pub stop: Option<f64>,
    /// Coupling algorithm.
    #[arg(long, value_enum, default_value_t = AlgorithmArg::Jacobi)]
    pub algorithm: AlgorithmArg,
    /// Iterative: largest change of a fed-back value between passes, relative to the
    /// source variable's `nominal` (our train's forces: the static axle load, as
    /// `simulate` measures it, whose tolerance is this default), else to the largest
    /// magnitude that connection has carried.
    #[arg(long, default_value_t = 1e-4)]
    pub tolerance: f64,
    /// Iterative: most passes per step.
    #[arg(long, default_value_t = 20)]
    pub max_iterations: usize,
    /// Iterative: under-relaxation factor w of the exchanged values, 0 < w ≤ 1.
    #[arg(long, default_value_t = 1.0)]
    pub relaxation: f64,
    /// Extrapolation order of the exchanged values (0 none, 1 linear, 2 quadratic): FMUs
    /// that interpolate their inputs (canInterpolateInputs) get their time derivatives,
    /// from the source FMU's output derivatives or backward differences (Jacobi,
    /// Gauss–Seidel, and the predictor of the iterative algorithm's first pass)
    /// [default: for jacobi and gauss-seidel 2 up to a 1 ms step, 1 up to 2 ms, 0 above;
    /// 1 for iterative].
    #[arg(long, value_parser = clap::value_parser!(u32).range(0..=2))]
    pub extrapolation: Option<u32>,
    /// Write the recorded variables to this CSV file [default: stdout, unless --json].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Time between recorded rows (s), a multiple of --step [default: every step].
    #[arg(long)]
    pub output_interval: Option<f64>,
    /// Recorded variables as <component>.<variable>, comma-separated; `*` matches any
    /// characters (`bridge.span[*].*`; `*` alone: every Real variable) [default: every
    /// Real output that feeds no connection — of the shipped system the bridge's
    /// monitored responses with their peaks and the train's safety peaks; every Real
    /// output when all are connected].
    #[arg(long, value_delimiter = ',')]
    pub outputs: Vec<String>,
    /// Set a parameter (or input start value) after the SSD's values, e.g.
    /// `--set bridge.speed_kmh=60`; repeatable.
    #[arg(long = "set", value_name = "COMPONENT.VARIABLE=VALUE")]
    pub set: Vec<String>,
    /// Print a JSON summary (steps, iterations, wall time, extremes of every column).
    #[arg(long)]
    pub json: bool,
    /// Turn the FMUs' debug logging on and print their messages.
    #[arg(long)]
    pub fmu_logging: bool,
}

#[derive(serde::Serialize)]
struct Report<'a> {
    system: String,
    algorithm: &'static str,
    out: Option<String>,
    #[serde(flatten)]
    summary: &'a curvebridge_master::Summary,
    extremes: Vec<Extremes>,
}

/// Run `curvebridge cosim`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let algorithm = match args.algorithm {
        AlgorithmArg::Jacobi => Algorithm::Jacobi,
        AlgorithmArg::GaussSeidel => Algorithm::GaussSeidel,
        AlgorithmArg::Iterative => {
            anyhow::ensure!(
                args.tolerance > 0.0 && args.max_iterations >= 1,
                "--tolerance must be > 0 and --max-iterations ≥ 1"
            );
            Algorithm::Iterative {
                tolerance: args.tolerance,
                max_iterations: args.max_iterations,
            }
        }
    };
    let settings = Settings {
        step: args.step,
        start_time: args.start,
        stop_time: args.stop,
        algorithm,
        relaxation: args.relaxation,
        extrapolation: args
            .extrapolation
            .unwrap_or_else(|| curvebridge_master::default_extrapolation(&algorithm, args.step)),
        output_interval: args.output_interval,
        outputs: args.outputs.clone(),
        set: args.set.clone(),
        load: LoadOptions {
            debug_logging: args.fmu_logging,
        },
    };
    let shown = args.system.display().to_string();
    let mut sim = CoSimulation::open(&args.system, &settings)
        .map_err(anyhow::Error::msg)
        .with_context(|| format!("cosim {shown}"))?;
    // Rows are streamed to the output as they are taken: nothing is held (memory does
    // not grow with the stop time), only each column's running extremes.
    let out: Option<Box<dyn std::io::Write>> = match &args.out {
        Some(path) => {
            let file = std::fs::File::create(path)
                .with_context(|| format!("cannot create {}", path.display()))?;
            Some(Box::new(std::io::BufWriter::new(file)))
        }
        None if !args.json => Some(Box::new(std::io::BufWriter::new(std::io::stdout().lock()))),
        None => None,
    };
    let sink = || {
        args.out
            .as_ref()
            .map_or("stdout".into(), |p| p.display().to_string())
    };
    let mut stream = CsvStream::new(out, sim.columns())
        .map_err(anyhow::Error::msg)
        .with_context(sink)?;
    interrupt::install();
    let bar = progress_bar(&sim);
    let start = sim.time_span().0;
    let mut last = 0u64;
    let summary = sim
        .run_into(&settings, &mut stream, &mut |t| {
            if let Some(b) = &bar {
                let ms = ((t - start) * 1000.0) as u64;
                if ms >= last + 10 {
                    last = ms;
                    b.set_position(ms);
                }
            }
            !interrupt::requested()
        })
        .map_err(anyhow::Error::msg)
        .with_context(|| format!("cosim {shown}"))?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    drop(sim);
    let rec = stream
        .finish()
        .map_err(anyhow::Error::msg)
        .with_context(sink)?;
    let name = match args.algorithm {
        AlgorithmArg::Jacobi => "jacobi",
        AlgorithmArg::GaussSeidel => "gauss-seidel",
        AlgorithmArg::Iterative => "iterative",
    };
    if args.json {
        return super::print_json(&Report {
            system: shown,
            algorithm: name,
            out: args.out.as_ref().map(|p| p.display().to_string()),
            summary: &summary,
            extremes: rec.extremes(),
        });
    }
    let line = format!(
        "cosim: {} FMUs, {} connections, {} steps of {} s ({name}, {} passes) in {:.3} s (+{:.3} s setup){}",
        summary.components,
        summary.connections,
        summary.steps,
        summary.step_s,
        summary.iterations_total,
        summary.run_wall_s,
        summary.setup_wall_s,
        if summary.unconverged_steps > 0 {
            format!("; {} steps did not converge", summary.unconverged_steps)
        } else {
            String::new()
        }
    );
    if args.out.is_some() {
        println!("{line}");
        if let Some(p) = &args.out {
            println!("wrote {} ({} rows)", p.display(), rec.rows());
        }
    } else {
        eprintln!("{line}");
    }
    Ok(())
}

/// A bar over simulated time (ms) when stderr is a terminal; nothing otherwise.
fn progress_bar(sim: &CoSimulation) -> Option<indicatif::ProgressBar> {
    if !std::io::stderr().is_terminal() {
        return None;
    }
    let (start, stop) = sim.time_span();
    let bar = indicatif::ProgressBar::new(((stop - start) * 1000.0) as u64);
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{spinner} cosim [{bar:40}] {pos}/{len} ms simulated, {elapsed} elapsed, ETA {eta}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    Some(bar)
}

/// Ctrl-C (SIGINT) during a run: the handler only sets a flag; the run loop sees it after
/// the current step, stops, and every FMU instance is terminated and freed on the way out.
mod interrupt {
    use std::sync::atomic::{AtomicBool, Ordering};

    static REQUESTED: AtomicBool = AtomicBool::new(false);
    const SIGINT: i32 = 2;

    unsafe extern "C" {
        fn signal(signum: i32, handler: extern "C" fn(i32)) -> usize;
    }

    extern "C" fn on_sigint(_: i32) {
        REQUESTED.store(true, Ordering::SeqCst);
    }

    pub fn install() {
        // SAFETY: the handler only stores to an atomic (async-signal-safe).
        unsafe {
            signal(SIGINT, on_sigint);
        }
    }

    pub fn requested() -> bool {
        REQUESTED.load(Ordering::Relaxed)
    }
}
