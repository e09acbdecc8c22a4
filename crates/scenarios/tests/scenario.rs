//! The default scenario, built with the real netgenerate/netconvert.
use star_roadnet::{EdgeIdx, Regions};
use star_scenarios::{GridSpec, Scenario};
use star_traci::sumo::SumoInstall;

fn sumo() -> SumoInstall {
    SumoInstall::from_env().expect("SUMO_HOME must point at SUMO 1.28 (scripts/bootstrap.sh sumo)")
}

#[test]
fn default_grid_is_one_way_inside_two_way_outside_and_strongly_connected() {
    let dir = tempfile::tempdir().unwrap();
    let spec = GridSpec {
        avenues: 5,
        streets: 6,
        ..GridSpec::default()
    };
    let scenario = Scenario::default_grid(&sumo(), &spec, dir.path()).unwrap();
    let net = &scenario.network;
    // Segments: avenues 5 × 5, streets 6 × 4. Interior lines one-way, perimeter two-way.
    let perimeter = 2 * 5 + 2 * 4;
    let interior = (5 * 5 + 6 * 4) - perimeter;
    assert_eq!(
        net.edges().len(),
        2 * perimeter + interior,
        "{}",
        net.summary()
    );
    let summary = net.summary();
    assert_eq!(
        summary.main_component_edges, summary.edges,
        "every edge reaches every other: {summary}"
    );
    // Adjacent interior avenues run in opposite directions.
    let heading = |x: f64| {
        net.edges()
            .iter()
            .find(|e| (e.shape()[0].x - x).abs() < 5.0 && (e.shape()[1].x - x).abs() < 5.0)
            .map(|e| e.shape()[1].y > e.shape()[0].y)
            .expect("an avenue segment")
    };
    assert_ne!(
        heading(spec.avenue_spacing_m),
        heading(2.0 * spec.avenue_spacing_m)
    );
    let regions = Regions::kmeans(net, Regions::DEFAULT_COUNT, 1).unwrap();
    assert!(regions.iter().all(|r| !regions.members(r).is_empty()));
    assert!(net.edge(EdgeIdx(0)).speed_mps > 13.0);
}

#[test]
fn rejects_a_degenerate_grid() {
    let dir = tempfile::tempdir().unwrap();
    let spec = GridSpec {
        avenues: 2,
        ..GridSpec::default()
    };
    let err = Scenario::default_grid(&sumo(), &spec, dir.path()).unwrap_err();
    assert!(err.to_string().contains("at least 3 avenues"), "{err}");
}

#[test]
fn missing_sumo_is_a_clear_error() {
    let err = SumoInstall::at("/nonexistent-sumo").unwrap_err();
    assert!(
        err.to_string().contains("scripts/bootstrap.sh sumo"),
        "{err}"
    );
}
