//! The one home of file-URI coding: the `fmuResourceLocation` URI of `fmi2Instantiate`
//! (FMI 2.0.5 §2.1.5) decoded by the exporter ([`resource_path`]: `file:///abs/path`,
//! `file:/abs/path`, `file://localhost/abs/path`, percent-decoded, since paths with spaces
//! arrive as `%20`, modelica/Reference-FMUs#74), encoded by the importer ([`file_uri`]), and
//! the `source` references of SSP files ([`percent_decode`]).

use std::path::PathBuf;

use crate::{Error, Result};

fn bad(uri: &str, problem: impl Into<String>) -> Error {
    Error::Uri {
        uri: uri.to_string(),
        problem: problem.into(),
    }
}

/// Decode a resource URI into a local directory path.
pub fn resource_path(uri: &str) -> Result<PathBuf> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| bad(uri, "not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // file://host/path: only an empty host or localhost is local.
        let slash = after.find('/').ok_or_else(|| bad(uri, "no path"))?;
        let host = &after[..slash];
        if !host.is_empty() && !host.eq_ignore_ascii_case("localhost") {
            return Err(bad(uri, format!("names the remote host '{host}'")));
        }
        &after[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(bad(uri, "not an absolute path"));
    }
    Ok(PathBuf::from(percent_decode(path)?))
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
/// unreserved set and `/` percent-encoded (for importers and tests).
pub fn file_uri(path: &std::path::Path) -> String {
    let abs = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let mut out = String::from("file://");
    for &c in abs.as_os_str().as_encoded_bytes() {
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

    #[test]
    fn both_forms_and_percent_escapes() {
        let want = PathBuf::from("/tmp/a b/résumé");
        assert_eq!(
            resource_path("file:///tmp/a%20b/r%C3%A9sum%C3%A9").unwrap(),
            want
        );
        assert_eq!(resource_path("file:/tmp/a%20b/résumé").unwrap(), want);
        assert_eq!(
            resource_path("file://localhost/tmp/a%20b/résumé").unwrap(),
            want
        );
        assert_eq!(resource_path(&file_uri(&want)).unwrap(), want);
        assert!(resource_path("http://x/y").is_err());
        assert!(resource_path("file://server/share").is_err());
        assert!(resource_path("file:relative").is_err());
        assert!(resource_path("file:///bad%2").is_err());
        assert!(resource_path("file:///bad%zz").is_err());
    }
}
