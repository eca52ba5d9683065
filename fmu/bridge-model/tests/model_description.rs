//! `modelDescription/bridge.xml` and `modelDescription/train.xml` are what the FMUs
//! generate for the default train and bridge (regenerate with CURVEBRIDGE_BLESS=1 after a
//! deliberate interface change), and they satisfy the structural rules of FMI 2.0.5 §2.2.8
//! checked here independently of the generator: every output once in Outputs and in
//! InitialUnknowns, each with an explicit dependencies attribute.

use std::path::{Path, PathBuf};

use curvebridge_fmu_bridge_model as bridge_model;
use curvebridge_fmu_train_model as train_model;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn default_xml(which: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let train = train_model::default_train_toml();
    let n = train_model::wheelsets(train, "default train", None).unwrap();
    let (files, model) = if which == "bridge" {
        let bridges: Vec<_> = curvebridge_study::Inventory::embedded_default()
            .rows()
            .iter()
            .map(|r| r.to_spec())
            .collect();
        let files = bridge_model::resources(
            bridge_model::default_route_toml(),
            "default route",
            &bridges,
            bridge_model::DEFAULT_BRIDGE_ID,
            n,
        )
        .unwrap();
        (files, bridge_model::build as curvebridge_fmi2::Constructor)
    } else {
        (
            train_model::resources(train, "default train", None).unwrap(),
            train_model::build as curvebridge_fmi2::Constructor,
        )
    };
    for (name, bytes) in files {
        std::fs::write(dir.path().join(name), bytes).unwrap();
    }
    let m = model(dir.path()).unwrap();
    curvebridge_fmi2::model_description::generate(&m.info, m.subsystem.as_ref())
        .unwrap()
        .xml
}

fn check_kept(which: &str) -> String {
    let xml = default_xml(which);
    let file = root().join(format!("modelDescription/{which}.xml"));
    if std::env::var_os("CURVEBRIDGE_BLESS").is_some() {
        std::fs::write(&file, &xml).unwrap();
    }
    let kept = std::fs::read_to_string(&file).unwrap_or_default();
    assert!(
        kept == xml,
        "{} is stale: rerun with CURVEBRIDGE_BLESS=1",
        file.display()
    );
    xml
}

/// Structural check of ModelStructure against ModelVariables, by plain text parsing.
fn check_structure(xml: &str) {
    let vars: Vec<&str> = xml.split("<ScalarVariable ").skip(1).collect();
    let outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.contains("causality=\"output\""))
        .map(|(i, _)| i + 1)
        .collect();
    assert!(!outputs.is_empty());
    let section = |tag: &str| -> Vec<String> {
        let s = xml
            .split(&format!("<{tag}>"))
            .nth(1)
            .unwrap()
            .split(&format!("</{tag}>"))
            .next()
            .unwrap();
        s.split("<Unknown ").skip(1).map(String::from).collect()
    };
    for tag in ["Outputs", "InitialUnknowns"] {
        let unknowns = section(tag);
        let idx: Vec<usize> = unknowns
            .iter()
            .map(|u| {
                u.split("index=\"")
                    .nth(1)
                    .unwrap()
                    .split('"')
                    .next()
                    .unwrap()
                    .parse()
                    .unwrap()
            })
            .collect();
        assert_eq!(idx, outputs, "{tag} lists every output once, in order");
        assert!(
            unknowns.iter().all(|u| u.contains("dependencies=\"")),
            "{tag}: explicit dependencies"
        );
    }
    // The coupling outputs have no direct feedthrough.
    for u in section("Outputs") {
        assert!(
            u.contains("dependencies=\"\""),
            "an output with direct feedthrough: {u}"
        );
    }
}

#[test]
fn kept_model_descriptions_are_current_and_complete() {
    for which in ["bridge", "train"] {
        let xml = check_kept(which);
        check_structure(&xml);
        for name in [
            "wheelset[0].s",
            "wheelset[0].Fz",
            "wheelset[0].rail_z",
            "wheelset[0].cant",
        ] {
            assert!(
                xml.contains(&format!("name=\"{name}\"")),
                "{which}: no {name}"
            );
        }
    }
}
