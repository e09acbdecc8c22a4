//! What an idle fleet vehicle does while it waits for a request: a declared assumption of
//! every world a policy is evaluated in, because it decides what doing nothing costs.
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// The idle behaviour of a run's fleet.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum IdleMode {
    /// Parks where it stands, off the road, engine off, without any capacity limit: the
    /// optimistic bound (SUMO's taxi idle algorithm `stop`; zero CO2 while parked).
    #[default]
    ParkAnywhere,
    /// Stands at the curb where it stands, engine running: the same motion as
    /// `park-anywhere`, plus [`IdleMode::CURB_IDLE_CO2_G_PER_S`] for every second it stands
    /// with no request.
    CurbIdling,
    /// Keeps driving: SUMO's `randomCircling` (the setting of the paper's public SUMO setup),
    /// a random turn at every junction until it is dispatched or rebalanced.
    Cruise,
}

impl IdleMode {
    /// Every mode, in the order tables list them.
    pub const ALL: [IdleMode; 3] = [Self::ParkAnywhere, Self::CurbIdling, Self::Cruise];

    /// CO2 of a gasoline passenger car idling with its engine running, g/s: 0.275 gal/h, the
    /// middle of the US DOE/Argonne range for passenger cars (0.16–0.39 gal/h, engine size
    /// and air conditioning), at 8.887 kg CO2 per gallon (US EPA). SUMO's HBEFA3/PC_G_EU4,
    /// the fleet's emission class, gives 2.62 g/s at v = 0, a = 0 (`emissionsMap`): 1.06
    /// gal/h, 2.7× the top of the measured range, so the measured figure is used.
    pub const CURB_IDLE_CO2_G_PER_S: f64 = 0.275 * 8_887.0 / 3_600.0;

    pub fn name(self) -> &'static str {
        match self {
            Self::ParkAnywhere => "park-anywhere",
            Self::CurbIdling => "curb-idling",
            Self::Cruise => "cruise",
        }
    }

    /// CO2 booked for each second a vehicle stands with no request, grams.
    pub fn standing_co2_g_per_s(self) -> f64 {
        match self {
            Self::CurbIdling => Self::CURB_IDLE_CO2_G_PER_S,
            Self::ParkAnywhere | Self::Cruise => 0.0,
        }
    }

    /// SUMO's `--device.taxi.idle-algorithm` for the mode.
    pub fn sumo_idle_algorithm(self) -> &'static str {
        match self {
            Self::ParkAnywhere | Self::CurbIdling => "stop",
            Self::Cruise => "randomCircling",
        }
    }

    /// Whether a vehicle that reaches a rebalancing target stands there (else it cruises on
    /// from it).
    pub fn stands_at_targets(self) -> bool {
        !matches!(self, Self::Cruise)
    }
}

impl fmt::Display for IdleMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for IdleMode {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL.into_iter().find(|m| m.name() == s).ok_or_else(|| {
            format!(
                "unknown idle mode '{}': {}",
                crate::echo_cap(s),
                Self::ALL.map(IdleMode::name).join(", ")
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn idle_modes_parse_by_their_names_and_refuse_others() {
        for mode in IdleMode::ALL {
            assert_eq!(mode.name().parse::<IdleMode>(), Ok(mode));
            assert_eq!(
                serde_json_name(mode),
                format!("\"{}\"", mode.name()),
                "serde and the CLI spell it alike"
            );
        }
        let err = "parked".parse::<IdleMode>().unwrap_err();
        assert!(err.contains("'parked'") && err.contains("curb-idling"), "{err}");
    }

    fn serde_json_name(mode: IdleMode) -> String {
        serde_json::to_string(&mode).unwrap()
    }
}
