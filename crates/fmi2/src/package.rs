//! FMU packaging (FMI 2.0.5 §2.3): a zip archive, deflate only, holding
//! `modelDescription.xml`, `binaries/linux64/<modelIdentifier>.so`, `resources/` and
//! `documentation/`. Entries get a fixed timestamp, so the same inputs give the same bytes.

use std::io::Write;
use std::path::Path;

use zip::write::SimpleFileOptions;

/// What goes into one FMU.
#[derive(Debug, Clone)]
pub struct FmuContents<'a> {
    pub model_identifier: &'a str,
    pub model_description: &'a str,
    /// The built cdylib, copied to `binaries/linux64/<modelIdentifier>.so`.
    pub binary: &'a [u8],
    /// Files under `resources/` (relative path, bytes).
    pub resources: Vec<(String, Vec<u8>)>,
    /// Files under `documentation/` (relative path, bytes); should hold `index.html`.
    pub documentation: Vec<(String, Vec<u8>)>,
}

/// Write an `.fmu` archive.
pub fn write_fmu(path: &Path, c: &FmuContents<'_>) -> Result<(), String> {
    let file = std::fs::File::create(path)
        .map_err(|e| format!("cannot create '{}': {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(std::io::BufWriter::new(file));
    let deflate = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let mut entries: Vec<(String, &[u8])> = vec![
        (
            "modelDescription.xml".into(),
            c.model_description.as_bytes(),
        ),
        (
            format!("binaries/linux64/{}.so", c.model_identifier),
            c.binary,
        ),
    ];
    for (dir, files) in [
        ("resources", &c.resources),
        ("documentation", &c.documentation),
    ] {
        for (name, bytes) in files {
            if name.contains('\\') || name.starts_with('/') || name.split('/').any(|p| p == "..") {
                return Err(format!("bad archive path '{dir}/{name}'"));
            }
            entries.push((format!("{dir}/{name}"), bytes));
        }
    }
    for (name, bytes) in entries {
        let opts = if name.ends_with(".so") {
            deflate.unix_permissions(0o755)
        } else {
            deflate
        };
        zip.start_file(name.as_str(), opts)
            .and_then(|()| zip.write_all(bytes).map_err(Into::into))
            .map_err(|e| format!("writing '{name}' into '{}': {e}", path.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("finishing '{}': {e}", path.display()))?
        .flush()
        .map_err(|e| format!("writing '{}': {e}", path.display()))?;
    Ok(())
}
