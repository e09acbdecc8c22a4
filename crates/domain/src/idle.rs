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
    /// Stands, engine off, only at a legal place with a free space: a vehicle with no
    /// request drives to the nearest such place (curb spaces from the map's parking tags, a
    /// share of them free for the fleet) and cruises on when none is free within reach;
    /// a rebalancing target is the free place nearest the target the policy chose.
    Parking,
    /// Keeps driving around its region: the bridge sends a vehicle that stands with no
    /// request to an edge drawn uniformly from its region, where it stops a second and is
    /// sent on, until it is dispatched or rebalanced (cruising as the paper's public SUMO
    /// setup has it with `randomCircling`, which on a city extract walks off its dead ends).
    Cruise,
}

impl IdleMode {
    /// Every mode, in the order tables list them.
    pub const ALL: [IdleMode; 4] = [
        Self::ParkAnywhere,
        Self::Parking,
        Self::CurbIdling,
        Self::Cruise,
    ];

    /// CO2 of a gasoline passenger car idling with its engine running, g/s: 0.275 gal/h, the
    /// middle of the US DOE/Argonne range for passenger cars (0.16–0.39 gal/h, engine size
    /// and air conditioning), at 8.887 kg CO2 per gallon (US EPA). SUMO's HBEFA3/PC_G_EU4,
    /// the fleet's emission class, gives 2.62 g/s at v = 0, a = 0 (`emissionsMap`): 1.06
    /// gal/h, 2.7× the top of the measured range, so the measured figure is used.
    pub const CURB_IDLE_CO2_G_PER_S: f64 = 0.275 * 8_887.0 / 3_600.0;

    pub fn name(self) -> &'static str {
        match self {
            Self::ParkAnywhere => "park-anywhere",
            Self::Parking => "parking",
            Self::CurbIdling => "curb-idling",
            Self::Cruise => "cruise",
        }
    }

    /// CO2 booked for each second a vehicle stands with no request, grams.
    pub fn standing_co2_g_per_s(self) -> f64 {
        match self {
            Self::CurbIdling => Self::CURB_IDLE_CO2_G_PER_S,
            Self::ParkAnywhere | Self::Parking | Self::Cruise => 0.0,
        }
    }

    /// How long a rebalanced vehicle stops at its target, seconds: until dispatched, or
    /// under `cruise` a second before it cruises on.
    pub fn target_stop_s(self) -> f64 {
        match self {
            Self::ParkAnywhere | Self::Parking | Self::CurbIdling => 86_400.0,
            Self::Cruise => 1.0,
        }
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
