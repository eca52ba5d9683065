//! The importer and master on a native C FMU (fixtures/integrators.c, built here), through
//! an SSP archive written by `write_system_ssp`.
//!
//! Reference: two integrators coupled into x' = -y, y' = x with x(0) = 1, z = x + i y.
//! Exactly, per algorithm at step h after N steps: Jacobi z = (1 + i h)^N; Gauss–Seidel
//! (a first) is symplectic Euler, [x, y] = [[1, -h], [h, 1 - h²]]^N [1, 0]; the converged
//! iterative coupling is implicit Euler, z = (1 - i h)^-N. Tolerance 1e-12 (1e-10 for the
//! iterative one at coupling tolerance 1e-13); all within 1e-3 of e^{i t} at t = 1 s.

mod common;

use curvebridge_cosim::{Algorithm, Start};
use curvebridge_master::ssp::{SspConnection, SspParameter, write_system_ssp};
use curvebridge_master::{CoSimulation, Settings};
use std::path::Path;

fn conn(a: &str, x: &str, b: &str, u: &str) -> SspConnection {
    SspConnection {
        from: (a.into(), x.into()),
        to: (b.into(), u.into()),
    }
}

fn param(c: &str, v: &str, x: f64) -> SspParameter {
    SspParameter {
        component: c.into(),
        variable: v.into(),
        value: Start::Real(x),
    }
}

fn oscillator_ssp(dir: &Path, fmu: &Path, extra: &[SspParameter]) -> std::path::PathBuf {
    let ssp = dir.join("osc.ssp");
    let mut params = vec![param("a", "k", -1.0), param("a", "x0", 1.0)];
    params.extend_from_slice(extra);
    write_system_ssp(
        &ssp,
        "oscillator",
        &[("a", fmu), ("b", fmu)],
        &[
            conn("a", "x[0]", "b", "u[0]"),
            conn("b", "x[0]", "a", "u[0]"),
        ],
        &params,
        Some((0.0, 1.0)),
    )
    .unwrap();
    ssp
}

fn mat_pow(m: [[f64; 2]; 2], mut n: u32) -> [[f64; 2]; 2] {
    let mul = |a: [[f64; 2]; 2], b: [[f64; 2]; 2]| {
        let mut c = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
            }
        }
        c
    };
    let (mut r, mut b) = ([[1.0, 0.0], [0.0, 1.0]], m);
    while n > 0 {
        if n & 1 == 1 {
            r = mul(r, b);
        }
        b = mul(b, b);
        n >>= 1;
    }
    r
}

#[test]
fn written_ssp_runs_the_oscillator_to_each_algorithms_closed_form() {
    let tmp = tempfile::tempdir().unwrap();
    let (_, fmu) = common::build_integrators(tmp.path(), 1, true);
    let ssp = oscillator_ssp(tmp.path(), &fmu, &[]);
    if let Ok(keep) = std::env::var("CURVEBRIDGE_KEEP_SSP") {
        std::fs::copy(&ssp, keep).unwrap();
    }
    let (h, n) = (1e-3f64, 1000u32);
    let (r, th) = ((1.0 + h * h).powf(n as f64 / 2.0), n as f64 * h.atan());
    let gs = mat_pow([[1.0, -h], [h, 1.0 - h * h]], n);
    let cases = [
        (Algorithm::Jacobi, (r * th.cos(), r * th.sin()), 1e-12),
        (Algorithm::GaussSeidel, (gs[0][0], gs[1][0]), 1e-12),
        (
            Algorithm::Iterative {
                tolerance: 1e-13,
                max_iterations: 50,
            },
            (th.cos() / r, th.sin() / r),
            1e-10,
        ),
    ];
    // Under-relaxation changes the path to the fixed point, not the fixed point.
    let relaxed = (cases[2].0, cases[2].1, cases[2].2, 0.6);
    let cases = cases.map(|(a, z, tol)| (a, z, tol, 1.0));
    for (algorithm, (x, y), tol, relaxation) in cases.into_iter().chain([relaxed]) {
        let settings = Settings {
            step: h,
            algorithm,
            relaxation,
            ..Settings::default()
        };
        let mut sim = CoSimulation::open(&ssp, &settings).unwrap();
        let (rec, summary) = sim.run(&settings, &mut |_| true).unwrap();
        let names: Vec<&str> = rec.columns.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["a.x[0]", "b.x[0]"]);
        let last = rec.rows.last().unwrap();
        assert_eq!(rec.times.len(), n as usize + 1);
        assert!((rec.times[n as usize] - 1.0).abs() < 1e-15);
        assert!(
            (last[0] - x).abs() < tol && (last[1] - y).abs() < tol,
            "{algorithm:?}: {last:?} vs ({x}, {y})"
        );
        assert!((last[0] - 1f64.cos()).abs() < 1e-3 && (last[1] - 1f64.sin()).abs() < 1e-3);
        assert_eq!(summary.unconverged_steps, 0);
    }
}

#[test]
fn failing_step_is_reported_and_every_instance_freed() {
    let tmp = tempfile::tempdir().unwrap();
    let (unpacked, fmu) = common::build_integrators(tmp.path(), 1, true);
    let live = common::Live::open(&unpacked);
    let ssp = oscillator_ssp(tmp.path(), &fmu, &[param("b", "fail_time", 0.5)]);
    // The writer copies what it is given; point the system at the unpacked FMU instead so
    // the instances live in the library this test holds open.
    let mut system = curvebridge_master::ssp::SspSystem::open(&ssp).unwrap();
    for c in &mut system.components {
        c.source = unpacked.clone();
    }
    let settings = Settings {
        step: 0.1,
        ..Settings::default()
    };
    let mut sim = CoSimulation::from_ssp(&system, &settings).unwrap();
    assert_eq!(live.count(), 2);
    let err = sim.run(&settings, &mut |_| true).unwrap_err().to_string();
    for needle in [
        "t = 0.5 s",
        "FMU 'b'",
        "fmi2DoStep returned fmi2Error",
        "solver diverged at t = 0.5 s (100% sure)",
    ] {
        assert!(err.contains(needle), "{needle} not in: {err}");
    }
    drop(sim);
    assert_eq!(live.count(), 0);
    // A load that fails half-way frees what it created.
    system.components[1].source = tmp.path().join("missing.fmu");
    assert!(CoSimulation::from_ssp(&system, &settings).is_err());
    assert_eq!(live.count(), 0);
}

#[test]
fn iterative_run_frees_its_fmu_states() {
    let tmp = tempfile::tempdir().unwrap();
    let (unpacked, fmu) = common::build_integrators(tmp.path(), 1, true);
    let live = common::Live::open(&unpacked);
    let ssp = oscillator_ssp(tmp.path(), &fmu, &[]);
    let mut system = curvebridge_master::ssp::SspSystem::open(&ssp).unwrap();
    for c in &mut system.components {
        c.source = unpacked.clone();
    }
    let settings = Settings {
        step: 0.01,
        algorithm: Algorithm::Iterative {
            tolerance: 1e-10,
            max_iterations: 20,
        },
        ..Settings::default()
    };
    let mut sim = CoSimulation::from_ssp(&system, &settings).unwrap();
    let (_, summary) = sim.run(&settings, &mut |_| true).unwrap();
    assert!(summary.iterations_max >= 2);
    // One saved state per instance at any time, all freed with the instances.
    assert_eq!((live.count(), live.states()), (2, 2));
    drop(sim);
    assert_eq!((live.count(), live.states()), (0, 0));
}

#[test]
fn wrong_guid_quotes_the_fmu() {
    let tmp = tempfile::tempdir().unwrap();
    let (unpacked, _) = common::build_integrators(tmp.path(), 1, true);
    let md = unpacked.join("modelDescription.xml");
    let text = std::fs::read_to_string(&md)
        .unwrap()
        .replace("{integrators-test}", "{other}");
    std::fs::write(&md, text).unwrap();
    let err = curvebridge_master::FmuSubsystem::load(&unpacked, "g", &Default::default())
        .err()
        .unwrap()
        .to_string();
    assert!(
        err.contains("fmi2Instantiate of 'g' failed") && err.contains("wrong guid '{other}'"),
        "{err}"
    );
}

/// Reference: a ramp x_a = t (integrator a of a unit input) integrated by b, x_b' = x_a,
/// exactly x_b = t²/2. Jacobi with linear extrapolation through the loaded FMUs: b gets
/// x_a with its backward-difference rate (exact for a ramp from the second step on), so
/// x_b(1) = 1/2 − h²/2 (the first step's missing h²/2 only) to 1e-12; without it, b holds
/// x_a over each step, x_b(1) = 1/2 − h/2 (the O(h) coupling error).
#[test]
fn a_ramp_is_followed_exactly_by_the_first_order_extrapolating_master_1e12() {
    let tmp = tempfile::tempdir().unwrap();
    let (_, fmu) = common::build_integrators_with(tmp.path(), 1, true, true);
    let ssp = tmp.path().join("ramp.ssp");
    write_system_ssp(
        &ssp,
        "ramp",
        &[("a", &fmu), ("b", &fmu)],
        &[conn("a", "x[0]", "b", "u[0]")],
        &[param("a", "u[0]", 1.0)],
        Some((0.0, 1.0)),
    )
    .unwrap();
    let h = 1e-3;
    for (order, want) in [(1, 0.5 - 0.5 * h * h), (0, 0.5 - 0.5 * h)] {
        let settings = Settings {
            step: h,
            algorithm: Algorithm::Jacobi,
            extrapolation: order,
            // a.x[0] feeds b: not recorded by default.
            outputs: vec!["a.x[0]".into(), "b.x[0]".into()],
            ..Settings::default()
        };
        let mut sim = CoSimulation::open(&ssp, &settings).unwrap();
        let (rec, _) = sim.run(&settings, &mut |_| true).unwrap();
        let last = rec.rows.last().unwrap();
        assert!((last[0] - 1.0).abs() < 1e-12, "a: {}", last[0]);
        assert!(
            (last[1] - want).abs() < 1e-12,
            "order {order}: x_b(1) = {} vs {want}",
            last[1]
        );
    }
}
