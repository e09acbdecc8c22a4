//! Domain types shared by every STAR service.
//!
//! Nothing here knows about gRPC, SQL or SUMO: the wire conversions live in `star-proto`,
//! storage in the services. Values of these types are valid by construction once they came
//! through a `TryFrom<pb::…>` conversion (see `star-proto`), which checks everything that
//! can be checked without the road network.

mod dispatch;
mod envelope;
mod events;
mod forecast;
mod ids;
mod idle;
mod learning;
mod params;
mod rebalance;
mod trip;

pub use dispatch::*;
pub use envelope::*;
pub use events::*;
pub use forecast::*;
pub use ids::*;
pub use idle::*;
pub use learning::*;
pub use params::*;
pub use rebalance::*;
pub use trip::*;

/// The most characters of a caller's string that an error message quotes.
pub const ECHO_MAX_CHARS: usize = 64;

/// `value` cut to [`ECHO_MAX_CHARS`] characters, with its length said when cut.
pub fn echo_cap(value: &str) -> String {
    match value.char_indices().nth(ECHO_MAX_CHARS) {
        None => value.to_owned(),
        Some((end, _)) => format!("{}… ({} bytes)", &value[..end], value.len()),
    }
}

/// `url` with any password hidden, for messages and logs: the userinfo's password
/// (`scheme://user:***@host`) and `password=`/`passwd=` query values.
pub fn redact_url(url: &str) -> String {
    let mut out = url.to_owned();
    if let Some(scheme) = out.find("://") {
        let authority_end = out[scheme + 3..]
            .find(['/', '?', '#'])
            .map_or(out.len(), |i| scheme + 3 + i);
        if let Some(at) = out[..authority_end].rfind('@')
            && at > scheme
            && let Some(colon) = out[scheme + 3..at].find(':')
        {
            out.replace_range(scheme + 3 + colon + 1..at, "***");
        }
    }
    if let Some(query) = out.find('?') {
        let (head, tail) = out.split_at(query + 1);
        let hidden: Vec<String> = tail
            .split('&')
            .map(|pair| match pair.split_once('=') {
                Some((key, _))
                    if ["password", "passwd", "pass"]
                        .contains(&key.to_ascii_lowercase().as_str()) =>
                {
                    format!("{key}=***")
                }
                _ => pair.to_owned(),
            })
            .collect();
        out = format!("{head}{}", hidden.join("&"));
    }
    out
}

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

    /// The offending item's id, cut to [`ECHO_MAX_CHARS`] characters: an error quotes what
    /// the caller sent, but never sends a megabyte back.
    pub fn with_subject(mut self, subject: impl Into<String>) -> Self {
        self.subject = Some(echo_cap(&subject.into()));
        self
    }

    /// Prefixes the field path, so nested conversions report the full path.
    pub fn within(mut self, parent: &str) -> Self {
        self.field = format!("{parent}.{}", self.field);
        self
    }
}

/// A name or value that is none of the accepted ones (a flag's, a scenario field's): what is
/// accepted, as a person reads it, and what was given.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("expected {expected}, got '{got}'")]
pub struct ParseError {
    /// `train, validation or test`, `HH:MM`.
    pub expected: String,
    pub got: String,
}

impl ParseError {
    pub fn new(expected: impl Into<String>, got: impl Into<String>) -> Self {
        Self {
            expected: expected.into(),
            got: got.into(),
        }
    }

    /// One of `names` was expected: `a, b or c`.
    pub fn one_of(names: &[&str], got: impl Into<String>) -> Self {
        let expected = match names {
            [] => String::from("nothing"),
            [only] => (*only).to_owned(),
            [rest @ .., last] => format!("{} or {last}", rest.join(", ")),
        };
        Self::new(expected, got)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_name_that_is_none_of_the_accepted_ones_says_which_are() {
        let e = ParseError::one_of(&["train", "validation", "test"], "dev");
        assert_eq!(e.to_string(), "expected train, validation or test, got 'dev'");
        assert_eq!(ParseError::one_of(&["auto"], "x").to_string(), "expected auto, got 'x'");
        assert_eq!(ParseError::new("HH:MM", "8h").got, "8h");
        assert_eq!(MoveGuardRule::parse("demand"), Ok(MoveGuardRule::Demand));
        assert_eq!(
            MoveGuardRule::parse("far").unwrap_err().to_string(),
            "expected nearer, unserved or demand, got 'far'"
        );
    }

    #[test]
    fn every_policy_name_parses_back_to_its_choice_and_an_unknown_one_lists_them() {
        for p in PolicyChoice::ALL {
            assert_eq!(PolicyChoice::parse(p.name()), Ok(p));
        }
        let names = PolicyChoice::names();
        let mut unique = names.to_vec();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), names.len(), "{names:?}");
        assert_eq!(
            PolicyChoice::parse("STAR").unwrap_err().to_string(),
            "expected none, random, ha, gr, oracle, oracle-eco, star, qmix, dqn, td3 or deeppool, got 'STAR'"
        );
        // Only the policies the policy service serves go into a Rebalance call.
        assert_eq!(PolicyChoice::parse("ha").unwrap().rebalance_name(), Some("ha"));
        assert_eq!(PolicyChoice::parse("deeppool").unwrap().learned(), Some(LearnedPolicy::DeepPool));
        assert_eq!(PolicyChoice::Greedy.rebalance_name(), None);
        assert_eq!(PolicyChoice::parse("oracle-eco"), Ok(PolicyChoice::Oracle { priced: true }));
        assert_eq!(PolicyChoice::Oracle { priced: true }.rebalance_name(), None);
        assert_eq!(HeuristicPolicy::ALL.len() + LearnedPolicy::ALL.len() + 3, PolicyChoice::ALL.len());
    }

    #[test]
    fn a_callers_move_guard_choice_overrides_the_checkpoints_rule_and_off_turns_it_off() {
        use MoveGuardChoice::{Off, Rule};
        use MoveGuardRule::{Demand, Nearer};
        assert_eq!(MoveGuardChoice::parse("off"), Ok(Off));
        assert_eq!(MoveGuardChoice::parse("nearer"), Ok(Rule(Nearer)));
        assert_eq!(
            MoveGuardChoice::parse("none").unwrap_err().to_string(),
            "expected nearer, unserved, demand or off, got 'none'"
        );
        assert_eq!(MoveGuardChoice::resolve(None, Some(Demand)), Some(Demand));
        assert_eq!(MoveGuardChoice::resolve(None, None), None);
        assert_eq!(MoveGuardChoice::resolve(Some(Off), Some(Demand)), None);
        assert_eq!(
            MoveGuardChoice::resolve(Some(Rule(Nearer)), Some(Demand)),
            Some(Nearer)
        );
    }

    #[test]
    fn passwords_never_appear_in_a_redacted_url() {
        assert_eq!(
            redact_url("postgres://u:secret@h/db"),
            "postgres://u:***@h/db"
        );
        assert_eq!(
            redact_url("postgress://star:p@ss:w@rd@db.example:5432/star"),
            "postgress://star:***@db.example:5432/star"
        );
        assert_eq!(
            redact_url("redis://:hunter2@localhost:6379/0"),
            "redis://:***@localhost:6379/0"
        );
        assert_eq!(
            redact_url("postgres://h/db?user=u&password=secret&sslmode=require"),
            "postgres://h/db?user=u&password=***&sslmode=require"
        );
        assert_eq!(redact_url("sqlite://out/x.sqlite"), "sqlite://out/x.sqlite");
        assert_eq!(redact_url("postgres://u@h/db"), "postgres://u@h/db");
        // An '@' in the path is not userinfo.
        assert_eq!(
            redact_url("sqlite://out/a@b.sqlite"),
            "sqlite://out/a@b.sqlite"
        );
    }

    #[test]
    fn a_quoted_subject_is_capped() {
        let e = ValidationError::new("id", "duplicate id").with_subject("x".repeat(1 << 20));
        let shown = e.to_string();
        assert!(shown.len() < 200, "{} bytes", shown.len());
        assert!(shown.contains("(1048576 bytes)"), "{shown}");
        assert_eq!(echo_cap("short"), "short");
        let long = echo_cap(&"é".repeat(100));
        assert!(
            long.starts_with(&"é".repeat(64)) && long.ends_with("… (200 bytes)"),
            "{long}"
        );
    }
}
