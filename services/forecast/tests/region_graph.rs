//! The region graph of a real network (SUMO's bundled Berlin net).
use star_forecast::{chebyshev_basis, region_weights, scaled_laplacian};
use star_roadnet::{Regions, RoadNetwork};

#[test]
fn berlin_regions_form_a_connected_symmetric_graph() {
    let home = std::env::var("SUMO_HOME")
        .expect("SUMO_HOME must point at SUMO 1.28 (scripts/bootstrap.sh sumo)");
    let net =
        RoadNetwork::load(std::path::Path::new(&home).join("tools/game/DRT/osm.net.xml")).unwrap();
    let regions = Regions::kmeans(&net, 13, 0).unwrap();
    let w = region_weights(&net, &regions).unwrap();
    assert_eq!(w.n, 13);
    for i in 0..13 {
        assert_eq!(w.get(i, i), 0.0);
        assert!(
            (0..13).any(|j| w.get(i, j) > 0.0),
            "region {i} has no road to another region"
        );
        for j in 0..13 {
            assert!(w.get(i, j) >= 0.0 && w.get(i, j) <= 1.0 && w.get(i, j) == w.get(j, i));
        }
    }
    // The scaled Laplacian's spectrum lies in [-1, 1]: every Chebyshev matrix stays bounded.
    let basis = chebyshev_basis(&scaled_laplacian(&w).unwrap(), 4).unwrap();
    for t in &basis {
        let max_row_sum = (0..13)
            .map(|i| (0..13).map(|j| t.get(i, j).abs()).sum::<f64>())
            .fold(0.0, f64::max);
        assert!(
            max_row_sum.is_finite() && max_row_sum < 13.0 + 1e-9,
            "{max_row_sum}"
        );
    }
}
