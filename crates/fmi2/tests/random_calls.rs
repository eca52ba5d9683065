//! Seeded random call sequences: 12,000 FMI calls in random order with random arguments
//! (NULL pointers, wrong states, unknown value references, non-finite values, bad times,
//! foreign FMU states) over four instances. Checked against an independent model of the
//! FMI 2.0.5 §4.2.4 calling sequence: nothing crashes or hangs, every call that is
//! illegal in the current state or has a bad argument returns fmi2Error, and a fifth
//! instance stepped in between gives bit-for-bit the results it gives alone.

mod common;
#[path = "../examples/models/mod.rs"]
mod models;

use std::ptr::{null, null_mut};

use common::*;
use curvebridge_fmi2::types::{fmi2Status::*, *};
use models::oscillator as osc;

curvebridge_fmi2::export_fmu!(models::build_oscillator);

/// SplitMix64: a seeded generator, enough for picking calls.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn chance(&mut self, p: f64) -> bool {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64 <= p
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len() as u64) as usize]
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum S {
    Instantiated,
    Init,
    StepComplete,
    Terminated,
    Error,
    Fatal,
}

/// What restoring a saved state brings back: state, time, stop time, setup done.
type Saved = (S, f64, Option<f64>, bool);

/// The shadow of one instance: its expected state and time, and the FMU states it owns.
struct Shadow {
    c: fmi2Component,
    s: S,
    setup: bool,
    stop: Option<f64>,
    time: f64,
    /// (pointer, state, time, stop) of each live FMU state
    states: Vec<(fmi2FMUstate, Saved)>,
    /// serialized buffers with what they restore
    blobs: Vec<(Vec<fmi2Byte>, Saved)>,
}

const ALL: &[S] = &[
    S::Instantiated,
    S::Init,
    S::StepComplete,
    S::Terminated,
    S::Error,
];

fn allowed(f: &str) -> &'static [S] {
    use S::*;
    match f {
        "SetupExperiment" | "EnterInit" => &[Instantiated],
        "ExitInit" => &[Init],
        "Terminate" | "DoStep" => &[StepComplete],
        "GetReal" | "GetInteger" => &[Init, StepComplete, Terminated, Error],
        "SetReal" | "SetInteger" => &[Instantiated, Init, StepComplete],
        "GetFMUstate" => &[Instantiated, Init, StepComplete, Terminated],
        "Status" => &[StepComplete, Terminated],
        "CancelStep" => &[],
        _ => ALL, // Reset, SetDebugLogging, Set/Free/(De)Serialize FMU state
    }
}

const REAL_VRS: &[u32] = &[
    osc::M,
    osc::K,
    osc::C,
    osc::X0,
    osc::FAULT,
    osc::F,
    osc::X,
    osc::V,
    99,
    1000,
];
const VALUES: &[f64] = &[
    0.0,
    0.5,
    1.0,
    -1.0,
    3.0,
    100.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
];

fn may_set(s: S, vr: u32) -> bool {
    match s {
        S::Instantiated => vr <= osc::F,
        S::Init => vr <= osc::F, // initialisation not yet run: parameters still settable
        S::StepComplete => matches!(vr, osc::C | osc::FAULT | osc::F),
        _ => false,
    }
}

struct Run {
    rng: Rng,
    guid: std::ffi::CString,
    uri: std::ffi::CString,
    cb: fmi2CallbackFunctions,
    calls: usize,
    must_error: usize,
    ok_steps: usize,
    ok_calls: usize,
}

impl Run {
    fn new_instance(&mut self) -> Shadow {
        let c = unsafe {
            fmi2Instantiate(
                c"chaos".as_ptr(),
                fmi2Type::fmi2CoSimulation,
                self.guid.as_ptr(),
                self.uri.as_ptr(),
                &self.cb,
                0,
                self.rng.below(2) as i32,
            )
        };
        self.calls += 1;
        assert!(!c.is_null());
        Shadow {
            c,
            s: S::Instantiated,
            setup: false,
            stop: None,
            time: 0.0,
            states: vec![],
            blobs: vec![],
        }
    }

    /// One random call on `sh`; returns after checking the status against the shadow.
    fn call(&mut self, sh: &mut Shadow) {
        let funcs = [
            "SetupExperiment",
            "EnterInit",
            "ExitInit",
            "Terminate",
            "Reset",
            "DoStep",
            "DoStep",
            "DoStep",
            "GetReal",
            "GetReal",
            "SetReal",
            "SetReal",
            "GetInteger",
            "SetInteger",
            "GetFMUstate",
            "SetFMUstate",
            "FreeFMUstate",
            "Serialize",
            "Deserialize",
            "SetDebugLogging",
            "CancelStep",
            "Status",
            "NullInstance",
            "Unsupported",
        ];
        // Recover from the error state half of the time, so the legal paths get exercised.
        let f = if sh.s == S::Error && self.rng.chance(0.5) {
            self.rng.pick(&["Reset", "SetFMUstate"])
        } else if sh.s == S::Instantiated && self.rng.chance(0.3) {
            self.rng.pick(&["SetupExperiment", "EnterInit"])
        } else if sh.s == S::Init && self.rng.chance(0.3) {
            "ExitInit"
        } else if sh.s == S::StepComplete && self.rng.chance(0.4) {
            "DoStep"
        } else {
            self.rng.pick(&funcs)
        };
        self.calls += 1;
        let legal_state = sh.s != S::Fatal && allowed(f).contains(&sh.s);
        let r = &mut self.rng;
        // `bad` = an argument that must make a legal call fail.
        let (status, bad): (fmi2Status, bool) = unsafe {
            match f {
                "NullInstance" => (fmi2DoStep(null_mut(), 0.0, 0.1, 1), true),
                "SetupExperiment" => {
                    let start = r.pick(&[0.0, 0.0, 0.0, 1.0, f64::NAN]);
                    let stop_def = r.below(2) as i32;
                    let stop = r.pick(&[2.0, 50.0, 0.5, f64::NAN]);
                    let st = fmi2SetupExperiment(sh.c, 0, 0.0, start, stop_def, stop);
                    let bad = !start.is_finite()
                        || (stop_def == 1 && !(stop.is_finite() && stop >= start));
                    if st == fmi2OK {
                        sh.setup = true;
                        sh.time = start;
                        sh.stop = (stop_def == 1).then_some(stop);
                    }
                    (st, bad)
                }
                "EnterInit" => {
                    let st = fmi2EnterInitializationMode(sh.c);
                    if st == fmi2OK {
                        if !sh.setup {
                            sh.time = 0.0;
                            sh.setup = true;
                        }
                        sh.s = S::Init;
                    }
                    (st, false)
                }
                "ExitInit" => {
                    let st = fmi2ExitInitializationMode(sh.c);
                    if st == fmi2OK {
                        sh.s = S::StepComplete;
                    }
                    (st, false)
                }
                "Terminate" => {
                    let st = fmi2Terminate(sh.c);
                    if st == fmi2OK {
                        sh.s = S::Terminated;
                    }
                    (st, false)
                }
                "Reset" => {
                    let st = fmi2Reset(sh.c);
                    if st == fmi2OK {
                        sh.s = S::Instantiated;
                        sh.setup = false;
                        sh.stop = None;
                        sh.time = 0.0;
                    }
                    (st, false)
                }
                "DoStep" => {
                    let tc = if r.chance(0.85) {
                        sh.time
                    } else {
                        r.pick(&[sh.time + 1.0, -1.0, f64::NAN])
                    };
                    let h = if r.chance(0.7) {
                        0.01
                    } else {
                        r.pick(&[0.05, 0.0, -0.01, f64::NAN, f64::INFINITY])
                    };
                    let st = fmi2DoStep(sh.c, tc, h, 1);
                    let bad = !(tc.is_finite() && h.is_finite() && h > 0.0)
                        || (tc - sh.time).abs() > 1e-9 * sh.time.abs().max(1.0)
                        || sh
                            .stop
                            .is_some_and(|s| tc + h > s + 1e-9 * sh.time.abs().max(1.0));
                    if st == fmi2OK {
                        sh.time = tc + h;
                    }
                    if st == fmi2Fatal {
                        sh.s = S::Fatal;
                    }
                    (st, bad)
                }
                "GetReal" | "SetReal" => {
                    let n = r.below(4) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| r.pick(REAL_VRS)).collect();
                    let mut vals: Vec<f64> = (0..n).map(|_| r.pick(VALUES)).collect();
                    let null_vr = n > 0 && r.chance(0.05);
                    let null_v = n > 0 && r.chance(0.05);
                    let pv = if null_vr { null() } else { vrs.as_ptr() };
                    let unknown = vrs.iter().any(|&v| v > osc::V);
                    if f == "GetReal" {
                        let pval = if null_v {
                            null_mut()
                        } else {
                            vals.as_mut_ptr()
                        };
                        (fmi2GetReal(sh.c, pv, n, pval), null_vr || null_v || unknown)
                    } else {
                        let pval = if null_v { null() } else { vals.as_ptr() };
                        let nonfinite = vals.iter().any(|v| !v.is_finite());
                        let unsettable = vrs.iter().any(|&v| !may_set(sh.s, v));
                        (
                            fmi2SetReal(sh.c, pv, n, pval),
                            null_vr || null_v || unknown || nonfinite || unsettable,
                        )
                    }
                }
                "GetInteger" | "SetInteger" => {
                    let vr = 0u32;
                    let mut v = 7;
                    if f == "GetInteger" {
                        (fmi2GetInteger(sh.c, &vr, 1, &mut v), true)
                    } else {
                        (fmi2SetInteger(sh.c, &vr, 1, &v), true)
                    }
                }
                "GetFMUstate" => {
                    let reuse = !sh.states.is_empty() && r.chance(0.3);
                    let mut p: fmi2FMUstate = if reuse { sh.states[0].0 } else { null_mut() };
                    let null_arg = r.chance(0.05);
                    let st = fmi2GetFMUstate(sh.c, if null_arg { null_mut() } else { &mut p });
                    if st == fmi2OK {
                        let entry = (p, (sh.s, sh.time, sh.stop, sh.setup));
                        if reuse {
                            sh.states[0] = entry;
                        } else {
                            sh.states.push(entry);
                        }
                    }
                    (st, null_arg)
                }
                "SetFMUstate" => {
                    if sh.states.is_empty() || r.chance(0.1) {
                        (fmi2SetFMUstate(sh.c, null_mut()), true)
                    } else {
                        let k = r.below(sh.states.len() as u64) as usize;
                        let (p, (s, t, stop, setup)) = sh.states[k];
                        let st = fmi2SetFMUstate(sh.c, p);
                        if st == fmi2OK {
                            (sh.s, sh.time, sh.stop, sh.setup) = (s, t, stop, setup);
                        }
                        (st, false)
                    }
                }
                "FreeFMUstate" => {
                    if sh.states.is_empty() || r.chance(0.1) {
                        let mut p: fmi2FMUstate = null_mut();
                        (fmi2FreeFMUstate(sh.c, &mut p), false) // NULL *state: a no-op
                    } else {
                        let k = r.below(sh.states.len() as u64) as usize;
                        let mut p = sh.states[k].0;
                        let st = fmi2FreeFMUstate(sh.c, &mut p);
                        if st == fmi2OK {
                            assert!(p.is_null());
                            sh.states.remove(k);
                        }
                        (st, false)
                    }
                }
                "Serialize" => {
                    if sh.states.is_empty() {
                        let mut size = 0;
                        (
                            fmi2SerializedFMUstateSize(sh.c, null_mut(), &mut size),
                            true,
                        )
                    } else {
                        let (p, saved) = sh.states[0];
                        let mut size = 0;
                        let st = fmi2SerializedFMUstateSize(sh.c, p, &mut size);
                        if st != fmi2OK {
                            (st, false)
                        } else {
                            let short = r.chance(0.2);
                            let len = if short { size / 2 } else { size };
                            let mut buf = vec![0 as fmi2Byte; len];
                            self.calls += 1;
                            let st = fmi2SerializeFMUstate(sh.c, p, buf.as_mut_ptr(), len);
                            if st == fmi2OK {
                                sh.blobs.push((buf, saved));
                            }
                            (st, short)
                        }
                    }
                }
                "Deserialize" => {
                    if sh.blobs.is_empty() || r.chance(0.2) {
                        let junk = [1 as fmi2Byte; 40];
                        let mut p: fmi2FMUstate = null_mut();
                        (
                            fmi2DeSerializeFMUstate(sh.c, junk.as_ptr(), junk.len(), &mut p),
                            true,
                        )
                    } else {
                        let (buf, saved) = sh.blobs.pop().unwrap();
                        let mut p: fmi2FMUstate = null_mut();
                        let st = fmi2DeSerializeFMUstate(sh.c, buf.as_ptr(), buf.len(), &mut p);
                        if st == fmi2OK {
                            sh.states.push((p, saved));
                        }
                        (st, false)
                    }
                }
                "SetDebugLogging" => {
                    let cats = [r.pick(&[
                        c"logEvents".as_ptr(),
                        c"logCalls".as_ptr(),
                        c"bogus".as_ptr(),
                        null(),
                    ])];
                    let n = r.below(2) as usize;
                    let bad = n == 1
                        && (cats[0].is_null() || std::ffi::CStr::from_ptr(cats[0]) == c"bogus");
                    (
                        fmi2SetDebugLogging(sh.c, r.below(2) as i32, n, cats.as_ptr()),
                        bad,
                    )
                }
                "CancelStep" => (fmi2CancelStep(sh.c), true),
                "Status" => {
                    let mut t = 0.0;
                    let kind = r.pick(&[
                        fmi2StatusKind::fmi2LastSuccessfulTime,
                        fmi2StatusKind::fmi2PendingStatus,
                    ]);
                    let st = fmi2GetRealStatus(sh.c, kind, &mut t);
                    if st == fmi2OK {
                        assert_eq!(t, sh.time);
                    }
                    (st, kind != fmi2StatusKind::fmi2LastSuccessfulTime)
                }
                _ => (
                    fmi2SetRealInputDerivatives(sh.c, null(), 0, null(), null()),
                    true,
                ),
            }
        };
        if f == "NullInstance" {
            assert_eq!(status, fmi2Error);
            return;
        }
        if sh.s == S::Fatal && f != "DoStep" {
            assert_eq!(status, fmi2Error, "{f} on a fatal instance");
            return;
        }
        if !legal_state || bad {
            self.must_error += 1;
            assert_eq!(
                status, fmi2Error,
                "{f} in state {:?} (legal state {legal_state}, bad argument {bad})",
                sh.s
            );
        }
        match status {
            fmi2OK => {
                self.ok_calls += 1;
                if f == "DoStep" {
                    self.ok_steps += 1;
                }
            }
            fmi2Error => {
                if sh.s != S::Fatal {
                    sh.s = S::Error;
                }
            }
            fmi2Fatal => sh.s = S::Fatal,
            other => panic!("{f} returned {other:?}"),
        }
    }
}

/// The victim's legal script: set up, initialise, then one step per `step` call.
struct Victim {
    c: fmi2Component,
    n: usize,
    xs: Vec<f64>,
}

impl Victim {
    fn new(run: &Run) -> Self {
        let c = unsafe {
            fmi2Instantiate(
                c"victim".as_ptr(),
                fmi2Type::fmi2CoSimulation,
                run.guid.as_ptr(),
                run.uri.as_ptr(),
                &run.cb,
                0,
                0,
            )
        };
        unsafe {
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 100.0), fmi2OK);
            assert_eq!(fmi2SetReal(c, &osc::C, 1, &0.1), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        }
        Victim {
            c,
            n: 0,
            xs: vec![],
        }
    }
    fn step(&mut self) {
        let t = self.n as f64 * 0.01;
        let force = (t * 7.0).sin();
        let mut x = [0.0; 2];
        unsafe {
            assert_eq!(fmi2SetReal(self.c, &osc::F, 1, &force), fmi2OK);
            assert_eq!(fmi2DoStep(self.c, t, 0.01, 1), fmi2OK);
            assert_eq!(
                fmi2GetReal(self.c, [osc::X, osc::V].as_ptr(), 2, x.as_mut_ptr()),
                fmi2OK
            );
        }
        self.xs.extend(x);
        self.n += 1;
    }
}

#[test]
fn twelve_thousand_random_calls_on_four_instances_answer_every_illegal_call_with_error() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if !format!("{info}").contains("fault injected") {
            default(info)
        }
    }));
    let log = Log::default();
    let m = models::oscillator_from_text("").unwrap();
    let guid = cstring(
        &curvebridge_fmi2::model_description::generate(&m.info, m.subsystem.as_ref())
            .unwrap()
            .guid,
    );
    let res = resources(models::OSCILLATOR_PROPERTIES, "");
    let uri = cstring(&curvebridge_fmi2::uri::file_uri(res.path()));
    let mut run = Run {
        rng: Rng(20261214),
        guid,
        uri,
        cb: callbacks(&log),
        calls: 0,
        must_error: 0,
        ok_steps: 0,
        ok_calls: 0,
    };

    // The victim alone.
    let mut alone = Victim::new(&run);
    for _ in 0..400 {
        alone.step();
    }
    unsafe { fmi2FreeInstance(alone.c) };

    let mut victim = Victim::new(&run);
    let mut shadows: Vec<Shadow> = (0..4).map(|_| run.new_instance()).collect();
    while run.calls < 12_000 {
        let k = run.rng.below(4) as usize;
        if run.rng.chance(0.002) {
            unsafe { fmi2FreeInstance(shadows[k].c) };
            shadows[k] = run.new_instance();
        }
        run.call(&mut shadows[k]);
        if run.calls.is_multiple_of(30) && victim.n < 400 {
            victim.step();
        }
        if log.0.lock().unwrap().len() > 10_000 {
            log.take();
        }
    }
    while victim.n < 400 {
        victim.step();
    }
    assert_eq!(victim.xs, alone.xs, "the victim's results changed");
    for sh in shadows {
        unsafe { fmi2FreeInstance(sh.c) };
    }
    unsafe { fmi2FreeInstance(victim.c) };
    eprintln!(
        "{} calls, {} of them had to fail, {} succeeded ({} steps)",
        run.calls, run.must_error, run.ok_calls, run.ok_steps
    );
    assert!(
        run.must_error > 2000,
        "too few illegal calls exercised: {}",
        run.must_error
    );
    assert!(
        run.ok_calls > 3000 && run.ok_steps > 200,
        "too few legal calls exercised"
    );
}
