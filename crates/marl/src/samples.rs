//! Decision-step samples built from logged transitions (see [`crate::learner`]): each runs from
//! one decision step to the next, or on to the n-th with n-step returns, its rewards summed with
//! discount.
use crate::error::SampleError;
use star_domain as d;
use star_features::agent_input::{agent_input, global_state, relative_forecast};
use tch::Tensor;

/// One decision step: the agents that acted, what they chose, the discounted reward until
/// the next decision step and that step's agents (none and `discount` 0 at the end).
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub inputs: Vec<Vec<f32>>,
    pub state: Vec<f32>,
    pub actions: Vec<i64>,
    pub reward: f64,
    pub discount: f64,
    pub next_inputs: Vec<Vec<f32>>,
    pub next_state: Vec<f32>,
    /// The regions each next agent could be sent to (its allowed region ids, in the order of
    /// `next_inputs`); empty: every region.
    pub next_allowed: Vec<Vec<u32>>,
    /// Where its states were logged, for a trainer that recomputes ĥ_t with the encoder.
    pub origin: Option<SampleOrigin>,
}

/// The logged steps behind a sample's two states: the state's forecast was made from the
/// region volumes up to `volumes_step`, the next state's up to `next_volumes_step` (None when
/// the sample ends the run).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SampleOrigin {
    pub run: d::RunId,
    pub volumes_step: u64,
    pub next_volumes_step: Option<u64>,
}

/// Forecasts that replace the logged ĥ of a batch: relative forecasts `[batch, K]` for the
/// states (with gradients, so the RL loss reaches the encoder) and for the next states.
#[derive(Debug)]
pub struct ForecastOverride {
    pub now: Tensor,
    pub next: Tensor,
}

/// Agent inputs and global state of a logged state.
pub fn encode_state(state: &d::GlobalState, observation_dim: usize) -> (Vec<Vec<f32>>, Vec<f32>) {
    let forecast = relative_forecast(&state.forecast);
    let inputs = state
        .observations
        .iter()
        .map(|o| agent_input(&o.features, &forecast))
        .collect();
    let observations: Vec<&[f32]> = state
        .observations
        .iter()
        .map(|o| o.features.as_slice())
        .collect();
    (
        inputs,
        global_state(&forecast, &observations, observation_dim),
    )
}

/// The samples of one run's transitions (any order; they are sorted by step). Transitions
/// whose observations do not have `observation_dim` features, or whose actions name a vehicle
/// the state does not hold, are errors: they come from another configuration.
pub fn samples_from_run(
    transitions: &[d::Transition],
    returns: Returns,
    observation_dim: usize,
) -> Result<Vec<Sample>, SampleError> {
    let sorted = sorted_and_checked(transitions, observation_dim)?;
    let mut samples = Vec::new();
    for (i, t) in sorted.iter().enumerate() {
        if t.actions.is_empty() {
            continue;
        }
        let (all_inputs, state) = encode_state(&t.state, observation_dim);
        let mut inputs = Vec::with_capacity(t.actions.len());
        let mut actions = Vec::with_capacity(t.actions.len());
        for a in &t.actions {
            let at = observation_of(t, a)?;
            inputs.push(all_inputs[at].clone());
            actions.push(i64::from(a.region));
        }
        let (reward, discount, next) = returns.sum(
            &sorted[i..],
            |later| later.reward.total,
            |later| (!later.next_state.observations.is_empty()).then_some(()),
        );
        let next = next.map(|(later, ())| later);
        let (next_inputs, next_state, next_allowed) = match next {
            Some(later) => {
                let (inputs, state) = encode_state(&later.next_state, observation_dim);
                (inputs, state, later.next_state.allowed_regions.clone())
            }
            None => (Vec::new(), state.clone(), Vec::new()),
        };
        let origin = origin_of(t, next);
        samples.push(Sample {
            inputs,
            state,
            actions,
            reward,
            discount,
            next_inputs,
            next_state,
            next_allowed,
            origin,
        });
    }
    Ok(samples)
}

/// How a sample's return is summed: discount γ per 90 s step, over `n_step` decision steps,
/// each step's reward times `scale` (so Q-values stay near unit size whatever the reward's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Returns {
    pub gamma: f64,
    pub n_step: usize,
    pub scale: f64,
}

impl Returns {
    /// The discounted reward over `later` (from the sample's own step on) up to the
    /// `n_step`-th step where `decides` finds the next decision, the discount γ^m of the m
    /// steps summed, and that step with what `decides` found. A run that ends first
    /// bootstraps from the last decision it has; with none, the return runs to the end and
    /// the discount is 0.
    fn sum<'t, F>(
        &self,
        later: &[&'t d::Transition],
        reward_of: impl Fn(&d::Transition) -> f64,
        decides: impl Fn(&d::Transition) -> Option<F>,
    ) -> (f64, f64, Option<(&'t d::Transition, F)>) {
        let (mut reward, mut factor) = (0.0, 1.0);
        let mut last = None;
        let mut decisions = 0;
        for t in later {
            reward += factor * self.scale * reward_of(t);
            factor *= self.gamma;
            if let Some(found) = decides(t) {
                decisions += 1;
                last = Some((reward, factor, (*t, found)));
                if decisions >= self.n_step.max(1) {
                    break;
                }
            }
        }
        match last {
            Some((reward, factor, next)) => (reward, factor, Some(next)),
            None => (reward, 0.0, None),
        }
    }
}

/// DeepPool's samples: one per acting vehicle, from its decision to its own next decision
/// (the steps in between, when it serves or drives, summed with discount), rewarded with its
/// own reward r_v (`Transition::vehicle_rewards`) instead of the team's. A vehicle that never
/// decides again ends the sample at the end of the run. Runs logged without per-vehicle
/// rewards are refused.
pub fn independent_samples_from_run(
    transitions: &[d::Transition],
    returns: Returns,
    observation_dim: usize,
) -> Result<Vec<Sample>, SampleError> {
    let sorted = sorted_and_checked(transitions, observation_dim)?;
    if sorted.iter().any(|t| !t.actions.is_empty())
        && sorted.iter().all(|t| t.vehicle_rewards.is_empty())
    {
        let run = &sorted[0].run;
        return Err(SampleError::NoVehicleRewards {
            run: run.to_string(),
        });
    }
    let own_reward = |t: &d::Transition, v: &d::VehicleId| {
        t.vehicle_rewards
            .iter()
            .find(|r| &r.vehicle == v)
            .map_or(0.0, |r| r.total)
    };
    let mut samples = Vec::new();
    for (i, t) in sorted.iter().enumerate() {
        let (all_inputs, state) = encode_state(&t.state, observation_dim);
        for a in &t.actions {
            let at = observation_of(t, a)?;
            let (reward, discount, next) = returns.sum(
                &sorted[i..],
                |later| own_reward(later, &a.vehicle),
                |later| {
                    later
                        .next_state
                        .observations
                        .iter()
                        .position(|o| o.vehicle == a.vehicle)
                },
            );
            let (next_inputs, next_state, next_allowed) = match next {
                Some((later, o)) => {
                    let (mut inputs, state) = encode_state(&later.next_state, observation_dim);
                    let allowed = later.next_state.allowed_regions.get(o).cloned();
                    (
                        vec![inputs.swap_remove(o)],
                        state,
                        allowed.into_iter().collect(),
                    )
                }
                None => (Vec::new(), state.clone(), Vec::new()),
            };
            samples.push(Sample {
                inputs: vec![all_inputs[at].clone()],
                state: state.clone(),
                actions: vec![i64::from(a.region)],
                reward,
                discount,
                next_inputs,
                next_state,
                next_allowed,
                origin: origin_of(t, next.map(|(later, _)| later)),
            });
        }
    }
    Ok(samples)
}

/// Where the acting vehicle's observation is in the transition's state.
fn observation_of(t: &d::Transition, a: &d::AgentAction) -> Result<usize, SampleError> {
    t.state
        .observations
        .iter()
        .position(|o| o.vehicle == a.vehicle)
        .ok_or_else(|| SampleError::ActionWithoutObservation {
            run: t.run.to_string(),
            step: t.step,
            vehicle: a.vehicle.to_string(),
        })
}

/// The transitions in step order, if every observation has `observation_dim` features.
fn sorted_and_checked(
    transitions: &[d::Transition],
    observation_dim: usize,
) -> Result<Vec<&d::Transition>, SampleError> {
    let mut sorted: Vec<&d::Transition> = transitions.iter().collect();
    sorted.sort_by_key(|t| t.step);
    for t in &sorted {
        for o in t
            .state
            .observations
            .iter()
            .chain(&t.next_state.observations)
        {
            if o.features.len() != observation_dim {
                return Err(SampleError::ObservationLength {
                    run: t.run.to_string(),
                    step: t.step,
                    vehicle: o.vehicle.to_string(),
                    features: o.features.len(),
                    expected: observation_dim,
                });
            }
        }
    }
    Ok(sorted)
}

/// A transition logged at step t holds s_{t−1} (made from the volumes up to t − 1) and s_t.
fn origin_of(t: &d::Transition, next: Option<&d::Transition>) -> Option<SampleOrigin> {
    Some(SampleOrigin {
        run: t.run.clone(),
        volumes_step: t.step.checked_sub(1)?,
        next_volumes_step: next.map(|later| later.step),
    })
}

/// Transitions and returns the samples' tests build on (the learner's too).
#[cfg(test)]
pub(crate) mod test_fixtures {
    use super::*;

    pub(crate) fn one_step_returns(gamma: f64) -> Returns {
        Returns {
            gamma,
            n_step: 1,
            scale: 1.0,
        }
    }

    pub(crate) fn obs(vehicle: &str, f: f32) -> d::Observation {
        d::Observation {
            vehicle: d::VehicleId(vehicle.into()),
            features: vec![f, 0.0],
        }
    }

    pub(crate) fn transition(
        step: u64,
        acting: &[&str],
        next: &[&str],
        reward: f64,
    ) -> d::Transition {
        let state = |vs: &[&str]| d::GlobalState {
            forecast: vec![1.0, 2.0],
            observations: vs.iter().map(|v| obs(v, 0.5)).collect(),
            fleet_per_km: Vec::new(),
            allowed_regions: Vec::new(),
        };
        d::Transition {
            run: d::RunId("r".into()),
            step,
            state: state(acting),
            actions: acting
                .iter()
                .map(|v| d::AgentAction {
                    vehicle: d::VehicleId((*v).into()),
                    region: 1,
                })
                .collect(),
            reward: d::Reward {
                total: reward,
                idle: reward,
                service_rate: 0.0,
            },
            vehicle_rewards: Vec::new(),
            next_state: state(next),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::test_fixtures::*;
    use super::*;

    #[test]
    fn samples_span_from_one_decision_step_to_the_next() {
        // Step 1: a and b act; steps 2-3 have no agents; step 4: c; then the run ends.
        let run = [
            transition(3, &[], &["c"], -3.0),
            transition(1, &["a", "b"], &[], -1.0),
            transition(2, &[], &[], -2.0),
            transition(4, &["c"], &[], -4.0),
        ];
        let samples = samples_from_run(&run, one_step_returns(0.5), 2).unwrap();
        assert_eq!(samples.len(), 2);
        let first = &samples[0];
        assert_eq!(
            (first.inputs.len(), first.actions.as_slice()),
            (2, &[1i64, 1][..])
        );
        assert_eq!(first.reward, -1.0 - 0.5 * 2.0 - 0.25 * 3.0);
        assert_eq!(first.discount, 0.125, "bootstraps three steps later");
        assert_eq!(first.next_inputs.len(), 1);
        assert_eq!(first.inputs[0].len(), 4, "o_v ++ relative forecast");
        let origin = first.origin.as_ref().unwrap();
        assert_eq!(
            (origin.volumes_step, origin.next_volumes_step),
            (0, Some(3)),
            "s_0 from volumes up to step 0, bootstrap from step 3's"
        );
        let last = &samples[1];
        assert_eq!(
            (last.reward, last.discount, last.next_inputs.len()),
            (-4.0, 0.0, 0),
            "the end of the run is terminal"
        );
        assert_eq!(last.origin.as_ref().unwrap().next_volumes_step, None);

        let mut bad = transition(1, &["a"], &[], 0.0);
        bad.state.observations[0].features.push(1.0);
        assert!(
            samples_from_run(&[bad], one_step_returns(0.5), 2)
                .unwrap_err()
                .to_string()
                .contains("3 features")
        );
        let mut orphan = transition(1, &["a"], &[], 0.0);
        orphan.actions[0].vehicle = d::VehicleId("zz".into());
        assert!(
            samples_from_run(&[orphan], one_step_returns(0.5), 2)
                .unwrap_err()
                .to_string()
                .contains("zz")
        );
    }

    #[test]
    fn independent_samples_follow_each_vehicle_to_its_own_next_decision() {
        let own = |v: &str, total: f64| d::VehicleReward {
            vehicle: d::VehicleId(v.into()),
            total,
            idle: 0.0,
            pickups: 0,
        };
        // Step 1: a and b act; step 2: only b acts again; then a acts at step 3.
        let mut run = [
            transition(1, &["a", "b"], &["b"], -1.0),
            transition(2, &["b"], &["a"], -2.0),
            transition(3, &["a"], &[], -3.0),
        ];
        run[0].vehicle_rewards = vec![own("a", 1.0), own("b", 2.0)];
        run[1].vehicle_rewards = vec![own("a", 4.0)];
        run[2].vehicle_rewards = vec![own("a", 8.0), own("b", 16.0)];
        let samples = independent_samples_from_run(&run, one_step_returns(0.5), 2).unwrap();
        assert_eq!(samples.len(), 4, "one per acting vehicle and step");
        let (a1, b1) = (&samples[0], &samples[1]);
        assert_eq!((a1.inputs.len(), a1.next_inputs.len()), (1, 1));
        assert_eq!(
            (a1.reward, a1.discount),
            (1.0 + 0.5 * 4.0, 0.25),
            "a's own rewards until it decides again at step 3"
        );
        assert_eq!(
            (b1.reward, b1.discount),
            (2.0, 0.5),
            "b decides again at once; never the team's -1"
        );
        let (b2, a3) = (&samples[2], &samples[3]);
        assert_eq!(
            (b2.reward, b2.discount, b2.next_inputs.len()),
            (0.0 + 0.5 * 16.0, 0.0, 0),
            "b never decides again: terminal"
        );
        assert_eq!((a3.reward, a3.discount), (8.0, 0.0));

        let old: Vec<d::Transition> = run
            .iter()
            .cloned()
            .map(|t| d::Transition {
                vehicle_rewards: vec![],
                ..t
            })
            .collect();
        assert!(
            independent_samples_from_run(&old, one_step_returns(0.5), 2)
                .unwrap_err()
                .to_string()
                .contains("no per-vehicle rewards")
        );
    }

    #[test]
    fn n_step_samples_run_to_the_nth_decision_step_or_the_last_one_the_run_has() {
        // Decisions at steps 1, 2 and 4; step 3 has none.
        let run = vec![
            transition(1, &["a"], &["b"], 1.0),
            transition(2, &["b"], &[], 2.0),
            transition(3, &[], &["c"], 4.0),
            transition(4, &["c"], &[], 8.0),
        ];
        let returns = Returns {
            gamma: 0.5,
            n_step: 2,
            scale: 1.0,
        };
        let samples = samples_from_run(&run, returns, 2).unwrap();
        assert_eq!(samples.len(), 3);
        // Step 1 runs past step 2's decision (b) to step 3's (c): 1 + 0.5·2 + 0.25·4.
        assert_eq!(samples[0].reward, 3.0);
        assert_eq!(samples[0].discount, 0.125);
        // Step 2 finds one decision (c) before the run ends: it bootstraps from it.
        assert_eq!((samples[1].reward, samples[1].discount), (4.0, 0.25));
        assert_eq!(samples[1].next_inputs.len(), 1);
        // Step 4 has no later decision: the return runs to the end, no bootstrap.
        assert_eq!((samples[2].reward, samples[2].discount), (8.0, 0.0));
        // One step is the semi-Markov sample of before.
        assert_eq!(
            samples_from_run(&run, one_step_returns(0.5), 2).unwrap()[0].reward,
            1.0
        );
        // A reward scale scales the return, not the discount.
        let scaled = Returns {
            scale: 0.1,
            ..returns
        };
        let first = &samples_from_run(&run, scaled, 2).unwrap()[0];
        assert!((first.reward - 0.3).abs() < 1e-12 && first.discount == 0.125);
    }
}
