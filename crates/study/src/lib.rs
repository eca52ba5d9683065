//! The study of seed §4: the 80-bridge inventory on the S-curve (`inventory`), the code
//! limits and performance levels of seed §3.1 (`assess`), the resumable, shardable
//! 400-case sweep (`case`, `config`, `store`, `sweep`, `runner`), figures (`figures`) and
//! the Markdown report (`report`), and the seed-to-seed stability of the labels
//! (`stability`).
//!
//! Everything here is library code: the `curvebridge inventory | study | merge | plot`
//! commands are thin layers over it.

pub mod assess;
pub mod case;
pub mod config;
pub mod field_case;
pub mod figures;
pub mod history;
pub mod inventory;
pub mod merge;
pub mod relabel;
pub mod report;
pub mod results;
pub mod runner;
pub mod setup;
pub mod spectrum;
pub mod stability;
pub mod store;
pub mod sweep;

pub use inventory::{Inventory, InventoryRow};

/// Errors of study input, bookkeeping and runs. Every message names the file, row, column
/// or field it concerns.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// Bad user input (inventory, config, case file, arguments).
    #[error("{0}")]
    Input(String),
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    /// A case failed to run.
    #[error("{0}")]
    Run(String),
}

/// A CSV reader over `text` (fields trimmed) and its header row; `origin` names the text
/// in the error.
pub(crate) fn csv_with_headers<'a>(
    text: &'a str,
    origin: &str,
) -> Result<(csv::Reader<&'a [u8]>, csv::StringRecord)> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = reader
        .headers()
        .map_err(|e| StudyError::Input(format!("{origin}: header: {e}")))?
        .clone();
    Ok((reader, headers))
}

impl StudyError {
    /// An I/O error on `path`.
    pub fn io(path: impl AsRef<std::path::Path>, source: std::io::Error) -> StudyError {
        StudyError::Io {
            path: path.as_ref().display().to_string(),
            source,
        }
    }
}

/// Result alias of this crate.
pub type Result<T, E = StudyError> = std::result::Result<T, E>;
