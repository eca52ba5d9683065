//! The standard case (bridge B10, default train, 60 km/h, no irregularity, dt = 1 ms)
//! three ways, timed and compared:
//!
//! 1. `curvebridge_dynamics::simulate_with` — the in-process run of `curvebridge simulate`;
//! 2. `curvebridge_cosim::System` over the in-process `BridgeSubsystem` + `TrainSubsystem`
//!    (the generic master with linear extrapolation of the exchanged values, the same
//!    algorithm as 3.);
//! 3. the same `System` over `bridge.fmu` + `train.fmu` loaded through their C ABI
//!    (`curvebridge_master::FmuSubsystem`, i.e. dlopen + the 34 exported functions).
//!
//! `cargo run --release -p curvebridge-fmu-bridge-model --example bench_fmu` (each figure the best
//! of 3 runs)
//! (needs `cargo build --release -p curvebridge-fmu-bridge -p curvebridge-fmu-train`).

use std::path::{Path, PathBuf};
use std::time::Instant;

use curvebridge_cosim::{Algorithm, Subsystem, System};
use curvebridge_dynamics::{RunOptions, RunPlan, SimulationCase, Speed};

use curvebridge_fmu_bridge_model as bridge_model;
use curvebridge_fmu_train_model as train_model;

const BRIDGE: &str = "B10";
const SPEED_KMH: f64 = 60.0;
const DT: f64 = 1e-3;

/// Run `System` over (bridge, train) with the iterative algorithm; peaks of the span and
/// pier displacements.
fn run_system(
    mut parts: Vec<Box<dyn Subsystem>>,
    plan: &RunPlan,
    algorithm: Algorithm,
) -> Vec<(String, f64)> {
    let steps = plan.steps;
    // parts[0] is the train, parts[1] the bridge (Gauss–Seidel steps them in this order);
    // their parameters are simulate's (SolverSettings::run_plan).
    for (p, params) in parts.iter_mut().zip([&plan.train, &plan.bridge]) {
        for &(name, x) in params {
            curvebridge_cosim::set_real_by_name(p.as_mut(), name, x).unwrap();
        }
    }
    let conns = System::connections_by_name(&parts);
    let mut sys = System::new(parts, conns).unwrap();
    // Linear extrapolation of the exchanged values (both subsystems interpolate inputs).
    sys.set_extrapolation(1).unwrap();
    sys.initialize(0.0, Some(steps as f64 * DT)).unwrap();
    let names: Vec<(String, u32)> = sys.components[1]
        .variables()
        .iter()
        .filter(|v| {
            v.name.ends_with("_disp") && (v.name.starts_with("span") || v.name.starts_with("pier"))
        })
        .map(|v| (v.name.clone(), v.value_reference))
        .collect();
    let vrs: Vec<u32> = names.iter().map(|n| n.1).collect();
    let mut peak = vec![0.0f64; vrs.len()];
    let mut y = vec![0.0; vrs.len()];
    let mut passes = 0;
    for n in 0..steps {
        if n == steps / 2 && STATE_COST.load(std::sync::atomic::Ordering::Relaxed) {
            // The measurement steps on with stale inputs: the run ends here.
            state_cost(&mut sys, n as f64 * DT);
            return Vec::new();
        }
        passes += sys.step(n as f64 * DT, DT, algorithm).unwrap().iterations;
        sys.components[1].get_real(&vrs, &mut y).unwrap();
        for (p, v) in peak.iter_mut().zip(&y) {
            *p = p.max(v.abs());
        }
    }
    PASSES.store(passes, std::sync::atomic::Ordering::Relaxed);
    names.into_iter().map(|n| n.0).zip(peak).collect()
}

/// Whether `run_system` measures the state save/restore cost halfway (`state_cost`).
static STATE_COST: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Cost of one FMU-state save into the kept state (`update_state`) and one restore of it,
/// per component, with the train on the bridge, in the iterative master's pattern: save,
/// step, restore, step again, then the next step's save (the stepped vehicles rewritten).
fn state_cost(sys: &mut System, t0: f64) {
    let reps = 500;
    for (i, c) in sys.components.iter_mut().enumerate() {
        let mut st = Vec::new();
        let (mut save, mut restore) = (0.0, 0.0);
        for k in 0..reps {
            let t = t0 + k as f64 * DT;
            let clock = Instant::now();
            c.update_state(&mut st).unwrap();
            save += clock.elapsed().as_secs_f64();
            c.do_step(t, DT).unwrap();
            let clock = Instant::now();
            c.restore_state(&st).unwrap();
            restore += clock.elapsed().as_secs_f64();
            c.do_step(t, DT).unwrap();
        }
        println!(
            "  state of component {i} ({}): save {:.2} µs, restore {:.2} µs",
            c.model_name(),
            1e6 * save / reps as f64,
            1e6 * restore / reps as f64
        );
    }
}

/// Passes of the last `run_system`.
static PASSES: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

fn pack(out: &Path, lib_dir: &Path) -> (PathBuf, PathBuf) {
    let train = train_model::default_train_toml();
    let n = train_model::wheelsets(train, "default train", None).unwrap();
    let bridges: Vec<_> = curvebridge_study::Inventory::embedded_default()
        .rows()
        .iter()
        .map(|r| r.to_spec())
        .collect();
    let b = curvebridge_fmi2::package::build_fmu(
        out,
        bridge_model::build,
        bridge_model::resources(
            bridge_model::default_route_toml(),
            "default route",
            &bridges,
            BRIDGE,
            n,
        )
        .unwrap(),
        &lib_dir.join("libcurvebridge_fmu_bridge.so"),
        "",
    )
    .unwrap();
    let t = curvebridge_fmi2::package::build_fmu(
        out,
        train_model::build,
        train_model::resources(train, "default train", None).unwrap(),
        &lib_dir.join("libcurvebridge_fmu_train.so"),
        "",
    )
    .unwrap();
    (b.path, t.path)
}

fn main() {
    let lib_dir = std::env::current_exe()
        .unwrap()
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .to_path_buf();
    let inv = curvebridge_study::Inventory::embedded_default();
    let spec = inv
        .rows()
        .iter()
        .find(|r| r.id == BRIDGE)
        .unwrap()
        .to_spec();
    let mut opts = RunOptions::default();
    opts.settings.dt = DT;
    let speed = Speed::from_kmh(SPEED_KMH).unwrap();
    let case = SimulationCase::new(spec.clone(), speed);
    // Every figure is the best of 3 runs (wall time), as in the simulate benchmark.
    let best_of_3 = |f: &mut dyn FnMut()| {
        (0..3)
            .map(|_| {
                let t0 = Instant::now();
                f();
                t0.elapsed().as_secs_f64()
            })
            .fold(f64::INFINITY, f64::min)
    };
    let mut out = None;
    let t_simulate = best_of_3(&mut || {
        out = Some(curvebridge_dynamics::simulate_with(&case, &opts, &mut |_, _| {}).unwrap());
    });
    let out = out.unwrap();
    let steps = out.result.steps;
    // The same run for the System loops: simulate's start, window, fade-in and length.
    let last = curvebridge_dynamics::TrainSubsystem::new(opts.consist.clone())
        .wheelset_offsets()
        .last()
        .copied()
        .unwrap_or(0.0);
    let range = (
        spec.start_chainage_m,
        spec.start_chainage_m + spec.n_spans as f64 * spec.span_m,
    );
    let plan = opts.settings.run_plan(range, last, speed);
    assert_eq!(plan.steps, steps);

    let mut reference = std::collections::HashMap::new();
    for p in out
        .result
        .midspan_lateral_disp
        .iter()
        .chain(&out.result.pier_top_lateral_disp)
        .chain(&out.midspan_vertical_disp)
    {
        reference.insert(p.name.clone(), p.max.abs().max(p.min.abs()));
    }
    println!("steps {steps}; simulate (in-process, specialised iterative loop): {t_simulate:.2} s");

    let dir = tempfile::tempdir().unwrap();
    let (bf, tf) = pack(dir.path(), &lib_dir);
    let mut algorithms = vec![("Gauss-Seidel", Algorithm::GaussSeidel)];
    if std::env::args().any(|a| a == "--iterative") {
        algorithms.push((
            "iterative",
            // `simulate`'s tolerance and pass limit.
            Algorithm::Iterative {
                tolerance: opts.settings.coupling_tolerance,
                max_iterations: opts.settings.max_iterations,
            },
        ));
    }
    for (label, algorithm) in algorithms {
        let mut inproc = std::collections::HashMap::new();
        let t_system = best_of_3(&mut || {
            let route = curvebridge_track::Route::embedded_default();
            let consist = curvebridge_dynamics::Consist::default_train();
            let n_ws = consist.n_wheelsets();
            inproc = run_system(
                vec![
                    Box::new(curvebridge_dynamics::TrainSubsystem::new(consist))
                        as Box<dyn Subsystem>,
                    Box::new(curvebridge_dynamics::BridgeSubsystem::new(
                        route,
                        vec![spec.clone()],
                        n_ws,
                    )),
                ],
                &plan,
                algorithm,
            )
            .into_iter()
            .collect();
        });
        // Loading (unzip, dlopen, instantiate) is part of the FMU figure.
        let run_fmus = || {
            let load = curvebridge_master::LoadOptions::default();
            run_system(
                vec![
                    Box::new(curvebridge_master::FmuSubsystem::load(&tf, "train", &load).unwrap())
                        as Box<dyn Subsystem>,
                    Box::new(curvebridge_master::FmuSubsystem::load(&bf, "bridge", &load).unwrap()),
                ],
                &plan,
                algorithm,
            )
        };
        let mut fmus = Vec::new();
        STATE_COST.store(false, std::sync::atomic::Ordering::Relaxed);
        let t_fmu = best_of_3(&mut || fmus = run_fmus());
        // Once, after the timed runs: the state cost through the C ABI.
        if matches!(algorithm, Algorithm::Iterative { .. }) {
            STATE_COST.store(true, std::sync::atomic::Ordering::Relaxed);
            run_fmus();
        }
        let (mut worst_sys, mut worst_sim) = (0.0f64, 0.0f64);
        for (n, b) in &fmus {
            let (Some(&a), Some(&r)) = (inproc.get(n), reference.get(n)) else {
                continue;
            };
            worst_sys = worst_sys.max((a - b).abs() / a.abs().max(1e-300));
            // Relative to the largest response of that kind (lateral ones are ~0 here).
            worst_sim = worst_sim.max((b - r).abs() / r.abs().max(1e-6));
            println!("{label:12} {n:32} simulate {r:.6e}  System {a:.6e}  FMU {b:.6e}");
        }
        let per_step = PASSES.load(std::sync::atomic::Ordering::Relaxed) as f64 / steps as f64;
        println!(
            "{label}: {per_step:.3} passes per step; System over in-process subsystems {t_system:.2} s, over the FMUs (C ABI) {t_fmu:.2} s; \
             FMU / simulate = {:.2}x, FMU / in-process System = {:.3}x; peaks FMU vs System {worst_sys:.1e} (relative), \
             FMU vs simulate {:.3} % (of max(|peak|, 1 µm))",
            t_fmu / t_simulate,
            t_fmu / t_system,
            100.0 * worst_sim
        );
    }
}
