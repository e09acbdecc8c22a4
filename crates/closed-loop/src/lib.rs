//! The decision loop of Algorithm 1 on a running SUMO, with the paper's metrics.
//!
//! The loop knows the services only through the domain-typed port [`FleetServices`] (its gRPC
//! implementation is [`ServiceClients`]): it depends on no dispatcher or policy crate, so the
//! services it drives can be in-process, on another host, or a test's double. The harness
//! that builds its inputs and starts the services is `star-sumo-bridge`.
//!
//! SUMO advances one second at a time. Every second the bridge reads the fleet by
//! subscription (never polling background vehicles) and the open taxi reservations, so pickup
//! and drop-off times are measured to the second. Every Δt it:
//!
//! 1. rejects requests still unassigned after W (and removes their persons from SUMO);
//! 2. reads live edge travel times and per-edge vehicle counts in one round trip each, and
//!    aggregates the background counts (the fleet's own moving vehicles taken out) per
//!    region, per km of the region's road (h_t);
//! 3. calls `Dispatch` and applies every changed plan with `dispatchTaxi`;
//! 4. calls `Rebalance` for vehicles unmatched and idle longer than N, and sends each one to its
//!    target edge (`changeTarget` + a parking stop), or leaves it where it is when the policy
//!    keeps it in its region;
//! 5. computes the reward r_t (Eq. 14–16), logs (s_{t-1}, a_{t-1}, r_t, s_t) and h_t to the
//!    store, and publishes events — through the `outbox`, which holds them back (bounded)
//!    while Postgres or Redis is away and delivers them when it returns.
//!
//! Between decision steps the dispatcher also runs every `dispatch_interval_s` (steps 1–3
//! only), so a request waits at most that long before it is first planned.
//!
//! **When a vehicle is offered to the policy.** Unmatched, with no stops, not on a
//! rebalancing trip, idle at least N since it last became idle and at least N since its last
//! rebalancing decision took effect (it reached the target, or it was told to stay), and only
//! if the open requests changed since that decision (one arrived, was assigned or was lost):
//! a vehicle that has just arrived is not sent on again unless something changed.
//!
//! All per-episode state lives in [`Episode`], built fresh for each run.
//!
//! Code map, along the data flow: `run` (what a run is given and returns), `clients` (the gRPC
//! services, with trace propagation), `episode` (taxis, passengers, the reads and counters of
//! one run), `outbox` (store and bus writes, held through outages), `step` (a dispatch phase, and a decision step as the numbered steps above),
//! `reward` (Eq. 14–16 as pure functions), `actuation` (plans and targets into SUMO); this
//! module's [`run_episode`] steps SUMO and calls them. [`metrics`] turns what a run measured
//! into the paper's metrics and the operator's.
mod actuation;
mod clients;
mod cruising;
mod episode;
mod ledger;
pub mod metrics;
pub mod oracle;
mod outbox;
mod parking;
mod reward;
mod run;
mod step;
mod taxi;

pub use clients::{DISPATCH_SLACK, FleetServices, RPC_DEADLINE, ServiceClients, ServiceError};
pub use reward::RewardChoice;
pub use run::*;

use crate::metrics::{Measurements, Metrics, ServedTrip};
use episode::*;
use star_domain as d;
use star_storage::RunInfo;
use star_traci::TraciClient;
use star_traci::sumo::SumoInstall;
use std::collections::HashSet;
use std::time::Instant;
use step::{decision_step, dispatch_phase};
use taxi::Taxi;
use tracing::Instrument as _;

/// Runs one episode on SUMO and returns its metrics. `progress` (if any) is advanced in
/// simulated seconds.
pub async fn run_episode(
    sumo: &SumoInstall,
    inputs: &SimulationInputs,
    cfg: &LoopConfig,
    clients: &mut impl FleetServices,
    sinks: &Sinks,
    run: d::RunId,
    progress: Option<&indicatif::ProgressBar>,
) -> Result<RunReport, LoopError> {
    if cfg.end_s <= cfg.begin_s {
        return Err(LoopError::Config("the run must end after it begins".into()));
    }
    if cfg.params.step_s < 1.0 {
        return Err(LoopError::Config(
            "the decision step must be at least one second".into(),
        ));
    }
    let interval_s = cfg.params.dispatch_interval_s;
    if !(1.0..=cfg.params.step_s).contains(&interval_s) {
        return Err(LoopError::Config(format!(
            "the dispatch interval must be between 1 s and the decision step ({} s), got {interval_s}",
            cfg.params.step_s
        )));
    }
    let started = Instant::now();
    sinks
        .store
        .create_run(&RunInfo {
            run: run.clone(),
            scenario: inputs.scenario_name.clone(),
            policy: cfg.policy.name().to_owned(),
            seed: cfg.seed,
            parameters: serde_json::to_value(&cfg.params).expect("plain data"),
        })
        .await?;
    let mut args = vec![
        "--net-file".to_owned(),
        inputs.net_file.display().to_string(),
        "--route-files".to_owned(),
        inputs
            .route_files
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(","),
        "--begin".to_owned(),
        format!("{}", cfg.begin_s),
        "--end".to_owned(),
        format!("{}", cfg.end_s),
        "--step-length".to_owned(),
        format!("{SUMO_STEP_S}"),
        "--seed".to_owned(),
        (cfg.seed % (i32::MAX as u64)).to_string(),
    ];
    args.extend(
        [
            "--device.taxi.dispatch-algorithm",
            "traci",
            "--device.taxi.idle-algorithm",
            "stop",
            "--ignore-route-errors",
            "true",
            "--no-warnings",
            "true",
            "--duration-log.disable",
            "true",
        ]
        .map(str::to_owned),
    );
    let mut traci = TraciClient::launch(sumo, &args)?;
    let mut episode = Episode::new(inputs, cfg, run.clone());
    episode.emit(
        cfg.begin_s,
        d::EventPayload::RunStarted(d::RunStarted {
            network_file: inputs.net_file.display().to_string(),
            policy: cfg.policy.name().to_owned(),
            fleet_size: inputs.fleet.len() as u32,
            seed: cfg.seed,
            idle_mode: cfg.idle.name().to_owned(),
            begin_s: cfg.begin_s,
            end_s: cfg.end_s,
            max_wait_s: cfg.params.limits.max_wait_s,
            region_centroids: inputs
                .regions
                .iter()
                .map(|r| {
                    let c = inputs.regions.centroid(r);
                    (c.x, c.y)
                })
                .collect(),
        }),
    );
    let mut pending: HashSet<String> = inputs.fleet.iter().cloned().collect();
    let step_s = cfg.params.step_s.round() as u64;
    let dispatch_every = interval_s.round() as u64;
    let total = (cfg.end_s - cfg.begin_s).floor() as u64;
    let mut step_index = 0u64;
    for second in 1..=total {
        let now_s = cfg.begin_s + second as f64 * SUMO_STEP_S;
        let t = Instant::now();
        let results = traci.step(now_s)?;
        let sumo_step = t.elapsed().as_secs_f64();
        episode.recorder.timing.sumo_step_s += sumo_step;
        ::metrics::histogram!("star_bridge_sumo_step_seconds").record(sumo_step);
        ::metrics::counter!("star_bridge_simulated_seconds_total").increment(1);
        let t = Instant::now();
        let mut reported = vec![false; episode.fleet.taxis.len()];
        for r in &results {
            if let Some(&v) = episode.fleet.taxi_index.get(&r.object) {
                episode.read_taxi(v, r);
                reported[v] = true;
                episode.book_idle_standing(v);
                let taxi = &mut episode.fleet.taxis[v];
                if !taxi.is_parked() && taxi.speed_mps < 0.1 {
                    taxi.standstill_s += SUMO_STEP_S;
                    if taxi.standstill_s > STANDSTILL_GRACE_S {
                        episode.recorder.mechanics.stuck_vehicle_s += SUMO_STEP_S;
                    }
                } else {
                    taxi.standstill_s = 0.0;
                }
            }
        }
        for id in traci.teleporting()? {
            if episode.fleet.taxi_index.contains_key(&id) {
                tracing::warn!(vehicle = %id, now_s, "fleet vehicle teleported");
                episode.recorder.mechanics.teleports += 1;
            }
        }
        // SUMO stops reporting a vehicle that left the simulation (arrived or teleported out).
        for (taxi, seen) in episode.fleet.taxis.iter_mut().zip(reported) {
            if taxi.subscribed && !seen {
                tracing::warn!(vehicle = %taxi.id, now_s, "fleet vehicle left the simulation");
                taxi.subscribed = false;
            }
        }
        if !pending.is_empty() {
            for id in traci.departed()? {
                if pending.remove(&id) {
                    let first = traci.subscribe_vehicle(&id, &FLEET_VARIABLES)?;
                    let v = episode.fleet.taxi_index[&id];
                    episode.read_taxi(v, &first);
                    episode.fleet.taxis[v].subscribed = true;
                }
            }
        }
        for taxi in &mut episode.fleet.taxis {
            if taxi
                .rebalancing_to
                .as_deref()
                .is_some_and(|e| e == taxi.road)
                && taxi.is_parked()
            {
                taxi.rebalancing_to = None;
                taxi.rebalanced_at_s = Some(now_s);
            }
        }
        actuation::move_idle(&mut episode, &mut traci)?;
        let reservations = traci.taxi_reservations(false)?;
        episode.track(&mut traci, now_s, reservations)?;
        episode.recorder.timing.traci_reads_s += t.elapsed().as_secs_f64();
        if second % step_s != 0 && second % dispatch_every == 0 {
            let t = Instant::now();
            let live = episode.live_travel_times(&mut traci)?;
            let positions = episode.fleet_positions(&mut traci)?;
            episode.recorder.timing.traci_reads_s += t.elapsed().as_secs_f64();
            let version = format!("{}-t{second}", episode.run);
            // One trace per phase: its Dispatch call carries this span's context.
            let span = tracing::info_span!("dispatch_phase", run = %episode.run, time_s = now_s);
            dispatch_phase(
                &mut episode,
                &mut traci,
                clients,
                now_s,
                &positions,
                live,
                version,
            )
            .instrument(span)
            .await?;
        }
        if second % step_s == 0 {
            step_index += 1;
            // One trace per decision step: bridge → Dispatch, bridge → Rebalance → Predict.
            let span = tracing::info_span!("decision_step", run = %episode.run, step = step_index, time_s = now_s);
            decision_step(&mut episode, &mut traci, clients, sinks, step_index, now_s)
                .instrument(span)
                .await?;
            ::metrics::counter!("star_bridge_decision_steps_total").increment(1);
            if let Some(bar) = progress {
                let served = episode.ledger.served_count;
                let rate = d::service_rate(served, episode.ledger.received).unwrap_or(0.0);
                bar.set_message(format!(
                    "served {served}/{} ({rate:.3})",
                    episode.ledger.received
                ));
            }
        }
        if let Some(bar) = progress {
            bar.set_position(second);
        }
    }
    // Events since the last decision step, then what an outage held back, go out now (or
    // the run says what could not be delivered).
    for event in std::mem::take(&mut episode.recorder.events) {
        episode
            .recorder
            .outbox
            .push(outbox::Write::Event(Box::new(event)));
    }
    episode.recorder.outbox.drain(sinks).await?;
    sinks.store.mark_completed(&episode.run).await?;
    // Passengers on board when the run ends were served (picked up within W), not delivered.
    let mut served: Vec<(String, ServedTrip)> = std::mem::take(&mut episode.ledger.served);
    for (id, p) in &episode.ledger.passengers {
        if let (Some(pickup_s), false) = (p.pickup_s, p.finished) {
            let wait_s = pickup_s - p.request.request_time_s;
            served.push((
                id.clone(),
                ServedTrip {
                    wait_s,
                    planned_wait_s: p.planned_wait_s,
                    ride_s: None,
                    direct_s: p.direct_s,
                    direct_free_flow_s: p.direct_free_flow_s,
                    direct_m: Some(p.direct_m),
                },
            ));
        }
    }
    episode.recorder.mechanics.pooled_passengers = episode
        .ledger
        .passengers
        .values()
        .filter(|p| p.pickup_s.is_some() && p.pooled)
        .count() as u64;
    episode.recorder.mechanics.parking =
        episode.fleet.parking.as_ref().map(parking::Parking::usage);
    let measurements = Measurements {
        requests_received: episode.ledger.received,
        requests_rejected: episode.ledger.rejected,
        served: served.iter().map(|(_, t)| *t).collect(),
        fleet_co2_g: episode.fleet_co2_g(),
        fleet_distance_m: episode.fleet.taxis.iter().map(|t| t.distance_m).collect(),
        mechanics: std::mem::take(&mut episode.recorder.mechanics),
        max_wait_s: cfg.params.limits.max_wait_s,
        unserved_direct_m: Some(
            episode
                .ledger
                .passengers
                .values()
                .filter(|p| p.pickup_s.is_none())
                .map(|p| p.direct_m)
                .collect(),
        ),
    };
    let peak_rss_mib = PeakRss {
        loop_mib: star_traci::peak_rss_mib(std::process::id()),
        sumo_mib: traci.sumo_peak_rss_mib(),
    };
    let _ = traci.close();
    episode.recorder.timing.total_s = started.elapsed().as_secs_f64();
    Ok(RunReport {
        run: run.0,
        scenario: inputs.scenario_name.clone(),
        network: inputs.net.fingerprint(),
        regions: inputs.regions.fingerprint(&inputs.net),
        policy: cfg.policy.name().to_owned(),
        seed: cfg.seed,
        begin_s: cfg.begin_s,
        end_s: cfg.end_s,
        metrics: Metrics::compute(&measurements),
        timing: episode.recorder.timing.clone(),
        peak_rss_mib,
        dispatch_failures: episode.recorder.dispatch_failures,
        dispatch_timed_out: episode.recorder.dispatch_timed_out,
        rebalance_fallbacks: episode.recorder.rebalance_fallbacks,
        forecast_fallbacks: episode.recorder.forecast_fallbacks,
        reach_mask_s: None,
        reach_mask_stays: false,
        move_guard: None,
        training_envelope: None,
        fleet_start: Default::default(),
        idle_mode: cfg.idle,
        held_back_writes_max: episode.recorder.outbox.max_pending as u64,
        failed_write_attempts: episode.recorder.outbox.failed_attempts,
        rejected_still_in_sumo: episode.ledger.rejected_still_in_sumo.len() as u64,
        steps: std::mem::take(&mut episode.recorder.steps),
        attention: std::mem::take(&mut episode.recorder.attention),
        trips: served,
    })
}
