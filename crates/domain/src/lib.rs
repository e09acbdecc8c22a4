//! Domain types shared by every STAR service.
//!
//! Nothing here knows about gRPC, SQL or SUMO: the wire conversions live in `star-proto`,
//! storage in the services. Values of these types are valid by construction once they came
//! through a `TryFrom<pb::…>` conversion (see `star-proto`), which checks everything that
//! can be checked without the road network.

mod dispatch;
mod events;
mod forecast;
mod ids;
mod learning;
mod params;
mod rebalance;
mod trip;

pub use dispatch::*;
pub use events::*;
pub use forecast::*;
pub use ids::*;
pub use learning::*;
pub use params::*;
pub use rebalance::*;
pub use trip::*;

/// A field of an incoming message that failed validation.
///
/// `field` is the path of the field in the message (`vehicles[2].capacity`), and
/// `subject` the id of the offending item when it has one, so the caller can find it.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("invalid `{field}`{}: {reason}", subject.as_ref().map(|s| format!(" (id '{s}')")).unwrap_or_default())]
pub struct ValidationError {
    pub field: String,
    pub subject: Option<String>,
    pub reason: String,
}

impl ValidationError {
    pub fn new(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            subject: None,
            reason: reason.into(),
        }
    }

    pub fn with_subject(mut self, subject: impl Into<String>) -> Self {
        self.subject = Some(subject.into());
        self
    }

    /// Prefixes the field path, so nested conversions report the full path.
    pub fn within(mut self, parent: &str) -> Self {
        self.field = format!("{parent}.{}", self.field);
        self
    }
}
