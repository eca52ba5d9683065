//! 1,000 instantiate/use/free cycles leak nothing: a counting global allocator sees the
//! same number of live bytes before and after. It counts per thread (bytes allocated
//! minus bytes freed by the test's own thread), so the test harness's other threads
//! cannot disturb the count.

mod common;
#[path = "../examples/models/mod.rs"]
mod models;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ptr::null_mut;

use common::*;
use curvebridge_fmi2::types::{fmi2Status::*, *};

curvebridge_fmi2::export_fmu!(models::build_oscillator);

struct Counting;

thread_local! {
    static LIVE: Cell<isize> = const { Cell::new(0) };
}

fn add(n: isize) {
    // `try_with`: allocations during thread teardown are simply not counted.
    let _ = LIVE.try_with(|c| c.set(c.get() + n));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        add(l.size() as isize);
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        add(-(l.size() as isize));
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        add(n as isize - l.size() as isize);
        unsafe { System.realloc(p, l, n) }
    }
}

#[global_allocator]
static A: Counting = Counting;

fn cycle(cb: &fmi2CallbackFunctions, guid: &std::ffi::CStr, uri: &std::ffi::CStr) {
    unsafe {
        let c = fmi2Instantiate(
            c"leak".as_ptr(),
            fmi2Type::fmi2CoSimulation,
            guid.as_ptr(),
            uri.as_ptr(),
            cb,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        for n in 0..5 {
            assert_eq!(fmi2DoStep(c, n as f64 * 0.01, 0.01, 1), fmi2OK);
        }
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2OK);
        let mut kept: fmi2FMUstate = null_mut(); // not freed: FreeInstance frees it
        assert_eq!(fmi2GetFMUstate(c, &mut kept), fmi2OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), fmi2OK);
        let mut buf = vec![0 as fmi2Byte; size];
        assert_eq!(fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), fmi2OK);
        assert_eq!(
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut s),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(c, s), fmi2OK);
        let vr = 99u32;
        let mut v = 0.0;
        assert_eq!(fmi2GetReal(c, &vr, 1, &mut v), fmi2Error); // an error message too
        let names = [c"x".as_ptr()];
        let mut out: [fmi2String; 1] = [std::ptr::null()];
        let _ = fmi2GetString(c, &0, 1, out.as_mut_ptr());
        let _ = names;
        fmi2FreeInstance(c);
    }
}

#[test]
fn thousand_instantiate_free_cycles_leak_no_byte() {
    let log = Log::default();
    let cb = callbacks(&log);
    let m = models::oscillator_from_text("").unwrap();
    let guid = cstring(
        &curvebridge_fmi2::model_description::generate(&m.info, m.subsystem.as_ref())
            .unwrap()
            .guid,
    );
    drop(m);
    let res = resources(models::OSCILLATOR_PROPERTIES, "");
    let uri = cstring(&curvebridge_fmi2::uri::file_uri(res.path()));
    // Warm up (lazy statics of std, the log vector's capacity).
    for _ in 0..3 {
        cycle(&cb, &guid, &uri);
    }
    log.take();
    log.0.lock().unwrap().shrink_to_fit();
    let before = LIVE.with(|c| c.get());
    for _ in 0..1000 {
        cycle(&cb, &guid, &uri);
        log.0.lock().unwrap().clear();
    }
    log.0.lock().unwrap().shrink_to_fit();
    let after = LIVE.with(|c| c.get());
    assert_eq!(
        after - before,
        0,
        "live bytes grew by {} over 1000 cycles",
        after - before
    );
}
