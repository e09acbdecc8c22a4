//! What the services of a run need of its scenario, written beside its files.
use super::*;

/// What the services of a run need of its scenario, written by [`SimulationSpec::materialize`]
/// as `scenario.json` beside the files it names (paths relative to that folder), so that a
/// dispatcher, policy, forecaster or trainer started elsewhere (a container, a pod) serves
/// exactly the network and regions the run has (`--scenario-from DIR`).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ScenarioManifest {
    /// The scenario's name as runs record it (`grid-8x24`, `lower-manhattan-weekday`, the
    /// network file's name): what `star trainer policy --scenario` selects.
    pub name: String,
    /// The SUMO network.
    pub net: PathBuf,
    /// The planner's signal-wait scale the run plans with (the dispatcher must use it too).
    pub signal_delay_scale: f64,
    /// K and the k-means seed.
    pub regions: usize,
    pub region_seed: u64,
    /// Regions by k-means over these pickups (`true`) or over the network's edges.
    pub regions_from_demand: bool,
    /// The pickups known before the run, as a SUMO person file (`--region-pickups`): what
    /// demand regions are clustered from, and what marks the regions where requests appear.
    pub region_pickups: PathBuf,
    /// The network's and the regions' fingerprints, to check a reload against.
    pub network_fingerprint: String,
    pub regions_fingerprint: String,
}

impl ScenarioManifest {
    pub const FILE: &'static str = "scenario.json";

    /// Reads `DIR/scenario.json`.
    pub fn read(dir: &Path) -> anyhow::Result<Self> {
        let file = dir.join(Self::FILE);
        let text = std::fs::read_to_string(&file).with_context(|| {
            format!(
                "cannot read {} (write it with `star scenario materialize`)",
                file.display()
            )
        })?;
        serde_json::from_str(&text)
            .with_context(|| format!("{}: not a scenario manifest", file.display()))
    }

    /// The manifest's network and regions, rebuilt from its files and checked against the
    /// fingerprints it recorded (a file changed since it was written is an error).
    pub fn load(&self, dir: &Path) -> anyhow::Result<(RoadNetwork, Regions)> {
        let file = dir.join(Self::FILE);
        let net = RoadNetwork::load(dir.join(&self.net))?
            .with_signal_delay_scale(self.signal_delay_scale);
        anyhow::ensure!(
            net.fingerprint() == self.network_fingerprint,
            "{}: the network {} is {}, not the {} it was written with",
            file.display(),
            self.net.display(),
            net.fingerprint(),
            self.network_fingerprint
        );
        let pickups: Vec<EdgeIdx> = load_person_requests(&dir.join(&self.region_pickups), None)?
            .iter()
            .filter_map(|r| net.edge_idx(&r.from_edge).ok())
            .collect();
        let regions = if self.regions_from_demand {
            Regions::from_demand(&net, &pickups, self.regions, self.region_seed)?
        } else {
            Regions::kmeans(&net, self.regions, self.region_seed)?.with_demand(&net, &pickups)
        };
        anyhow::ensure!(
            regions.fingerprint(&net) == self.regions_fingerprint,
            "{}: its regions came out as {}, not the {} it was written with",
            file.display(),
            regions.fingerprint(&net),
            self.regions_fingerprint
        );
        Ok((net, regions))
    }
}

impl SimulationSpec {
    /// Writes what the services of this run need into `dir`: the network, the pickups its
    /// regions come from, and [`ScenarioManifest`] as `scenario.json`. The regions do not
    /// depend on the seed (named scenarios take them from the train split, request files
    /// from the requests before the window, the built-in grid from its network), so one
    /// manifest serves every run of the scenario and window.
    pub fn materialize(&self, dir: &Path) -> anyhow::Result<ScenarioManifest> {
        self.validate()?;
        let KnownScenario {
            name,
            scenario,
            pickups,
            regions,
        } = self.scenario_before_the_run(dir)?;
        let net_name = PathBuf::from(
            scenario
                .net_file
                .file_name()
                .context("the scenario's network has no file name")?,
        );
        let net_copy = dir.join(&net_name);
        if scenario.net_file != net_copy {
            // A copy written before (by another materialize) is replaced, and the copy is
            // the writer's even when the source is read-only (shared data often is).
            let copy = || -> std::io::Result<()> {
                if net_copy.exists() {
                    std::fs::remove_file(&net_copy)?;
                }
                std::fs::copy(&scenario.net_file, &net_copy)?;
                let mut permissions = std::fs::metadata(&net_copy)?.permissions();
                #[allow(clippy::permissions_set_readonly_false)]
                permissions.set_readonly(false);
                std::fs::set_permissions(&net_copy, permissions)
            };
            copy().with_context(|| {
                format!(
                    "cannot copy {} to {}",
                    scenario.net_file.display(),
                    net_copy.display()
                )
            })?;
        }
        let net = &scenario.network;
        let pickup_requests: Vec<RideRequest> = pickups
            .iter()
            .enumerate()
            .map(|(i, &e)| {
                let edge = net.edge(e).id.clone();
                RideRequest {
                    id: format!("pickup{i}"),
                    depart_s: 0.0,
                    from_edge: edge.clone(),
                    depart_pos_m: 0.0,
                    to_edge: edge,
                }
            })
            .collect();
        let region_pickups = PathBuf::from("region-pickups.person.xml");
        crate::demand::write_person_file(&dir.join(&region_pickups), &pickup_requests)?;
        let manifest = ScenarioManifest {
            name,
            net: net_name,
            signal_delay_scale: net.signal_delay_scale(),
            regions: regions.count(),
            region_seed: self.region_seed,
            regions_from_demand: self.checkpoint_regions.is_none() && self.regions_from_demand(),
            region_pickups,
            network_fingerprint: net.fingerprint(),
            regions_fingerprint: regions.fingerprint(net),
        };
        let json = serde_json::to_string_pretty(&manifest)?;
        star_runtime::write_by_rename(&dir.join(ScenarioManifest::FILE), |partial| {
            std::fs::write(partial, &json)
                .with_context(|| format!("cannot write {}", partial.display()))
        })?;
        Ok(manifest)
    }
}
