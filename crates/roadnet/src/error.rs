use std::path::PathBuf;

/// Why a network file could not be loaded. Every variant names the file; parse errors
/// also name the line and the element.
#[derive(Debug, thiserror::Error)]
pub enum NetworkError {
    #[error("cannot read network file {}: {source}", file.display())]
    Io {
        file: PathBuf,
        source: std::io::Error,
    },
    #[error("{}:{line}: malformed XML: {message}", file.display())]
    Xml {
        file: PathBuf,
        line: usize,
        message: String,
    },
    #[error("{}:{line}: <{element}{}>: {message}", file.display(), id.as_ref().map(|i| format!(" id=\"{i}\"")).unwrap_or_default())]
    Element {
        file: PathBuf,
        line: usize,
        element: String,
        id: Option<String>,
        message: String,
    },
    #[error("{}: {message}", file.display())]
    Network { file: PathBuf, message: String },
}

/// Errors of queries against a loaded network.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum QueryError {
    #[error("unknown edge '{0}'")]
    UnknownEdge(String),
    #[error("edge '{0}' cannot be used by the routing vehicle class")]
    NotRoutable(String),
    #[error("offset {offset} m is outside edge '{edge}' (length {length} m)")]
    OffsetOutOfRange {
        edge: String,
        offset: f64,
        length: f64,
    },
    #[error("the network has no projection (its <location> has no projParameter)")]
    NoProjection,
    #[error("the network has no drivable edge to match a point to")]
    NoEdges,
    #[error("projection failed: {0}")]
    Projection(String),
    #[error("{0}")]
    Regions(String),
    #[error(
        "all-pairs table for {edges} edges needs {bytes} bytes, above the limit of {limit} bytes; use LazyTravelTimes"
    )]
    TableTooLarge {
        edges: usize,
        bytes: usize,
        limit: usize,
    },
}
