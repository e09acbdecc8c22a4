//! A simulation prepared to serve its policy as the checkpoint says: what `star sim`, `eval`,
//! `collect` and `train` run.
use super::{
    ForecastChoice, InProcessForecast, Learned, ServingError, checkpoint_serving,
    learned_policies, serve_forecast, shipped_star_for_scenario,
};
use star_domain::{EnvelopeCheck, MoveGuardChoice, PolicyChoice};
use star_sumo_bridge::{ScenarioSource, Simulation, SimulationSpec};
use std::path::Path;

/// A built simulation with everything its policy is served with.
pub struct PreparedRun {
    pub simulation: Simulation,
    /// The learned policies the in-process policy service serves (None: a heuristic, or
    /// the run names a policy service).
    pub learned: Learned,
    /// The STGCN served in-process for the run; it stops when dropped, after the run.
    pub forecaster: Option<InProcessForecast>,
    /// What the operator is told before the run, in order: the checkpoint loaded, the reach
    /// mask and move guard it brought, the forecaster, and whether the run is inside the
    /// checkpoint's training envelope (lines starting `warning:` when it is not).
    pub notes: Vec<String>,
}

impl std::fmt::Debug for PreparedRun {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PreparedRun")
            .field("run_id", &self.simulation.run_id())
            .field("learned", &self.learned.is_some())
            .field("forecaster", &self.forecaster)
            .field("notes", &self.notes)
            .finish()
    }
}

/// Builds `spec`'s simulation serving its policy from `checkpoint` (None: the scenario's
/// shipped one) or, for a trainer, its own `learned` policies (then nothing is checked:
/// they are being made, not served). A checkpoint brings the regions, reach mask and move
/// guard it was trained with unless the spec sets them; one trained in another idle world is
/// refused unless `spec.allow_idle_mismatch`; the run records whether it is inside the
/// checkpoint's training envelope.
pub fn prepare(
    mut spec: SimulationSpec,
    checkpoint: Option<&Path>,
    learned: Learned,
    forecast: &ForecastChoice,
) -> Result<PreparedRun, ServingError> {
    let mut notes = Vec::new();
    // A named scenario with its own shipped STAR is served from it, not the grid's.
    let named = match &spec.scenario {
        ScenarioSource::Named { name, .. } => Some(name.as_str()),
        _ => None,
    };
    let scenario_star = match checkpoint {
        None if learned.is_none() => shipped_star_for_scenario(spec.policy, named),
        _ => None,
    };
    let checkpoint = checkpoint.or(scenario_star.as_deref());
    let bare = spec.bare_dispatch.is_some();
    let serving = if learned.is_none() && !bare {
        checkpoint_serving(spec.policy, checkpoint)?
    } else {
        Default::default()
    };
    if serving.learned {
        // What a move is worth depends on what an idle vehicle would do instead: a policy
        // trained in another idle world is refused unless the caller asks for it knowingly.
        let trained = serving.envelope.clone().unwrap_or_default();
        if let Some(reason) = trained.idle_mismatch(spec.idle)
            && !spec.allow_idle_mismatch
        {
            return Err(ServingError::IdleMismatch {
                policy: spec.policy,
                idle: spec.idle,
                reason,
            });
        }
    }
    if spec.checkpoint_regions.is_none() {
        // A checkpoint's actions are its regions: rebuild them on this run's demand.
        spec.checkpoint_regions = serving.regions.clone();
    }
    if let (None, Some(mask)) = (spec.reach_mask, serving.reach_mask) {
        notes.push(format!(
            "policy {}: served under the reach mask it was trained with ({} s{})",
            spec.policy,
            mask.reach_s,
            if mask.masked_stays {
                ", masked choices stay"
            } else {
                ""
            }
        ));
        spec.reach_mask = Some(mask);
    }
    if let (None, Some(rule)) = (spec.move_guard, serving.move_guard) {
        notes.push(format!(
            "policy {}: served with the move guard its checkpoint ships with ({rule}; --move-guard=off drives every move)",
            spec.policy
        ));
        spec.move_guard = Some(MoveGuardChoice::Rule(rule));
    }
    let mut simulation = Simulation::build(spec)?;
    let forecaster = match forecast.checkpoint(
        simulation.spec().policy,
        &simulation.inputs().scenario_name,
    ) {
        Some(stem) if !bare => {
            let inputs = simulation.inputs();
            let served = serve_forecast(&stem, &inputs.net, &inputs.regions)?;
            notes.push(format!(
                "forecast: STGCN {} ({}), in-process",
                served.version(),
                stem.display()
            ));
            simulation = simulation.with_forecast_addr(served.url().to_owned());
            Some(served)
        }
        _ => None,
    };
    if serving.learned {
        let check = EnvelopeCheck::of(serving.envelope.as_ref(), &simulation.conditions());
        notes.extend(envelope_notes(simulation.spec().policy, &check));
        simulation = simulation.with_envelope_check(check);
    }
    let learned = match (learned, bare) {
        (_, true) => None,
        (Some(learned), false) => Some(learned),
        (None, false) => {
            let (spec, inputs) = (simulation.spec(), simulation.inputs());
            let (learned, loaded) = learned_policies(
                spec.policy,
                checkpoint,
                inputs,
                spec.params.nearest_requests as usize,
            )?;
            notes.extend(loaded);
            learned
        }
    };
    Ok(PreparedRun {
        simulation,
        learned,
        forecaster,
        notes,
    })
}

/// Whether the learned policy is served inside the conditions it was trained in: outside
/// them it is not known to work (each reason is also logged as a warning, and metrics.json
/// records them).
fn envelope_notes(policy: PolicyChoice, check: &EnvelopeCheck) -> Vec<String> {
    let policy = policy.name();
    match check.inside {
        Some(true) => vec![format!("policy {policy}: inside its training envelope")],
        Some(false) => check
            .outside
            .iter()
            .map(|reason| {
                tracing::warn!(policy, reason, "served outside its training envelope");
                format!("warning: policy {policy} is served outside its training envelope: {reason}")
            })
            .collect(),
        None => vec![format!(
            "warning: policy {policy}: its checkpoint records no training envelope, so whether this run is inside the conditions it was trained in is unknown"
        )],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use star_domain::TrainingEnvelope;

    fn check(envelope: Option<&TrainingEnvelope>, outside: &[&str]) -> EnvelopeCheck {
        EnvelopeCheck {
            inside: envelope.map(|_| outside.is_empty()),
            outside: outside.iter().map(|s| s.to_string()).collect(),
            envelope: envelope.cloned(),
        }
    }

    #[test]
    fn a_run_outside_the_envelope_is_told_why_and_one_without_an_envelope_is_told_it_is_unknown() {
        let star = PolicyChoice::parse("star").unwrap();
        let trained = TrainingEnvelope::default();
        assert_eq!(
            envelope_notes(star, &check(Some(&trained), &[])),
            ["policy star: inside its training envelope"]
        );
        let notes = envelope_notes(
            star,
            &check(Some(&trained), &["fleet 10 below 100", "window 17:00"]),
        );
        assert_eq!(notes.len(), 2);
        assert!(
            notes.iter().all(|n| n.starts_with("warning: policy star is served outside")),
            "{notes:?}"
        );
        assert!(notes[0].ends_with("fleet 10 below 100"), "{notes:?}");
        let unknown = envelope_notes(star, &check(None, &[]));
        assert!(unknown[0].contains("records no training envelope"), "{unknown:?}");
    }
}
