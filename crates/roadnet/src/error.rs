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

/// Why a WGS84 point was not matched to an edge ([`crate::RoadNetwork::match_to_edge`]): the
/// sentence an operator's backend reads in INVALID_ARGUMENT.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MatchError {
    #[error("this service's network is not geo-referenced: send edge_id and offset_m")]
    NotGeoReferenced,
    #[error(
        "{distance_m:.0} m from the nearest drivable edge ('{edge}'); at most {max_distance_m:.0} m is matched (--max-match-distance-m)"
    )]
    TooFar {
        distance_m: f64,
        edge: String,
        max_distance_m: f64,
    },
    #[error(transparent)]
    Query(QueryError),
}

/// A vehicle class name SUMO's `allow`/`disallow` used that this build does not know.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown vehicle class '{0}'")]
pub struct UnknownVehicleClass(pub String);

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
