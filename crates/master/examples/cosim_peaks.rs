//! Run an SSP system with the master (Jacobi, 1 ms, the SSD's experiment) and print the
//! last value of every output matching a pattern (default `bridge.*_peak`: the bridge
//! FMU's running peaks), one line each: `<name> <f64 bits in hex> <value>`.
//!
//! A small binary of the master alone: the test command cross-compiles it for Windows and
//! runs it under wine on the win64 binaries of the shipped system, then compares its lines
//! with those of the Linux build on the linux64 binaries (tests/python/test_windows_wine.py).
//!
//! Usage: `cosim_peaks SYSTEM.ssp [PATTERN] [STOP_S]`

use curvebridge_master::{CoSimulation, Settings};

fn main() {
    if let Err(e) = run() {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let mut args = std::env::args().skip(1);
    let system = args
        .next()
        .ok_or("usage: cosim_peaks SYSTEM.ssp [PATTERN] [STOP_S]")?;
    let pattern = args.next().unwrap_or_else(|| "bridge.*_peak".into());
    let stop = match args.next() {
        Some(s) => Some(
            s.parse::<f64>()
                .map_err(|e| format!("stop time '{s}': {e}"))?,
        ),
        None => None,
    };
    let mut settings = Settings {
        stop_time: stop,
        outputs: vec![pattern],
        ..Settings::default()
    };
    let mut sim = CoSimulation::open(std::path::Path::new(&system), &settings)
        .map_err(|e| format!("{system}: {e}"))?;
    // One recorded row at the end: the running peaks need no history.
    let (start, stop) = sim.time_span();
    settings.output_interval = Some(stop - start);
    let (rec, summary) = sim
        .run(&settings, &mut |_| true)
        .map_err(|e| format!("{system}: {e}"))?;
    drop(sim);
    for e in rec.extremes() {
        println!("{} {:016x} {:e}", e.name, e.last.to_bits(), e.last);
    }
    eprintln!(
        "cosim_peaks: {} steps of {} s in {:.2} s",
        summary.steps, summary.step_s, summary.run_wall_s
    );
    Ok(())
}
