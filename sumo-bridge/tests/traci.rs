//! The TraCI client against a real SUMO 1.28 on a generated grid.
use star_sumo_bridge::traci::ids;
use star_sumo_bridge::{GridSpec, Scenario, SumoInstall, TraciClient, TraciError, Value};

fn sumo() -> SumoInstall {
    SumoInstall::from_env().expect("SUMO_HOME must point at SUMO 1.28 (scripts/bootstrap.sh sumo)")
}

/// A 4 × 4 grid with three cars crossing it; returns (dir, client).
fn run_grid() -> (tempfile::TempDir, TraciClient) {
    let dir = tempfile::tempdir().unwrap();
    let spec = GridSpec { avenues: 4, streets: 4, ..GridSpec::default() };
    let scenario = Scenario::default_grid(&sumo(), &spec, dir.path()).unwrap();
    let edges: Vec<&str> = scenario.network.edges().iter().map(|e| e.id.as_str()).collect();
    let trips: String = (0..3)
        .map(|i| {
            format!(
                "  <trip id=\"car{i}\" depart=\"{}\" from=\"{}\" to=\"{}\"/>\n",
                i * 2,
                edges[i],
                edges[edges.len() - 1 - i]
            )
        })
        .collect();
    let routes = dir.path().join("trips.rou.xml");
    std::fs::write(&routes, format!("<routes>\n{trips}</routes>\n")).unwrap();
    let args = vec![
        "--net-file".to_owned(),
        scenario.net_file.display().to_string(),
        "--route-files".to_owned(),
        routes.display().to_string(),
        "--step-length".to_owned(),
        "1".to_owned(),
    ];
    let client = TraciClient::launch(&sumo(), &args).unwrap();
    (dir, client)
}

#[test]
fn handshake_step_subscribe_and_close() {
    let (_dir, mut traci) = run_grid();
    let (api, version) = traci.version().unwrap();
    assert_eq!(api, ids::TRACI_VERSION);
    assert!(version.contains("1.28"), "{version}");

    traci.step(1.0).unwrap();
    assert_eq!(traci.sim_time().unwrap(), 1.0);
    let departed = traci.departed().unwrap();
    assert_eq!(departed, vec!["car0".to_owned()]);

    // The subscription's own reply carries the current values (traci-rs drops it).
    let first = traci.subscribe_vehicle("car0", &[ids::VAR_ROAD_ID, ids::VAR_SPEED, ids::VAR_DISTANCE]).unwrap();
    assert_eq!(first.object, "car0");
    assert!(first.get(ids::VAR_ROAD_ID).and_then(Value::as_str).is_some_and(|r| !r.is_empty()), "{first:?}");

    let mut distance = 0.0;
    for t in 2..=10 {
        let results = traci.step(f64::from(t)).unwrap();
        let car0 = results.iter().find(|r| r.object == "car0").expect("subscribed values every step");
        let d = car0.get(ids::VAR_DISTANCE).and_then(Value::as_f64).unwrap();
        assert!(d >= distance, "distance only grows");
        distance = d;
    }
    assert!(distance > 10.0, "car0 drove {distance} m in 9 s");
    // Rebalancing reroutes with changeTarget; an unknown edge is SUMO's error, typed.
    assert!(matches!(traci.change_target("car0", "no-such-edge"), Err(TraciError::Sumo { .. })));
    traci.close().unwrap();
}

#[test]
fn sumo_errors_carry_sumos_message() {
    let (_dir, mut traci) = run_grid();
    let err = traci.vehicle_variable("no-such-car", ids::VAR_SPEED).unwrap_err();
    match err {
        TraciError::Sumo { command, message } => {
            assert_eq!(command, ids::CMD_GET_VEHICLE_VARIABLE);
            assert!(message.contains("no-such-car"), "{message}");
        }
        other => panic!("expected a SUMO error, got {other}"),
    }
    // The connection is still usable after an error.
    traci.step(0.0).unwrap();
    traci.close().unwrap();
}

#[test]
fn a_bad_sumo_configuration_is_a_launch_error_with_sumos_message() {
    let args = vec!["--net-file".to_owned(), "/nonexistent.net.xml".to_owned()];
    let err = TraciClient::launch(&sumo(), &args).unwrap_err();
    assert!(matches!(err, TraciError::Launch { .. }), "{err}");
    assert!(err.to_string().contains("nonexistent.net.xml"), "{err}");
}

#[test]
fn a_taxi_serves_a_reservation_dispatched_over_traci() {
    let dir = tempfile::tempdir().unwrap();
    let spec = GridSpec { avenues: 4, streets: 4, ..GridSpec::default() };
    let scenario = Scenario::default_grid(&sumo(), &spec, dir.path()).unwrap();
    let edges: Vec<&str> = scenario.network.edges().iter().map(|e| e.id.as_str()).collect();
    let (start, pickup, dropoff) = (edges[0], edges[edges.len() / 2], edges[edges.len() - 1]);
    let routes = dir.path().join("taxi.rou.xml");
    std::fs::write(
        &routes,
        format!(
            "<routes>\n  <vType id=\"taxi\" vClass=\"taxi\" personCapacity=\"3\" emissionClass=\"HBEFA3/PC_G_EU4\">\n    <param key=\"has.taxi.device\" value=\"true\"/>\n  </vType>\n  \
             <vehicle id=\"taxi0\" type=\"taxi\" depart=\"0\" line=\"taxi\"><route edges=\"{start}\"/></vehicle>\n  \
             <person id=\"p0\" depart=\"1\" departPos=\"5\"><ride from=\"{pickup}\" to=\"{dropoff}\" lines=\"taxi\"/></person>\n</routes>\n"
        ),
    )
    .unwrap();
    let args: Vec<String> = [
        "--net-file",
        &scenario.net_file.display().to_string(),
        "--route-files",
        &routes.display().to_string(),
        "--device.taxi.dispatch-algorithm",
        "traci",
        "--device.taxi.idle-algorithm",
        "stop",
    ]
    .iter()
    .map(|s| (*s).to_owned())
    .collect();
    let mut traci = TraciClient::launch(&sumo(), &args).unwrap();
    traci.step(5.0).unwrap();
    let open = traci.taxi_reservations(false).unwrap();
    assert_eq!(open.len(), 1, "{open:?}");
    let r = &open[0];
    assert_eq!((r.persons.as_slice(), r.from_edge.as_str(), r.to_edge.as_str()), (&["p0".to_owned()][..], pickup, dropoff));
    assert!(traci.edge_travel_time(pickup).unwrap() > 0.0);
    traci.dispatch_taxi("taxi0", &[r.id.as_str()]).unwrap();
    // SUMO drops the reservation once the taxi has served it.
    let mut served_at = None;
    for t in 6..=900 {
        traci.step(f64::from(t)).unwrap();
        if traci.taxi_reservations(false).unwrap().is_empty() {
            served_at = Some(t);
            break;
        }
    }
    assert!(served_at.is_some(), "the reservation was never completed");
    let err = traci.dispatch_taxi("taxi0", &["no-such-reservation"]).unwrap_err();
    assert!(matches!(err, TraciError::Sumo { .. }), "{err}");
    traci.close().unwrap();
}
