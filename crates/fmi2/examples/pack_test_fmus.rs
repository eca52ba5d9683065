//! Package the test FMUs (beam.fmu, oscillator.fmu) into a directory:
//! `pack_test_fmus OUT_DIR` — the cdylibs are taken from this program's own directory
//! (`target/<profile>/examples/`), where `cargo build --examples` puts them.
#[path = "models/mod.rs"]
mod models;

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
    let cases: [(&str, &str, curvebridge_fmi2::Constructor); 2] = [
        (
            "libbeam_fmu.so",
            models::BEAM_PROPERTIES,
            models::build_beam,
        ),
        (
            "liboscillator_fmu.so",
            models::OSCILLATOR_PROPERTIES,
            models::build_oscillator,
        ),
    ];
    for (lib, props, build) in cases {
        let text = b"# start values (name = value)\n".to_vec();
        let packed = curvebridge_fmi2::package::build_fmu(
            &out,
            build,
            vec![(props.to_string(), text)],
            &dir.join(lib),
            "<p>A test model of the generic FMI 2.0 layer.</p>",
        )
        .map_err(|e| e.to_string())?;
        println!("{}", packed.path.display());
    }
    Ok(())
}
