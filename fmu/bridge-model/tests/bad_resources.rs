//! Missing or corrupted files in an FMU's `resources/`: the shipped binaries (bridge and
//! train, FMI 2.0 and FMI 3.0, the cdylibs built in this target directory) refuse to
//! instantiate — NULL, with an Error-status message through the importer's logger that
//! names the file — and never crash the host. Each resource file is removed, cut in half,
//! replaced by bytes that are not text, and replaced by text of the wrong shape.

use std::ffi::{CStr, CString, c_char, c_void};
use std::path::{Path, PathBuf};
use std::ptr::null;
use std::sync::Mutex;

use curvebridge_fmi2::types as t2;
use curvebridge_fmi3::types as t3;

/// What the logger received: (status is Error, message).
#[derive(Default)]
struct Log(Mutex<Vec<(bool, String)>>);

unsafe extern "C" fn log2(
    env: t2::fmi2ComponentEnvironment,
    _instance: t2::fmi2String,
    status: t2::fmi2Status,
    _category: t2::fmi2String,
    _format: t2::fmi2String,
    arg: *const c_char,
) {
    let log = unsafe { &*(env as *const Log) };
    let text = unsafe { CStr::from_ptr(arg) }
        .to_string_lossy()
        .into_owned();
    log.0
        .lock()
        .unwrap()
        .push((status == t2::fmi2Status::fmi2Error, text));
}

unsafe extern "C" fn log3(
    env: t3::fmi3InstanceEnvironment,
    status: t3::fmi3Status,
    _category: t3::fmi3String,
    message: t3::fmi3String,
) {
    let log = unsafe { &*(env as *const Log) };
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    log.0
        .lock()
        .unwrap()
        .push((status == t3::fmi3Status::fmi3Error, text));
}

fn library(krate: &str) -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().and_then(Path::parent).unwrap();
    let p = dir.join(format!("lib{}.so", krate.replace('-', "_")));
    assert!(
        p.is_file(),
        "{} not found: build the FMU binaries first (cargo build --release --workspace)",
        p.display()
    );
    p
}

/// Instantiate the FMI 2.0 binary on `dir`; whether it refused, and what it logged.
fn try2(lib: &libloading::Library, guid: &str, dir: &Path) -> (bool, Vec<(bool, String)>) {
    let log = Log::default();
    let cb = t2::fmi2CallbackFunctions {
        // SAFETY: curvebridge FMUs call the logger with "%s" and one string.
        logger: unsafe { curvebridge_fmi2::host::variadic_logger(log2) },
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: &log as *const Log as *mut c_void,
    };
    let guid = CString::new(guid).unwrap();
    let uri = CString::new(curvebridge_fmi2::uri::file_uri(dir)).unwrap();
    unsafe {
        let inst: libloading::Symbol<t2::fmi2InstantiateTYPE> =
            lib.get(b"fmi2Instantiate").unwrap();
        let free: libloading::Symbol<t2::fmi2FreeInstanceTYPE> =
            lib.get(b"fmi2FreeInstance").unwrap();
        let c = inst(
            c"bad".as_ptr(),
            t2::fmi2Type::fmi2CoSimulation,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb,
            0,
            0,
        );
        let refused = c.is_null();
        if !refused {
            free(c);
        }
        (refused, log.0.into_inner().unwrap())
    }
}

/// The same for the FMI 3.0 binary.
fn try3(lib: &libloading::Library, token: &str, dir: &Path) -> (bool, Vec<(bool, String)>) {
    let log = Log::default();
    let token = CString::new(token).unwrap();
    let path = CString::new(curvebridge_fmi3::package::resource_path(dir)).unwrap();
    unsafe {
        let inst: libloading::Symbol<t3::fmi3InstantiateCoSimulationTYPE> =
            lib.get(b"fmi3InstantiateCoSimulation").unwrap();
        let free: libloading::Symbol<t3::fmi3FreeInstanceTYPE> =
            lib.get(b"fmi3FreeInstance").unwrap();
        let c = inst(
            c"bad".as_ptr(),
            token.as_ptr(),
            path.as_ptr(),
            false,
            false,
            false,
            false,
            null(),
            0,
            &log as *const Log as *mut c_void,
            Some(log3),
            None,
        );
        let refused = c.is_null();
        if !refused {
            free(c);
        }
        (refused, log.0.into_inner().unwrap())
    }
}

/// Ways to spoil a file: (what, new content or None = removed).
fn spoilers(original: &[u8]) -> Vec<(&'static str, Option<Vec<u8>>)> {
    vec![
        ("missing", None),
        ("cut in half", Some(original[..original.len() / 2].to_vec())),
        (
            "not text",
            Some(vec![0xff, 0xfe, 0x00, 0x9c, 0x80, 0x00, 0x01]),
        ),
        (
            "wrong shape",
            Some(b"[[[ {\"wheelsets\": \"many\"} = 3 ]]]\n".to_vec()),
        ),
    ]
}

#[test]
fn spoiled_resources_are_refused_with_the_file_named_in_both_fmi_versions() {
    let train = curvebridge_fmu_train_model::default_train_toml();
    let n = curvebridge_fmu_train_model::wheelsets(train, "train", None).unwrap();
    let bridge_files = curvebridge_fmu_bridge_model::resources(
        curvebridge_fmu_bridge_model::default_route_toml(),
        "route",
        &[curvebridge_fmu_bridge_model::seed_case_bridge()],
        curvebridge_fmu_bridge_model::DEFAULT_BRIDGE_ID,
        n,
    )
    .unwrap();
    let train_files = curvebridge_fmu_train_model::resources(train, "train", None).unwrap();
    let mut cases = 0;
    for (name, build, files) in [
        (
            "bridge",
            curvebridge_fmu_bridge_model::build as curvebridge_fmi2::Constructor,
            bridge_files,
        ),
        (
            "train",
            curvebridge_fmu_train_model::build as curvebridge_fmi2::Constructor,
            train_files,
        ),
    ] {
        let good = tempfile::tempdir().unwrap();
        for (f, bytes) in &files {
            std::fs::write(good.path().join(f), bytes).unwrap();
        }
        let model = build(good.path()).unwrap();
        let guid =
            curvebridge_fmi2::model_description::generate(&model.info, model.subsystem.as_ref())
                .unwrap()
                .guid;
        let token =
            curvebridge_fmi3::model_description::generate(&model.info, model.subsystem.as_ref())
                .unwrap()
                .token;
        let lib2 = unsafe { libloading::Library::new(library(&format!("curvebridge-fmu-{name}"))) }
            .unwrap();
        let lib3 =
            unsafe { libloading::Library::new(library(&format!("curvebridge-fmu-{name}3"))) }
                .unwrap();
        // The unspoiled resources instantiate.
        assert!(
            !try2(&lib2, &guid, good.path()).0,
            "{name}: good resources refused"
        );
        assert!(
            !try3(&lib3, &token, good.path()).0,
            "{name}: good resources refused"
        );
        for (file, bytes) in &files {
            for (how, content) in spoilers(bytes) {
                let dir = tempfile::tempdir().unwrap();
                for (f, b) in &files {
                    std::fs::write(dir.path().join(f), b).unwrap();
                }
                let p = dir.path().join(file);
                match &content {
                    None => std::fs::remove_file(&p).unwrap(),
                    Some(c) => std::fs::write(&p, c).unwrap(),
                }
                for (version, (refused, log)) in [
                    ("FMI 2.0", try2(&lib2, &guid, dir.path())),
                    ("FMI 3.0", try3(&lib3, &token, dir.path())),
                ] {
                    let what = format!("{name} {version}, {file} {how}");
                    assert!(refused, "{what}: instantiated");
                    assert!(
                        log.iter()
                            .any(|(error, m)| *error && m.contains(file.as_str())),
                        "{what}: no Error message naming the file: {log:?}"
                    );
                    if how == "wrong shape" && cases < 4 {
                        eprintln!("{what}: {}", log.last().map_or("", |l| l.1.as_str()));
                    }
                    cases += 1;
                }
            }
        }
    }
    eprintln!("{cases} spoiled-resource instantiations refused with the file named");
    assert!(cases >= 2 * 4 * 4);
}
