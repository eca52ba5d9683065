//! Benchmark (plain timing, no harness): the default 21-vehicle train over one 32 m span
//! at 40 km/h (the longest run) with dt = 1 ms and class-5 irregularity, R = 400 m.
//! Run: `cargo bench -p curvebridge-dynamics --bench simulate`. Prints the best wall
//! and CPU time of `BENCH_RUNS` runs (default 5), the steps, and the cost per step and per
//! wheelset-step. On a shared virtual machine one binary's CPU time varies by up to 1.6×
//! from run to run (measured 2026-12-17: 1.04–1.61 s): compare two builds by alternating
//! them and taking each one's minimum.

use curvebridge_bridge::BridgeSpec;
use curvebridge_dynamics::{RunOptions, SimulationCase, Speed, simulate_with};
use curvebridge_track::{IrregularityParams, Route};

/// CPU time of this process (s) from /proc (Linux; 0 elsewhere): on a shared machine the
/// wall time overstates the cost.
fn cpu_time_s() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return 0.0;
    };
    let Some(rest) = stat.rsplit(')').next() else {
        return 0.0;
    };
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| f.get(i).and_then(|x| x.parse::<f64>().ok()).unwrap_or(0.0);
    (ticks(11) + ticks(12)) / 100.0
}

fn main() {
    let route = Route::single_curve(400.0, 32.0).expect("route");
    let spec = BridgeSpec::on_test_curve("bench", 1, 32.0, vec![], 1.8, 0.0);
    let mut case = SimulationCase::new(spec, Speed::from_kmh(40.0).expect("speed"));
    case.irregularity = Some(IrregularityParams::fra(5, route.length(), 1));
    let mut opts = RunOptions {
        route,
        ..RunOptions::default()
    };
    // Modal analysis once, outside the timed loop (the study reuses it too).
    let basis = curvebridge_bridge::modal_basis(&case.bridge, &opts.route, &opts.settings.modal)
        .expect("modes");
    opts.modes = Some(curvebridge_dynamics::BridgeModes::Fe(basis));
    let n_ws = opts.consist.n_wheelsets();
    let mut best = f64::INFINITY;
    let mut steps = 0;
    let mut iters = 0.0;
    let mut best_cpu = f64::INFINITY;
    let runs = std::env::var("BENCH_RUNS")
        .ok()
        .and_then(|r| r.parse::<usize>().ok())
        .unwrap_or(5)
        .max(1);
    for _ in 0..runs {
        let t = std::time::Instant::now();
        let c = cpu_time_s();
        let out = simulate_with(&case, &opts, &mut |_, _| {}).expect("run");
        best = best.min(t.elapsed().as_secs_f64());
        best_cpu = best_cpu.min(cpu_time_s() - c);
        steps = out.result.steps;
        iters = out.mean_coupling_iterations;
    }
    println!(
        "default train (21 vehicles, {n_ws} wheelsets), 1 × 32 m span, 40 km/h, dt = 1 ms: best of {runs} = {best:.3} s wall ({best_cpu:.3} s CPU), {steps} steps, {:.1} µs/step, {:.3} µs per wheelset-step (CPU), {iters:.2} coupling passes/step",
        1e6 * best_cpu / steps as f64,
        1e6 * best_cpu / (steps * n_ws) as f64
    );
}
