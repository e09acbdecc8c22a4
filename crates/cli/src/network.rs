use anyhow::Context as _;
use star_roadnet::{Regions, RoadNetwork, VehicleClass};
use std::path::PathBuf;
use std::time::Instant;

#[derive(Debug, clap::Args)]
pub struct NetworkArgs {
    /// A SUMO `.net.xml` or `.net.xml.gz`.
    pub file: PathBuf,
    /// Vehicle class to route for.
    #[arg(long, default_value = "taxi")]
    pub vclass: String,
    /// Regions (K) for the k-means partition.
    #[arg(long, default_value_t = Regions::DEFAULT_COUNT)]
    pub regions: usize,
    /// Seed of the k-means partition.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
}

pub fn run(args: NetworkArgs) -> anyhow::Result<()> {
    let class = VehicleClass::parse(&args.vclass)
        .with_context(|| format!("--vclass: unknown SUMO vehicle class '{}'", args.vclass))?;
    let started = Instant::now();
    let net = RoadNetwork::load_for(&args.file, class)?;
    println!(
        "{}: loaded in {:.2} s",
        args.file.display(),
        started.elapsed().as_secs_f64()
    );
    let regions = Regions::kmeans(&net, args.regions, args.seed)?;
    print_network(&net, &regions)
}

/// The summary `star network` and `star sim` print.
pub fn print_network(net: &RoadNetwork, partition: &Regions) -> anyhow::Result<()> {
    println!("network: {}", net.summary());
    if let Some(projection) = net.projection() {
        println!("projection: {}", projection.definition());
    }
    println!(
        "{:>6} {:>7} {:>9} {:>11}  {}",
        "region", "edges", "km", "centroid", "rebalancing target"
    );
    for r in partition.iter() {
        let members = partition.members(r);
        let km: f64 = members.iter().map(|e| net.edge(*e).length_m).sum::<f64>() / 1000.0;
        let c = partition.centroid(r);
        let location = match net.to_lon_lat(c) {
            Ok(ll) => format!("{:.5},{:.5}", ll.lon, ll.lat),
            Err(_) => format!("{:.0},{:.0}", c.x, c.y),
        };
        println!(
            "{:>6} {:>7} {:>9.2} {:>11}  {}",
            r.0,
            members.len(),
            km,
            location,
            net.edge(partition.representative_edge(r)).id
        );
    }
    Ok(())
}
