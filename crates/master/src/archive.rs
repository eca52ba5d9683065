//! The one home of unzipping: an FMU or SSP archive extracted into a fresh temporary
//! directory (removed when the returned handle drops), or an unpacked directory used as is.

use crate::error::Error;
use std::path::{Path, PathBuf};

/// Extract the zip archive `path` into a new temporary directory named `prefix…`. A file
/// that is no zip archive is reported as not being an SSP archive or not a valid FMU, by
/// its extension.
pub fn unzip_to_tempdir(path: &Path, prefix: &str) -> crate::Result<tempfile::TempDir> {
    let what = match path.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("ssp") => "not an SSP archive",
        _ => "not a valid FMU",
    };
    let file = std::fs::File::open(path)
        .map_err(|e| Error::Archive(format!("cannot open {}: {e}", path.display())))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| {
        Error::Archive(format!(
            "{}: {what} (not a zip archive: {e})",
            path.display()
        ))
    })?;
    let tmp = tempfile::Builder::new()
        .prefix(prefix)
        .tempdir()
        .map_err(|e| Error::Archive(format!("cannot create a temporary directory: {e}")))?;
    zip.extract(tmp.path())
        .map_err(|e| Error::Archive(format!("{}: cannot unzip: {e}", path.display())))?;
    Ok(tmp)
}

/// An archive unzipped by [`unzip_to_tempdir`], or a directory taken as is: the temporary
/// directory (if any) to keep alive, and the directory to read.
pub fn unpack(path: &Path, prefix: &str) -> crate::Result<(Option<tempfile::TempDir>, PathBuf)> {
    if path.is_dir() {
        return Ok((None, path.to_path_buf()));
    }
    let tmp = unzip_to_tempdir(path, prefix)?;
    let dir = tmp.path().to_path_buf();
    Ok((Some(tmp), dir))
}
