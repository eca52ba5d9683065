//! Seeded random FMI call sequences on the shipped binaries: the bridge and the train
//! FMU, FMI 2.0 and FMI 3.0 (the cdylibs `curvebridge-fmu-{bridge,train}{,3}` built in
//! this target directory; small resources: one span, two vehicles), 25,000 calls each over
//! four instances, with random arguments
//! (NULL pointers, calls in the wrong state, unknown value references, non-finite values,
//! bad times and steps, foreign and junk FMU states). Checked against an independent model
//! of the calling sequence (FMI 2.0.5 §4.2.4, FMI 3.0 §4.2.1, which have the same states
//! for a co-simulation FMU without event mode): nothing crashes or hangs, every call that
//! is illegal in the current state or has a bad argument returns Error, and a fifth
//! instance stepped in between gives bit for bit the results it gives alone.
//!
//! 10⁵ calls over the four binaries, besides the oscillator's 12,000 calls of
//! `crates/fmi2/tests/random_calls.rs`.

use std::ffi::{CStr, CString, c_char, c_void};
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use curvebridge_cosim::{Causality, Initial, VarType, Variability, Variable};
use curvebridge_fmi2::types as t2;
use curvebridge_fmi3::types as t3;

/// Calls per FMU and FMI version.
const CALLS: usize = 25_000;

/// SplitMix64.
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

/// A call's status, either version.
#[derive(Debug, Clone, Copy, PartialEq)]
enum St {
    Ok,
    Error,
    Fatal,
    Other(i32),
}

fn st2(s: t2::fmi2Status) -> St {
    match s {
        t2::fmi2Status::fmi2OK => St::Ok,
        t2::fmi2Status::fmi2Error => St::Error,
        t2::fmi2Status::fmi2Fatal => St::Fatal,
        o => St::Other(o as i32),
    }
}

fn st3(s: t3::fmi3Status) -> St {
    match s {
        t3::fmi3Status::fmi3OK => St::Ok,
        t3::fmi3Status::fmi3Error => St::Error,
        t3::fmi3Status::fmi3Fatal => St::Fatal,
        o => St::Other(o as i32),
    }
}

type C = *mut c_void;

/// The calls of one FMI version on one loaded binary.
trait Abi {
    /// FMI 2.0 has fmi2SetupExperiment; FMI 3.0 passes its arguments to
    /// fmi3EnterInitializationMode.
    const SEPARATE_SETUP: bool;
    fn instantiate(&self, name: &CStr, logging: bool) -> C;
    fn free(&self, c: C);
    fn setup(&self, c: C, start: f64, stop: Option<f64>) -> St;
    fn enter_init(&self, c: C, start: f64, stop: Option<f64>) -> St;
    fn exit_init(&self, c: C) -> St;
    fn terminate(&self, c: C) -> St;
    fn reset(&self, c: C) -> St;
    fn do_step(&self, c: C, t: f64, h: f64) -> St;
    fn get_real(&self, c: C, vr: *const u32, n: usize, v: *mut f64) -> St;
    fn set_real(&self, c: C, vr: *const u32, n: usize, v: *const f64) -> St;
    fn get_int(&self, c: C, vr: u32) -> St;
    fn set_int(&self, c: C, vr: u32) -> St;
    fn get_state(&self, c: C, p: *mut C) -> St;
    fn set_state(&self, c: C, p: C) -> St;
    fn free_state(&self, c: C, p: *mut C) -> St;
    fn state_size(&self, c: C, p: C, size: *mut usize) -> St;
    fn serialize(&self, c: C, p: C, buf: *mut u8, n: usize) -> St;
    fn deserialize(&self, c: C, buf: *const u8, n: usize, p: *mut C) -> St;
    fn debug_logging(&self, c: C, on: bool, n: usize, cats: *const *const c_char) -> St;
    /// A call this FMU never supports (asynchronous cancel, event mode).
    fn unsupported(&self, c: C) -> St;
    /// fmi2GetRealStatus(fmi2LastSuccessfulTime), if the version has it (FMI 2.0).
    fn last_time(&self, c: C, t: *mut f64) -> Option<St>;
}

/// Where an FMI log message goes: counted only.
static LOGGED: Mutex<usize> = Mutex::new(0);

unsafe extern "C" fn log2(
    _env: t2::fmi2ComponentEnvironment,
    _instance: t2::fmi2String,
    _status: t2::fmi2Status,
    category: t2::fmi2String,
    _format: t2::fmi2String,
    _arg: *const c_char,
) {
    assert!(!category.is_null(), "category must never be NULL");
    *LOGGED.lock().unwrap() += 1;
}

unsafe extern "C" fn log3(
    _env: t3::fmi3InstanceEnvironment,
    _status: t3::fmi3Status,
    category: t3::fmi3String,
    _message: t3::fmi3String,
) {
    assert!(!category.is_null(), "category must never be NULL");
    *LOGGED.lock().unwrap() += 1;
}

macro_rules! functions {
    ($name:ident { $($field:ident: $ty:ty = $sym:literal),* $(,)? }) => {
        struct $name {
            $($field: $ty,)*
            _lib: libloading::Library,
        }
        impl $name {
            fn load(path: &Path) -> $name {
                let lib = unsafe { libloading::Library::new(path) }
                    .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
                $(let $field: $ty = *unsafe { lib.get::<$ty>($sym) }
                    .unwrap_or_else(|e| panic!("{}: {e}", $sym));)*
                $name { $($field,)* _lib: lib }
            }
        }
    };
}

functions!(Fmi2Fns {
    instantiate: t2::fmi2InstantiateTYPE = "fmi2Instantiate",
    free: t2::fmi2FreeInstanceTYPE = "fmi2FreeInstance",
    setup: t2::fmi2SetupExperimentTYPE = "fmi2SetupExperiment",
    enter: t2::fmi2EnterInitializationModeTYPE = "fmi2EnterInitializationMode",
    exit: t2::fmi2ExitInitializationModeTYPE = "fmi2ExitInitializationMode",
    terminate: t2::fmi2TerminateTYPE = "fmi2Terminate",
    reset: t2::fmi2ResetTYPE = "fmi2Reset",
    do_step: t2::fmi2DoStepTYPE = "fmi2DoStep",
    get_real: t2::fmi2GetRealTYPE = "fmi2GetReal",
    set_real: t2::fmi2SetRealTYPE = "fmi2SetReal",
    get_int: t2::fmi2GetIntegerTYPE = "fmi2GetInteger",
    set_int: t2::fmi2SetIntegerTYPE = "fmi2SetInteger",
    get_state: t2::fmi2GetFMUstateTYPE = "fmi2GetFMUstate",
    set_state: t2::fmi2SetFMUstateTYPE = "fmi2SetFMUstate",
    free_state: t2::fmi2FreeFMUstateTYPE = "fmi2FreeFMUstate",
    size: t2::fmi2SerializedFMUstateSizeTYPE = "fmi2SerializedFMUstateSize",
    serialize: t2::fmi2SerializeFMUstateTYPE = "fmi2SerializeFMUstate",
    deserialize: t2::fmi2DeSerializeFMUstateTYPE = "fmi2DeSerializeFMUstate",
    logging: t2::fmi2SetDebugLoggingTYPE = "fmi2SetDebugLogging",
    cancel: t2::fmi2CancelStepTYPE = "fmi2CancelStep",
    real_status: t2::fmi2GetRealStatusTYPE = "fmi2GetRealStatus",
});

struct Fmi2 {
    f: Fmi2Fns,
    guid: CString,
    uri: CString,
    cb: t2::fmi2CallbackFunctions,
}

impl Abi for Fmi2 {
    const SEPARATE_SETUP: bool = true;
    fn instantiate(&self, name: &CStr, logging: bool) -> C {
        unsafe {
            (self.f.instantiate)(
                name.as_ptr(),
                t2::fmi2Type::fmi2CoSimulation,
                self.guid.as_ptr(),
                self.uri.as_ptr(),
                &self.cb,
                0,
                logging as i32,
            )
        }
    }
    fn free(&self, c: C) {
        unsafe { (self.f.free)(c) }
    }
    fn setup(&self, c: C, start: f64, stop: Option<f64>) -> St {
        st2(unsafe { (self.f.setup)(c, 0, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0)) })
    }
    fn enter_init(&self, c: C, _start: f64, _stop: Option<f64>) -> St {
        st2(unsafe { (self.f.enter)(c) })
    }
    fn exit_init(&self, c: C) -> St {
        st2(unsafe { (self.f.exit)(c) })
    }
    fn terminate(&self, c: C) -> St {
        st2(unsafe { (self.f.terminate)(c) })
    }
    fn reset(&self, c: C) -> St {
        st2(unsafe { (self.f.reset)(c) })
    }
    fn do_step(&self, c: C, t: f64, h: f64) -> St {
        st2(unsafe { (self.f.do_step)(c, t, h, 1) })
    }
    fn get_real(&self, c: C, vr: *const u32, n: usize, v: *mut f64) -> St {
        st2(unsafe { (self.f.get_real)(c, vr, n, v) })
    }
    fn set_real(&self, c: C, vr: *const u32, n: usize, v: *const f64) -> St {
        st2(unsafe { (self.f.set_real)(c, vr, n, v) })
    }
    fn get_int(&self, c: C, vr: u32) -> St {
        let mut v = 0;
        st2(unsafe { (self.f.get_int)(c, &vr, 1, &mut v) })
    }
    fn set_int(&self, c: C, vr: u32) -> St {
        st2(unsafe { (self.f.set_int)(c, &vr, 1, &7) })
    }
    fn get_state(&self, c: C, p: *mut C) -> St {
        st2(unsafe { (self.f.get_state)(c, p) })
    }
    fn set_state(&self, c: C, p: C) -> St {
        st2(unsafe { (self.f.set_state)(c, p) })
    }
    fn free_state(&self, c: C, p: *mut C) -> St {
        st2(unsafe { (self.f.free_state)(c, p) })
    }
    fn state_size(&self, c: C, p: C, size: *mut usize) -> St {
        st2(unsafe { (self.f.size)(c, p, size) })
    }
    fn serialize(&self, c: C, p: C, buf: *mut u8, n: usize) -> St {
        st2(unsafe { (self.f.serialize)(c, p, buf.cast(), n) })
    }
    fn deserialize(&self, c: C, buf: *const u8, n: usize, p: *mut C) -> St {
        st2(unsafe { (self.f.deserialize)(c, buf.cast(), n, p) })
    }
    fn debug_logging(&self, c: C, on: bool, n: usize, cats: *const *const c_char) -> St {
        st2(unsafe { (self.f.logging)(c, on as i32, n, cats) })
    }
    fn unsupported(&self, c: C) -> St {
        st2(unsafe { (self.f.cancel)(c) })
    }
    fn last_time(&self, c: C, t: *mut f64) -> Option<St> {
        Some(st2(unsafe {
            (self.f.real_status)(c, t2::fmi2StatusKind::fmi2LastSuccessfulTime, t)
        }))
    }
}

functions!(Fmi3Fns {
    instantiate: t3::fmi3InstantiateCoSimulationTYPE = "fmi3InstantiateCoSimulation",
    free: t3::fmi3FreeInstanceTYPE = "fmi3FreeInstance",
    enter: t3::fmi3EnterInitializationModeTYPE = "fmi3EnterInitializationMode",
    exit: t3::fmi3ExitInitializationModeTYPE = "fmi3ExitInitializationMode",
    terminate: t3::fmi3TerminateTYPE = "fmi3Terminate",
    reset: t3::fmi3ResetTYPE = "fmi3Reset",
    do_step: t3::fmi3DoStepTYPE = "fmi3DoStep",
    get_real: t3::fmi3GetFloat64TYPE = "fmi3GetFloat64",
    set_real: t3::fmi3SetFloat64TYPE = "fmi3SetFloat64",
    get_int: t3::fmi3GetInt32TYPE = "fmi3GetInt32",
    set_int: t3::fmi3SetInt32TYPE = "fmi3SetInt32",
    get_state: t3::fmi3GetFMUStateTYPE = "fmi3GetFMUState",
    set_state: t3::fmi3SetFMUStateTYPE = "fmi3SetFMUState",
    free_state: t3::fmi3FreeFMUStateTYPE = "fmi3FreeFMUState",
    size: t3::fmi3SerializedFMUStateSizeTYPE = "fmi3SerializedFMUStateSize",
    serialize: t3::fmi3SerializeFMUStateTYPE = "fmi3SerializeFMUState",
    deserialize: t3::fmi3DeserializeFMUStateTYPE = "fmi3DeserializeFMUState",
    logging: t3::fmi3SetDebugLoggingTYPE = "fmi3SetDebugLogging",
    event_mode: t3::fmi3EnterEventModeTYPE = "fmi3EnterEventMode",
});

struct Fmi3 {
    f: Fmi3Fns,
    token: CString,
    dir: CString,
}

impl Abi for Fmi3 {
    const SEPARATE_SETUP: bool = false;
    fn instantiate(&self, name: &CStr, logging: bool) -> C {
        unsafe {
            (self.f.instantiate)(
                name.as_ptr(),
                self.token.as_ptr(),
                self.dir.as_ptr(),
                false,
                logging,
                false,
                false,
                null(),
                0,
                null_mut(),
                Some(log3),
                None,
            )
        }
    }
    fn free(&self, c: C) {
        unsafe { (self.f.free)(c) }
    }
    fn setup(&self, _c: C, _start: f64, _stop: Option<f64>) -> St {
        unreachable!("FMI 3.0 has no separate set-up")
    }
    fn enter_init(&self, c: C, start: f64, stop: Option<f64>) -> St {
        st3(unsafe { (self.f.enter)(c, false, 0.0, start, stop.is_some(), stop.unwrap_or(0.0)) })
    }
    fn exit_init(&self, c: C) -> St {
        st3(unsafe { (self.f.exit)(c) })
    }
    fn terminate(&self, c: C) -> St {
        st3(unsafe { (self.f.terminate)(c) })
    }
    fn reset(&self, c: C) -> St {
        st3(unsafe { (self.f.reset)(c) })
    }
    fn do_step(&self, c: C, t: f64, h: f64) -> St {
        let (mut a, mut b, mut e, mut last) = (true, true, true, f64::NAN);
        let s = st3(unsafe { (self.f.do_step)(c, t, h, true, &mut a, &mut b, &mut e, &mut last) });
        if s == St::Ok {
            assert!(!a && !b && !e, "no event, no termination, no early return");
        }
        s
    }
    fn get_real(&self, c: C, vr: *const u32, n: usize, v: *mut f64) -> St {
        st3(unsafe { (self.f.get_real)(c, vr, n, v, n) })
    }
    fn set_real(&self, c: C, vr: *const u32, n: usize, v: *const f64) -> St {
        st3(unsafe { (self.f.set_real)(c, vr, n, v, n) })
    }
    fn get_int(&self, c: C, vr: u32) -> St {
        let mut v = 0;
        st3(unsafe { (self.f.get_int)(c, &vr, 1, &mut v, 1) })
    }
    fn set_int(&self, c: C, vr: u32) -> St {
        st3(unsafe { (self.f.set_int)(c, &vr, 1, &7, 1) })
    }
    fn get_state(&self, c: C, p: *mut C) -> St {
        st3(unsafe { (self.f.get_state)(c, p) })
    }
    fn set_state(&self, c: C, p: C) -> St {
        st3(unsafe { (self.f.set_state)(c, p) })
    }
    fn free_state(&self, c: C, p: *mut C) -> St {
        st3(unsafe { (self.f.free_state)(c, p) })
    }
    fn state_size(&self, c: C, p: C, size: *mut usize) -> St {
        st3(unsafe { (self.f.size)(c, p, size) })
    }
    fn serialize(&self, c: C, p: C, buf: *mut u8, n: usize) -> St {
        st3(unsafe { (self.f.serialize)(c, p, buf, n) })
    }
    fn deserialize(&self, c: C, buf: *const u8, n: usize, p: *mut C) -> St {
        st3(unsafe { (self.f.deserialize)(c, buf, n, p) })
    }
    fn debug_logging(&self, c: C, on: bool, n: usize, cats: *const *const c_char) -> St {
        st3(unsafe { (self.f.logging)(c, on, n, cats) })
    }
    fn unsupported(&self, c: C) -> St {
        st3(unsafe { (self.f.event_mode)(c) })
    }
    fn last_time(&self, _c: C, _t: *mut f64) -> Option<St> {
        None
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum S {
    Instantiated,
    Init,
    Step,
    Terminated,
    Error,
    Fatal,
}

/// The states a call is legal in (the same for both versions here).
fn allowed(f: &str) -> &'static [S] {
    use S::*;
    match f {
        "SetupExperiment" | "EnterInit" => &[Instantiated],
        "ExitInit" => &[Init],
        "Terminate" | "DoStep" => &[Step],
        "GetReal" | "GetInteger" => &[Init, Step, Terminated, Error],
        "SetReal" | "SetInteger" => &[Instantiated, Init, Step],
        "GetFMUstate" => &[Instantiated, Init, Step, Terminated],
        "Status" => &[Step, Terminated],
        "Unsupported" => &[],
        _ => &[Instantiated, Init, Step, Terminated, Error],
    }
}

/// What restoring a saved state brings back: state, time, stop time, setup done.
type Saved = (S, f64, Option<f64>, bool);

struct Shadow {
    c: C,
    s: S,
    setup: bool,
    stop: Option<f64>,
    time: f64,
    states: Vec<(C, Saved)>,
    blobs: Vec<(Vec<u8>, Saved)>,
}

/// A Real variable the calls pick, with the states it may be set in (FMI 2.0.5 §2.2.7
/// and §4.2.4: parameters and inputs before and in initialisation, inputs and tunable
/// parameters while stepping; FMI 3.0 alike).
#[derive(Clone, Copy)]
struct Real {
    vr: u32,
    known: bool,
    set_in: [bool; 3],
}

fn reals(vars: &[Variable]) -> Vec<Real> {
    let mut out = Vec::new();
    let real: Vec<&Variable> = vars
        .iter()
        .filter(|v| v.var_type == VarType::Real)
        .collect();
    let params = real
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .take(4);
    let inputs = real
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .take(4);
    let outputs = real
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .take(3);
    for v in params.chain(inputs).chain(outputs) {
        let initial = v.initial.or(match v.causality {
            Causality::Parameter => Some(Initial::Exact),
            _ => None,
        });
        let input = v.causality == Causality::Input;
        out.push(Real {
            vr: v.value_reference,
            known: true,
            set_in: [
                v.variability != Variability::Constant
                    && (input || matches!(initial, Some(Initial::Exact | Initial::Approx))),
                input || initial == Some(Initial::Exact),
                input
                    || (v.causality == Causality::Parameter
                        && v.variability == Variability::Tunable),
            ],
        });
    }
    let unknown = vars.iter().map(|v| v.value_reference).max().unwrap_or(0) + 100_000;
    out.push(Real {
        vr: unknown,
        known: false,
        set_in: [false; 3],
    });
    out
}

const VALUES: &[f64] = &[0.0, 0.5, 1.0, -1.0, 80.0, 1000.0, f64::NAN, f64::INFINITY];

/// The communication step the FMUs take (their default experiment's).
const H: f64 = 1e-3;

struct Run<'a, A: Abi> {
    abi: &'a A,
    rng: Rng,
    reals: Vec<Real>,
    unknown_int: u32,
    calls: usize,
    must_error: usize,
    ok_calls: usize,
    ok_steps: usize,
}

impl<A: Abi> Run<'_, A> {
    fn new_instance(&mut self) -> Shadow {
        let logging = self.rng.below(2) == 1;
        let c = self.abi.instantiate(c"chaos", logging);
        self.calls += 1;
        assert!(!c.is_null(), "instantiation failed");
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
            "Unsupported",
            "Status",
            "NullInstance",
        ];
        let mut f = if sh.s == S::Error && self.rng.chance(0.5) {
            self.rng.pick(&["Reset", "SetFMUstate"])
        } else if sh.s == S::Instantiated && self.rng.chance(0.3) {
            self.rng.pick(&["SetupExperiment", "EnterInit"])
        } else if sh.s == S::Init && self.rng.chance(0.3) {
            "ExitInit"
        } else if sh.s == S::Step && self.rng.chance(0.4) {
            "DoStep"
        } else {
            self.rng.pick(&funcs)
        };
        if !A::SEPARATE_SETUP && f == "SetupExperiment" {
            f = "EnterInit";
        }
        if f == "Status" && !A::SEPARATE_SETUP {
            f = "GetReal";
        }
        self.calls += 1;
        let legal_state = sh.s != S::Fatal && allowed(f).contains(&sh.s);
        let abi = self.abi;
        let r = &mut self.rng;
        let c = sh.c;
        let (status, bad): (St, bool) = match f {
            "NullInstance" => (abi.do_step(null_mut(), 0.0, H), true),
            "SetupExperiment" | "EnterInit" if f == "SetupExperiment" || !A::SEPARATE_SETUP => {
                let start = r.pick(&[0.0, 0.0, 0.0, 1.0, f64::NAN]);
                let stop = r.chance(0.5).then(|| r.pick(&[2.0, 50.0, 0.5, f64::NAN]));
                let bad =
                    !start.is_finite() || stop.is_some_and(|s| !(s.is_finite() && s >= start));
                let st = if A::SEPARATE_SETUP {
                    abi.setup(c, start, stop)
                } else {
                    abi.enter_init(c, start, stop)
                };
                if st == St::Ok {
                    sh.setup = true;
                    sh.time = start;
                    sh.stop = stop;
                    if !A::SEPARATE_SETUP {
                        sh.s = S::Init;
                    }
                }
                (st, bad)
            }
            "EnterInit" => {
                let st = abi.enter_init(c, 0.0, None);
                if st == St::Ok {
                    if !sh.setup {
                        sh.time = 0.0;
                        sh.setup = true;
                    }
                    sh.s = S::Init;
                }
                (st, false)
            }
            "ExitInit" => {
                let st = abi.exit_init(c);
                if st == St::Ok {
                    sh.s = S::Step;
                }
                (st, false)
            }
            "Terminate" => {
                let st = abi.terminate(c);
                if st == St::Ok {
                    sh.s = S::Terminated;
                }
                (st, false)
            }
            "Reset" => {
                let st = abi.reset(c);
                if st == St::Ok {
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
                let h = if r.chance(0.8) {
                    H
                } else {
                    r.pick(&[0.0, -H, f64::NAN, f64::INFINITY])
                };
                let st = abi.do_step(c, tc, h);
                let scale = sh.time.abs().max(1.0);
                let bad = !(tc.is_finite() && h.is_finite() && h > 0.0)
                    || (tc - sh.time).abs() > 1e-9 * scale
                    || sh.stop.is_some_and(|s| tc + h > s + 1e-9 * scale);
                if st == St::Ok {
                    sh.time = tc + h;
                }
                if st == St::Fatal {
                    sh.s = S::Fatal;
                }
                (st, bad)
            }
            "GetReal" | "SetReal" => {
                let n = r.below(4) as usize;
                let picked: Vec<Real> = (0..n).map(|_| r.pick(&self.reals)).collect();
                let vrs: Vec<u32> = picked.iter().map(|p| p.vr).collect();
                let mut vals: Vec<f64> = (0..n).map(|_| r.pick(VALUES)).collect();
                let null_vr = n > 0 && r.chance(0.05);
                let null_v = n > 0 && r.chance(0.05);
                let pv = if null_vr { null() } else { vrs.as_ptr() };
                let unknown = picked.iter().any(|p| !p.known);
                if f == "GetReal" {
                    let pval = if null_v {
                        null_mut()
                    } else {
                        vals.as_mut_ptr()
                    };
                    (abi.get_real(c, pv, n, pval), null_vr || null_v || unknown)
                } else {
                    let pval = if null_v { null() } else { vals.as_ptr() };
                    let nonfinite = vals.iter().any(|v| !v.is_finite());
                    let k = match sh.s {
                        S::Instantiated => Some(0),
                        S::Init => Some(1),
                        S::Step => Some(2),
                        _ => None,
                    };
                    // A variable that may not be set now may still be set to the value it
                    // holds (docs/fmu.md): such a set is no bad argument.
                    let mut unsettable = false;
                    for (p, v) in picked.iter().zip(&vals) {
                        if k.is_some_and(|k| p.set_in[k]) || !p.known {
                            continue;
                        }
                        let mut now = f64::NAN;
                        let same = sh.s == S::Step
                            && abi.get_real(c, &p.vr, 1, &mut now) == St::Ok
                            && now.to_bits() == v.to_bits();
                        unsettable |= !same;
                    }
                    (
                        abi.set_real(c, pv, n, pval),
                        null_vr || null_v || unknown || nonfinite || unsettable,
                    )
                }
            }
            "GetInteger" => (abi.get_int(c, self.unknown_int), true),
            "SetInteger" => (abi.set_int(c, self.unknown_int), true),
            "GetFMUstate" => {
                let reuse = !sh.states.is_empty() && r.chance(0.3);
                let mut p: C = if reuse { sh.states[0].0 } else { null_mut() };
                let null_arg = r.chance(0.05);
                let st = abi.get_state(c, if null_arg { null_mut() } else { &mut p });
                if st == St::Ok {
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
                    (abi.set_state(c, null_mut()), true)
                } else {
                    let k = r.below(sh.states.len() as u64) as usize;
                    let (p, (s, t, stop, setup)) = sh.states[k];
                    let st = abi.set_state(c, p);
                    if st == St::Ok {
                        (sh.s, sh.time, sh.stop, sh.setup) = (s, t, stop, setup);
                    }
                    (st, false)
                }
            }
            "FreeFMUstate" => {
                if sh.states.is_empty() || r.chance(0.1) {
                    let mut p: C = null_mut();
                    (abi.free_state(c, &mut p), false)
                } else {
                    let k = r.below(sh.states.len() as u64) as usize;
                    let mut p = sh.states[k].0;
                    let st = abi.free_state(c, &mut p);
                    if st == St::Ok {
                        assert!(p.is_null());
                        sh.states.remove(k);
                    }
                    (st, false)
                }
            }
            "Serialize" => {
                if sh.states.is_empty() {
                    let mut size = 0;
                    (abi.state_size(c, null_mut(), &mut size), true)
                } else {
                    let (p, saved) = sh.states[0];
                    let mut size = 0;
                    let st = abi.state_size(c, p, &mut size);
                    if st != St::Ok {
                        (st, false)
                    } else {
                        let short = r.chance(0.2);
                        let len = if short { size / 2 } else { size };
                        let mut buf = vec![0u8; len];
                        self.calls += 1;
                        let st = abi.serialize(c, p, buf.as_mut_ptr(), len);
                        if st == St::Ok {
                            sh.blobs.push((buf, saved));
                        }
                        (st, short)
                    }
                }
            }
            "Deserialize" => {
                if sh.blobs.is_empty() || r.chance(0.2) {
                    let junk = [1u8; 40];
                    let mut p: C = null_mut();
                    (abi.deserialize(c, junk.as_ptr(), junk.len(), &mut p), true)
                } else {
                    let (buf, saved) = sh.blobs.pop().unwrap();
                    let mut p: C = null_mut();
                    let st = abi.deserialize(c, buf.as_ptr(), buf.len(), &mut p);
                    if st == St::Ok {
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
                let bad =
                    n == 1 && (cats[0].is_null() || unsafe { CStr::from_ptr(cats[0]) } == c"bogus");
                (abi.debug_logging(c, r.below(2) == 1, n, cats.as_ptr()), bad)
            }
            "Unsupported" => (abi.unsupported(c), true),
            "Status" => {
                let mut t = 0.0;
                let st = abi.last_time(c, &mut t).unwrap();
                if st == St::Ok {
                    assert_eq!(t, sh.time);
                }
                (st, false)
            }
            other => unreachable!("{other}"),
        };
        if f == "NullInstance" {
            assert_eq!(status, St::Error);
            return;
        }
        if sh.s == S::Fatal && f != "DoStep" {
            assert_eq!(status, St::Error, "{f} on a fatal instance");
            return;
        }
        if !legal_state || bad {
            self.must_error += 1;
            assert_eq!(
                status,
                St::Error,
                "{f} in state {:?} (legal state {legal_state}, bad argument {bad})",
                sh.s
            );
        }
        match status {
            St::Ok => {
                self.ok_calls += 1;
                if f == "DoStep" {
                    self.ok_steps += 1;
                }
            }
            St::Error => {
                if sh.s != S::Fatal {
                    sh.s = S::Error;
                }
            }
            St::Fatal => sh.s = S::Fatal,
            St::Other(o) => panic!("{f} returned status {o}"),
        }
    }
}

/// The victim's legal script: set up and initialise, then one step and a read of some
/// outputs per `step` call.
struct Victim {
    c: C,
    n: usize,
    outputs: Vec<u32>,
    ys: Vec<f64>,
}

impl Victim {
    fn new<A: Abi>(abi: &A, outputs: Vec<u32>) -> Victim {
        let c = abi.instantiate(c"victim", false);
        assert!(!c.is_null());
        if A::SEPARATE_SETUP {
            assert_eq!(abi.setup(c, 0.0, Some(100.0)), St::Ok);
        }
        assert_eq!(abi.enter_init(c, 0.0, Some(100.0)), St::Ok);
        assert_eq!(abi.exit_init(c), St::Ok);
        Victim {
            c,
            n: 0,
            outputs,
            ys: vec![],
        }
    }
    fn step<A: Abi>(&mut self, abi: &A) {
        let t = self.n as f64 * H;
        assert_eq!(abi.do_step(self.c, t, H), St::Ok, "victim step {}", self.n);
        let mut y = vec![0.0; self.outputs.len()];
        assert_eq!(
            abi.get_real(self.c, self.outputs.as_ptr(), y.len(), y.as_mut_ptr()),
            St::Ok
        );
        self.ys.extend(y);
        self.n += 1;
    }
}

const VICTIM_STEPS: usize = 200;

fn chaos<A: Abi>(abi: &A, vars: &[Variable], seed: u64, what: &str) -> usize {
    let outputs: Vec<u32> = vars
        .iter()
        .filter(|v| v.var_type == VarType::Real && v.causality == Causality::Output)
        .map(|v| v.value_reference)
        .take(16)
        .collect();
    let mut alone = Victim::new(abi, outputs.clone());
    for _ in 0..VICTIM_STEPS {
        alone.step(abi);
    }
    abi.free(alone.c);
    let mut run = Run {
        abi,
        rng: Rng(seed),
        reals: reals(vars),
        unknown_int: vars.iter().map(|v| v.value_reference).max().unwrap_or(0) + 200_000,
        calls: 0,
        must_error: 0,
        ok_calls: 0,
        ok_steps: 0,
    };
    let mut victim = Victim::new(abi, outputs);
    let mut shadows: Vec<Shadow> = (0..4).map(|_| run.new_instance()).collect();
    while run.calls < CALLS {
        let k = run.rng.below(4) as usize;
        if run.rng.chance(0.0005) {
            abi.free(shadows[k].c);
            shadows[k] = run.new_instance();
        }
        run.call(&mut shadows[k]);
        if run.calls.is_multiple_of(100) && victim.n < VICTIM_STEPS {
            victim.step(abi);
        }
    }
    while victim.n < VICTIM_STEPS {
        victim.step(abi);
    }
    assert!(
        victim
            .ys
            .iter()
            .zip(&alone.ys)
            .all(|(a, b)| a.to_bits() == b.to_bits()),
        "{what}: the victim's results changed"
    );
    for sh in shadows {
        abi.free(sh.c);
    }
    abi.free(victim.c);
    eprintln!(
        "{what}: {} calls, {} of them had to fail, {} succeeded ({} steps)",
        run.calls, run.must_error, run.ok_calls, run.ok_steps
    );
    assert!(
        run.must_error > CALLS / 6,
        "{what}: too few illegal calls: {}",
        run.must_error
    );
    assert!(
        run.ok_calls > CALLS / 5 && run.ok_steps > 200,
        "{what}: too few legal calls ({} ok, {} steps)",
        run.ok_calls,
        run.ok_steps
    );
    run.calls
}

/// The directory of this build's libraries (`target/<profile>`).
fn lib_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    exe.parent().and_then(Path::parent).unwrap().to_path_buf()
}

fn library(krate: &str) -> PathBuf {
    let p = lib_dir().join(format!("lib{}.so", krate.replace('-', "_")));
    assert!(
        p.is_file(),
        "{} not found: build the FMU binaries first (cargo build --release --workspace)",
        p.display()
    );
    p
}

/// The consist of the test: a locomotive and a loaded wagon (instantiation, initialisation
/// and reset cost in proportion to the vehicles; the FMI layer is the same).
const SHORT_TRAIN: &str = "name = \"DF4 + 1 loaded C62\"\ncoupler_gap_m = 0.0\n\
    [[vehicles]]\nvehicle = \"df4\"\n[[vehicles]]\nvehicle = \"c62-loaded\"\n";

/// The resources of both shipped FMUs: the bridge FMU over one 16 m span from chainage
/// 10 m of the embedded route (a small modal analysis per initialisation), the train FMU
/// over [`SHORT_TRAIN`].
fn resources() -> (tempfile::TempDir, tempfile::TempDir) {
    let n = curvebridge_fmu_train_model::wheelsets(SHORT_TRAIN, "train", None).unwrap();
    let span = curvebridge_bridge::BridgeSpec {
        id: "S16".into(),
        start_chainage_m: 10.0,
        n_spans: 1,
        span_m: 16.0,
        pier_heights_m: vec![],
        ..curvebridge_fmu_bridge_model::seed_case_bridge()
    };
    let b = curvebridge_fmu_bridge_model::resources(
        curvebridge_fmu_bridge_model::default_route_toml(),
        "route",
        &[span],
        "S16",
        n,
    )
    .unwrap();
    let t = curvebridge_fmu_train_model::resources(SHORT_TRAIN, "train", None).unwrap();
    let write = |files: Vec<(String, Vec<u8>)>| {
        let d = tempfile::Builder::new()
            .prefix("random calls ")
            .tempdir()
            .unwrap();
        for (name, bytes) in files {
            std::fs::write(d.path().join(name), bytes).unwrap();
        }
        d
    };
    (write(b), write(t))
}

#[test]
fn random_calls_on_both_fmus_in_both_fmi_versions_answer_every_illegal_call_with_error() {
    let (bridge_res, train_res) = resources();
    let mut total = 0;
    for (name, build, dir, seed) in [
        (
            "bridge",
            curvebridge_fmu_bridge_model::build as curvebridge_fmi2::Constructor,
            bridge_res.path(),
            20261222u64,
        ),
        (
            "train",
            curvebridge_fmu_train_model::build as curvebridge_fmi2::Constructor,
            train_res.path(),
            20261223u64,
        ),
    ] {
        let model = build(dir).unwrap();
        let vars = model.subsystem.variables().to_vec();
        let guid =
            curvebridge_fmi2::model_description::generate(&model.info, model.subsystem.as_ref())
                .unwrap()
                .guid;
        let token =
            curvebridge_fmi3::model_description::generate(&model.info, model.subsystem.as_ref())
                .unwrap()
                .token;
        let fmi2 = Fmi2 {
            f: Fmi2Fns::load(&library(&format!("curvebridge-fmu-{name}"))),
            guid: CString::new(guid).unwrap(),
            uri: CString::new(curvebridge_fmi2::uri::file_uri(dir)).unwrap(),
            cb: t2::fmi2CallbackFunctions {
                // SAFETY: curvebridge FMUs call the logger with "%s" and one string.
                logger: unsafe { curvebridge_fmi2::host::variadic_logger(log2) },
                allocateMemory: None,
                freeMemory: None,
                stepFinished: None,
                componentEnvironment: null_mut(),
            },
        };
        let t0 = std::time::Instant::now();
        total += chaos(&fmi2, &vars, seed, &format!("{name} FMI 2.0"));
        eprintln!("  {:.2} s", t0.elapsed().as_secs_f64());
        drop(fmi2);
        let fmi3 = Fmi3 {
            f: Fmi3Fns::load(&library(&format!("curvebridge-fmu-{name}3"))),
            token: CString::new(token).unwrap(),
            dir: CString::new(curvebridge_fmi3::package::resource_path(dir)).unwrap(),
        };
        let t0 = std::time::Instant::now();
        total += chaos(&fmi3, &vars, seed + 1, &format!("{name} FMI 3.0"));
        eprintln!("  {:.2} s", t0.elapsed().as_secs_f64());
    }
    eprintln!(
        "{total} calls in all, {} messages logged",
        LOGGED.lock().unwrap()
    );
    assert!(total >= 4 * CALLS);
}
