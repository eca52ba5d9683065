//! The oscillator test model exported with `export_fmu!` into this test binary and driven
//! through the C ABI: closed-form results, GUID and resource checks, bad arguments,
//! illegal calls, logging rules, FMU state save/restore/serialise, panics.

mod common;
#[path = "../examples/models/mod.rs"]
mod models;

use std::ptr::{null, null_mut};

use common::*;
use curvebridge_fmi2::types::{fmi2Status::*, *};
use models::oscillator as osc;

curvebridge_fmi2::export_fmu!(models::build_oscillator);

struct Fmu {
    c: fmi2Component,
    _res: tempfile::TempDir,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

fn guid(props: &str) -> String {
    let m = models::oscillator_from_text(props).unwrap();
    curvebridge_fmi2::model_description::generate(&m.info, m.subsystem.as_ref())
        .unwrap()
        .guid
}

fn instantiate(log: &Log, props: &str, logging: bool) -> Fmu {
    let res = resources(models::OSCILLATOR_PROPERTIES, props);
    let uri = cstring(&curvebridge_fmi2::uri::file_uri(res.path()));
    let g = cstring(&guid(props));
    let cb = callbacks(log);
    let c = unsafe {
        fmi2Instantiate(
            c"osc".as_ptr(),
            fmi2Type::fmi2CoSimulation,
            g.as_ptr(),
            uri.as_ptr(),
            &cb,
            0,
            logging as i32,
        )
    };
    assert!(!c.is_null(), "instantiate failed: {:?}", log.take());
    Fmu { c, _res: res }
}

fn start(f: &Fmu, stop: Option<f64>) {
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(f.c, 0, 0.0, 0.0, stop.is_some() as i32, stop.unwrap_or(0.0)),
            fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
    }
}

fn get(f: &Fmu, vr: u32) -> (fmi2Status, f64) {
    let mut v = f64::NAN;
    let s = unsafe { fmi2GetReal(f.c, &vr, 1, &mut v) };
    (s, v)
}

fn set(f: &Fmu, vr: u32, v: f64) -> fmi2Status {
    unsafe { fmi2SetReal(f.c, &vr, 1, &v) }
}

fn step(f: &Fmu, t: f64, h: f64) -> fmi2Status {
    unsafe { fmi2DoStep(f.c, t, h, 1) }
}

#[test]
fn damped_free_vibration_matches_closed_form_within_the_rk4_error_bound() {
    // Reference: x = x0 e^{-ζωt}(cos ω_d t + ζω/ω_d sin ω_d t), m = 1, k = 100, c = 0.5.
    // Tolerance: RK4's phase error per step ≈ (ωh)^5/120 = 8.3e-8 at ωh = 0.1, times 200
    // steps = 1.7e-5 of the amplitude; checked with 2e-5·x0.
    let log = Log::default();
    let f = instantiate(&log, "x0 = 0.02\n", false);
    start(&f, Some(2.0));
    let (w, z, x0): (f64, f64, f64) = (10.0, 0.5 / (2.0 * 10.0), 0.02);
    let wd = w * (1.0 - z * z).sqrt();
    let mut worst = 0.0f64;
    for n in 0..200 {
        let t = n as f64 * 0.01;
        assert_eq!(step(&f, t, 0.01), fmi2OK);
        let t1 = t + 0.01;
        let exact = x0 * (-z * w * t1).exp() * ((wd * t1).cos() + z * w / wd * (wd * t1).sin());
        worst = worst.max((get(&f, osc::X).1 - exact).abs());
    }
    assert!(worst < 2e-5 * x0, "worst error {worst}");
    unsafe { assert_eq!(fmi2Terminate(f.c), fmi2OK) };
}

#[test]
fn wrong_guid_and_missing_resources_give_null_with_a_logged_reason() {
    let log = Log::default();
    let cb = callbacks(&log);
    let res = resources(models::OSCILLATOR_PROPERTIES, "");
    let uri = cstring(&curvebridge_fmi2::uri::file_uri(res.path()));
    let good = cstring(&guid(""));
    let inst = |name: *const i8, g: *const i8, u: *const i8, cb: *const fmi2CallbackFunctions| unsafe {
        fmi2Instantiate(name, fmi2Type::fmi2CoSimulation, g, u, cb, 0, 0)
    };
    assert!(inst(c"a".as_ptr(), c"{0000}".as_ptr(), uri.as_ptr(), &cb).is_null());
    assert!(log.contains("does not match"), "{:?}", log.take());
    let gone = cstring("file:///nonexistent/dir");
    assert!(inst(c"a".as_ptr(), good.as_ptr(), gone.as_ptr(), &cb).is_null());
    assert!(log.contains("does not exist"));
    let empty = resources("other.txt", "");
    let uri2 = cstring(&curvebridge_fmi2::uri::file_uri(empty.path()));
    assert!(inst(c"a".as_ptr(), good.as_ptr(), uri2.as_ptr(), &cb).is_null());
    assert!(log.contains("oscillator.properties"));
    assert!(inst(c"a".as_ptr(), good.as_ptr(), null(), &cb).is_null());
    assert!(inst(c"  ".as_ptr(), good.as_ptr(), uri.as_ptr(), &cb).is_null());
    assert!(inst(null(), good.as_ptr(), uri.as_ptr(), &cb).is_null());
    assert!(inst(c"a".as_ptr(), null(), uri.as_ptr(), &cb).is_null());
    assert!(inst(c"a".as_ptr(), good.as_ptr(), uri.as_ptr(), null()).is_null());
    let bad = resources(models::OSCILLATOR_PROPERTIES, "k = stiff\n");
    let uri3 = cstring(&curvebridge_fmi2::uri::file_uri(bad.path()));
    assert!(inst(c"a".as_ptr(), good.as_ptr(), uri3.as_ptr(), &cb).is_null());
    assert!(log.contains("'stiff' is not a number"));
    let me = unsafe {
        fmi2Instantiate(
            c"a".as_ptr(),
            fmi2Type::fmi2ModelExchange,
            good.as_ptr(),
            uri.as_ptr(),
            &cb,
            0,
            0,
        )
    };
    assert!(me.is_null());
    // Every failure was logged as an error with a non-null category.
    let l = log.take();
    assert!(
        l.len() >= 8
            && l.iter().all(|m| m.status == fmi2Error
                && m.category == "logStatusError"
                && m.format == "%s")
    );
    // The good one works, also through the single-slash URI form.
    let one_slash =
        cstring(&curvebridge_fmi2::uri::file_uri(res.path()).replacen("file://", "file:", 1));
    let c = inst(c"a".as_ptr(), good.as_ptr(), one_slash.as_ptr(), &cb);
    assert!(!c.is_null());
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn bad_value_references_null_pointers_and_non_finite_inputs_give_error() {
    let log = Log::default();
    let f = instantiate(&log, "", false);
    start(&f, None);
    assert_eq!(get(&f, 99).0, fmi2Error);
    assert!(log.contains("unknown Real value reference 99"));
    // Error state: the instance must be reset before it continues.
    assert_eq!(step(&f, 0.0, 0.01), fmi2Error);
    unsafe { assert_eq!(fmi2Reset(f.c), fmi2OK) };
    start(&f, None);
    assert_eq!(set(&f, osc::F, f64::NAN), fmi2Error);
    assert!(log.contains("is not finite"));
    unsafe { fmi2Reset(f.c) };
    start(&f, None);
    assert_eq!(set(&f, osc::F, f64::INFINITY), fmi2Error);
    unsafe { fmi2Reset(f.c) };
    start(&f, None);
    unsafe {
        let mut v = 0.0;
        assert_eq!(fmi2GetReal(f.c, null(), 1, &mut v), fmi2Error);
        fmi2Reset(f.c);
        start(&f, None);
        assert_eq!(fmi2GetReal(f.c, &osc::X, 1, null_mut()), fmi2Error);
        fmi2Reset(f.c);
        start(&f, None);
        assert_eq!(fmi2GetReal(f.c, null(), 0, null_mut()), fmi2OK);
        let mut i = 0;
        assert_eq!(fmi2GetInteger(f.c, &0, 1, &mut i), fmi2Error);
        assert_eq!(fmi2GetReal(null_mut(), &osc::X, 1, &mut v), fmi2Error);
    }
    // A fixed parameter cannot be set after initialisation; an output never.
    unsafe { fmi2Reset(f.c) };
    start(&f, None);
    assert_eq!(set(&f, osc::K, 5.0), fmi2Error);
    unsafe { fmi2Reset(f.c) };
    start(&f, None);
    assert_eq!(set(&f, osc::X, 5.0), fmi2Error);
    unsafe { fmi2Reset(f.c) };
    start(&f, None);
    assert_eq!(
        set(&f, osc::C, 1.0),
        fmi2OK,
        "tunable parameter in stepComplete"
    );
    assert_eq!(set(&f, osc::F, 1.0), fmi2OK, "input in stepComplete");
}

#[test]
fn illegal_calls_and_bad_times_give_logged_error() {
    let log = Log::default();
    let f = instantiate(&log, "", false);
    assert_eq!(
        step(&f, 0.0, 0.01),
        fmi2Error,
        "DoStep before initialisation"
    );
    assert!(log.contains("fmi2DoStep: illegal call sequence"));
    unsafe { fmi2Reset(f.c) };
    unsafe { assert_eq!(fmi2ExitInitializationMode(f.c), fmi2Error) };
    unsafe { fmi2Reset(f.c) };
    start(&f, Some(0.05));
    assert_eq!(step(&f, 0.5, 0.01), fmi2Error, "tc is not the current time");
    unsafe { fmi2Reset(f.c) };
    start(&f, Some(0.05));
    assert_eq!(step(&f, 0.0, -0.01), fmi2Error);
    unsafe { fmi2Reset(f.c) };
    start(&f, Some(0.05));
    assert_eq!(step(&f, 0.0, 0.04), fmi2OK);
    // fmpy's tc = n·h differs in the last bits: accepted.
    assert_eq!(step(&f, 0.04 + 1e-16, 0.01), fmi2OK);
    assert_eq!(step(&f, 0.05, 0.01), fmi2Error, "past stopTime");
    assert!(log.contains("passes stopTime"));
    unsafe {
        fmi2Reset(f.c);
        start(&f, None);
        assert_eq!(fmi2CancelStep(f.c), fmi2Error);
        fmi2Reset(f.c);
        start(&f, None);
        assert_eq!(
            fmi2GetDirectionalDerivative(f.c, null(), 0, null(), 0, null(), null_mut()),
            fmi2Error
        );
        assert!(log.contains("not supported"));
        fmi2Reset(f.c);
        start(&f, None);
        assert_eq!(step(&f, 0.0, 0.01), fmi2OK);
        let (mut t, mut s, mut b) = (0.0, fmi2Error, 1);
        assert_eq!(
            fmi2GetRealStatus(f.c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut t),
            fmi2OK
        );
        assert_eq!(t, 0.01);
        assert_eq!(
            fmi2GetStatus(f.c, fmi2StatusKind::fmi2DoStepStatus, &mut s),
            fmi2OK
        );
        assert_eq!(s, fmi2OK);
        assert_eq!(
            fmi2GetBooleanStatus(f.c, fmi2StatusKind::fmi2Terminated, &mut b),
            fmi2OK
        );
        assert_eq!(b, 0);
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
        assert_eq!(
            CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(),
            "default"
        );
    }
}

use std::ffi::CStr;

#[test]
fn logging_sends_only_enabled_categories_through_a_fixed_format() {
    let log = Log::default();
    let f = instantiate(&log, "", false);
    start(&f, None);
    let l = log.take();
    assert!(l.is_empty(), "logging off: no info messages, got {l:?}");
    unsafe {
        let cats = [c"logCalls".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(f.c, 1, 1, cats.as_ptr()), fmi2OK);
        step(&f, 0.0, 0.01);
        let l = log.take();
        assert!(
            !l.is_empty()
                && l.iter()
                    .all(|m| m.category == "logCalls" && m.format == "%s"),
            "{l:?}"
        );
        assert_eq!(fmi2SetDebugLogging(f.c, 0, 0, null()), fmi2OK);
        log.take(); // the SetDebugLogging call itself was still logged
        step(&f, 0.01, 0.01);
        assert!(log.take().is_empty());
        let bad = [c"logNothing%s%n".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(f.c, 1, 1, bad.as_ptr()), fmi2Error);
        let l = log.take();
        // The '%' arrive verbatim as the argument of "%s", never as a format.
        assert!(l.len() == 1 && l[0].message.contains("logNothing%s%n") && l[0].format == "%s");
        assert_eq!(l[0].instance, "osc");
    }
}

#[test]
fn fmu_state_restore_and_redo_is_bitwise_identical_also_after_serialisation() {
    let log = Log::default();
    let f = instantiate(&log, "", false);
    start(&f, None);
    set(&f, osc::F, 3.0);
    for n in 0..10 {
        step(&f, n as f64 * 0.01, 0.01);
    }
    let mut s: fmi2FMUstate = null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(f.c, &mut s), fmi2OK) };
    let run = |t0: f64| -> Vec<f64> {
        (0..20)
            .map(|n| {
                assert_eq!(step(&f, t0 + n as f64 * 0.01, 0.01), fmi2OK);
                get(&f, osc::X).1
            })
            .collect()
    };
    let first = run(0.1);
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, s), fmi2OK) };
    assert_eq!(run(0.1), first, "restore and redo");
    // Serialise, free, deserialise into a second instance of the same FMU.
    let mut size = 0usize;
    unsafe {
        assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut size), fmi2OK);
        let mut buf = vec![0 as fmi2Byte; size];
        assert_eq!(
            fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr(), size),
            fmi2OK
        );
        assert_eq!(
            fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr(), size - 1),
            fmi2Error
        );
        fmi2Reset(f.c);
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), fmi2OK);
        assert!(s.is_null());
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), fmi2OK, "NULL is a no-op");
        let g = instantiate(&log, "", false);
        let mut s2: fmi2FMUstate = null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(g.c, buf.as_ptr(), size, &mut s2),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(g.c, s2), fmi2OK);
        let again: Vec<f64> = (0..20)
            .map(|n| {
                assert_eq!(step(&g, 0.1 + n as f64 * 0.01, 0.01), fmi2OK);
                get(&g, osc::X).1
            })
            .collect();
        assert_eq!(again, first, "deserialised in another instance");
        // Truncated data and states of another instance are refused.
        let mut s3: fmi2FMUstate = null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(g.c, buf.as_ptr(), size - 3, &mut s3),
            fmi2Error
        );
        fmi2Reset(g.c);
        assert_eq!(fmi2SetFMUstate(f.c, s2), fmi2Error, "s2 belongs to g");
        // g frees s2 with itself.
    }
}

#[test]
fn a_panic_in_the_model_becomes_fatal_and_the_process_lives_on() {
    // Silence only the injected panic (the hook is process-wide).
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if !format!("{info}").contains("fault injected") {
            default(info)
        }
    }));
    let log = Log::default();
    let f = instantiate(&log, "", false);
    start(&f, None);
    assert_eq!(set(&f, osc::FAULT, 2.0), fmi2OK);
    assert_eq!(step(&f, 0.0, 0.01), fmi2Fatal);
    assert!(log.contains("panic"), "{:?}", log.take());
    assert_eq!(
        step(&f, 0.0, 0.01),
        fmi2Error,
        "nothing but free after fatal"
    );
    unsafe { assert_eq!(fmi2Reset(f.c), fmi2Error) };
    // Another instance is unaffected.
    let g = instantiate(&log, "", false);
    start(&g, None);
    assert_eq!(step(&g, 0.0, 0.01), fmi2OK);
    // A failing step is fmi2Error.
    assert_eq!(set(&g, osc::FAULT, 1.0), fmi2OK);
    assert_eq!(step(&g, 0.01, 0.01), fmi2Error);
    assert!(log.contains("fault injected"));
}

#[test]
fn instances_on_parallel_threads_give_the_results_they_give_alone() {
    // Different instances may be called concurrently (docs/references.md §F8.6): nothing is shared.
    fn run(force: f64) -> Vec<f64> {
        let log = Log::default();
        let f = instantiate(&log, "", false);
        start(&f, None);
        set(&f, osc::F, force);
        (0..500)
            .map(|n| {
                assert_eq!(step(&f, n as f64 * 0.01, 0.01), fmi2OK);
                get(&f, osc::X).1
            })
            .collect()
    }
    let alone: Vec<Vec<f64>> = (0..4).map(|k| run(k as f64)).collect();
    let threads: Vec<_> = (0..4)
        .map(|k| std::thread::spawn(move || run(k as f64)))
        .collect();
    let parallel: Vec<Vec<f64>> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    assert_eq!(parallel, alone);
}

#[test]
fn initialization_mode_outputs_follow_values_set_there() {
    // A master may iterate set/get in initialization mode (FMI 2.0.5 §3.2.3 / §4.2.4).
    let log = Log::default();
    let f = instantiate(&log, "", false);
    unsafe {
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
    }
    assert_eq!(set(&f, osc::X0, 0.5), fmi2OK);
    assert_eq!(get(&f, osc::X), (fmi2OK, 0.5));
    assert_eq!(set(&f, osc::X0, 0.25), fmi2OK);
    assert_eq!(get(&f, osc::X), (fmi2OK, 0.25));
    unsafe { assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK) };
    assert_eq!(get(&f, osc::X), (fmi2OK, 0.25));
    assert_eq!(
        set(&f, osc::X0, 1.0),
        fmi2Error,
        "fixed parameter after initialisation"
    );
}

/// FMI 2.0.5 §4.2.4 forbids *changing* a fixed parameter after initialisation. Naming the
/// value it already holds (libcosim re-applies a system file's parameter values there)
/// changes nothing: accepted with fmi2OK and logged; a real change stays fmi2Error, and the
/// other values of the same call are applied.
#[test]
fn a_fixed_parameter_set_to_the_value_it_holds_is_a_logged_no_op() {
    let log = Log::default();
    let f = instantiate(&log, "", true);
    start(&f, None);
    let (s, k) = get(&f, osc::K);
    assert_eq!(s, fmi2OK);
    log.take();
    assert_eq!(set(&f, osc::K, k), fmi2OK, "the value it holds");
    assert!(log.contains("already hold"), "{:?}", log.take());
    let vrs = [osc::K, osc::F];
    let vals = [k, 2.5];
    assert_eq!(
        unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 2, vals.as_ptr()) },
        fmi2OK,
        "unchanged parameter and an input in one call"
    );
    assert_eq!(get(&f, osc::F), (fmi2OK, 2.5));
    assert_eq!(set(&f, osc::K, k * 2.0), fmi2Error, "a change");
    assert!(log.contains("cannot be set"));
}
