//! The one home of file-URI coding: the `fmuResourceLocation` URI of `fmi2Instantiate`
//! (FMI 2.0.5 §2.1.5) decoded by the exporter ([`resource_path`]), encoded by the importer
//! ([`file_uri`]), and the `source` references of SSP files ([`percent_decode`]).
//!
//! The forms decoded are those of RFC 8089 (§2 and Appendix E), percent-decoded (paths
//! with spaces arrive as `%20`, modelica/Reference-FMUs#74):
//!
//! | URI | POSIX path | Windows path |
//! |---|---|---|
//! | `file:///abs/path`, `file:/abs/path`, `file://localhost/abs/path` | `/abs/path` | `\abs\path` |
//! | `file:///C:/dir`, `file:/C:/dir`, `file://localhost/C:/dir`, `file:C:/dir` | `/C:/dir` (as given) | `C:\dir` |
//! | `file:///C\|/dir` (E.2.2, the old vertical line) | `/C\|/dir` | `C:\dir` |
//! | `file://C:/dir` (a drive letter as the host, seen from Windows masters) | error (remote host) | `C:\dir` |
//! | `file://server/share/dir`, `file:////server/share/dir` (UNC, E.3) | error (remote host) | `\\server\share\dir` |
//!
//! On Linux the decoding is that of a POSIX path; the Windows build decodes as Windows
//! (the drive letter, backslashes, UNC shares). Both are plain functions of the text
//! ([`resource_path_as`]), so either is tested on any platform.

use std::path::PathBuf;

use crate::{Error, Result};

fn bad(uri: &str, problem: impl Into<String>) -> Error {
    Error::Uri {
        uri: uri.to_string(),
        problem: problem.into(),
    }
}

/// How a local path is spelled: POSIX (Linux) or Windows (drive letters, `\`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PathStyle {
    Posix,
    Windows,
}

impl PathStyle {
    /// The style of the platform this code was built for.
    pub const HOST: PathStyle = if cfg!(windows) {
        PathStyle::Windows
    } else {
        PathStyle::Posix
    };
}

/// Decode a resource URI into a local directory path of this platform.
pub fn resource_path(uri: &str) -> Result<PathBuf> {
    resource_path_as(uri, PathStyle::HOST).map(PathBuf::from)
}

/// `X:` or `X|` (a drive letter) at the start of `s`, followed by `/` or the end.
fn drive_prefix(s: &str) -> bool {
    let b = s.as_bytes();
    b.len() >= 2
        && b[0].is_ascii_alphabetic()
        && (b[1] == b':' || b[1] == b'|')
        && (b.len() == 2 || b[2] == b'/')
}

/// Decode a resource URI into a path spelled in `style` (see the module table).
pub fn resource_path_as(uri: &str, style: PathStyle) -> Result<String> {
    let windows = style == PathStyle::Windows;
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| bad(uri, "not a file: URI"))?;
    // The path part, still percent-encoded, with `//host` when it names a UNC share.
    let path: String = if let Some(after) = rest.strip_prefix("//") {
        let slash = after.find('/').unwrap_or(after.len());
        let (host, path) = after.split_at(slash);
        if host.is_empty() || host.eq_ignore_ascii_case("localhost") {
            if path.is_empty() {
                return Err(bad(uri, "no path"));
            }
            path.to_string()
        } else if windows && drive_prefix(host) {
            // file://C:/dir: the drive letter stands where the host should.
            format!("/{host}{path}")
        } else if windows {
            // file://server/share/dir: a UNC path.
            format!("//{host}{path}")
        } else {
            return Err(bad(uri, format!("names the remote host '{host}'")));
        }
    } else if windows && drive_prefix(rest) {
        // file:C:/dir (RFC 8089 E.2, no slash before the drive).
        format!("/{rest}")
    } else {
        rest.to_string()
    };
    if !path.starts_with('/') {
        return Err(bad(uri, "not an absolute path"));
    }
    let decoded = percent_decode(&path)?;
    if !windows {
        return Ok(decoded);
    }
    if let Some(unc) = decoded.strip_prefix("//") {
        // file:////server/share (E.3.2) or the host form above.
        if unc.is_empty() || unc.starts_with('/') {
            return Err(bad(uri, "no server in the UNC path"));
        }
        return Ok(format!(r"\\{}", unc.replace('/', r"\")));
    }
    let local = &decoded[1..];
    if drive_prefix(local) {
        let (drive, tail) = local.split_at(1);
        let tail = &tail[1..];
        let tail = if tail.is_empty() { "/" } else { tail };
        return Ok(format!(
            "{}:{}",
            drive.to_ascii_uppercase(),
            tail.replace('/', r"\")
        ));
    }
    // A rooted path without a drive: the current drive's root.
    Ok(decoded.replace('/', r"\"))
}

/// Decode `%XX` escapes (UTF-8).
pub fn percent_decode(s: &str) -> Result<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| bad(s, format!("bad percent escape at byte {i}")))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| bad(s, "does not decode to UTF-8"))
}

/// Encode a local path (made absolute) as a `file:///` URI, every byte outside the URI
/// unreserved set and `/` percent-encoded (for importers and tests). On Windows,
/// `C:\dir` becomes `file:///C:/dir` and `\\server\share` `file://server/share`.
pub fn file_uri(path: &std::path::Path) -> String {
    let abs = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    file_uri_as(&abs.to_string_lossy(), PathStyle::HOST)
}

/// [`file_uri`] of an absolute path spelled in `style`.
pub fn file_uri_as(path: &str, style: PathStyle) -> String {
    let mut out = String::from("file://");
    let mut p = path.to_string();
    let mut drive = None;
    if style == PathStyle::Windows {
        let stripped = p
            .strip_prefix(r"\\?\UNC\")
            .map(|s| format!(r"\\{s}"))
            .or_else(|| p.strip_prefix(r"\\?\").map(str::to_string));
        if let Some(s) = stripped {
            p = s;
        }
        p = p.replace('\\', "/");
        if let Some(unc) = p.strip_prefix("//") {
            // The server is the URI's host.
            p = unc.to_string();
        } else if drive_prefix(&p) {
            drive = Some(format!("/{}:", &p[..1]));
            p = p[2..].to_string();
        }
    }
    if let Some(d) = drive {
        out.push_str(&d);
    }
    for &c in p.as_bytes() {
        if c.is_ascii_alphanumeric() || b"/-_.~".contains(&c) {
            out.push(c as char);
        } else {
            out.push_str(&format!("%{c:02X}"));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use PathStyle::*;

    #[test]
    fn both_forms_and_percent_escapes() {
        let want = PathBuf::from("/tmp/a b/résumé");
        assert_eq!(
            resource_path_as("file:///tmp/a%20b/r%C3%A9sum%C3%A9", Posix).unwrap(),
            "/tmp/a b/résumé"
        );
        assert_eq!(
            resource_path_as("file:/tmp/a%20b/résumé", Posix).unwrap(),
            "/tmp/a b/résumé"
        );
        assert_eq!(
            resource_path_as("file://localhost/tmp/a%20b/résumé", Posix).unwrap(),
            "/tmp/a b/résumé"
        );
        assert_eq!(
            resource_path_as(&file_uri_as("/tmp/a b/résumé", Posix), Posix).unwrap(),
            "/tmp/a b/résumé"
        );
        if PathStyle::HOST == Posix {
            assert_eq!(resource_path(&file_uri(&want)).unwrap(), want);
        }
        for style in [Posix, Windows] {
            assert!(resource_path_as("http://x/y", style).is_err());
            assert!(resource_path_as("file:relative", style).is_err());
            assert!(resource_path_as("file:///bad%2", style).is_err());
            assert!(resource_path_as("file:///bad%zz", style).is_err());
            assert!(resource_path_as("file://", style).is_err());
        }
        assert!(resource_path_as("file://server/share", Posix).is_err());
    }

    /// Every drive-letter form of RFC 8089 Appendix E (and `file://C:/…`, the form some
    /// Windows masters pass) is the same Windows path; POSIX keeps reading the path as
    /// it is written.
    #[test]
    fn drive_letter_forms_give_windows_paths() {
        let want = r"C:\fmu dir\resources";
        for uri in [
            "file:///C:/fmu%20dir/resources",
            "file:/C:/fmu%20dir/resources",
            "file:C:/fmu%20dir/resources",
            "file://localhost/C:/fmu%20dir/resources",
            "file://LOCALHOST/C:/fmu%20dir/resources",
            "file://C:/fmu%20dir/resources",
            "file:///C|/fmu%20dir/resources",
            "file:///c:/fmu%20dir/resources",
            "file:///C%3A/fmu%20dir/resources",
        ] {
            assert_eq!(resource_path_as(uri, Windows).unwrap(), want, "{uri}");
        }
        assert_eq!(
            resource_path_as("file:///Z:/tmp/r/", Windows).unwrap(),
            r"Z:\tmp\r\"
        );
        assert_eq!(resource_path_as("file:///D:", Windows).unwrap(), r"D:\");
        assert_eq!(
            resource_path_as("file:///tmp/r", Windows).unwrap(),
            r"\tmp\r"
        );
        // UNC shares (E.3).
        for uri in ["file://server/share/r", "file:////server/share/r"] {
            assert_eq!(
                resource_path_as(uri, Windows).unwrap(),
                r"\\server\share\r",
                "{uri}"
            );
        }
        // POSIX: the drive letter forms stay the paths they spell.
        assert_eq!(
            resource_path_as("file:///C:/fmu/resources", Posix).unwrap(),
            "/C:/fmu/resources"
        );
        assert!(resource_path_as("file://Z:/fmu/resources", Posix).is_err());
        assert!(resource_path_as("file:C:/fmu", Posix).is_err());
    }

    /// Windows paths encode to `file:///C:/…` and decode back.
    #[test]
    fn windows_paths_round_trip() {
        for (path, uri) in [
            (
                r"C:\fmu dir\résumé",
                "file:///C:/fmu%20dir/r%C3%A9sum%C3%A9",
            ),
            (r"\\?\Z:\tmp\x", "file:///Z:/tmp/x"),
            (r"\\server\share\x", "file://server/share/x"),
        ] {
            assert_eq!(file_uri_as(path, Windows), uri);
            let back = resource_path_as(uri, Windows).unwrap();
            assert_eq!(back, path.trim_start_matches(r"\\?\"));
        }
    }
}
