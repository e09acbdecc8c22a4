//! From a spec to its network, the pickups known before the window, the fleet's start and the regions.
use super::*;

impl SimulationSpec {
    /// The files of a named scenario for this run (`None` for the others).
    pub(super) fn resolve_named(&self) -> anyhow::Result<Option<ResolvedScenario>> {
        let ScenarioSource::Named {
            name,
            split,
            market_share,
        } = &self.scenario
        else {
            return Ok(None);
        };
        let resolved = catalog::resolve(
            &CatalogPaths::from_env(),
            name,
            *split,
            self.seed,
            self.begin_s,
            self.end_s,
            *market_share,
        )
        .with_context(|| format!("--scenario {name}"))?;
        Ok(Some(resolved))
    }

    /// The road network of the run (built into `dir` for the grid), with its signal scale.
    pub(super) fn network(
        &self,
        named: Option<&ResolvedScenario>,
        sumo: Option<&SumoInstall>,
        dir: &Path,
    ) -> anyhow::Result<Scenario> {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let net = match (&self.scenario, named) {
            (_, Some(n)) => Some(&n.net),
            (ScenarioSource::Files { net, .. }, None) => Some(net),
            _ => None,
        };
        let mut scenario = match net {
            Some(net) => Scenario::from_network_file(net)?,
            None => {
                let sumo = sumo.context("the built-in scenario needs SUMO's netgenerate")?;
                let mut grid = GridSpec::default();
                if let ScenarioSource::Grid {
                    size: Some((avenues, streets)),
                } = self.scenario
                {
                    (grid.avenues, grid.streets) = (avenues, streets);
                }
                Scenario::default_grid(sumo, &grid, dir).with_context(|| {
                    format!("failed to build the default scenario in {}", dir.display())
                })?
            }
        };
        let scale = self.signal_delay_scale(&scenario.network)?;
        scenario.network = scenario.network.with_signal_delay_scale(scale);
        Ok(scenario)
    }

    /// Where demand is known to appear before the run, as pickup edges: a named scenario's
    /// train split; else the requests of the request file that depart before the window (the
    /// history an operator has), or the window's own when the file has none before it; for
    /// the built-in grid the hour before the window of the same seed's demand.
    pub(super) fn known_pickups(
        &self,
        net: &RoadNetwork,
        named: Option<&ResolvedScenario>,
        window: Option<&[RideRequest]>,
    ) -> anyhow::Result<Vec<EdgeIdx>> {
        self.known_trip_ends(net, named, window, TripEnd::Pickup)
    }

    /// The pickup or drop-off edges of the demand [`Self::known_pickups`] describes.
    pub(super) fn known_trip_ends(
        &self,
        net: &RoadNetwork,
        named: Option<&ResolvedScenario>,
        window: Option<&[RideRequest]>,
        end: TripEnd,
    ) -> anyhow::Result<Vec<EdgeIdx>> {
        let edge_of = |r: RideRequest| match end {
            TripEnd::Pickup => r.from_edge,
            TripEnd::Dropoff => r.to_edge,
        };
        let edges: Vec<String> = match (named, self.request_file()) {
            (Some(n), _) => match end {
                TripEnd::Pickup => n.region_pickups.clone(),
                TripEnd::Dropoff => n.region_dropoffs.clone(),
            },
            (None, Some(file)) => {
                let before = load_person_requests(file, Some((0.0, self.begin_s)))?;
                if before.is_empty() {
                    window
                        .unwrap_or_default()
                        .iter()
                        .cloned()
                        .map(edge_of)
                        .collect()
                } else {
                    before.into_iter().map(edge_of).collect()
                }
            }
            (None, None) => {
                let spec = DemandSpec {
                    seed: self.seed,
                    ..self.demand.clone()
                };
                demand::generate_requests(
                    net,
                    &spec,
                    (self.begin_s - 3600.0).max(0.0),
                    self.begin_s,
                )
                .into_iter()
                .map(edge_of)
                .collect()
            }
        };
        Ok(edges.iter().filter_map(|e| net.edge_idx(e).ok()).collect())
    }

    /// The edges the fleet's taxis start on (drawn from, one per taxi; empty: uniform over
    /// the network), by [`Self::fleet_start`].
    pub(super) fn fleet_start_edges(
        &self,
        net: &RoadNetwork,
        named: Option<&ResolvedScenario>,
        window: &[RideRequest],
        pickups: &[EdgeIdx],
    ) -> anyhow::Result<Vec<EdgeIdx>> {
        Ok(match self.fleet_start {
            FleetStart::Pickups => pickups.to_vec(),
            FleetStart::Dropoffs => {
                self.known_trip_ends(net, named, Some(window), TripEnd::Dropoff)?
            }
            FleetStart::Uniform => Vec::new(),
        })
    }

    /// The run's regions, knowing where demand appears.
    pub(super) fn build_regions(
        &self,
        net: &RoadNetwork,
        pickups: &[EdgeIdx],
    ) -> anyhow::Result<Regions> {
        if let Some(given) = &self.checkpoint_regions {
            anyhow::ensure!(
                given.network == net.fingerprint(),
                "--policy-checkpoint: trained on network {}, but this scenario's network is {} \
                 (a checkpoint serves the network it was trained on)",
                given.network,
                net.fingerprint()
            );
            let points: Vec<star_roadnet::Point> = given
                .centroids
                .iter()
                .map(|c| star_roadnet::Point { x: c[0], y: c[1] })
                .collect();
            return Ok(Regions::around(net, &points)
                .context("--policy-checkpoint: its region centroids")?
                .with_demand(net, pickups));
        }
        if self.regions_from_demand() {
            Regions::from_demand(net, pickups, self.regions, self.region_seed)
                .context("--regions-from demand")
        } else {
            Ok(Regions::kmeans(net, self.regions, self.region_seed)?.with_demand(net, pickups))
        }
    }

    /// K-means over the known pickups (else over the network's edges), unless a checkpoint's
    /// regions are given.
    pub(super) fn regions_from_demand(&self) -> bool {
        match self.regions_from {
            RegionsFrom::Demand => true,
            RegionsFrom::Network => false,
            RegionsFrom::Auto => !matches!(self.scenario, ScenarioSource::Grid { .. }),
        }
    }

    /// The run's network (built into `OUT/scenario`) and its regions, as the run will have
    /// them, without writing the run's demand (what a trainer needs before its episodes).
    pub fn network_and_regions(&self) -> anyhow::Result<(Arc<RoadNetwork>, Regions)> {
        let known = self.scenario_before_the_run(&self.out.join("scenario"))?;
        Ok((Arc::new(known.scenario.network), known.regions))
    }

    /// The scenario's network (built into `dir` for the grid), the pickups known before the
    /// window and the regions they give: what the run will have, without its demand.
    pub(super) fn scenario_before_the_run(&self, dir: &Path) -> anyhow::Result<KnownScenario> {
        let sumo = SumoInstall::from_env()?;
        let named = self.resolve_named()?;
        let scenario = self.network(named.as_ref(), Some(&sumo), dir)?;
        let window = Some((self.begin_s, self.end_s));
        let requests = match (&named, self.request_file()) {
            (Some(n), _) => Some(load_person_requests(&n.requests, window)?),
            (None, Some(file)) => Some(load_person_requests(file, window)?),
            (None, None) => None,
        };
        let pickups = self.known_pickups(&scenario.network, named.as_ref(), requests.as_deref())?;
        let regions = self.build_regions(&scenario.network, &pickups)?;
        Ok(KnownScenario {
            name: named.map_or_else(|| scenario.name.clone(), |n| n.name),
            scenario,
            pickups,
            regions,
        })
    }
}

/// [`SimulationSpec::scenario_before_the_run`]: the scenario's name as runs record it, its
/// network, the pickups known before the window and the regions.
pub(super) struct KnownScenario {
    pub(super) name: String,
    pub(super) scenario: Scenario,
    pub(super) pickups: Vec<EdgeIdx>,
    pub(super) regions: Regions,
}
