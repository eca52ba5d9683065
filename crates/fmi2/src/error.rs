//! The errors of the FMI 2.0 export layer: what failed, on which file, URI, variable or
//! unit, with the underlying error as its source.

use std::path::PathBuf;

/// An error of modelDescription generation, packaging, URI decoding or the header.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file or directory could not be read, written or created.
    #[error("cannot {action} '{}': {source}", path.display())]
    Io {
        action: &'static str,
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A zip archive (an `.fmu`) could not be read or written.
    #[error("'{}': {action}: {source}", path.display())]
    Zip {
        action: String,
        path: PathBuf,
        #[source]
        source: zip::result::ZipError,
    },
    /// A path that must not go into an archive (absolute, `..`, backslash).
    #[error("bad archive path '{0}'")]
    ArchivePath(String),
    /// A URI that is not a local `file:` URI or does not percent-decode.
    #[error("'{uri}': {problem}")]
    Uri { uri: String, problem: String },
    /// A variable table that breaks a rule of FMI 2.0.5 §2.2.7.
    #[error("{at}: {problem}")]
    Variable { at: String, problem: String },
    /// A unit string that is not a product of SI symbols with integer exponents.
    #[error("unit '{unit}': {problem}")]
    Unit { unit: String, problem: String },
    /// The model constructor refused its resources.
    #[error("cannot build the model from '{}': {source}", dir.display())]
    Model {
        dir: PathBuf,
        #[source]
        source: crate::ModelError,
    },
    /// A built FMU binary that does not load or refuses its model description.
    #[error("'{}': {problem}", path.display())]
    Binary { path: PathBuf, problem: String },
    /// `fmi2Instantiate` arguments the FMU cannot accept (NULL, wrong type, GUID).
    #[error("{0}")]
    Instantiate(String),
    /// The XML writer failed.
    #[error("writing XML: {0}")]
    Xml(#[source] std::io::Error),
    /// `types.rs` holds a declaration the C header generator cannot translate.
    #[error("types.rs: {0}")]
    Header(String),
}

/// `Result` with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// An [`Error::Io`] for `path`.
    pub fn io(action: &'static str, path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            action,
            path: path.into(),
            source,
        }
    }
    /// An [`Error::Zip`] for `path`.
    pub fn zip(
        action: impl Into<String>,
        path: impl Into<PathBuf>,
        source: zip::result::ZipError,
    ) -> Self {
        Error::Zip {
            action: action.into(),
            path: path.into(),
            source,
        }
    }
}
