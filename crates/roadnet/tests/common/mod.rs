//! Locating the real data the tests load.
use std::path::PathBuf;

/// `$STAR_DATA_DIR`, else `../shared/data` beside the checkout.
pub fn data_dir() -> PathBuf {
    std::env::var_os("STAR_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"))
}

/// A file that may be absent on a user's machine. CI sets `STAR_REQUIRE_DATA=1`, which turns
/// an absent file into a failure instead of a skipped check.
pub fn optional_file(path: PathBuf, what: &str) -> Option<PathBuf> {
    if path.exists() {
        return Some(path);
    }
    assert!(
        std::env::var_os("STAR_REQUIRE_DATA").is_none(),
        "{what} not found at {}",
        path.display()
    );
    eprintln!(
        "skipping: {what} not found at {} (set STAR_DATA_DIR / SUMO_HOME)",
        path.display()
    );
    None
}

pub fn lower_manhattan() -> Option<PathBuf> {
    optional_file(
        data_dir().join("lower-manhattan/osm.net.xml.gz"),
        "the Lower Manhattan network",
    )
}

pub fn berlin() -> Option<PathBuf> {
    let sumo_home = std::env::var_os("SUMO_HOME")
        .map(PathBuf::from)
        .unwrap_or_default();
    optional_file(
        sumo_home.join("tools/game/DRT/osm.net.xml"),
        "SUMO's Berlin DRT network ($SUMO_HOME)",
    )
}

/// A hand-made `rows × cols` grid: two-way edges between neighbouring junctions, every turn
/// allowed except U-turns. `via` adds a 10 m internal lane at 5 m/s to each connection.
pub fn grid_net(rows: usize, cols: usize, via: bool) -> String {
    let mut edges = Vec::new();
    let junction = |r: usize, c: usize| format!("J{r}_{c}");
    for r in 0..rows {
        for c in 0..cols {
            if c + 1 < cols {
                edges.push((junction(r, c), junction(r, c + 1), (r, c), (r, c + 1)));
                edges.push((junction(r, c + 1), junction(r, c), (r, c + 1), (r, c)));
            }
            if r + 1 < rows {
                edges.push((junction(r, c), junction(r + 1, c), (r, c), (r + 1, c)));
                edges.push((junction(r + 1, c), junction(r, c), (r + 1, c), (r, c)));
            }
        }
    }
    let mut xml = String::from("<?xml version=\"1.0\"?>\n<net version=\"1.20\">\n");
    xml.push_str("    <location netOffset=\"0.00,0.00\" convBoundary=\"0,0,1000,1000\" origBoundary=\"0,0,1000,1000\" projParameter=\"!\"/>\n");
    let mut internal = String::new();
    let mut connections = String::new();
    for (i, (from, to, a, b)) in edges.iter().enumerate() {
        // Lengths vary by edge but a street and its reverse have the same length and speed.
        let key = (a.0.min(b.0) * 7 + a.1.min(b.1) * 3 + usize::from(a.0 != b.0)) % 5;
        let length = 80.0 + 30.0 * key as f64;
        let speed = 8.0 + key as f64;
        let (x0, y0, x1, y1) = (
            a.1 as f64 * 100.0,
            a.0 as f64 * 100.0,
            b.1 as f64 * 100.0,
            b.0 as f64 * 100.0,
        );
        xml.push_str(&format!(
            "    <edge id=\"E{i}\" from=\"{from}\" to=\"{to}\">\n        <lane id=\"E{i}_0\" index=\"0\" speed=\"{speed}\" length=\"{length}\" shape=\"{x0},{y0} {x1},{y1}\"/>\n    </edge>\n"
        ));
        for (j, (from2, _, _, b2)) in edges.iter().enumerate() {
            if from2 == to && b2 != a {
                if via {
                    internal.push_str(&format!(
                        "    <edge id=\":{to}_{i}_{j}\" function=\"internal\">\n        <lane id=\":{to}_{i}_{j}_0\" index=\"0\" speed=\"5.00\" length=\"10.00\" shape=\"0,0 1,1\"/>\n    </edge>\n"
                    ));
                    connections.push_str(&format!(
                        "    <connection from=\"E{i}\" to=\"E{j}\" fromLane=\"0\" toLane=\"0\" via=\":{to}_{i}_{j}_0\" dir=\"s\" state=\"M\"/>\n"
                    ));
                } else {
                    connections.push_str(&format!(
                        "    <connection from=\"E{i}\" to=\"E{j}\" fromLane=\"0\" toLane=\"0\" dir=\"s\" state=\"M\"/>\n"
                    ));
                }
            }
        }
    }
    xml.push_str(&internal);
    for r in 0..rows {
        for c in 0..cols {
            xml.push_str(&format!(
                "    <junction id=\"{}\" type=\"priority\" x=\"{}\" y=\"{}\"/>\n",
                junction(r, c),
                c * 100,
                r * 100
            ));
        }
    }
    xml.push_str(&connections);
    xml.push_str("</net>\n");
    xml
}
