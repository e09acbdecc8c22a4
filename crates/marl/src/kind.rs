//! The learned policies by the name they are trained and served under.
use crate::nets::MixerKind;

/// A learned rebalancing policy: the STAR decoder, its ablations and the DeepPool baseline.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PolicyKind {
    /// Shared agent Q-network, attention mixer (the paper's decoder).
    Star,
    /// Shared agent Q-network, QMIX hypernetwork mixer.
    Qmix,
    /// Shared agent Q-network, no mixer: Q_tot is the agents' mean, trained on the team reward.
    Dqn,
    /// DeepPool (Al-Abbasi et al. 2019): independent DQN, each vehicle learning from its own
    /// reward and its own next decision, no team value at all.
    DeepPool,
    /// TD3: a deterministic actor choosing a target point, mapped to the nearest region
    /// centroid; twin critics on the team reward with the agents' values averaged.
    Td3,
}

impl PolicyKind {
    pub const ALL: [Self; 5] = [Self::Star, Self::Qmix, Self::Dqn, Self::DeepPool, Self::Td3];

    pub fn name(self) -> &'static str {
        match self {
            Self::Star => "star",
            Self::Qmix => "qmix",
            Self::Dqn => "dqn",
            Self::DeepPool => "deeppool",
            Self::Td3 => "td3",
        }
    }

    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The mixer of its Q-networks (TD3's critics average like the uniform mixer).
    pub fn mixer(self) -> MixerKind {
        match self {
            Self::Star => MixerKind::Star,
            Self::Qmix => MixerKind::Qmix,
            Self::Dqn | Self::DeepPool | Self::Td3 => MixerKind::Uniform,
        }
    }

    /// Whether each vehicle learns from its own reward (samples of one agent each).
    pub fn independent(self) -> bool {
        self == Self::DeepPool
    }
}

impl std::fmt::Display for PolicyKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_are_refused() {
        for kind in PolicyKind::ALL {
            assert_eq!(PolicyKind::parse(kind.name()), Some(kind));
        }
        assert_eq!(PolicyKind::parse("uniform"), None);
        assert_eq!(PolicyKind::parse("STAR"), None);
    }

    #[test]
    fn the_kinds_are_the_domains_learned_policies() {
        let mut kinds: Vec<&str> = PolicyKind::ALL.iter().map(|k| k.name()).collect();
        let mut named: Vec<&str> = star_domain::LearnedPolicy::ALL.iter().map(|l| l.name()).collect();
        kinds.sort_unstable();
        named.sort_unstable();
        assert_eq!(kinds, named);
    }
}
