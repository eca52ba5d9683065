//! FMU packaging (FMI 2.0.5 §2.3): a zip archive, deflate only, holding
//! `modelDescription.xml`, one binary per platform (`binaries/linux64/<modelIdentifier>.so`,
//! `binaries/win64/<modelIdentifier>.dll`), `resources/`, `documentation/` and the icon
//! `model.png`. Entries get a fixed timestamp, so the same inputs give the same bytes.

use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;

use crate::{Error, Result};

/// A platform an FMU can carry a binary for (x86-64 only).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Platform {
    Linux64,
    Win64,
}

impl Platform {
    /// Every platform, in the order they are packed.
    pub const ALL: [Platform; 2] = [Platform::Linux64, Platform::Win64];

    /// The platform this code was built for.
    pub const HOST: Platform = if cfg!(windows) {
        Platform::Win64
    } else {
        Platform::Linux64
    };

    /// The FMI 2.0 directory under `binaries/` (FMI 2.0.5 §2.3).
    pub fn fmi2_dir(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
        }
    }

    /// The FMI 3.0 platform tuple under `binaries/` (FMI 3.0 §2.5.1.1).
    pub fn fmi3_dir(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64-linux",
            Platform::Win64 => "x86_64-windows",
        }
    }

    /// The extension of a shared library.
    pub fn extension(self) -> &'static str {
        match self {
            Platform::Linux64 => "so",
            Platform::Win64 => "dll",
        }
    }

    /// The Rust target that builds its binaries.
    pub fn rust_target(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64-unknown-linux-gnu",
            Platform::Win64 => "x86_64-pc-windows-gnu",
        }
    }

    /// The file name of the cdylib of crate `krate_file` (its name with `_`), as cargo
    /// writes it for this platform.
    pub fn library_file(self, krate_file: &str) -> String {
        match self {
            Platform::Linux64 => format!("lib{krate_file}.so"),
            Platform::Win64 => format!("{krate_file}.dll"),
        }
    }

    /// Parse a platform name: the FMI 2.0 or FMI 3.0 directory name, or `linux`/`windows`.
    pub fn parse(s: &str) -> Option<Platform> {
        Platform::ALL.into_iter().find(|p| {
            s == p.fmi2_dir()
                || s == p.fmi3_dir()
                || s == (if *p == Platform::Linux64 {
                    "linux"
                } else {
                    "windows"
                })
        })
    }
}

/// One binary of an FMU: its platform and the built library.
#[derive(Debug, Clone)]
pub struct PlatformBinary {
    pub platform: Platform,
    pub path: PathBuf,
}

/// What goes into one FMU.
#[derive(Debug, Clone)]
pub struct FmuContents<'a> {
    pub model_identifier: &'a str,
    pub model_description: &'a str,
    /// The built cdylibs: `binaries/<platform dir>/<modelIdentifier>.<so|dll>`, the
    /// directory a name from [`Platform::fmi2_dir`] or [`Platform::fmi3_dir`].
    pub binaries: Vec<(&'a str, Platform, Vec<u8>)>,
    /// Files under `resources/` (relative path, bytes).
    pub resources: Vec<(String, Vec<u8>)>,
    /// Files under `documentation/` (relative path, bytes); should hold `index.html`.
    pub documentation: Vec<(String, Vec<u8>)>,
    /// `model.png` at the archive root (the FMI 2.0 icon convention, §2.3), if any.
    pub icon: Option<&'a [u8]>,
}

/// Write an `.fmu` archive.
pub fn write_fmu(path: &Path, c: &FmuContents<'_>) -> Result<()> {
    let file = std::fs::File::create(path).map_err(|e| Error::io("create", path, e))?;
    let mut zip = zip::ZipWriter::new(std::io::BufWriter::new(file));
    let deflate = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let mut entries: Vec<(String, &[u8], bool)> = vec![(
        "modelDescription.xml".into(),
        c.model_description.as_bytes(),
        false,
    )];
    if let Some(icon) = c.icon {
        entries.push(("model.png".into(), icon, false));
    }
    for (dir, platform, bytes) in &c.binaries {
        entries.push((
            format!(
                "binaries/{dir}/{}.{}",
                c.model_identifier,
                platform.extension()
            ),
            bytes,
            true,
        ));
    }
    for (dir, files) in [
        ("resources", &c.resources),
        ("documentation", &c.documentation),
    ] {
        for (name, bytes) in files {
            if name.contains('\\') || name.starts_with('/') || name.split('/').any(|p| p == "..") {
                return Err(Error::ArchivePath(format!("{dir}/{name}")));
            }
            entries.push((format!("{dir}/{name}"), bytes, false));
        }
    }
    for (name, bytes, executable) in entries {
        let opts = if executable {
            deflate.unix_permissions(0o755)
        } else {
            deflate
        };
        zip.start_file(name.as_str(), opts)
            .and_then(|()| zip.write_all(bytes).map_err(Into::into))
            .map_err(|e| Error::zip(format!("writing '{name}'"), path, e))?;
    }
    zip.finish()
        .map_err(|e| Error::zip("finishing", path, e))?
        .flush()
        .map_err(|e| Error::io("write", path, e))?;
    Ok(())
}

/// A packaged FMU.
#[derive(Debug, Clone)]
pub struct Packed {
    pub path: std::path::PathBuf,
    pub model_description: crate::ModelDescription,
}

/// What an FMU is packed with besides its model: the binaries (one of them for the
/// platform this runs on, which is loaded and checked), the documentation's about text
/// and the icon.
#[derive(Debug, Clone, Copy)]
pub struct Extras<'a> {
    pub binaries: &'a [PlatformBinary],
    pub about_html: &'a str,
    pub icon: Option<&'a [u8]>,
}

/// Build one FMU: write `resources` into a scratch directory, build the model from it
/// with the FMU's own [`crate::Constructor`] (so the XML and GUID are those the binary
/// computes at `fmi2Instantiate`), generate modelDescription.xml and
/// documentation/index.html, zip everything with `binary` (this platform's), and check
/// that the binary instantiates with that GUID and those resources.
pub fn build_fmu(
    out_dir: &Path,
    construct: crate::Constructor,
    resources: Vec<(String, Vec<u8>)>,
    binary_path: &Path,
    about_html: &str,
) -> Result<Packed> {
    let binaries = [PlatformBinary {
        platform: Platform::HOST,
        path: binary_path.to_path_buf(),
    }];
    build_fmu_with(
        out_dir,
        construct,
        resources,
        &Extras {
            binaries: &binaries,
            about_html,
            icon: None,
        },
    )
}

/// [`build_fmu`] with binaries for several platforms and an icon.
pub fn build_fmu_with(
    out_dir: &Path,
    construct: crate::Constructor,
    resources: Vec<(String, Vec<u8>)>,
    extras: &Extras<'_>,
) -> Result<Packed> {
    let fmi2 = Version {
        scratch_prefix: "curvebridge-fmu",
        platform_dir: Platform::fmi2_dir,
        check: check_binary,
    };
    let about_html = extras.about_html;
    let (path, model_description) = pack(&fmi2, out_dir, construct, resources, extras, |m| {
        let md = crate::model_description::generate(&m.info, m.subsystem.as_ref())?;
        let doc =
            crate::documentation::index_html(&m.info, m.subsystem.as_ref(), &md.guid, about_html);
        Ok(((md.xml.clone(), md.guid.clone(), doc), md))
    })?;
    Ok(Packed {
        path,
        model_description,
    })
}

/// What packing differs in between FMI versions: the scratch directory's name, the
/// directory of a platform's binary, and the check that the built binary instantiates
/// with a model description's identity (GUID or instantiation token) and resources.
pub struct Version {
    pub scratch_prefix: &'static str,
    pub platform_dir: fn(Platform) -> &'static str,
    pub check: fn(&Path, &str, &Path) -> Result<()>,
}

/// Pack one FMU of either version: build the model in a scratch directory
/// ([`with_scratch_model`]), let `describe` write its model description — (XML, identity,
/// documentation page) and the version's own description `D` —, check this platform's
/// binary against it, and zip everything into `out_dir/<modelIdentifier>.fmu`.
pub fn pack<D>(
    version: &Version,
    out_dir: &Path,
    construct: crate::Constructor,
    resources: Vec<(String, Vec<u8>)>,
    extras: &Extras<'_>,
    describe: impl FnOnce(&crate::Model) -> Result<((String, String, String), D)>,
) -> Result<(PathBuf, D)> {
    let host = extras
        .binaries
        .iter()
        .find(|b| b.platform == Platform::HOST)
        .ok_or_else(|| Error::Binary {
            path: out_dir.to_path_buf(),
            problem: format!(
                "no binary for {}, the platform the FMU is checked on",
                Platform::HOST.fmi2_dir()
            ),
        })?;
    with_scratch_model(
        version.scratch_prefix,
        construct,
        &resources,
        |scratch, model| {
            let ((xml, identity, doc), description) = describe(&model)?;
            (version.check)(&host.path, &identity, scratch)?;
            let mut binaries = Vec::new();
            for b in extras.binaries {
                let bytes = std::fs::read(&b.path).map_err(|e| Error::io("read", &b.path, e))?;
                binaries.push(((version.platform_dir)(b.platform), b.platform, bytes));
            }
            binaries.sort_by_key(|b| b.1);
            let path = out_dir.join(format!("{}.fmu", model.info.model_identifier));
            let contents = FmuContents {
                model_identifier: &model.info.model_identifier,
                model_description: &xml,
                binaries,
                resources: resources.clone(),
                documentation: vec![("index.html".into(), doc.into_bytes())],
                icon: extras.icon,
            };
            write_fmu(&path, &contents)?;
            Ok((path, description))
        },
    )
}

/// Write `resources` into a fresh scratch directory (`<prefix>-<pid>-<ns>` in the temporary
/// directory), build the model from it with `construct`, run `body` on the directory and
/// the model, and remove the directory whatever happens: how both FMI layers pack an FMU
/// with the model description its own binary computes.
pub fn with_scratch_model<T>(
    prefix: &str,
    construct: crate::Constructor,
    resources: &[(String, Vec<u8>)],
    body: impl FnOnce(&Path, crate::Model) -> Result<T>,
) -> Result<T> {
    let scratch = std::env::temp_dir().join(format!(
        "{prefix}-{}-{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos())
            .unwrap_or(0)
    ));
    let result = (|| {
        std::fs::create_dir_all(&scratch).map_err(|e| Error::io("create", &scratch, e))?;
        for (name, bytes) in resources {
            let p = scratch.join(name);
            if let Some(parent) = p.parent() {
                std::fs::create_dir_all(parent).map_err(|e| Error::io("create", parent, e))?;
            }
            std::fs::write(&p, bytes).map_err(|e| Error::io("write", &p, e))?;
        }
        let model = construct(&scratch).map_err(|source| Error::Model {
            dir: scratch.clone(),
            source,
        })?;
        body(&scratch, model)
    })();
    let _ = std::fs::remove_dir_all(&scratch);
    result
}

/// Load a built FMU binary and instantiate it once with `guid` and `resources`: catches a
/// stale binary (its GUID differs) before it is shipped. The logged reason is returned.
pub fn check_binary(binary: &Path, guid: &str, resources: &Path) -> Result<()> {
    use crate::types::*;
    use std::ffi::{CStr, CString, c_char, c_void};
    use std::sync::Mutex;
    // A fixed-argument stand-in for the variadic logger: the FMU always calls it with the
    // format "%s" and one string argument, which this signature receives unchanged on the
    // C ABIs of x86-64 and aarch64 Linux.
    unsafe extern "C" fn record(
        env: *mut c_void,
        _name: fmi2String,
        _status: fmi2Status,
        _category: fmi2String,
        _format: fmi2String,
        arg: *const c_char,
    ) {
        if env.is_null() || arg.is_null() {
            return;
        }
        // SAFETY: env is the Mutex below; arg is a NUL-terminated string.
        let (log, text) = unsafe { (&*(env as *const Mutex<Vec<String>>), CStr::from_ptr(arg)) };
        if let Ok(mut l) = log.lock() {
            l.push(text.to_string_lossy().into_owned());
        }
    }
    let messages: Mutex<Vec<String>> = Mutex::new(Vec::new());
    let cb = fmi2CallbackFunctions {
        // SAFETY: curvebridge FMUs call the logger with "%s" and one string.
        logger: unsafe { crate::host::variadic_logger(record) },
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: &messages as *const _ as *mut c_void,
    };
    let fail = |problem: String| Error::Binary {
        path: binary.to_path_buf(),
        problem,
    };
    // SAFETY: loading an FMU binary runs no initialisers beyond Rust's std.
    let lib = unsafe { libloading::Library::new(binary) }.map_err(|e| fail(e.to_string()))?;
    // SAFETY: the symbols have the FMI 2.0 types (checked by the header test).
    unsafe {
        let inst: libloading::Symbol<fmi2InstantiateTYPE> = lib
            .get(b"fmi2Instantiate\0")
            .map_err(|e| fail(e.to_string()))?;
        let free: libloading::Symbol<fmi2FreeInstanceTYPE> = lib
            .get(b"fmi2FreeInstance\0")
            .map_err(|e| fail(e.to_string()))?;
        let g = CString::new(guid).map_err(|e| fail(format!("GUID: {e}")))?;
        let uri = CString::new(crate::uri::file_uri(resources))
            .map_err(|e| fail(format!("resource URI: {e}")))?;
        let c = inst(
            c"check".as_ptr(),
            fmi2Type::fmi2CoSimulation,
            g.as_ptr(),
            uri.as_ptr(),
            &cb,
            0,
            0,
        );
        if c.is_null() {
            let why = messages.lock().map(|m| m.join("; ")).unwrap_or_default();
            return Err(fail(format!(
                "the built binary refuses this model description ({why}); rebuild it with \
                 `cargo build --release --workspace`"
            )));
        }
        free(c);
    }
    Ok(())
}

/// Read one entry of an `.fmu` archive (e.g. `modelDescription.xml`).
pub fn read_entry(fmu: &Path, name: &str) -> Result<Vec<u8>> {
    use std::io::Read;
    let mut zip = open_zip(fmu)?;
    let mut entry = zip
        .by_name(name)
        .map_err(|e| Error::zip(format!("no entry '{name}'"), fmu, e))?;
    let mut out = Vec::new();
    entry
        .read_to_end(&mut out)
        .map_err(|e| Error::zip(format!("reading '{name}'"), fmu, e.into()))?;
    Ok(out)
}

fn open_zip(fmu: &Path) -> Result<zip::ZipArchive<std::fs::File>> {
    let file = std::fs::File::open(fmu).map_err(|e| Error::io("open", fmu, e))?;
    zip::ZipArchive::new(file)
        .map_err(|e| Error::zip("not a valid FMU (not a zip archive)", fmu, e))
}

/// Names and compression methods (0 store, 8 deflate) of the entries of an `.fmu`.
pub fn list_entries(fmu: &Path) -> Result<Vec<(String, u16)>> {
    let mut zip = open_zip(fmu)?;
    let mut out = Vec::new();
    for i in 0..zip.len() {
        let e = zip
            .by_index(i)
            .map_err(|e| Error::zip(format!("entry {i}"), fmu, e))?;
        let method = match e.compression() {
            zip::CompressionMethod::Stored => 0,
            zip::CompressionMethod::Deflated => 8,
            _ => u16::MAX,
        };
        let name = e
            .name()
            .map_err(|e| Error::zip(format!("name of entry {i}"), fmu, e))?
            .to_string();
        out.push((name, method));
    }
    Ok(out)
}
