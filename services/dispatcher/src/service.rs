//! The `Dispatcher` gRPC service: validation at the edge, the solve on a blocking thread,
//! travel-time tables cached per snapshot.
use crate::model::Travel;
use crate::resolve::{live_times, resolve};
use crate::schedule::Kind;
use crate::solve::{Cutoff, Solution, SolverConfig, solve};
use star_domain as d;
use star_proto::{IntoStatus, pb};
use star_roadnet::{EdgeWeights, LazyTravelTimes, QueryError, RoadNetwork, TravelTimeOracle};
use star_runtime::CallLimits;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use tonic::{Request, Response, Status};

/// Fully qualified service name, for health reporting.
pub const SERVICE_NAME: &str = "star.v1.Dispatcher";

/// Why a dispatch was refused or failed; mapped to a gRPC status in one place (below).
#[derive(Debug, thiserror::Error)]
pub enum DispatchError {
    /// The problem does not fit the network or breaks a rule of the wire contract.
    #[error(transparent)]
    Invalid(#[from] d::ValidationError),
    /// The live travel times could not be applied to the network.
    #[error("edge_travel_times: {0}")]
    TravelTimes(#[from] QueryError),
    /// The caller went away (deadline passed, client gone, server draining) before the solve.
    #[error("dispatch cancelled: the call ended before the solve")]
    Cancelled,
    /// The solve itself failed (a bug: logged, not echoed).
    #[error("dispatch task failed: {0}")]
    Internal(String),
}

impl From<DispatchError> for Status {
    fn from(e: DispatchError) -> Self {
        match e {
            DispatchError::Invalid(e) => e.into_status(),
            DispatchError::TravelTimes(_) => Status::invalid_argument(e.to_string()),
            DispatchError::Cancelled => Status::cancelled(e.to_string()),
            DispatchError::Internal(message) => {
                tracing::error!(error = %message, "dispatch failed");
                Status::internal("internal error")
            }
        }
    }
}

#[derive(Debug)]
pub struct Dispatcher {
    net: Arc<RoadNetwork>,
    free_flow: Arc<LazyTravelTimes>,
    /// The last live-time snapshot, keyed by the caller's version label.
    live: Mutex<Option<(String, Arc<LazyTravelTimes>)>>,
    config: SolverConfig,
    default_budget: Duration,
}

impl Dispatcher {
    pub fn new(net: Arc<RoadNetwork>, config: SolverConfig, default_budget: Duration) -> Self {
        let free_flow = Arc::new(LazyTravelTimes::new(Arc::clone(&net), net.free_flow()));
        Self {
            net,
            free_flow,
            live: Mutex::new(None),
            config,
            default_budget,
        }
    }

    pub fn network(&self) -> &Arc<RoadNetwork> {
        &self.net
    }

    fn oracle_for(
        &self,
        problem: &d::DispatchProblem,
    ) -> Result<Arc<LazyTravelTimes>, DispatchError> {
        if problem.edge_travel_times.is_empty() {
            return Ok(Arc::clone(&self.free_flow));
        }
        let times = live_times(problem, &self.net)?;
        let mut cache = self
            .live
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if let (Some(version), Some((cached, oracle))) =
            (&problem.travel_time_version, cache.as_ref())
            && version == cached
        {
            return Ok(Arc::clone(oracle));
        }
        let weights = EdgeWeights::with_live_times(&self.net, &times)?;
        let oracle = Arc::new(LazyTravelTimes::new(Arc::clone(&self.net), weights));
        if let Some(version) = &problem.travel_time_version {
            *cache = Some((version.clone(), Arc::clone(&oracle)));
        }
        Ok(oracle)
    }

    /// Validates against the network and solves: the whole call minus the wire conversion.
    pub fn dispatch(
        &self,
        problem: &d::DispatchProblem,
    ) -> Result<d::DispatchOutcome, DispatchError> {
        let started = Instant::now();
        self.dispatch_until(
            problem,
            started,
            &Cutoff::new(started + self.budget(problem)),
        )
    }

    /// The solver budget of `problem`: its own, else the service default.
    pub fn budget(&self, problem: &d::DispatchProblem) -> Duration {
        problem.time_budget.unwrap_or(self.default_budget)
    }

    /// [`Self::dispatch`], stopping every phase at `cutoff` (the budget's end, or the call
    /// cancelled).
    pub fn dispatch_until(
        &self,
        problem: &d::DispatchProblem,
        started: Instant,
        cutoff: &Cutoff,
    ) -> Result<d::DispatchOutcome, DispatchError> {
        self.dispatch_profiled(problem, started, cutoff)
            .map(|(outcome, _)| outcome)
    }

    /// [`Self::dispatch_until`] with the wall time of each phase (ms, in order, `resolve`
    /// first): where a budget went, for benches and profiling.
    pub fn dispatch_profiled(
        &self,
        problem: &d::DispatchProblem,
        started: Instant,
        cutoff: &Cutoff,
    ) -> Result<(d::DispatchOutcome, Vec<(&'static str, f64)>), DispatchError> {
        let oracle = self.oracle_for(problem)?;
        let travel = Travel {
            net: &self.net,
            oracle: oracle.as_ref() as &dyn TravelTimeOracle,
        };
        let instance = resolve(problem, &self.net, &travel)?;
        let resolve_ms = started.elapsed().as_secs_f64() * 1e3;
        let budget = self.budget(problem);
        if cutoff.cancelled() {
            return Err(DispatchError::Cancelled);
        }
        let open: Vec<d::RequestId> = instance
            .open
            .iter()
            .map(|r| instance.requests[*r].id.clone())
            .collect();
        let requests = instance.requests.clone();
        let solution = solve(
            instance,
            &travel,
            problem.method,
            started,
            budget,
            &self.config,
            cutoff,
        );
        // Where the budget went (`star_dispatch_phase_seconds{phase}`; debug log per call).
        metrics::histogram!("star_dispatch_phase_seconds", "phase" => "resolve")
            .record(resolve_ms / 1e3);
        for (phase, ms) in &solution.phases_ms {
            metrics::histogram!("star_dispatch_phase_seconds", "phase" => *phase).record(ms / 1e3);
        }
        tracing::debug!(
            resolve_ms,
            phases_ms = ?solution.phases_ms,
            trips = solution.trips_enumerated,
            timed_out = solution.timed_out,
            work_capped = solution.work_capped,
            "dispatch phases"
        );
        if !solution.late_commitments.is_empty() {
            // Expected under traffic noise (a simulated taxi runs late); the plan keeps the
            // passengers and serves them as early as still possible.
            tracing::info!(
                count = solution.late_commitments.len(),
                "commitments already late; planned as early as possible"
            );
        }
        let mut phases_ms = vec![("resolve", resolve_ms)];
        phases_ms.extend_from_slice(&solution.phases_ms);
        Ok((
            outcome(problem, &requests, &open, solution, started.elapsed()),
            phases_ms,
        ))
    }
}

fn outcome(
    problem: &d::DispatchProblem,
    requests: &[crate::model::Req],
    open: &[d::RequestId],
    solution: Solution,
    elapsed: Duration,
) -> d::DispatchOutcome {
    // Positions as the caller gave them, by request id.
    let mut positions = std::collections::HashMap::new();
    let all = problem
        .vehicles
        .iter()
        .flat_map(|v| v.onboard.iter().map(|o| &o.request).chain(&v.assigned))
        .chain(&problem.requests);
    for r in all {
        positions.insert(r.id.clone(), (r.pickup.clone(), r.dropoff.clone()));
    }
    let served = solution.served() as u32;
    let plans: Vec<d::VehiclePlan> = problem
        .vehicles
        .iter()
        .zip(&solution.plans)
        .map(|(v, plan)| d::VehiclePlan {
            vehicle: v.id.clone(),
            stops: plan
                .stops
                .iter()
                .map(|s| {
                    let id = requests[s.req].id.clone();
                    let (pickup, dropoff) = positions[&id].clone();
                    let (kind, position) = match s.kind {
                        Kind::Pickup => (d::StopKind::Pickup, pickup),
                        Kind::Dropoff => (d::StopKind::Dropoff, dropoff),
                    };
                    d::Stop {
                        request: id,
                        kind,
                        position,
                        planned_arrival_s: Some(s.arrival_s),
                    }
                })
                .collect(),
            expected_co2_g: plan.co2_g,
        })
        .collect();
    let total_co2 = plans.iter().map(|p| p.expected_co2_g).sum();
    let assignments = open
        .iter()
        .enumerate()
        .map(|(i, id)| d::RequestAssignment {
            request: id.clone(),
            outcome: match solution.served_by[i] {
                Some(v) => d::AssignmentOutcome::Assigned(problem.vehicles[v].id.clone()),
                None => d::AssignmentOutcome::Unassigned(solution.unassigned_reason[i]),
            },
        })
        .collect();
    d::DispatchOutcome {
        plans,
        assignments,
        stats: d::SolverStats {
            method: problem.method,
            solve_time_ms: elapsed.as_secs_f64() * 1e3,
            optimal: solution.optimal,
            timed_out: solution.timed_out,
            optimality_gap: solution.gap,
            shareable_pairs: solution.shareable_pairs,
            trips_enumerated: solution.trips_enumerated,
            requests_served: served,
            total_expected_co2_g: total_co2,
        },
    }
}

/// The tonic adapter.
#[derive(Debug, Clone)]
pub struct DispatcherService {
    inner: Arc<Dispatcher>,
    limits: CallLimits,
}

impl DispatcherService {
    pub fn new(inner: Arc<Dispatcher>) -> Self {
        Self {
            inner,
            limits: CallLimits::default(),
        }
    }

    /// What one call may ask for (default [`CallLimits::default`]).
    pub fn with_limits(mut self, limits: CallLimits) -> Self {
        self.limits = limits;
        self
    }

    pub fn into_server(self) -> pb::dispatcher_server::DispatcherServer<Self> {
        let max = self.limits.max_message_bytes;
        pb::dispatcher_server::DispatcherServer::new(self).max_decoding_message_size(max)
    }
}

#[tonic::async_trait]
impl pb::dispatcher_server::Dispatcher for DispatcherService {
    #[tracing::instrument(skip_all, fields(vehicles = request.get_ref().vehicles.len(), requests = request.get_ref().requests.len(), served, solver_status))]
    async fn dispatch(
        &self,
        request: Request<pb::DispatchRequest>,
    ) -> Result<Response<pb::DispatchResponse>, Status> {
        self.limits.check_dispatch(request.get_ref())?;
        let mut request = request.into_inner();
        let net = self.inner.network();
        let max_distance = f64::from(self.limits.max_match_distance_m);
        star_proto::geo::match_dispatch_points(&mut request, &mut |lat, lon, heading| {
            Ok(net.match_to_edge(lat, lon, heading, max_distance)?)
        })
        .map_err(DispatchError::Invalid)?;
        let problem = d::DispatchProblem::try_from(request).map_err(DispatchError::Invalid)?;
        let inner = Arc::clone(&self.inner);
        let started = Instant::now();
        let cutoff = Cutoff::new(started + self.inner.budget(&problem));
        // Dropped with this future (deadline, client gone, drain): the solve stops too.
        let _cancel = cutoff.cancel_on_drop();
        let outcome =
            tokio::task::spawn_blocking(move || inner.dispatch_until(&problem, started, &cutoff))
                .await
                .map_err(|e| DispatchError::Internal(e.to_string()))??;
        let stats = &outcome.stats;
        let status = if stats.timed_out {
            "timed_out"
        } else if stats.optimal {
            "optimal"
        } else {
            "feasible"
        };
        let span = tracing::Span::current();
        span.record("served", stats.requests_served);
        span.record("solver_status", status);
        let method = format!("{:?}", stats.method).to_lowercase();
        metrics::histogram!("star_dispatch_solve_seconds", "method" => method.clone())
            .record(stats.solve_time_ms / 1e3);
        metrics::counter!("star_dispatch_solves_total", "method" => method, "status" => status)
            .increment(1);
        if let Some(gap) = stats.optimality_gap {
            metrics::gauge!("star_dispatch_optimality_gap").set(gap);
        }
        tracing::info!(
            served = stats.requests_served,
            solve_ms = stats.solve_time_ms,
            status,
            "dispatched"
        );
        let mut reply = pb::DispatchResponse::from(outcome);
        // Every stop also as a WGS84 point, on a geo-referenced network.
        star_proto::geo::locate_dispatch_reply(&mut reply, &|edge, offset| {
            net.lat_lon_on_edge(edge, offset)
                .map(star_proto::geo::point)
        });
        Ok(Response::new(reply))
    }
}
