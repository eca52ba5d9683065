//! Package the FMI 3.0 test FMU (lag.fmu) into a directory: `pack_lag_fmu3 OUT_DIR` —
//! the cdylib is taken from this program's own directory (`target/<profile>/examples/`),
//! where `cargo build --examples` puts it.
#[path = "models/lag.rs"]
mod lag;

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
            .ok_or("usage: pack_lag_fmu3 OUT_DIR")?,
    );
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let dir = exe.parent().ok_or("no exe dir")?;
    let packed = curvebridge_fmi3::package::build_fmu(
        &out,
        lag::build,
        vec![(lag::RESOURCE.to_string(), b"lag".to_vec())],
        &dir.join("liblag_fmu3.so"),
        "<p>A test model of the generic FMI 3.0 layer.</p>",
    )
    .map_err(|e| e.to_string())?;
    println!("{}", packed.path.display());
    Ok(())
}
