//! Bare SUMO: its own taxi dispatch, no closed loop (`bare_dispatch`).
use super::*;

impl Simulation {
    pub(super) fn bare_sumo(&self, sumo: &SumoInstall, algo: &str) -> anyhow::Result<RunReport> {
        let spec = &self.spec;
        let inputs = &self.inputs;
        let tripinfo = spec.out.join("bare-tripinfo.xml");
        let routes = inputs
            .route_files
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(",");
        let started = Instant::now();
        let status = sumo
            .command("sumo")
            .args([
                "--net-file",
                &inputs.net_file.display().to_string(),
                "--route-files",
                &routes,
            ])
            .args([
                "--begin",
                &spec.begin_s.to_string(),
                "--end",
                &spec.end_s.to_string(),
                "--step-length",
                "1",
            ])
            .args([
                "--seed",
                &(spec.seed % i32::MAX as u64).to_string(),
                "--device.taxi.dispatch-algorithm",
                algo,
                "--device.emissions.explicit",
                &inputs.fleet.join(","),
                "--tripinfo-output",
                &tripinfo.display().to_string(),
                "--tripinfo-output.write-unfinished",
                "true",
            ])
            .args([
                "--ignore-route-errors",
                "true",
                "--no-warnings",
                "true",
                "--no-step-log",
                "true",
                "--duration-log.disable",
                "true",
            ])
            .stdout(std::process::Stdio::null())
            .status()
            .context("cannot start sumo")?;
        anyhow::ensure!(status.success(), "bare sumo failed: {status}");
        let wall = started.elapsed().as_secs_f64();
        let hours = (spec.end_s - spec.begin_s) / 3600.0;
        println!(
            "bare sumo: {wall:.2} s wall for {hours:.2} simulated h ({:.2} s per simulated hour)",
            wall / hours
        );
        std::fs::write(
            spec.out.join("bare.json"),
            format!("{{\"wall_s\": {wall:.3}, \"simulated_h\": {hours:.4}}}\n"),
        )?;
        // Direct ride times as the bridge computes them (free flow): bare SUMO has no TraCI
        // to ask for its own estimate.
        let free_flow =
            star_roadnet::LazyTravelTimes::new(Arc::clone(&inputs.net), inputs.net.free_flow());
        let direct: std::collections::HashMap<String, f64> = self
            .requests
            .iter()
            .filter_map(|r| {
                let from = inputs.net.edge_idx(&r.from_edge).ok()?;
                let to = inputs.net.edge_idx(&r.to_edge).ok()?;
                let t = inputs
                    .net
                    .travel_time(&free_flow, (from, r.depart_pos_m), (to, 0.0))?;
                Some((r.id.clone(), t))
            })
            .collect();
        let measurements = crate::tripinfo::measurements(
            &tripinfo,
            &inputs.fleet,
            &direct,
            spec.params.limits.max_wait_s,
        )?;
        Ok(RunReport {
            run: format!("bare-{algo}-s{}", spec.seed),
            scenario: inputs.scenario_name.clone(),
            network: inputs.net.fingerprint(),
            regions: inputs.regions.fingerprint(&inputs.net),
            policy: format!("sumo-{algo}"),
            seed: spec.seed,
            begin_s: spec.begin_s,
            end_s: spec.end_s,
            metrics: crate::metrics::Metrics::compute(&measurements),
            timing: LoopTiming {
                total_s: wall,
                sumo_step_s: wall,
                ..Default::default()
            },
            peak_rss_mib: Default::default(),
            dispatch_failures: 0,
            dispatch_timed_out: 0,
            rebalance_fallbacks: 0,
            forecast_fallbacks: 0,
            reach_mask_s: None,
            reach_mask_stays: false,
            move_guard: None,
            training_envelope: None,
            fleet_start: Default::default(),
            idle_mode: spec.idle,
            held_back_writes_max: 0,
            failed_write_attempts: 0,
            rejected_still_in_sumo: 0,
            steps: Vec::new(),
            trips: Vec::new(),
            attention: Vec::new(),
        })
    }
}

/// Vehicles and trips of a route file departing in [begin, end) (for the run's summary).
pub(super) fn count_background_vehicles(
    file: &Path,
    begin: f64,
    end: f64,
) -> anyhow::Result<usize> {
    let text = std::fs::read_to_string(file)
        .with_context(|| format!("--background-file {}: cannot read", file.display()))?;
    let mut reader = quick_xml::Reader::from_str(&text);
    let mut count = 0;
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e))
                if matches!(e.name().as_ref(), b"trip" | b"vehicle") =>
            {
                let depart = e
                    .try_get_attribute("depart")
                    .ok()
                    .flatten()
                    .and_then(|a| String::from_utf8_lossy(&a.value).parse::<f64>().ok());
                if depart.is_some_and(|t| (begin..end).contains(&t)) {
                    count += 1;
                }
            }
            Ok(quick_xml::events::Event::Eof) => break,
            Ok(_) => {}
            Err(e) => anyhow::bail!(
                "--background-file {}: position {}: {e}",
                file.display(),
                reader.error_position()
            ),
        }
    }
    Ok(count)
}
