//! Package the test FMUs (beam.fmu, oscillator.fmu) into a directory:
//! `pack_test_fmus OUT_DIR` — the cdylibs are taken from this program's own directory
//! (`target/<profile>/examples/`), where `cargo build --examples` puts them.
#[path = "models/mod.rs"]
mod models;

use curvebridge_fmi2::{model_description, package};

fn main() {
    if let Err(e) = run() {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let out = std::path::PathBuf::from(
        std::env::args()
            .nth(1)
            .ok_or("usage: pack_test_fmus OUT_DIR")?,
    );
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let dir = exe.parent().ok_or("no exe dir")?;
    type Build = fn(&str) -> Result<curvebridge_fmi2::Model, String>;
    let cases: [(&str, &str, &str, Build); 2] = [
        (
            "beam",
            "libbeam_fmu.so",
            models::BEAM_PROPERTIES,
            models::beam_from_text,
        ),
        (
            "oscillator",
            "liboscillator_fmu.so",
            models::OSCILLATOR_PROPERTIES,
            models::oscillator_from_text,
        ),
    ];
    for (name, lib, props, build) in cases {
        let text = "# start values (name = value)\n";
        let model = build(text)?;
        let md = model_description::generate(&model.info, model.subsystem.as_ref())?;
        let so = dir.join(lib);
        let binary = std::fs::read(&so)
            .map_err(|e| format!("{}: {e} (build with cargo build --examples)", so.display()))?;
        let doc = format!(
            "<html><body><h1>{name}</h1><p>{}</p></body></html>\n",
            model.info.description
        );
        let path = out.join(format!("{name}.fmu"));
        package::write_fmu(
            &path,
            &package::FmuContents {
                model_identifier: &model.info.model_identifier,
                model_description: &md.xml,
                binary: &binary,
                resources: vec![(props.to_string(), text.as_bytes().to_vec())],
                documentation: vec![("index.html".into(), doc.into_bytes())],
            },
        )?;
        println!("{}", path.display());
    }
    Ok(())
}
