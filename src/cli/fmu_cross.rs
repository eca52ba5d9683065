//! The binaries of `curvebridge fmu` for platforms other than this one: Windows x86-64
//! DLLs cross-built with the Rust target `x86_64-pc-windows-gnu` and the MinGW-w64 linker
//! (`x86_64-w64-mingw32-gcc`, or env `CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER`).
//!
//! A DLL found in `--lib-dir` is used as it is. Otherwise, from a source checkout, the
//! DLLs are built with `cargo build --release --target <target> -p <crates>` when one is
//! missing or older than the Linux binary packed beside it (both come from the same
//! sources), and taken from `target/<target>/release`.

use std::path::{Path, PathBuf};

use curvebridge_fmi2::package::{Platform, PlatformBinary};

/// Why a platform's binaries are not there.
pub enum Missing {
    /// The toolchain to build them is not installed (the reason).
    Toolchain(String),
    /// The build ran and failed.
    Failed(anyhow::Error),
}

/// The binary of each crate of `krates` for `platform`, in order; `host` holds the
/// host binaries of the same crates (their age tells whether a cross-built one is stale).
pub fn binaries(
    platform: Platform,
    lib_dir: &Path,
    krates: &[String],
    host: &[Vec<PlatformBinary>],
) -> Result<Vec<PathBuf>, Missing> {
    let files: Vec<String> = krates
        .iter()
        .map(|k| platform.library_file(&k.replace('-', "_")))
        .collect();
    let given: Vec<PathBuf> = files.iter().map(|f| lib_dir.join(f)).collect();
    if given.iter().all(|p| p.is_file()) {
        return Ok(given);
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    if !root.join("Cargo.toml").exists() {
        return Err(Missing::Toolchain(format!(
            "{} not in {} and no source checkout to build it in",
            files.join(", "),
            lib_dir.display()
        )));
    }
    let target = platform.rust_target();
    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let built: Vec<PathBuf> = files
        .iter()
        .map(|f| target_dir.join(target).join("release").join(f))
        .collect();
    let fresh = built.iter().zip(host).all(|(b, h)| {
        let age = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
        match (age(b), h.first().and_then(|h| age(&h.path))) {
            (Some(b), Some(h)) => b >= h,
            (Some(_), None) => true,
            _ => false,
        }
    });
    if fresh {
        return Ok(built);
    }
    let linker = toolchain(target).map_err(Missing::Toolchain)?;
    let mut args = vec!["build", "--release", "--target", target];
    for k in krates {
        args.extend(["-p", k.as_str()]);
    }
    eprintln!(
        "building the {} binaries: cargo {}",
        platform.fmi2_dir(),
        args.join(" ")
    );
    let mut cmd =
        std::process::Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    cmd.args(&args).current_dir(root);
    cmd.env(linker_var(target), &linker);
    let status = cmd
        .status()
        .map_err(|e| Missing::Failed(anyhow::anyhow!("cannot run cargo: {e}")))?;
    if !status.success() {
        return Err(Missing::Failed(anyhow::anyhow!(
            "cargo {} failed",
            args.join(" ")
        )));
    }
    match built.iter().find(|p| !p.is_file()) {
        Some(p) => Err(Missing::Failed(anyhow::anyhow!(
            "'{}' still missing after the build",
            p.display()
        ))),
        None => Ok(built),
    }
}

/// `CARGO_TARGET_<TRIPLE>_LINKER`.
fn linker_var(target: &str) -> String {
    format!(
        "CARGO_TARGET_{}_LINKER",
        target.to_ascii_uppercase().replace('-', "_")
    )
}

/// The linker of `target` if the Rust target and the linker are installed, else why not.
fn toolchain(target: &str) -> Result<String, String> {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let libdir = std::process::Command::new(&rustc)
        .args(["--print", "target-libdir", "--target", target])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()));
    let has_std = libdir
        .and_then(|d| std::fs::read_dir(d).ok())
        .is_some_and(|mut d| {
            d.any(|e| e.is_ok_and(|e| e.file_name().to_string_lossy().starts_with("libstd-")))
        });
    if !has_std {
        return Err(format!(
            "the Rust target is not installed: rustup target add {target}"
        ));
    }
    let linker =
        std::env::var(linker_var(target)).unwrap_or_else(|_| "x86_64-w64-mingw32-gcc".to_string());
    if !on_path(&linker) {
        return Err(format!(
            "no linker '{linker}' (Debian: apt-get install gcc-mingw-w64-x86-64)"
        ));
    }
    Ok(linker)
}

fn on_path(program: &str) -> bool {
    let p = Path::new(program);
    if p.components().count() > 1 {
        return p.is_file();
    }
    std::env::var_os("PATH")
        .is_some_and(|path| std::env::split_paths(&path).any(|d| d.join(program).is_file()))
}
