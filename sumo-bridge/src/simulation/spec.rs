//! The spec's defaults, checks and signal-wait scale.
use super::*;

impl SimulationSpec {
    /// The defaults of `star sim`: one hour (08:00–09:00) of the built-in grid with 10 taxis
    /// and `ha`.
    pub fn new(scenario: ScenarioSource, out: impl Into<PathBuf>) -> Self {
        let params = d::StarParameters::default();
        Self {
            scenario,
            background_file: None,
            regions_from: RegionsFrom::Auto,
            regions: Regions::DEFAULT_COUNT,
            checkpoint_regions: None,
            region_seed: 0,
            fleet: 10,
            fleet_start: FleetStart::Pickups,
            policy: d::PolicyChoice::Heuristic(d::HeuristicPolicy::HistoricalAverage),
            begin_s: 28_800.0,
            end_s: 32_400.0,
            seed: 0,
            out: out.into(),
            database_url: None,
            redis_url: None,
            services: ServiceAddrs::default(),
            demand: DemandSpec::default(),
            params,
            signal_delay_scale: None,
            free_flow: false,
            explain: false,
            reach_mask: None,
            move_guard: None,
            bare_dispatch: None,
            idle: d::IdleMode::ParkAnywhere,
            parking_places: None,
            allow_idle_mismatch: false,
        }
    }

    /// `database_url`, else SQLite in `out`.
    pub fn database_url_or_default(&self) -> String {
        self.database_url
            .clone()
            .unwrap_or_else(|| format!("sqlite://{}", self.out.join("star.sqlite").display()))
    }

    pub(super) fn request_file(&self) -> Option<&PathBuf> {
        match &self.scenario {
            ScenarioSource::Files { requests, .. } => Some(requests),
            _ => None,
        }
    }

    /// Checks the spec; errors name the `star sim` flag of the offending field.
    pub fn validate(&self) -> anyhow::Result<()> {
        anyhow::ensure!(
            self.begin_s.is_finite()
                && self.end_s.is_finite()
                && 0.0 <= self.begin_s
                && self.begin_s < self.end_s,
            "--begin/--end: need 0 <= begin < end, got {} and {}",
            self.begin_s,
            self.end_s
        );
        anyhow::ensure!(self.fleet > 0, "--fleet: need at least one vehicle");
        anyhow::ensure!(
            self.bare_dispatch.is_none() || self.idle == d::IdleMode::ParkAnywhere,
            "--idle {}: bare SUMO runs park idle taxis where they stand (its own idle algorithm); \
             other idle modes need the closed loop",
            self.idle
        );
        anyhow::ensure!(
            self.parking_places.is_none() || self.idle == d::IdleMode::Parking,
            "--parking-places: legal places are for --idle parking, not --idle {}",
            self.idle
        );
        let limits = &self.params.limits;
        anyhow::ensure!(limits.capacity > 0, "--capacity: need at least one seat");
        let co2 = self.params.co2_reward_weight_per_kg;
        anyhow::ensure!(
            co2.is_finite() && co2 >= 0.0,
            "--co2-reward-weight (or --eco-weight): need a non-negative number, got {co2}"
        );
        let credit = self.params.passenger_credit_kg;
        anyhow::ensure!(
            credit.is_finite() && credit >= 0.0,
            "--passenger-credit: need a non-negative number of kg, got {credit}"
        );
        anyhow::ensure!(
            credit == 0.0 || co2 > 0.0,
            "--passenger-credit: credits a CO2 price, so it needs --reward eco (or --co2-reward-weight)"
        );
        for (flag, v) in [
            ("--max-wait", limits.max_wait_s),
            ("--max-delay", limits.max_detour_s),
            ("--idle-threshold", self.params.rebalance_idle_threshold_s),
        ] {
            anyhow::ensure!(
                v.is_finite() && v >= 0.0,
                "{flag}: need a non-negative number of seconds, got {v}"
            );
        }
        anyhow::ensure!(
            self.demand.background_per_hour.is_finite() && self.demand.background_per_hour >= 0.0,
            "--background-per-hour: need a non-negative rate"
        );
        if let Some(scale) = self.signal_delay_scale {
            anyhow::ensure!(
                scale.is_finite() && scale >= 0.0,
                "--signal-delay-scale: need a non-negative factor, got {scale}"
            );
        }
        if let Some(mask) = &self.reach_mask {
            mask.validate()?;
        }
        let step_s = self.params.step_s;
        anyhow::ensure!(
            self.params.dispatch_interval_s.is_finite()
                && (1.0..=step_s).contains(&self.params.dispatch_interval_s),
            "--dispatch-interval: need 1 to {step_s} seconds, got {}",
            self.params.dispatch_interval_s
        );
        Ok(())
    }

    /// The signal-wait scale of the run on `net`: the spec's, else the named scenario's
    /// calibrated one, the built-in grid's ([`GridSpec::SIGNAL_DELAY_SCALE`]), or for a
    /// user's network its cached calibration ([`catalog::network_signal_delay_scale`]; 1,
    /// the static programs' waits, until it has one).
    pub fn signal_delay_scale(&self, net: &RoadNetwork) -> anyhow::Result<f64> {
        if let Some(scale) = self.signal_delay_scale {
            return Ok(scale);
        }
        let paths = CatalogPaths::from_env();
        match &self.scenario {
            ScenarioSource::Named { name, .. } => Ok(catalog::signal_delay_scale(&paths, name)?),
            ScenarioSource::Grid { .. } => Ok(GridSpec::SIGNAL_DELAY_SCALE),
            ScenarioSource::Files { .. } => Ok(catalog::network_signal_delay_scale(
                &paths,
                &net.timing_fingerprint(),
            )?
            .unwrap_or(1.0)),
        }
    }

    /// `--idle parking`'s legal places on `net`: the spec's file, else derived from the named
    /// scenario's map (written to `dir/parking.csv`, its totals printed); `None` in other
    /// idle modes. Errors say how to give places where there are none.
    pub(super) fn parking(
        &self,
        net: &RoadNetwork,
        named: Option<&catalog::ResolvedScenario>,
        dir: &Path,
    ) -> anyhow::Result<Option<crate::parking::ParkingPlaces>> {
        use crate::parking::{ParkingPlaces, curb_places_from_osm};
        if self.idle != d::IdleMode::Parking {
            return Ok(None);
        }
        let places = if let Some(file) = &self.parking_places {
            let places = ParkingPlaces::load(file)?;
            places
                .check_on(net)
                .map_err(|e| anyhow::anyhow!("--parking-places {}: {e}", file.display()))?;
            places
        } else if let Some(osm) = named.and_then(|n| n.osm.as_ref()) {
            let (places, summary) = curb_places_from_osm(osm, net)?;
            anyhow::ensure!(
                !places.places.is_empty(),
                "--idle parking: {} has no legal curb the fleet can use",
                osm.display()
            );
            std::fs::create_dir_all(dir)?;
            places.write(&dir.join("parking.csv"))?;
            println!(
                "parking: {} places, {} spaces for the fleet ({:.0} % of {:.0} legal curb spaces on {:.1} km, from {})",
                summary.places,
                summary.fleet_spaces,
                crate::parking::FREE_SHARE * 100.0,
                summary.curb_spaces,
                summary.legal_curb_m / 1000.0,
                osm.display()
            );
            places
        } else {
            anyhow::bail!(
                "--idle parking needs legal places: --parking-places FILE (edge,spaces), e.g. \
                 made from the network's OpenStreetMap extract with `star scenario parking`"
            );
        };
        Ok(Some(places))
    }
}
