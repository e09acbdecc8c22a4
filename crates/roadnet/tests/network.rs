mod common;

use petgraph::graph::{DiGraph, NodeIndex};
use proptest::prelude::*;
use star_roadnet::*;
use std::collections::HashMap;

fn load_grid(via: bool) -> RoadNetwork {
    RoadNetwork::from_xml(
        "grid.net.xml",
        &common::grid_net(3, 4, via),
        VehicleClass::TAXI,
    )
    .expect("grid loads")
}

/// Independent shortest times: petgraph's Dijkstra over an explicitly built line graph where
/// the weight of (u → v) is u's traversal time plus the junction time.
fn independent_times(net: &RoadNetwork) -> Vec<Vec<f64>> {
    let n = net.edges().len();
    let mut g = DiGraph::<(), f64>::new();
    let nodes: Vec<NodeIndex> = (0..n).map(|_| g.add_node(())).collect();
    let via_time = |c: &Connection| c.via.map_or(0.0, |(len, speed)| len / speed);
    for c in net.connections() {
        let w = net.edge(c.from).length_m / net.edge(c.from).speed_mps + via_time(c);
        g.add_edge(nodes[c.from.index()], nodes[c.to.index()], w);
    }
    (0..n)
        .map(|a| {
            let mut row = vec![f64::INFINITY; n];
            for c in net.connections().iter().filter(|c| c.from.index() == a) {
                let dist = petgraph::algo::dijkstra(&g, nodes[c.to.index()], None, |e| *e.weight());
                for (node, d) in dist {
                    row[node.index()] = row[node.index()].min(via_time(c) + d);
                }
            }
            row
        })
        .collect()
}

#[test]
fn shortest_times_match_an_independent_dijkstra() {
    for via in [false, true] {
        let net = load_grid(via);
        let expected = independent_times(&net);
        let table = TravelTimeTable::build(&net, net.free_flow()).unwrap();
        for a in 0..net.edges().len() {
            for b in 0..net.edges().len() {
                let got = table
                    .edge_to_edge_s(EdgeIdx(a as u32), EdgeIdx(b as u32))
                    .map_or(f64::INFINITY, f64::from);
                assert!(
                    (got - expected[a][b]).abs() < 1e-3,
                    "via={via} {a}->{b}: {got} vs {}",
                    expected[a][b]
                );
            }
        }
    }
}

#[test]
fn the_nearest_accepted_edge_is_the_one_an_independent_dijkstra_puts_first() {
    let net = load_grid(true);
    let expected = independent_times(&net);
    let n = net.edges().len();
    let weights = net.free_flow();
    for a in 0..n {
        let source = EdgeIdx(a as u32);
        // Accept every third edge (never the source): the nearest of them within the radius.
        let accepted = |e: EdgeIdx| e.index() % 3 == 1 && e != source;
        let best = (0..n)
            .filter(|&b| accepted(EdgeIdx(b as u32)))
            .map(|b| expected[a][b])
            .fold(f64::INFINITY, f64::min);
        let found = nearest_by_time(&net, &weights, source, 1e9, accepted).expect("reachable");
        assert!((f64::from(found.1) - best).abs() < 1e-3, "{a}: {found:?} vs {best}");
        assert!((expected[a][found.0.index()] - best).abs() < 1e-3);
        // Within a radius below the nearest: nothing.
        assert_eq!(nearest_by_time(&net, &weights, source, (best * 0.99) as f32, accepted), None);
        // The source itself, when accepted, at 0.
        assert_eq!(nearest_by_time(&net, &weights, source, 0.0, |_| true), Some((source, 0.0)));
    }
}

#[test]
fn reversed_paths_take_the_same_time_on_a_symmetric_network() {
    let net = load_grid(false);
    let table = TravelTimeTable::build(&net, net.free_flow()).unwrap();
    let reverse: HashMap<EdgeIdx, EdgeIdx> =
        net.edges()
            .iter()
            .enumerate()
            .map(|(i, e)| {
                let twin = net.edges().iter().position(|t| {
                    t.from_junction == e.to_junction && t.to_junction == e.from_junction
                });
                (
                    EdgeIdx(i as u32),
                    EdgeIdx(twin.expect("every street is two-way") as u32),
                )
            })
            .collect();
    for a in 0..net.edges().len() as u32 {
        for b in 0..net.edges().len() as u32 {
            let (a, b) = (EdgeIdx(a), EdgeIdx(b));
            if a == b || reverse[&a] == b {
                continue;
            }
            // end of a → start of b  mirrors  end of rev(b) → start of rev(a).
            let forward = table.edge_to_edge_s(a, b).unwrap();
            let backward = table.edge_to_edge_s(reverse[&b], reverse[&a]).unwrap();
            assert!(
                (forward - backward).abs() < 1e-3,
                "{a:?}->{b:?}: {forward} vs {backward}"
            );
        }
    }
}

#[test]
fn route_follows_arcs_and_agrees_with_the_table() {
    let net = load_grid(true);
    let weights = net.free_flow();
    let table = TravelTimeTable::build(&net, weights.clone()).unwrap();
    for (a, b) in [(0u32, 5u32), (3, 17), (10, 10), (21, 2)] {
        let (a, b) = (EdgeIdx(a), EdgeIdx(b));
        let route = net
            .route(&weights, a, b)
            .expect("grid is strongly connected");
        assert_eq!(route.edges.first(), Some(&a));
        assert_eq!(route.edges.last(), Some(&b));
        for w in route.edges.windows(2) {
            assert!(
                net.arcs(w[0]).iter().any(|arc| arc.to == w[1]),
                "{:?} does not lead to {:?}",
                w[0],
                w[1]
            );
        }
        assert!((route.time_s - f64::from(table.edge_to_edge_s(a, b).unwrap())).abs() < 1e-3);
        assert!((route.co2_g - f64::from(table.edge_to_edge_co2_g(a, b).unwrap())).abs() < 1e-2);
    }
}

#[test]
fn live_travel_times_change_routes_and_co2() {
    let net = load_grid(false);
    let free = TravelTimeTable::build(&net, net.free_flow()).unwrap();
    let (a, b) = (EdgeIdx(0), EdgeIdx(9));
    let route = net.route(&net.free_flow(), a, b).unwrap();
    // Jam the middle of the fastest path: the time must rise, never fall.
    let jammed_edge = route.edges[route.edges.len() / 2];
    let live = EdgeWeights::with_live_times(&net, &[(jammed_edge, 10_000.0)]).unwrap();
    let jammed = TravelTimeTable::build(&net, live).unwrap();
    assert!(jammed.edge_to_edge_s(a, b).unwrap() > free.edge_to_edge_s(a, b).unwrap());
    assert!(EdgeWeights::with_live_times(&net, &[(jammed_edge, -1.0)]).is_err());
}

#[test]
fn route_length_adds_partial_edges_to_the_edges_between() {
    let net = load_grid(false);
    let weights = net.free_flow();
    let e = EdgeIdx(0);
    let len = net.edge(e).length_m;
    assert_eq!(net.route_length_m(&weights, (e, 10.0), (e, 30.0)), Some(20.0));
    let (a, b) = (EdgeIdx(3), EdgeIdx(17));
    let route = net.route(&weights, a, b).unwrap();
    let inner: f64 = route.edges[1..route.edges.len() - 1]
        .iter()
        .map(|&x| net.edge(x).length_m)
        .sum();
    let got = net.route_length_m(&weights, (a, 5.0), (b, 7.0)).unwrap();
    let expected = net.edge(a).length_m - 5.0 + inner + 7.0;
    assert!((got - expected).abs() < 1e-9, "{got} vs {expected}");
    // Behind on the same edge: around a loop, longer than the edge itself.
    assert!(net.route_length_m(&weights, (e, len / 2.0), (e, 0.0)).unwrap() > len / 2.0);
}

#[test]
fn position_travel_time_adds_partial_edges() {
    let net = load_grid(false);
    let table = TravelTimeTable::build(&net, net.free_flow()).unwrap();
    let e = EdgeIdx(0);
    let edge = net.edge(e);
    let t = edge.free_flow_time_s();
    // Ahead on the same edge: just the stretch between.
    let ahead = net
        .travel_time(&table, (e, 0.0), (e, edge.length_m / 2.0))
        .unwrap();
    assert!((ahead - t / 2.0).abs() < 1e-6);
    // Behind on the same edge: around the shortest loop.
    let behind = net
        .travel_time(&table, (e, edge.length_m / 2.0), (e, 0.0))
        .unwrap();
    let loop_time = f64::from(table.edge_to_edge_s(e, e).unwrap());
    assert!((behind - (t / 2.0 + loop_time)).abs() < 1e-3);
}

#[test]
fn malformed_networks_name_file_line_and_element() {
    let good = common::grid_net(2, 2, false);
    let bad_length = good.replacen("length=\"", "length=\"x", 1);
    let err = RoadNetwork::from_xml("bad.net.xml", &bad_length, VehicleClass::TAXI)
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with("bad.net.xml:5: <lane id=\"E0_0\">"),
        "{err}"
    );
    assert!(err.contains("'length'"), "{err}");

    let missing_from = good.replacen("from=\"J0_0\" ", "", 1);
    let err = RoadNetwork::from_xml("bad.net.xml", &missing_from, VehicleClass::TAXI)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("<edge id=\"E0\">") && err.contains("missing attribute 'from'"),
        "{err}"
    );

    let unknown_edge = good.replacen("<connection from=\"E0\"", "<connection from=\"nowhere\"", 1);
    let err = RoadNetwork::from_xml("bad.net.xml", &unknown_edge, VehicleClass::TAXI)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("<connection>") && err.contains("unknown 'from' edge 'nowhere'"),
        "{err}"
    );

    let broken_xml = good.replacen("</edge>", "</edgy>", 1);
    let err = RoadNetwork::from_xml("bad.net.xml", &broken_xml, VehicleClass::TAXI).unwrap_err();
    assert!(matches!(err, NetworkError::Xml { line: 6, .. }), "{err}");

    let err = RoadNetwork::from_xml("routes.xml", "<routes/>", VehicleClass::TAXI)
        .unwrap_err()
        .to_string();
    assert!(err.contains("no <net> element"), "{err}");

    let err = RoadNetwork::load("/nonexistent/x.net.xml")
        .unwrap_err()
        .to_string();
    assert!(err.contains("/nonexistent/x.net.xml"), "{err}");
}

#[test]
fn nearest_edge_finds_the_edge_under_a_point() {
    let net = load_grid(false);
    for (i, edge) in net.edges().iter().enumerate() {
        let mid = edge.midpoint();
        let (found, offset) = net.nearest_edge(mid).unwrap();
        // Both directions of a street share its geometry here, so either may come back.
        let f = net.edge(found);
        assert!(
            found.index() == i
                || (f.from_junction == edge.to_junction && f.to_junction == edge.from_junction)
        );
        assert!(
            (offset - f.length_m / 2.0).abs() < 1e-6,
            "{offset} vs {}",
            f.length_m / 2.0
        );
    }
}

#[test]
fn regions_partition_the_grid_deterministically() {
    let net = load_grid(false);
    let a = Regions::kmeans(&net, 4, 7).unwrap();
    let b = Regions::kmeans(&net, 4, 7).unwrap();
    assert_eq!(a.count(), 4);
    for r in a.iter() {
        assert!(!a.members(r).is_empty());
        assert_eq!(a.members(r), b.members(r));
        assert_eq!(a.of_edge(a.representative_edge(r)), Some(r));
    }
    assert_eq!(
        a.iter().map(|r| a.members(r).len()).sum::<usize>(),
        net.edges().len()
    );
    assert!(Regions::kmeans(&net, 0, 7).is_err());
    assert!(Regions::kmeans(&net, 10_000, 7).is_err());
}

/// A checkpoint names its network and regions by fingerprint and centroids: the same load
/// agrees with itself, regions rebuilt around their own centroids are the same partition,
/// and another seed or network differs.
#[test]
fn fingerprints_tell_networks_and_partitions_apart() {
    let net = load_grid(false);
    assert_eq!(net.fingerprint(), load_grid(false).fingerprint());
    assert!(net.fingerprint().starts_with("sha256:"));
    let regions = Regions::kmeans(&net, 4, 7).unwrap();
    let centroids: Vec<Point> = regions.iter().map(|r| regions.centroid(r)).collect();
    let again = Regions::around(&net, &centroids).unwrap();
    assert_eq!(again.fingerprint(&net), regions.fingerprint(&net));
    for r in regions.iter() {
        assert_eq!(again.members(r), regions.members(r));
    }
    let other_seed = Regions::kmeans(&net, 4, 8).unwrap();
    assert_ne!(other_seed.fingerprint(&net), regions.fingerprint(&net));
    assert!(Regions::around(&net, &[]).is_err());
    let wider = RoadNetwork::from_xml(
        "wider.net.xml",
        &common::grid_net(3, 5, false),
        VehicleClass::TAXI,
    )
    .unwrap();
    assert_ne!(wider.fingerprint(), net.fingerprint(), "another network");
}

/// The same streets with other speed limits (a street-friction network) keep the network's
/// fingerprint, which a checkpoint checks, but not its timing fingerprint, which the planner's
/// cached calibration is filed under.
#[test]
fn other_speed_limits_change_only_the_timing_fingerprint() {
    let net = load_grid(false);
    let xml = common::grid_net(3, 4, false);
    assert!(xml.contains(" speed=\""), "the grid has lane speeds");
    let slower = RoadNetwork::from_xml("slower.net.xml", &xml.replace(" speed=\"", " speed=\"1"), VehicleClass::TAXI)
        .unwrap();
    assert_eq!(slower.fingerprint(), net.fingerprint());
    assert_ne!(slower.timing_fingerprint(), net.timing_fingerprint());
    assert_eq!(net.timing_fingerprint(), load_grid(false).timing_fingerprint());
    assert_ne!(net.timing_fingerprint(), net.fingerprint());
}

fn check_real_network(net: &std::sync::Arc<RoadNetwork>, orig_boundary: [f64; 4]) {
    let summary = net.summary();
    assert!(
        summary.main_component_edges > summary.routable_edges / 2,
        "{summary}"
    );
    let regions = Regions::kmeans(net, Regions::DEFAULT_COUNT, 42).unwrap();
    assert_eq!(regions.count(), 13);
    for r in regions.iter() {
        assert!(!regions.members(r).is_empty(), "region {r:?} is empty");
    }
    // Every junction of the network lies inside the origBoundary it declares (lon/lat), within ~100 m.
    let [lon0, lat0, lon1, lat1] = orig_boundary;
    for j in net.junctions().iter().step_by(50) {
        let ll = net.to_lon_lat(j.position).unwrap();
        assert!(
            (lon0 - 1e-3..=lon1 + 1e-3).contains(&ll.lon)
                && (lat0 - 1e-3..=lat1 + 1e-3).contains(&ll.lat),
            "{ll:?}"
        );
        let back = net.from_lon_lat(ll).unwrap();
        assert!((back.x - j.position.x).abs() < 0.01 && (back.y - j.position.y).abs() < 0.01);
    }
    // Main-component edges reach each other.
    let lazy = LazyTravelTimes::new(std::sync::Arc::clone(net), net.free_flow());
    let main: Vec<EdgeIdx> = (0..net.edges().len() as u32)
        .map(EdgeIdx)
        .filter(|e| net.edge(*e).in_main_component)
        .collect();
    for w in main
        .chunks(main.len() / 20)
        .map(|c| c[0])
        .collect::<Vec<_>>()
        .windows(2)
    {
        assert!(lazy.edge_to_edge_s(w[0], w[1]).is_some());
    }
}

#[test]
fn loads_lower_manhattan() {
    let Some(path) = common::lower_manhattan() else {
        return;
    };
    let net = std::sync::Arc::new(RoadNetwork::load(&path).unwrap());
    assert_eq!(net.edges().len(), 5299);
    check_real_network(&net, [-74.021132, 40.681790, -73.954072, 40.750307]);
}

#[test]
fn loads_sumo_berlin() {
    let Some(path) = common::berlin() else { return };
    let net = std::sync::Arc::new(RoadNetwork::load(&path).unwrap());
    // Mostly footpaths and rail: taxis may use about 740 of its 1,943 normal edges.
    assert_eq!(net.edges().len(), 1943, "{}", net.summary());
    assert!(net.summary().routable_edges > 500, "{}", net.summary());
    check_real_network(&net, [13.453860, 52.424406, 13.575739, 52.459757]);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// The lazy oracle, the all-pairs table and a fresh single-pair search agree.
    #[test]
    fn oracles_agree(a in 0u32..34, b in 0u32..34, jam in 1.0f64..50.0) {
        let net = std::sync::Arc::new(load_grid(true));
        let live = EdgeWeights::with_live_times(&net, &[(EdgeIdx(3), jam * 20.0)]).unwrap();
        let table = TravelTimeTable::build(&net, live.clone()).unwrap();
        let lazy = LazyTravelTimes::new(std::sync::Arc::clone(&net), live.clone());
        let (a, b) = (EdgeIdx(a), EdgeIdx(b));
        prop_assert_eq!(table.edge_to_edge_s(a, b), lazy.edge_to_edge_s(a, b));
        prop_assert_eq!(table.edge_to_edge_co2_g(a, b), lazy.edge_to_edge_co2_g(a, b));
        let route = net.route(&live, a, b).unwrap();
        prop_assert!((route.time_s - f64::from(table.edge_to_edge_s(a, b).unwrap())).abs() < 1e-3);
    }
}

/// A geo-referenced two-way street in Lower Manhattan's UTM zone: eastbound `a` on the
/// south side, westbound `-a` on the north side, 3.2 m apart.
fn two_way_street(projected: bool) -> RoadNetwork {
    let location = if projected {
        r#"<location netOffset="-583000.00,-4507000.00" convBoundary="0,0,100,5" origBoundary="-74.02,40.70,-74.01,40.71" projParameter="+proj=utm +zone=18 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>"#
    } else {
        r#"<location netOffset="0,0" convBoundary="0,0,100,5" origBoundary="0,0,100,5" projParameter="!"/>"#
    };
    let xml = format!(
        r#"<net>{location}
  <edge id="a" from="j0" to="j1"><lane id="a_0" index="0" speed="10" length="100" shape="0,-1.6 100,-1.6"/></edge>
  <edge id="-a" from="j1" to="j0"><lane id="-a_0" index="0" speed="10" length="100" shape="100,1.6 0,1.6"/></edge>
  <junction id="j0" type="priority" x="0" y="0"/><junction id="j1" type="priority" x="100" y="0"/>
  <connection from="a" to="-a" fromLane="0" toLane="0"/><connection from="-a" to="a" fromLane="0" toLane="0"/>
</net>"#
    );
    RoadNetwork::from_xml("street.net.xml", &xml, VehicleClass::TAXI).unwrap()
}

#[test]
fn gps_points_match_the_edge_in_their_heading_and_far_ones_are_refused() {
    let net = two_way_street(true);
    // 0.5 m north of the centre line: nearer the westbound lane, but heading east.
    let (lat, lon) = {
        let ll = net
            .to_lon_lat(star_roadnet::Point { x: 40.0, y: 0.5 })
            .unwrap();
        (ll.lat, ll.lon)
    };
    assert!(
        (40.6..40.8).contains(&lat) && (-74.1..-73.9).contains(&lon),
        "{lat}, {lon}"
    );
    let (edge, offset) = net.match_to_edge(lat, lon, Some(90.0), 50.0).unwrap();
    assert_eq!(edge, "a", "eastbound for a vehicle heading east");
    assert!((offset - 40.0).abs() < 0.5, "{offset}");
    let (edge, offset) = net.match_to_edge(lat, lon, Some(275.0), 50.0).unwrap();
    assert_eq!(edge, "-a", "westbound for a vehicle heading west");
    assert!((offset - 60.0).abs() < 0.5, "{offset}");
    assert_eq!(
        net.match_to_edge(lat, lon, None, 50.0).unwrap().0,
        "-a",
        "the nearest"
    );
    // An edge's point comes back to the same place on it.
    let (lat, lon) = net.lat_lon_on_edge("a", Some(25.0)).unwrap();
    let (edge, offset) = net.match_to_edge(lat, lon, Some(90.0), 50.0).unwrap();
    assert_eq!(edge, "a");
    assert!((offset - 25.0).abs() < 0.01, "{offset}");
    let far = net
        .to_lon_lat(star_roadnet::Point { x: 50.0, y: 300.0 })
        .unwrap();
    let err = net
        .match_to_edge(far.lat, far.lon, None, 50.0)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("298 m from the nearest drivable edge"),
        "{err}"
    );
    let flat = two_way_street(false);
    let err = flat.match_to_edge(lat, lon, None, 50.0).unwrap_err();
    assert_eq!(err, star_roadnet::MatchError::NotGeoReferenced);
    let err = err.to_string();
    assert!(err.contains("not geo-referenced"), "{err}");
    assert_eq!(flat.lat_lon_on_edge("a", None), None);
}
