//! Our HBEFA3 PC_G_EU4 CO2 model (star-roadnet) against SUMO's own emission output for a car
//! of that class: the dispatcher's expected CO2 (c_nm) uses the same rate SUMO measures.
use star_roadnet::Hbefa3Co2;
use star_sumo_bridge::traci::ids;
use star_sumo_bridge::{GridSpec, Scenario, SumoInstall, TraciClient, Value};

#[test]
fn co2_rate_matches_sumo_step_by_step() {
    let sumo = SumoInstall::from_env().expect("SUMO_HOME (scripts/bootstrap.sh sumo)");
    let dir = tempfile::tempdir().unwrap();
    let scenario = Scenario::default_grid(
        &sumo,
        &GridSpec {
            avenues: 4,
            streets: 4,
            ..GridSpec::default()
        },
        dir.path(),
    )
    .unwrap();
    let edges: Vec<&str> = scenario
        .network
        .edges()
        .iter()
        .map(|e| e.id.as_str())
        .collect();
    let routes = dir.path().join("car.rou.xml");
    std::fs::write(
        &routes,
        format!(
            "<routes>\n  <vType id=\"pc\" vClass=\"passenger\" emissionClass=\"HBEFA3/PC_G_EU4\"/>\n  \
             <trip id=\"car\" type=\"pc\" depart=\"0\" from=\"{}\" to=\"{}\"/>\n</routes>\n",
            edges[0],
            edges[edges.len() - 1]
        ),
    )
    .unwrap();
    let args: Vec<String> = [
        "--net-file",
        &scenario.net_file.display().to_string(),
        "--route-files",
        &routes.display().to_string(),
    ]
    .iter()
    .map(|s| (*s).to_owned())
    .collect();
    let mut traci = TraciClient::launch(&sumo, &args).unwrap();
    traci.step(1.0).unwrap();
    traci
        .subscribe_vehicle(
            "car",
            &[ids::VAR_SPEED, ids::VAR_ACCELERATION, ids::VAR_CO2EMISSION],
        )
        .unwrap();
    let model = Hbefa3Co2::default();
    let mut compared = 0;
    for t in 2..=120 {
        let results = traci.step(f64::from(t)).unwrap();
        let Some(car) = results.iter().find(|r| r.object == "car") else {
            break;
        };
        let get = |v| car.get(v).and_then(Value::as_f64).unwrap();
        let (speed, accel, sumo_mg_per_s) = (
            get(ids::VAR_SPEED),
            get(ids::VAR_ACCELERATION),
            get(ids::VAR_CO2EMISSION),
        );
        // SUMO switches emissions off while coasting (decelerating); compare the other steps.
        if accel < -0.1 {
            continue;
        }
        let ours = model.rate_mg_per_s(speed, accel);
        assert!(
            (ours - sumo_mg_per_s).abs() <= 1e-6 * sumo_mg_per_s.max(1.0) + 0.5,
            "t={t}: v={speed} a={accel}: ours {ours} vs SUMO {sumo_mg_per_s}"
        );
        compared += 1;
    }
    assert!(compared > 30, "only {compared} comparable steps");
    traci.close().unwrap();
}
