//! Errors of the learning stage. Every message names the file, row or column involved.

use std::path::PathBuf;

/// An error of the learning stage.
#[derive(Debug, thiserror::Error)]
pub enum LearnError {
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A CSV file is malformed.
    #[error("{}: {message}", path.display())]
    Csv {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A required column is missing from a CSV file.
    #[error("{}: missing column `{column}`", path.display())]
    MissingColumn {
        /// The file.
        path: PathBuf,
        /// The missing column.
        column: String,
    },
    /// A cell holds an unusable value.
    #[error("{}: row {row}, column `{column}`: {problem} (value \"{value}\")", path.display())]
    BadValue {
        /// The file.
        path: PathBuf,
        /// Data row, 1-based (the header is row 0).
        row: usize,
        /// The column.
        column: String,
        /// The value as written.
        value: String,
        /// What is wrong with it.
        problem: String,
    },
    /// A model file is of another schema or version, or is inconsistent.
    #[error("{}: {message}", path.display())]
    Model {
        /// The model file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The data cannot support the requested learning (too few samples or classes, …).
    #[error("{0}")]
    Data(String),
    /// The configuration is invalid.
    #[error("invalid learning configuration: {0}")]
    Config(String),
    /// A figure could not be drawn.
    #[error(transparent)]
    Plot(#[from] curvebridge_plot::PlotError),
}

/// Result of the learning stage.
pub type Result<T> = std::result::Result<T, LearnError>;

pub(crate) fn io_err(path: &std::path::Path) -> impl FnOnce(std::io::Error) -> LearnError + '_ {
    move |source| LearnError::Io {
        path: path.to_path_buf(),
        source,
    }
}
