//! The reward of a decision step (Eq. 14–16), as pure functions of what the step measured:
//! r_t = w1·r_idle + w2·r_sr − w3·(ΔCO2 − κ·pickups), with r_idle = Σ_v −tanh(γ(τ_v − δ))
//! over idling vehicles, r_sr = picked up / received so far, ΔCO2 the fleet's kg in the step
//! and κ the kg credited per pickup (w3 = 0 is the paper's reward, κ = 0 the plain CO2 price).
//! Each vehicle's own part is r_v = w1·r_idle,v + w2·pickups_v − w3·(CO2_v − κ·pickups_v).
use super::LoopConfig;
use star_domain as d;

/// The reward's weights and the idle term's shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct RewardWeights {
    pub(super) idle: f64,
    pub(super) service_rate: f64,
    pub(super) co2_per_kg: f64,
    pub(super) credit_kg_per_pickup: f64,
    pub(super) gamma_per_s: f64,
    pub(super) delta_s: f64,
}

impl RewardWeights {
    pub(super) fn of(cfg: &LoopConfig) -> Self {
        Self {
            idle: cfg.params.idle_reward_weight,
            service_rate: cfg.params.service_rate_reward_weight,
            co2_per_kg: cfg.params.co2_reward_weight_per_kg,
            credit_kg_per_pickup: cfg.params.passenger_credit_kg,
            gamma_per_s: cfg.params.idle_reward_gamma_per_s,
            delta_s: cfg.params.idle_reward_delta_s,
        }
    }

    /// −tanh(γ(τ − δ)) of a vehicle idle for `idle_time_s` (None: not idling, 0).
    pub(super) fn idle_term(&self, idle_time_s: Option<f64>) -> f64 {
        idle_time_s.map_or(0.0, |tau| -(self.gamma_per_s * (tau - self.delta_s)).tanh())
    }

    /// r_v of one vehicle's idle term, pickups and CO2 (kg) in the step.
    pub(super) fn vehicle(&self, idle: f64, pickups: u32, co2_kg: f64) -> f64 {
        self.idle * idle + self.service_rate * f64::from(pickups)
            - self.co2_charge(co2_kg, u64::from(pickups))
    }

    /// w3·(kg − κ·pickups): the CO2 price net of the passengers' credit.
    fn co2_charge(&self, co2_kg: f64, pickups: u64) -> f64 {
        self.co2_per_kg * (co2_kg - self.credit_kg_per_pickup * pickups as f64)
    }

    /// r_t from the vehicles' parts, the pickups and requests so far and the fleet's CO2 (kg).
    pub(super) fn team(
        &self,
        vehicles: &[d::VehicleReward],
        served: u64,
        received: u64,
        co2_kg: f64,
    ) -> d::Reward {
        let idle: f64 = vehicles.iter().map(|r| r.idle).sum();
        let pickups: u64 = vehicles.iter().map(|r| u64::from(r.pickups)).sum();
        let service_rate = d::service_rate(served, received).unwrap_or(0.0);
        d::Reward {
            total: self.idle * idle + self.service_rate * service_rate
                - self.co2_charge(co2_kg, pickups),
            idle,
            service_rate,
        }
    }
}

/// `--reward`: which reward the closed loop logs (and so what a learner optimises).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RewardChoice {
    Paper,
    Eco,
}

impl RewardChoice {
    /// Driving a whole step costs as much as idling far past δ (−tanh → −1) times w1 = 0.5:
    /// neither negligible beside the idle and service terms nor dominating them.
    pub const DEFAULT_ECO_WEIGHT: f64 = 0.5;
    /// The urban speed of the reference vehicle-step: about Manhattan's mean taxi speed.
    pub const REFERENCE_SPEED_KMH: f64 = 20.0;

    pub fn parse(s: &str) -> Result<Self, d::ParseError> {
        match s {
            "paper" => Ok(Self::Paper),
            "eco" => Ok(Self::Eco),
            _ => Err(d::ParseError::one_of(&["paper", "eco"], s)),
        }
    }

    /// kg of CO2 the fleet's emission class emits driving one decision step of `step_s`
    /// at [`Self::REFERENCE_SPEED_KMH`] (HBEFA3 PC_G_EU4, as SUMO computes it): 0.19 kg at 90 s.
    pub fn reference_step_kg(step_s: f64) -> f64 {
        let speed = Self::REFERENCE_SPEED_KMH / 3.6;
        star_roadnet::Hbefa3Co2::default().grams_for(speed * step_s, step_s) / 1000.0
    }

    /// w3 per kg: 0 for the paper's reward; for eco, `eco_weight` per reference vehicle-step,
    /// so the price is in the idle term's units whatever the step length or fleet size (each
    /// vehicle is charged its own CO2; the team's charge is their sum).
    pub fn co2_weight_per_kg(self, eco_weight: f64, step_s: f64) -> f64 {
        match self {
            Self::Paper => 0.0,
            Self::Eco => eco_weight / Self::reference_step_kg(step_s),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn weights(co2_per_kg: f64) -> RewardWeights {
        RewardWeights {
            idle: 0.5,
            service_rate: 0.5,
            co2_per_kg,
            credit_kg_per_pickup: 0.0,
            gamma_per_s: 1.0 / 60.0,
            delta_s: 180.0,
        }
    }

    #[test]
    fn idling_costs_past_delta_and_pays_before_it() {
        let w = weights(0.0);
        assert_eq!(w.idle_term(None), 0.0);
        assert_eq!(w.idle_term(Some(180.0)), 0.0);
        assert!((w.idle_term(Some(240.0)) + 1f64.tanh()).abs() < 1e-12);
        assert!(w.idle_term(Some(60.0)) > 0.0);
        assert!(w.idle_term(Some(1e6)) >= -1.0);
    }

    #[test]
    fn the_team_reward_is_the_papers_without_a_co2_price() {
        let w = weights(0.0);
        let v = |idle: f64| d::VehicleReward {
            vehicle: d::VehicleId("v".into()),
            total: 0.0,
            idle,
            pickups: 0,
        };
        let r = w.team(&[v(-0.5), v(-0.25)], 3, 4, 2.0);
        assert_eq!(r.idle, -0.75);
        assert_eq!(r.service_rate, 0.75);
        assert!((r.total - (0.5 * -0.75 + 0.5 * 0.75)).abs() < 1e-12);
        assert_eq!(
            w.team(&[], 0, 0, 0.0).service_rate,
            0.0,
            "no request yet: rate 0, not NaN"
        );
    }

    #[test]
    fn a_co2_price_charges_each_vehicle_its_own_and_the_team_the_fleets() {
        let w = weights(0.2);
        let (a, b) = (w.vehicle(0.0, 1, 0.3), w.vehicle(-0.5, 0, 0.1));
        assert!((a - (0.5 - 0.2 * 0.3)).abs() < 1e-12);
        assert!((b - (0.5 * -0.5 - 0.2 * 0.1)).abs() < 1e-12);
        let team = w.team(&[], 1, 1, 0.4);
        assert!((team.total - (0.5 - 0.2 * 0.4)).abs() < 1e-12);
        // The vehicles' CO2 prices add up to the team's.
        let priced = |f: &dyn Fn(f64) -> f64| f(0.3) + f(0.1) - f(0.4);
        assert!(priced(&|kg| w.co2_per_kg * kg).abs() < 1e-12);
    }

    #[test]
    fn a_passenger_credit_offsets_the_price_of_the_trip_for_vehicle_and_team_alike() {
        let w = RewardWeights {
            credit_kg_per_pickup: 0.8,
            ..weights(5.0)
        };
        // A pickup whose trip costs exactly the credit is free; a cheaper one pays.
        assert!((w.vehicle(0.0, 1, 0.8) - 0.5).abs() < 1e-12);
        assert!(w.vehicle(0.0, 1, 0.4) > w.vehicle(0.0, 1, 0.8));
        // Without a pickup the whole CO2 is charged.
        assert!((w.vehicle(0.0, 0, 0.2) + 1.0).abs() < 1e-12);
        let v = |pickups: u32, co2_kg: f64| d::VehicleReward {
            vehicle: d::VehicleId("v".into()),
            total: w.vehicle(0.0, pickups, co2_kg),
            idle: 0.0,
            pickups,
        };
        let (a, b) = (v(2, 1.0), v(0, 0.3));
        let team = w.team(&[a.clone(), b.clone()], 2, 2, 1.3);
        // The vehicles' CO2 charges, credits included, add up to the team's.
        let co2_part = |r: &d::VehicleReward| r.total - 0.5 * f64::from(r.pickups);
        let team_co2_part = team.total - 0.5 * team.service_rate;
        assert!((co2_part(&a) + co2_part(&b) - team_co2_part).abs() < 1e-12);
    }

    #[test]
    fn the_eco_price_is_its_weight_per_reference_step_and_the_paper_prices_nothing() {
        // 20 km/h for 90 s under HBEFA3 PC_G_EU4: about 0.19 kg.
        let kg = RewardChoice::reference_step_kg(90.0);
        assert!((0.17..0.21).contains(&kg), "{kg}");
        assert_eq!(RewardChoice::Paper.co2_weight_per_kg(0.5, 90.0), 0.0);
        let w3 = RewardChoice::Eco.co2_weight_per_kg(0.5, 90.0);
        assert!((w3 * kg - 0.5).abs() < 1e-12, "one reference step costs the eco weight");
        assert_eq!(RewardChoice::parse("eco"), Ok(RewardChoice::Eco));
        let e = RewardChoice::parse("green").unwrap_err().to_string();
        assert!(e.contains("paper") && e.contains("eco"), "{e}");
    }
}
