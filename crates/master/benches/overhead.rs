//! Master overhead per communication step and per exchanged variable, measured on the
//! native test FMU (tests/fixtures/integrators.c, whose own work per step is a few
//! multiply-adds): two instances coupled output-to-input with NCH channels each, so
//! 2·NCH Real connections, run with Jacobi and the iterative algorithm, recording one
//! variable at the end only.
//!
//! Run: `cargo bench -p curvebridge-master --bench overhead` (prints a table).

#[path = "../tests/common/mod.rs"]
mod common;

use curvebridge_cosim::{Algorithm, Start};
use curvebridge_master::ssp::{SspConnection, SspParameter, write_system_ssp};
use curvebridge_master::{CoSimulation, Settings};
use std::path::Path;

fn system(dir: &Path, nch: usize) -> std::path::PathBuf {
    let (_, fmu) = common::build_integrators(dir, nch, true);
    let mut conns = Vec::new();
    for i in 0..nch {
        for (a, b) in [("a", "b"), ("b", "a")] {
            conns.push(SspConnection {
                from: (a.into(), format!("x[{i}]")),
                to: (b.into(), format!("u[{i}]")),
            });
        }
    }
    let param = |v: &str, x: f64| SspParameter {
        component: "a".into(),
        variable: v.into(),
        value: Start::Real(x),
    };
    let params = [param("k", -1.0), param("x0", 1.0)];
    let ssp = dir.join(format!("bench{nch}.ssp"));
    write_system_ssp(
        &ssp,
        "bench",
        &[("a", &fmu), ("b", &fmu)],
        &conns,
        &params,
        Some((0.0, 1.0)),
    )
    .unwrap();
    ssp
}

fn time_per_step(ssp: &Path, algorithm: Algorithm, steps: usize) -> (f64, f64) {
    let h = 1.0 / steps as f64;
    let settings = Settings {
        step: h,
        algorithm,
        output_interval: Some(1.0),
        outputs: vec!["a.x[0]".into()],
        ..Settings::default()
    };
    let (mut best, mut passes) = (f64::INFINITY, 0.0);
    for _ in 0..5 {
        let mut sim = CoSimulation::open(ssp, &settings).unwrap();
        let (_, summary) = sim.run(&settings, &mut |_| true).unwrap();
        best = best.min(summary.run_wall_s / steps as f64);
        passes = summary.iterations_total as f64 / steps as f64;
    }
    (best, passes)
}

fn main() {
    let tmp = tempfile::tempdir().unwrap();
    let steps = 200_000;
    println!(
        "{:>6} {:>12} {:>16} {:>18} {:>12}",
        "NCH", "connections", "jacobi ns/step", "iterative ns/step", "passes/step"
    );
    let mut rows = Vec::new();
    for nch in [1usize, 100] {
        let ssp = system(tmp.path(), nch);
        let (j, _) = time_per_step(&ssp, Algorithm::Jacobi, steps);
        let (it, passes) = time_per_step(
            &ssp,
            Algorithm::Iterative {
                tolerance: 1e-6,
                max_iterations: 10,
            },
            steps / 4,
        );
        println!(
            "{nch:>6} {:>12} {:>16.0} {:>18.0} {passes:>12.2}",
            2 * nch,
            j * 1e9,
            it * 1e9
        );
        rows.push((2 * nch, j));
    }
    let per_var = (rows[1].1 - rows[0].1) / (rows[1].0 - rows[0].0) as f64;
    println!(
        "jacobi: {:.0} ns per step at 2 connections, {:.1} ns per extra exchanged variable",
        rows[0].1 * 1e9,
        per_var * 1e9
    );
}
