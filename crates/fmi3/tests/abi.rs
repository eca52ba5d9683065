//! The lag test model exported with `export_fmu3!` into this test binary and driven
//! through the FMI 3.0 C ABI: the closed form y = K u + (y0 − K u) e^{−t/τ} (tolerance
//! 1e-12), the renumbered Int32/Boolean/String references and `time`, the token and
//! resource checks, illegal calls, FMU state save/restore/serialise, and panics.

#[path = "../examples/models/lag.rs"]
mod lag;

use std::ffi::{CStr, CString, c_void};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use curvebridge_fmi3::types::{fmi3Status::*, *};

curvebridge_fmi3::export_fmu3!(lag::build);

/// Logged messages (the instance environment points to one).
#[derive(Default)]
struct Log(Mutex<Vec<(fmi3Status, String, String)>>);

impl Log {
    fn contains(&self, text: &str) -> bool {
        self.0
            .lock()
            .unwrap()
            .iter()
            .any(|(_, _, m)| m.contains(text))
    }
}

unsafe extern "C" fn record(
    env: *mut c_void,
    status: fmi3Status,
    cat: fmi3String,
    msg: fmi3String,
) {
    let s = |p: fmi3String| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    let log = unsafe { &*(env as *const Log) };
    log.0.lock().unwrap().push((status, s(cat), s(msg)));
}

struct Fmu {
    c: fmi3Instance,
    _res: tempfile::TempDir,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) }
    }
}

fn token(label: &str) -> String {
    let m = lag::from_label(label);
    curvebridge_fmi3::model_description::generate(&m.info, m.subsystem.as_ref())
        .unwrap()
        .token
}

fn try_instantiate(log: &Log, label: &str, tok: &str) -> Fmu {
    let res = tempfile::Builder::new()
        .prefix("fmi3 res ")
        .tempdir()
        .unwrap();
    std::fs::write(res.path().join(lag::RESOURCE), label).unwrap();
    let dir = CString::new(curvebridge_fmi3::package::resource_path(res.path())).unwrap();
    let t = CString::new(tok).unwrap();
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            c"lag".as_ptr(),
            t.as_ptr(),
            dir.as_ptr(),
            false,
            false,
            false,
            false,
            null(),
            0,
            log as *const Log as *mut c_void,
            Some(record),
            None,
        )
    };
    Fmu { c, _res: res }
}

fn instantiate(log: &Log) -> Fmu {
    let f = try_instantiate(log, "first", &token("first"));
    assert!(!f.c.is_null(), "instantiate failed");
    f
}

fn get(f: &Fmu, vr: u32) -> f64 {
    let mut v = [f64::NAN];
    assert_eq!(
        unsafe { fmi3GetFloat64(f.c, &vr, 1, v.as_mut_ptr(), 1) },
        fmi3OK
    );
    v[0]
}

fn set(f: &Fmu, vr: u32, x: f64) -> fmi3Status {
    unsafe { fmi3SetFloat64(f.c, &vr, 1, &x, 1) }
}

fn step(f: &Fmu, t: f64, h: f64) -> fmi3Status {
    let (mut a, mut b, mut c, mut last) = (true, true, true, f64::NAN);
    let s = unsafe { fmi3DoStep(f.c, t, h, true, &mut a, &mut b, &mut c, &mut last) };
    if s == fmi3OK {
        assert!(!a && !b && !c, "no events, no termination, no early return");
        assert_eq!(last, t + h);
    }
    s
}

fn start(f: &Fmu) {
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, true, 10.0),
            fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode(f.c), fmi3OK);
    }
}

/// FMI 3.0 references of the lag: Float64 0–5, Int32 `steps` 6, Boolean `hold` 7,
/// String `label` 8, `time` 9.
const STEPS3: u32 = 6;
const HOLD3: u32 = 7;
const LABEL3: u32 = 8;
const TIME3: u32 = 9;

#[test]
fn lag_matches_its_closed_form_to_1e_12_through_the_c_abi() {
    let log = Log::default();
    let f = instantiate(&log);
    start(&f);
    assert_eq!(set(&f, lag::U, 0.75), fmi3OK);
    let (k, tau, y0, u) = (2.0, 0.5, 1.0, 0.75);
    let h = 0.01;
    for i in 0..200 {
        assert_eq!(step(&f, i as f64 * h, h), fmi3OK);
    }
    let t = get(&f, TIME3);
    assert!((t - 2.0).abs() < 1e-12, "time {t}");
    let exact = k * u + (y0 - k * u) * (-t / tau).exp();
    assert!(
        (get(&f, lag::Y) - exact).abs() < 1e-12,
        "{} vs {exact}",
        get(&f, lag::Y)
    );
    let mut n = [0i32];
    assert_eq!(
        unsafe { fmi3GetInt32(f.c, &STEPS3, 1, n.as_mut_ptr(), 1) },
        fmi3OK
    );
    assert_eq!(n[0], 200);
}

#[test]
fn int32_boolean_and_string_have_their_own_references() {
    let log = Log::default();
    let f = instantiate(&log);
    unsafe {
        let hold = [true];
        assert_eq!(fmi3SetBoolean(f.c, &HOLD3, 1, hold.as_ptr(), 1), fmi3OK);
        let s = CString::new("second").unwrap();
        assert_eq!(fmi3SetString(f.c, &LABEL3, 1, &s.as_ptr(), 1), fmi3OK);
        start(&f);
        let mut out: [fmi3String; 1] = [null()];
        assert_eq!(fmi3GetString(f.c, &LABEL3, 1, out.as_mut_ptr(), 1), fmi3OK);
        assert_eq!(CStr::from_ptr(out[0]).to_str().unwrap(), "second");
        let mut b = [false];
        assert_eq!(fmi3GetBoolean(f.c, &HOLD3, 1, b.as_mut_ptr(), 1), fmi3OK);
        assert!(b[0]);
        assert_eq!(step(&f, 0.0, 0.1), fmi3OK);
        assert_eq!(get(&f, lag::Y), 1.0, "held");
        // A Float64 reference asked for as Int32 is unknown, and so is any Float32.
        let mut n = [0i32];
        assert_eq!(fmi3GetInt32(f.c, &lag::Y, 1, n.as_mut_ptr(), 1), fmi3Error);
        assert!(log.contains("unknown Int32 value reference 5"));
    }
    let f = instantiate(&log);
    let mut x = [0f32];
    assert_eq!(
        unsafe { fmi3GetFloat32(f.c, &0, 1, x.as_mut_ptr(), 1) },
        fmi3Error
    );
}

#[test]
fn a_wrong_token_a_missing_resource_and_event_mode_are_refused() {
    let log = Log::default();
    let f = try_instantiate(&log, "first", &token("other"));
    assert!(f.c.is_null());
    assert!(log.contains("does not match"));
    let res = tempfile::tempdir().unwrap();
    let dir = CString::new(curvebridge_fmi3::package::resource_path(res.path())).unwrap();
    let t = CString::new(token("first")).unwrap();
    for event_mode in [false, true] {
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                c"lag".as_ptr(),
                t.as_ptr(),
                dir.as_ptr(),
                false,
                false,
                event_mode,
                false,
                null(),
                0,
                &log as *const Log as *mut c_void,
                Some(record),
                None,
            )
        };
        assert!(c.is_null());
    }
    assert!(log.contains("cannot read resource"));
    assert!(log.contains("eventModeUsed"));
}

#[test]
fn illegal_calls_and_bad_values_answer_fmi3_error() {
    let log = Log::default();
    let f = instantiate(&log);
    assert_eq!(
        step(&f, 0.0, 0.1),
        fmi3Error,
        "do step before initialisation"
    );
    assert!(log.contains("illegal call sequence"));
    let f = instantiate(&log);
    start(&f);
    assert_eq!(
        set(&f, lag::TAU, 1.0),
        fmi3Error,
        "fixed parameter after init"
    );
    let f = instantiate(&log);
    start(&f);
    assert_eq!(set(&f, lag::U, f64::NAN), fmi3Error);
    let f = instantiate(&log);
    start(&f);
    assert_eq!(set(&f, TIME3, 1.0), fmi3Error, "time is not settable");
    let f = instantiate(&log);
    start(&f);
    let mut v = [0.0; 2];
    let vr = [lag::Y, lag::U];
    assert_eq!(
        unsafe { fmi3GetFloat64(f.c, vr.as_ptr(), 2, v.as_mut_ptr(), 1) },
        fmi3Error
    );
    assert!(log.contains("nValues = 1"));
    let f = instantiate(&log);
    start(&f);
    assert_eq!(step(&f, 0.5, 0.1), fmi3Error, "wrong communication point");
    assert_eq!(unsafe { fmi3EnterEventMode(f.c) }, fmi3Error);
    assert_eq!(
        unsafe { fmi3GetFloat64(null_mut(), &0, 1, v.as_mut_ptr(), 1) },
        fmi3Error
    );
    assert_eq!(
        unsafe { fmi3Reset(f.c) },
        fmi3OK,
        "reset leaves the error state"
    );
    start(&f);
    assert_eq!(step(&f, 0.0, 0.1), fmi3OK);
    assert_eq!(unsafe { fmi3Terminate(f.c) }, fmi3OK);
}

#[test]
fn a_step_error_and_a_panic_do_not_cross_the_boundary() {
    let log = Log::default();
    let f = instantiate(&log);
    start(&f);
    assert_eq!(set(&f, lag::FAULT, 1.0), fmi3OK);
    assert_eq!(step(&f, 0.0, 0.1), fmi3Error);
    assert!(log.contains("fault injected"));
    let f = instantiate(&log);
    start(&f);
    assert_eq!(set(&f, lag::FAULT, 2.0), fmi3OK);
    assert_eq!(step(&f, 0.0, 0.1), fmi3Fatal);
    assert!(log.contains("internal error (panic)"));
    assert_eq!(unsafe { fmi3Reset(f.c) }, fmi3Error, "nothing after fatal");
}

#[test]
fn fmu_state_restores_and_serialises_across_instances() {
    let log = Log::default();
    let f = instantiate(&log);
    start(&f);
    assert_eq!(set(&f, lag::U, 1.0), fmi3OK);
    assert_eq!(step(&f, 0.0, 0.1), fmi3OK);
    let mut s: fmi3FMUState = null_mut();
    unsafe {
        assert_eq!(fmi3GetFMUState(f.c, &mut s), fmi3OK);
        let y1 = get(&f, lag::Y);
        assert_eq!(step(&f, 0.1, 0.1), fmi3OK);
        let y2 = get(&f, lag::Y);
        assert_eq!(fmi3SetFMUState(f.c, s), fmi3OK);
        assert_eq!(get(&f, lag::Y), y1);
        assert_eq!(get(&f, TIME3), 0.1);
        assert_eq!(step(&f, 0.1, 0.1), fmi3OK);
        assert_eq!(get(&f, lag::Y), y2, "the rerun is bit-identical");
        let mut size = 0usize;
        assert_eq!(fmi3SerializedFMUStateSize(f.c, s, &mut size), fmi3OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi3SerializeFMUState(f.c, s, bytes.as_mut_ptr(), size),
            fmi3OK
        );
        assert_eq!(fmi3FreeFMUState(f.c, &mut s), fmi3OK);
        assert!(s.is_null());
        assert_eq!(fmi3SetFMUState(f.c, s), fmi3Error, "freed");
        let g = instantiate(&log);
        let mut s2: fmi3FMUState = null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(g.c, bytes.as_ptr(), size, &mut s2),
            fmi3OK
        );
        assert_eq!(fmi3SetFMUState(g.c, s2), fmi3OK);
        assert_eq!(step(&g, 0.1, 0.1), fmi3OK);
        assert_eq!(get(&g, lag::Y), y2, "restored in another instance");
        let mut s3: fmi3FMUState = null_mut();
        bytes.truncate(size - 1);
        assert_eq!(
            fmi3DeserializeFMUState(g.c, bytes.as_ptr(), size - 1, &mut s3),
            fmi3Error
        );
    }
}

#[test]
fn the_model_description_numbers_every_type_and_adds_time() {
    let m = lag::from_label("first");
    let md = curvebridge_fmi3::model_description::generate(&m.info, m.subsystem.as_ref()).unwrap();
    for line in [
        "fmiVersion=\"3.0\"",
        "<Float64 name=\"y\" valueReference=\"5\"",
        "<Int32 name=\"steps\" valueReference=\"6\"",
        "<Boolean name=\"hold\" valueReference=\"7\"",
        "<String name=\"label\" valueReference=\"8\"",
        "<Start value=\"first\"/>",
        "<Float64 name=\"time\" valueReference=\"9\"",
        "<Output valueReference=\"5\" dependencies=\"\"/>",
        "<Output valueReference=\"6\" dependencies=\"\"/>",
        "<Unit name=\"s\">",
    ] {
        assert!(md.xml.contains(line), "missing {line} in\n{}", md.xml);
    }
    assert_eq!(md.token.len(), 38);
}
