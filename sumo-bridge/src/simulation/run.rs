//! The closed loop: SUMO stepped with the dispatcher and policy on loopback gRPC (or the services a spec names).
use super::outputs::write_outputs;
use super::*;

impl Simulation {
    /// Runs the closed loop (or bare SUMO with `bare_dispatch`) and writes the outputs.
    /// `hook` customises the in-process policy service (e.g. adds learned policies).
    pub fn run(self, hook: Option<PolicyHook>) -> anyhow::Result<RunReport> {
        let mut report = match &self.spec.bare_dispatch {
            Some(algo) => self.bare_sumo(&self.sumo, algo)?,
            None => self.closed_loop(&self.sumo, hook)?,
        };
        report.fleet_start = self.spec.fleet_start;
        report.training_envelope = self.envelope_check.clone();
        if self.spec.services.policy.is_none() {
            report.reach_mask_s = self.spec.reach_mask.map(|m| m.reach_s);
            report.reach_mask_stays = self.spec.reach_mask.is_some_and(|m| m.masked_stays);
            report.move_guard = self.spec.move_guard.and_then(d::MoveGuardChoice::rule);
        }
        write_outputs(&self.spec.out, &report)?;
        Ok(report)
    }

    pub(super) fn closed_loop(
        &self,
        sumo: &SumoInstall,
        hook: Option<PolicyHook>,
    ) -> anyhow::Result<RunReport> {
        let spec = &self.spec;
        let inputs = &self.inputs;
        let runtime = tokio::runtime::Builder::new_multi_thread()
            .enable_all()
            .build()?;
        // The loop itself runs on this thread (its TraCI calls block); the services and
        // clients run on the runtime's workers.
        runtime.block_on(async {
            let (servers, (dispatcher_url, policy_url)) =
                match (&spec.services.dispatcher, &spec.services.policy) {
                    (Some(d), Some(p)) => (None, (d.clone(), p.clone())),
                    (None, None) => {
                        let (d, p) = loopback_services(inputs, spec, hook).await?;
                        let urls = (d.url(), p.url());
                        (Some((d, p)), urls)
                    }
                    _ => anyhow::bail!(
                        "--dispatcher-addr and --policy-addr go together (or neither, for in-process services)"
                    ),
                };
            let mut clients = ServiceClients::connect(&dispatcher_url, &policy_url).await?;
            if let Some(url) = &spec.services.forecast {
                clients = clients.with_forecast(url).await?;
            }
            let database_url = spec.database_url_or_default();
            let store = Store::connect(&database_url).await?;
            let bus: Arc<dyn EventBus> = match (&self.event_bus, &spec.redis_url) {
                (Some(bus), _) => bus.clone(),
                (None, Some(url)) => Arc::new(RedisBus::connect(url, EVENT_STREAM_MAX_LEN).await?),
                (None, None) => Arc::new(InProcessBus::new(EVENT_STREAM_MAX_LEN)),
            };
            // Every run keeps its events beside its metrics, so any run can be replayed.
            let recording = RecordingBus::create(bus, &spec.out.join(RECORDING_FILE))?;
            let sinks = Sinks {
                store,
                bus: Arc::new(recording.clone()),
            };
            let mut cfg = LoopConfig::new(spec.policy, spec.begin_s, spec.end_s, spec.seed);
            cfg.params = spec.params.clone();
            cfg.live_travel_times = !spec.free_flow;
            cfg.explain = spec.explain;
            cfg.reach_mask = spec.reach_mask;
            cfg.idle = spec.idle;
            if matches!(cfg.policy, d::PolicyChoice::Oracle { .. }) {
                // The yardstick alone is told the run's demand (sorted: SUMO's order).
                cfg.upcoming_requests = self
                    .requests
                    .iter()
                    .filter_map(|r| {
                        Some(crate::closed_loop::oracle::UpcomingRequest {
                            depart_s: r.depart_s,
                            pickup: inputs.net.edge_idx(&r.from_edge).ok()?,
                            dropoff: inputs.net.edge_idx(&r.to_edge).ok()?,
                        })
                    })
                    .collect();
            }
            let run = self.run.clone();
            println!(
                "run {run}: transitions to {}",
                star_domain::redact_url(&database_url)
            );
            let bar = indicatif::ProgressBar::new((spec.end_s - spec.begin_s) as u64);
            bar.set_style(
                indicatif::ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:40}] {pos}/{len} simulated s  {msg}",
                )
                .expect("valid template")
                .progress_chars("=> "),
            );
            let report = run_episode(sumo, inputs, &cfg, &mut clients, &sinks, run, Some(&bar)).await;
            bar.finish_and_clear();
            if let Err(e) = recording.finish() {
                tracing::warn!("the run's event recording is incomplete: {e}");
            }
            if let Some((d, p)) = servers {
                d.stop().await?;
                p.stop().await?;
            }
            Ok(report?)
        })
    }
}

/// The dispatcher and policy on loopback gRPC, as separate services would be.
pub(super) async fn loopback_services(
    inputs: &SimulationInputs,
    spec: &SimulationSpec,
    hook: Option<PolicyHook>,
) -> anyhow::Result<(LoopbackServer, LoopbackServer)> {
    let budget = spec.params.dispatch_budget();
    let config = SolverConfig {
        shared_trips_per_vehicle: spec.params.dispatch_shared_trips_per_vehicle,
        ilp_max_nodes: spec.params.dispatch_ilp_max_nodes,
        ..SolverConfig::default()
    };
    let dispatcher = Dispatcher::new(Arc::clone(&inputs.net), config, budget);
    let dispatcher = spawn_loopback_server(
        tonic::service::Routes::new(DispatcherService::new(Arc::new(dispatcher)).into_server()),
        &[star_dispatcher::SERVICE_NAME],
        ServerSettings::default(),
    )
    .await?;
    let mut rebalancer = Rebalancer::new(Arc::clone(&inputs.net), Arc::clone(&inputs.regions))
        .with_reach_mask(spec.reach_mask)
        .with_move_guard(spec.move_guard.and_then(d::MoveGuardChoice::rule));
    if let Some(hook) = hook {
        rebalancer = hook(rebalancer);
    }
    let policy = spawn_loopback_server(
        tonic::service::Routes::new(PolicyService::new(Arc::new(rebalancer)).into_server()),
        &[star_policy::SERVICE_NAME],
        ServerSettings::default(),
    )
    .await?;
    Ok((dispatcher, policy))
}
