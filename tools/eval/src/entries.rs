//! The entries of `star eval --policies`: a policy (`none`, `ha`, …), a learned kind with a
//! checkpoint variant (`star@eco`) and a move guard (`star+guard=demand`), or one of SUMO's own
//! dispatchers (`sumo-greedy`).

/// SUMO's own taxi dispatchers (`star sim --bare --bare-dispatch ALGO`), compared as policy
/// `sumo-ALGO`: they dispatch and never rebalance.
pub const SUMO_DISPATCHERS: [&str; 4] =
    ["greedy", "greedyClosest", "greedyShared", "routeExtension"];

/// The SUMO dispatcher a `sumo-ALGO` entry names.
pub fn sumo_dispatcher(policy: &str) -> Option<&'static str> {
    let algo = policy.strip_prefix("sumo-")?;
    SUMO_DISPATCHERS.iter().copied().find(|a| *a == algo)
}

/// Why a `--policies` entry was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EntryError {
    #[error(
        "unknown policy '{entry}' (none, ha, random, gr, oracle, oracle-eco, {learned} — with @VARIANT and +guard[=RULE] —, or sumo-ALGO with ALGO one of {sumo})",
        learned = star_domain::LearnedPolicy::ALL.map(star_domain::LearnedPolicy::name).join(", "),
        sumo = SUMO_DISPATCHERS.join(", ")
    )]
    UnknownPolicy { entry: String },
    #[error("'{entry}': unknown move-guard rule: {source}")]
    UnknownGuardRule {
        entry: String,
        source: star_domain::ParseError,
    },
    #[error("'{entry}': '{GUARD_SUFFIX}' must end the entry or be followed by =RULE")]
    GuardSyntax { entry: String },
}

/// Refuses an entry that names no policy, a variant or guard of a rule-based policy, or an
/// unknown guard rule, with the policies there are.
pub fn check(entry: &str) -> Result<(), EntryError> {
    entry_policy(entry).map(|_| ())
}

/// The policy an entry's runs are given: its kind (`star` of `star@eco+guard`), or `none`
/// for a `sumo-ALGO` entry (bare SUMO dispatches; nothing rebalances).
pub fn entry_policy(entry: &str) -> Result<star_domain::PolicyChoice, EntryError> {
    guarded(entry)?;
    if sumo_dispatcher(entry).is_some() {
        return Ok(star_domain::PolicyChoice::NONE);
    }
    let unknown = || EntryError::UnknownPolicy {
        entry: entry.to_owned(),
    };
    let kind = policy_kind(entry);
    let policy = star_domain::PolicyChoice::parse(kind).map_err(|_| unknown())?;
    // A variant or a guard names a checkpoint, which only a learned policy has.
    if kind != entry && policy.learned().is_none() {
        return Err(unknown());
    }
    Ok(policy)
}

/// The policy kind a `--policies` entry runs: `star` of `star@eco` and `star+guard`, the
/// entry itself otherwise.
pub fn policy_kind(entry: &str) -> &str {
    let checkpoint = entry.split_once(GUARD_SUFFIX).map_or(entry, |(c, _)| c);
    checkpoint
        .split_once('@')
        .map_or(checkpoint, |(kind, _)| kind)
}

/// A `--policies` entry's checkpoint name and the move guard it chooses
/// (`KIND[@VARIANT]+guard[=RULE|off]`: the same checkpoint with `--move-guard[=RULE|off]`; the
/// rule is `nearer` when not named; no `+guard`: the rule the checkpoint ships with).
pub fn guarded(entry: &str) -> Result<(&str, Option<star_domain::MoveGuardChoice>), EntryError> {
    let Some((checkpoint, rest)) = entry.split_once(GUARD_SUFFIX) else {
        return Ok((entry, None));
    };
    let choice = match rest {
        "" => star_domain::MoveGuardChoice::Rule(star_domain::MoveGuardRule::Nearer),
        _ => match rest.strip_prefix('=') {
            Some(name) => star_domain::MoveGuardChoice::parse(name).map_err(|source| {
                EntryError::UnknownGuardRule {
                    entry: entry.to_owned(),
                    source,
                }
            })?,
            None => {
                return Err(EntryError::GuardSyntax {
                    entry: entry.to_owned(),
                });
            }
        },
    };
    Ok((checkpoint, Some(choice)))
}

const GUARD_SUFFIX: &str = "+guard";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_variant_runs_its_kind_under_its_own_name() {
        assert_eq!(policy_kind("star@eco"), "star");
        assert_eq!(policy_kind("star"), "star");
        assert_eq!(policy_kind("sumo-greedy"), "sumo-greedy");
        assert_eq!(policy_kind("star@eco+guard"), "star");
        assert_eq!(policy_kind("star+guard=unserved"), "star");
        use star_domain::MoveGuardChoice::{Off, Rule};
        use star_domain::MoveGuardRule::{Demand, Nearer, Unserved};
        assert_eq!(
            guarded("star@eco+guard"),
            Ok(("star@eco", Some(Rule(Nearer))))
        );
        assert_eq!(
            guarded("star+guard=unserved"),
            Ok(("star", Some(Rule(Unserved))))
        );
        assert_eq!(
            guarded("star+guard=nearer"),
            Ok(("star", Some(Rule(Nearer))))
        );
        assert_eq!(
            guarded("star+guard=demand"),
            Ok(("star", Some(Rule(Demand))))
        );
        assert_eq!(guarded("star+guard=off"), Ok(("star", Some(Off))));
        assert_eq!(guarded("star"), Ok(("star", None)));
        // A variant of a rule-based policy means nothing…
        let e = check("ha@fast").unwrap_err().to_string();
        assert!(e.contains("unknown policy 'ha@fast'"), "{e}");
        // …and so does the guard, which only ever keeps a learned policy's moves.
        let e = check("ha+guard").unwrap_err().to_string();
        assert!(e.contains("unknown policy 'ha+guard'"), "{e}");
        // An unknown rule is named with the rules there are.
        let e = check("star+guard=far").unwrap_err();
        assert!(matches!(&e, EntryError::UnknownGuardRule { source, .. } if source.got == "far"));
        let e = e.to_string();
        assert!(
            e.contains("'star+guard=far'")
                && e.contains("expected nearer, unserved, demand or off, got 'far'"),
            "{e}"
        );
        let e = check("star+guardx").unwrap_err().to_string();
        assert!(e.contains("'star+guardx'") && e.contains("=RULE"), "{e}");
        assert_eq!(check("star@eco+guard=demand"), Ok(()));
        assert_eq!(check("sumo-greedy"), Ok(()));
    }

    #[test]
    fn sumo_dispatchers_are_policies_by_name() {
        assert_eq!(sumo_dispatcher("sumo-greedyClosest"), Some("greedyClosest"));
        assert_eq!(sumo_dispatcher("sumo-greedy"), Some("greedy"));
        assert_eq!(sumo_dispatcher("sumo-fastest"), None);
        assert_eq!(sumo_dispatcher("greedy"), None);
    }
}
