//! The packaged lag FMU (`pack` of this crate, binary built from `examples/lag_fmu3.rs` by
//! `cargo test`) loaded by the master's FMI 3.0 importer (`curvebridge_master::loaded`)
//! and driven as a `Subsystem`: the closed form y = K u + (y0 − K u) e^{−t/τ} to 1e-12,
//! Int32/Boolean/String values, and the state ticket rollback reproducing a step exactly.

#[path = "../examples/models/lag.rs"]
mod lag;

use curvebridge_cosim::Subsystem;
use curvebridge_master::loaded::LoadedFmu;

fn lag_fmu(dir: &std::path::Path) -> std::path::PathBuf {
    let exe = std::env::current_exe().unwrap();
    let binary = exe
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("examples/liblag_fmu3.so");
    assert!(
        binary.exists(),
        "{} not built (cargo test builds the examples)",
        binary.display()
    );
    curvebridge_fmi3::package::build_fmu(
        dir,
        lag::build,
        vec![(lag::RESOURCE.to_string(), b"packed".to_vec())],
        &binary,
        "<p>test</p>",
    )
    .unwrap()
    .path
}

#[test]
fn the_master_runs_an_fmi3_fmu_to_its_closed_form_within_1e_12() {
    let dir = tempfile::tempdir().unwrap();
    let path = lag_fmu(dir.path());
    let entries = curvebridge_fmi2::package::list_entries(&path).unwrap();
    assert!(
        entries
            .iter()
            .any(|(n, _)| n == "binaries/x86_64-linux/lag.so"),
        "{entries:?}"
    );
    let mut f = LoadedFmu::load(&path, "lag", &Default::default()).unwrap();
    assert!(matches!(f, LoadedFmu::Fmi3(_)));
    let md = f.model_description();
    assert_eq!(md.fmi_version, "3.0");
    let vr = |name: &str| md.variable(name).unwrap().value_reference;
    let (u, y, steps, hold, label) = (vr("u"), vr("y"), vr("steps"), vr("hold"), vr("label"));
    f.setup(0.0, Some(2.0)).unwrap();
    f.set_real(&[u], &[0.75]).unwrap();
    f.initialize().unwrap();
    let h = 0.01;
    let mut out = [0.0];
    for i in 0..100 {
        f.do_step(i as f64 * h, h).unwrap();
    }
    // Rollback: save at t = 1, step, restore, step again — the same value.
    let mut ticket = Vec::new();
    f.save_state(&mut ticket).unwrap();
    f.do_step(1.0, h).unwrap();
    f.get_real(&[y], &mut out).unwrap();
    let first = out[0];
    f.restore_state(&ticket).unwrap();
    f.do_step(1.0, h).unwrap();
    f.get_real(&[y], &mut out).unwrap();
    assert_eq!(out[0], first);
    for i in 101..200 {
        f.do_step(i as f64 * h, h).unwrap();
    }
    f.get_real(&[y], &mut out).unwrap();
    let exact = 1.5 + (1.0 - 1.5) * (-2.0f64 / 0.5).exp();
    assert!((out[0] - exact).abs() < 1e-12, "{} vs {exact}", out[0]);
    let mut n = [0];
    f.get_integer(&[steps], &mut n).unwrap();
    assert_eq!(n[0], 200, "the rolled-back step is undone with the state");
    let mut b = [true];
    f.get_boolean(&[hold], &mut b).unwrap();
    assert!(!b[0]);
    let mut s = [String::new()];
    f.get_string(&[label], &mut s).unwrap();
    assert_eq!(s[0], "packed");
}

#[test]
fn a_wrong_token_is_reported_with_the_fmus_own_words() {
    let dir = tempfile::tempdir().unwrap();
    let path = lag_fmu(dir.path());
    let unpacked = tempfile::tempdir().unwrap();
    unpack(&path, unpacked.path());
    let md = unpacked.path().join("modelDescription.xml");
    let xml = std::fs::read_to_string(&md).unwrap();
    let at = xml.find("instantiationToken=\"{").unwrap() + 21;
    let bad = format!("{}0{}", &xml[..at], &xml[at + 1..]);
    std::fs::write(&md, bad).unwrap();
    let err = LoadedFmu::load(unpacked.path(), "lag", &Default::default())
        .err()
        .expect("a wrong token must fail")
        .to_string();
    assert!(
        err.contains("fmi3InstantiateCoSimulation") && err.contains("does not match"),
        "{err}"
    );
}

/// Unpack an FMU with the FMI 2.0 layer's archive reader.
fn unpack(fmu: &std::path::Path, to: &std::path::Path) {
    for (name, _) in curvebridge_fmi2::package::list_entries(fmu).unwrap() {
        let p = to.join(&name);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(
            &p,
            curvebridge_fmi2::package::read_entry(fmu, &name).unwrap(),
        )
        .unwrap();
    }
}
