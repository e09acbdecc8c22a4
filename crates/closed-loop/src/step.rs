//! A dispatch phase (steps 1 and 3 of the module doc) and a whole decision step (1–5).
use crate::metrics::StepRecord;
use star_domain as d;
use star_features::ObservationParams;
use star_roadnet::{EdgeIdx, RegionId};
use star_traci::{TraciClient, ids};
use std::time::Instant;

use super::actuation::*;
use super::episode::*;
use super::outbox::Write;
use super::*;
/// Steps 1 and 3 of the loop: requests unassigned after W are lost, then `Dispatch` and its
/// plans applied. Returns the solver's time, ms.
pub(super) async fn dispatch_phase(
    ep: &mut Episode<'_>,
    traci: &mut TraciClient,
    clients: &mut impl FleetServices,
    now_s: f64,
    positions: &[Option<d::Position>],
    live: Vec<d::EdgeTravelTime>,
    travel_time_version: String,
) -> Result<f64, LoopError> {
    let cfg = ep.cfg;
    let limits = cfg.params.limits;
    // 1. Requests nobody picked up within W, and that no vehicle is on its way to, are lost.
    let expired: Vec<String> = ep
        .active()
        .filter(|p| p.vehicle.is_none() && now_s - p.request.request_time_s > limits.max_wait_s)
        .map(|p| p.request.id.0.clone())
        .collect();
    for person in expired {
        if let Some(m) = ep.nearest_vehicle_m(&ep.ledger.passengers[&person].request, positions) {
            ep.recorder.mechanics.unserved_nearest_vehicle_m.push(m);
        }
        ep.reject(traci, now_s, &person, d::RejectionReason::WaitExceeded)?;
    }
    // 3. Dispatch.
    let t = Instant::now();
    let open: Vec<d::Request> = ep
        .active()
        .filter(|p| p.vehicle.is_none())
        .map(|p| p.request.clone())
        .collect();
    let vehicles: Vec<(usize, d::Vehicle)> = positions
        .iter()
        .enumerate()
        .filter_map(|(v, p)| p.clone().map(|p| (v, ep.dispatcher_vehicle(v, p))))
        .collect();
    let method = match cfg.policy {
        d::PolicyChoice::Greedy => d::DispatchMethod::Greedy,
        _ => d::DispatchMethod::Exact,
    };
    let problem = d::DispatchProblem {
        now_s,
        vehicles: vehicles.iter().map(|(_, v)| v.clone()).collect(),
        requests: open.clone(),
        limits,
        time_budget: Some(cfg.params.dispatch_budget()),
        method,
        tie_break: d::TieBreak::Co2,
        edge_travel_times: live,
        travel_time_version: cfg.live_travel_times.then_some(travel_time_version),
    };
    let mut dispatch_ms = 0.0;
    if !open.is_empty()
        || vehicles
            .iter()
            .any(|(_, v)| !v.assigned.is_empty() || !v.onboard.is_empty())
    {
        match clients.dispatch(problem).await {
            Ok(outcome) => {
                dispatch_ms = outcome.stats.solve_time_ms;
                if outcome.stats.timed_out {
                    ep.recorder.dispatch_timed_out += 1;
                    ::metrics::counter!("star_bridge_dispatch_timed_out_total").increment(1);
                }
                apply_plans(ep, traci, now_s, &vehicles, outcome)?;
            }
            // A bad request is the bridge's bug (and a bad reply the service's): stop rather
            // than run on with wrong state.
            Err(source @ (ServiceError::Rejected { .. } | ServiceError::BadReply { .. })) => {
                return Err(LoopError::Dispatch { now_s, source });
            }
            Err(e @ ServiceError::Failed { .. }) => {
                ep.recorder.dispatch_failures += 1;
                ::metrics::counter!("star_bridge_dispatch_failures_total").increment(1);
                tracing::warn!(now_s, error = %e, "dispatch failed; plans unchanged this step");
            }
        }
    }
    ep.recorder.timing.dispatch_s += t.elapsed().as_secs_f64();
    Ok(dispatch_ms)
}

/// Step 2's reads: per-edge counts turned into h_t, and where each vehicle is.
struct TrafficReads {
    h_t: d::RegionVolumes,
    positions: Vec<Option<d::Position>>,
}

/// One decision step: the module doc's numbered steps, one call each.
pub(super) async fn decision_step(
    ep: &mut Episode<'_>,
    traci: &mut TraciClient,
    clients: &mut impl FleetServices,
    sinks: &Sinks,
    step: u64,
    now_s: f64,
) -> Result<(), LoopError> {
    // 2. Live edge times and vehicle counts, one round trip each.
    let t = Instant::now();
    let counts = ep.edge_values(traci, ids::LAST_STEP_VEHICLE_NUMBER)?;
    let live = ep.live_travel_times(traci)?;
    let reads = TrafficReads {
        h_t: ep.region_volumes(step, now_s, &counts),
        positions: ep.fleet_positions(traci)?,
    };
    ep.recorder.timing.traci_reads_s += t.elapsed().as_secs_f64();
    // 1 and 3: expiry and dispatch.
    let version = format!("{}-{step}", ep.run);
    let dispatch_ms =
        dispatch_phase(ep, traci, clients, now_s, &reads.positions, live, version).await?;
    // ĥ_t, the input of step 4.
    let forecast = forecast(ep, clients, &reads.h_t, step).await?;
    // 4. Rebalance vehicles unmatched and idle longer than N.
    let decided = rebalance(ep, traci, clients, &reads, forecast.as_ref(), step, now_s).await?;
    // 5. Reward, transition, records.
    record(
        ep,
        sinks,
        reads,
        forecast,
        decided,
        dispatch_ms,
        step,
        now_s,
    )
    .await
}

/// ĥ_t: the forecaster sees h_t, then predicts the next step from its window (None without
/// a forecaster).
async fn forecast(
    ep: &mut Episode<'_>,
    clients: &mut impl FleetServices,
    h_t: &d::RegionVolumes,
    step: u64,
) -> Result<Option<d::RegionVolumes>, LoopError> {
    if !clients.forecasts() {
        return Ok(None);
    }
    let t = Instant::now();
    let observation = d::VolumeObservation {
        run: ep.run.clone(),
        observed: h_t.clone(),
    };
    let query = d::PredictQuery {
        run: ep.run.clone(),
        history: Vec::new(),
        horizon_steps: Some(1),
    };
    let answered = match clients.observe_volumes(observation).await {
        Ok(()) => clients.predict(query).await,
        Err(e) => Err(e),
    };
    let forecast = match answered {
        Ok(forecast) => {
            ep.last_forecast.clone_from(&forecast);
            forecast
        }
        // A lost forecaster is not a reason to stop the fleet: the last forecast stands in.
        Err(e @ ServiceError::Failed { .. }) => {
            ep.recorder.forecast_fallbacks += 1;
            ::metrics::counter!("star_bridge_forecast_fallbacks_total").increment(1);
            tracing::warn!(step, error = %e, "forecast failed; the last forecast stands in");
            ep.last_forecast.clone()
        }
        Err(source) => return Err(LoopError::Service { step, source }),
    };
    ep.recorder.timing.forecast_s += t.elapsed().as_secs_f64();
    Ok(forecast)
}

/// What step 4 decided: the agents' observations and actions (the state and action of the
/// transition step 5 logs).
struct Decided {
    observations: Vec<d::Observation>,
    actions: Vec<d::AgentAction>,
    /// Under a reach mask, the regions each observed vehicle could be sent to.
    allowed_regions: Vec<Vec<u32>>,
}

/// Step 4: the vehicles due for rebalancing are offered to the policy, and each decision is
/// carried out (a move to its target edge, or staying).
async fn rebalance(
    ep: &mut Episode<'_>,
    traci: &mut TraciClient,
    clients: &mut impl FleetServices,
    reads: &TrafficReads,
    forecast: Option<&d::RegionVolumes>,
    step: u64,
    now_s: f64,
) -> Result<Decided, LoopError> {
    let cfg = ep.cfg;
    let positions = &reads.positions;
    let h_t = &reads.h_t;
    let t = Instant::now();
    let still_open: Vec<d::Request> = ep
        .active()
        .filter(|p| p.vehicle.is_none())
        .map(|p| p.request.clone())
        .collect();
    let open_refs: Vec<&d::Request> = still_open.iter().collect();
    let idle: Vec<usize> = (0..ep.fleet.taxis.len())
        .filter(|v| {
            let taxi = &ep.fleet.taxis[*v];
            positions[*v].is_some()
                && taxi.due_for_rebalancing(
                    now_s,
                    cfg.params.rebalance_idle_threshold_s,
                    ep.ledger.open_version,
                )
        })
        .collect();
    let observations: Vec<d::Observation> = {
        let open = ep.network.frame.prepare(&open_refs);
        idle.iter()
            .map(|v| ep.observation(now_s, *v, positions[*v].as_ref().expect("located"), &open))
            .collect()
    };
    let history_from = ep
        .recorder
        .volumes
        .len()
        .saturating_sub(cfg.params.history_steps as usize);
    let mut recent: Vec<d::RegionVolumes> = ep.recorder.volumes[history_from..].to_vec();
    recent.push(h_t.clone());
    if recent.len() > cfg.params.history_steps as usize {
        recent.remove(0);
    }
    let mut actions = Vec::new();
    let plan = match (cfg.policy.rebalance_name(), cfg.policy, idle.is_empty()) {
        (Some(policy), _, false) => {
            let query = d::RebalanceQuery {
                run: ep.run.clone(),
                now_s,
                policy: Some(policy.to_owned()),
                vehicles: idle
                    .iter()
                    .map(|v| d::IdleVehicle {
                        vehicle: ep.fleet.taxis[*v].id.clone(),
                        position: positions[*v].clone().expect("located"),
                        idle_time_s: ep.fleet.taxis[*v].idle_time_s(now_s),
                        onboard_count: 0,
                    })
                    .collect(),
                open_requests: still_open.clone(),
                observations: observations.clone(),
                forecast: forecast.cloned(),
                explain: cfg.explain,
                seed: cfg.seed.wrapping_mul(1_000_003).wrapping_add(step),
                recent_volumes: recent,
                observation_params: Some(ObservationParams::from(&cfg.params)),
            };
            let plan = match clients.rebalance(query).await {
                Ok(plan) => plan,
                // A lost policy leaves the fleet where it is (policy `none`) for this step; the
                // channel reconnects for the next.
                Err(e @ ServiceError::Failed { .. }) => {
                    ep.recorder.rebalance_fallbacks += 1;
                    ::metrics::counter!("star_bridge_rebalance_fallbacks_total").increment(1);
                    tracing::warn!(step, error = %e, "rebalance failed; no vehicle moves this step");
                    d::RebalancePlan {
                        decisions: Vec::new(),
                        policy: "none (fallback)".into(),
                        model_version: String::new(),
                    }
                }
                Err(source) => return Err(LoopError::Service { step, source }),
            };
            Some(plan)
        }
        (None, d::PolicyChoice::Oracle { priced }, false) => {
            Some(oracle_plan(ep, positions, &idle, now_s, priced))
        }
        _ => None,
    };
    if let Some(plan) = plan {
        let state_forecast = forecast.map_or(&h_t.volumes, |f| &f.volumes);
        record_attention(ep, &plan, positions, state_forecast, &still_open, step);
        let mut decided = Vec::new();
        for decision in &plan.decisions {
            let Some(&v) = ep.fleet.taxi_index.get(decision.vehicle.as_str()) else {
                continue;
            };
            actions.push(d::AgentAction {
                vehicle: decision.vehicle.clone(),
                region: decision.target_region,
            });
            decided.push((
                decision.vehicle.clone(),
                decision.target_region,
                decision.target_edge.clone(),
            ));
            ep.fleet.taxis[v].decided_at_version = Some(ep.ledger.open_version);
            if positions[v]
                .as_ref()
                .is_some_and(|p| p.edge == decision.target_edge)
            {
                // Staying: the decision has taken effect.
                ep.fleet.taxis[v].rebalanced_at_s = Some(now_s);
                continue;
            }
            // The policy spreads one call's vehicles; vehicles sent earlier count here too,
            // so no target edge holds more than the cap (else the next free target of the
            // region, else the vehicle stays).
            let Some(target) = ep.free_target(v, decision.target_edge.as_str()) else {
                ep.fleet.taxis[v].rebalanced_at_s = Some(now_s);
                continue;
            };
            send_to(ep, traci, v, &target)?;
        }
        if plan.model_version != ep.policy_model_version {
            tracing::info!(run = %ep.run, policy = %plan.policy, model_version = %plan.model_version, "the policy answers with a new model version");
            ep.policy_model_version.clone_from(&plan.model_version);
        }
        ep.emit(
            now_s,
            d::EventPayload::RebalanceDecided {
                policy: plan.policy,
                model_version: plan.model_version,
                decisions: decided,
            },
        );
    }
    ep.recorder.timing.rebalance_s += t.elapsed().as_secs_f64();
    let allowed_regions = match &ep.reach_masker {
        Some(masker) if cfg.policy.rebalance_name().is_some() => {
            allowed_regions(ep, masker, positions, &idle)
        }
        _ => Vec::new(),
    };
    Ok(Decided {
        observations,
        actions,
        allowed_regions,
    })
}

/// The regions each of the `idle` vehicles may be sent to under the reach mask, as the policy
/// computes them from the same positions (a vehicle the policy could not locate either is
/// logged with every region allowed; its call failed and it stayed).
fn allowed_regions(
    ep: &Episode<'_>,
    masker: &star_features::ReachMasker,
    positions: &[Option<d::Position>],
    idle: &[usize],
) -> Vec<Vec<u32>> {
    let net = &ep.inputs.net;
    let regions = &ep.inputs.regions;
    let here: Vec<Option<(EdgeIdx, RegionId)>> = idle
        .iter()
        .map(|v| {
            let p = positions[*v].as_ref()?;
            let edge = net.locate(p.edge.as_str(), p.offset_m).ok()?;
            Some((edge, regions.of_edge(edge)?))
        })
        .collect();
    let located: Vec<(EdgeIdx, RegionId)> = here.iter().flatten().copied().collect();
    let mut rows = masker.allowed_ids(&located).into_iter();
    let every_region: Vec<u32> = (0..regions.count() as u32).collect();
    here.iter()
        .map(|h| match h {
            Some(_) => rows.next().unwrap_or_else(|| every_region.clone()),
            None => every_region.clone(),
        })
        .collect()
}

/// The oracle's moves as a plan: each moved vehicle's target is the pickup edge it goes to.
fn oracle_plan(
    ep: &Episode<'_>,
    positions: &[Option<d::Position>],
    due: &[usize],
    now_s: f64,
    priced: bool,
) -> d::RebalancePlan {
    let net = &ep.inputs.net;
    let idle: Vec<super::oracle::IdleVehicle> = ep
        .fleet
        .taxis
        .iter()
        .enumerate()
        .filter(|(_, t)| t.subscribed && t.idle_since_s.is_some() && t.stops.is_empty())
        .filter_map(|(v, _)| {
            let at = net.edge_idx(positions[v].as_ref()?.edge.as_str()).ok()?;
            Some(super::oracle::IdleVehicle {
                vehicle: v,
                at,
                movable: due.contains(&v),
            })
        })
        .collect();
    // Priced: the vehicles serving now count where their plan ends, when it ends; an extra
    // passenger must cost less than the run's passengers so far did (no moves before the
    // first pickup: nothing to compare with).
    let freeing: Vec<super::oracle::FreeingVehicle> = if priced {
        ep.fleet
            .taxis
            .iter()
            .filter(|t| t.subscribed)
            .filter_map(|t| {
                let last = t.stops.last()?;
                Some(super::oracle::FreeingVehicle {
                    at: net.edge_idx(last.position.edge.as_str()).ok()?,
                    free_at_s: last.planned_arrival_s?,
                })
            })
            .collect()
    } else {
        Vec::new()
    };
    let pricing = priced.then(|| super::oracle::Pricing {
        freeing: &freeing,
        budget: super::oracle::Co2Budget {
            max_marginal_g: if ep.ledger.served_count == 0 {
                0.0
            } else {
                ep.fleet_co2_g() / ep.ledger.served_count as f64
            },
        },
    });
    let step_s = ep.cfg.params.step_s;
    let moves = super::oracle::moves(
        now_s,
        super::oracle::HORIZON_STEPS * step_s,
        ep.cfg.params.limits.max_wait_s,
        &ep.cfg.upcoming_requests,
        &idle,
        &ep.network.free_flow,
        pricing,
    );
    d::RebalancePlan {
        decisions: moves
            .into_iter()
            .filter_map(|(v, pickup)| {
                Some(d::RebalanceDecision {
                    vehicle: ep.fleet.taxis[v].id.clone(),
                    target_region: ep.inputs.regions.of_edge(pickup)?.0,
                    target_edge: d::EdgeId(net.edge(pickup).id.clone()),
                    q_values: Vec::new(),
                    attention_weight: None,
                })
            })
            .collect(),
        policy: ep.cfg.policy.name().into(),
        model_version: String::new(),
    }
}

/// With `--explain`: each explained decision's attention weight beside its vehicle's regional
/// congestion (relative to the mean) and distance to the nearest open request.
fn record_attention(
    ep: &mut Episode<'_>,
    plan: &d::RebalancePlan,
    positions: &[Option<d::Position>],
    state_forecast: &[f64],
    still_open: &[d::Request],
    step: u64,
) {
    let mean_forecast = state_forecast.iter().sum::<f64>() / state_forecast.len().max(1) as f64;
    for decision in &plan.decisions {
        let (Some(alpha), Some(&v)) = (
            decision.attention_weight,
            ep.fleet.taxi_index.get(decision.vehicle.as_str()),
        ) else {
            continue;
        };
        let Some(position) = positions[v].as_ref() else {
            continue;
        };
        let here = ep.network.frame.point_of(position);
        let region = ep
            .inputs
            .net
            .edge_idx(position.edge.as_str())
            .ok()
            .and_then(|e| ep.inputs.regions.of_edge(e));
        let congestion = region.map_or(f64::NAN, |r| {
            state_forecast[r.0 as usize] / (mean_forecast + 1e-9)
        });
        let nearest = still_open
            .iter()
            .map(|r| {
                let p = ep.network.frame.point_of(&r.pickup);
                (p.x - here.x).hypot(p.y - here.y)
            })
            .min_by(f64::total_cmp);
        ep.recorder.attention.push(AttentionRecord {
            step,
            vehicle: decision.vehicle.as_str().to_owned(),
            relative_weight: f64::from(alpha) * plan.decisions.len() as f64,
            agents: plan.decisions.len(),
            relative_congestion: congestion,
            nearest_request_m: nearest,
        });
    }
}

/// Step 5: r_t, the transition (s_{t-1}, a_{t-1}, r_t, s_t) and h_t to the store, the step's
/// events to the bus, and the step's record and health counters.
#[allow(clippy::too_many_arguments)]
async fn record(
    ep: &mut Episode<'_>,
    sinks: &Sinks,
    reads: TrafficReads,
    forecast: Option<d::RegionVolumes>,
    decided: Decided,
    dispatch_ms: f64,
    step: u64,
    now_s: f64,
) -> Result<(), LoopError> {
    let TrafficReads { h_t, positions } = reads;
    let Decided {
        observations,
        actions,
        allowed_regions,
    } = decided;
    let t = Instant::now();
    let (vehicle_rewards, step_co2_kg) = ep.vehicle_rewards(now_s);
    let reward = ep.reward(&vehicle_rewards, step_co2_kg);
    let step_forecast = forecast.map_or_else(|| h_t.volumes.clone(), |f| f.volumes);
    let state = d::GlobalState {
        fleet_per_km: ep.fleet_per_km(),
        forecast: step_forecast.clone(),
        observations,
        allowed_regions,
    };
    if let Some((previous_state, previous_actions)) = ep.recorder.previous.take() {
        ep.recorder
            .outbox
            .push(Write::Transition(Box::new(d::Transition {
                run: ep.run.clone(),
                step,
                state: previous_state,
                actions: previous_actions,
                reward,
                vehicle_rewards,
                next_state: state.clone(),
            })));
    }
    let rebalanced = actions.len();
    ep.recorder.previous = Some((state, actions));
    ep.recorder
        .outbox
        .push(Write::Volumes(ep.run.clone(), h_t.clone()));
    ep.emit(now_s, d::EventPayload::RegionVolumes(h_t.clone()));
    for (v, position) in positions.iter().enumerate() {
        if let Some(position) = position.clone() {
            let onboard_count = ep
                .active()
                .filter(|p| p.vehicle == Some(v) && p.pickup_s.is_some())
                .count() as u32;
            let taxi = &ep.fleet.taxis[v];
            let payload = d::EventPayload::VehicleState {
                vehicle: taxi.id.clone(),
                position,
                speed_mps: taxi.speed_mps,
                onboard_count,
                idle_time_s: taxi.idle_time_s(now_s),
                co2_g: taxi.co2_g,
                distance_m: taxi.distance_m,
                duty: taxi.duty(),
                planned_stops: taxi.stops.iter().map(|s| s.position.clone()).collect(),
            };
            ep.emit(now_s, payload);
        }
    }
    let (distinct_edges, max_vehicles_per_edge) = ep.occupancy();
    ep.recorder
        .mechanics
        .distinct_edges_per_step
        .push(distinct_edges);
    ep.recorder.mechanics.max_vehicles_per_target_edge = ep
        .recorder
        .mechanics
        .max_vehicles_per_target_edge
        .max(max_vehicles_per_edge);
    let served = ep.ledger.served_count;
    let record = StepRecord {
        step,
        time_s: now_s,
        requests_received: ep.ledger.received,
        requests_served: served,
        requests_rejected: ep.ledger.rejected,
        open_requests: ep.active().filter(|p| p.vehicle.is_none()).count() as u64,
        idle_vehicles: ep
            .fleet
            .taxis
            .iter()
            .filter(|t| t.subscribed && t.stops.is_empty())
            .count() as u64,
        rebalanced: rebalanced as u64,
        fleet_co2_kg: ep.fleet_co2_g() / 1000.0,
        reward: reward.total,
        dispatch_ms,
        distinct_edges: distinct_edges as u64,
        max_vehicles_per_edge: max_vehicles_per_edge as u64,
        rebalancing_moves: ep.recorder.mechanics.rebalancing_moves,
        occupied_co2_kg: ep.recorder.mechanics.occupied_co2_g / 1000.0,
        to_pickup_co2_kg: ep.recorder.mechanics.to_pickup_co2_g / 1000.0,
        rebalancing_co2_kg: ep.recorder.mechanics.rebalancing_co2_g / 1000.0,
        idle_co2_kg: ep.recorder.mechanics.idle_co2_g / 1000.0,
        fleet_distance_km: ep.fleet.taxis.iter().map(|t| t.distance_m).sum::<f64>() / 1000.0,
        idle_km: ep.recorder.mechanics.idle_distance_m / 1000.0,
        mean_wait_s: crate::metrics::mean(ep.ledger.served.iter().map(|(_, t)| t.wait_s)),
        mean_delay_s: crate::metrics::mean(
            ep.ledger
                .served
                .iter()
                .filter_map(|(_, t)| Some(t.ride_s? - t.direct_s)),
        ),
        forecast: step_forecast,
        system_co2_per_request_kg: None,
        co2_per_passenger_km_kg: None,
    };
    let record = with_operator_figures(ep, record);
    // The step's last event: consumers (the dashboard) close the step on it.
    ep.emit(now_s, d::EventPayload::StepCompleted(record.clone()));
    let events = std::mem::take(&mut ep.recorder.events);
    for event in &events {
        ep.recorder
            .outbox
            .push(Write::Event(Box::new(event.clone())));
    }
    ep.recorder
        .outbox
        .push(Write::StepEvents(ep.run.clone(), step, events));
    ep.recorder.outbox.flush(sinks).await?;
    ep.recorder.volumes.push(h_t);
    ep.recorder.steps.push(record);
    ep.recorder.timing.records_s += t.elapsed().as_secs_f64();
    Ok(())
}

/// `record` with the operator's CO2 figures so far: the requests rejected so far count as
/// unserved (those still open as neither), at the run's occupied CO2 per km so far.
fn with_operator_figures(ep: &Episode<'_>, mut record: StepRecord) -> StepRecord {
    let km = |m: f64| m / 1000.0;
    let occupied_km = km(ep.recorder.mechanics.occupied_distance_m);
    let (mut rejected_km, mut served_km) = (0.0, 0.0);
    for p in ep.ledger.passengers.values() {
        match (p.pickup_s, p.finished) {
            (Some(_), _) => served_km += km(p.direct_m),
            (None, true) => rejected_km += km(p.direct_m),
            (None, false) => {}
        }
    }
    let rate = (occupied_km > 0.0).then(|| ep.recorder.mechanics.occupied_co2_g / occupied_km);
    record.system_co2_per_request_kg = match rate {
        _ if record.requests_received == 0 => None,
        Some(rate) => Some(
            (record.fleet_co2_kg + crate::metrics::unserved_trips_co2_kg(rejected_km, rate))
                / record.requests_received as f64,
        ),
        None if rejected_km == 0.0 => Some(record.fleet_co2_kg / record.requests_received as f64),
        None => None,
    };
    record.co2_per_passenger_km_kg = (served_km > 0.0).then(|| record.fleet_co2_kg / served_km);
    record
}
