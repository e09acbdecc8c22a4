//! What can go wrong reading finished runs for a report: each error names the file (and line)
//! or the cell it is about, so a user knows what to fix.
use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("cannot read {}", path.display())]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{}: not a run's metrics.json", path.display())]
    NotMetrics {
        path: PathBuf,
        source: serde_json::Error,
    },
    /// A CSV row that does not parse (line 1 is the header).
    #[error("{}:{line}: {what}", path.display())]
    Csv {
        path: PathBuf,
        line: usize,
        what: &'static str,
        source: csv::Error,
    },
    #[error("{}:{line}: '{text}' is not a number", path.display())]
    NotANumber {
        path: PathBuf,
        line: usize,
        text: String,
    },
    #[error("{}: no column '{column}' (columns: {})", path.display(), columns.join(", "))]
    NoColumn {
        path: PathBuf,
        column: String,
        columns: Vec<String>,
    },
    /// Nothing to report: `what` says what is missing and where.
    #[error("{0}")]
    Nothing(String),
    /// A comparison against `none` without `none` runs.
    #[error("{cell}: no `none` runs to pair with")]
    NoNone { cell: String },
    #[error("{}: position {position}: {message}", path.display())]
    Xml {
        path: PathBuf,
        position: u64,
        message: String,
    },
    #[error("cannot draw {}: {message}", path.display())]
    Plot { path: PathBuf, message: String },
}

impl ReportError {
    pub(crate) fn read(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.into();
        move |source| Self::Read { path, source }
    }

    /// A CSV reader's error: a row's (with its line) or the file's.
    pub(crate) fn csv(path: &std::path::Path, what: &'static str, source: csv::Error) -> Self {
        let line = source.position().map_or(0, |p| p.line() as usize);
        match source.kind() {
            csv::ErrorKind::Io(_) if line == 0 => Self::Read {
                path: path.to_owned(),
                source: std::io::Error::other(source.to_string()),
            },
            _ => Self::Csv {
                path: path.to_owned(),
                line,
                what,
                source,
            },
        }
    }

    pub(crate) fn plot(path: &std::path::Path, e: impl std::fmt::Display) -> Self {
        Self::Plot {
            path: path.to_owned(),
            message: e.to_string(),
        }
    }
}

pub type Result<T> = std::result::Result<T, ReportError>;

/// A command-line entry not in its form (`LABEL=TABLE3_CSV:POLICY`, `LABEL=LEARNING_CSV`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("'{text}': expected {expected}")]
pub struct EntryFormatError {
    pub text: String,
    pub expected: &'static str,
}
