//! The TraCI client against a real SUMO 1.28 on a generated grid.
use star_sumo_bridge::traci::ids;
use star_sumo_bridge::{GridSpec, Scenario, SumoInstall, TraciClient, TraciError, Value};

fn sumo() -> SumoInstall {
    SumoInstall::from_env().expect("SUMO_HOME must point at SUMO 1.28 (scripts/bootstrap.sh sumo)")
}

/// A 4 × 4 grid with three cars crossing it; returns (dir, client).
fn run_grid() -> (tempfile::TempDir, TraciClient) {
    let dir = tempfile::tempdir().unwrap();
    let args = grid_args(dir.path());
    let client = TraciClient::launch(&sumo(), &args).unwrap();
    (dir, client)
}

/// SUMO's arguments for [`run_grid`]'s scenario, written into `dir`.
fn grid_args(dir: &std::path::Path) -> Vec<String> {
    let spec = GridSpec {
        avenues: 4,
        streets: 4,
        ..GridSpec::default()
    };
    let scenario = Scenario::default_grid(&sumo(), &spec, dir).unwrap();
    let edges: Vec<&str> = scenario
        .network
        .edges()
        .iter()
        .map(|e| e.id.as_str())
        .collect();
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
    let routes = dir.join("trips.rou.xml");
    std::fs::write(&routes, format!("<routes>\n{trips}</routes>\n")).unwrap();
    vec![
        "--net-file".to_owned(),
        scenario.net_file.display().to_string(),
        "--route-files".to_owned(),
        routes.display().to_string(),
        "--step-length".to_owned(),
        "1".to_owned(),
    ]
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
    let first = traci
        .subscribe_vehicle(
            "car0",
            &[ids::VAR_ROAD_ID, ids::VAR_SPEED, ids::VAR_DISTANCE],
        )
        .unwrap();
    assert_eq!(first.object, "car0");
    assert!(
        first
            .get(ids::VAR_ROAD_ID)
            .and_then(Value::as_str)
            .is_some_and(|r| !r.is_empty()),
        "{first:?}"
    );

    let mut distance = 0.0;
    for t in 2..=10 {
        let results = traci.step(f64::from(t)).unwrap();
        let car0 = results
            .iter()
            .find(|r| r.object == "car0")
            .expect("subscribed values every step");
        let d = car0.get(ids::VAR_DISTANCE).and_then(Value::as_f64).unwrap();
        assert!(d >= distance, "distance only grows");
        distance = d;
    }
    assert!(distance > 10.0, "car0 drove {distance} m in 9 s");
    // Rebalancing reroutes with changeTarget; an unknown edge is SUMO's error, typed.
    assert!(matches!(
        traci.change_target("car0", "no-such-edge"),
        Err(TraciError::Sumo { .. })
    ));
    traci.close().unwrap();
}

/// A loopback port nobody listens on (bound and released).
fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

#[test]
fn a_port_taken_before_sumo_binds_it_is_retried_on_another() {
    let dir = tempfile::tempdir().unwrap();
    // Another process holds this port (bound, not listening, so nothing answers on it): SUMO
    // exits with "Address already in use".
    let taken = socket2::Socket::new(socket2::Domain::IPV4, socket2::Type::STREAM, None).unwrap();
    taken
        .bind(&std::net::SocketAddr::from(([127, 0, 0, 1], 0)).into())
        .unwrap();
    let busy = taken.local_addr().unwrap().as_socket().unwrap().port();
    let free = free_port();
    let args = grid_args(dir.path());
    let only_busy = TraciClient::launch_on_ports(&sumo(), &args, [Ok(busy)]).unwrap_err();
    assert!(only_busy.port_taken(), "{only_busy}");
    let mut traci = TraciClient::launch_on_ports(&sumo(), &args, [Ok(busy), Ok(free)]).unwrap();
    traci.step(1.0).unwrap();
    traci.close().unwrap();
    // Any other failure is not retried: a missing network fails on the first port.
    let broken = vec![
        "--net-file".to_owned(),
        dir.path().join("missing.net.xml").display().to_string(),
    ];
    let e = TraciClient::launch_on_ports(&sumo(), &broken, [Ok(busy), Ok(free)]).unwrap_err();
    assert!(
        !e.port_taken() && e.to_string().contains("missing.net.xml"),
        "{e}"
    );
}

#[test]
fn a_port_another_server_listens_on_is_never_connected_to() {
    let dir = tempfile::tempdir().unwrap();
    // Another simulation's TraCI server took the port first: connecting to it would drive
    // its simulation (and this client would wait for ever on a server that never answers).
    let theirs = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    theirs.set_nonblocking(true).unwrap();
    let taken = theirs.local_addr().unwrap().port();
    let free = free_port();
    let args = grid_args(dir.path());
    let mut traci = TraciClient::launch_on_ports(&sumo(), &args, [Ok(taken), Ok(free)]).unwrap();
    traci.step(1.0).unwrap();
    traci.close().unwrap();
    assert_eq!(
        theirs.accept().map_err(|e| e.kind()).err(),
        Some(std::io::ErrorKind::WouldBlock),
        "the other server was connected to"
    );
}

#[test]
fn sumo_errors_carry_sumos_message() {
    let (_dir, mut traci) = run_grid();
    let err = traci
        .vehicle_variable("no-such-car", ids::VAR_SPEED)
        .unwrap_err();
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
    let (_scenario, mut traci, edges) = taxi_scenario(dir.path(), 1);
    let (pickup, dropoff) = (
        edges[edges.len() / 2].as_str(),
        edges[edges.len() - 1].as_str(),
    );
    traci.step(5.0).unwrap();
    let open = traci.taxi_reservations(false).unwrap();
    assert_eq!(open.len(), 1, "{open:?}");
    let r = &open[0];
    assert_eq!(
        (
            r.persons.as_slice(),
            r.from_edge.as_str(),
            r.to_edge.as_str()
        ),
        (&["p0".to_owned()][..], pickup, dropoff)
    );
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
    let err = traci
        .dispatch_taxi("taxi0", &["no-such-reservation"])
        .unwrap_err();
    assert!(matches!(err, TraciError::Sumo { .. }), "{err}");
    traci.close().unwrap();
}

/// One taxi, one person; the taxi device idles with `stop`.
fn taxi_scenario(
    dir: &std::path::Path,
    person_depart: u32,
) -> (Scenario, TraciClient, Vec<String>) {
    let spec = GridSpec {
        avenues: 4,
        streets: 4,
        ..GridSpec::default()
    };
    let scenario = Scenario::default_grid(&sumo(), &spec, dir).unwrap();
    let edges: Vec<String> = scenario
        .network
        .edges()
        .iter()
        .filter(|e| e.in_main_component)
        .map(|e| e.id.clone())
        .collect();
    let routes = dir.join("taxi.rou.xml");
    std::fs::write(
        &routes,
        format!(
            "<routes>\n  <vType id=\"taxi\" vClass=\"taxi\" personCapacity=\"3\" emissionClass=\"HBEFA3/PC_G_EU4\"><param key=\"has.taxi.device\" value=\"true\"/></vType>\n  \
             <vehicle id=\"taxi0\" type=\"taxi\" depart=\"0\" line=\"taxi\"><route edges=\"{}\"/></vehicle>\n  \
             <person id=\"p0\" depart=\"{person_depart}\" departPos=\"5\"><ride from=\"{}\" to=\"{}\" lines=\"taxi\"/></person>\n</routes>\n",
            edges[0],
            edges[edges.len() / 2],
            edges[edges.len() - 1]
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
    let traci = TraciClient::launch(&sumo(), &args).unwrap();
    (scenario, traci, edges)
}

#[test]
fn batched_reads_equal_single_reads() {
    let (_dir, mut traci) = run_grid();
    traci.step(6.0).unwrap();
    let edges: Vec<String> = edge_ids(&mut traci);
    let refs: Vec<&str> = edges.iter().map(String::as_str).collect();
    let batched = traci
        .get_many_f64(
            ids::CMD_GET_EDGE_VARIABLE,
            ids::VAR_CURRENT_TRAVELTIME,
            &refs,
        )
        .unwrap();
    assert_eq!(batched.len(), edges.len());
    for (edge, t) in edges.iter().zip(&batched) {
        assert_eq!(traci.edge_travel_time(edge).unwrap(), *t, "{edge}");
    }
    // The three cars are counted on the edges they drive on (none on a junction here).
    let counts = traci
        .get_many_f64(
            ids::CMD_GET_EDGE_VARIABLE,
            ids::LAST_STEP_VEHICLE_NUMBER,
            &refs,
        )
        .unwrap();
    let mut expected = vec![0.0; edges.len()];
    for car in ["car0", "car1", "car2"] {
        let road = traci.vehicle_variable(car, ids::VAR_ROAD_ID).unwrap();
        if let Some(i) = edges.iter().position(|e| Some(e.as_str()) == road.as_str()) {
            expected[i] += 1.0;
        }
    }
    assert_eq!(counts, expected);
    // One unknown object fails the batch with SUMO's message, and the connection survives.
    let err = traci
        .get_many_f64(
            ids::CMD_GET_EDGE_VARIABLE,
            ids::VAR_CURRENT_TRAVELTIME,
            &[refs[0], "no-such-edge"],
        )
        .unwrap_err();
    assert!(
        matches!(&err, TraciError::Sumo { message, .. } if message.contains("no-such-edge")),
        "{err}"
    );
    traci.step(7.0).unwrap();
    traci.close().unwrap();
}

/// The ids of the grid's edges, as SUMO lists them.
fn edge_ids(traci: &mut TraciClient) -> Vec<String> {
    const ID_LIST: u8 = 0x00;
    match traci
        .get_many(ids::CMD_GET_EDGE_VARIABLE, ID_LIST, &[""])
        .unwrap()
        .remove(0)
    {
        Value::StringList(l) => l.into_iter().filter(|e| !e.starts_with(':')).collect(),
        other => panic!("{other:?}"),
    }
}

#[test]
fn an_idle_taxi_is_rebalanced_and_a_dispatch_overrides_its_parking_stop() {
    let dir = tempfile::tempdir().unwrap();
    let (_scenario, mut traci, edges) = taxi_scenario(dir.path(), 400);
    traci.step(30.0).unwrap();
    let state = |t: &mut TraciClient| t.vehicle_variable("taxi0", ids::VAR_STOPSTATE).unwrap();
    assert!(
        matches!(state(&mut traci), Value::Int(s) if s & 1 == 1),
        "idle taxis park where they are"
    );
    let target = &edges[edges.len() - 2];
    traci.change_target("taxi0", target).unwrap();
    traci
        .set_parking_stop("taxi0", target, 10.0, 86_400.0)
        .unwrap();
    traci.resume("taxi0").unwrap();
    let mut arrived = false;
    for t in 31..=390 {
        traci.step(f64::from(t)).unwrap();
        let road = traci.vehicle_variable("taxi0", ids::VAR_ROAD_ID).unwrap();
        if road.as_str() == Some(target.as_str())
            && matches!(state(&mut traci), Value::Int(s) if s & 1 == 1)
        {
            arrived = true;
            break;
        }
    }
    assert!(
        arrived,
        "the taxi reached and parked at its rebalancing target"
    );
    traci.step(401.0).unwrap();
    let reservation = traci.taxi_reservations(false).unwrap().remove(0);
    traci
        .dispatch_taxi("taxi0", &[reservation.id.as_str()])
        .unwrap();
    let mut picked_up = false;
    for t in 402..=900 {
        traci.step(f64::from(t)).unwrap();
        if traci
            .taxi_reservations(false)
            .unwrap()
            .iter()
            .any(|r| r.state & 8 != 0)
        {
            picked_up = true;
            break;
        }
    }
    assert!(
        picked_up,
        "dispatchTaxi replaced the parking stop and the taxi picked the person up"
    );
    traci.close().unwrap();
}

#[test]
fn a_removed_person_leaves_the_reservations() {
    let dir = tempfile::tempdir().unwrap();
    let (_scenario, mut traci, _edges) = taxi_scenario(dir.path(), 1);
    traci.step(3.0).unwrap();
    assert_eq!(traci.taxi_reservations(false).unwrap().len(), 1);
    traci.remove_person("p0").unwrap();
    traci.step(4.0).unwrap();
    assert!(traci.taxi_reservations(false).unwrap().is_empty());
    assert!(matches!(
        traci.remove_person("p0"),
        Err(TraciError::Sumo { .. })
    ));
    traci.close().unwrap();
}

#[test]
fn find_route_gives_sumos_travel_time_close_to_the_free_flow_path() {
    let dir = tempfile::tempdir().unwrap();
    let spec = GridSpec {
        avenues: 4,
        streets: 4,
        ..GridSpec::default()
    };
    let scenario = Scenario::default_grid(&sumo(), &spec, dir.path()).unwrap();
    let routes = dir.path().join("empty.rou.xml");
    std::fs::write(&routes, "<routes/>\n").unwrap();
    let args: Vec<String> = [
        "--net-file",
        &scenario.net_file.display().to_string(),
        "--route-files",
        &routes.display().to_string(),
    ]
    .iter()
    .map(|s| (*s).to_owned())
    .collect();
    let mut traci = TraciClient::launch(&sumo(), &args).unwrap();
    traci.step(1.0).unwrap();
    let net = std::sync::Arc::new(star_roadnet::RoadNetwork::load(&scenario.net_file).unwrap());
    let free_flow =
        star_roadnet::LazyTravelTimes::new(std::sync::Arc::clone(&net), net.free_flow());
    let (from, to) = (0, net.edges().len() - 1);
    let ours = net
        .travel_time(
            &free_flow,
            (star_roadnet::EdgeIdx(from as u32), 0.0),
            (star_roadnet::EdgeIdx(to as u32), net.edges()[to].length_m),
        )
        .expect("the grid is strongly connected");
    let sumo_s = traci
        .find_route_time(
            &net.edges()[from].id,
            &net.edges()[to].id,
            "DEFAULT_VEHTYPE",
        )
        .unwrap()
        .expect("a route");
    // An empty network: SUMO's estimate is a free-flow time too (ours adds expected signal
    // waits, SUMO's its internal junction lanes), so the two are of one size, not equal.
    assert!(
        sumo_s >= 0.5 * ours && sumo_s <= 1.6 * ours,
        "SUMO {sumo_s} s, ours {ours} s"
    );
    let err = traci
        .find_route_time("no-such-edge", &net.edges()[to].id, "DEFAULT_VEHTYPE")
        .unwrap_err();
    assert!(
        matches!(&err, TraciError::Sumo { message, .. } if message.contains("no-such-edge")),
        "{err}"
    );
    traci.close().unwrap();
}
